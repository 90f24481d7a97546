"""Files another program holds open: Windows refuses to replace or delete them.

Excel opens a workbook (or a CSV) so that nobody else may write, rename or delete it; an
antivirus scanner holds a new file for a moment after it is closed. ``os.replace`` and
``os.unlink`` then raise PermissionError with WinError 32 (sharing violation), 33 (lock
violation) or 5 (access denied). This module checks a target before the work, retries the final
replace for about a second (long enough for a scanner, short enough for the user), removes
temporaries with the same patience, and says "in use by another program" in one sentence.
On Linux and macOS nothing is refused this way, and the check before the work is not made
there: closing any descriptor of a file drops every POSIX lock this process holds on it, SQLite's
too, so opening a session this process has open (to check it) would let another program delete
its write-ahead log under it. The retries cost nothing where nothing is refused.
"""

from __future__ import annotations

import errno
import os
import time
from pathlib import Path

from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

SHARING_VIOLATION = 32
LOCK_VIOLATION = 33
ACCESS_DENIED = 5
TRIES = 6  # the final replace (and a temporary's removal) is tried this many times …
WAIT_S = 0.2  # … this far apart: about a second in all
PROBE = os.name == "nt"  # whether check_not_in_use opens the file (Windows' locks are per handle)


def in_use_message(path: Path | str) -> Message:
    return Message(
        "Files",
        QT_TRANSLATE_NOOP("Files", "{path} is in use by another program (close it in Excel and try again)"),
        {"path": path},
    )


class FileInUseError(PermissionError):
    """*path* is held open by another program; :attr:`message` says so, translatably."""

    def __init__(self, path: Path | str) -> None:
        self.message = in_use_message(path)
        super().__init__(errno.EACCES, self.message.english, str(path))

    def __str__(self) -> str:
        return self.message.english


def held_open(exc: OSError) -> bool:
    """Whether Windows refused *exc*'s operation because another program has the file open."""
    return isinstance(exc, FileInUseError) or getattr(exc, "winerror", None) in (
        SHARING_VIOLATION,
        LOCK_VIOLATION,
    )


def check_not_in_use(path: Path, tries: int = TRIES) -> None:
    """Raise :class:`FileInUseError` if *path* exists and another program holds it open.

    Opening it for writing (appending, and closing at once: neither the file nor its times
    change) is refused exactly when Excel has it open, so an export fails before its work, not
    after; it is tried again for about a second, as long as a scanner may hold a file. Windows'
    C runtime says only "permission denied" then, without the WinError: a file that is not
    read-only yet refuses writing is taken as held open. Other refusals (a read-only file) are
    left to the writing, which names them. Windows only (:data:`PROBE`)."""
    if not PROBE:
        return
    flags = os.O_WRONLY | os.O_APPEND | getattr(os, "O_BINARY", 0) | getattr(os, "O_NONBLOCK", 0)
    for attempt in range(tries):
        try:
            fd = os.open(path, flags)
        except PermissionError as exc:
            if not (held_open(exc) or os.access(path, os.W_OK)):
                return
            if attempt == tries - 1:
                raise FileInUseError(path) from None
            time.sleep(WAIT_S)  # a scanner lets go within a second; Excel does not
        except OSError:  # not there, a folder …: for the caller's own checks
            return
        else:
            os.close(fd)
            return


def replace(src: Path, dst: Path, tries: int = TRIES) -> None:
    """``os.replace(src, dst)``, retried while another program briefly holds *dst* (a scanner);
    :class:`FileInUseError` if it still does. *src* is left for the caller to remove."""
    for attempt in range(tries):
        try:
            os.replace(src, dst)
            return
        except PermissionError as exc:
            if not _refused_while_open(exc, dst):
                raise
            if attempt == tries - 1:
                raise FileInUseError(dst) from None
            time.sleep(WAIT_S)


def remove(path: Path, tries: int = TRIES) -> bool:
    """Delete *path* if it is there, retrying while a scanner holds it; False if it stays."""
    for attempt in range(tries):
        try:
            os.unlink(path)
            return True
        except FileNotFoundError:
            return True
        except PermissionError as exc:
            if not _refused_while_open(exc, path) or attempt == tries - 1:
                return False
            time.sleep(WAIT_S)
        except OSError:
            return False
    return False


def _refused_while_open(exc: PermissionError, path: Path) -> bool:
    """A sharing or lock violation; or access denied to a file that is not read-only (what
    MoveFileEx says when the target is open in a program that allows no deleting)."""
    if held_open(exc):
        return True
    return getattr(exc, "winerror", None) == ACCESS_DENIED and os.access(path, os.W_OK)
