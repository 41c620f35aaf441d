# scrl train algo=nfs: neural-fitted Sarsa (Algorithm 1), a fit every nfs_every games.
# Every value not set here is LearnerConfig's default (Table I).
name: nfs
