"""What a screenshot run of the Ukrainian window found still English or written the English way:
Qt's own dialogs, the default channel and device names, the units, the noise terms, the decimal
mark of spin boxes and tables, and the noise tab's channel numbering. Each test reads the
widget's text with the window in Ukrainian (or Russian)."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QDialogButtonBox, QDoubleSpinBox, QFileDialog, QLabel

from gyrosoft.channels import ChannelSpec, in_celsius, in_g
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.ui.channels_dialog import ChannelsDialog
from gyrosoft.ui.language import TRANSLATIONS
from gyrosoft.ui.main_window import MainWindow
from gyrosoft.ui.shown import shown_device, shown_label, shown_unit
from gyrosoft.ui.tabs.calibration import tables


@pytest.fixture
def english_after():
    yield
    TRANSLATIONS.install("en")


@pytest.fixture
def ukrainian(qtbot, config_dir, monkeypatch, english_after):
    """The main window opened in Ukrainian (as ``GYROSOFT_LANGUAGE=uk`` or the system would)."""
    monkeypatch.setenv("GYROSOFT_LANGUAGE", "uk")
    w = MainWindow(
        device_spec="sim:seed=5,pace=fast", settings_file=SettingsFile(config_dir / "settings.json")
    )
    w.show()
    qtbot.waitExposed(w)
    yield w
    w.close()
    w.deleteLater()


def file_dialog_labels() -> list[str]:
    dialog = QFileDialog()
    dialog.setOption(QFileDialog.Option.DontUseNativeDialog)
    try:
        return [label.text() for label in dialog.findChildren(QLabel)]
    finally:
        dialog.deleteLater()


def cancel_text() -> str:
    box = QDialogButtonBox(QDialogButtonBox.StandardButton.Cancel)
    return box.buttons()[0].text()


def test_qt_dialogs_are_translated_with_the_window(qtbot, english_after):
    TRANSLATIONS.install("uk")
    assert file_dialog_labels() == ["&Шукати в:", "&Ім'я файлу:", "&Тип файлів:"]
    assert cancel_text() == "Скасувати"
    TRANSLATIONS.install("ru")
    assert file_dialog_labels() == ["&Папка:", "&Имя файла:", "&Тип файлов:"]
    assert cancel_text() == "Отмена"
    TRANSLATIONS.install("en")
    assert (
        file_dialog_labels() == ["&Look in:", "File &name:", "Files of &type:"] and cancel_text() == "Cancel"
    )


def test_without_qts_own_translation_its_dialogs_stay_english_and_the_window_is_translated(
    qtbot, monkeypatch, english_after, tmp_path
):
    import gyrosoft.ui.language as language

    monkeypatch.setattr(language, "qt_translations_folder", lambda: str(tmp_path))  # no qtbase_uk.qm
    assert TRANSLATIONS.install("uk") and TRANSLATIONS.language == "uk"
    assert cancel_text() == "Cancel"  # Qt's own text, from the missing file
    assert file_dialog_labels()[0] == "&Шукати в:"  # Gyrosoft's own file carries this one
    assert shown_label(ChannelSpec("Temperature")) == "Температура, В"


def test_default_names_and_devices_are_shown_translated_and_kept_english(ukrainian, qtbot):
    window = ukrainian
    window.apply_settings(AcquisitionSettings(step_ms=100, points=100, channels=3))
    header = [window.table_model.headerData(c, Qt.Orientation.Horizontal) for c in range(4)]
    assert header == ["Час, с", "AT-1104, В", "Температура, В", "AT-1104 #2, В"]
    assert window.workspace.channel(1).name == "Temperature"  # what is stored stays English
    assert window.status.labels["device"].text() == "Симулятор"
    window.action_start.trigger()
    qtbot.waitUntil(lambda: window.running and window.recording.n_samples > 0, timeout=5000)
    qtbot.waitUntil(lambda: window.status.labels["device"].text() == "Симулятор (зерно 5)", timeout=3000)
    window.action_stop.trigger()
    qtbot.waitUntil(lambda: not window.running, timeout=5000)
    assert window.recording.info.device.description.startswith("Simulator (seed ")
    assert shown_label(ChannelSpec("Channel 7", unit="")) == "Канал 7"
    assert (
        shown_device("Serial device on COM3 (listen-only)")
        == "Послідовний пристрій на COM3 (лише прослуховування)"
    )
    assert shown_device("Replay of lab.gyro") == "Відтворення lab.gyro"
    assert shown_device("Gyrosoft AT-1104 board on /dev/ttyACM0") == "Gyrosoft AT-1104 board на /dev/ttyACM0"
    assert shown_device("something else") == "something else"  # a text it does not know, as it is


def test_units_are_written_as_ukrainian_writes_them(ukrainian):
    window = ukrainian
    assert window.plots.plots[-1].getAxis("bottom").labelUnits == "с"
    assert [shown_unit(u) for u in ("V", "mV", "Hz", "V/g", "g", "°C", "V²/Hz", "V·√s")] == [
        "В",
        "мВ",
        "Гц",
        "В/g",
        "g",
        "°C",
        "В²/Гц",
        "В·√с",
    ]
    specs = window.workspace.channels
    window.apply_channels((in_g(specs[0]), in_celsius(specs[1]), *specs[2:]))
    readout = window.acq_tab.readout.table
    assert [readout.item(r, 0).text() for r in range(readout.rowCount())] == ["AT-1104, g", "Температура, °C"]
    assert window.workspace.channel(0).unit == "g" and window.workspace.channel(1).unit == "°C"


def test_numbers_in_spin_boxes_and_tables_follow_the_language(ukrainian, qtbot, tmp_path):
    window = ukrainian
    # The window is made before it installs the language: its spin boxes follow it all the same.
    boxes = {b.objectName(): b for b in window.findChildren(QDoubleSpinBox)}
    assert boxes["noise_confidence"].text() == "68,3 %" and boxes["head_h"].text() == "0,0000 °"
    window.set_language("en")
    assert boxes["noise_confidence"].text() == "68.3 %" and boxes["head_h"].text() == "0.0000 °"
    window.set_language("uk")
    assert boxes["task_length"].text() == "5,0 с" and boxes["bandwidth_reference"].text() == "20,0 Гц"
    assert boxes["method_nominal"].text() == "1,000000 В/g" and boxes["noise_confidence"].suffix() == " %"
    window.set_language("en")
    assert boxes["task_length"].text() == "5.0 s" and boxes["bandwidth_reference"].text() == "20.0 Hz"
    window.set_language("uk")

    specs = window.workspace.channels
    dialog = ChannelsDialog((specs[0], in_celsius(specs[1])), window)
    try:
        assert dialog.table.item(1, 3).text() == "125" and dialog.table.item(1, 4).text() == "357,5"
        assert dialog.channels()[1].offset == 357.5  # read back from the comma as typed
    finally:
        dialog.deleteLater()

    table = tables.make_table("check")
    tables.fill(table, ["f, Hz", "ratio", "source"], [["20", "0.9875", "sim, 20 Hz (f_Hz=20)"]], right_from=0)
    assert [table.item(0, c).text() for c in range(3)] == ["20", "0,9875", "sim, 20 Hz (f_Hz=20)"]
    assert tables.contents(table)[1] == [["20", "0.9875", "sim, 20 Hz (f_Hz=20)"]]  # the CSV keeps the point
    tables.fill(table, ["quantity", "value", "unit"], [["K1", "1.01247", "V/g"]], units=2)
    assert [table.item(0, c).text() for c in range(3)] == ["K1", "1,01247", "В/g"]
    assert tables.contents(table)[1] == [["K1", "1.01247", "V/g"]]
    tables.write_csv(tmp_path / "check.csv", *tables.contents(table))
    assert "1.01247,V/g" in (tmp_path / "check.csv").read_text(encoding="utf-8-sig")


def test_the_noise_tab_names_terms_and_channels_in_ukrainian(ukrainian, qtbot):
    window = ukrainian
    window.apply_settings(AcquisitionSettings(step_ms=500, points=50, channels=2, length_s=20))
    window.start()
    qtbot.waitUntil(
        lambda: (
            not window.running
            and not window.workspace.live
            and window.recording is not None
            and window.recording.n_samples == 2000
        ),
        timeout=20_000,
    )
    tab = window.noise_tab
    window.tabs.setCurrentWidget(tab)
    qtbot.waitUntil(tab.form.analyse.isEnabled, timeout=5000)
    with qtbot.waitSignal(tab.result_shown, timeout=30_000):
        qtbot.mouseClick(tab.form.analyse, Qt.MouseButton.LeftButton)
    assert ", канал 0 (AT-1104):" in tab.title.text()  # numbered from 0, as the table and plots
    assert [tab.form.channel.itemText(i) for i in range(2)] == ["AT-1104, В", "Температура, В"]
    assert tab.stats_view.table.headers()[:2] == ["Показник", "В"]  # the statistics, not a picture
    terms = tab.allan_view.terms
    names = [row[0] for row in terms.texts()]
    assert names == [
        "шум квантування",
        "випадкове блукання швидкості",
        "нестабільність зміщення",
        "випадкове блукання прискорення",
    ]
    units = [row[terms.headers().index("Одиниця")] for row in terms.texts()]
    assert units == ["В·с", "В·√с", "В", "В/√с"]


def test_the_fitted_models_are_written_in_the_languages_units(qtbot, english_after):
    from gyrosoft.analysis.noise.fitting import Fit
    from gyrosoft.ui.tabs.noise.models_view import _figures, params_text

    TRANSLATIONS.install("uk")
    white = Fit(
        "white", "psd", {"a": 3.96e-08}, {"a": 2.3e-10}, float("nan"), float("nan"), 17687.0, 2.18, 500, 1
    )
    assert params_text(white) == "a = 3,96e-08 ± 2,3e-10 В²/Гц"
    assert _figures(white, 0.0)[3] == "дБ"
    fixed = Fit(
        "white", "acf", {"a": 0.5}, {"a": float("nan")}, float("nan"), float("nan"), 1.0, 1.0, 50, 0, ("a",)
    )
    assert params_text(fixed) == "a = 0,5 (фіксовано)" and _figures(fixed, None)[3] == "В²"


def test_the_calibration_summary_writes_its_units_in_the_language(qtbot, english_after):
    from gyrosoft.ui.tabs.calibration.texts import pm

    assert pm(1.01194, 0.00051, "V/g").endswith(" V/g")
    TRANSLATIONS.install("uk")
    assert pm(1.01194, 0.00051, "V/g").endswith(" В/g") and "," in pm(1.01194, 0.00051, "V/g")
    assert pm(0.0021, 0.0003, "rad").endswith(" рад") and pm(3.6, 0.4, "mg").endswith(
        " мg"
    )  # as the report writes it


def test_switching_the_language_relabels_the_plots(qtbot, config_dir, english_after):
    """The plots' channel labels and the time axis's unit are not texts the switch can match
    (a name joined to a unit): the acquisition tab writes them again."""
    w = MainWindow(
        device_spec="sim:seed=5,pace=fast", settings_file=SettingsFile(config_dir / "settings.json")
    )
    try:
        w.show()
        qtbot.waitExposed(w)
        w.apply_settings(AcquisitionSettings(step_ms=100, points=10, channels=2))
        specs = w.workspace.channels
        w.apply_channels((specs[0], in_celsius(specs[1])))
        labels = lambda: [label.toPlainText() for label in w.plots.labels]  # noqa: E731
        assert labels()[1] == "Temperature, °C"
        w.set_language("uk")
        assert labels()[1] == "Температура, °C"
        assert labels()[0].endswith(", В")
        assert w.plots.plots[-1].getAxis("bottom").labelUnits == "с"
        w.set_language("en")
        assert labels()[1] == "Temperature, °C" and w.plots.plots[-1].getAxis("bottom").labelUnits == "s"
    finally:
        w.close()
        w.deleteLater()
