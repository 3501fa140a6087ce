# SAC on Pendulum-v1 with the tuned hyperparameters of rl-baselines3-zoo
# (hyperparams/sac.yml, Pendulum-v1: learning_rate 1e-3, defaults
# otherwise), used to validate the trainer.
version: 1
description: SAC for Pendulum-v1 (rl-baselines3-zoo hyperparameters)
algo: sac
num_envs: 1
sac:
  learning_rate: 0.001
net: {pi: [64, 64], critic: [64, 64]}   # zoo: SB3's default 256 x 256; 64 x 64 solves it too at 1/10 of the cost on a CPU
