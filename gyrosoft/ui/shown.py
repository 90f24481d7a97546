"""Names and units as the window shows them in the interface's language.

What is stored stays as it is — a channel's name and unit in the settings and the files, the
device's description in every recording's metadata, the CLI's Latin units — and only the text
on screen is translated: a Ukrainian window writes ``Температура, °C``, ``AT-1104, В`` and
``Симулятор (зерно 42)``. Units go symbol by symbol through the report's table
(:mod:`gyrosoft.report.units`), so the window and the report write them alike.
"""

from __future__ import annotations

import re

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QDoubleSpinBox, QSpinBox, QWidget

from gyrosoft.channels import ChannelSpec
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.report.units import SYMBOLS, unit
from gyrosoft.ui.language import fill

# The default channel names (gyrosoft.channels.default_channels) the window translates; a name
# the operator typed is shown as typed.
TEMPERATURE = QT_TRANSLATE_NOOP("Channels", "Temperature")
_NUMBERED = re.compile(r"Channel (\d+)")

# The devices' descriptions (the simulator's, a serial board's, a replay's), pattern and text.
_DEVICES = (
    (re.compile(r"Simulator \(seed (\d+)\)"), QT_TRANSLATE_NOOP("Devices", "Simulator (seed {0})")),
    (
        re.compile(r"Serial device on (.+) \(listen-only\)"),
        QT_TRANSLATE_NOOP("Devices", "Serial device on {0} (listen-only)"),
    ),
    (re.compile(r"Replay of (.+)"), QT_TRANSLATE_NOOP("Devices", "Replay of {0}")),
    (re.compile(r"(.+) on (\S+)"), QT_TRANSLATE_NOOP("Devices", "{0} on {1}")),
)


# A spin box's suffix that is a unit (" s", " V/g", " Hz"): its symbols are known ones, or g.
_UNIT_SUFFIX = re.compile(r" ?[A-Za-zµ°/·√²³%Ω\d]+")
_LATIN = "latin_suffix"


def _report(text: str) -> str:
    return QCoreApplication.translate("Report", text)


def shown_unit(text: str) -> str:
    """A unit (``V``, ``V/g``, ``Hz``, ``s``) in the language's symbols (``В``, ``В/g`` …)."""
    return unit(_report, text)


def shown_name(name: str) -> str:
    """A channel's name, translated when it is one of the defaults."""
    if name == TEMPERATURE:
        return QCoreApplication.translate("Channels", TEMPERATURE)
    numbered = _NUMBERED.fullmatch(name)
    if numbered:
        return fill(QCoreApplication.translate("Channels", "Channel {0}"), int(numbered[1]))
    return name


def shown_label(spec: ChannelSpec) -> str:
    """``name, unit`` as the window labels a channel (the table's header, the plots, the readout)."""
    name = shown_name(spec.name)
    return f"{name}, {shown_unit(spec.unit)}" if spec.unit else name


def shown_device(description: str) -> str:
    """A device's description (English in the recording's metadata) in the interface's language."""
    for pattern, text in _DEVICES:
        found = pattern.fullmatch(description)
        if found:
            return QCoreApplication.translate("Devices", text).format(*found.groups())
    return description


def _is_unit(suffix: str) -> bool:
    words = re.findall(r"[A-Za-zµ]+", suffix)
    return bool(_UNIT_SUFFIX.fullmatch(suffix)) and all(w in SYMBOLS or w == "g" for w in words)


def show_suffixes(root: QWidget) -> None:
    """The unit suffixes of *root*'s spin boxes (``5,0 с``, ``20,0 Гц``) in the language's symbols.
    The Latin suffix the code gave is kept on the box, so that every switch starts from it; a
    suffix that is a word (translated with ``tr``) is left to the switch."""
    for box in root.findChildren(QSpinBox) + root.findChildren(QDoubleSpinBox):
        latin = box.property(_LATIN)
        if latin is None:
            latin = box.suffix()
            if not _is_unit(latin.strip()):
                continue
            box.setProperty(_LATIN, latin)
        box.setSuffix(latin.replace(latin.strip(), shown_unit(latin.strip())))
