"""Every visible string has its Ukrainian and Russian translation, with the same placeholders.

The .ts sources must hold exactly what pyside6-lupdate extracts from the code today (a string
added without running it fails here), every message of both must be translated, and a
translation must keep every ``{0}``/``{name:g}`` field, Qt ``%1``/``%n`` argument and HTML tag
of its source. Text handed to a widget without going through tr() fails the last test.
"""

from __future__ import annotations

import ast
import re
import string
import subprocess
import sys
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TS = {lang: ROOT / "resources" / "translations" / f"gyrosoft_{lang}.ts" for lang in ("uk", "ru")}
LUPDATE = Path(sys.executable).with_name("pyside6-lupdate")


def messages(path: Path) -> list[tuple[str, str, ET.Element]]:
    root = ET.parse(path).getroot()
    return [
        (context.findtext("name") or "", m.findtext("source") or "", m.find("translation"))
        for context in root.iter("context")
        for m in context.iter("message")
    ]


def placeholders(text: str) -> Counter:
    """The ``str.format`` fields (name, conversion and format spec), Qt's %1 … %n, HTML tags."""
    found: Counter = Counter()
    for _literal, name, spec, conversion in string.Formatter().parse(text):
        if name is not None:
            found[f"{{{name}!{conversion}:{spec}}}"] += 1
    found.update(re.findall(r"%(?:\d+|n)", text))
    found.update(re.findall(r"</?\w+>", text))
    return found


@pytest.mark.parametrize("lang", sorted(TS))
def test_every_message_is_translated(lang):
    untranslated = [
        (context, source)
        for context, source, translation in messages(TS[lang])
        if translation is None
        or not (translation.text or "").strip()
        or translation.get("type") in ("unfinished", "obsolete", "vanished")
    ]
    assert not untranslated, f"{len(untranslated)} messages lack a {lang} translation: {untranslated[:5]}"


@pytest.mark.parametrize("lang", sorted(TS))
def test_translations_keep_every_placeholder(lang):
    broken = [
        (source, translation.text)
        for _context, source, translation in messages(TS[lang])
        if placeholders(source) != placeholders(translation.text or "")
    ]
    assert not broken, f"{lang}: placeholders differ from the source: {broken[:5]}"


def test_the_placeholder_check_sees_a_lost_field():
    assert placeholders("Channel {0}: {1:g} V, %n") != placeholders("Канал {0}: {1} В, %n")
    assert placeholders("<b>{0}</b>") != placeholders("{0}")
    assert placeholders("{name!r} at {f:g} Hz") == placeholders("{f:g} Гц: {name!r}")


@pytest.mark.skipif(not LUPDATE.exists(), reason="pyside6-lupdate is not beside this Python")
def test_the_sources_hold_every_string_of_the_code(tmp_path):
    """What lupdate extracts now is what the committed .ts files hold (no string missing, none
    left over): run ``pyside6-lupdate`` as docs/user-guide.md says after changing a text."""
    fresh = tmp_path / "fresh.ts"
    code = sorted(str(p) for p in (ROOT / "gyrosoft").rglob("*.py"))
    subprocess.run([str(LUPDATE), *code, "-ts", str(fresh)], check=True, capture_output=True)
    extracted = {(c, s) for c, s, _ in messages(fresh)}
    for lang, path in TS.items():
        held = {(c, s) for c, s, _ in messages(path)}
        assert not extracted - held, f"not in gyrosoft_{lang}.ts: {sorted(extracted - held)[:5]}"
        assert not held - extracted, (
            f"in gyrosoft_{lang}.ts but gone from the code: {sorted(held - extracted)[:5]}"
        )


def test_the_sources_count_as_lupdate_would_find_them():
    # The same sources in both languages, and no context lupdate could not name.
    uk = [(c, s) for c, s, _ in messages(TS["uk"])]
    ru = [(c, s) for c, s, _ in messages(TS["ru"])]
    assert uk == ru and len(uk) > 700
    assert all(context for context, _ in uk)


# Widget calls that show their argument: which positional argument is the text.
SHOWN_ARGUMENT = {
    "setText": 0,
    "setToolTip": 0,
    "setWindowTitle": 0,
    "setTitle": 0,
    "setPlaceholderText": 0,
    "setStatusTip": 0,
    "showMessage": 0,
    "addItem": 0,
    "addMenu": 0,
    "addRow": 0,
    "QLabel": 0,
    "QPushButton": 0,
    "QCheckBox": 0,
    "QRadioButton": 0,
    "QGroupBox": 0,
    "QAction": 0,
    "addTab": 1,
    "setTabText": 1,
    "setItemText": 1,
    "setLabel": 1,
    "warning": 2,
    "information": 2,
    "critical": 2,
    "question": 2,
}


def english_handed_to_widgets(path: Path) -> list[str]:
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if not isinstance(node, ast.Call):
            continue
        func = node.func
        name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
        index = SHOWN_ARGUMENT.get(name)
        if index is None or index >= len(node.args):
            continue
        arg = node.args[index]
        parts = (
            [arg] if isinstance(arg, ast.Constant) else arg.values if isinstance(arg, ast.JoinedStr) else []
        )
        words = "".join(p.value for p in parts if isinstance(p, ast.Constant) and isinstance(p.value, str))
        if re.search(r"[A-Za-z]{2}", words):
            found.append(f"{path}:{node.lineno}: {name}({words!r})")
    return found


def test_no_widget_is_handed_untranslated_english():
    found = [
        hit for p in sorted((ROOT / "gyrosoft" / "ui").rglob("*.py")) for hit in english_handed_to_widgets(p)
    ]
    assert not found, "text shown without tr():\n" + "\n".join(found)


def test_the_widget_check_sees_a_literal(tmp_path):
    sample = tmp_path / "sample.py"
    sample.write_text(
        'label.setText("Hello")\nbox.addTab(page, f"Page {n}")\nx.addItem(self.tr("ok"), "data")\n'
    )
    hits = english_handed_to_widgets(sample)
    assert len(hits) == 2 and "Hello" in hits[0] and "Page" in hits[1]


@pytest.mark.parametrize("lang", sorted(TS))
def test_the_compiled_translation_carries_every_message(lang):
    """The .qm the program loads says what the .ts says (a stale one, not rebuilt after the .ts
    changed, fails: ``pip install -e .`` again, or pyside6-lrelease as docs/user-guide.md says)."""
    from PySide6.QtCore import QTranslator

    from gyrosoft.ui.language import translations_folder

    translator = QTranslator()
    assert translator.load(str(translations_folder() / f"gyrosoft_{lang}.qm")), "no compiled translation"
    differ = [
        (context, source)
        for context, source, translation in messages(TS[lang])
        if translator.translate(context, source) != translation.text
    ]
    assert not differ, f"{len(differ)} messages differ from gyrosoft_{lang}.ts: {differ[:3]}"
