"""Numbers and messages as the noise tab shows them.

Figures get a fixed number of significant digits (never SI prefixes that change with the
value); a missing one (NaN, None) is a dash. Problems from the numeric core are translated in
their own context and then filled in, as :mod:`gyrosoft.analysis.noise.problems` asks.
"""

from __future__ import annotations

import math

from gyrosoft.i18n import Message
from gyrosoft.ui.jobs import plain_message
from gyrosoft.ui.language import localized, translated

DASH = "—"


def fmt(value: float | int | None, digits: int = 5) -> str:
    if value is None:
        return DASH
    if isinstance(value, int):
        return localized(f"{value:,}").replace(",", " ")
    v = float(value)
    if not math.isfinite(v):
        return DASH
    return localized(f"{v:.{digits}g}")


def pm(value: float, stderr: float, digits: int = 4) -> str:
    """ "value ± standard error" (the error to 2 digits), or the value alone without one."""
    if not math.isfinite(stderr):
        return fmt(value, digits)
    return f"{fmt(value, digits)} ± {fmt(stderr, 2)}"


def count(n: int) -> str:
    return fmt(int(n))


def problem_text(problem: Message) -> str:
    return translated(problem)


def error_text(exc: BaseException) -> str:
    """The sentence the job runner shows: a noise problem translated, anything else plain."""
    return plain_message(exc)
