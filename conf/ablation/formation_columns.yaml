# scrl ablations variants=[formation_columns]
changes: a deeper start, columns of 2 units, not placed as a map creates units
overrides: [formation=columns]
