# `brisa validate --quick` (part of make test): every check of the E-Boat
# passes, validation.json has the documented shape, and the figures and
# report.md are drawn when matplotlib is there.
source "$(dirname "$0")/testlib.bash" "$@"
expect_rc 0 "$BRISA" validate --quick --out "$TMP/v"
expect_in "$OUT" "checks passed"
$PY - "$TMP/v/validation.json" <<'PYEOF' || fail "validation.json: $(head -c 400 "$TMP/v/validation.json")"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["passed"] is True and j["quick"] is True
ids = [e["id"] for e in j["experiments"]]
assert ids == ["acceleration", "turning", "turn_full_speed", "tack", "heel", "surge_vs_aws", "polar",
               "coast_down", "stability"], ids
for c in j["checks"]:
    assert set(c) >= {"name", "figure", "value", "unit", "expected", "pass", "experiment"}, c
    assert c["figure"] and c["expected"], c
for e in j["experiments"]:
    assert e["panels"] and all(p["series"] for p in e["panels"]), e["id"]
# the polar's angles: 0, 15, every 5 deg from 20 to 60, every 15 deg to 180
polar = [e for e in j["experiments"] if e["id"] == "polar"][0]
twa = polar["panels"][0]["series"][0]["x"]
assert twa == [0, 15] + list(range(20, 61, 5)) + list(range(75, 181, 15)), twa
PYEOF
if $PY -c "import matplotlib" 2>/dev/null && [ -d "$(dirname "$BRISA")/../python/brisa" ]; then
  for id in acceleration polar stability; do [ -s "$TMP/v/$id.png" ] || fail "$id.png missing"; done
  expect_in "$TMP/v/report.md" "checks pass"
  expect_in "$TMP/v/report.md" "![polar](polar.png)"
fi
# --out naming a file is a usage error, found before the experiments run
touch "$TMP/afile"
expect_rc 2 "$BRISA" validate --quick --out "$TMP/afile"
expect_in "$ERR" "exists and is not a directory"
finish
