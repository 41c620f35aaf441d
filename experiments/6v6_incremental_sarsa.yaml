# @package _global_
# scrl train experiment=6v6_incremental_sarsa seed=0
# 6v6 online Sarsa starting from the 3v3 online Sarsa networks (Sec. IV-B, Fig. 5, Table II).
# Starts from runs/3v3_sarsa/seed0 (the same seed's run of 3v3_sarsa under the same runs=), so that runs first.
# Its run folder: runs/6v6_incremental_sarsa/seed0 (runs=<folder> for another root). The sweep runs seeds 0-4 of
# every experiment here (make reproduce-table2); this one alone: python -m starcraft_rl.sweep --experiments 6v6_incremental_sarsa
defaults:
  - override /algo: sarsa
scenario: 6v6
games: 50000   # Sec. IV-A: 50,000 to 60,000 games a run
opponent: focus_fire
init: ${runs}/3v3_sarsa/seed${seed}   # its final networks (Sec. III-F)
