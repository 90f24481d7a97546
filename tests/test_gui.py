"""The window, driven as a user would: clicks, keys and dialogs, offscreen."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fakes import ScriptedDevice, ramp
from openpyxl import load_workbook
from PySide6.QtCore import Qt, QTimer
from PySide6.QtWidgets import QApplication, QDialogButtonBox, QLineEdit, QMessageBox

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.device import Block, DeviceError
from gyrosoft.acquisition.engine import State
from gyrosoft.acquisition.ring import RingBuffer
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.storage.export import ExportOptions
from gyrosoft.ui import main_window as main_window_module
from gyrosoft.ui.axes_dialog import AxesDialog
from gyrosoft.ui.export_flow import ExportRequest
from gyrosoft.ui.main_window import MainWindow
from gyrosoft.ui.plots import PALETTE, AxesConfig, LivePlots
from gyrosoft.ui.settings_dialog import SettingsDialog

ACTIONS = (
    "action_start",
    "action_stop",
    "action_settings",
    "action_axes",
    "action_save_picture",
    "action_export_excel",
    "action_export_text",
)


def click(qtbot, window, action_name):
    """Click the action's toolbar button, as the operator would."""
    action = getattr(window, action_name)
    toolbar = next(o for o in action.associatedObjects() if o.metaObject().className() == "QToolBar")
    qtbot.mouseClick(toolbar.widgetForAction(action), Qt.MouseButton.LeftButton)


def acquire(qtbot, window, samples):
    click(qtbot, window, "action_start")
    qtbot.waitUntil(
        lambda: window.recording is not None and window.recording.n_samples >= samples, timeout=10_000
    )
    click(qtbot, window, "action_stop")
    qtbot.waitUntil(
        lambda: not window.running and not window.timer.isActive() and window.action_start.isEnabled(),
        timeout=2_000,
    )


def when_modal(qtbot, handler):
    """Run *handler(dialog)* on the next modal dialog, from inside its exec() loop."""

    def poll():
        dialog = QApplication.activeModalWidget()
        if dialog is None:
            QTimer.singleShot(20, poll)
        else:
            handler(dialog)

    QTimer.singleShot(0, poll)


def test_actions_exist_by_name_in_menus_and_toolbar(window):
    for name in ACTIONS:
        action = getattr(window, name)
        assert action.objectName() == name
        kinds = {o.metaObject().className() for o in action.associatedObjects()}
        assert {"QMenu", "QToolBar"} <= kinds, name
    assert window.action_export_excel.shortcut().toString() == "Ctrl+E"
    assert window.action_start.isEnabled() and not window.action_stop.isEnabled()
    assert not window.action_export_excel.isEnabled()  # nothing recorded yet


def test_start_shows_data_in_plot_table_and_status_then_stop(qtbot, window):
    window.apply_settings(AcquisitionSettings(step_ms=100, points=100, channels=2))  # 1 kS/s
    click(qtbot, window, "action_start")
    qtbot.waitUntil(lambda: window.running and window.recording.n_samples > 300, timeout=5000)
    assert not window.action_start.isEnabled() and window.action_stop.isEnabled()
    assert not window.action_settings.isEnabled()
    qtbot.waitUntil(lambda: window.plots.points_drawn() > 100, timeout=2000)
    qtbot.waitUntil(lambda: window.table_model.rowCount() > 300, timeout=2000)
    x, y = window.plots.curves[0].getData()
    assert np.all(np.diff(x) >= 0) and abs(np.nanmean(y) - 1.02) < 0.02  # +1 g, about 1 V
    assert window.table_model.columnCount() == 3
    index, t, volts = window.table_model.sample(10)
    assert index == 10 and t == pytest.approx(0.010)
    assert np.array_equal(volts, window.recording.conversion.to_volts(window.recording.rows(10, 11)[1][0]))
    assert window.table_model.headerData(1, Qt.Orientation.Horizontal) == "AT-1104, V"
    assert "Recorded:" in window.status.labels["recorded"].text()
    assert window.status.labels["lost"].text() == "Lost: 0"
    assert "1 000 S/s × 2 ch" in window.status.labels["rate"].text()
    click(qtbot, window, "action_stop")
    qtbot.waitUntil(
        lambda: window.engine.state is State.FINISHED and window.action_start.isEnabled(), timeout=1000
    )
    assert window.action_start.isEnabled() and not window.action_stop.isEnabled()
    assert window.action_export_excel.isEnabled()
    recorded = window.recording.n_samples
    qtbot.waitUntil(lambda: window.table_model.rowCount() == recorded, timeout=1000)
    idx, _ = window.recording.rows(0, recorded)
    assert np.array_equal(idx, np.arange(recorded))


def test_export_xlsx_and_txt_and_read_them_back(qtbot, window, tmp_path):
    acquire(qtbot, window, 60)
    rec = window.recording
    _, codes = rec.rows(0, rec.n_samples)
    expected = rec.conversion.to_volts(codes)
    for name in ("run.xlsx", "run.txt"):
        job = window.run_export(ExportRequest(tmp_path / name, ExportOptions(), open_after=False))
        with qtbot.waitSignal(job.done, timeout=10_000) as blocker:
            pass
        assert blocker.args[0] == str(tmp_path / name) and blocker.args[1] == ""
    rows = list(load_workbook(tmp_path / "run.xlsx", read_only=True)["Data"].iter_rows(values_only=True))
    assert np.array_equal(np.array(rows[1:])[:, 1:], expected)
    lines = [
        ln for ln in (tmp_path / "run.txt").read_text(encoding="utf-8").splitlines() if not ln.startswith("#")
    ]
    data = np.array([[float(v) for v in ln.split("\t")] for ln in lines[1:]])
    assert np.allclose(data[:, 1:], expected, rtol=1e-8)
    assert "Exported" in window.statusBar().currentMessage()


def test_ctrl_e_opens_the_excel_export_and_writes_the_file(qtbot, window, tmp_path):
    acquire(qtbot, window, 30)
    target = tmp_path / "ctrl-e.xlsx"
    seen = {}

    def fill(dialog):
        seen["title"] = dialog.windowTitle()
        dialog.findChild(QLineEdit, "export_path").setText(str(target))
        dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).click()

    when_modal(qtbot, fill)
    window.activateWindow()
    qtbot.keyClick(window, Qt.Key.Key_E, Qt.KeyboardModifier.ControlModifier)
    qtbot.waitUntil(target.exists, timeout=10_000)
    assert seen["title"] == "Export to Excel"
    qtbot.waitUntil(lambda: window.export_job is None, timeout=5000)
    assert load_workbook(target, read_only=True).sheetnames[:2] == ["Data", "Metadata"]


def test_settings_dialog_marks_bad_fields_and_disables_ok(qtbot):
    dialog = SettingsDialog(AcquisitionSettings())
    qtbot.addWidget(dialog)
    ok = dialog.ok_button
    assert ok.isEnabled()
    assert "100 samples/s per channel" in dialog.derived.text() and "10 ms" in dialog.derived.text()
    dialog.points.setText("5000")
    assert "10 000 samples/s" in dialog.derived.text() and "100 µs" in dialog.derived.text()
    dialog.step.setText("abc")
    assert not ok.isEnabled()
    assert "“abc” is not a number" in dialog.errors["step_ms"].text()
    assert not dialog.errors["step_ms"].isHidden()
    dialog.step.setText("1")
    dialog.points.setText("1000")
    assert not ok.isEnabled() and "shortest is 10 µs" in dialog.errors["points"].text()
    dialog.points.setText("10")
    dialog.gain.setText("0")
    assert not ok.isEnabled() and "Gain must be from" in dialog.errors["gain"].text()
    dialog.gain.setText("2,5")  # a comma decimal is accepted
    dialog.range.setCurrentIndex(dialog.range.count() - 1)  # custom range
    dialog.vmin.setText("3")
    dialog.vmax.setText("1")
    assert not ok.isEnabled() and "upper end" in dialog.errors["vmax"].text()
    dialog.vmax.setText("3.3")
    dialog.vmin.setText("0")
    dialog.length.setText("-5")
    assert not ok.isEnabled() and "Recording length" in dialog.errors["length_s"].text()
    dialog.length.setText("60")
    assert ok.isEnabled() and dialog.errors["gain"].isHidden()
    assert dialog.settings() == AcquisitionSettings(
        step_ms=1, points=10, channels=2, gain=2.5, vmin=0, vmax=3.3, length_s=60
    )


def test_settings_from_the_dialog_persist_to_the_next_window(qtbot, config_dir, window):
    def change(dialog):
        dialog.points.setText("250")
        dialog.channels.setValue(4)
        dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).click()

    when_modal(qtbot, change)
    window.action_settings.trigger()
    assert window.settings.points == 250 and window.settings.channels == 4
    again = MainWindow(device_spec="sim", settings_file=SettingsFile(config_dir / "settings.json"))
    qtbot.addWidget(again)
    assert again.settings == window.settings
    assert "500 S/s × 4 ch" in again.status.labels["rate"].text()


def test_axes_dialog_applies_ranges_to_the_plot(qtbot, window):
    acquire(qtbot, window, 50)

    def fixed(dialog):
        dialog.x_fixed.setChecked(True)
        dialog.x_min.setText("0")
        dialog.x_max.setText("0.2")
        dialog.y_auto.setChecked(False)
        dialog.y_min.setText("0.9")
        dialog.y_max.setText("1.1")
        dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).click()

    when_modal(qtbot, fixed)
    window.action_axes.trigger()
    assert window.plots.axes == AxesConfig("fixed", 10.0, 0.0, 0.2, False, 0.9, 1.1)
    (x0, x1), (y0, y1) = window.plots.plots[0].getViewBox().viewRange()
    assert (x0, x1) == pytest.approx((0.0, 0.2)) and (y0, y1) == pytest.approx((0.9, 1.1))
    assert not window.action_follow.isChecked()
    x, _ = window.plots.curves[0].getData()
    assert x.min() >= -0.02 and x.max() <= 0.22  # only what is in view was drawn
    window.action_follow.trigger()
    assert window.plots.axes.x_mode == "all" and window.action_follow.isChecked()


def test_axes_dialog_refuses_an_empty_range(qtbot, window):
    dialog = AxesDialog(AxesConfig(), lambda axes: None)
    qtbot.addWidget(dialog)
    dialog.x_fixed.setChecked(True)
    dialog.x_min.setText("5")
    dialog.x_max.setText("2")
    assert not dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).isEnabled()
    assert "end after it begins" in dialog.error.text()


def test_save_picture_png_and_svg(qtbot, window, tmp_path):
    tmp_path = tmp_path / "pictures"
    tmp_path.mkdir()
    acquire(qtbot, window, 30)
    window.save_picture(tmp_path / "plot.png")
    window.save_picture(tmp_path / "plot.svg")
    assert (tmp_path / "plot.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = ET.parse(tmp_path / "plot.svg").getroot()
    curves = [p for p in svg.iter("{http://www.w3.org/2000/svg}polyline") if p.get("stroke") in PALETTE]
    assert len(curves) == 2 and len(curves[0].get("points").split()) > 20
    labels = {t.text for t in svg.iter("{http://www.w3.org/2000/svg}text")}
    assert "AT-1104, V" in labels and any(t.startswith("Time (") for t in labels)  # s or ms
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plot.png", "plot.svg"]


def test_dividing_head_panel_moves_the_simulated_head_while_recording(qtbot, window):
    window.apply_settings(AcquisitionSettings(step_ms=100, points=100, channels=1))
    click(qtbot, window, "action_start")
    qtbot.waitUntil(lambda: window.running and window.recording.n_samples > 100, timeout=5000)
    qtbot.mouseClick(
        window.head_panel.findChild(type(window.head_panel.set_button), "head_position_2"),
        Qt.MouseButton.LeftButton,
    )
    qtbot.waitUntil(lambda: len(window.recording.events) == 2, timeout=2000)
    moved_at = window.recording.events[1].index
    assert window.recording.events[1].data == {"h_deg": 0.0, "delta_deg": 180.0}
    qtbot.waitUntil(lambda: window.recording.n_samples > moved_at + 50, timeout=3000)
    click(qtbot, window, "action_stop")
    _, codes = window.recording.rows(0, window.recording.n_samples)
    v = window.recording.conversion.to_volts(codes[:, 0])
    assert v[:moved_at].mean() == pytest.approx(1.02, abs=0.02)
    assert v[moved_at:].mean() == pytest.approx(-1.0, abs=0.03)


def test_a_device_failure_is_shown_and_the_data_kept(qtbot, window, monkeypatch):
    blocks = [Block(0, ramp(0, 100)), DeviceError("the port /dev/ttyACM0 was closed")]
    monkeypatch.setattr(main_window_module, "open_device", lambda spec: ScriptedDevice(blocks))
    window.action_start.trigger()
    qtbot.waitUntil(lambda: window.engine.state is State.FAILED, timeout=3000)
    qtbot.waitUntil(lambda: window.findChild(QMessageBox, "warning_box") is not None, timeout=1000)
    box = window.findChild(QMessageBox, "warning_box")
    assert "/dev/ttyACM0 was closed" in box.text() and "100 samples" in box.text()
    assert window.recording.n_samples == 100
    assert window.action_export_excel.isEnabled() and window.action_start.isEnabled()
    box.accept()


def test_every_run_is_a_recording_kept_in_the_session(qtbot, window):
    acquire(qtbot, window, 20)
    acquire(qtbot, window, 20)
    summaries = window.sessions.session.recordings()
    assert [s.name for s in summaries] == ["h 0°, δ 0°", "h 0°, δ 0° (2)"]
    assert all(s.state == "complete" and s.n_samples >= 20 for s in summaries)
    assert window.browser.table.rowCount() == 2 and window.browser.current_id() == summaries[1].id


def test_closing_while_acquiring_stops_the_engine(qtbot, window, monkeypatch):
    click(qtbot, window, "action_start")
    qtbot.waitUntil(lambda: window.running and window.recording.n_samples > 10, timeout=5000)
    engine = window.engine
    assert window.close()  # nothing to ask: the samples are in the session file
    assert not engine.running and engine.state is State.FINISHED


def big_recording(rows: int, channels: int = 2):
    """A recording of *rows* samples made without a device (a ramp of codes)."""
    from datetime import datetime, timezone

    from gyrosoft.acquisition.adc import Conversion
    from gyrosoft.acquisition.device import DeviceInfo, StreamFormat
    from gyrosoft.acquisition.recording import MemoryRecording, RecordingInfo

    rec = MemoryRecording()
    settings = AcquisitionSettings(step_ms=10, points=1, channels=channels)
    rec.begin(
        RecordingInfo(
            settings,
            StreamFormat(channels, 100.0, Conversion(12, -5, 5, 1)),
            DeviceInfo("test", "Test"),
            datetime.now(timezone.utc),
        )
    )
    rec.append(0, ramp(0, rows, channels))
    return rec


def test_table_of_a_million_samples_reads_only_the_pages_shown(qtbot):
    from gyrosoft.ui.table_model import PAGES_KEPT, SamplesTableModel

    model = SamplesTableModel()
    model.set_recording(big_recording(1_000_000))
    assert model.rowCount() == 1_000_000
    last = model.index(999_999, 1)
    assert model.data(last) == f"{(999_999 % 4096) * 10 / 4096 - 5:.4f}"
    assert model.headerData(999_999, Qt.Orientation.Vertical) == "999999"
    for row in range(0, 1_000_000, 10_007):
        model.data(model.index(row, 2))
    assert len(model._pages) <= PAGES_KEPT


def test_an_hour_of_data_is_drawn_in_a_few_thousand_points(qtbot):
    from gyrosoft.acquisition.ring import RingBuffer
    from gyrosoft.ui.plots import LivePlots

    rec = big_recording(3600 * 100)
    ring = RingBuffer(1 << 21, 2)
    ring.write(0, rec.rows(0, rec.n_samples)[1])
    plots = LivePlots()
    qtbot.addWidget(plots)
    plots.resize(1000, 600)
    plots.show()
    qtbot.waitExposed(plots)
    plots.set_source(ring, 100.0, rec.conversion, 2)
    plots.redraw()
    assert 0 < plots.points_drawn() <= 4 * 1000
    x, y = plots.curves[0].getData()
    assert x.min() < 3.6 and x.max() > 3596.4  # within a pixel (3.6 s) of both ends
    assert y.min() == pytest.approx(-5.0) and y.max() == pytest.approx(5 - 10 / 4096)  # every extreme kept
    assert not plots.redraw()  # nothing changed: nothing redrawn


def test_cancelling_a_long_export_leaves_no_file(qtbot, window, tmp_path):
    tmp_path = tmp_path / "exports"
    tmp_path.mkdir()
    window.workspace.set_recording(big_recording(300_000))
    target = tmp_path / "long.xlsx"
    job = window.run_export(ExportRequest(target, ExportOptions(), open_after=False))
    job.dialog.canceled.emit()  # what its Cancel button sends
    with qtbot.waitSignal(job.done, timeout=20_000) as blocker:
        pass
    assert blocker.args == [None, "", True]
    assert list(tmp_path.iterdir()) == []
    assert "cancelled" in window.statusBar().currentMessage()


def test_open_after_export_hands_the_file_to_the_system(qtbot, window, tmp_path, monkeypatch):
    opened = []
    monkeypatch.setattr(
        main_window_module.QDesktopServices, "openUrl", lambda url: opened.append(url.toLocalFile())
    )
    acquire(qtbot, window, 10)
    job = window.run_export(ExportRequest(tmp_path / "o.txt", ExportOptions(), open_after=True))
    with qtbot.waitSignal(job.done, timeout=10_000):
        pass
    assert opened == [str(tmp_path / "o.txt")]


def test_before_start_the_plots_and_table_show_the_configured_channels(qtbot, window):
    assert len(window.plots.plots) == 2
    assert window.table_model.columnCount() == 3 and window.table_model.rowCount() == 0
    window.apply_settings(AcquisitionSettings(channels=4))
    assert len(window.plots.plots) == 4 and window.table_model.columnCount() == 5


def test_the_next_session_opens_on_the_device_used_last(qtbot, window, config_dir):
    acquire(qtbot, window, 5)
    again = MainWindow(settings_file=SettingsFile(config_dir / "settings.json"))
    qtbot.addWidget(again)
    assert again.device_spec == "sim:seed=5"


def test_the_settings_dialog_shows_the_range_preset_in_use(qtbot):
    dialog = SettingsDialog(AcquisitionSettings(vmin=0.0, vmax=3.3))
    qtbot.addWidget(dialog)
    assert dialog.range.currentText() == "0 … 3.3 V" and not dialog.custom_range.isEnabled()
    custom = SettingsDialog(AcquisitionSettings(vmin=-1.5, vmax=1.5))
    qtbot.addWidget(custom)
    assert custom.range.currentText() == "Custom" and custom.custom_range.isEnabled()


def test_all_data_takes_time_ahead_in_steps_while_recording_and_fits_once_stopped(qtbot):
    """While data keep coming, "All data" shows more time than recorded (2 %, at least 0.5 s)
    and moves its time axis only when the data reach its end (each frame then only sets the
    curves); with no new data it fits them exactly."""
    plots = LivePlots()
    qtbot.addWidget(plots)
    plots.resize(800, 400)
    plots.show()
    ring = RingBuffer(200_000, 1)
    plots.set_source(ring, 1000.0, Conversion(12, -5.0, 5.0, 1.0), 1)
    rng = np.random.default_rng(3)

    def grow_to(end: int) -> tuple[float, float]:
        start = ring.span()[1]
        ring.write(start, rng.integers(0, 4096, (end - start, 1), dtype=np.uint16))
        plots.redraw()
        return tuple(plots.plots[0].getViewBox().viewRange()[0])

    assert grow_to(10_000) == pytest.approx((0.0, 10.5))  # growing: at least 0.5 s ahead
    assert grow_to(10_400) == pytest.approx((0.0, 10.5))  # still inside: the axis stays put
    assert grow_to(10_600) == pytest.approx((0.0, 11.1))  # beyond its end: one step
    assert grow_to(100_000) == pytest.approx((0.0, 102.0))  # 2 % of a long recording
    assert grow_to(101_900) == pytest.approx((0.0, 102.0))
    plots.redraw()  # no new data: fits them exactly
    assert tuple(plots.plots[0].getViewBox().viewRange()[0]) == pytest.approx((0.0, 101.9))
