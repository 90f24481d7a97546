"""The user's Documents folder, where Gyrosoft keeps sessions on Windows.

Per-user application folders are no place for a lab's recordings on Windows: the Microsoft
Store's Python redirects writes under ``%LOCALAPPDATA%`` (and ``%APPDATA%``) into its package's
own folder, invisible in Explorer under the path the program shows and wiped when the app is
reset or removed. Documents is where the user looks, is backed up, and may be redirected (to
OneDrive, to a network home): Windows is asked for it (``SHGetKnownFolderPath``), and
``%USERPROFILE%\\Documents`` is used if it cannot answer.
"""

from __future__ import annotations

import ctypes
import os
import sys
import uuid
from pathlib import Path

FOLDERID_DOCUMENTS = uuid.UUID("FDD39AD0-238F-46AF-ADB4-6C85480369C7")


def documents_folder() -> Path:
    """The user's Documents folder (on other systems than Windows, ``~/Documents``)."""
    if sys.platform == "win32":
        known = _known_folder(FOLDERID_DOCUMENTS)
        if known:
            return Path(known)
        return Path(os.environ.get("USERPROFILE", str(Path.home()))) / "Documents"
    return Path.home() / "Documents"


class _GUID(ctypes.Structure):
    _fields_ = [
        ("data1", ctypes.c_uint32),
        ("data2", ctypes.c_uint16),
        ("data3", ctypes.c_uint16),
        ("data4", ctypes.c_ubyte * 8),
    ]


def _known_folder(folder: uuid.UUID) -> str | None:
    """SHGetKnownFolderPath (Windows only); None when Windows cannot say."""
    try:
        shell32, ole32 = ctypes.WinDLL("shell32"), ctypes.WinDLL("ole32")
    except (AttributeError, OSError):  # not Windows
        return None
    fields = folder.fields
    guid = _GUID(fields[0], fields[1], fields[2], (ctypes.c_ubyte * 8)(*folder.bytes[8:]))
    found = ctypes.c_wchar_p()
    if shell32.SHGetKnownFolderPath(ctypes.byref(guid), 0, None, ctypes.byref(found)) != 0:
        return None
    try:
        return found.value
    finally:
        ole32.CoTaskMemFree(found)
