# scrl ablations variants=[latency_0]
changes: commands act on the next frame (latency 0), not 2 frames later
overrides: [latency=0]
