"""An advisory lock on a file, held by the process that writes a recording.

It tells a process that opens a session whether a recording marked "recording" is still being
written by someone alive (the lock is held) or was left by a crash (the lock is free: the
operating system releases it when a process dies, however it dies). Windows releases a dead
process's locks only after a while, so a reader that finds a lock held also asks whether the
process that wrote the recording is alive (:func:`process_alive`).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
from pathlib import Path

if os.name == "nt":
    import msvcrt

    PROCESS_QUERY_LIMITED_INFORMATION = 0x1000
    STILL_ACTIVE = 259
    ERROR_ACCESS_DENIED = 5

    def _lock(fd: int) -> bool:
        try:
            msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)
        except OSError:
            return False
        return True

    def _unlock(fd: int) -> None:
        msvcrt.locking(fd, msvcrt.LK_UNLCK, 1)

    def process_alive(pid: int) -> bool:
        """Whether process *pid* runs on this machine (one we may not query runs too)."""
        kernel32 = ctypes.WinDLL("kernel32", use_last_error=True)
        handle = kernel32.OpenProcess(PROCESS_QUERY_LIMITED_INFORMATION, False, pid)
        if not handle:
            return ctypes.get_last_error() == ERROR_ACCESS_DENIED
        try:
            code = ctypes.c_ulong()
            if not kernel32.GetExitCodeProcess(handle, ctypes.byref(code)):
                return True
            return code.value == STILL_ACTIVE
        finally:
            kernel32.CloseHandle(handle)

else:
    import fcntl

    def _lock(fd: int) -> bool:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            return False
        return True

    def _unlock(fd: int) -> None:
        fcntl.flock(fd, fcntl.LOCK_UN)

    def process_alive(pid: int) -> bool:
        """Whether process *pid* runs on this machine (one we may not signal runs too)."""
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return False
        except PermissionError:
            return True
        return True


class FileLock:
    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self._fd: int | None = None

    def acquire(self, create: bool = True) -> bool:
        """Take the lock without waiting; False if another process holds it (or, without
        *create*, if there is no lock file)."""
        try:
            fd = os.open(self.path, os.O_RDWR | (os.O_CREAT if create else 0), 0o644)
        except FileNotFoundError:
            if create:
                raise
            return False
        if not _lock(fd):
            os.close(fd)
            return False
        self._fd = fd
        return True

    def release(self, remove: bool = True) -> None:
        if self._fd is None:
            return
        _unlock(self._fd)
        os.close(self._fd)
        self._fd = None
        if remove:  # after closing: Windows will not delete an open file
            with contextlib.suppress(OSError):
                self.path.unlink()
