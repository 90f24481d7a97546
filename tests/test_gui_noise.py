"""The Spectra & noise tab, driven as an operator would: record, select a span, analyse, choose a
model, record for the manual's task, follow a recording live, reopen the session, cancel."""

from __future__ import annotations

import csv
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fakes import ScriptedDevice, ramp
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QMessageBox

from gyrosoft.acquisition.device import Block, DeviceError
from gyrosoft.analysis.noise.stats import Units
from gyrosoft.channels import in_g
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.storage.analyses import analyses
from gyrosoft.studies import noise as noise_study
from gyrosoft.ui import main_window as main_window_module
from gyrosoft.ui.main_window import MainWindow
from gyrosoft.ui.tabs.noise import curves
from gyrosoft.ui.tabs.noise.form import TaskPlan
from gyrosoft.ui.tabs.noise.text import fmt

SETTINGS = AcquisitionSettings(step_ms=500, points=50, channels=2, length_s=40)  # 100 S/s, 4000 samples


def make_window(qtbot, config_dir, device="sim:seed=5,pace=fast"):
    w = MainWindow(device_spec=device, settings_file=SettingsFile(config_dir / "settings.json"))
    w.show()
    qtbot.waitExposed(w)
    return w


@pytest.fixture
def window(qtbot, config_dir):
    w = make_window(qtbot, config_dir)
    yield w
    w.close()
    w.deleteLater()


def record(qtbot, window, settings=SETTINGS):
    """A finished recording of the session, shown in the window."""
    window.apply_settings(settings)
    window.start()
    qtbot.waitUntil(
        lambda: (
            not window.running
            and not window.workspace.live
            and window.recording is not None
            and window.recording.n_samples == settings.target_samples
        ),
        timeout=20_000,
    )
    return window.recording


def analyse(qtbot, tab):
    with qtbot.waitSignal(tab.result_shown, timeout=30_000):
        qtbot.mouseClick(tab.form.analyse, Qt.MouseButton.LeftButton)
    return tab.result


def cell(table, row_label, column):
    texts = table.texts()
    col = table.headers().index(column)
    return next(r[col] for r in texts if r[0] == row_label)


def test_the_tab_analyses_the_span_selected_and_shows_the_studys_results(qtbot, window, tmp_path):
    rec = record(qtbot, window)
    specs = window.workspace.channels
    window.apply_channels((in_g(specs[0]), *specs[1:]))  # the AT-1104 in g: g, mg and m/s² too
    window.plots.set_cursors((5.0, 35.0))  # the span selected in the plot
    qtbot.waitUntil(lambda: window.workspace.span_s == (5.0, 35.0), timeout=2000)
    tab = window.noise_tab
    window.tabs.setCurrentWidget(tab)
    assert "5 s … 35 s" in tab.form.span_label.text()
    result = analyse(qtbot, tab)

    units = Units(1.0 / window.workspace.channel(0).scale)
    expected = noise_study.run(rec, 0, (5.0, 35.0), tab.form.params(units))
    assert result.to_json() == expected.to_json()
    assert result.data.samples_in_span == 3000 and result.stats.units == units
    stats = tab.stats_view.table
    assert stats.headers() == ["Figure", "V", "g", "mg", "m/s²"]
    assert cell(stats, "Mean", "V") == fmt(expected.stats.mean_v)
    assert cell(stats, "Standard deviation (N − 1)", "mg") == fmt(expected.stats.in_units()["mg"]["std"])
    assert cell(stats, "RMS instability (N)", "m/s²") == fmt(
        expected.stats.in_units()["m/s2"]["rms_instability"]
    )
    assert "3 000 samples from 5 s to 35 s" in tab.stats_view.details.text()
    assert "Normality" in tab.stats_view.details.text()
    assert set(tab.stats_view.histogram.shown_curves()) == {"counts", "normal"}

    # Fits, the chosen model drawn over both estimates, the data each used.
    best = expected.best
    assert tab.model == best and tab.models_view.chooser.currentData() == best
    models = [r[0].replace("  ✓", "") for r in tab.models_view.table.texts() if r[0]]
    assert models == list(expected.params.models)
    assert set(tab.psd_view.plot.shown_curves()) == {"welch", "periodogram", "model"}
    _, drawn = tab.psd_view.plot.curves["model"].getOriginalDataset()
    assert np.allclose(drawn, curves.model_spectrum(expected, best, False)[1])
    assert (
        "2 999" not in tab.psd_view.plot.caption.text()
        and "3 000 of 3 000 samples" in tab.psd_view.plot.caption.text()
    )
    assert (
        "ratio 1" in tab.psd_view.parseval.text()
        and "integral is the variance" in tab.psd_view.convention.text()
    )
    tab.psd_view.density.setCurrentIndex(1)  # amplitude spectral density
    _, asd = tab.psd_view.plot.curves["welch"].getOriginalDataset()
    assert np.allclose(asd, np.sqrt(expected.welch.psd_v2_per_hz[1:-1]))
    assert "V/√Hz" in tab.psd_view.convention.text()
    tab.acf_view.estimator.setCurrentIndex(1)  # unbiased
    _, acf = tab.acf_view.plot.curves["measured"].getOriginalDataset()
    assert np.allclose(acf, expected.acf.unbiased_v2)

    # The Allan deviation and its terms, with units.
    a = expected.allan
    assert np.allclose(tab.allan_view.plot.curves["adev"].getOriginalDataset()[1], a.adev_v)
    terms = tab.allan_view.terms
    assert cell(terms, "velocity random walk", "Unit") == "V·√s"
    assert cell(terms, "velocity random walk", "Value").endswith(
        fmt(a.term("vrw").value)
    ) or not math.isfinite(a.term("vrw").value)
    assert "in g" in terms.headers() and len(tab.allan_view.values.texts()) == a.tau_s.size
    assert f"{a.n_samples_used:,}".replace(",", " ") in tab.allan_view.plot.caption.text()

    # Task 13–14: the shaping filter and a simulated component over the measured one.
    qtbot.waitUntil(lambda: "simulated" in tab.sim_view.status.text(), timeout=10_000)
    assert set(tab.sim_view.time.shown_curves()) == {"measured", "simulated"}
    assert set(tab.sim_view.psd.shown_curves()) == {"measured", "simulated", "model"}

    # Another model, chosen by the user, is drawn, shaped and simulated.
    index = tab.models_view.chooser.findData("exponential")
    tab.models_view.chooser.setCurrentIndex(index)
    tab.models_view.chooser.activated.emit(index)
    assert tab.model == "exponential" and "ε̇ +" in tab.sim_view.equation.text()
    _, drawn = tab.psd_view.plot.curves["model"].getOriginalDataset()
    assert np.allclose(drawn, curves.model_spectrum(expected, "exponential", True)[1])
    with qtbot.waitSignal(tab.simulation_shown, timeout=10_000):
        qtbot.mouseClick(tab.sim_view.again, Qt.MouseButton.LeftButton)
    assert "seed 1" in tab.sim_view.status.text()

    # Every plot as PNG and SVG, every table as CSV.
    panels = tab.plot_panels()
    assert {p.name for p in panels} >= {"histogram", "acf", "psd", "allan", "simulated_time", "simulated_psd"}
    for panel in panels:
        panel.save(tmp_path / f"{panel.name}.png")
        panel.save(tmp_path / f"{panel.name}.svg")
        assert (tmp_path / f"{panel.name}.png").stat().st_size > 1000
        assert ET.parse(tmp_path / f"{panel.name}.svg").getroot().tag.endswith("svg")
    for table in tab.table_panels():
        table.export(tmp_path / f"{table.name}.csv")
        with open(tmp_path / f"{table.name}.csv", encoding="utf-8-sig", newline="") as f:
            rows = list(csv.reader(f))
        assert rows[0] == table.headers() and len(rows) == 1 + len(table.texts())
    with open(tmp_path / "statistics.csv", encoding="utf-8-sig", newline="") as f:
        mean_row = next(r for r in csv.reader(f) if r[0] == "Mean")
    assert float(mean_row[1]) == expected.stats.mean_v  # exported in full, not as shown

    # It was kept in the session.
    (kept,) = analyses(window.sessions.session, "noise")
    assert kept.recording_ids == (rec.recording_id,) and kept.result == expected.to_json()


def test_what_cannot_be_analysed_is_said(qtbot, window):
    tab = window.noise_tab
    qtbot.mouseClick(tab.form.analyse, Qt.MouseButton.LeftButton)
    assert tab.job is None and "Nothing to analyse" in tab.form.status.text()
    record(qtbot, window)
    window.workspace.set_span((1.0, 1.02))  # two samples: no spectrum
    tab.analyse()
    qtbot.waitUntil(lambda: tab.job is None, timeout=10_000)
    assert "Could not analyse: too few samples" in tab.form.status.text() and tab.result is None


def test_record_for_the_task_records_analyses_and_gives_the_settings_back(qtbot, window):
    operator = AcquisitionSettings(step_ms=500, points=50, channels=2, length_s=0)
    window.apply_settings(operator)
    tab = window.noise_tab
    tab.form.task_period.setValue(2.0)  # 500 S/s
    assert tab.form.task_length.value() == 5.0
    with qtbot.waitSignal(tab.result_shown, timeout=20_000):
        qtbot.mouseClick(tab.form.task_record, Qt.MouseButton.LeftButton)
    r = tab.result
    assert r.data.sample_rate_hz == 500.0 and r.data.samples_in_span == 2500
    assert r.data.recording_id == window.recording.recording_id
    assert window.settings == operator and not tab.task.active
    assert tab.form.task_record.isEnabled()
    assert len(analyses(window.sessions.session, "noise")) == 1


def test_a_task_recording_that_cannot_start_says_why(qtbot, window):
    tab = window.noise_tab
    operator = window.settings
    assert "sample period" in tab.task.start(TaskPlan(5.0, 0.001))  # 1 µs: faster than the ADC goes
    assert window.settings == operator and not window.running and not tab.task.active
    window.apply_settings(AcquisitionSettings(step_ms=500, points=50, channels=1, length_s=0))
    window.start()
    qtbot.mouseClick(tab.form.task_record, Qt.MouseButton.LeftButton)
    assert "stop it first" in tab.form.status.text() and not tab.task.active
    window.stop()
    qtbot.waitUntil(lambda: not window.running, timeout=5000)


def test_a_task_recording_whose_device_fails_says_so_and_gives_the_settings_back(qtbot, window, monkeypatch):
    blocks = [Block(0, ramp(0, 100)), DeviceError("the port /dev/ttyACM0 was closed")]
    monkeypatch.setattr(main_window_module, "open_device", lambda spec: ScriptedDevice(blocks))
    operator = window.settings
    tab = window.noise_tab
    qtbot.mouseClick(tab.form.task_record, Qt.MouseButton.LeftButton)
    # A generous wait: on a machine loaded by other work the worker's stop took over 5 s once.
    qtbot.waitUntil(lambda: "failed" in tab.form.status.text(), timeout=20_000)
    assert "/dev/ttyACM0 was closed" in tab.form.status.text() and tab.result is None
    assert window.settings == operator and tab.form.task_record.isEnabled()
    window.findChild(QMessageBox, "warning_box").accept()


def test_live_mode_redraws_the_spectrum_while_recording(qtbot, config_dir):
    window = make_window(qtbot, config_dir, device="sim:seed=5")  # real time
    try:
        window.apply_settings(AcquisitionSettings(step_ms=100, points=100, channels=1, length_s=0))  # 1 kS/s
        tab = window.noise_tab
        tab.form.live_seconds.setValue(1.0)
        tab.form.live.setChecked(True)
        assert tab.views.currentWidget() is tab.psd_view and "waiting" in tab.psd_view.live_label.text()
        window.start()
        qtbot.waitUntil(lambda: tab.live.redraws >= 3, timeout=10_000)
        assert "live" in tab.psd_view.plot.shown_curves()
        assert "Live: the last 1 s" in tab.psd_view.live_label.text()
        x, y = tab.psd_view.plot.curves["live"].getOriginalDataset()
        assert x[-1] < 500 and np.all(y > 0)
        window.stop()
        qtbot.waitUntil(lambda: not window.running, timeout=5000)
        tab.form.live.setChecked(False)
        assert "live" not in tab.psd_view.plot.shown_curves()
    finally:
        window.close()
        window.deleteLater()


def test_results_come_back_when_the_session_is_reopened(qtbot, config_dir):
    first = make_window(qtbot, config_dir)
    record(qtbot, first)
    shown = analyse(qtbot, first.noise_tab)
    first.noise_tab.models_view.chooser.activated.emit(0)
    first.close()
    first.deleteLater()

    again = make_window(qtbot, config_dir)  # reopens the last session
    try:
        tab = again.noise_tab
        qtbot.waitUntil(lambda: tab.result is not None, timeout=10_000)
        assert tab.result.to_json() == shown.to_json()
        assert tab.form.stored.count() == 1 and tab.model == shown.best
        assert tab.stats_view.table.texts() and tab.allan_view.plot.shown_curves()
        qtbot.mouseClick(tab.form.delete, Qt.MouseButton.LeftButton)
        assert tab.form.stored.count() == 0 and analyses(again.sessions.session, "noise") == []
    finally:
        again.close()
        again.deleteLater()


def test_cancel_stops_the_analysis_and_keeps_nothing(qtbot, window):
    record(
        qtbot, window, AcquisitionSettings(step_ms=500, points=5000, channels=1, length_s=100)
    )  # 1 M samples
    tab = window.noise_tab
    job = tab.analyse()
    job.progress.connect(lambda _f: tab.cancel())  # at the first news of progress
    qtbot.waitUntil(lambda: tab.job is None, timeout=30_000)
    assert "Cancelled" in tab.form.status.text() and tab.result is None
    assert analyses(window.sessions.session, "noise") == [] and tab.form.analyse.isEnabled()
