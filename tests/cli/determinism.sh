# Same scenario + seed => byte-identical trajectory.csv; another seed (with
# waves) => another file; the resolved scenario reproduces the run.
source "$(dirname "$0")/testlib.bash" "$@"
S="$ROOT/data/scenarios/beam_reach.yaml"

expect_rc 0 "$BRISA" sim "$S" --out "$TMP/a" --duration 5 --seed 3
expect_rc 0 "$BRISA" sim "$S" --out "$TMP/b" --duration 5 --seed 3
expect_rc 0 "$BRISA" sim "$S" --out "$TMP/c" --duration 5 --seed 4
cmp -s "$TMP/a/trajectory.csv" "$TMP/b/trajectory.csv" || fail "same seed, different trajectory.csv"
cmp -s "$TMP/a/trajectory.csv" "$TMP/c/trajectory.csv" && fail "seeds 3 and 4 gave the same trajectory.csv"
[ "$(wc -l <"$TMP/a/trajectory.csv")" -eq 52 ] || fail "5 s at 0.1 s should give 51 rows + header"

# The resolved file holds the overrides and reproduces the run bit for bit.
expect_in "$TMP/a/scenario.resolved.yaml" "seed: 3"
expect_in "$TMP/a/scenario.resolved.yaml" "duration_s: 5"
expect_rc 0 "$BRISA" sim "$TMP/a/scenario.resolved.yaml" --out "$TMP/r"
cmp -s "$TMP/a/trajectory.csv" "$TMP/r/trajectory.csv" || fail "the resolved scenario gives another trajectory"

finish
