# brisa train: a short PPO run writes every output; --resume continues the
# same run to a larger budget; a SAC run on Pendulum; bad arguments are
# usage (2) or input (3) errors; a preset with a warm start (the PID's
# labelled steps count in --steps and train.json records them, also after
# --resume).
source "$(dirname "$0")/testlib.bash"

expect_rc 0 "$BRISA" train --env CartPole-v1 --config ppo_cartpole --steps 2048 --seed 4 --out "$TMP/ppo" --quiet
for f in run.json monitor.csv progress.csv checkpoint.pt policy.pt train.json learning_curve.png; do
  [ -s "$TMP/ppo/$f" ] || fail "missing $f"
done
expect_in "$OUT" "policy: $TMP/ppo/policy.pt"
rows_before=$(wc -l < "$TMP/ppo/progress.csv")
expect_rc 0 "$BRISA" train --resume "$TMP/ppo" --steps 4096 --quiet
rows_after=$(wc -l < "$TMP/ppo/progress.csv")
[ "$rows_after" -gt "$rows_before" ] || fail "resume appended no progress rows ($rows_before -> $rows_after)"
"$PY" - "$TMP/ppo" <<'PY' || fail "train.json / monitor.csv"
import json, sys
d = sys.argv[1]
t = json.load(open(f"{d}/train.json"))
assert t["env"] == "CartPole-v1" and t["algo"] == "ppo" and t["resumed"] and t["steps"] >= 4096, t
assert t["command"].startswith("brisa train --resume"), t["command"]
run = json.load(open(f"{d}/run.json"))
assert run["seed"] == 4 and run["config"] == "ppo_cartpole", run
lines = open(f"{d}/monitor.csv").read().splitlines()
assert lines[0].startswith("#{") and lines[1] == "r,l,t,is_success" and len(lines) > 10, lines[:3]
hdr = open(f"{d}/progress.csv").readline().strip().split(",")
for k in ("timesteps", "fps", "ep_rew_mean", "success_rate", "value_loss", "approx_kl", "clip_fraction", "entropy_loss"):
    assert k in hdr, (k, hdr)
PY
# the resumed run's logs and statistics are those of one straight run: the
# episode window comes back with the checkpoint (checkpoint.log), and the rows
# written after the checkpoint are cut and written again (SAC on Pendulum, no
# schedule over the total: 1000 steps, then resumed to 1400)
printf 'version: 1\nalgo: sac\nnum_envs: 1\nnet: {pi: [16, 16], critic: [16, 16]}\nsac: {batch_size: 32, learning_starts: 100}\n' > "$TMP/sac_small.yaml"
expect_rc 0 "$BRISA" train --env Pendulum-v1 --config "$TMP/sac_small.yaml" --steps 1000 --seed 3 --out "$TMP/part" --quiet
printf 'junk row\n' >> "$TMP/part/monitor.csv"  # as if the run had gone on past its checkpoint
expect_rc 0 "$BRISA" train --resume "$TMP/part" --steps 1400 --quiet
expect_rc 0 "$BRISA" train --env Pendulum-v1 --config "$TMP/sac_small.yaml" --steps 1400 --seed 3 --out "$TMP/whole" --quiet
"$PY" - "$TMP/part" "$TMP/whole" <<'PY' || fail "a resumed run's logs differ from a straight run's"
import csv, json, sys
a, b = sys.argv[1:3]
ta, tb = (json.load(open(f"{d}/train.json")) for d in (a, b))
for k in ("steps", "train_episodes", "train_mean_return_last100", "train_mean_length_last100", "train_success_rate_last100"):
    assert ta[k] == tb[k], (k, ta[k], tb[k])
def rows(path, drop):
    r = list(csv.DictReader([l for l in open(path).read().splitlines() if not l.startswith("#")]))
    return [{k: v for k, v in x.items() if k not in drop} for x in r]
assert rows(f"{a}/monitor.csv", {"t"}) == rows(f"{b}/monitor.csv", {"t"}), "monitor.csv"
assert rows(f"{a}/progress.csv", {"time_s", "fps"}) == rows(f"{b}/progress.csv", {"time_s", "fps"}), "progress.csv"
t = [float(x["t"]) for x in csv.DictReader([l for l in open(f"{a}/monitor.csv").read().splitlines() if not l.startswith("#")])]
assert all(u <= v for u, v in zip(t, t[1:])), "monitor.csv's t goes back at the resume"
run = json.load(open(f"{a}/run.json"))  # the first run's record, and the resume's
assert run["steps"] == 1000 and [r["steps"] for r in run["resumes"]] == [1400], run
assert "--resume" in run["resumes"][0]["command"], run
PY

# a fresh run into an earlier run's directory replaces its files: no stale
# checkpoint survives for a later --resume to take up; a foreign file there
# makes train refuse (exit 2) before it writes anything
printf 'old\n' > "$TMP/part/checkpoint.pt.tmp"
expect_rc 0 "$BRISA" train --env CartPole-v1 --config ppo_cartpole --steps 64 --seed 1 --out "$TMP/part" --quiet
"$PY" - "$TMP/part" <<'PY' || fail "a fresh run kept an earlier run's files"
import json, os, sys
d = sys.argv[1]
run, tr = json.load(open(f"{d}/run.json")), json.load(open(f"{d}/train.json"))
assert run["env"] == "CartPole-v1" and "resumes" not in run, run
assert tr["env"] == "CartPole-v1" and tr["algo"] == "ppo", tr
assert not os.path.exists(f"{d}/checkpoint.pt.tmp"), "the stale temporary is still there"
PY
# an error found only once training is set up (SAC on a discrete task) leaves the
# earlier run as it was; so does a resume with nothing to resume, and it is not
# recorded in run.json
cp "$TMP/part/train.json" "$TMP/train_before.json"
expect_rc 1 "$BRISA" train --env CartPole-v1 --algo sac --steps 64 --out "$TMP/part" --quiet
cmp -s "$TMP/part/train.json" "$TMP/train_before.json" && [ -e "$TMP/part/policy.pt" ] && [ -e "$TMP/part/checkpoint.pt" ] \
  || fail "a train that failed before it began deleted the earlier run"
mv "$TMP/part/checkpoint.pt" "$TMP/ckpt.pt"
expect_rc 1 "$BRISA" train --resume "$TMP/part" --quiet
grep -q resumes "$TMP/part/run.json" && fail "a failed resume was recorded in run.json"
mv "$TMP/ckpt.pt" "$TMP/part/checkpoint.pt"
# checkpoint.log of another step than checkpoint.pt (a run stopped between the two
# writes): warned about, the logs are kept as they are, the run goes on
sed -i 's/^timesteps .*/timesteps 7/' "$TMP/part/checkpoint.log"
"$BRISA" train --resume "$TMP/part" --steps 512 --quiet 2> "$TMP/resume.err" || fail "resume with a stale checkpoint.log failed"
grep -q "checkpoint.log is of step 7" "$TMP/resume.err" || fail "no warning about the stale checkpoint.log: $(cat "$TMP/resume.err")"
# a checkpoint.log of the format before it recorded its step is still used
expect_rc 0 "$BRISA" train --env CartPole-v1 --config ppo_cartpole --steps 128 --seed 1 --out "$TMP/old" --quiet
sed -i '/^timesteps /d' "$TMP/old/checkpoint.log"
printf 'junk row\n' >> "$TMP/old/monitor.csv"
"$BRISA" train --resume "$TMP/old" --steps 512 --quiet 2> "$TMP/old.err" || fail "resume with an old checkpoint.log failed"
grep -q "warning" "$TMP/old.err" && fail "an old-format checkpoint.log was warned about: $(cat "$TMP/old.err")"
grep -q "junk" "$TMP/old/monitor.csv" && fail "an old-format checkpoint.log did not cut monitor.csv back"
# without checkpoint.log, or with progress.csv gone, the resume says it cannot restore the logs;
# a progress.csv made again gets its header
rm "$TMP/old/checkpoint.log"
"$BRISA" train --resume "$TMP/old" --steps 768 --quiet 2> "$TMP/old.err" || fail "resume without checkpoint.log failed"
grep -q "warning: no .*checkpoint.log" "$TMP/old.err" || fail "no warning without checkpoint.log: $(cat "$TMP/old.err")"
rm "$TMP/old/progress.csv"
"$BRISA" train --resume "$TMP/old" --steps 1024 --quiet 2> "$TMP/old.err" || fail "resume without progress.csv failed"
# a resume to a total the run has reached trains nothing: an error, the run untouched
cp "$TMP/old/train.json" "$TMP/old_train.json"
expect_rc 1 "$BRISA" train --resume "$TMP/old" --steps 1024 --quiet
cmp -s "$TMP/old/train.json" "$TMP/old_train.json" || fail "a resume with nothing to train rewrote train.json"
expect_in "$ERR" "nothing to train: the run in"
grep -q "warning: monitor.csv or progress.csv is missing" "$TMP/old.err" || fail "no warning without progress.csv: $(cat "$TMP/old.err")"
head -1 "$TMP/old/progress.csv" | grep -q "^timesteps," || fail "a progress.csv made again has no header"
printf 'mine\n' > "$TMP/part/notes.txt"
expect_rc 2 "$BRISA" train --env CartPole-v1 --config ppo_cartpole --steps 64 --seed 1 --out "$TMP/part" --quiet
grep -q "^mine" "$TMP/part/notes.txt" && [ -e "$TMP/part/policy.pt" ] || fail "a refused train touched --out"

expect_rc 0 "$BRISA" train --env Pendulum-v1 --algo sac --steps 300 --seed 1 --out "$TMP/sac" --quiet
head -1 "$TMP/sac/progress.csv" | grep -q "critic_loss" || fail "SAC progress.csv has no critic_loss"

cat > "$TMP/bc.yaml" <<'YAML'
version: 1
algo: ppo
num_envs: 2
ppo: {n_steps: 64, n_epochs: 1}
warm_start: {teacher: pid, steps: 256, rounds: 2, action_noise: 0.1, epochs: 1}
YAML
expect_rc 0 "$BRISA" train --env Eboat62-v0 --config "$TMP/bc.yaml" --steps 512 --seed 1 --out "$TMP/bc" --quiet
"$PY" - "$TMP/bc/train.json" <<'PY' || fail "train.json of a warm-started run"
import json, sys
t = json.load(open(sys.argv[1]))
w = t["warm_start"]
assert w["teacher"] == "pid" and w["teacher_steps"] == 256 and t["steps"] == 512, t
assert w["ppo_steps"] == t["steps"] - w["teacher_steps"] and w["actor_mse"] >= 0 and w["wall_s"] <= t["wall_s"], w
PY
expect_rc 0 "$BRISA" train --resume "$TMP/bc" --steps 640 --quiet   # keeps the record, counts PPO's new steps
"$PY" - "$TMP/bc/train.json" <<'PY' || fail "train.json of a resumed warm-started run"
import json, sys
t = json.load(open(sys.argv[1]))
w = t["warm_start"]
assert t["resumed"] and t["steps"] == 640 and w["teacher_steps"] == 256 and w["ppo_steps"] == 384, t
PY
expect_rc 2 "$BRISA" train --env CartPole-v1 --config "$TMP/bc.yaml" --out "$TMP/x"   # the PID sails tasks only
expect_in "$ERR" "bc.yaml:5: warm_start.teacher = pid: sails waypoint tasks, not CartPole-v1"
expect_rc 2 "$BRISA" train --env Eboat62-v0 --config "$TMP/bc.yaml" --steps 255 --out "$TMP/x"   # within --steps
expect_in "$ERR" "bc.yaml:5: warm_start.steps = 256: more than --steps 255"
grep -v '^algo' "$TMP/bc.yaml" > "$TMP/bc_any.yaml"
expect_rc 2 "$BRISA" train --env Eboat62-v0 --algo sac --config "$TMP/bc_any.yaml" --out "$TMP/x"   # PPO only
expect_in "$ERR" "warm_start = pid: only PPO has a warm start, not --algo sac"

expect_rc 2 "$BRISA" train --env CartPole-v1 --algo dqn --out "$TMP/x"
expect_rc 2 "$BRISA" train --env CartPole-v1 --out "$TMP/x"                        # no algorithm
expect_rc 2 "$BRISA" train --env Pendulum-v1 --algo sac --config ppo_paper --out "$TMP/x"
expect_rc 3 "$BRISA" train --env NoSuch-v0 --algo ppo --out "$TMP/x"
expect_rc 3 "$BRISA" train --env CartPole-v1 --config no_such_preset --out "$TMP/x"
expect_rc 3 "$BRISA" train --resume "$TMP/nothing_here"
# A seed is 0 .. 2^64-1 (-1 used to wrap to 2^64-1); a run.json of the wrong types or ranges is bad input.
expect_rc 2 "$BRISA" train --env CartPole-v1 --algo ppo --seed -1 --steps 1 --out "$TMP/x"
expect_rc 2 "$BRISA" train --env CartPole-v1 --algo ppo --seed 18446744073709551616 --steps 1 --out "$TMP/x"
mkdir -p "$TMP/badrun" && echo '{"env": "CartPole-v1", "algo": "ppo", "steps": "abc", "seed": -3}' >"$TMP/badrun/run.json"
expect_rc 3 "$BRISA" train --resume "$TMP/badrun"
expect_in "$ERR" 'run.json: steps = "abc": must be an integer in 1 .. 1000000000000'
expect_in "$ERR" 'run.json: seed = -3: must be an integer in 0 .. 18446744073709551615'
# a bad env id or override writes nothing; --out naming a file is a usage error
expect_rc 3 "$BRISA" train --env NoSuch-v0 --algo ppo --steps 256 --out "$TMP/none1"
expect_rc 3 "$BRISA" train --env Eboat62-v0 --algo ppo --steps 256 --overrides '{physics_dt_s: -1}' --out "$TMP/none2"
[ ! -e "$TMP/none1" ] && [ ! -e "$TMP/none2" ] || fail "a failed train left its --out directory"
touch "$TMP/afile"
expect_rc 2 "$BRISA" train --env CartPole-v1 --algo ppo --steps 256 --out "$TMP/afile"
finish
