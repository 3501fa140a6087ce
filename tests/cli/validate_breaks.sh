# `brisa validate --quick` can fail: a copy of the E-Boat with its keel lift
# sign flipped fails the motor and manoeuvring checks (exit 4), and the
# report lists them.
source "$(dirname "$0")/testlib.bash" "$@"
$PY - "$ROOT/data/boats/eboat.yaml" "$TMP/broken.yaml" <<'PYEOF'
import re, sys
text = open(sys.argv[1]).read()
keel = text.index("\nkeel:")
start = text.index(" cl: [", keel) + len(" cl: [")
end = text.index("]", start)
flip = lambda m: ("" if m.group(1) else "-") + m.group(2)
open(sys.argv[2], "w").write(text[:start] + re.sub(r"(-?)(\d+(?:\.\d+)?)", flip, text[start:end]) + text[end:])
PYEOF
expect_rc 4 "$BRISA" validate --quick --no-plots --boat "$TMP/broken.yaml" --out "$TMP/v"
$PY - "$TMP/v/validation.json" <<'PYEOF' || fail "validation.json of the broken boat: $(head -c 300 "$TMP/v/validation.json")"
import json, sys
j = json.load(open(sys.argv[1]))
failed = {c["name"] for c in j["checks"] if not c["pass"]}
for name in ("acceleration.steady_speed_level5", "turning.direction_starboard", "tack.lowest_entry_speed_12kn"):
    assert name in failed, name + " should fail with the keel lift flipped"
assert j["passed"] is False
for c in j["checks"]:
    assert set(c) >= {"name", "figure", "value", "unit", "expected", "pass", "experiment"}, c
PYEOF
finish
