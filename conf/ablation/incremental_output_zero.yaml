# scrl ablations variants=[incremental_output_zero]
# The 6v6 incremental runs (from the default's 3v3 runs) with the carried output layer zeroed at load:
# the hidden features carried, the first actions uniform, as a fresh run's (issue 25 item 5).
changes: incremental runs zero the carried output layer at load (init_output=zero)
overrides: [init_output=zero]
experiments: [6v6_incremental_sarsa, 6v6_incremental_nfs]
