# Weather models end to end (docs/weather.md): `brisa weather` prints the
# weather at the start position; a METAR-layout record replays with the
# right speed and direction at given times; gusty wind varies around its
# mean with a wind-raised sea; `brisa sim` runs the shipped weather scenarios.
source "$(dirname "$0")/testlib.bash" "$@"

# METAR fixture (synthetic, IEM layout): kept rows 12:00 160/08, 13:00 170/10,
# 15:00 180/12G22, ... -> t = 3600 s: 170 deg, 10 kn (no gust reported at
# 12:00 or 13:00: the wind is the record's); t = 7200 s (halfway to 15:00):
# mean 175 deg, 11 kn (gusts ramp toward the 15:00 report around it).
cat >"$TMP/metar.yaml" <<YAML
version: 1
duration_s: 7200
wind: {model: timeseries, file: $ROOT/tests/data/wind/sbrj_metar_fixture.csv}
YAML
expect_rc 0 "$BRISA" weather "$TMP/metar.yaml" --period 3600
$PY - "$OUT" <<'PYEOF' || fail "METAR replay: $(cat "$OUT")"
import csv, sys
rows = {round(float(r["t_s"])): r for r in csv.DictReader(open(sys.argv[1]))}
kn = 1852 / 3600
want = {0: (160, 8), 3600: (170, 10), 7200: (175, 11)}
def cols(t):  # the wind itself where no gust acts, else its mean
    return ("twd_deg", "tws_mps") if t < 7200 else ("mean_twd_deg", "mean_tws_mps")
bad = [f"t={t}: {rows[t][cols(t)[0]]} deg {rows[t][cols(t)[1]]} m/s, want {d} deg {s * kn:.4f} m/s"
       for t, (d, s) in want.items()
       if abs(float(rows[t][cols(t)[0]]) - d) > 0.01 or abs(float(rows[t][cols(t)[1]]) - s * kn) > 1e-3]
if abs(float(rows[7200]["tws_mps"]) - 11 * kn) < 1e-6: bad.append("t=7200: no gust toward the 15:00 report")
print("\n".join(bad))
sys.exit(1 if bad else 0)
PYEOF

# Gusty wind with a sea from the wind: the speed varies, the mean does not, H_s > 0.
expect_rc 0 "$BRISA" weather "$ROOT/data/scenarios/gusty_triangle.yaml" --duration 600 --period 1 --out "$TMP/w.csv"
$PY - "$TMP/w.csv" <<'PYEOF' || fail "gusty weather: $(head -5 "$TMP/w.csv")"
import csv, statistics, sys
r = list(csv.DictReader(open(sys.argv[1])))
tws = [float(x["tws_mps"]) for x in r]
means = {x["mean_tws_mps"] for x in r}
hs = float(r[-1]["hs_m"])
print(f"{len(r)} rows, tws {min(tws):.2f}..{max(tws):.2f} m/s (std {statistics.pstdev(tws):.3f}), H_s {hs} m")
sys.exit(0 if len(r) == 601 and statistics.pstdev(tws) > 0.2 and len(means) == 1 and hs > 0.05 else 1)
PYEOF

expect_rc 3 "$BRISA" weather "$TMP/nope.yaml"
# A weather the core rejects is an input error here as in check and sim; NaN
# is a bad option value; a failed write is exit 1 and leaves no file.
printf 'version: 1\nduration_s: 5\nwind: {speed_kn: 1e160, from_deg: 0}\nwaves: {model: gerstner, from_wind: true}\n' >"$TMP/huge.yaml"
for cmd in check weather; do expect_rc 3 "$BRISA" $cmd "$TMP/huge.yaml"; done
expect_in "$ERR" "wind.speed_kn = 1e160: must be <= 100 m/s"
expect_rc 2 "$BRISA" weather "$ROOT/data/scenarios/gusty_triangle.yaml" --duration nan
expect_rc 2 "$BRISA" weather "$ROOT/data/scenarios/gusty_triangle.yaml" --period nan
expect_rc 2 "$BRISA" bench --env-seconds nan
if [ -w /dev/full ]; then
  expect_rc 1 "$BRISA" weather "$ROOT/data/scenarios/gusty_triangle.yaml" --duration 100 --out /dev/full
  [ -c /dev/full ] || fail "a failed write to /dev/full removed or replaced it"
fi
# A rejected scenario leaves an existing --out as it was (checked before it is opened);
# --out is written through a link, which stays one.
echo keep >"$TMP/keep.csv"
expect_rc 3 "$BRISA" weather "$TMP/huge.yaml" --out "$TMP/keep.csv"
[ "$(cat "$TMP/keep.csv")" = keep ] || fail "a rejected weather truncated or removed --out"
ln -s keep.csv "$TMP/link.csv"
expect_rc 0 "$BRISA" weather "$ROOT/data/scenarios/gusty_triangle.yaml" --duration 2 --out "$TMP/link.csv"
[ -L "$TMP/link.csv" ] && head -1 "$TMP/keep.csv" | grep -q '^t_s,' || fail "--out through a link: not written through it"
# 30 days at most, also when the duration is the scenario's (a 1e9 s scenario would run for hours).
printf 'version: 1\nduration_s: 1e9\n' >"$TMP/long.yaml"
expect_rc 2 "$BRISA" weather "$TMP/long.yaml" --period 1e6 --out "$TMP/long.csv"
expect_in "$ERR" "at most 30 days"
[ -e "$TMP/long.csv" ] && fail "a refused weather wrote --out"
# Compass columns in [0, 360): a wind from due north prints 0.00, never -0.00 or 360.00.
printf 'version: 1\nduration_s: 2\nwind: {speed_kn: 10, from_deg: 0}\n' >"$TMP/north.yaml"
expect_rc 0 "$BRISA" weather "$TMP/north.yaml" --out "$TMP/north.csv"
$PY -c 'import csv, sys; r = list(csv.DictReader(open(sys.argv[1]))); sys.exit(0 if all(x["twd_deg"] == "0.00" and x["mean_twd_deg"] == "0.00" for x in r) else 1)' "$TMP/north.csv" \
  || fail "north wind's compass: $(head -3 "$TMP/north.csv")"
for f in gusty_triangle guanabara_afternoon wind_record; do
  expect_rc 0 "$BRISA" sim "$ROOT/data/scenarios/$f.yaml" --duration 120 --out "$TMP/$f"
  expect_in "$TMP/$f/summary.json" '"diverged": false'
done
# The trajectory's true wind follows the gusts (twd and tws vary row to row).
$PY - "$TMP/gusty_triangle/trajectory.csv" <<'PYEOF' || fail "gusty trajectory wind does not vary"
import csv, sys
r = list(csv.DictReader(open(sys.argv[1])))
sys.exit(0 if len({x["tws_mps"] for x in r}) > 50 and len({x["twd_deg"] for x in r}) > 50 else 1)
PYEOF
finish
