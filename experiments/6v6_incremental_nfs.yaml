# python -m starcraft_rl.sweep --experiments 6v6_incremental_nfs
# 6v6 neural-fitted Sarsa starting from the 3v3 NFS networks (Sec. IV-B, Fig. 5, Table II).
# One seed by hand: scrl train scenario=6v6 algo=nfs seed=0 games=50000 opponent=focus_fire init=results/runs/3v3_nfs/seed0 hydra.run.dir=results/runs/6v6_incremental_nfs/seed0
# The sweep turns this file into one `scrl train` per seed (starcraft_rl/sweep/); any key can be
# overridden there, e.g. --games 3000 --opponent kiter.
scenario: 6v6
algo: nfs
games: 50000   # Sec. IV-A: 50,000 to 60,000 games a run
opponent: focus_fire
incremental: true
init_from: 3v3_nfs   # start from this experiment's final networks, same seed (Sec. III-F)
