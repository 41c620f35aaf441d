# @package _global_
# scrl train experiment=6v6_incremental_sarsa seed=0
# 6v6 online Sarsa starting from the 3v3 online Sarsa networks (Sec. IV-B, Fig. 5, Table II).
# A Hydra experiment config over conf/train.yaml: the run goes to runs/6v6_incremental_sarsa/seed0 (runs=... for
# another root) and starts from runs/3v3_sarsa/seed0, the same seed's 3v3_sarsa run, which must have finished.
# The sweep runs seeds 0-4 of every experiment (make reproduce-table2); this one and its 3v3 runs:
#   scrl sweep experiments=[6v6_incremental_sarsa]
defaults:
  - override /algo: sarsa
scenario: 6v6
games: 50000   # Sec. IV-A: 50,000 to 60,000 games a run
opponent: focus_fire
init: ${runs}/3v3_sarsa/seed${seed}   # its final networks (Sec. III-F)
algo:
  precision: float64   # the published runs' (results/); scrl train's default is float32 (README: Speed)
