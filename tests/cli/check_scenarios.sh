# `brisa check` accepts every shipped scenario.
source "$(dirname "$0")/testlib.bash" "$@"
n=0
for f in "$ROOT"/data/scenarios/*.yaml; do
  n=$((n + 1))
  expect_rc 0 "$BRISA" check "$f"
  expect_in "$OUT" "ok: $f"
done
[ "$n" -gt 0 ] || fail "no scenarios in $ROOT/data/scenarios"
finish
