# `brisa eval`: --json prints one JSON object with the documented keys, the
# figures do not depend on --threads, --overrides change the task, the table,
# and the exit codes.
source "$(dirname "$0")/testlib.bash" "$@"

expect_rc 0 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 6 --seed 5 --json --threads 1
cp "$OUT" "$TMP/t1.json"
[ "$(wc -l <"$OUT")" -eq 1 ] || fail "eval --json: more than one line: $(head -c 400 "$OUT")"
expect_rc 0 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 6 --seed 5 --json --threads 2
cp "$OUT" "$TMP/t2.json"
$PY - "$TMP/t1.json" "$TMP/t2.json" <<'PYEOF' || fail "eval --json: $(head -c 600 "$TMP/t1.json")"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
bad = [k for k in ("env", "policy", "episodes", "seed", "success_rate", "mean_return", "mean_length",
                   "median_length", "propeller_usage", "success_by_sector", "episodes_by_sector") if k not in a]
sectors = ("upwind", "close", "beam", "broad", "downwind")
bad += ["success_by_sector." + s for s in sectors if s not in a.get("success_by_sector", {})]
bad += ["episodes_by_sector." + s for s in sectors if s not in a.get("episodes_by_sector", {})]
if a.get("env") != "Eboat62-v0" or a.get("policy") != "pid" or a.get("episodes") != 6 or a.get("seed") != 5:
    bad.append("env/policy/episodes/seed echoed")
if sum(a.get("episodes_by_sector", {}).values()) != 6: bad.append("episodes_by_sector sums to 6")
if a.get("propeller_usage") != 0: bad.append("propeller_usage 0 without a propeller")
if not 0 <= a.get("success_rate", -1) <= 1: bad.append("success_rate in [0, 1]")
for k in ("success_rate", "mean_return", "mean_length", "median_length", "success_by_sector", "episodes_by_sector"):
    if a.get(k) != b.get(k): bad.append(k + " differs between --threads 1 and 2")
if bad: print("\n".join(bad))
sys.exit(1 if bad else 0)
PYEOF

# A trained (TorchScript) policy too: each episode is a function of its seed
# and the policy alone, whatever --threads and --episodes (a batched forward
# pass rounded an action by the batch's size: episodes 23, 28 and 47 of these
# 60 differed between 1 and 2 threads)
P62="$ROOT/data/policies/eboat62_ppo.pt"
expect_rc 0 "$BRISA" eval --env Eboat62-v0 --policy "$P62" --episodes 60 --threads 1 --episodes-csv "$TMP/p1.csv"
expect_rc 0 "$BRISA" eval --env Eboat62-v0 --policy "$P62" --episodes 60 --threads 2 --episodes-csv "$TMP/p2.csv"
expect_rc 0 "$BRISA" eval --env Eboat62-v0 --policy "$P62" --episodes 8 --threads 2 --episodes-csv "$TMP/p8.csv"
cmp -s "$TMP/p1.csv" "$TMP/p2.csv" || fail "eval of a TorchScript policy: --threads 1 and 2 differ"
[ "$(head -9 "$TMP/p1.csv")" = "$(cat "$TMP/p8.csv")" ] || fail "eval of a TorchScript policy: --episodes 8 and 60 differ"

# --overrides: task-file keys; a 5-step limit cuts every episode, and the
# overrides are echoed
expect_rc 0 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 6 --seed 5 --json --threads 1 \
  --overrides '{max_episode_steps: 5, physics_dt_s: 0.02}'
$PY - "$OUT" "$TMP/t1.json" <<'PYEOF' || fail "eval --overrides: $(head -c 600 "$OUT")"
import json, sys
a, base = (json.load(open(p)) for p in sys.argv[1:3])
bad = []
if a.get("overrides") != "{max_episode_steps: 5, physics_dt_s: 0.02}": bad.append("overrides echoed")
if "overrides" in base: bad.append("no overrides key without --overrides")
if not a.get("mean_length", 99) <= 5 < base["mean_length"]: bad.append("max_episode_steps 5 applied")
if a.get("success_rate") != 0: bad.append("no waypoint 100 m away within 10 s")
if bad: print("\n".join(bad))
sys.exit(1 if bad else 0)
PYEOF
expect_rc 0 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 2 --overrides '{physics_dt_s: 0.02}'
expect_in "$OUT" "task overrides   {physics_dt_s: 0.02}"
# a coarser physics step alone moves the return (in its last digits: docs/performance.md)
expect_rc 0 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 6 --seed 5 --json --threads 1 \
  --overrides '{physics_dt_s: 0.02}'
$PY - "$OUT" "$TMP/t1.json" <<'PYEOF' || fail "eval --overrides physics_dt_s: $(head -c 600 "$OUT")"
import json, sys
a, base = (json.load(open(p)) for p in sys.argv[1:3])
sys.exit(0 if a["mean_return"] != base["mean_return"] and a["episodes"] == base["episodes"] else 1)
PYEOF

# --episodes-csv: one row per episode, consistent with the summary
expect_rc 0 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 6 --seed 5 --json --threads 1 \
  --episodes-csv "$TMP/episodes.csv"
$PY - "$TMP/episodes.csv" "$OUT" <<'PYEOF' || fail "eval --episodes-csv: $(head -c 600 "$TMP/episodes.csv")"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
summary = json.load(open(sys.argv[2]))
bad = []
if [int(r["episode"]) for r in rows] != list(range(6)): bad.append("episodes 0..5 in order")
if [int(r["seed"]) for r in rows] != [5 + j for j in range(6)]: bad.append("seed = S + j")
if sum(int(r["success"]) for r in rows) != round(summary["success_rate"] * 6): bad.append("successes")
if abs(sum(float(r["return"]) for r in rows) / 6 - summary["mean_return"]) > 1e-5: bad.append("mean return")
if sum(int(r["length"]) for r in rows) / 6 != summary["mean_length"]: bad.append("mean length")
if not all(2 <= float(r["wind_speed_mps"]) <= 6 for r in rows): bad.append("wind speed U[2, 6]")
by_sector = {s: sum(r["sector"] == s for r in rows) for s in summary["episodes_by_sector"]}
if by_sector != summary["episodes_by_sector"]: bad.append("sectors")
if bad: print("\n".join(bad))
sys.exit(1 if bad else 0)
PYEOF
expect_rc 1 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 2 --episodes-csv "$TMP/no/such/dir/e.csv"
expect_in "$ERR" "e.csv"
expect_rc 1 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 2 --episodes-csv "$TMP"  # a directory
expect_in "$ERR" "it is a directory"
expect_rc 2 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 3 --seed 18446744073709551614  # S + 2 wraps
expect_rc 0 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 3 --seed 18446744073709551613 --json
expect_rc 3 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 2 --overrides '{physics_dt_s: -1}'
expect_in "$ERR" "physics_dt_s"
expect_rc 3 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 2 --overrides '{no_such_key: 1}'
expect_in "$ERR" "no_such_key"

expect_rc 0 "$BRISA" eval --env Eboat63-v0 --policy pid --episodes 3
expect_in "$OUT" "success rate"
expect_in "$OUT" "propeller usage"
expect_in "$OUT" "downwind"

expect_rc 3 "$BRISA" eval --env Eboat99-v0 --policy pid --episodes 2      # unknown task id
expect_in "$ERR" "brisa: error: "
expect_in "$ERR" "unknown task id"
expect_rc 3 "$BRISA" eval --env Eboat62-v0 --policy "$TMP/none.pt"        # no such policy file
expect_rc 2 "$BRISA" eval --env Eboat62-v0                                # --policy missing
expect_rc 2 "$BRISA" eval --policy pid                                    # --env missing
expect_rc 2 "$BRISA" eval --env Eboat62-v0 --policy pid --episodes 0
expect_rc 2 "$BRISA" eval --env Eboat62-v0 --policy pid --seed -1
expect_rc 2 "$BRISA" eval --env Eboat62-v0 --policy pid --threads 0
expect_rc 2 "$BRISA" eval --env Eboat62-v0 --policy pid --bogus
touch "$TMP/policy.pt"   # not a policy: an error naming the file, not a crash
run "$BRISA" eval --env Eboat62-v0 --policy "$TMP/policy.pt" --episodes 2
[ "$RC" -eq 1 ] || [ "$RC" -eq 3 ] || fail "empty policy file: exit $RC, expected 1 or 3"
expect_in "$ERR" "brisa: error: "
expect_in "$ERR" "policy.pt"
finish
