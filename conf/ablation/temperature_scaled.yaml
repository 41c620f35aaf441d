# scrl ablations variants=[temperature_scaled]
changes: eq. 4's temperature divides Q as the networks hold it (scaled), not in the paper's raw reward units
overrides: [agent.temperature_units=scaled]
