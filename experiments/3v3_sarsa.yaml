# @package _global_
# scrl train experiment=3v3_sarsa seed=0
# 3v3 online Sarsa from random weights (Sec. IV-A, Fig. 3, Table II).
# A Hydra experiment config over conf/train.yaml: the run goes to runs/3v3_sarsa/seed0 (runs=... for
# another root). The sweep runs seeds 0-4 of every experiment (make reproduce-table2); this one:
#   scrl sweep experiments=[3v3_sarsa]
defaults:
  - override /algo: sarsa
scenario: 3v3
games: 50000   # Sec. IV-A: 50,000 to 60,000 games a run
opponent: focus_fire
algo:
  precision: float64   # the published runs' (results/); scrl train's default is float32 (README: Speed)
