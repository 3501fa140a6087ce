# PPO on CartPole-v1 with the tuned hyperparameters of rl-baselines3-zoo
# (hyperparams/ppo.yml, CartPole-v1), used to validate the trainer.
version: 1
description: PPO for CartPole-v1 (rl-baselines3-zoo hyperparameters)
algo: ppo
num_envs: 8
ppo:
  n_steps: 32
  batch_size: 256
  gae_lambda: 0.8
  gamma: 0.98
  n_epochs: 20
  ent_coef: 0.0
  learning_rate: 0.001
  clip_range: 0.2
  linear_schedule: true
