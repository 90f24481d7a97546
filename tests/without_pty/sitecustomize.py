"""Makes a Python without termios, tty and pty, as Windows' is: on PYTHONPATH, every Python started
with it (pytest, and the programs the tests start) fails to import them (tests/test_without_pty.py,
docs/windows.md).

pyserial is imported first: on Windows it has a backend of its own (serialwin32), here its POSIX
one needs termios, so that one is let in before the door closes and stands in for the Windows one.
Nothing else gets termios: the tests, the serial emulator and Gyrosoft itself must do without it.
"""

import contextlib
import sys

with contextlib.suppress(ImportError):
    import serial  # noqa: F401  (the stand-in backend, bound to termios now)
for name in ("termios", "tty", "pty"):
    sys.modules[name] = None  # importing it raises ImportError
