# scrl ablations variants=[incremental_exploration_continued]
# The 6v6 incremental runs (from the default's 3v3 runs) with the temperature schedule going on where the
# 3v3 run's ended (tau of game 20,000: 0.19 instead of 0.51), as if one run went on at 6v6 (issue 25 item 5).
changes: incremental runs continue the 3v3 run's temperature schedule (init_exploration=continue)
overrides: [init_exploration=continue]
experiments: [6v6_incremental_sarsa, 6v6_incremental_nfs]
