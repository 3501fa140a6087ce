# brisa mission: a shortened mission (the first 2 of the 7 waypoints) with
# the PID and the shipped PPO policy reaches both waypoints; the same seed
# gives a byte-identical mission.json; mission.json has the issue's keys;
# bad arguments are usage / input errors.
source "$(dirname "$0")/testlib.bash"

sed 's/^  points: .*/  points: [[0, 100], [70.71, 170.71]]/' "$ROOT/data/scenarios/seven_waypoints.yaml" > "$TMP/two.yaml"
grep -q "points: \[\[0, 100\], \[70.71, 170.71\]\]$" "$TMP/two.yaml" || fail "could not shorten the mission"

expect_rc 0 "$BRISA" mission "$TMP/two.yaml" --controllers pid,ppo --out "$TMP/a" --seed 3 --no-plots
expect_rc 0 "$BRISA" mission "$TMP/two.yaml" --controllers pid,ppo --out "$TMP/b" --seed 3 --no-plots
cmp -s "$TMP/a/mission.json" "$TMP/b/mission.json" || fail "same seed, different mission.json"
cmp -s "$TMP/a/ppo.csv" "$TMP/b/ppo.csv" || fail "same seed, different ppo.csv"
"$PY" - "$TMP/a/mission.json" <<'PY' || fail "mission.json content"
import json, sys
m = json.load(open(sys.argv[1]))
assert {"scenario", "seed", "controllers"} <= set(m), m.keys()
assert m["seed"] == 3
for name in ("pid", "ppo"):
    c = m["controllers"][name]
    for k in ("waypoints_reached", "total_time_s", "leg_times_s", "distance_m", "propeller_energy_j",
              "propeller_on_s", "time_by_point_of_sail_s", "mean_surge_by_point_of_sail_mps"):
        assert k in c, (name, k)
    assert c["waypoints_reached"] == 2, (name, c["waypoints_reached"], c["stop_reason"])
    assert len(c["leg_times_s"]) == 2 and abs(sum(c["leg_times_s"]) - c["total_time_s"]) < 1e-6
    assert c["distance_m"] >= 190, c["distance_m"]  # two ~100 m legs
    assert abs(sum(c["time_by_point_of_sail_s"].values()) - c["total_time_s"]) < 0.05
PY

# --seed takes the whole 64-bit range (it was capped at 2^63 - 1 without a word), not -1
expect_rc 0 "$BRISA" mission "$TMP/two.yaml" --controllers pid --out "$TMP/s64" --seed 18446744073709551615 --leg-budget-s 5 --no-plots
"$PY" -c 'import json, sys; s = json.load(open(sys.argv[1]))["seed"]; assert s == 18446744073709551615, s' \
  "$TMP/s64/mission.json" || fail "mission --seed 2^64 - 1 not kept"
expect_rc 2 "$BRISA" mission "$TMP/two.yaml" --controllers pid --out "$TMP/sneg" --seed -1
expect_rc 2 "$BRISA" mission "$TMP/two.yaml" --controllers pid --out "$TMP/sbig" --seed 18446744073709551616

# mission.json names the scenario relative to the working directory when it
# lies under it (a record that moves with the checkout), else as given.
HERE="$PWD"
mkdir -p "$TMP/cwd/sub" && cp "$TMP/two.yaml" "$TMP/cwd/sub/"
cd "$TMP/cwd" && expect_rc 0 "$BRISA" mission sub/../sub/two.yaml --controllers pid --out r --leg-budget-s 5 --no-plots
cd "$TMP/cwd/sub" && expect_rc 0 "$BRISA" mission "$TMP/two.yaml" --controllers pid --out r --leg-budget-s 5 --no-plots
cd "$HERE"
"$PY" -c 'import json, sys; a, b = (json.load(open(f))["scenario"] for f in sys.argv[1:3]); assert (a, b) == ("sub/two.yaml", sys.argv[3]), (a, b)' \
  "$TMP/cwd/r/mission.json" "$TMP/cwd/sub/r/mission.json" "$TMP/two.yaml" || fail "scenario path in mission.json"

# A leg budget too short for the first 100 m ends the mission there.
expect_rc 0 "$BRISA" mission "$TMP/two.yaml" --controllers pid --out "$TMP/short" --leg-budget-s 20 --no-plots
"$PY" -c 'import json, sys; c = json.load(open(sys.argv[1]))["controllers"]["pid"]; assert c["waypoints_reached"] == 0 and c["stop_reason"] == "leg budget" and abs(c["total_time_s"] - 20) < 2.01, c' "$TMP/short/mission.json" || fail "leg budget"

# Weather and weather events apply in a mission as in brisa sim: a wind event
# (12 kn from the west -> 4 kn from the south at 30 s) changes the run.
cat >"$TMP/ev.yaml" <<'YAML'
version: 1
duration_s: 600
wind: {model: gusty, speed_kn: 12, from_deg: 270}
waypoints: {tolerance_m: 5, points: [[0, 100], [100, 100]]}
YAML
cp "$TMP/ev.yaml" "$TMP/ev2.yaml"
printf 'events:\n  - {t_s: 30, wind: {speed_kn: 4, from_deg: 180}}\n' >>"$TMP/ev2.yaml"
expect_rc 0 "$BRISA" mission "$TMP/ev.yaml" --controllers pid --out "$TMP/ev" --no-plots
expect_rc 0 "$BRISA" mission "$TMP/ev2.yaml" --controllers pid --out "$TMP/ev2" --no-plots
"$PY" -c 'import json, sys; a, b = (json.load(open(f))["controllers"]["pid"]["total_time_s"] for f in sys.argv[1:]); print(a, b); assert b > a + 10, (a, b)' "$TMP/ev/mission.json" "$TMP/ev2/mission.json" || fail "mission weather event"

expect_rc 2 "$BRISA" mission "$TMP/two.yaml" --leg-budget-s 0
expect_rc 2 "$BRISA" mission "$TMP/two.yaml" --leg-budget-s nan
expect_rc 2 "$BRISA" mission "$TMP/two.yaml" --controllers pid,pid --no-plots --out "$TMP/dup"  # one entry each
touch "$TMP/afile"
expect_rc 2 "$BRISA" mission "$TMP/two.yaml" --controllers pid --no-plots --out "$TMP/afile"
expect_rc 3 "$BRISA" mission "$TMP/two.yaml" --controllers dqn --no-plots --out "$TMP/c"
expect_rc 3 "$BRISA" mission "$TMP/two.yaml" --controllers policy:/nonexistent.pt --no-plots --out "$TMP/c"
expect_rc 3 "$BRISA" mission "$TMP/missing.yaml" --no-plots --out "$TMP/c"
# A scenario it cannot sail is bad input, found before --out is made.
printf 'version: 1\nduration_s: 10\nwind: {speed_kn: 10, from_deg: 0}\n' >"$TMP/nowp.yaml"
expect_rc 3 "$BRISA" mission "$TMP/nowp.yaml" --controllers pid --no-plots --out "$TMP/nowp"
expect_in "$ERR" "nowp.yaml: waypoints.points: brisa mission needs at least one waypoint"
[ -e "$TMP/nowp" ] && fail "a refused mission made its --out"
printf 'version: 1\nduration_s: 10\ndt_s: 0.03\nwind: {speed_kn: 10, from_deg: 0}\nwaypoints: {points: [[10, 0]]}\n' >"$TMP/dt.yaml"
expect_rc 3 "$BRISA" mission "$TMP/dt.yaml" --controllers pid --no-plots --out "$TMP/dt"
expect_in "$ERR" "dt_s = 0.03: must divide the control period"
[ -e "$TMP/dt" ] && fail "a refused mission made its --out"
finish
