# PPO with the paper's settings (paper §5.2.2; spec §10: the original
# esailor.py): Stable-Baselines3 defaults except 2 x 32 ReLU actor and
# critic and ent_coef 0.001; one env, as the original trained.
version: 1
description: PPO, paper settings (2 x 32 ReLU, ent_coef 0.001, SB3 defaults otherwise)
algo: ppo
num_envs: 1
net: {pi: [32, 32], critic: [32, 32], activation: relu}
ppo:
  ent_coef: 0.001
