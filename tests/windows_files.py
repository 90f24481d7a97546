"""Windows' file semantics on Linux, for tests: a file another program holds open.

On Windows, replacing, renaming or deleting a file that another process has open is refused:
``os.replace``, ``os.rename``, ``os.unlink`` raise ``PermissionError(13, …, winerror=32)``.
Excel opens a workbook or a CSV denying others writing too, so opening it for writing is
refused as well — by the C runtime, which says only errno 13, without a WinError. An
antivirus scanner holds a new file for a moment after it is closed: refusals that stop after a
few tries. :class:`HeldOpen` patches the calls the program uses (``os.replace``, ``os.rename``,
``os.unlink``, ``os.remove``, ``os.open``, ``open``/``io.open``, ``Path.unlink``,
``Path.replace``, ``Path.rename``, ``shutil.move``) to behave so for the paths it is told about,
and records what it refused.
"""

from __future__ import annotations

import builtins
import io
import os
import shutil
from pathlib import Path

import pytest

from gyrosoft.files import in_use

SHARING_VIOLATION = 32
IN_USE_TEXT = "The process cannot access the file because it is being used by another process"
WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_APPEND | os.O_TRUNC


def _key(path) -> str:
    return os.path.abspath(os.fspath(path))


class HeldOpen:
    def __init__(self) -> None:
        self.excel: set[str] = set()  # held as Excel holds a file: no writing, renaming, deleting
        self.held: set[str] = set()  # held by a program that lets others write (no renaming, deleting)
        self.scans: dict[str, int] = {}  # a scanner's refusals still to come, per path
        self.write_scans: dict[str, int] = {}  # the same, of opening for writing (a scanner denying it)
        self.refused: list[tuple[str, str]] = []  # (operation, path), in order

    def hold_as_excel(self, path) -> None:
        self.excel.add(_key(path))

    def hold(self, path) -> None:
        self.held.add(_key(path))

    def scan(self, path, refusals: int, writes: bool = False) -> None:
        """A scanner holding *path* for its next *refusals* renames or deletes (or, with
        *writes*, openings for writing)."""
        (self.write_scans if writes else self.scans)[_key(path)] = refusals

    def release(self, path) -> None:
        self.excel.discard(_key(path))
        self.held.discard(_key(path))
        self.scans.pop(_key(path), None)
        self.write_scans.pop(_key(path), None)

    def check_change(self, operation: str, *paths) -> None:
        """Refuse renaming or deleting a held path, as Windows does (WinError 32)."""
        for path in paths:
            key = _key(path)
            if key in self.excel or key in self.held or self.scans.get(key, 0) > 0:
                if self.scans.get(key, 0) > 0:
                    self.scans[key] -= 1
                self.refused.append((operation, key))
                exc = PermissionError(13, IN_USE_TEXT, os.fspath(path))
                exc.winerror = SHARING_VIOLATION
                raise exc

    def check_write(self, operation: str, path) -> None:
        """Refuse opening a file Excel holds for writing, as the C runtime does (errno 13 only)."""
        if isinstance(path, int):
            return
        key = _key(path)
        if key in self.excel or self.write_scans.get(key, 0) > 0:
            if self.write_scans.get(key, 0) > 0:
                self.write_scans[key] -= 1
            self.refused.append((operation, key))
            raise PermissionError(13, "Permission denied", os.fspath(path))


@pytest.fixture(name="held_open")
def held_open_fixture(monkeypatch) -> HeldOpen:
    """Windows' refusals for the files the test says are held open (and none other)."""
    return install(monkeypatch)


def install(monkeypatch: pytest.MonkeyPatch) -> HeldOpen:
    """Patch the file calls through *monkeypatch* (a fixture's, or one a child process makes)."""
    state = HeldOpen()
    monkeypatch.setattr(in_use, "PROBE", True)  # the check before the work, as on Windows
    os_replace, os_rename, os_unlink, os_open = os.replace, os.rename, os.unlink, os.open
    real_open = builtins.open

    def replace(src, dst, **kw):
        state.check_change("replace", src, dst)
        return os_replace(src, dst, **kw)

    def rename(src, dst, **kw):
        state.check_change("rename", src, dst)
        return os_rename(src, dst, **kw)

    def unlink(path, **kw):
        state.check_change("unlink", path)
        return os_unlink(path, **kw)

    def low_open(path, flags, mode=0o777, **kw):
        if flags & WRITE_FLAGS:
            state.check_write("os.open", path)
        return os_open(path, flags, mode, **kw)

    def open_(file, mode="r", *args, **kw):
        if any(c in mode for c in "wax+"):
            state.check_write("open", file)
        return real_open(file, mode, *args, **kw)

    def path_unlink(self, missing_ok=False):
        state.check_change("Path.unlink", self)
        try:
            os_unlink(self)
        except FileNotFoundError:
            if not missing_ok:
                raise

    def path_replace(self, target):
        state.check_change("Path.replace", self, target)
        os_replace(self, target)
        return type(self)(target)

    def path_rename(self, target):
        state.check_change("Path.rename", self, target)
        os_rename(self, target)
        return type(self)(target)

    shutil_move = shutil.move

    def move(src, dst, *args, **kw):
        state.check_change("shutil.move", src, dst)
        return shutil_move(src, dst, *args, **kw)

    monkeypatch.setattr(os, "replace", replace)
    monkeypatch.setattr(os, "rename", rename)
    monkeypatch.setattr(os, "unlink", unlink)
    monkeypatch.setattr(os, "remove", unlink)
    monkeypatch.setattr(os, "open", low_open)
    monkeypatch.setattr(builtins, "open", open_)
    monkeypatch.setattr(io, "open", open_)
    monkeypatch.setattr(Path, "unlink", path_unlink)
    monkeypatch.setattr(Path, "replace", path_replace)
    monkeypatch.setattr(Path, "rename", path_rename)
    monkeypatch.setattr(shutil, "move", move)
    return state
