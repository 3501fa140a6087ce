# PPO for the sail-only task (Eboat62-v0) warm-started by behaviour cloning
# of Brisa's sailing PID (docs/training.md): PID-labelled steps in DAgger
# rounds with noise on the executed action, the actor's mean fitted to the
# PID's sheet and rudder, the critic to the returns; then PPO on the task's
# unchanged reward, with a small sigma and learning rate so that the first
# updates refine the clone instead of undoing it. The warm start's steps
# count in --steps.
version: 1
description: PPO warm-started by cloning the sailing PID (2 x 64 ReLU, 8 envs, sigma 0.2, lr 1e-4)
algo: ppo
num_envs: 8
net: {pi: [64, 64], critic: [64, 64], activation: relu}
ppo:
  n_steps: 256
  learning_rate: 0.0001
  log_std_init: -1.6
warm_start:
  teacher: pid
  steps: 100000
  rounds: 4
  action_noise: 0.1
  epochs: 10
  batch_size: 256
  learning_rate: 0.001
