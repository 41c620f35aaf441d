# @package _global_
# scrl train experiment=6v6_ppo seed=0
# 6v6 parameter-shared PPO from random weights (issue 27: a modern learner beside the paper's, Table II).
# A Hydra experiment config over conf/train.yaml: the run goes to runs/6v6_ppo/seed0 (runs=... for
# another root). Not one of the paper's six: make baselines runs it (seeds 0-4, against builtin and
# focus_fire, into results/baselines/<opponent>), and so does
#   scrl sweep experiments=[6v6_ppo]
defaults:
  - override /algo: ppo
scenario: 6v6
games: 50000   # counted in games like the paper's runs (Sec. IV-A)
opponent: focus_fire
