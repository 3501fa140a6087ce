"""Python VectorEnv throughput (what `brisa bench` reports as
python_vector16_threads2_steps_per_s): uniform random actions, drawn in
advance so that only the env is timed.

    python3 -m brisa.bench [--task Eboat63-v0] [--num-envs 16] [--threads 2] [--seconds 1]
                           [--overrides '{"physics_dt_s": 0.02}']
"""
import argparse
import json
import sys
import time

import numpy as np

import brisa


def measure(task: str, num_envs: int, threads: int, seconds: float, overrides: dict | None = None) -> float:
    env = brisa.make_vec(task, num_envs, num_threads=threads, **(overrides or {}))
    env.reset(seed=0)
    actions = np.random.default_rng(1).uniform(-1, 1, (64,) + env.action_space.shape).astype(np.float32)
    steps, k = 0, 0
    t0 = time.perf_counter()
    while True:
        for _ in range(10):
            env.step(actions[k % 64])
            k += 1
        steps += 10 * num_envs
        elapsed = time.perf_counter() - t0
        if elapsed >= seconds:
            return steps / elapsed


def overrides_arg(text: str) -> dict:
    """--overrides: a JSON object of task-file keys."""
    try:
        value = json.loads(text)
    except json.JSONDecodeError as e:
        raise argparse.ArgumentTypeError(f"not JSON ({e}); e.g. '{{\"physics_dt_s\": 0.02}}'") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError("must be a JSON object of task-file keys, e.g. '{\"physics_dt_s\": 0.02}'")
    for key, instead in (("num_threads", "use --threads"), ("seed", "the bench resets with seed 0"),
                         ("num_envs", "use --num-envs"), ("task_id", "use --task")):
        if key in value:
            raise argparse.ArgumentTypeError(f"{key} is not a task-file key ({instead})")
    return value


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--task", default="Eboat63-v0")
    p.add_argument("--num-envs", type=int, default=16)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seconds", type=float, default=1.0)
    p.add_argument("--overrides", type=overrides_arg, default={}, help="task-file keys to change, a JSON object")
    a = p.parse_args()
    try:
        rate = measure(a.task, a.num_envs, a.threads, a.seconds, a.overrides)
    except ValueError as e:  # an unknown task, key or value: the input is bad
        print(f"brisa.bench: error: {e}", file=sys.stderr)
        sys.exit(3)
    out = {"task": a.task, "num_envs": a.num_envs, "threads": a.threads, "steps_per_s": rate}
    if a.overrides:
        out["overrides"] = a.overrides
    print(json.dumps(out))


if __name__ == "__main__":
    main()
