# The full `brisa validate` run (every experiment, every wind and angle):
# all checks pass on the E-Boat. About 7 s on the development VM.
source "$(dirname "$0")/testlib.bash" "$@"
expect_rc 0 "$BRISA" validate --no-plots --out "$TMP/v"
$PY - "$TMP/v/validation.json" <<'PYEOF' || fail "validation.json: $(grep -n '"pass": false' -B6 "$TMP/v/validation.json" | head -40)"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["passed"] is True and j["quick"] is False
names = {c["name"] for c in j["checks"]}
for n in ("turning.diameter_shrinks_with_level", "tack.lowest_entry_speed_12kn", "heel.grows_with_wind",
          "heel.max_at_30kn", "polar.no_go_angle_12kn", "polar.best_twa_12kn", "coast_down.max_kinetic_energy_rise",
          "stability.gz_positive_to_60deg"):
    assert n in names, n
PYEOF
finish
