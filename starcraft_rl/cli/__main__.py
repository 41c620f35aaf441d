"""``python -m starcraft_rl.cli``: the same as ``scrl``."""

import sys

from starcraft_rl.cli import main

sys.exit(main())
