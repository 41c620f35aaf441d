# scrl ablations variants=[formation_line]
changes: the start of run formats 1 and 2, columns of up to 8 (6v6 one line of 6 a side), not placed as a map creates units
overrides: [formation=line]
