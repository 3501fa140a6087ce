# Obstacles in `brisa sim`: the harbour demo sails clear of everything; the
# same scenario steered straight on into the island collides, stops, and is
# reported in trajectory.csv (collided = 1 on the last row) and summary.json.
source "$(dirname "$0")/testlib.bash" "$@"
expect_rc 0 "$BRISA" sim "$ROOT/data/scenarios/harbour.yaml" --out "$TMP/clear"
$PY - "$TMP/clear/summary.json" <<'PYEOF' || fail "harbour: $(head -c 300 "$TMP/clear/summary.json")"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["collided"] is False and "collision" not in s and s["waypoints_reached"] == 2, s
PYEOF
sed 's/- {t_s: 38, heading_deg: 300}/- {t_s: 38, heading_deg: 0}/' "$ROOT/data/scenarios/harbour.yaml" > "$TMP/aground.yaml"
expect_rc 0 "$BRISA" sim "$TMP/aground.yaml" --out "$TMP/hit"
$PY - "$TMP/hit/summary.json" "$TMP/hit/trajectory.csv" <<'PYEOF' || fail "aground: $(head -c 400 "$TMP/hit/summary.json")"
import csv, json, sys
s = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
assert s["collided"] is True and s["collision"]["obstacle_name"] == "island", s.get("collision")
assert s["duration_s"] < 90 and abs(s["collision"]["t_s"] - s["duration_s"]) < 1e-9
assert rows[-1]["collided"] == "1" and all(r["collided"] == "0" for r in rows[:-1])
assert float(rows[-1]["north_m"]) > 130 and float(rows[-1]["surge_mps"]) == 0.0
PYEOF
finish
