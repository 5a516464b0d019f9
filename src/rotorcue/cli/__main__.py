"""``python -m rotorcue.cli``."""

import sys

from . import main

sys.exit(main())
