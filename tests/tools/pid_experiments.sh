# brisa_pid_experiments --quick (tools/pid_experiments/, docs/agents.md): the
# sweep's best beat angle lies in 45-65 deg at every wind, a tack from 1.55 m/s
# (6 m/s of wind) makes the new course in under 30 steps without stalling, the
# sea widens the sensor's AWA and the sheet's filtered AWA is narrower, at
# 4 m/s of wind 30 deg of rudder bears away to downwind while 60 deg turns at
# under half its rate, and close-hauled (5 m/s, TWA 50) the best fixed sheet is
# nearer |AWA| - 27 than the original's |AWA| / 2, which sails slower than the
# PID's law; a bad option is a usage error, not a crash.
source "$(dirname "$0")/../cli/testlib.bash" "$@"
TOOL="$BRISA"
expect_rc 0 "$TOOL" --quick
expect_in "$OUT" "best beat angle in 45-65 deg at every wind: pass"
expect_in "$OUT" "gybes always: pass"
expect_in "$OUT" "by > 5 deg: pass"
expect_in "$OUT" "the filter narrows it by > 10 deg: pass"
expect_in "$OUT" "60 deg turns at < half its rate: pass"
expect_in "$OUT" "nearer |AWA| - 27 than |AWA|/2, which is slower: pass"
awk '/best TWA/ {t = 1; next} t && NF == 0 {t = 0} t && ($2 < 45 || $2 > 65) {bad = 1} END {exit bad}' "$OUT" ||
  fail "best beat angle outside 45-65: $(grep -A4 'best TWA' "$OUT")"
awk '/^2\. / {t = 1} /^3\. / {t = 0} t && $1 == 6 && $2 > 1.5 && $3 > 0 && $3 < 30 && $5 == "no" {ok = 1} END {exit !ok}' "$OUT" ||
  fail "tack at 6 m/s: $(grep -A3 'entry surge' "$OUT")"
# table 3: in the sea, the filtered AWA's 10-90 % spread (last column) under the sensor's, each heading
awk '/^3\. / {t = 1} /^4\. / {t = 0} t && $2 == "sea" {w[$1 " " $3] = $NF}
     END {exit !(w["57 filtered"] < w["57 sensor"] && w["-57 filtered"] < w["-57 sensor"])}' "$OUT" ||
  fail "filtered AWA not narrower in the sea: $(grep -A10 '^3\. ' "$OUT")"
# table 4: 30 deg reaches TWA 180 within 30 s, 60 deg does not; 60 deg's rate under half of 30 deg's
awk '/^4\. / {t = 1} /^5\. / {t = 0} t && $1 == 30 {r30 = $7; d30 = $11} t && $1 == 60 {r60 = $7; d60 = $11}
     END {exit !(d30 > 0 && d30 <= 30 && d60 == "not" && r60 < 0.5 * r30)}' "$OUT" ||
  fail "rudder table: $(grep -A6 '^4\. ' "$OUT")"
# table 5 at 5 m/s, TWA 50: |best - law| < |best - |AWA|/2|, u law > u orig
awk '/^5\. / {t = 1} t && $1 == 5 && $2 == 50 {d = $4 - $7; h = $4 - $8; ok = d * d < h * h && $9 > $10}
     END {exit !ok}' "$OUT" || fail "sheet polar: $(grep -A7 '^5\. ' "$OUT")"
expect_rc 2 "$TOOL" --no-such-option
finish
