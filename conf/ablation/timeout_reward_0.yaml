# scrl ablations variants=[timeout_reward_0]
changes: a game stopped by the time limit ends with reward 0, not -60 (a draw is neither won nor lost)
overrides: [agent.timeout_reward=0.0]
