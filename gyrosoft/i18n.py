"""Marking user-visible strings for translation outside the Qt layer.

The non-Qt packages may not import Qt, yet their messages (validation errors, for example) reach
the user through the GUI. They mark a message with :func:`QT_TRANSLATE_NOOP`, which Qt's
``lupdate`` recognises by name, and the GUI passes the marked text through
``QCoreApplication.translate`` with the same context before showing it. The CLI shows the
English text as it is.
"""


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:
    """Return *text* unchanged; lupdate extracts (*context*, *text*) for translators."""
    return text
