# brisa_pid_experiments --quick (tools/pid_experiments.cc, docs/agents.md): the
# sweep's best beat angle lies in 45-65 deg at every wind, a tack from 1.55 m/s
# (6 m/s of wind) makes the new course in under 30 steps without stalling, and
# the sea widens the AWA; a bad option is a usage error, not a crash.
source "$(dirname "$0")/../cli/testlib.bash" "$@"
TOOL="$BRISA"
expect_rc 0 "$TOOL" --quick
expect_in "$OUT" "best beat angle in 45-65 deg at every wind: pass"
expect_in "$OUT" "gybes always: pass"
expect_in "$OUT" "by > 5 deg: pass"
awk '/best TWA/ {t = 1; next} t && NF == 0 {t = 0} t && ($2 < 45 || $2 > 65) {bad = 1} END {exit bad}' "$OUT" ||
  fail "best beat angle outside 45-65: $(grep -A4 'best TWA' "$OUT")"
awk '$1 == 6 && $2 > 1.5 && $3 > 0 && $3 < 30 && $5 == "no" {ok = 1} END {exit !ok}' "$OUT" ||
  fail "tack at 6 m/s: $(grep -A3 'entry surge' "$OUT")"
expect_rc 2 "$TOOL" --no-such-option
finish
