"""The calibration tab, driven as an operator would: guided plans on the simulator (unattended)
and on a head turned by hand (confirmed with Enter), flags and measuring again, positions from
recordings, a CSV and still segments, Apply, the frequency check, and what the session keeps."""

from __future__ import annotations

import math
import random
import xml.etree.ElementTree as ET
from dataclasses import replace
from datetime import datetime, timezone

import numpy as np
import pytest
from PySide6.QtCore import Qt
from scipy.optimize import brentq

from gyrosoft.acquisition import simulator as simulator_module
from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.device import DeviceInfo, StreamFormat
from gyrosoft.acquisition.recording import RecordingInfo
from gyrosoft.acquisition.sim_model import SimParams
from gyrosoft.acquisition.simulator import SimulatorDevice
from gyrosoft.bench import STANDARD_GRAVITY, normal_gravity
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.studies.positions import positions_from_session
from gyrosoft.studies.store import stored_calibrations
from gyrosoft.ui import main_window as main_window_module
from gyrosoft.ui.main_window import MainWindow
from gyrosoft.ui.tabs.calibration import tables
from gyrosoft.ui.tabs.calibration.texts import number

P = SimParams()
G_RATIO = normal_gravity(P.latitude_deg, P.height_m) / STANDARD_GRAVITY
#: the simulator's scale factor per local g, along its (misaligned) input axis
K_SIM = P.load_ohm * P.scale_ma_per_g * 1e-3 * G_RATIO / math.sqrt(1 + P.alpha_rad**2 + P.beta_rad**2)
SETTINGS = AcquisitionSettings(step_ms=100, points=100, channels=2)  # one measurement: 100 samples


@pytest.fixture(autouse=True)
def seeded_runs(monkeypatch):
    """Every run of the simulator draws its own seed, as it does unseeded, but reproducibly: a
    plan's positions get independent noise (a seed given in the spec would repeat one noise
    record at every position)."""
    rng = random.Random(20240607)
    monkeypatch.setattr(simulator_module.secrets, "randbits", lambda bits: rng.getrandbits(bits))


@pytest.fixture
def make_window(qtbot, config_dir):
    windows = []

    def make(spec: str = "sim:pace=fast", settings: AcquisitionSettings = SETTINGS) -> MainWindow:
        w = MainWindow(device_spec=spec, settings_file=SettingsFile(config_dir / "settings.json"))
        w.apply_settings(settings)
        w.resize(1400, 900)
        w.show()
        qtbot.waitExposed(w)
        w.tabs.setCurrentWidget(w.calibration_tab)
        windows.append(w)
        return w

    yield make
    for w in windows:
        if w.engine is not None:
            w.engine.stop(2.0)
        w.close()


def page_of(window):
    page = window.calibration_tab.positions
    page.plan_box.settle.setValue(0.0)
    return page


def idle(page) -> bool:
    """The plan is over and every measurement and result is in."""
    return not page.sequencer.active and not page._measuring and page._result_job is None


def test_a_least_squares_plan_runs_unattended_and_its_results_are_in_the_tab(qtbot, make_window, tmp_path):
    window = make_window()
    page = page_of(window)
    page.plan_box.set_kind("least_squares")  # δ every 30° at h = 0° and 45°
    assert page.method_box.current_method() == "least_squares"
    # Before measuring: what the plan will determine
    qtbot.waitUntil(lambda: "Determined: K, Δa, μ33, μ34." in page.plan_check.text())
    assert "Not determined: δM." in page.plan_check.text()

    qtbot.mouseClick(page.start_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: idle(page) and page.stored_box.count() == 1, timeout=30_000)

    result = page.run.result
    assert len(page.positions) == 24 and not any(p.flags for p in page.positions)
    assert {p.name: p.estimable for p in result.parameters} == {
        "K": True,
        "dM": False,
        "da": True,
        "mu33": True,
        "mu34": True,
    }
    k = result.parameter("K")
    assert abs(k.value - K_SIM) < 2 * k.std, (k.value, k.std, K_SIM)
    assert page.result.parameter("K")[1:4] == [number(k.value, k.std), page.result.parameter("K")[2], "V/g"]
    assert page.result.parameter("δM")[1] == "not determined"
    assert "rank 4 of 5 columns" in page.result.summary.text()
    assert "Kz and Kz·δM enter only as K" in page.result.notes.text()
    assert page.result.figure.residuals.getData()[0].size == 24
    assert page.result.residuals.rowCount() == 24
    assert window.settings.length_s == 0  # the plan's recording length was the plan's only

    # One recording per position, named from its angles, that the CLI's loading reads the same
    session = window.sessions.session
    summaries = session.recordings()
    assert [s.name for s in summaries[:2]] == ["h 0°, δ 0°", "h 0°, δ 30°"] and len(summaries) == 24
    again = positions_from_session(session)
    assert [p.mean_v for p in again.positions] == [p.mean_v for p in page.positions]

    # Kept in the session: plan positions and result
    [kept] = stored_calibrations(session)
    assert kept.run.result.parameter("K").value == k.value and len(kept.positions) == 24

    # Every table exported, the plots saved
    tables.write_csv(tmp_path / "parameters.csv", *tables.contents(page.result.parameters))
    assert (tmp_path / "parameters.csv").read_text(encoding="utf-8-sig").splitlines()[1].startswith("K,")
    page.result.save_figure(tmp_path / "plots.svg")
    svg = ET.parse(tmp_path / "plots.svg").getroot()
    assert len([c for c in svg.iter("{http://www.w3.org/2000/svg}circle")]) >= 48  # residuals and points
    page.result.save_figure(tmp_path / "plots.png")
    assert (tmp_path / "plots.png").read_bytes()[:4] == b"\x89PNG"

    # Apply: channel 0 in g from now on, recorded as the calibration's
    page.apply_unit.setCurrentIndex(0)
    qtbot.mouseClick(page.apply_button, Qt.MouseButton.LeftButton)
    spec = window.workspace.channels[0]
    da = result.parameter("da").value
    assert spec.unit == "g" and spec.source.startswith("calibration")
    assert spec.value(k.value * (0.5 + da)) == pytest.approx(0.5, abs=1e-9)


class HandTurnedBench:
    """The simulated bench with a head the program cannot turn (no SupportsHead), as a real
    ODG-10: the operator — the test — turns it; nothing but the operator's word says where."""

    def __init__(self, head: list[float]) -> None:
        self.inner = SimulatorDevice(SimParams(pace="fast"))
        self.physical_head = head

    def open(self):
        return self.inner.open()

    def configure(self, settings):
        return self.inner.configure(settings)

    def start(self) -> None:
        self.inner.set_head(*self.physical_head)
        self.inner.start()

    def read_block(self, timeout_s):
        block = self.inner.read_block(timeout_s)
        return replace(block, events=tuple(e for e in block.events if e.kind != "head"))

    def stop(self) -> None:
        self.inner.stop()

    def close(self) -> None:
        self.inner.close()


def test_positions_confirmed_by_hand_as_on_the_real_bench(qtbot, make_window, monkeypatch):
    head = [0.0, 0.0]
    monkeypatch.setattr(main_window_module, "open_device", lambda spec: HandTurnedBench(head))
    window = make_window()
    page = page_of(window)
    assert not window.head_panel.controllable
    page.plan_box.set_kind("factory")
    page.plan_box.measurements.setValue(3)
    qtbot.mouseClick(page.start_button, Qt.MouseButton.LeftButton)

    confirmed = []
    for k in range(4):
        if k == 2:  # the operator pauses the plan, and goes on later
            qtbot.waitUntil(lambda: page.prompt.confirm_button.isEnabled())
            qtbot.mouseClick(page.prompt.stop_button, Qt.MouseButton.LeftButton)
            assert not page.sequencer.active and page.continue_button.isEnabled()
            assert "2 positions to go" in page.prompt.state.text()
            qtbot.mouseClick(page.continue_button, Qt.MouseButton.LeftButton)
        qtbot.waitUntil(lambda: page.prompt.confirm_button.isEnabled(), timeout=10_000)
        assert not window.running  # nothing is recorded before the operator confirms
        h, d = page.prompt.angles()
        assert page.prompt.big.text() == f"h = {h:g}°, δ = {d:g}°"
        head[:] = [h, d]  # turns the head by hand
        confirmed.append((h, d))
        if k == 1:  # the button, or Enter: on the button, or anywhere in the tab
            qtbot.mouseClick(page.prompt.confirm_button, Qt.MouseButton.LeftButton)
        elif k == 3:
            page.table.setFocus()
            qtbot.keyClick(page.table, Qt.Key.Key_Enter)
        else:
            qtbot.keyClick(page.prompt.confirm_button, Qt.Key.Key_Return)
        qtbot.waitUntil(lambda: not page.prompt.confirm_button.isEnabled())
    qtbot.waitUntil(lambda: idle(page) and page.stored_box.count() == 1, timeout=20_000)

    assert confirmed == [(0.0, 0.0), (0.0, 180.0), (0.0, 90.0), (0.0, 270.0)]
    session = window.sessions.session
    for summary, (h, d) in zip(session.recordings(), confirmed, strict=True):
        [event] = session.recording(summary.id).events  # the operator's word, at the first sample
        assert event.kind == "head" and event.data == {"h_deg": h, "delta_deg": d, "source": "operator"}
    result = page.run.result
    assert result.readings == (3, 3, 3, 3)
    assert abs(result.ku_v_per_g.value - K_SIM) < 4 * result.ku_v_per_g.std
    assert page.result.parameter("Ki")[6].startswith("pass")


def test_a_clipped_position_is_flagged_left_out_and_measured_again(qtbot, make_window):
    # Gain 5 on a −10…+5 V range: +1 g (about 5.06 V) clips, the other positions do not.
    window = make_window(settings=replace(SETTINGS, gain=5.0, vmin=-10.0, vmax=5.0))
    page = page_of(window)
    page.plan_box.set_kind("factory")
    page.plan_box.measurements.setValue(2)
    page.start_plan()
    qtbot.waitUntil(lambda: idle(page) and len(page.positions) == 4, timeout=20_000)
    first = page.positions[0]
    assert first.flags == ("clipped",) and not first.included
    assert page.model.data(page.model.index(0, 8)).startswith("clipped")
    assert "missing: 1" in page.result.summary.text() and page.run is None
    assert page.stored_box.count() == 0  # nothing worth keeping yet

    window.apply_settings(SETTINGS)  # the operator lowers the gain, and measures position 1 again
    page.table.selectRow(0)
    qtbot.mouseClick(page.again_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: idle(page) and page.stored_box.count() == 1, timeout=20_000)
    assert len(page.positions) == 4 and page.positions[0].included and not page.positions[0].flags
    assert page.run is not None and page.run.used == (0, 1, 2, 3)


def test_results_survive_closing_and_reopening_the_session(qtbot, make_window):
    window = make_window()
    page = page_of(window)
    page.plan_box.set_kind("factory")
    page.plan_box.measurements.setValue(2)
    page.method_box.use_resistance.setChecked(False)
    page.start_plan()
    qtbot.waitUntil(lambda: idle(page) and page.stored_box.count() == 1, timeout=20_000)
    shown = tables.contents(page.result.parameters)
    ku = page.run.result.ku_v_per_g.value
    window.close()

    again = make_window()
    page = again.calibration_tab.positions
    qtbot.waitUntil(lambda: page.run is not None, timeout=5000)
    assert page.stored_box.count() == 1 and page.stored_box.currentIndex() == 0
    assert page.run.result.ku_v_per_g.value == ku and len(page.positions) == 4
    assert page.method_box.current_method() == "factory" and not page.method_box.use_resistance.isChecked()
    assert tables.contents(page.result.parameters) == shown


def _response(f: np.ndarray) -> np.ndarray:
    """|H(f)| of the simulator's second-order channel 0."""
    r = np.asarray(f) / P.natural_hz
    return 1 / np.sqrt((1 - r**2) ** 2 + (2 * P.damping * r) ** 2)


def test_the_frequency_check_finds_the_simulators_minus_3_db_frequency(qtbot, make_window):
    window = make_window(settings=AcquisitionSettings(step_ms=100, points=500, channels=2))  # 5 kS/s
    bw = window.calibration_tab.bandwidth
    window.calibration_tab.pages.setCurrentIndex(1)  # the frequency check
    bw.seconds.setValue(1.0)
    qtbot.mouseClick(bw.start_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: bw.stored_box.count() == 1, timeout=30_000)

    truth = brentq(lambda f: _response(f) / _response(20.0) - 1 / math.sqrt(2), 50.0, 300.0)
    result = bw.check.result
    assert abs(result.f3db_hz - truth) < 0.05 * truth, (result.f3db_hz, truth)
    assert result.verdict == "pass" and len(result.points) == 8
    assert "pass" in bw.verdict.text()
    assert bw.points.rowCount() == 8 and bw.figure.ratio.getData()[0].size == 8
    names = [s.name for s in window.sessions.session.recordings()]
    assert names[:2] == ["20 Hz (f_Hz=20)", "50 Hz (f_Hz=50)"]
    assert window.browser.table.item(0, 0).text() == "20 Hz (f_Hz=20)"
    window.close()

    again = make_window()
    bw = again.calibration_tab.bandwidth
    qtbot.waitUntil(lambda: bw.check is not None, timeout=5000)
    assert bw.check.result.f3db_hz == result.f3db_hz


def test_one_tilt_leaves_da_and_mu34_undetermined_before_anything_is_measured(qtbot, make_window):
    window = make_window()
    page = page_of(window)
    page.plan_box.set_kind("least_squares")
    page.plan_box.ls_tilts.setText("30")
    qtbot.waitUntil(lambda: "Not determined: δM, Δa, μ34." in page.plan_check.text())
    assert "Δa and μ34 are confounded" in page.plan_check.text()
    page.plan_box.ls_tilts.setText("30, far")
    assert "Tilts must be numbers" in page.plan_box.summary.text()
    page.plan_box.set_kind("custom")
    page.plan_box.custom.setPlainText("0 0\n0 90 180\n")
    assert "Line 2: expected two numbers" in page.plan_box.summary.text()
    page.start_plan()
    assert not page.sequencer.active and "Line 2" in page.message.text()


def test_positions_from_a_csv_and_from_still_segments(qtbot, make_window, tmp_path):
    window = make_window()
    page = page_of(window)
    path = tmp_path / "positions.csv"
    rows = [(0, 0, 1.0101), (0, 0, 1.0103), (0, 180, -1.0099), (0, 180, -1.0101), (0, 90, 0.0041)]
    rows += [(0, 90, 0.0043), (0, 270, 0.0039), (0, 270, 0.0041)]
    path.write_text("h_deg,delta_deg,U_V\n" + "".join(f"{h},{d},{u}\n" for h, d, u in rows), encoding="utf-8")
    page.source.setCurrentIndex(3)
    page.method_box.set_method("factory")
    page.load_csv(path)
    qtbot.waitUntil(lambda: page.run is not None, timeout=5000)
    assert len(page.positions) == 4 and page.run.result.ku_v_per_g.value == pytest.approx(1.0101)

    # One long recording without events: the head stood at five angles, the operator types them
    rng = np.random.default_rng(7)
    inputs = np.cos(np.radians([0, 45, 90, 135, 180]))
    levels = np.repeat(inputs, 600) + 0.004 + 0.002 * rng.standard_normal(3000)
    conversion = Conversion(12, -5, 5, 1)
    info = RecordingInfo(
        AcquisitionSettings(step_ms=100, points=100, channels=1),
        StreamFormat(1, 1000.0, conversion),
        DeviceInfo("test", "Typed table"),
        datetime.now(timezone.utc),
    )
    codes = conversion.to_codes(levels[:, None])
    rid = window.sessions.session.add_table("Five positions", info, np.arange(3000), codes)
    page.source.setCurrentIndex(2)
    page.method_box.set_method("static")
    page.recordings_changed()
    still = page.still_source
    still.recording.setCurrentIndex(still.recording.findData(rid))
    still.settle.setValue(0.1)
    still.angles.setPlainText("0 0\n0 45\n0 90\n0 135\n")
    qtbot.mouseClick(still.find, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: "Found 5 still segments" in page.message.text(), timeout=5000)
    still.angles.setPlainText("0 0\n0 45\n0 90\n0 135\n0 180\n")
    qtbot.mouseClick(still.find, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: page.positions and page.positions[0].recording_id == rid, timeout=5000)
    qtbot.waitUntil(lambda: page.run is not None and len(page.run.used) == 5, timeout=5000)
    result = page.run.result
    assert result.k1_v_per_g.value == pytest.approx(1.0, abs=2e-3)
    assert result.bias_g.value == pytest.approx(0.004, abs=1e-3)
    assert all(len(p.measurements) >= 4 for p in page.positions)  # whole Steps of the still part


@pytest.mark.parametrize("docks_open", [False, True])
def test_no_text_of_the_results_table_is_elided_at_1280x800(qtbot, make_window, docks_open):
    """The verdicts with their limits ("pass (1 mA/g ± 15 %)") are the longest texts: each column
    is as wide as its contents (the table scrolls sideways when the window is too narrow)."""
    window = make_window()
    window.resize(1280, 800)
    if not docks_open:  # as the guide advises for the calibration tab
        for dock in (window.head_dock, window.browser_dock):
            dock.toggleViewAction().trigger()
    page = page_of(window)
    page.plan_box.set_kind("factory")
    page.plan_box.measurements.setValue(2)
    page.method_box.use_resistance.setChecked(True)
    page.start_plan()
    qtbot.waitUntil(lambda: idle(page) and page.stored_box.count() == 1, timeout=20_000)
    qtbot.wait(50)  # a layout pass
    table = page.result.parameters
    metrics = table.fontMetrics()
    header = table.horizontalHeader()
    headers, rows = tables.contents(table)
    assert any("(1 mA/g ± 15 %)" in text for row in rows for text in row)
    for c, title in enumerate(headers):
        need = max(
            [header.fontMetrics().horizontalAdvance(title)] + [metrics.horizontalAdvance(r[c]) for r in rows]
        )
        assert header.sectionSize(c) >= need + 6, (title, [r[c] for r in rows])
