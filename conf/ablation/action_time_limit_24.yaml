# scrl ablations variants=[action_time_limit_24]
changes: an unfinished action is cancelled after 24 frames (1 s), not 48
overrides: [agent.action_time_limit=24]
