"""Whether a file can be written where the user asks, checked before the work that fills it.

A recording must not be lost at its end because its file cannot be written: ``record`` checks
its output before it starts, with the same sentences an export gives when the write itself fails.
The check writes and removes one empty hidden file in the folder, the surest test of a read-only
folder (or medium) on every system; it also measures the name against the folder's limit,
refuses on Windows the names Windows refuses (:mod:`gyrosoft.files.names`) and a file another
program holds open (:mod:`gyrosoft.files.in_use`).
"""

from __future__ import annotations

import errno
import os
import secrets
from pathlib import Path

from gyrosoft.files.in_use import FileInUseError, check_not_in_use
from gyrosoft.files.names import name_problem
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message, MessageError

DEFAULT_NAME_MAX = 255  # bytes (POSIX file systems) or UTF-16 units (NTFS): the common limit
CANNOT_WRITE = QT_TRANSLATE_NOOP("Export", "{file}: cannot be written: {reason}")


class OutputError(MessageError):
    """The file cannot be written there; the message names the file and the reason."""

    CONTEXT = "Export"


def reason(exc: OSError) -> str:
    """The user's words for why a file could not be written, in English."""
    return reason_message(exc).english


def reason_message(exc: OSError) -> Message:
    """The same, translatable (the system's own words, untranslated, for a cause not listed)."""
    words = {
        errno.ENOSPC: QT_TRANSLATE_NOOP("Export", "the disk is full"),
        errno.EFBIG: QT_TRANSLATE_NOOP(
            "Export", "the disk is full (or the file grew past the largest the system allows)"
        ),
        errno.EROFS: QT_TRANSLATE_NOOP("Export", "the folder is on a read-only medium"),
        errno.EACCES: QT_TRANSLATE_NOOP("Export", "no permission to write in that folder"),
        errno.EPERM: QT_TRANSLATE_NOOP("Export", "no permission to write in that folder"),
        errno.ENAMETOOLONG: QT_TRANSLATE_NOOP("Export", "the file name is too long"),
        errno.EISDIR: QT_TRANSLATE_NOOP("Export", "that is a folder, not a file"),
        errno.ENOENT: QT_TRANSLATE_NOOP("Export", "the folder does not exist"),
        errno.EDQUOT: QT_TRANSLATE_NOOP("Export", "the disk quota is used up"),
    }
    return Message("Export", words.get(exc.errno or 0, exc.strerror or str(exc)))


def name_max(folder: Path) -> int:
    """The longest file name the folder takes (POSIX asks the file system; elsewhere 255)."""
    try:
        return int(os.pathconf(folder, "PC_NAME_MAX"))
    except (AttributeError, ValueError, OSError):
        return DEFAULT_NAME_MAX


def check_output(path: Path) -> None:
    """Raise :class:`OutputError` unless a file can be written at *path*: its folder exists and
    takes files, the name fits, and *path* is not a folder."""
    path = Path(path)
    problem = name_problem(os.path.abspath(path))
    if problem is not None:
        raise OutputError(problem)
    folder = path.parent if str(path.parent) else Path(".")
    try:
        folder_there = folder.is_dir()
    except OSError as exc:  # a folder name too long, or a file in the way
        raise OutputError(CANNOT_WRITE, file=path, reason=reason_message(exc)) from None
    if not folder_there:
        raise OutputError(
            QT_TRANSLATE_NOOP("Export", "{file}: the folder {folder} does not exist"),
            file=path,
            folder=folder,
        )
    limit = name_max(folder)
    size = len(path.name.encode("utf-8")) if os.name == "posix" else len(path.name)
    if size > limit:
        raise OutputError(
            QT_TRANSLATE_NOOP(
                "Export", "{file}…: the file name is too long ({size} characters; at most {limit})"
            ),
            file=path.name[:40],
            size=size,
            limit=limit,
        )
    if path.is_dir():
        raise OutputError(QT_TRANSLATE_NOOP("Export", "{file}: that is a folder, not a file"), file=path)
    try:
        check_not_in_use(path)
    except FileInUseError as exc:
        raise OutputError(exc.message) from None
    probe = folder / f".gyrosoft-write-check.{secrets.token_hex(4)}"
    try:
        fd = os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
    except OSError as exc:
        raise OutputError(CANNOT_WRITE, file=path, reason=reason_message(exc)) from None
    os.close(fd)
    os.unlink(probe)
