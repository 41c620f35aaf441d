# @package _global_
# scrl train experiment=6v6_incremental_ppo seed=0
# 6v6 parameter-shared PPO starting from the 3v3 PPO networks (issue 27; Sec. III-F's incremental method).
# A Hydra experiment config over conf/train.yaml: the run goes to runs/6v6_incremental_ppo/seed0 (runs=...
# for another root) and starts from runs/3v3_ppo/seed0, the same seed's 3v3_ppo run, which must have
# finished. Not one of the paper's six: make baselines runs it, and so does
#   scrl sweep experiments=[6v6_incremental_ppo]
defaults:
  - override /algo: ppo
scenario: 6v6
games: 50000   # counted in games like the paper's runs (Sec. IV-A)
opponent: focus_fire
init: ${runs}/3v3_ppo/seed${seed}   # its final networks, actor and critic (Sec. III-F)
