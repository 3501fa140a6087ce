# The output contract of `brisa sim` (SCENARIO_FORMAT.md) and the --out rules.
source "$(dirname "$0")/testlib.bash" "$@"
write_scenario "$TMP/s.yaml"
expect_rc 0 "$BRISA" sim "$TMP/s.yaml" --out "$TMP/run"
for f in trajectory.csv summary.json scenario.resolved.yaml; do
  [ -s "$TMP/run/$f" ] || fail "missing $f"
done
expect_in "$OUT" "outputs in $TMP/run/"

contract="t_s,north_m,east_m,down_m,roll_deg,pitch_deg,heading_deg,surge_mps,sway_mps,heave_mps,roll_rate_dps,pitch_rate_dps,yaw_rate_dps,sog_mps,cog_deg,rudder_deg,sheet_deg,boom_deg,propeller,tws_mps,twd_deg,aws_mps,awa_deg,wave_elevation_m"
header=$(head -1 "$TMP/run/trajectory.csv")
case "$header" in "$contract" | "$contract",*) ;; *) fail "header is not the contract: $header" ;; esac

$PY - "$TMP/run" "$contract" <<'PYEOF' || fail "summary.json / trajectory.csv checks (above)"
import csv, json, math, sys
out, contract = sys.argv[1], sys.argv[2].split(",")
s = json.load(open(out + "/summary.json"))
need = ["duration_s", "distance_m", "max_abs_roll_deg", "final", "waypoints_reached", "collided",
        "diverged", "seed", "brisa_version"]
bad = [k for k in need if k not in s]
bad += ["final." + k for k in contract if k not in s.get("final", {})]
rows = list(csv.reader(open(out + "/trajectory.csv")))
head, body = rows[0], rows[1:]
if len(body) != 21: bad.append("rows: %d, expected 21" % len(body))
if any(len(r) != len(head) for r in body): bad.append("ragged rows")
last = dict(zip(head, body[-1]))
for k in contract:
    if not math.isclose(float(last[k]), s["final"][k], rel_tol=1e-8, abs_tol=1e-9):
        bad.append("final.%s = %r, last row %s" % (k, s["final"][k], last[k]))
for r in body:
    d = dict(zip(head, r))
    for k in ("heading_deg", "cog_deg", "twd_deg"):
        if not 0 <= float(d[k]) < 360: bad.append("%s = %s out of [0, 360)" % (k, d[k]))
    if not -180 < float(d["awa_deg"]) <= 180: bad.append("awa_deg = " + d["awa_deg"])
if s["duration_s"] != 2 or s["seed"] != 0 or s["diverged"] or s["collided"]: bad.append("values: %r" % s)
if s["waypoints_reached"] != 1: bad.append("waypoints_reached = %r" % s["waypoints_reached"])
if abs(s["final"]["twd_deg"] - 280) > 1e-9: bad.append("event not applied: twd %r" % s["final"]["twd_deg"])
for b in bad: print("  " + b)
sys.exit(1 if bad else 0)
PYEOF

# An existing output directory is replaced, only on success.
echo old >"$TMP/run/summary.json"
expect_rc 3 "$BRISA" sim "$TMP/missing.yaml" --out "$TMP/run"
[ "$(cat "$TMP/run/summary.json")" = old ] || fail "a failed run touched the existing --out"
expect_rc 0 "$BRISA" sim "$TMP/s.yaml" --out "$TMP/run" --duration 1
grep -q '"duration_s": 1' "$TMP/run/summary.json" || fail "existing --out not replaced"

# A directory with other files is never replaced; a file is not a directory.
mkdir "$TMP/mine" && echo keep >"$TMP/mine/notes.txt"
expect_rc 2 "$BRISA" sim "$TMP/s.yaml" --out "$TMP/mine"
expect_in "$ERR" "refusing to replace"
[ "$(cat "$TMP/mine/notes.txt")" = keep ] || fail "notes.txt changed"
echo x >"$TMP/file"
expect_rc 2 "$BRISA" sim "$TMP/s.yaml" --out "$TMP/file"
# nor one whose entry of an output's name is a directory (it is the user's)
mkdir -p "$TMP/named/trajectory.csv" && echo keep >"$TMP/named/trajectory.csv/precious"
expect_rc 2 "$BRISA" sim "$TMP/s.yaml" --out "$TMP/named" --duration 0.1
expect_in "$ERR" "it holds 'trajectory.csv', a directory, which"
[ "$(cat "$TMP/named/trajectory.csv/precious")" = keep ] || fail "a directory named as an output was replaced"

# A trailing slash names the same directory; "." is not an output directory.
expect_rc 0 "$BRISA" sim "$TMP/s.yaml" --out "$TMP/slash/"
[ -s "$TMP/slash/summary.json" ] || fail "--out DIR/ did not write DIR"
mkdir "$TMP/empty"
(cd "$TMP/empty" && "$BRISA" sim "$TMP/s.yaml" --out . >/dev/null 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "--out . exited $rc, expected 2"
[ -z "$(ls -A "$TMP/empty")" ] || fail "--out . wrote into the directory"

# Missing parents are created.
expect_rc 0 "$BRISA" sim "$TMP/s.yaml" --out "$TMP/deep/er/run"
[ -s "$TMP/deep/er/run/trajectory.csv" ] || fail "--out with missing parents"

# forces: true adds every force term.
sed 's/^output: {log_period_s: 0.1}$/output: {log_period_s: 0.1, forces: true}/' "$TMP/s.yaml" >"$TMP/f.yaml"
expect_rc 0 "$BRISA" sim "$TMP/f.yaml" --out "$TMP/f"
for c in buoyancy_X_n sail_Y_n rudder_N_nm keel_K_nm propeller_X_n hull_damping_M_nm total_Z_n; do
  head -1 "$TMP/f/trajectory.csv" | tr ',' '\n' | grep -qx "$c" || fail "forces: no column $c"
done

# A diverged run keeps its outputs, warns and exits 1 (a 100 m/s gale on the bow
# at 20 m/s: the strongest the scenario rules allow; the sea state stays valid).
printf 'version: 1\nduration_s: 5\nwind: {speed_mps: 100, from_deg: 0}\nstart: {surge_mps: 20}\n' >"$TMP/div.yaml"
expect_rc 1 "$BRISA" sim "$TMP/div.yaml" --out "$TMP/div"
expect_in "$ERR" "brisa: warning: the state diverged at t = "
grep -q '"diverged": true' "$TMP/div/summary.json" || fail "diverged run: summary.json"
finish
