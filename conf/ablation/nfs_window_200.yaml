# scrl ablations variants=[nfs_window_200]
# nfs_window counts games and the store keeps at most that many (run/train.py drop_games_before).
# "All games" (overrides: ["algo.nfs_window={games}"]) is possible but its cost grows with the square
# of the games: measured on the 2-core machine under load, a 3000-game 3v3 NFS run took 226 s of CPU with
# every game kept against about 5 s with 50 (and its checkpoint held 92 MB of transitions at game 2000),
# so 20,000 games would take hours a run and ~1-2 GB checkpoints. A fit's cost grows with its window
# (five passes over every transition in it): a 6v6 NFS run against builtin spends about 70 % of its time
# in fits at a window of 50 (about 10 us a transition and pass), so by that share 500 games would make
# each of its runs about 7x longer (estimated: half an hour a run, most of the whole study), 200 about 3x.
# Four fits' worth of games: the largest window the study's budget holds.
changes: "NFS fits on the transitions of the last 200 games, not the last 50 (all games costs quadratically: see VARIANTS' comment)"
overrides: [algo.nfs_window=200]
learners: [nfs]
