# The shipped policies (data/policies, trained by `brisa train`, see their
# .json sidecars) meet the issue's bars on 200 `brisa eval` episodes with
# seeds training never used: Eboat63 PPO success >= 90 % and mean length
# <= 50 steps, Eboat63 SAC success >= 80 %, Eboat93 PPO success >= 90 %,
# Eboat62 PPO (sail only; warm-started by cloning the sailing PID) success
# >= 75 %; and each sidecar records the command that trained it and the eval it got.
source "$(dirname "$0")/testlib.bash"

check() {  # policy env min_success max_mean_length
  expect_rc 0 "$BRISA" eval --env "$2" --policy "$ROOT/data/policies/$1.pt" --json
  "$PY" - "$OUT" "$ROOT/data/policies/$1.json" "$3" "$4" <<'PY' || fail "$1 on $2"
import json, sys
e = json.load(open(sys.argv[1]))
side = json.load(open(sys.argv[2]))
min_success, max_len = float(sys.argv[3]), float(sys.argv[4])
print(f"{side['policy']}: success {e['success_rate']:.3f}, mean return {e['mean_return']:.3f}, mean length {e['mean_length']:.1f}")
assert e["episodes"] == 200 and e["success_rate"] >= min_success, e
assert e["mean_length"] <= max_len, e
assert side["train"]["command"].startswith("brisa train ") and side["train"]["steps"] >= 500000, side["train"]
assert abs(side["eval"]["success_rate"] - e["success_rate"]) < 1e-12, "sidecar eval is stale"
PY
}

check eboat63_ppo Eboat63-v0 0.90 50
check eboat63_sac Eboat63-v0 0.80 300
check eboat93_ppo Eboat93-v0 0.90 300
check eboat62_ppo Eboat62-v0 0.75 300
finish
