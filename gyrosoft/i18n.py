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
        if not self.params:  # a sentence without fields is taken as it is, braces and all
            return self.text
        params = {k: v.english if isinstance(v, Message) else v for k, v in self.params.items()}
        return self.text.format(**params)

    def __str__(self) -> str:
        return self.english

    def to_json(self) -> dict[str, Any]:
        """What a stored result keeps: the marked text and its parameters (one that is itself a
        message as such a dict), to translate it later, and the English sentence for readers of
        the JSON."""
        params = {k: v.to_json() if isinstance(v, Message) else v for k, v in self.params.items()}
        return {"context": self.context, "text": self.text, "params": params, "message": self.english}

    @classmethod
    def from_json(cls, data: Mapping[str, Any], context: str) -> Message:
        """The inverse of :meth:`to_json`; *context* is the one of results stored before the
        JSON named it."""
        params = {
            k: cls.from_json(v, context) if isinstance(v, Mapping) and "text" in v else v
            for k, v in dict(data.get("params", {})).items()
        }
        return cls(data.get("context", context), data["text"], params)


class MessageError(Exception):
    """An error whose sentence is a :class:`Message`: ``str()`` is the English the CLI prints,
    :attr:`message` what the window translates (``gyrosoft.ui.jobs.plain_message`` does).

    Raise it with a Message, or with text marked in the subclass's :attr:`CONTEXT` and its
    fields: ``DeviceError(QT_TRANSLATE_NOOP("Device", "Cannot open {port}"), port=name)``
    (tests/test_messages.py checks that every such text is marked, in the right context)."""

    CONTEXT = "Gyrosoft"

    def __init__(self, text: str | Message, /, **params: Any) -> None:
        self.message = text if isinstance(text, Message) else Message(self.CONTEXT, text, params)
        super().__init__(self.message.english)
