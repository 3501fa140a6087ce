#!/usr/bin/env bash
# Trains the shipped policies with `brisa train` and evaluates them with
# `brisa eval` on 200 episodes with seeds training never used; writes
# data/policies/<name>.pt and <name>.json (the training record + eval
# metrics). Usage: scripts/train-policies.sh [NAME...]   (default: all)
# Names: eboat62_ppo eboat63_ppo eboat63_sac eboat93_ppo.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
brisa="$root/build/bin/brisa"
py=/usr/bin/python3
seed="${SEED:-1}"
cd "$root"   # the sidecars record --out relative to the repository
out="out/policies"
mkdir -p "$out" "$root/data/policies"

spec() {  # name -> "env config"
  case "$1" in
    eboat62_ppo) echo "Eboat62-v0 ppo_sailing_bc" ;;   # PPO warm-started by cloning the PID
    eboat63_ppo) echo "Eboat63-v0 ppo_paper" ;;
    eboat63_sac) echo "Eboat63-v0 sac_paper" ;;
    eboat93_ppo) echo "Eboat93-v0 ppo_paper" ;;
    *) echo "unknown policy name: $1" >&2; exit 2 ;;
  esac
}

names=("$@")
[ ${#names[@]} -gt 0 ] || names=(eboat62_ppo eboat63_ppo eboat63_sac eboat93_ppo)
for name in "${names[@]}"; do
  read -r env config <<<"$(spec "$name")"
  run="$out/$name"
  if [ ! -f "$run/train.json" ] || [ -n "${RETRAIN:-}" ]; then
    rm -rf "$run"
    "$brisa" train --env "$env" --config "$config" --steps 500000 --seed "$seed" --out "$run"
  fi
  "$brisa" eval --env "$env" --policy "$run/policy.pt" --episodes 200 --json > "$run/eval.json"
  cp "$run/policy.pt" "$root/data/policies/$name.pt"
  "$py" - "$run" "$root/data/policies/$name.json" "$name" <<'PY'
import json, sys
run, dest, name = sys.argv[1:4]
train = json.load(open(f"{run}/train.json"))
ev = json.load(open(f"{run}/eval.json"))
json.dump({"policy": f"{name}.pt", "trained_by": "brisa train", "train": train,
           "eval_command": f"brisa eval --env {ev['env']} --policy data/policies/{name}.pt --episodes {ev['episodes']} --json",
           "eval": ev}, open(dest, "w"), indent=2)
open(dest, "a").write("\n")
PY
  "$py" -c 'import json, sys; e = json.load(open(sys.argv[1])); print("%s: success %.3f, mean return %.3f, mean length %.1f" % (sys.argv[2], e["success_rate"], e["mean_return"], e["mean_length"]))' "$run/eval.json" "$name"
done
