# PPO with the paper's settings (ppo_paper.yaml) except the discount factor:
# gamma 0.995 instead of SB3's 0.99. An experiment on the return / length
# trade-off of Eboat63-v0 (docs/training.md, "The discount factor").
version: 1
description: PPO, paper settings except gamma 0.995 (2 x 32 ReLU, ent_coef 0.001)
algo: ppo
num_envs: 1
net: {pi: [32, 32], critic: [32, 32], activation: relu}
ppo:
  ent_coef: 0.001
  gamma: 0.995
