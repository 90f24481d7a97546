"""Marking user-visible strings for translation outside the Qt layer.

The non-Qt packages may not import Qt, yet their messages (validation errors, for example) reach
the user through the GUI. They mark a message with :func:`QT_TRANSLATE_NOOP`, which Qt's
``lupdate`` recognises by name, and the GUI passes the marked text through
``QCoreApplication.translate`` with the same context before showing it. The CLI shows the
English text as it is. The context must be a string literal (``QT_TRANSLATE_NOOP("Noise", …)``,
not a constant's name): lupdate reads the source, it does not run it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:
    """Return *text* unchanged; lupdate extracts (*context*, *text*) for translators."""
    return text


@dataclass(frozen=True)
class Message:
    """A sentence for the user, kept translatable: the marked English *text* with ``{name}``
    fields and their *params*. The window translates *text* in *context* and then formats it (a
    parameter that is itself a Message is translated first); the CLI and the JSON use
    :attr:`english`."""

    context: str
    text: str
    params: Mapping[str, Any] = field(default_factory=dict)

    @property
    def english(self) -> str:
        return self.text.format(**self.params)

    def __str__(self) -> str:
        return self.english
