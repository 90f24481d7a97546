"""Takes every picture of the user's guide from the real window, offscreen, in one language.

Run (no display needed)::

    python docs/screenshots.py --language en          # docs/images/en/*.png
    python docs/screenshots.py --language uk          # docs/images/uk/*.png
    python docs/screenshots.py --language uk --only calibration-ls-result noise-allan

The window is driven as an operator drives it — Start, the dividing head, Next position, the
dialogs opened from their actions and filled in, the calibration plans started on the simulator,
the noise analysis, the lab report written and its PDF rendered (``pdftoppm``) — and grabbed at
each step of the guide. ``STEPS`` names the pictures each scene takes, in order; ``--only`` runs
the scenes that take the pictures named and writes only those (the *lab* scene is one session:
calibrations, then the noise record, then the report of both, so any of its pictures takes it
whole, about two minutes). The pictures are 1280×800 (the small-screen one 1024×600), made
smaller with ``pngquant`` and ``optipng`` where they are installed (``apt install pngquant
optipng``), and otherwise with Qt's strongest PNG compression.

Every run starts from an empty settings folder and session, so that nothing of the user's own
settings shows; the simulator's calibration plans are unseeded (a seed would repeat one noise
record at every position), so their figures differ a little from run to run.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import openpyxl
from PySide6.QtCore import Qt, QTimer
from PySide6.QtGui import QImage
from PySide6.QtWidgets import (
    QApplication,
    QDialog,
    QDialogButtonBox,
    QLineEdit,
    QScrollArea,
    QSplitter,
    QWidget,
)

from gyrosoft.channels import in_celsius, in_g
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.storage.session_workbook import SUMMARY
from gyrosoft.ui.app import make_application
from gyrosoft.ui.main_window import MainWindow

DOCS = Path(__file__).resolve().parent
SIZE = (1280, 800)
SMALL = (1024, 600)

#: scene → the pictures it takes, in the order the guide shows them
STEPS: dict[str, tuple[str, ...]] = {
    "acquisition": (
        "channels-dialog",
        "acquisition-start",
        "acquisition-cursors",
        "next-position",
        "acquisition-table",
        "export-dialog",
    ),
    "small-screen": ("eight-channels-1024x600",),
    "lab": (
        "calibration-factory-plan",
        "calibration-factory-result",
        "calibration-static",
        "calibration-ls-plan",
        "calibration-ls-result",
        "calibration-full-turn",
        "calibration-apply",
        "calibration-frequency",
        "noise-statistics",
        "noise-correlation",
        "noise-spectrum",
        "noise-models",
        "noise-shaping",
        "noise-allan",
        "report-dialog",
        "report-title-page",
        "report-plots-page",
    ),
    "board": ("board-settings", "board-recording", "board-position-dialog"),
}


def all_pictures() -> list[str]:
    return [name for names in STEPS.values() for name in names]


class SceneDone(Exception):
    """The pictures asked of a scene are taken: the rest of it need not run."""


class Camera:
    """Grabs widgets into the language's folder, only the pictures asked for, and waits for the
    window between steps (the event loop keeps running: the recordings and jobs go on)."""

    def __init__(self, app: QApplication, folder: Path, wanted: set[str] | None) -> None:
        self.app, self.folder, self.wanted = app, folder, wanted
        self.written: list[Path] = []
        self.scene: tuple[str, ...] = ()

    def run_for(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.app.processEvents()
            time.sleep(0.005)

    def wait_for(self, condition: Callable[[], bool], what: str, seconds: float = 120.0) -> None:
        end = time.monotonic() + seconds
        while not condition():
            if time.monotonic() > end:
                raise SystemExit(f"screenshots: timed out waiting for {what}")
            self.app.processEvents()
            time.sleep(0.005)

    def save(self, name: str, widget: QWidget, settle_s: float = 0.3) -> None:
        if name not in self.scene:
            raise SystemExit(f"screenshots: {name} is not in this scene's list of steps")
        if self.wanted is not None and name not in self.wanted:
            return
        self.run_for(settle_s)  # the plots settle their ranges
        self.save_image(name, widget.grab().toImage())
        self.done_yet()

    def done_yet(self) -> None:
        """With --only, a scene ends as soon as it has taken the pictures asked for."""
        taken = {p.stem for p in self.written}
        if self.wanted is not None and self.wanted & set(self.scene) <= taken:
            raise SceneDone

    def save_image(self, name: str, image: QImage) -> None:
        path = self.folder / f"{name}.png"
        if not image.save(str(path), "PNG", 0):  # 0: Qt's strongest compression
            raise SystemExit(f"screenshots: cannot write {path}")
        shrink(path)
        self.written.append(path)
        print(f"{path.relative_to(DOCS.parent)}  {image.width()}×{image.height()}  {path.stat().st_size:,} B")

    def modal(self, trigger: Callable[[], None], handle: Callable[[QDialog], None]) -> None:
        """Call *trigger*, which opens a modal dialog and waits for it, and *handle* the dialog
        (grab it, fill it in, close it) from inside that wait. What *handle* raises is raised
        here, once the dialog is closed (Qt would only print it)."""
        outcome: list[BaseException | None] = []

        def run(dialog: QDialog) -> None:
            try:
                handle(dialog)
                outcome.append(None)
            except BaseException as exc:  # SceneDone, SystemExit, a bug: after the dialog closes
                outcome.append(exc)
                dialog.reject()

        def poll() -> None:
            dialog = QApplication.activeModalWidget()
            if dialog is None or not dialog.isVisible():
                QTimer.singleShot(20, poll)
                return
            QTimer.singleShot(300, lambda: run(dialog))  # once it is laid out

        QTimer.singleShot(0, poll)
        trigger()
        if not outcome:
            raise SystemExit("screenshots: the dialog was not handled")
        if outcome[0] is not None:
            raise outcome[0]


def shrink(path: Path) -> None:
    """Fewer colours (pngquant keeps the text crisp at 64–256) and a tighter deflate (optipng)."""
    if shutil.which("pngquant"):
        subprocess.run(
            [
                "pngquant",
                "--force",
                "--skip-if-larger",
                "--quality=65-95",
                "--speed=1",
                "--output",
                path,
                path,
            ],
            check=False,
        )
    if shutil.which("optipng"):
        subprocess.run(["optipng", "-quiet", "-o2", str(path)], check=True)


def ok(dialog: QDialog) -> None:
    dialog.findChild(QDialogButtonBox).button(QDialogButtonBox.StandardButton.Ok).click()


def scroll_to(area_child: QWidget) -> None:
    """Scroll the calibration page's scroll area so that *area_child* is in view, its top first."""
    parent = area_child.parentWidget()
    while parent is not None and not isinstance(parent, QScrollArea):
        parent = parent.parentWidget()
    if parent is not None:
        parent.ensureWidgetVisible(area_child, 0, 0)
        page = parent.widget()
        top = area_child.mapTo(page, area_child.rect().topLeft()).y()
        parent.verticalScrollBar().setValue(top - 8)
        parent.horizontalScrollBar().setValue(0)  # the labels' side, not the fields'


#: who the lab report names, per language of the pictures
OPERATOR = {"en": ("O. Kovalenko", "AT-1104 No. 0417"), "uk": ("О. Коваленко", "AT-1104 № 0417")}
OPERATOR["ru"] = ("О. Коваленко", "AT-1104 № 0417")


def annotate(camera: Camera, window, operator: str, serial: str) -> None:
    """Type the operator and the sensor's serial number in Recordings for every recording so far,
    as the operator does (the recordings after them carry both over)."""
    browser = window.browser
    for summary in window.sessions.session.recordings():
        browser.select(summary.id)
        camera.run_for(0.1)
        for field, text in ((browser.operator, operator), (browser.sensor, serial)):
            field.setText(text)
            field.editingFinished.emit()


def show_result(page, table_rows: int, parameter_rows: int, plots: bool = True) -> None:
    """Give the result room at 1280×800, as the operator does by dragging the page's splitters:
    the positions table *table_rows* rows high (0 folds it away), the parameters' table
    *parameter_rows* rows high, and the plots below it (or folded away)."""
    splitters = [s for s in page.findChildren(QSplitter) if s is not page.result.split]
    [lower] = [
        s for s in splitters if s.orientation() == Qt.Orientation.Vertical and s.isAncestorOf(page.table)
    ]
    row = page.table.verticalHeader().defaultSectionSize()
    first(lower, table_rows and (table_rows + 1) * row + 90)
    rows = page.result.parameters.verticalHeader().defaultSectionSize()
    first(page.result.split, (parameter_rows + 1) * rows + 6 if plots else 10_000)


def widen_plan_column(page) -> None:
    """Drag the splitter between the plan's column and the positions so that the column shows
    its fields whole (in Ukrainian its labels are longer than the default width allows)."""
    [split] = [s for s in page.findChildren(QSplitter) if s.orientation() == Qt.Orientation.Horizontal]
    area = split.widget(0)
    wanted = area.widget().minimumSizeHint().width() + area.verticalScrollBar().sizeHint().width() + 4
    first(split, min(wanted, 560))


def first(splitter: QSplitter, pixels: int) -> None:
    """*pixels* to the splitter's first part (at most all), the rest to the second."""
    total = sum(splitter.sizes())
    splitter.setSizes([min(pixels, total), max(0, total - pixels)])


def stop_and_wait(camera: Camera, window) -> None:
    window.stop()
    camera.wait_for(lambda: not window.running, "the recording to stop")


# --- the scenes --------------------------------------------------------------------------------------


def acquisition(camera: Camera, work: Path) -> None:
    window = MainWindow(device_spec="sim:seed=2010")
    window.apply_settings(AcquisitionSettings(step_ms=500, points=50, channels=2))
    window.resize(*SIZE)
    window.show()

    def units(dialog) -> None:
        dialog.table.selectRow(0)
        dialog.findChild(QWidget, "channels_to_g").click()
        dialog.table.selectRow(1)
        dialog.findChild(QWidget, "channels_to_celsius").click()
        dialog.table.clearSelection()
        camera.save("channels-dialog", dialog)
        ok(dialog)

    camera.modal(window.edit_channels, units)
    assert window.workspace.channels[0].unit == "g", "the channel table did not take In g"

    window.action_start.trigger()
    camera.run_for(4.0)
    camera.save("acquisition-start", window)
    for delta in (90.0, 180.0):
        window.head_panel.set_angles(0.0, delta)
        camera.run_for(4.0)
    window.action_cursors.trigger()  # Cursors on, as the toolbar button does: in the span in view
    t_end = window.recording.n_samples / window.recording.sample_rate_hz
    window.plots.set_cursors((t_end - 3.0, t_end - 0.2))  # dragged over the last position
    camera.save("acquisition-cursors", window)
    window.action_cursors.trigger()  # and off
    window.action_next_position.trigger()  # stops, turns the simulated head, records there
    camera.wait_for(
        lambda: window.running and len(window.sessions.session.recordings()) == 2, "the next position"
    )
    camera.run_for(4.0)
    camera.save("next-position", window)
    stop_and_wait(camera, window)

    first = window.sessions.session.recordings()[0].id
    window.browser.select(first)
    camera.wait_for(lambda: window.recording is not None and window.recording.id == first, "the first one")
    camera.run_for(0.5)
    window.acq_tab.table.scrollToTop()
    camera.save("acquisition-table", window)

    workbook = work / "lab.xlsx"

    def whole_session(dialog) -> None:
        dialog.what.setCurrentIndex(1)
        dialog.path.setText(str(workbook))
        camera.save("export-dialog", dialog)
        ok(dialog)

    camera.modal(lambda: window.export_dialog(".xlsx"), whole_session)
    camera.wait_for(lambda: window.export_job is None, "the export")
    if not workbook.is_file():
        raise SystemExit(f"screenshots: the export wrote no {workbook}")
    sheets = openpyxl.load_workbook(workbook, read_only=True).sheetnames
    if sheets[0] != SUMMARY or len(sheets) < 3:  # the summary, then a sheet per recording
        raise SystemExit(f"screenshots: {workbook} holds the sheets {sheets}, not the whole session")
    window.close()


def small_screen(camera: Camera, work: Path) -> None:
    window = MainWindow(device_spec="sim:seed=7")
    window.apply_settings(AcquisitionSettings(step_ms=100, points=50, channels=8))
    specs = list(window.workspace.channels)
    specs[0], specs[1] = in_g(specs[0]), in_celsius(specs[1])
    window.apply_channels(tuple(specs))
    window.resize(*SMALL)
    window.show()
    window.action_start.trigger()
    camera.run_for(5.0)
    camera.save("eight-channels-1024x600", window)
    stop_and_wait(camera, window)
    window.close()


def lab(camera: Camera, work: Path) -> None:
    """One session through every procedure: the calibrations, the noise record, the report."""
    window = MainWindow(device_spec="sim:pace=fast")  # unseeded: every position its own noise
    window.apply_settings(AcquisitionSettings(step_ms=100, points=100, channels=2))
    specs = window.workspace.channels
    window.apply_channels((specs[0], in_celsius(specs[1]), *specs[2:]))
    window.resize(*SIZE)
    window.show()
    window.tabs.setCurrentWidget(window.calibration_tab)
    page = window.calibration_tab.positions
    page.plan_box.settle.setValue(0.0)
    # At 1280×800 the calibration and noise tabs need the window's width: the docks are closed
    # for them, as the guide advises (View → Dividing head, View → Recordings).
    for dock in (window.head_dock, window.browser_dock):
        dock.toggleViewAction().trigger()

    def idle() -> bool:
        return (
            not page.sequencer.active
            and not page._measuring
            and page._result_job is None
            and page._check_job is None
        )

    def run_plan(kind: str, kept: int, shot: str = "", after: int = 0) -> None:
        """Start the plan; take *shot* while it runs, once *after* positions are measured."""
        page.start_plan()
        if shot:
            camera.wait_for(lambda: len(page.positions) >= after, f"{after} positions of the {kind} plan")
            camera.save(shot, window, settle_s=0.0)  # at once: the simulator's head does not wait
        camera.wait_for(lambda: idle() and page.stored_box.count() == kept, f"the {kind} plan")
        page.table.selectRow(len(page.positions) - 1)

    def plan(kind: str) -> None:
        widen_plan_column(page)
        page.plan_box.set_kind(kind)
        camera.run_for(0.2)
        camera.wait_for(idle, f"the {kind} plan's check")
        scroll_to(page.plan_box)

    plan("factory")
    page.method_box.use_resistance.setChecked(True)
    page.method_box.resistance.setValue(1000.0)
    show_result(page, 12, 11, plots=False)  # room for the table of positions as they come
    run_plan("factory", 1, "calibration-factory-plan", after=2)
    annotate(camera, window, *OPERATOR[camera.folder.name])
    show_result(page, 4, 11, plots=False)
    camera.save("calibration-factory-result", window)

    plan("static")
    page.plan_box.static_step.setValue(30.0)
    run_plan("static", 2)
    show_result(page, 0, 4)
    camera.save("calibration-static", window)

    plan("least_squares")
    page.method_box.use_nominal.setChecked(True)
    page.method_box.nominal.setValue(1.0)
    camera.wait_for(idle, "the least-squares plan's check")
    scroll_to(page.plan_check)
    run_plan("least_squares", 3, "calibration-ls-plan", after=9)
    show_result(page, 0, 5)
    camera.save("calibration-ls-result", window)

    plan("full_turn")
    run_plan("full_turn", 4)
    show_result(page, 0, 5)
    camera.save("calibration-full-turn", window)

    page.stored_box.setCurrentIndex(2)  # the least-squares calibration, kept
    camera.wait_for(idle, "the kept least-squares calibration")
    page.apply_channel.setValue(0)
    page.apply_unit.setCurrentIndex(0)  # g
    page.apply_button.click()
    if not window.workspace.channels[0].source.startswith("calibration"):
        raise SystemExit("screenshots: Apply to channel did not change channel 0")

    def channels(dialog) -> None:
        dialog.table.clearSelection()
        camera.save("calibration-apply", dialog)
        dialog.reject()

    camera.modal(window.edit_channels, channels)

    window.apply_settings(AcquisitionSettings(step_ms=100, points=500, channels=2))  # 5000 S/s
    bandwidth = window.calibration_tab.bandwidth
    window.calibration_tab.pages.setCurrentIndex(1)
    bandwidth.seconds.setValue(1.0)
    bandwidth.start()
    camera.wait_for(lambda: bandwidth.stored_box.count() == 1, "the frequency check")
    camera.save("calibration-frequency", window)

    # Task 5 and on: ten minutes at 100 S/s at position 3 (0 g), channel 0 in calibrated g.
    window.apply_settings(AcquisitionSettings(step_ms=500, points=50, channels=2, length_s=600))
    window.head_panel.set_angles(0.0, 90.0)
    window.start()
    camera.wait_for(lambda: window.recording is not None and window.running, "the noise record to start")
    camera.wait_for(lambda: not window.running and not window.workspace.live, "the noise record", 300)
    tab = window.noise_tab
    window.tabs.setCurrentWidget(tab)
    window.workspace.set_span(None)
    tab.analyse()
    camera.wait_for(lambda: tab.result is not None and tab.job is None, "the noise analysis", 300)
    camera.wait_for(lambda: simulated(tab.sim_view), "the simulated component")
    for name, view in (
        ("noise-statistics", tab.stats_view),
        ("noise-correlation", tab.acf_view),
        ("noise-spectrum", tab.psd_view),
        ("noise-models", tab.models_view),
        ("noise-shaping", tab.sim_view),
        ("noise-allan", tab.allan_view),
    ):
        tab.views.setCurrentWidget(view)
        camera.save(name, window)

    reports = work / "reports"
    reports.mkdir()
    pdf = reports / "lab-report.pdf"

    def where(dialog) -> None:
        dialog.findChild(QLineEdit, "fileNameEdit").setText(pdf.name)  # Qt's own file dialog
        camera.save("report-dialog", dialog)
        dialog.accept()

    window._save_pref("export_folder", str(reports))  # where the dialog opens: an empty folder
    camera.modal(window.report_dialog, where)
    camera.wait_for(lambda: window.report_job is None and pdf.is_file(), "the lab report", 300)
    pages = render_pdf(pdf, reports)
    for name, number in (("report-title-page", 1), ("report-plots-page", plots_page(pdf))):
        if camera.wanted is None or name in camera.wanted:
            camera.save_image(name, QImage(str(pages[number - 1])))
            camera.done_yet()
    window.close()


def simulated(view) -> bool:
    """The shaping page has drawn its simulated random component."""
    return any(c.getData()[0] is not None and len(c.getData()[0]) for c in view.time.curves.values())


def render_pdf(pdf: Path, work: Path) -> list[Path]:
    """Every page of *pdf* as a PNG 1000 pixels wide, as a reader sees it."""
    if not shutil.which("pdftoppm"):
        raise SystemExit("screenshots: the report's pages need pdftoppm (apt install poppler-utils)")
    prefix = work / "report-page"
    subprocess.run(["pdftoppm", "-png", "-scale-to-x", "1000", "-scale-to-y", "-1", pdf, prefix], check=True)
    return sorted(work.glob("report-page-*.png"))


def plots_page(pdf: Path) -> int:
    """The page after the title page that speaks most of the Allan deviation: its plot."""
    text = subprocess.run(
        ["pdftotext", "-layout", pdf, "-"], capture_output=True, text=True, check=True
    ).stdout
    pages = text.split("\f")
    allan = [page.count("Allan") + page.count("Аллан") for page in pages]
    return 2 + allan[1:].index(max(allan[1:]))


def board(camera: Camera, work: Path) -> None:
    """A board on a serial port: a measuring channel emulated on a real pseudo-terminal (the
    test suite's, speaking the protocol of docs/protocol.md), opened through the system's serial
    driver as a USB board's port is."""
    if os.name != "posix":
        raise SystemExit("screenshots: the board scene needs a POSIX pseudo-terminal")
    sys.path.insert(0, str(DOCS.parent / "tests"))
    import serial_emulator

    rng = np.random.default_rng(2026)
    volts_per_code = 10.0 / 4096

    def bench_codes(first: int, n: int, channels: int):
        """+1 g on the AT-1104 (1 V over 1 kΩ) and its temperature output near 24 °C, with a
        code or two of noise: what the bench's board sends at position 1."""
        volts = np.array([1.0, -2.7 + 0.008 * 4.0])[:channels]
        codes = np.round((volts + 5.0) / volts_per_code + rng.normal(0.0, 1.2, (n, channels)))
        return np.clip(codes, 0, 4095).astype(np.uint16)

    serial_emulator.ramp_codes = bench_codes
    # A short folder for the port: the status bar names it, and a long path would crowd it.
    port_folder = Path(tempfile.mkdtemp(prefix="board-"))
    emulated = serial_emulator.EmulatedDevice(port_folder, channels=2)
    try:
        window = MainWindow(device_spec="sim")
        window.apply_settings(AcquisitionSettings(step_ms=500, points=1000, channels=2))
        specs = window.workspace.channels
        window.resize(*SIZE)
        window.show()

        def serial(dialog) -> None:
            dialog.device.kind.setCurrentIndex(dialog.device.kind.findData("serial"))
            dialog.device.port.setCurrentText(str(emulated.link))
            camera.run_for(0.3)
            camera.save("board-settings", dialog)
            ok(dialog)

        camera.modal(window.edit_settings, serial)
        # The head panel now holds a paragraph on turning the head by hand; its dock is dragged
        # taller for it, as an operator would (in Ukrainian its last line is clipped otherwise).
        window.resizeDocks([window.head_dock], [300], Qt.Orientation.Vertical)
        specs = window.workspace.channels
        window.apply_channels((in_g(specs[0]), in_celsius(specs[1]), *specs[2:]))
        window.action_start.trigger()
        camera.wait_for(lambda: window.recording is not None and window.recording.n_samples > 0, "the board")
        camera.run_for(3.0)
        camera.save("board-recording", window)
        window.action_next_position.trigger()  # stops, then asks the operator to turn the head
        camera.wait_for(
            lambda: window._position_dialog is not None and window._position_dialog.isVisible(),
            "the dialog that asks to turn the head",
        )
        camera.save("board-position-dialog", window._position_dialog)
        window._position_dialog.reject()
        window.close()
    finally:
        emulated.close()
        shutil.rmtree(port_folder, ignore_errors=True)


SCENES: dict[str, Callable[[Camera, Path], None]] = {
    "acquisition": acquisition,
    "small-screen": small_screen,
    "lab": lab,
    "board": board,
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Take the user guide's screenshots.")
    parser.add_argument("--language", choices=("en", "uk", "ru"), default="en")
    parser.add_argument("--only", nargs="+", metavar="NAME", help="pictures (or scenes) to take")
    args = parser.parse_args(argv)
    known = set(all_pictures()) | set(STEPS)
    unknown = [n for n in args.only or () if n not in known]
    if unknown:
        parser.error(f"--only: no picture or scene named {unknown[0]!r}")
    wanted = None
    if args.only:
        wanted = {p for n in args.only for p in (STEPS.get(n) or (n,))}

    scratch = Path(tempfile.mkdtemp(prefix="gyrosoft-shots-"))
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    os.environ["GYROSOFT_LANGUAGE"] = args.language

    app = make_application()
    folder = DOCS / "images" / args.language
    folder.mkdir(parents=True, exist_ok=True)
    camera = Camera(app, folder, wanted)
    for scene, names in STEPS.items():
        if wanted is None or wanted & set(names):
            work = scratch / scene
            work.mkdir()
            os.environ["GYROSOFT_CONFIG_DIR"] = str(work / "config")  # no user's settings
            os.environ["GYROSOFT_DATA_DIR"] = str(work / "data")  # a new session of its own
            camera.scene = names
            with contextlib.suppress(SceneDone):
                SCENES[scene](camera, work)
            for widget in app.topLevelWidgets():
                widget.close()
    shutil.rmtree(scratch, ignore_errors=True)
    total = sum(p.stat().st_size for p in folder.glob("*.png"))
    print(f"{len(camera.written)} pictures written; {folder.relative_to(DOCS.parent)} holds {total:,} B")
    return 0


if __name__ == "__main__":
    sys.exit(main())
