# scrl ablations variants=[timing_frame]
changes: the timing of run formats 1 and 2 (attacks on any frame, cancelled when the target leaves range, chases to where the target is), not the engine's order timer
overrides: [timing=frame]
