# brisa_step_timer (tools/step_timer.cc, docs/performance.md): one JSON line
# with both figures finite, positive and below 1 ms a step; a bad option is a
# usage error.
source "$(dirname "$0")/../cli/testlib.bash" "$@"
expect_rc 0 "$BRISA" --rounds 2 --steps 500
$PY - "$OUT" <<'PYEOF' || fail "step timer: $(head -c 400 "$OUT")"
import json, math, sys
d = json.loads(open(sys.argv[1]).read())
ok = d["rounds"] == 2 and d["steps"] == 500
ok = ok and all(math.isfinite(d[k]) and 0 < d[k] < 1e6 for k in ("waves8_ns_per_step", "calm_ns_per_step"))
sys.exit(0 if ok else 1)
PYEOF
expect_rc 2 "$BRISA" --rounds 0
finish
