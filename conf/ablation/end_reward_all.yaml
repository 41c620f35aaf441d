# scrl ablations variants=[end_reward_all]
changes: end-of-game reward to every unit that decided, dead or alive (the earlier rule), not only the living
overrides: [agent.end_reward=all]
