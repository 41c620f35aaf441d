"""``python -m starcraft_rl.sweep``: the sweep's command line (make reproduce-table2)."""

import sys

from starcraft_rl.sweep.main import main

sys.exit(main())
