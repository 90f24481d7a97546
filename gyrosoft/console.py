"""Where a program without a console says what it has to say.

On Windows the window is a GUI program (``gyrosoft``, the ``gui-scripts`` entry point; the frozen
``gyrosoft.exe``): it opens no console window, so closing a console cannot kill a running
acquisition; but it has no stdout or stderr either (``sys.stdout is None``). The sub-commands,
``--help`` and ``--version`` belong to the console program ``gyrosoft-cli``; the window program
given one says so, in the console it was typed in when it can attach to it (the frozen
``gyrosoft.exe`` run from Command Prompt), else in a message box (pip's launcher, a shortcut).
Plain Python (ctypes); nothing here imports Qt.
"""

from __future__ import annotations

import ctypes
import sys
from collections.abc import Callable

ATTACH_PARENT_PROCESS = 0xFFFFFFFF  # (DWORD)-1: the console of the process that started this one
MB_ICONINFORMATION = 0x40
TITLE = "Gyrosoft"


def has_output() -> bool:
    """Whether print() reaches anyone: false in a Windows GUI process started without handles."""
    return sys.stdout is not None and sys.stderr is not None


def tell(
    message: str,
    platform: str = sys.platform,
    windll: object | None = None,
    open_console: Callable[[], object] | None = None,
) -> str:
    """Shows *message* where a program without a console can: the parent's console ("console"),
    a message box on Windows ("box"), or the interpreter's original stderr where there is one
    ("stderr"); returns which, or "" when nothing could show it. *windll* and *open_console*
    stand in for ctypes.windll and opening ``CONOUT$`` (tests)."""
    if platform == "win32":
        windll = windll if windll is not None else ctypes.windll  # type: ignore[attr-defined]
        if windll.kernel32.AttachConsole(ATTACH_PARENT_PROCESS):
            opener = open_console or (lambda: open("CONOUT$", "w", encoding="utf-8"))  # noqa: SIM115
            try:
                with opener() as console:  # type: ignore[attr-defined]
                    console.write(f"\n{message}\n")
                return "console"
            except OSError:
                pass
        windll.user32.MessageBoxW(None, message, TITLE, MB_ICONINFORMATION)
        return "box"
    if sys.__stderr__ is not None:
        print(message, file=sys.__stderr__)
        return "stderr"
    return ""
