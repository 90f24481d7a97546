"""The frozen program's entry point: the ``gyrosoft`` command (the window, or a sub-command)."""

import sys

from gyrosoft.cli import main

if __name__ == "__main__":
    sys.exit(main())
