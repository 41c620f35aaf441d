# python -m starcraft_rl.sweep --experiments 6v6_nfs
# 6v6 neural-fitted Sarsa from random weights (Sec. IV-A, Fig. 4, Table II).
# One seed by hand: scrl train scenario=6v6 algo=nfs seed=0 games=50000 opponent=focus_fire hydra.run.dir=results/runs/6v6_nfs/seed0
# The sweep turns this file into one `scrl train` per seed (starcraft_rl/sweep/); any key can be
# overridden there, e.g. --games 3000 --opponent kiter.
scenario: 6v6
algo: nfs
games: 50000   # Sec. IV-A: 50,000 to 60,000 games a run
opponent: focus_fire
incremental: false
