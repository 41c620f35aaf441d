# @package _global_
# scrl train experiment=6v6_nfs seed=0
# 6v6 neural-fitted Sarsa from random weights (Sec. IV-A, Fig. 4, Table II).
# A Hydra experiment config over conf/train.yaml: the run goes to runs/6v6_nfs/seed0 (runs=... for
# another root). The sweep runs seeds 0-4 of every experiment (make reproduce-table2); this one:
#   scrl sweep experiments=[6v6_nfs]
defaults:
  - override /algo: nfs
scenario: 6v6
games: 50000   # Sec. IV-A: 50,000 to 60,000 games a run
opponent: focus_fire
algo:
  precision: float64   # the published runs' (results/); scrl train's default is float32 (README: Speed)
