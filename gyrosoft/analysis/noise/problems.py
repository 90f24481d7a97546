"""Why a noise analysis could not give a result (or what it left out), as messages.

A problem is a :class:`gyrosoft.i18n.Message` of the context ``Noise``: the window translates
it, the CLI prints its English, results store its :meth:`~gyrosoft.i18n.Message.to_json`.
"""

from __future__ import annotations

from typing import Any

from gyrosoft.i18n import Message, MessageError

CONTEXT = "Noise"


def problem(text: str, /, **params: Any) -> Message:
    """A message of the noise context (*text* already marked with QT_TRANSLATE_NOOP)."""
    return Message(CONTEXT, text, params)


def problem_from_json(data: dict[str, Any]) -> Message:
    """A stored problem (results stored before the JSON named a context are of ``Noise``)."""
    return Message.from_json(data, CONTEXT)


class NoiseError(MessageError, ValueError):
    """Input that cannot give the result asked for (too short, constant, not finite …)."""

    CONTEXT = CONTEXT
