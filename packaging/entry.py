"""The frozen programs' entry point: ``gyrosoft`` (the window, or a sub-command) and, on Windows,
``gyrosoft.exe`` without a console and ``gyrosoft-cli.exe`` with one.

window_main is main wherever there is an output to print to (Linux, gyrosoft-cli.exe); in the
windowed gyrosoft.exe it opens the window, and answers a sub-command by saying to run it with
gyrosoft-cli.exe (gyrosoft/console.py), as the pip-installed ``gyrosoft`` does.
"""

import sys

from gyrosoft.cli import window_main

if __name__ == "__main__":
    sys.exit(window_main())
