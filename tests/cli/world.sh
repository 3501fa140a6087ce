# Obstacles in `brisa sim`: the harbour demo sails clear of everything; the
# same scenario steered straight on into the island collides, stops, and is
# reported in trajectory.csv (collided = 1 on the last row) and summary.json.
# The bow ray scanner's sector columns come last: the harbour's buoys,
# island and vessel are seen (within [0.1, 60] m), a scenario without
# obstacles reads the max range (60 m) on every row.
source "$(dirname "$0")/testlib.bash" "$@"
expect_rc 0 "$BRISA" sim "$ROOT/data/scenarios/harbour.yaml" --out "$TMP/clear"
$PY - "$TMP/clear/summary.json" <<'PYEOF' || fail "harbour: $(head -c 300 "$TMP/clear/summary.json")"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["collided"] is False and "collision" not in s and s["waypoints_reached"] == 2, s
PYEOF
$PY - "$TMP/clear/trajectory.csv" <<'PYEOF' || fail "harbour: scan columns"
import csv, sys
scan = ["scan_port_outer_m", "scan_port_m", "scan_ahead_m", "scan_starboard_m", "scan_starboard_outer_m"]
rows = list(csv.reader(open(sys.argv[1])))
head, body = rows[0], rows[1:]
assert head[-5:] == scan, head[-8:]
values = [[float(x) for x in r[-5:]] for r in body]
assert all(0.1 <= v <= 60.0 for r in values for v in r)
for k, name in enumerate(scan):  # every sector sees something at some time
    assert min(r[k] for r in values) < 60.0, (name, min(r[k] for r in values))
# t = 0: the first two pairs of channel buoys (12 and 6 deg off the bow, 29-59 m) are ahead only
assert 28.5 < values[0][2] < 29.6 and [values[0][k] for k in (0, 1, 3, 4)] == [60.0] * 4, values[0]
PYEOF
# output: {scan: true} also writes every full scan (40 Hz) to scan.csv; the
# sector columns are the minima of its rows at the same times.
sed 's/^  log_period_s: 0.5$/  log_period_s: 0.5\n  scan: true/' "$ROOT/data/scenarios/harbour.yaml" > "$TMP/scan.yaml"
expect_rc 0 "$BRISA" sim "$TMP/scan.yaml" --out "$TMP/scan"
$PY - "$TMP/scan/scan.csv" "$TMP/scan/trajectory.csv" <<'PYEOF' || fail "scan.csv"
import csv, sys
scans = list(csv.reader(open(sys.argv[1])))
rows = list(csv.DictReader(open(sys.argv[2])))
assert scans[0] == ["t_s"] + ["ray%d_m" % i for i in range(121)], scans[0][:4]
body = scans[1:]
assert len(body) == 3601 and all(len(r) == 122 for r in body), len(body)  # 90 s at 40 Hz
by_t = {round(float(r[0]), 6): [float(x) for x in r[1:]] for r in body}
sectors = {"scan_port_outer_m": (97, 119), "scan_port_m": (73, 95), "scan_ahead_m": (48, 71),
           "scan_starboard_m": (24, 46), "scan_starboard_outer_m": (0, 22)}
for row in rows:  # every 0.5 s: on the 40 Hz grid
    ranges = by_t[round(float(row["t_s"]), 6)]
    for name, (a, b) in sectors.items():
        assert float(row[name]) == min(ranges[a:b + 1]), (row["t_s"], name)
PYEOF
[ -e "$TMP/clear/scan.csv" ] && fail "scan.csv without output.scan"
expect_rc 0 "$BRISA" sim "$TMP/scan.yaml" --out "$TMP/scan"  # its own outputs may be replaced
expect_rc 0 "$BRISA" sim "$ROOT/data/scenarios/beam_reach.yaml" --out "$TMP/open" --duration 20
$PY - "$TMP/open/trajectory.csv" <<'PYEOF' || fail "no obstacles: the scan columns must read 60 m"
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
assert rows[0][-5:] == ["scan_port_outer_m", "scan_port_m", "scan_ahead_m", "scan_starboard_m", "scan_starboard_outer_m"]
assert len(rows) > 100 and all(r[-5:] == ["60"] * 5 for r in rows[1:]), rows[1][-5:]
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
