"""The operator's window: readable at 8 channels on a small screen, cursors and statistics, head
markers, the position workflow, the channel table and the session workbook."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from openpyxl import load_workbook
from PySide6.QtCore import Qt

from gyrosoft.acquisition.recording import head_angles
from gyrosoft.channels import in_celsius, in_g
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.storage.export import ExportOptions
from gyrosoft.storage.reading import read_export
from gyrosoft.ui import main_window as main_window_module
from gyrosoft.ui.export_flow import ExportRequest
from gyrosoft.ui.head_panel import next_position
from gyrosoft.ui.main_window import MainWindow

FAST = "sim:seed=5,pace=fast"


def record_for(qtbot, window, samples, settings=None):
    if settings is not None:
        window.apply_settings(settings)
    window.start()
    qtbot.waitUntil(
        lambda: window.recording is not None and window.recording.n_samples >= samples, timeout=10_000
    )
    window.stop()
    qtbot.waitUntil(lambda: not window.running and window.action_start.isEnabled(), timeout=3_000)


def test_eight_channels_at_1024x600_nothing_elided_or_overlapping(qtbot, window):
    window.apply_settings(AcquisitionSettings(step_ms=100, points=50, channels=8))
    window.resize(1024, 600)
    record_for(qtbot, window, 600)
    qtbot.waitUntil(lambda: window.plots.points_drawn() > 100, timeout=3000)
    qtbot.wait(50)  # one more layout pass after the last redraw
    header = window.table.horizontalHeader()
    metrics = header.fontMetrics()
    model = window.table_model
    for col in range(model.columnCount()):
        text = model.headerData(col, Qt.Orientation.Horizontal)
        assert header.sectionSize(col) >= metrics.horizontalAdvance(text) + 8, text  # not elided
    assert window.table.horizontalScrollBar().maximum() > 0  # it scrolls sideways instead
    assert window.table.horizontalScrollBar().isVisible()
    boxes = window.plots.text_boxes()
    assert len(boxes) >= 8 + 8  # a label per channel and ticks
    for i, (text_a, a) in enumerate(boxes):
        assert a.width() > 0 and a.height() > 0
        for text_b, b in boxes[i + 1 :]:
            assert not a.intersects(b), f"{text_a!r} {a} overlaps {text_b!r} {b}"
    # One time axis: ticks on the bottom plot only.
    assert [p.getAxis("bottom").isVisible() for p in window.plots.plots] == [False] * 7 + [True]
    assert window.fit_to_screen() is None and window.width() <= 1024


def test_the_window_fits_a_small_screen(qtbot, window):
    window.resize(3000, 3000)
    window.fit_to_screen()
    area = window.screen().availableGeometry()
    assert window.frameGeometry().width() <= area.width()
    assert window.frameGeometry().height() <= area.height()


def test_head_turns_are_markers_with_their_angles(qtbot, window):
    window.apply_settings(AcquisitionSettings(step_ms=100, points=50, channels=2))
    window.start()
    qtbot.waitUntil(lambda: window.running and window.recording.n_samples > 200, timeout=5000)
    for delta in (90.0, 180.0, 270.0):
        n = window.recording.n_samples
        window.head_panel.set_angles(0.0, delta)
        qtbot.waitUntil(lambda n=n: window.recording.n_samples > n + 150, timeout=5000)
    qtbot.waitUntil(lambda: len([m for m in window.plots.markers() if m.kind == "head"]) == 4, timeout=3000)
    window.stop()
    qtbot.waitUntil(lambda: not window.running, timeout=3000)
    heads = [m for m in window.plots.markers() if m.kind == "head"]
    assert [m.label for m in heads] == ["h 0°, δ 0°", "h 0°, δ 90°", "h 0°, δ 180°", "h 0°, δ 270°"]
    events = [e for e in window.recording.events if e.kind == "head"]
    assert [m.time_s for m in heads] == [e.index / window.recording.sample_rate_hz for e in events]


def test_cursor_statistics_equal_numpy_on_the_same_samples(qtbot, window):
    window.apply_settings(AcquisitionSettings(step_ms=100, points=100, channels=2))
    specs = window.workspace.channels
    window.apply_channels((in_g(specs[0]), in_celsius(specs[1])))
    record_for(qtbot, window, 3000)
    rec = window.recording
    window.plots.set_cursors((0.32, 1.79))  # 1,000 samples/s
    qtbot.waitUntil(lambda: window.readout.stats is not None and window.readout.stats.n == 1470, timeout=3000)
    _, codes = rec.rows(0, rec.n_samples)
    i0, i1 = 320, 1790
    volts = rec.conversion.to_volts(codes[i0:i1])
    g = volts[:, 0] / 1.0  # 1 mA/g over 1 kΩ: 1 V/g
    celsius = volts[:, 1] / 8e-3 + 20 + 2.7 / 8e-3
    values = window.readout.values
    np.testing.assert_allclose(values["mean"], [g.mean(), celsius.mean()], rtol=1e-12)
    np.testing.assert_allclose(values["std"], [g.std(ddof=1), celsius.std(ddof=1)], rtol=1e-9)
    np.testing.assert_allclose(values["min"], [g.min(), celsius.min()], rtol=1e-12)
    np.testing.assert_allclose(values["max"], [g.max(), celsius.max()], rtol=1e-12)
    np.testing.assert_allclose(values["t1"][0], g[0], rtol=1e-12)
    assert "1470" in window.readout.span_label.text().replace(",", "")


def test_live_statistics_follow_the_recording(qtbot, window):
    window.apply_settings(AcquisitionSettings(step_ms=100, points=100, channels=1))
    window.start()
    qtbot.waitUntil(lambda: window.running and window.recording.n_samples > 300, timeout=5000)
    window.plots.set_cursors((0.05, 0.25))  # 1,000 samples/s: 200 samples, arrived already
    qtbot.waitUntil(lambda: window.readout.stats is not None and window.readout.stats.n == 200, timeout=3000)
    window.stop()
    qtbot.waitUntil(lambda: not window.running, timeout=3000)
    _, codes = window.recording.rows(50, 250)
    assert window.readout.stats.mean[0] == pytest.approx(codes[:, 0].astype(float).mean(), rel=1e-12)


def test_next_position_names_recordings_from_their_angles(qtbot, window):
    window.apply_settings(AcquisitionSettings(step_ms=100, points=50, channels=1))
    window.start()
    qtbot.waitUntil(lambda: window.running and window.recording.n_samples > 50, timeout=5000)
    window.browser.operator.setText("Kovalenko")
    window.browser.operator.editingFinished.emit()
    for _ in range(3):
        rid = window.recording.recording_id
        window.action_next_position.trigger()
        qtbot.waitUntil(
            lambda rid=rid: (
                window.running and window.recording.recording_id != rid and window.recording.n_samples > 50
            ),
            timeout=5000,
        )
    window.stop()
    qtbot.waitUntil(lambda: not window.running, timeout=3000)
    summaries = window.sessions.session.recordings()
    assert [s.name for s in summaries] == ["h 0°, δ 0°", "h 0°, δ 180°", "h 0°, δ 90°", "h 0°, δ 270°"]
    assert [s.operator for s in summaries] == ["Kovalenko"] * 4  # carried over
    for s in summaries:
        rec = window.sessions.session.recording(s.id)
        assert s.name == f"h 0°, δ {head_angles(rec.events)[1]:g}°"
    assert window.browser.table.item(1, 3).text() == "180"  # δ in the browser
    table = window.browser.table  # the names whole, on one line, however narrow the dock
    window.browser.resize(200, 400)
    for row in range(table.rowCount()):
        text = table.item(row, 0).text()
        assert table.columnWidth(0) >= table.fontMetrics().horizontalAdvance(text), text


def test_next_position_goes_on_from_where_the_head_stands_not_from_a_recording_shown(qtbot, window):
    """A recording with head turns shown from Recordings puts its first angle in the panel; Next
    position must still go on from the last angle set (the head did not move back)."""
    window.apply_settings(AcquisitionSettings(step_ms=100, points=50, channels=1))
    window.head_panel.set_angles(0.0, 0.0)
    window.start()
    qtbot.waitUntil(lambda: window.running and window.recording.n_samples > 50, timeout=5000)
    window.head_panel.set_angles(0.0, 90.0)  # a turn within the recording: the head now at δ = 90°
    qtbot.waitUntil(lambda: window.recording.n_samples > 120, timeout=5000)
    window.stop()
    qtbot.waitUntil(lambda: not window.running and window.action_start.isEnabled(), timeout=3000)
    first = window.sessions.session.recordings()[0].id
    window.show_recording(first)
    assert window.head_panel.angles() == (0.0, 0.0)  # the boxes show where that recording started
    assert window.head_panel.standing() == (0.0, 90.0)
    window.action_next_position.trigger()
    qtbot.waitUntil(lambda: window.running and window.recording.recording_id != first, timeout=5000)
    window.stop()
    qtbot.waitUntil(lambda: not window.running, timeout=3000)
    assert window.recording.name == "h 0°, δ 270°"  # after position 3 (δ 90°), not 2 (δ 180°)


def test_next_position_on_a_real_head_asks_the_operator(qtbot, window, monkeypatch):
    """A device without a simulated head: the operator turns the head and confirms the angles."""
    from fakes import ScriptedDevice, ramp

    from gyrosoft.acquisition.device import Block

    blocks = [Block(0, ramp(0, 100, channels=2))] * 1
    monkeypatch.setattr(main_window_module, "open_device", lambda spec: ScriptedDevice(list(blocks)))
    window.head_panel.show_angles(0.0, 0.0)
    window.action_next_position.trigger()
    dialog = window._position_dialog
    assert dialog is not None and "δ = 180°" in dialog.findChildren(type(window.readout.span_label))[0].text()
    dialog.delta.setValue(181.5)  # where the head really stands
    qtbot.keyClick(dialog, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: window.recording is not None and window.recording.n_samples >= 100, timeout=5000)
    window.stop()
    qtbot.waitUntil(lambda: not window.running, timeout=5000)
    rec = window.recording
    assert rec.name == "h 0°, δ 181.5°"
    head = [e for e in rec.events if e.kind == "head"]
    assert head and head[0].data == {"h_deg": 0.0, "delta_deg": 181.5, "source": "operator"}


def test_the_session_workbook_summary_equals_numpy(qtbot, window, tmp_path):
    window.apply_settings(AcquisitionSettings(step_ms=100, points=50, channels=2))
    specs = window.workspace.channels
    window.apply_channels((in_g(specs[0]), specs[1]))
    for delta in (0.0, 180.0):
        window.head_panel.set_angles(0.0, delta)
        record_for(qtbot, window, 300)
    target = tmp_path / "session.xlsx"
    request = ExportRequest(target, ExportOptions(), open_after=False, whole_session=True)
    job = window.run_export(request)
    with qtbot.waitSignal(job.done, timeout=20_000):
        pass
    book = load_workbook(target, read_only=True)
    assert book.sheetnames[0] == "Summary" and "1 h 0°, δ 0°" in book.sheetnames
    rows = list(book["Summary"].iter_rows(values_only=True))
    head, body = rows[0], rows[1:]
    assert head[:4] == ("Recording", "h, deg", "δ, deg", "n")
    assert "mean AT-1104, g" in head
    session = window.sessions.session
    for row, summary in zip(body, session.recordings(), strict=True):
        rec = session.recording(summary.id)
        volts = rec.conversion.to_volts(rec.rows(0, rec.n_samples)[1])
        assert row[0] == summary.name and row[2] == head_angles(rec.events)[1]
        assert row[3] == rec.n_samples
        np.testing.assert_allclose([row[4], row[6]], volts.mean(0), rtol=1e-12)
        np.testing.assert_allclose([row[5], row[7]], volts.std(0, ddof=1), rtol=1e-9)
        np.testing.assert_allclose(row[head.index("mean AT-1104, g")], volts[:, 0].mean(), rtol=1e-12)


def test_text_and_csv_with_a_decimal_comma_read_back_exactly(qtbot, window, tmp_path):
    window.apply_settings(AcquisitionSettings(step_ms=100, points=50, channels=2))
    specs = window.workspace.channels
    window.apply_channels((in_g(specs[0]), in_celsius(specs[1])))
    record_for(qtbot, window, 200)
    rec = window.recording
    for name in ("comma.txt", "comma.csv"):
        request = ExportRequest(tmp_path / name, ExportOptions(decimal=","), open_after=False)
        job = window.run_export(request)
        with qtbot.waitSignal(job.done, timeout=10_000):
            pass
        text = (tmp_path / name).read_text(encoding="utf-8")
        data_line = text.splitlines()[-1]
        assert "," in data_line and "." not in data_line
        assert "time_s" in text and "channel_0_g" in text and "channel_1_degC" in text
        back = read_export(tmp_path / name)
        assert np.array_equal(back.codes, rec.rows(0, rec.n_samples)[1])


def test_the_channel_table_is_remembered_per_device_kind(qtbot, config_dir):
    first = MainWindow(device_spec="sim:seed=1", settings_file=SettingsFile(config_dir / "s.json"))
    specs = first.workspace.channels
    assert [s.name for s in specs[:2]] == ["AT-1104", "Temperature"]
    first.apply_channels((replace(in_g(specs[0]), name="X axis"), *specs[1:]))
    first.close()
    again = MainWindow(device_spec="sim:seed=1", settings_file=SettingsFile(config_dir / "s.json"))
    assert again.workspace.channels[0].name == "X axis" and again.workspace.channels[0].unit == "g"
    assert again.table_model.headerData(1, Qt.Orientation.Horizontal) == "X axis, g"
    again.close()


def test_overlay_puts_every_shown_channel_in_one_plot(qtbot, window):
    window.apply_settings(AcquisitionSettings(step_ms=100, points=50, channels=3))
    record_for(qtbot, window, 100)
    window.action_overlay.trigger()
    assert len(window.plots.plots) == 1 and window.plots.points_drawn() > 0
    window.action_overlay.trigger()
    assert len(window.plots.plots) == 3


def test_the_factory_positions_follow_in_order():
    assert next_position(0.0, 0.0) == (0.0, 180.0)
    assert next_position(0.0, 180.0) == (0.0, 90.0)
    assert next_position(0.0, 90.0) == (0.0, 270.0)
    assert next_position(0.0, 270.0) == (0.0, 0.0)
    assert next_position(30.0, 45.0) == (0.0, 0.0)


def test_the_row_header_is_as_wide_as_the_last_sample_index(qtbot, window):
    """The vertical header is sized from the last row's label alone: that label, the widest, is
    shown whole, and the header grows as the indices gain digits."""
    window.apply_settings(AcquisitionSettings(step_ms=100, points=500, channels=2))  # 5 kS/s
    window.show()
    header = window.table.verticalHeader()
    record_for(qtbot, window, 1_200)
    qtbot.waitUntil(lambda: window.table_model.rowCount() == window.recording.n_samples, timeout=3000)
    last = str(window.recording.n_samples - 1)
    assert len(last) == 4
    four_digits = header.sizeHint().width()
    assert four_digits >= header.fontMetrics().horizontalAdvance(last)
    window.start()
    qtbot.waitUntil(lambda: window.recording.n_samples > 10_000, timeout=10_000)
    window.stop()
    qtbot.waitUntil(lambda: not window.running, timeout=3000)
    qtbot.waitUntil(lambda: window.table_model.rowCount() == window.recording.n_samples, timeout=3000)
    last = str(window.recording.n_samples - 1)
    assert header.sizeHint().width() > four_digits
    assert header.sizeHint().width() >= header.fontMetrics().horizontalAdvance(last)


def test_axis_texts_fit_their_axes_when_the_text_is_enlarged(qtbot, config_dir):
    """Windows' "Make text bigger" enlarges the font: axis sizes fixed in pixels clipped the
    tick labels (64 px for a label of a 16-point font is too narrow)."""
    from PySide6.QtGui import QFont, QGuiApplication

    old = QGuiApplication.font()
    big = QFont(old)
    big.setPointSizeF(old.pointSizeF() * 1.8)
    QGuiApplication.setFont(big)
    w = MainWindow(device_spec="sim:seed=5", settings_file=SettingsFile(config_dir / "settings.json"))
    try:
        w.show()
        qtbot.waitExposed(w)
        record_for(qtbot, w, 600, AcquisitionSettings(step_ms=100, points=50, channels=2))
        qtbot.waitUntil(lambda: w.plots.points_drawn() > 100, timeout=3000)
        from PySide6.QtGui import QImage, QPainter

        image = QImage(4, 4, QImage.Format.Format_ARGB32)
        painter = QPainter(image)
        checked = 0
        try:
            for plot in w.plots.plots:
                for name in ("left", "bottom"):
                    axis = plot.getAxis(name)
                    if not axis.isVisible():
                        continue
                    bounds = axis.boundingRect()
                    texts = axis.generateDrawSpecs(painter)[2]
                    # pyqtgraph leaves out the labels that do not fit: an axis without numbers.
                    assert len(texts) >= 2, f"{name} axis shows {[t for *_, t in texts]}"
                    for rect, _flags, text in texts:
                        checked += 1
                        assert bounds.contains(rect), f"{name} tick {text!r} {rect} outside {bounds}"
        finally:
            painter.end()
        assert checked >= 6
    finally:
        w.close()
        w.deleteLater()
        QGuiApplication.setFont(old)
