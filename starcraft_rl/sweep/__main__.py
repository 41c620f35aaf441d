"""``python -m starcraft_rl.sweep``: the sweep's command line (make reproduce-table2)."""

import sys

from starcraft_rl.sweep.cli import main

try:
    sys.exit(main())
except KeyboardInterrupt:  # before the runs start or after they ended: nothing is running
    print("interrupted", file=sys.stderr)
    sys.exit(130)
