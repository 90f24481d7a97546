"""File names Windows refuses, or silently changes, checked before any work is done.

Windows reserves the device names CON, PRN, AUX, NUL, COM1–COM9 and LPT1–LPT9 with any
extension (``CON.xlsx`` is the console), refuses the characters ``<>:"|?*`` and control
characters (a ``:`` on NTFS even writes a hidden stream instead of a file), drops a trailing dot
or space from a name (``data.`` becomes ``data``), and, without long-path support, refuses paths
of 260 characters and more. Each gives one sentence. On other systems none of this is refused
here: what really fails there is found by :func:`gyrosoft.storage.output_check.check_output`.
"""

from __future__ import annotations

import errno
import os
import sys
from pathlib import PurePath

from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

RESERVED = frozenset(
    ["CON", "PRN", "AUX", "NUL"]
    + [f"COM{n}" for n in "123456789\u00b9\u00b2\u00b3"]
    + [f"LPT{n}" for n in "123456789\u00b9\u00b2\u00b3"]
)
INVALID = '<>:"|?*'
MAX_PATH = 260  # Windows' limit, the terminating NUL included: at most 259 characters
# Room kept for the working files beside the target, whose paths Windows limits too: the longest
# are the rollback journals of a session being made (".NAME.1a2b3c4d.creating-journal", 27 more
# than a NAME without extension) and of Save As's copy (".NAME.1a2b3c4d.partial.EXT-journal", 26).
WORKING_ROOM = 27
MAX_PATH_CHARS = MAX_PATH - 1 - WORKING_ROOM


def windows() -> bool:
    return sys.platform == "win32"


def name_problem(path: PurePath | str, on_windows: bool | None = None) -> Message | None:
    """Why Windows would refuse (or alter) the file name of *path*, or None.

    *path* should be absolute for the length check (a relative one is measured as given).
    *on_windows* defaults to whether this is Windows; elsewhere nothing is refused."""
    if not (windows() if on_windows is None else on_windows):
        return None
    path = path if isinstance(path, PurePath) else PurePath(path)
    name = path.name
    base = name.split(".")[0].rstrip(" ").upper()
    if base in RESERVED:
        return Message(
            "Files",
            QT_TRANSLATE_NOOP(
                "Files",
                "{name}: {base} is a device name Windows reserves, with any extension; choose another",
            ),
            {"name": name, "base": base},
        )
    bad = sorted({c for c in name if c in INVALID or ord(c) < 32})
    if bad:
        shown = " ".join(c if ord(c) >= 32 else f"\\x{ord(c):02x}" for c in bad)
        return Message(
            "Files",
            QT_TRANSLATE_NOOP("Files", "{name}: Windows does not allow {chars} in a file name"),
            {"name": name, "chars": shown},
        )
    if name != name.rstrip(". "):
        return Message(
            "Files",
            QT_TRANSLATE_NOOP(
                "Files", "{name}: Windows drops a trailing dot or space from a file name; remove it"
            ),
            {"name": name},
        )
    length = len(str(path))
    if length > MAX_PATH_CHARS:
        return Message(
            "Files",
            QT_TRANSLATE_NOOP(
                "Files",
                "{name}: the path is {length} characters long; on Windows it can be at most {limit} "
                "(choose a shorter folder or name)",
            ),
            {"name": name, "length": length, "limit": MAX_PATH_CHARS},
        )
    return None


class NameRefusedError(OSError):
    """Windows would refuse *path*'s name or length; :attr:`message` says why, translatably."""

    def __init__(self, path: PurePath | str, message: Message) -> None:
        self.message = message
        super().__init__(errno.EINVAL, message.english, str(path))

    def __str__(self) -> str:
        return self.message.english


def check_name(path: PurePath | str) -> None:
    """Raise :class:`NameRefusedError` if Windows would refuse *path* (see :func:`name_problem`)."""
    problem = name_problem(os.path.abspath(path))
    if problem is not None:
        raise NameRefusedError(path, problem)
