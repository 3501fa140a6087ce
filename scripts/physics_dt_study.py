"""How much a task's physics step (physics_dt_s, RK4) moves an episode:
each episode is sailed with the same seeded uniform random actions (the
harshest case: the rudder and sheet servos move every step) at several
physics steps, and compared with the same episode at dt 0.001 s.

    PYTHONPATH=build/python /usr/bin/python3 scripts/physics_dt_study.py [--task Eboat63-v0]
        [--episodes 20] [--steps 60]

Prints a markdown table: per physics step, the median and the largest (over
the episodes) of the episode's largest difference in waypoint distance [m]
and in surge [m/s] (docs/performance.md, section "A coarser physics step").
"""
import argparse

import numpy as np

import brisa

REFERENCE_DT = 0.001
STUDIED_DT = (0.005, 0.01, 0.02, 0.04)
SURGE_SCALE = 5.0  # Eboat6x-v0 observation 2: surge scaled from [-5, 5] m/s to [-1, 1] (docs/tasks.md)


def episode(task: str, dt: float, seed: int, steps: int) -> np.ndarray:
    """Waypoint distance [m] and surge [m/s] after each env step."""
    env = brisa.make(task, physics_dt_s=dt)
    env.reset(seed=seed)
    actions = np.random.default_rng(seed).uniform(-1, 1, (steps,) + env.action_space.shape).astype(np.float32)
    rows = []
    for a in actions:
        obs, _, terminated, truncated, info = env.step(a)
        rows.append((info["distance_m"], float(obs[2]) * SURGE_SCALE))
        if terminated or truncated:
            break
    return np.array(rows)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--task", default="Eboat63-v0", choices=("Eboat62-v0", "Eboat63-v0"))  # SURGE_SCALE's layout
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--steps", type=int, default=60)
    a = p.parse_args()
    errors = {dt: [] for dt in STUDIED_DT}
    for seed in range(a.episodes):
        ref = episode(a.task, REFERENCE_DT, seed, a.steps)
        for dt in STUDIED_DT:
            x = episode(a.task, dt, seed, a.steps)
            n = min(len(x), len(ref))
            errors[dt].append(np.abs(x[:n] - ref[:n]).max(axis=0))
    print(f"{a.task}, {a.episodes} episodes of up to {a.steps} steps, random actions; "
          f"difference from physics_dt_s {REFERENCE_DT}")
    print("| physics_dt_s | distance median [m] | distance max [m] | surge median [m/s] | surge max [m/s] |")
    print("|---|---|---|---|---|")
    for dt in STUDIED_DT:
        e = np.array(errors[dt])
        med, top = np.median(e, axis=0), e.max(axis=0)
        print(f"| {dt} | {med[0]:.3f} | {top[0]:.3f} | {med[1]:.4f} | {top[1]:.4f} |")


if __name__ == "__main__":
    main()
