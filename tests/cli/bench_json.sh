# `brisa bench --json` prints one valid JSON object with the documented keys.
source "$(dirname "$0")/testlib.bash" "$@"
expect_rc 0 "$BRISA" bench --json --steps 300
$PY - "$OUT" <<'PYEOF' || fail "bench --json: $(head -c 600 "$OUT")"
import json, sys
j = json.load(open(sys.argv[1]))
bad = [k for k in ("brisa_version", "machine", "physics", "physics_calm") if k not in j]
bad += ["machine." + k for k in ("cpu", "cores") if k not in j.get("machine", {})]
for name, comps in (("physics", 8), ("physics_calm", 0)):
    p = j.get(name, {})
    bad += [name + "." + k for k in ("ns_per_step", "real_time_factor", "dt_s", "wave_components") if k not in p]
    if p.get("wave_components") != comps: bad.append(name + ".wave_components")
    if not p.get("ns_per_step", 0) > 0: bad.append(name + ".ns_per_step")
    if abs(p.get("real_time_factor", 0) - p.get("dt_s", 0) * 1e9 / p.get("ns_per_step", 1)) > 1e-6 * p.get("real_time_factor", 1):
        bad.append(name + ".real_time_factor")
if bad: print("\n".join(bad))
sys.exit(1 if bad else 0)
PYEOF
expect_rc 0 "$BRISA" bench --steps 300
expect_in "$OUT" "ns/step"
finish
