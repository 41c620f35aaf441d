# scrl ablations variants=[output_init_random]
changes: output weights start uniform in +-1/sqrt(hidden), not at 0
overrides: [algo.output_init_scale=1.0]
