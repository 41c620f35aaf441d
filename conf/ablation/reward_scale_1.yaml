# scrl ablations variants=[reward_scale_1]
changes: rewards unscaled (reward_scale 1, a kill is worth 60) instead of 1/60
overrides: [agent.reward_scale=1.0]
