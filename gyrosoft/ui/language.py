"""The interface's language: English (the source), Ukrainian and Russian.

:class:`Translations` installs Gyrosoft's compiled translations (``gyrosoft_uk.qm`` …, built
from ``resources/translations/*.ts`` by the build, see setup.py) and Qt's own (the standard
buttons of message boxes and file dialogs), and makes the language's :class:`QLocale` the
default, so numbers the window formats follow it (:func:`localized`), and gives it to the
windows already open (their spin boxes write numbers in it). The language is chosen
from the system locale unless the user picked one (View → Language), which the window keeps in
its settings file.

Qt's own translation (``qtbase_uk.qm``, ``qtbase_ru.qm``, shipped with PySide6 in
:func:`qt_translations_folder`) lacks a few texts of the file dialog; :data:`QT_GAPS` marks them
so that Gyrosoft's own translation carries them. Where Qt's file is missing (a Qt built without
its translations), Qt's dialogs and standard buttons stay English and the rest of the window is
still translated: only Gyrosoft's own file decides whether the language is available.
"""

from __future__ import annotations

import importlib.resources
import os
import string
from typing import Any

from PySide6.QtCore import QCoreApplication, QLibraryInfo, QLocale, QTranslator
from PySide6.QtWidgets import QApplication

import gyrosoft.resources
from gyrosoft.i18n import QT_TRANSLATE_NOOP, Message

# Texts of Qt's file dialog that Qt's own Ukrainian and Russian translations leave English (Qt
# 6.x: the labels with their mnemonics); looked up in Qt's context, so they are found in ours
# when Qt's translator has none.
QT_GAPS = (
    QT_TRANSLATE_NOOP("QFileDialog", "&Look in:"),
    QT_TRANSLATE_NOOP("QFileDialog", "Files of &type:"),
)

#: The languages offered: code, and the name in that language (the menu shows it untranslated).
LANGUAGES: tuple[tuple[str, str], ...] = (("en", "English"), ("uk", "Українська"), ("ru", "Русский"))
CODES = tuple(code for code, _ in LANGUAGES)
LOCALES = {"en": QLocale.Language.English, "uk": QLocale.Language.Ukrainian, "ru": QLocale.Language.Russian}
COUNTRIES = {"en": QLocale.Country.UnitedStates, "uk": QLocale.Country.Ukraine, "ru": QLocale.Country.Russia}


def system_language(locale: QLocale | None = None) -> str:
    """The first of the system's preferred UI languages that Gyrosoft speaks, else English."""
    for name in (locale or QLocale.system()).uiLanguages():
        code = name.replace("_", "-").split("-")[0].lower()
        if code in CODES:
            return code
    return "en"


def chosen_language(stored: Any) -> str:
    """The language stored in the settings if it is one Gyrosoft speaks, else
    ``$GYROSOFT_LANGUAGE`` (scripts, screenshots and tests fix it so), else the system's."""
    for wanted in (stored, os.environ.get("GYROSOFT_LANGUAGE")):
        if isinstance(wanted, str) and wanted in CODES:
            return wanted
    return system_language()


def translations_folder():
    return importlib.resources.files(gyrosoft.resources) / "translations"


def qt_translations_folder() -> str:
    """Where Qt's own ``qtbase_*.qm`` are (inside PySide6, or a frozen build's copy)."""
    return QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)


class Translations:
    """The translators installed on the application for one language at a time."""

    def __init__(self) -> None:
        self.language = "en"
        self._installed: list[QTranslator] = []

    def install(self, code: str) -> bool:
        """Switch the application to *code*; False when its compiled translation is missing
        (then the interface stays in English). Qt sends every widget a LanguageChange event."""
        app = QCoreApplication.instance()
        for translator in self._installed:
            app.removeTranslator(translator)
        self._installed = []
        found = True
        if code != "en":
            own = QTranslator()
            with importlib.resources.as_file(translations_folder() / f"gyrosoft_{code}.qm") as path:
                found = own.load(str(path))
            if found:
                self._installed.append(own)
            qt = QTranslator()
            if qt.load(f"qtbase_{code}", qt_translations_folder()):  # else Qt's dialogs stay English
                self._installed.append(qt)
        for translator in self._installed:
            app.installTranslator(translator)
        self.language = code if found else "en"
        QLocale.setDefault(QLocale(LOCALES[self.language], COUNTRIES[self.language]))
        if isinstance(app, QApplication):
            # A widget takes the default locale when it is made and keeps it: the windows made
            # before (the main window itself is, before it installs the language) are given the
            # new one, which their spin boxes and children follow.
            for widget in app.topLevelWidgets():
                widget.setLocale(QLocale())
        return found


#: The application's one set of translators (windows come and go, the application stays).
TRANSLATIONS = Translations()


def localized(text: str) -> str:
    """A number formatted by Python (``.`` decimal point, ``,`` grouping) in the default
    locale's marks: ``3.25`` is ``3,25`` in Ukrainian and Russian."""
    locale = QLocale()
    point, group = locale.decimalPoint(), locale.groupSeparator()
    if point == "." and group == ",":
        return text
    return text.translate(str.maketrans({".": point, ",": group}))


class LocaleFormatter(string.Formatter):
    """``str.format`` whose numeric fields (``{0:g}``, ``{n}`` of a float …) come out in the
    default locale's decimal mark; text fields are left alone."""

    def format_field(self, value: Any, format_spec: str) -> str:
        text = super().format_field(value, format_spec)
        if isinstance(value, float) or (isinstance(value, int) and not isinstance(value, bool)):
            return localized(text)
        return text


_FORMATTER = LocaleFormatter()


def fill(template: str, *args: Any, **kwargs: Any) -> str:
    """*template* (a translated text) filled in, numbers in the locale's marks."""
    return _FORMATTER.format(template, *args, **kwargs)


def write_failure_text(exc: BaseException, otherwise: str) -> str:
    """The sentence a failure to write a file carries, translated (a file another program holds
    open, a name Windows refuses: it names the file itself), or else *otherwise*."""
    message = getattr(exc, "message", None)
    return translated(message) if isinstance(message, Message) else otherwise


def translated(message: Message) -> str:
    """A message of the non-Qt code in the interface's language (a parameter that is itself a
    message is translated first)."""
    text = QCoreApplication.translate(message.context, message.text)
    if not message.params:  # as Message.english: a sentence without fields is taken as it is
        return text
    params = {k: translated(v) if isinstance(v, Message) else v for k, v in message.params.items()}
    return fill(text, **params)
