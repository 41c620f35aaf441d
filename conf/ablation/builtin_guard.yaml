# scrl ablations variants=[builtin_guard]
changes: the opponent guards where its attack-move arrives, as the engine's units do (builtin_guard), not walking on to the nearest enemy
overrides: [opponent=builtin_guard]
