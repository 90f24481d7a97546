"""Where a session file lives: the URI SQLite opens it by, and whether the drive is remote.

SQLite's URI rules: ``file:`` then the path with forward slashes and ``%``, ``?`` and ``#``
percent-encoded; the authority must be empty, so a Windows UNC path ``\\\\server\\share\\x.gyro``
(and a mapped drive, which ``resolve()`` turns into one) is ``file:////server/share/x.gyro`` and
a drive path ``file:///C:/x.gyro`` — ``Path.as_uri()`` gives ``file://server/…``, which SQLite
refuses ("invalid uri authority").

SQLite's write-ahead log needs shared memory between its users, which a network file system
does not give: on a remote drive a session uses a rollback journal instead (one writer at a
time; readers wait for a commit). A drive is remote when it is a UNC path or
``GetDriveTypeW`` says ``DRIVE_REMOTE`` (Windows), or when /proc/mounts puts it on nfs, cifs
or smb (Linux); where neither can be asked, it is taken as local.
"""

from __future__ import annotations

import ctypes
import os
import sys
from collections.abc import Callable
from pathlib import Path, PurePath, PurePosixPath, PureWindowsPath

DRIVE_REMOTE = 4  # GetDriveTypeW's answer for a network drive
REMOTE_FILE_SYSTEMS = frozenset({"nfs", "nfs4", "cifs", "smb3", "smbfs", "smb"})
MOUNTS = Path("/proc/mounts")


def sqlite_uri(path: PurePath) -> str:
    """The ``file:`` URI of the absolute *path* (a PureWindowsPath for Windows' forms)."""
    if isinstance(path, PureWindowsPath):
        text = str(path)
        if text.startswith("\\\\?\\UNC\\"):  # the long-path forms of UNC and drive paths
            text = "\\\\" + text[8:]
        elif text.startswith("\\\\?\\"):
            text = text[4:]
        text = text.replace("\\", "/")
    else:
        text = str(path)
    text = text.replace("%", "%25").replace("?", "%3f").replace("#", "%23")
    return "file://" + ("" if text.startswith("/") else "/") + text


def is_remote(path: Path) -> bool:
    """Whether *path* (absolute) is on a network drive."""
    if sys.platform == "win32":
        return windows_remote(PureWindowsPath(path), _drive_type)
    try:
        mounts = MOUNTS.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return False  # not Linux (or no /proc): taken as local
    return posix_remote(PurePosixPath(path), mounts)


def windows_remote(path: PureWindowsPath, drive_type: Callable[[str], int]) -> bool:
    """UNC paths are remote; a drive letter is if Windows says ``DRIVE_REMOTE`` for its root."""
    text = str(path)
    if text.startswith("\\\\?\\UNC\\"):
        return True
    if text.startswith("\\\\?\\"):
        path = PureWindowsPath(text[4:])
    if path.drive.startswith("\\\\"):
        return True
    return bool(path.drive) and drive_type(path.drive + "\\") == DRIVE_REMOTE


def posix_remote(path: PurePosixPath, mounts: str) -> bool:
    """Whether the mount holding *path* (its longest mount point) is a network file system."""
    best, fstype = "", ""
    for line in mounts.splitlines():
        fields = line.split()
        if len(fields) < 3:
            continue
        point = fields[1].replace("\\040", " ")
        inside = str(path) == point or str(path).startswith(point.rstrip("/") + "/")
        if inside and len(point) > len(best):
            best, fstype = point, fields[2]
    return fstype in REMOTE_FILE_SYSTEMS


def _drive_type(root: str) -> int:
    """GetDriveTypeW (Windows only: kernel32)."""
    return int(ctypes.windll.kernel32.GetDriveTypeW(root))


def journal_mode(path: Path) -> str:
    """SQLite's journal mode for a session at *path*: ``wal``, or ``delete`` on a network drive."""
    return "delete" if is_remote(Path(os.path.abspath(path))) else "wal"
