# SAC with the paper's settings (paper §5.2.2; spec §10: the original
# esailor.py): Stable-Baselines3 defaults except 2 x 32 ReLU actor and
# critics, batch 64 and a fixed ent_coef 0.001; one env.
version: 1
description: SAC, paper settings (2 x 32 ReLU, batch 64, fixed ent_coef 0.001)
algo: sac
num_envs: 1
net: {pi: [32, 32], critic: [32, 32], activation: relu}
sac:
  batch_size: 64
  ent_coef: 0.001
