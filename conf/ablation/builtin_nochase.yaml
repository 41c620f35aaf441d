# scrl ablations variants=[builtin_nochase]
changes: the opponent does not chase units that leave its reach (builtin_nochase)
overrides: [opponent=builtin_nochase]
