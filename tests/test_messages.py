"""Every message the code outside ui/ gives the user is marked for translation and translated.

The errors that reach the window (:class:`gyrosoft.i18n.MessageError` and its subclasses) and the
messages results carry (:class:`gyrosoft.i18n.Message`) are read from the source: a sentence
given to one as a finished string (a literal or an f-string) fails, and so does a marked text
whose (context, text) has no Ukrainian or Russian translation in the .ts files, or whose context
is not the error class's own (the window would look it up in the wrong place).
"""

from __future__ import annotations

import ast
import importlib
import inspect
import pkgutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import gyrosoft
from gyrosoft.i18n import Message, MessageError

ROOT = Path(__file__).resolve().parents[1]
TS = {lang: ROOT / "resources" / "translations" / f"gyrosoft_{lang}.ts" for lang in ("uk", "ru")}


def translated_sources(path: Path) -> set[tuple[str, str]]:
    root = ET.parse(path).getroot()
    return {
        (context.findtext("name") or "", m.findtext("source") or "")
        for context in root.iter("context")
        for m in context.iter("message")
        if (t := m.find("translation")) is not None and (t.text or "").strip() and not t.get("type")
    }


def non_ui_modules() -> dict[str, object]:
    found = {}
    for info in pkgutil.walk_packages(gyrosoft.__path__, "gyrosoft."):
        if info.name.startswith("gyrosoft.ui") or info.name == "gyrosoft.__main__":
            continue
        found[info.name] = importlib.import_module(info.name)
    return found


# The helpers that make a Message of their context from a marked text and its fields.
HELPERS = {"note": "Calibration", "problem": "Noise", "said": "Engine"}


def error_contexts(modules) -> dict[str, str]:
    """Every MessageError subclass by name (and the helpers), with the context its marked texts
    must be in."""
    classes: dict[str, str] = dict(HELPERS)
    for module in modules.values():
        for name, value in vars(module).items():
            if inspect.isclass(value) and issubclass(value, MessageError) and value is not MessageError:
                classes[name] = value.CONTEXT
    return classes


def _called(node: ast.Call) -> str | None:
    func = node.func
    return func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)


def _marked(node: ast.expr, module) -> tuple[str | None, str] | str | None:
    """(context, text) of a marked argument; "unmarked" for a finished string; None when it is
    something else (a message passed on, a parameter of a helper)."""
    if isinstance(node, ast.JoinedStr) or (isinstance(node, ast.Constant) and isinstance(node.value, str)):
        return "unmarked"
    if isinstance(node, ast.Call) and _called(node) == "QT_TRANSLATE_NOOP":
        context, text = node.args
        assert isinstance(context, ast.Constant) and isinstance(text, ast.Constant), ast.dump(node)
        return context.value, text.value
    if isinstance(node, ast.Name) and isinstance(getattr(module, node.id, None), str):
        return None, getattr(module, node.id)  # a module constant: its context is the caller's
    return None


def problems_in(source: str, module, classes: dict[str, str], translated: set) -> list[str]:
    """What is wrong with the messages made in *source* (the code of *module*)."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.Call):
            continue
        name = _called(node)
        if name in classes and node.args:
            context, argument = classes[name], node.args[0]
        elif name == "Message" and len(node.args) >= 2 and isinstance(node.args[0], ast.Constant):
            context, argument = node.args[0].value, node.args[1]
        else:
            continue
        marked = _marked(argument, module)
        if marked == "unmarked":
            if isinstance(argument, ast.Constant) and name == "Message" and argument.value == "":
                continue  # the empty message: nothing to say
            found.append(f"line {node.lineno}: {name}() given a finished sentence, not a marked text")
        elif marked is not None:
            mark_context, text = marked
            if mark_context is not None and mark_context != context:
                found.append(
                    f"line {node.lineno}: {text!r} marked in {mark_context!r}, {name} is of {context!r}"
                )
            elif (context, text) not in translated:
                found.append(f"line {node.lineno}: {(context, text)!r} has no translation")
    return found


@pytest.fixture(scope="module")
def modules():
    return non_ui_modules()


@pytest.mark.parametrize("lang", sorted(TS))
def test_every_message_outside_ui_is_marked_and_translated(modules, lang):
    classes = error_contexts(modules)
    assert {"DeviceError", "ExportError", "FileFormatError", "SessionError", "NoiseError"} <= set(classes)
    translated = translated_sources(TS[lang])
    found = []
    for module in modules.values():
        path = Path(module.__file__)
        found += [
            f"{path.relative_to(ROOT)}: {p}"
            for p in problems_in(path.read_text("utf-8"), module, classes, translated)
        ]
    assert not found, f"{len(found)} messages are not translatable in {lang}:\n" + "\n".join(found[:20])


def test_the_check_sees_a_finished_sentence_a_missing_translation_and_a_wrong_context():
    classes = {"DeviceError": "Device"}
    translated = {("Device", "Cannot open {port}: {reason}")}
    source = """
raise DeviceError(f"Cannot open {port}")
raise DeviceError("the port is gone")
raise DeviceError(QT_TRANSLATE_NOOP("Device", "Cannot open {port}: {reason}"), port=p, reason=r)
raise DeviceError(QT_TRANSLATE_NOOP("Device", "not translated yet"))
raise DeviceError(QT_TRANSLATE_NOOP("Export", "Cannot open {port}: {reason}"))
note = Message("Device", "a finished sentence")
raise DeviceError(exc.message)
"""
    found = problems_in(source, object(), classes, translated)
    assert [p.split(":")[0] for p in found] == ["line 2", "line 3", "line 5", "line 6", "line 7"], found


def test_an_error_says_its_english_and_keeps_its_message():
    error = MessageError(
        Message("Device", "Cannot open {port}: {reason}", {"port": "COM3", "reason": "busy"})
    )
    assert str(error) == "Cannot open COM3: busy" and error.message.params["port"] == "COM3"
    nested = Message("Engine", "device error: {reason}", {"reason": error.message})
    assert nested.english == "device error: Cannot open COM3: busy"
    stored = nested.to_json()
    assert stored["params"]["reason"]["text"] == "Cannot open {port}: {reason}"  # kept to translate
    assert stored["message"] == "device error: Cannot open COM3: busy"
    assert Message.from_json(stored, "Engine") == nested
    assert Message("Import", "{braces} as they are").english == "{braces} as they are"
