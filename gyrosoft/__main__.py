"""``python -m gyrosoft``: the same as the ``gyrosoft`` command."""

import sys

from gyrosoft.cli import main

sys.exit(main())
