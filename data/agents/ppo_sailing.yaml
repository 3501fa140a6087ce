# PPO for the sail-only task (Eboat62-v0), where upwind waypoints need
# tacking: the paper's networks widened to 2 x 64, 8 envs of 256 steps
# (the same 2048-step rollouts), a longer budget (docs/training.md).
version: 1
description: PPO for sailing without a propeller (2 x 64 ReLU, 8 envs, SB3 defaults otherwise)
algo: ppo
num_envs: 8
net: {pi: [64, 64], critic: [64, 64], activation: relu}
ppo:
  n_steps: 256
  ent_coef: 0.001
