"""Switching a built window to another language in place, session and acquisition untouched.

Some 800 strings are set once by the constructors of some 40 widgets; a hand-written
``retranslate()`` beside every constructor would repeat each of them and drift. Instead the
switch reads the catalogue of every (context, source) pair from the translators' source
(``gyrosoft_uk.ts``, shipped beside the ``.qm``), notes what each pair reads as in the language
being left, installs the new language and replaces every fixed text of the window (labels,
buttons, titles, tooltips, placeholders, combo-box items, tab titles, table headers, menus,
actions, plot axis labels and titles) that reads as one of them by that pair's new translation.

A text filled in with values ("Recorded: 1 024") matches no pair; its owner writes it again
with the new translation the next time it changes, and the window and tabs rewrite theirs at
once through their ``retranslate()`` methods.
"""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from collections.abc import Callable

import pyqtgraph as pg
from PySide6.QtCore import QCoreApplication, QObject
from PySide6.QtGui import QAction
from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractItemView,
    QAbstractSpinBox,
    QComboBox,
    QDoubleSpinBox,
    QGroupBox,
    QLabel,
    QLineEdit,
    QListWidget,
    QMenu,
    QPlainTextEdit,
    QSpinBox,
    QTableWidget,
    QTabWidget,
    QWidget,
)

from gyrosoft.ui.language import translations_folder

Pair = tuple[str, str]


@functools.cache
def catalogue() -> tuple[Pair, ...]:
    """Every (context, source) the translators see, from the Ukrainian source file (the
    languages share one set of sources). A build that left the .ts out (it must ship beside the
    .qm) gets none: the switch then rewrites only what the ``retranslate()`` methods write."""
    try:
        with (translations_folder() / "gyrosoft_uk.ts").open("rb") as f:
            root = ET.parse(f).getroot()
    except (OSError, ET.ParseError):
        return ()
    pairs = []
    for context in root.iter("context"):
        name = context.findtext("name") or ""
        pairs.extend((name, m.findtext("source") or "") for m in context.iter("message"))
    return tuple(pairs)


def current_texts() -> dict[str, Pair]:
    """What each pair reads as now, mapped back to the pair (the first pair wins a tie)."""
    reverse: dict[str, Pair] = {}
    for context, source in catalogue():
        reverse.setdefault(QCoreApplication.translate(context, source), (context, source))
    return reverse


def switch(window: QWidget, install: Callable[[], object]) -> object:
    """Run *install* (which changes the application's translators) and carry *window*'s fixed
    texts over to the new language; returns what *install* returned."""
    old = current_texts()
    result = install()

    def new(text: str) -> str | None:
        bold = text.startswith("<b>") and text.endswith("</b>")  # figure titles are set in bold
        pair = old.get(text[3:-4] if bold else text)
        if pair is None:
            return None
        again = QCoreApplication.translate(*pair)
        again = f"<b>{again}</b>" if bold else again
        return again if again != text else None

    for obj in [window, *window.findChildren(QObject)]:
        _carry(obj, new)
    return result


def _set(get: Callable[[], str], put: Callable[[str], object], new: Callable[[str], str | None]) -> None:
    text = get()
    if text:
        changed = new(text)
        if changed is not None:
            put(changed)


def _carry(obj: QObject, new: Callable[[str], str | None]) -> None:
    if isinstance(obj, QAction):
        _set(obj.text, obj.setText, new)
        _set(obj.toolTip, obj.setToolTip, new)
        _set(obj.iconText, obj.setIconText, new)
        return
    if not isinstance(obj, QWidget):
        return
    _set(obj.toolTip, obj.setToolTip, new)
    _set(obj.windowTitle, obj.setWindowTitle, new)
    _set(obj.statusTip, obj.setStatusTip, new)
    if isinstance(obj, (QLabel, QAbstractButton)):
        _set(obj.text, obj.setText, new)
    if isinstance(obj, QGroupBox):
        _set(obj.title, obj.setTitle, new)
    if isinstance(obj, QMenu):
        _set(obj.title, obj.setTitle, new)
    if isinstance(obj, (QLineEdit, QPlainTextEdit)):
        _set(obj.placeholderText, obj.setPlaceholderText, new)
    if isinstance(obj, (QSpinBox, QDoubleSpinBox)):
        _set(obj.suffix, obj.setSuffix, new)
        _set(obj.prefix, obj.setPrefix, new)
    if isinstance(obj, QAbstractSpinBox):
        _set(obj.specialValueText, obj.setSpecialValueText, new)
    if isinstance(obj, QComboBox):
        for i in range(obj.count()):
            _set(lambda i=i: obj.itemText(i), lambda t, i=i: obj.setItemText(i, t), new)
    if isinstance(obj, QTabWidget):
        for i in range(obj.count()):
            _set(lambda i=i: obj.tabText(i), lambda t, i=i: obj.setTabText(i, t), new)
            _set(lambda i=i: obj.tabToolTip(i), lambda t, i=i: obj.setTabToolTip(i, t), new)
    if isinstance(obj, QTableWidget):
        _table_widget(obj, new)
    if isinstance(obj, QListWidget):
        for i in range(obj.count()):
            item = obj.item(i)
            _set(item.text, item.setText, new)
    if isinstance(obj, QAbstractItemView) and not isinstance(obj, (QTableWidget, QListWidget)):
        model = obj.model()
        retranslate = getattr(model, "retranslate", None)
        if callable(retranslate):
            retranslate()
    if isinstance(obj, pg.GraphicsView):
        _plots(obj, new)


def _table_widget(table: QTableWidget, new: Callable[[str], str | None]) -> None:
    for c in range(table.columnCount()):
        item = table.horizontalHeaderItem(c)
        if item is not None:
            _set(item.text, item.setText, new)
    for r in range(table.rowCount()):
        item = table.verticalHeaderItem(r)
        if item is not None:
            _set(item.text, item.setText, new)
        for c in range(table.columnCount()):
            item = table.item(r, c)
            if item is not None:
                _set(item.text, item.setText, new)
                _set(item.toolTip, item.setToolTip, new)


def _plots(view: pg.GraphicsView, new: Callable[[str], str | None]) -> None:
    """Axis labels, plot titles and legend entries of a pyqtgraph view."""
    scene = view.scene()
    if scene is None:
        return
    for item in scene.items():
        if isinstance(item, pg.AxisItem):
            changed = new(item.labelText) if item.labelText else None
            if changed is not None:
                item.setLabel(changed, units=item.labelUnits or None, unitPrefix=item.labelUnitPrefix or None)
        elif isinstance(item, pg.LabelItem):
            _set(lambda item=item: item.text, item.setText, new)
