# scrl ablations variants=[default]
# The baseline of every difference: today's defaults, no override (always run, first).
changes: today's defaults (end reward to the living, reward scale 1/60, raw temperature, NFS window 50, action limit 48 frames, timeout reward -60, latency 2, builtin chases, zero output layer, engine timing, placed start)
overrides: []
