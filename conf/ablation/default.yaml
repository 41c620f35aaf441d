# scrl ablations variants=[default]
# The baseline of every difference: today's defaults, no override (always run, first).
changes: today's defaults (end reward to the living, reward scale 1/60, raw temperature, NFS window 50, action limit 48 frames, timeout reward -60, latency 2, builtin chases, zero output layer, engine timing, placed start, incremental runs carry every weight and restart the temperature)
overrides: []
# the four base experiments and the incremental ones, the baseline of the variants of the carrying-over
experiments: [3v3_sarsa, 3v3_nfs, 6v6_sarsa, 6v6_nfs, 6v6_incremental_sarsa, 6v6_incremental_nfs]
