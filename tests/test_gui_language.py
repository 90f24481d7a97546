"""View → Language: the window switches to Ukrainian and back in place, the session open and a
recording going on, and remembers the choice."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QLocale
from PySide6.QtWidgets import QPushButton

from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.ui.language import TRANSLATIONS, LocaleFormatter, chosen_language, fill, system_language
from gyrosoft.ui.main_window import MainWindow
from gyrosoft.ui.settings_dialog import SettingsDialog, format_rate


@pytest.fixture
def english_after():
    """Whatever a test switched to, the next test starts in English."""
    yield
    TRANSLATIONS.install("en")


def menus(window):
    return [a.text() for a in window.menuBar().actions()]


def tabs(window):
    return [window.tabs.tabText(i) for i in range(window.tabs.count())]


def test_switching_to_ukrainian_and_back_keeps_the_session_and_the_recording(
    qtbot, window, config_dir, english_after
):
    assert menus(window) == ["&File", "&Acquisition", "&View", "&Help"]
    window.apply_settings(AcquisitionSettings(step_ms=100, points=100, channels=2))
    session = window.sessions.session
    window.action_start.trigger()
    qtbot.waitUntil(lambda: window.running and window.recording.n_samples > 200, timeout=5000)
    recording = window.recording

    window.findChild(type(window.action_start), "action_language_uk").trigger()

    assert menus(window) == ["&Файл", "&Збирання", "&Вигляд", "&Довідка"]
    assert tabs(window) == ["Збирання даних", "Калібровка", "Спектри та шум"]
    assert window.head_dock.windowTitle() == "Ділильна головка"
    assert window.action_start.text() == "Пуск" and window.action_start.toolTip() == "Пуск (F5)"
    assert window.language_menu.title() == "Мова"
    assert window.findChild(QPushButton, "noise_analyse").text() == "Аналізувати"
    assert window.findChild(QPushButton, "plan_start").text() == "Почати план"
    assert window.plots.plots[-1].getAxis("bottom").labelText == "Час"
    qtbot.waitUntil(lambda: "Записано:" in window.status.labels["recorded"].text(), timeout=2000)
    assert "1 000 відл./с × 2 кан." in window.status.labels["rate"].text()
    # The session, the recording shown and the acquisition went on through the switch.
    assert window.sessions.session is session and window.recording is recording and window.running
    before = recording.n_samples
    qtbot.waitUntil(lambda: recording.n_samples > before + 100, timeout=5000)

    dialog = SettingsDialog(window.settings, window.device_spec, window)
    assert dialog.windowTitle() == "Параметри збирання даних"
    assert window.prefs["language"] == "uk"
    dialog.deleteLater()

    window.findChild(type(window.action_start), "action_language_en").trigger()
    assert menus(window) == ["&File", "&Acquisition", "&View", "&Help"]
    assert tabs(window) == ["Acquisition", "Calibration", "Spectra && noise"]
    assert window.findChild(QPushButton, "noise_analyse").text() == "Analyse"
    assert window.action_start.toolTip() == "Start (F5)"
    window.action_stop.trigger()
    qtbot.waitUntil(lambda: not window.running and window.action_start.isEnabled(), timeout=5000)
    assert window.sessions.session is session and recording.n_samples > before + 100
    assert SettingsFile(config_dir / "settings.json").read()[0]["ui"]["language"] == "en"


def test_the_choice_is_remembered_by_the_next_window(qtbot, config_dir, english_after):
    settings = SettingsFile(config_dir / "settings.json")
    first = MainWindow(device_spec="sim", settings_file=settings)
    first.set_language("ru")
    first.close()
    again = MainWindow(device_spec="sim", settings_file=settings)
    try:
        assert TRANSLATIONS.language == "ru" and menus(again)[0] == "&Файл" and menus(again)[2] == "&Вид"
        assert again.findChild(type(again.action_start), "action_language_ru").isChecked()
        assert tabs(again) == ["Сбор данных", "Калибровка", "Спектры и шум"]
    finally:
        again.close()


def test_numbers_follow_the_language(qtbot, english_after):
    assert format_rate(12.5) == "12.5" and fill("{0:g} V", 0.25) == "0.25 V"
    TRANSLATIONS.install("uk")
    assert format_rate(12.5) == "12,5" and fill("{0:g} В, {n}", 0.25, n=3) == "0,25 В, 3"
    assert LocaleFormatter().format("{0!r}: {1:.2f}", "a.b", 1.5) == "'a.b': 1,50"  # text stays as it is


def test_the_default_comes_from_the_system_locale(monkeypatch):
    assert system_language(QLocale(QLocale.Language.Ukrainian, QLocale.Country.Ukraine)) == "uk"
    assert system_language(QLocale(QLocale.Language.Russian, QLocale.Country.Kazakhstan)) == "ru"
    assert system_language(QLocale(QLocale.Language.German, QLocale.Country.Germany)) == "en"
    monkeypatch.delenv("GYROSOFT_LANGUAGE", raising=False)
    assert chosen_language("uk") == "uk"
    assert chosen_language("xx") == system_language()
    monkeypatch.setenv("GYROSOFT_LANGUAGE", "ru")
    assert chosen_language(None) == "ru" and chosen_language("uk") == "uk"


def test_a_missing_translation_leaves_english(monkeypatch, qtbot, english_after, tmp_path):
    import gyrosoft.ui.language as language

    monkeypatch.setattr(language, "translations_folder", lambda: tmp_path)
    assert not TRANSLATIONS.install("uk")
    assert TRANSLATIONS.language == "en" and QLocale().decimalPoint() == "."


def test_a_session_error_is_shown_translated_and_printed_in_english(qtbot, tmp_path, english_after):
    from gyrosoft.storage.session import Session, SessionError
    from gyrosoft.ui.jobs import plain_message

    with pytest.raises(SessionError) as caught:
        Session.open(tmp_path)  # a folder
    assert str(caught.value) == f"{tmp_path}: that is a folder, not a session file"  # the CLI's
    TRANSLATIONS.install("uk")
    assert plain_message(caught.value) == f"{tmp_path}: це тека, а не файл сеансу"
    TRANSLATIONS.install("ru")
    assert plain_message(caught.value) == f"{tmp_path}: это папка, а не файл сеанса"


def test_a_damaged_settings_file_is_reported_in_the_language(qtbot, config_dir, english_after):
    path = config_dir / "settings.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text('{"ui": {"language": "uk"}}', encoding="utf-8")
    _sections, warning = SettingsFile(path).read()
    assert warning is None
    settings = SettingsFile(path)
    settings.update("acquisition", {"channels": 99})  # invalid: reported, defaults used
    window = MainWindow(device_spec="sim", settings_file=settings)
    try:
        shown = window.statusBar().currentMessage()
        assert shown.startswith("Збережені параметри збирання даних недопустимі (Каналів має бути від 1 до")
    finally:
        window.close()
