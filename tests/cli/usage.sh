# Usage errors exit 2 with "brisa: error:"; --version and --help exit 0.
source "$(dirname "$0")/testlib.bash" "$@"
write_scenario "$TMP/s.yaml"
expect_rc 0 "$BRISA" --version
grep -qE '^brisa [0-9]+\.[0-9]+\.[0-9]+$' "$OUT" || fail "--version: $(cat "$OUT")"
expect_rc 0 "$BRISA" --help
expect_rc 0 "$BRISA" sim --help
expect_in "$OUT" "--out"
for args in "" "frob" "sim" "sim $TMP/s.yaml" "sim $TMP/s.yaml --out $TMP/o --seed -1" \
  "sim $TMP/s.yaml --out $TMP/o --seed 1.5" "sim $TMP/s.yaml --out $TMP/o --duration 0" \
  "sim $TMP/s.yaml --out $TMP/o --duration x" "sim $TMP/s.yaml --out $TMP/o --bogus" \
  "check" "check a.yaml b.yaml" "bench --steps 0" "bench --frob"; do
  # shellcheck disable=SC2086
  expect_rc 2 "$BRISA" $args
  expect_in "$ERR" "brisa: error: "
done
[ ! -e "$TMP/o" ] || fail "a usage error left $TMP/o"
expect_rc 0 "$BRISA" sim "$TMP/s.yaml" --out "$TMP/o" --seed 18446744073709551615 --duration 0.5
grep -q '"seed": 18446744073709551615' "$TMP/o/summary.json" || fail "largest seed not kept"
finish
