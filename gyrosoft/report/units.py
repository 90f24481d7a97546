"""Units as the reader's language writes them: a Ukrainian or Russian text writes В, мВ, Гц, с and
м/с², not V, mV, Hz, s and m/s² (g stays g, °C and % stay as they are).

A unit is written symbol by symbol: each symbol it is made of (``V`` in ``V/√Hz``) is marked in
the context ``Report`` and goes through the report's translator, the rest (``/``, ``·``, ``√``,
``²``, digits) stays.
"""

from __future__ import annotations

import re

from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.report.document import Translate

#: The symbols units are made of (SI symbols, and the manual's mg); g, °C and % are the same in
#: every language the report speaks.
SYMBOLS = {
    "V": QT_TRANSLATE_NOOP("Report", "V"),
    "mV": QT_TRANSLATE_NOOP("Report", "mV"),
    "µV": QT_TRANSLATE_NOOP("Report", "µV"),
    "A": QT_TRANSLATE_NOOP("Report", "A"),
    "mA": QT_TRANSLATE_NOOP("Report", "mA"),
    "Hz": QT_TRANSLATE_NOOP("Report", "Hz"),
    "s": QT_TRANSLATE_NOOP("Report", "s"),
    "ms": QT_TRANSLATE_NOOP("Report", "ms"),
    "m": QT_TRANSLATE_NOOP("Report", "m"),
    "mg": QT_TRANSLATE_NOOP("Report", "mg"),
    "dB": QT_TRANSLATE_NOOP("Report", "dB"),
    "rad": QT_TRANSLATE_NOOP("Report", "rad"),
}
_SYMBOL = re.compile(r"[A-Za-zµ]+")


def unit(tr: Translate, text: str) -> str:
    """*text*, a unit such as ``V/√Hz`` or ``m/s²``, in the reader's symbols (one the report does
    not know is left as it is)."""
    return _SYMBOL.sub(lambda m: tr(SYMBOLS[m[0]]) if m[0] in SYMBOLS else m[0], text)


def quantity(tr: Translate, number: str, text: str) -> str:
    """A number written with its unit: ``3.9 mg``, ``151.2 Гц``."""
    return f"{number} {unit(tr, text)}"
