"""Writing a file so that it is either complete under its final name or not there at all.

The work in progress is a hidden ``.NAME.XXXXXXXX.partial.EXT`` file beside the target. An export
killed outright (SIGKILL, a power cut) leaves one behind; the next export into that folder
removes such leftovers, and only those nobody is writing: on POSIX a writer holds an advisory
lock on its partial file while it works, on Windows an open file cannot be deleted.

A name Windows refuses (or a path too long for it) is refused before the work too, and a
target another program holds open (Excel, after "open when done") is refused before the
work, the final replace is retried while a scanner holds it briefly, and the partial file is
removed on every way out (see :mod:`gyrosoft.files.in_use`).
"""

from __future__ import annotations

import contextlib
import os
import re
import secrets
from collections.abc import Iterator
from pathlib import Path

from gyrosoft.files import in_use
from gyrosoft.files.names import check_name
from gyrosoft.storage.filelock import FileLock

STEM_KEPT = 64  # characters of the name kept in the partial file's name (a long name must still fit)
_PARTIAL = re.compile(r"^\..*\.[0-9a-f]{8}\.partial(\.[A-Za-z0-9]+)?$")


def partial_name(path: Path) -> Path:
    return path.with_name(f".{path.stem[:STEM_KEPT]}.{secrets.token_hex(4)}.partial{path.suffix}")


@contextlib.contextmanager
def atomic_output(path: Path) -> Iterator[Path]:
    """Yield a temporary path beside *path*; on success it replaces *path*, on error it is removed.

    The temporary file lives in the same folder so that the final rename is atomic, and it is
    flushed to disk first so that a crash right after the rename cannot leave a truncated file.
    Its name keeps the extension, for writers that choose the format by it; it is created empty,
    with the user's usual permissions, before the writer opens it.
    """
    path = Path(path)
    check_name(path)
    in_use.check_not_in_use(path)
    remove_stale_partials(path.parent)
    tmp = partial_name(path)
    tmp.open("xb").close()
    lock = FileLock(tmp)
    if os.name == "posix":  # advisory: it never blocks the writer's own handles
        lock.acquire()
    try:
        yield tmp
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        in_use.replace(tmp, path)
        _fsync_folder(path.parent)
    except BaseException:
        lock.release(remove=False)  # first: Windows deletes no file that is open
        in_use.remove(tmp)
        raise
    finally:
        lock.release(remove=False)


def remove_stale_partials(folder: Path) -> list[Path]:
    """Delete the partial files of exports that were killed (nobody writes them any more)."""
    removed = []
    try:
        candidates = [p for p in Path(folder).iterdir() if _PARTIAL.match(p.name) and p.is_file()]
    except OSError:
        return removed
    for candidate in candidates:
        if os.name == "posix":
            lock = FileLock(candidate)
            if not lock.acquire():
                continue  # an export in progress
            try:
                candidate.unlink()
            except OSError:
                continue
            finally:
                lock.release(remove=False)
        else:
            try:
                candidate.unlink()  # refused while its writer has it open
            except OSError:
                continue
        removed.append(candidate)
    return removed


def _fsync_folder(folder: Path) -> None:
    """Make the rename itself durable (POSIX); Windows cannot open a folder for this."""
    if os.name != "posix":
        return
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
