"""The frequency check (the factory method's step 4): a recording at each generator frequency —
the simulator's generator set by the program, a real one by the operator, who confirms with
Enter — the sine's amplitude fitted in each, the ratio to the 20 Hz one plotted and the −3 dB
frequency interpolated, pass at 100 Hz or more. Also from the session's recordings or a CSV."""

from __future__ import annotations

import math
import re
from datetime import datetime

from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QComboBox,
    QDoubleSpinBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QScrollArea,
    QSpinBox,
    QSplitter,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.acquisition.device import SupportsTestSignal
from gyrosoft.analysis.calibration.bandwidth import REFERENCE_HZ, REQUIRED_HZ
from gyrosoft.devices import DeviceSpecError, open_device
from gyrosoft.storage.analyses import analyses
from gyrosoft.storage.session import Session
from gyrosoft.studies.bandwidth import BandwidthRun, inputs_from_csv, inputs_from_session, run_bandwidth
from gyrosoft.studies.store import BANDWIDTH, restore_bandwidth, save_bandwidth
from gyrosoft.ui.acquisition import Acquisition
from gyrosoft.ui.jobs import JobRunner, plain_message
from gyrosoft.ui.language import fill, write_failure_text
from gyrosoft.ui.shown import shown_unit
from gyrosoft.ui.tabs.calibration import tables
from gyrosoft.ui.tabs.calibration.host import Host
from gyrosoft.ui.tabs.calibration.prompt import PromptPanel
from gyrosoft.ui.tabs.calibration.result_plots import BandwidthFigure
from gyrosoft.ui.tabs.calibration.sequencer import Sequencer
from gyrosoft.ui.tabs.calibration.sources import CsvSource, RecordingList
from gyrosoft.ui.tabs.calibration.texts import number, translated, uncertainty, verdict
from gyrosoft.ui.tabs.calibration.work import cancellable, describe
from gyrosoft.ui.workspace import Workspace

DEFAULT_FREQUENCIES = "20, 50, 100, 130, 150, 170, 200, 250"
RECORD, RECORDINGS, CSV = range(3)
GENERATOR_EVENT = "generator"


def _spin(name: str, low: float, high: float, value: float, suffix: str, decimals: int = 2) -> QDoubleSpinBox:
    box = QDoubleSpinBox(objectName=name)
    box.setRange(low, high)
    box.setDecimals(decimals)
    box.setValue(value)
    box.setSuffix(suffix)
    return box


class BandwidthPage(QWidget):
    def __init__(
        self, workspace: Workspace, jobs: JobRunner, acquisition: Acquisition, host: Host, parent=None
    ):
        super().__init__(parent)
        self.setObjectName("calibration_bandwidth_page")
        self.workspace, self.jobs, self.acquisition, self.host = workspace, jobs, acquisition, host
        self.sequencer = Sequencer(host, acquisition, workspace, self)
        self.frequencies: list[float] = []
        self.recorded: list[int] = []
        self.check: BandwidthRun | None = None
        self.stored: list[tuple[int, str, BandwidthRun]] = []
        self._by_hand = False
        self.blocked = False  # the calibration is recording

        self.source = QComboBox(objectName="bandwidth_source")
        for text in (
            self.tr("Record at each generator frequency"),
            self.tr("The session's recordings"),
            self.tr("A CSV of f_Hz, amplitude_V"),
        ):
            self.source.addItem(text)
        self.frequency_text = QLineEdit(DEFAULT_FREQUENCIES, objectName="bandwidth_frequencies")
        self.frequency_text.setCursorPosition(0)
        self.frequency_text.setToolTip(self.tr("Generator frequencies in Hz, in the order they are set"))
        self.amplitude = _spin("bandwidth_amplitude", 0.001, 2.0, 0.5, " g", 3)
        self.amplitude.setToolTip(self.tr("The simulator's generator; on the bench, set it on the generator"))
        self.seconds = _spin("bandwidth_seconds", 0.1, 600.0, 2.0, " s", 1)
        self.start_button = QPushButton(self.tr("Start"), objectName="bandwidth_start")
        record = QWidget()
        form = QFormLayout(record)
        form.setContentsMargins(0, 0, 0, 0)
        form.addRow(self.tr("Frequencies (Hz):"), self.frequency_text)
        form.addRow(self.tr("Amplitude:"), self.amplitude)
        form.addRow(self.tr("Length at each frequency:"), self.seconds)
        form.addRow(self.start_button)
        self.recordings = RecordingList(objectName="bandwidth_recordings")
        self.fit_button = QPushButton(self.tr("Fit the sines"), objectName="bandwidth_fit")
        chosen = QWidget()
        column = QVBoxLayout(chosen)
        column.setContentsMargins(0, 0, 0, 0)
        words = QLabel(
            self.tr(
                "Recordings that say their generator frequency: a generator event, f_Hz=… in the notes, "
                "or a name such as “50 Hz”."
            )
        )
        words.setWordWrap(True)
        column.addWidget(words)
        column.addWidget(self.recordings, 1)
        column.addWidget(self.fit_button)
        self.csv_source = CsvSource()
        self.csv_source.open.setText(self.tr("Open a CSV of f_Hz, amplitude_V…"))
        self.sources = tables.Pages(record, chosen, self.csv_source)
        self.channel = QSpinBox(objectName="bandwidth_channel")
        self.channel.setRange(0, 7)
        self.settle = _spin("bandwidth_settle", 0.0, 60.0, 0.2, " s", 2)
        self.settle.setToolTip(self.tr("Left out after the generator changes inside a recording"))
        self.reference = _spin("bandwidth_reference", 0.1, 1e4, REFERENCE_HZ, " Hz", 1)
        self.required = _spin("bandwidth_required", 0.1, 1e5, REQUIRED_HZ, " Hz", 1)
        self.rate_note = QLabel(objectName="bandwidth_rate")
        self.rate_note.setWordWrap(True)
        self.message = QLabel(objectName="bandwidth_message")
        self.message.setWordWrap(True)
        group = QGroupBox(self.tr("Amplitudes"))
        form = QFormLayout(group)
        form.addRow(self.tr("From:"), self.source)
        form.addRow(self.sources)
        form.addRow(self.tr("Channel:"), self.channel)
        form.addRow(self.tr("Settle after a change:"), self.settle)
        form.addRow(self.tr("Reference:"), self.reference)
        form.addRow(self.tr("Required −3 dB:"), self.required)
        form.addRow(self.rate_note)
        left = QWidget()
        column = QVBoxLayout(left)
        column.addWidget(group)
        column.addWidget(self.message)
        column.addStretch(1)
        scroll = QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(left)
        scroll.setMinimumWidth(270)

        self.prompt = PromptPanel("frequency_prompt", with_angles=False)
        self.prompt.idle(self.tr("Nothing to set: start the check."))
        self.verdict = QLabel(objectName="bandwidth_verdict")
        font = self.verdict.font()
        font.setPointSizeF(font.pointSizeF() * 1.5)
        font.setBold(True)
        self.verdict.setFont(font)
        self.verdict.setWordWrap(True)
        self.notes = QLabel(objectName="bandwidth_notes")
        self.notes.setWordWrap(True)
        self.figure = BandwidthFigure()
        self.points = tables.make_table("bandwidth_points")
        self.stored_box = QComboBox(objectName="stored_bandwidth")
        self.stored_box.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.stored_box.setMinimumContentsLength(8)
        self.save_picture = QPushButton(self.tr("Save picture…"), objectName="bandwidth_save_picture")
        self.export = QPushButton(self.tr("Export table…"), objectName="bandwidth_export")
        header = QHBoxLayout()
        header.addWidget(QLabel(self.tr("Kept:")))
        header.addWidget(self.stored_box, 1)
        header.addWidget(self.save_picture)
        header.addWidget(self.export)
        drawn = QWidget()
        column = QVBoxLayout(drawn)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(self.figure, 1)
        caption = QLabel(self.figure.caption())
        caption.setWordWrap(True)
        column.addWidget(caption)
        plots = QSplitter(Qt.Orientation.Vertical)
        plots.addWidget(drawn)
        plots.addWidget(self.points)
        plots.setSizes([500, 220])
        right = QWidget()
        column = QVBoxLayout(right)
        column.addWidget(self.prompt)
        column.addLayout(header)
        column.addWidget(self.verdict)
        column.addWidget(self.notes)
        column.addWidget(plots, 1)
        split = QSplitter()
        split.addWidget(scroll)
        split.addWidget(right)
        split.setStretchFactor(1, 1)
        QHBoxLayout(self).addWidget(split)
        self.prompt.listen_for_enter(self)

        self.source.currentIndexChanged.connect(self.sources.setCurrentIndex)
        self.start_button.clicked.connect(self.start)
        self.fit_button.clicked.connect(lambda: self.fit_recordings(self.recordings.checked_ids()))
        self.csv_source.requested.connect(self.load_csv)
        self.prompt.confirmed.connect(self.sequencer.confirm)
        self.prompt.skipped.connect(self.sequencer.skip)
        self.prompt.stopped.connect(self.sequencer.stop)
        self.sequencer.waiting.connect(self._on_waiting)
        self.sequencer.recording.connect(self._on_recording)
        self.sequencer.recorded.connect(self._on_recorded)
        self.sequencer.ended.connect(self._on_ended)
        self.stored_box.activated.connect(self._on_stored_chosen)
        self.save_picture.clicked.connect(self._save_picture)
        self.export.clicked.connect(self._export)
        self.frequency_text.textChanged.connect(self.update_rate_note)
        self.show_check(None, self.tr("No frequency check yet."))
        self.update_rate_note()

    def block(self, blocked: bool) -> None:
        self.blocked = blocked
        self.start_button.setEnabled(not blocked and not self.sequencer.active)

    def showEvent(self, event) -> None:
        super().showEvent(event)
        self.update_rate_note()  # Step and Points may have changed in the Settings

    # --- recording at each frequency ---------------------------------------------------------------
    def parse_frequencies(self) -> list[float]:
        try:
            found = [float(t) for t in re.split(r"[,;\s]+", self.frequency_text.text().strip()) if t]
        except ValueError:
            found = []
        if len(found) < 2 or any(not (math.isfinite(f) and f > 0) for f in found):
            raise ValueError(
                self.tr("Give at least two frequencies in Hz, separated by commas: “20, 50, 100”.")
            )
        return found

    def update_rate_note(self) -> None:
        rate = self.host.settings.sample_rate_hz
        text = fill(self.tr("Sample rate {0:g} S/s (Settings: Step and Points)."), rate)
        try:
            highest = max(self.parse_frequencies())
        except ValueError:
            highest = 0.0
        if highest >= rate / 2:
            text += " " + fill(
                self.tr("It cannot show {0:g} Hz: raise it above {1:g} S/s."), highest, 4 * highest
            )
        self.rate_note.setText(text)

    def _generator_by_hand(self) -> bool:
        try:
            return not isinstance(open_device(self.host.device_spec), SupportsTestSignal)
        except DeviceSpecError:
            return True

    def start(self) -> None:
        self.update_rate_note()
        try:
            self.frequencies = self.parse_frequencies()
        except ValueError as exc:
            self.tell(plain_message(exc))
            return
        if self.workspace.session is None:
            return
        self.recorded = []
        self._by_hand = self._generator_by_hand()
        steps = list(range(len(self.frequencies)))
        if not self.sequencer.begin(
            steps, self.seconds.value(), 0.0, self._by_hand, self._set_generator, self._note_generator
        ):
            self.tell(self.tr("A recording is going on: stop it before starting the check."))
        self.start_button.setEnabled(not self.sequencer.active)

    def _set_generator(self, step: int) -> None:
        if self._by_hand:
            return
        f, amplitude = self.frequencies[step], self.amplitude.value()

        def setup(device) -> None:
            if isinstance(device, SupportsTestSignal):
                device.set_test_signal(f, amplitude)

        self.acquisition.prepare_next(setup)

    def _note_generator(self, step: int) -> None:
        if self._by_hand:  # the operator's word for the frequency, as the simulator's event says it
            self.acquisition.note(GENERATOR_EVENT, {"f_hz": self.frequencies[step], "source": "operator"})

    def _on_waiting(self, step: int) -> None:
        f = self.frequencies[step]
        title = fill(self.tr("Frequency {0} of {1}"), step + 1, len(self.frequencies))
        state = (
            self.tr("Set the generator to this frequency, then press Enter.")
            if self._by_hand
            else self.tr("The simulator's generator is set by the program.")
        )
        self.prompt.ask(title, fill(self.tr("f = {0:g} Hz"), f), state, self._by_hand)

    def _on_recording(self, step: int) -> None:
        self.prompt.busy(fill(self.tr("Recording {0:g} s…"), self.seconds.value()))

    def _on_recorded(self, step: int, rid: int) -> None:
        self.recorded.append(rid)
        session = self.workspace.session
        if session is not None:  # its name says the frequency, whatever the device recorded
            f = self.frequencies[step]
            names = {s.name for s in session.recordings()}
            name, k = f"{f:g} Hz (f_Hz={f:g})", 2
            while name in names:
                name, k = f"{f:g} Hz (f_Hz={f:g}), {k}", k + 1
            session.update(rid, name=name)
            self.host.browser.refresh()
            self.workspace.recordings_edited.emit()

    def _on_ended(self, completed: bool, reason: str) -> None:
        self.start_button.setEnabled(not self.blocked)
        if completed:
            self.prompt.idle(self.tr("Every frequency is recorded."), self.tr("Done"))
            self.fit_recordings(self.recorded, keep=True)
        else:
            self.prompt.idle(fill(self.tr("Check stopped ({0})."), reason or self.tr("stopped")))

    # --- from what exists ------------------------------------------------------------------------
    def fit_recordings(self, ids: list[int], keep: bool = False) -> None:
        session = self.workspace.session
        if session is None or not ids:
            return
        channel, settle = self.channel.value(), self.settle.value()
        reference, required = self.reference.value(), self.required.value()

        def work(progress, cancelled):
            inputs, notes = inputs_from_session(session, ids, channel, settle, progress, cancelled)
            return run_bandwidth(inputs, reference, required, notes)

        def done(check, error, cancelled):
            self.show_check(check, error)
            if check is not None and keep:
                self.keep(check)

        self.jobs.run(
            cancellable(work),
            done,
            self.tr("Fitting the sines…"),
            dialog_parent=self,
            describe_error=describe,
        )

    def load_csv(self, path) -> None:
        reference, required = self.reference.value(), self.required.value()

        def done(check, error, cancelled):
            self.show_check(check, f"{path.name}: {error}" if error else "")

        self.jobs.run(
            lambda progress, cancelled: run_bandwidth(inputs_from_csv(path), reference, required),
            done,
            describe_error=describe,
        )

    # --- the result --------------------------------------------------------------------------------
    def retranslate(self) -> None:
        """The check shown written again in the language just chosen."""
        if self.check is not None:
            self.show_check(self.check)

    def show_check(self, check: BandwidthRun | None, why: str = "") -> None:
        self.check = check
        self.figure.show_result(check.result if check is not None else None)
        for button in (self.save_picture, self.export):
            button.setEnabled(check is not None)
        if check is None:
            self.verdict.setText(why)
            self.notes.setText("")
            tables.fill(self.points, [], [])
            return
        r = check.result
        if r.f3db_hz is not None:
            head = fill(
                self.tr("−3 dB at {0:.1f} Hz: {1} (required ≥ {2:g} Hz)"),
                r.f3db_hz,
                verdict(r.verdict),
                r.required_hz,
            )
        else:
            head = fill(
                self.tr("Above {0:g} Hz, the highest measured: {1} (required ≥ {2:g} Hz)"),
                max(p.freq_hz for p in r.points),
                verdict(r.verdict),
                r.required_hz,
            )
        self.verdict.setText(head)
        self.notes.setText("\n".join(f"• {translated(m)}" for m in (*check.notes, *r.notes)))
        sources = {i.freq_hz: i for i in check.inputs}
        rows = []
        for p in r.points:
            source = sources.get(p.freq_hz)
            fitted = source.fit.freq_hz if source is not None and source.fit is not None else None
            rows.append(
                [
                    f"{p.freq_hz:g}",
                    "—" if fitted is None else f"{fitted:.3f}",
                    number(p.amplitude_v, p.amplitude_std_v),
                    uncertainty(p.amplitude_v, p.amplitude_std_v),
                    f"{p.ratio:.4f}",
                    f"{p.ratio_db:.2f}",
                    "—" if p.phase_deg is None else f"{p.phase_deg:.1f}",
                    source.source if source is not None else "",
                ]
            )
        headers = [
            self.tr("f, Hz"),
            self.tr("fitted f, Hz"),
            self.tr("amplitude, V"),
            "± 1σ",
            self.tr("ratio"),
            shown_unit("dB"),
            self.tr("phase, °"),
            self.tr("source"),
        ]
        tables.fill(self.points, headers, rows, right_from=0)

    def keep(self, check: BandwidthRun) -> None:
        session = self.workspace.session
        if session is None:
            return
        name = fill(self.tr("Frequency check — {0:%Y-%m-%d %H:%M}"), datetime.now())
        aid = save_bandwidth(session, check, name)
        self.tell(fill(self.tr("Kept in the session as “{0}”."), name))
        self.reload_stored(select=aid)

    def reload_stored(self, select: int | None = None) -> None:
        session = self.workspace.session
        if session is None:
            self.stored = []
            self.stored_box.clear()
            return

        def work(progress, cancelled):
            return [(s.id, s.name, restore_bandwidth(s)) for s in analyses(session, BANDWIDTH)]

        def done(stored, error, cancelled):
            if stored is None:
                self.tell(error)
                return
            self.stored = stored
            self.stored_box.clear()
            for aid, name, _ in stored:
                self.stored_box.addItem(name, aid)
            if select is not None:
                self.stored_box.setCurrentIndex(self.stored_box.findData(select))
            elif stored and self.check is None:
                self.stored_box.setCurrentIndex(len(stored) - 1)
                self.show_check(stored[-1][2])
            else:
                self.stored_box.setCurrentIndex(-1)

        self.jobs.run(work, done, describe_error=describe)

    def _on_stored_chosen(self, index: int) -> None:
        if 0 <= index < len(self.stored):
            self.show_check(self.stored[index][2])

    def session_changed(self, session: Session | None) -> None:
        self.sequencer.stop()
        self.show_check(None, self.tr("No frequency check yet."))
        self.recordings_changed()
        self.reload_stored()

    def recordings_changed(self) -> None:
        session = self.workspace.session
        self.recordings.set_recordings(session.recordings() if session is not None else [], checked=False)
        self.update_rate_note()

    def tell(self, text: str) -> None:
        self.message.setText(text)

    def _save_picture(self) -> None:
        path = tables.ask_picture(self, "frequency-check.png")
        if path is None:
            return
        try:
            self.figure.save(path, self.verdict.text())
        except OSError as exc:
            tables.warn(
                self, self.tr("Save picture"), write_failure_text(exc, f"{path}: {exc.strerror or exc}")
            )

    def _export(self) -> None:
        path = tables.ask_csv(self, "frequency-check.csv")
        if path is None:
            return
        try:
            tables.write_csv(path, *tables.contents(self.points))
        except OSError as exc:
            tables.warn(
                self, self.tr("Export the table"), write_failure_text(exc, f"{path}: {exc.strerror or exc}")
            )
