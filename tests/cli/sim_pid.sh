# `brisa sim` with `controller: {type: pid}`: the sailing PID sails the
# shipped triangle (a beat, a reach, a broad reach) round all its waypoints;
# a pid controller without waypoints is a bad input file.
source "$(dirname "$0")/testlib.bash" "$@"
expect_rc 0 "$BRISA" sim "$ROOT/data/scenarios/pid_triangle.yaml" --out "$TMP/tri"
$PY - "$TMP/tri/summary.json" <<'PYEOF' || fail "pid triangle: $(head -c 600 "$TMP/tri/summary.json")"
import json, sys
j = json.load(open(sys.argv[1]))
sys.exit(0 if j["waypoints_reached"] == 3 and j["waypoints_total"] == 3 and not j["collided"] else 1)
PYEOF
expect_in "$TMP/tri/scenario.resolved.yaml" "type: pid"

cat >"$TMP/nowp.yaml" <<'YAML'
version: 1
duration_s: 10
controller: {type: pid}
YAML
expect_rc 3 "$BRISA" sim "$TMP/nowp.yaml" --out "$TMP/o"
expect_in "$ERR" "nowp.yaml:3: controller"
expect_in "$ERR" "controller pid needs waypoints"
expect_rc 3 "$BRISA" check "$TMP/nowp.yaml"
finish
