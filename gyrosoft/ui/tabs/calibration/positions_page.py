"""The calibration proper: positions from a guided plan, the session's recordings, the still
segments of a recording or a CSV; the chosen method on them, updated as positions arrive; flags
and measuring again; what the plan determines; keeping it in the session; applying it.

A guided plan is carried out by a :class:`Sequencer` through the window's public start() and
stop(): one recording per position, named from its angles, of exactly the chosen number of
measurements; each finished recording is measured in a job and the result recomputed in
another, so the window never waits.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from datetime import datetime

from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QAbstractItemView,
    QComboBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QPushButton,
    QScrollArea,
    QSpinBox,
    QSplitter,
    QTableView,
    QVBoxLayout,
    QWidget,
)

from gyrosoft.analysis.calibration.apply import channel_scale
from gyrosoft.analysis.calibration.common import CalibrationError
from gyrosoft.analysis.calibration.plan import check_plan
from gyrosoft.storage.session import Session
from gyrosoft.studies.calibration import CalibrationRun, run
from gyrosoft.studies.plan_text import parse_plan
from gyrosoft.studies.positions import (
    Position,
    flag_spread,
    number_visits,
    positions_from_session,
    positions_of_recording,
)
from gyrosoft.studies.positions_csv import read_positions_csv
from gyrosoft.studies.still_spans import head_spans, still_spans
from gyrosoft.studies.store import StoredCalibration, save_calibration, stored_calibrations
from gyrosoft.ui.acquisition import Acquisition
from gyrosoft.ui.jobs import JobRunner, plain_message
from gyrosoft.ui.language import fill, write_failure_text
from gyrosoft.ui.tabs.calibration import tables
from gyrosoft.ui.tabs.calibration.host import Host
from gyrosoft.ui.tabs.calibration.method_box import MethodBox
from gyrosoft.ui.tabs.calibration.plan_box import METHOD_OF_PLAN, PlanBox
from gyrosoft.ui.tabs.calibration.positions_model import PositionsModel
from gyrosoft.ui.tabs.calibration.prompt import PromptPanel
from gyrosoft.ui.tabs.calibration.result_content import ResultText
from gyrosoft.ui.tabs.calibration.result_view import ResultView
from gyrosoft.ui.tabs.calibration.sequencer import Sequencer
from gyrosoft.ui.tabs.calibration.sources import CsvSource, RecordingsSource, StillSource
from gyrosoft.ui.tabs.calibration.texts import angles, translated
from gyrosoft.ui.tabs.calibration.work import cancellable, describe
from gyrosoft.ui.workspace import Workspace

GUIDED, RECORDINGS, STILL, CSV = range(4)


@dataclass(frozen=True)
class Todo:
    """A position to record: its planned angles; the row it replaces when measured again."""

    h_deg: float
    delta_deg: float
    replaces: int | None = None


class PositionsPage(QWidget):
    def __init__(
        self, workspace: Workspace, jobs: JobRunner, acquisition: Acquisition, host: Host, parent=None
    ):
        super().__init__(parent)
        self.setObjectName("calibration_positions_page")
        self.workspace, self.jobs, self.acquisition, self.host = workspace, jobs, acquisition, host
        self.sequencer = Sequencer(host, acquisition, workspace, self)
        self.text = ResultText(self)
        self.todo: list[Todo] = []
        self.row_step: list[int | None] = []  # the plan step each row was measured at
        self.plan_name = ""
        self.measurements = 5
        self.run: CalibrationRun | None = None
        self.stored: list[StoredCalibration] = []
        self._measuring = 0
        self._result_job = None
        self._result_dirty = False
        self._check_job = None
        self._check_dirty = False
        self._save_as: str | None = None
        self.blocked = False  # the frequency check is recording

        # --- left: where positions come from, the method, what the plan determines
        self.source = QComboBox(objectName="positions_source")
        for text in (
            self.tr("A guided plan on the dividing head"),
            self.tr("The session's recordings"),
            self.tr("Still segments of a recording"),
            self.tr("A positions CSV"),
        ):
            self.source.addItem(text)
        self.plan_box = PlanBox()
        self.start_button = QPushButton(self.tr("Start the plan"), objectName="plan_start")
        self.continue_button = QPushButton(self.tr("Continue the plan"), objectName="plan_continue")
        self.continue_button.setEnabled(False)
        guided = QWidget()
        column = QVBoxLayout(guided)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(self.plan_box)
        row = QHBoxLayout()
        row.addWidget(self.start_button)
        row.addWidget(self.continue_button)
        column.addLayout(row)
        self.recordings_source = RecordingsSource()
        self.still_source = StillSource()
        self.csv_source = CsvSource()
        self.sources = tables.Pages(guided, self.recordings_source, self.still_source, self.csv_source)
        self.channel = QSpinBox(objectName="positions_channel")
        self.channel.setRange(0, 7)
        self.channel.setToolTip(self.tr("The channel the accelerometer's output is on"))
        positions_box = QGroupBox(self.tr("Positions"))
        form = QFormLayout(positions_box)
        form.addRow(self.tr("From:"), self.source)
        form.addRow(self.sources)
        form.addRow(self.tr("Channel:"), self.channel)
        self.method_box = MethodBox()
        method_group = QGroupBox(self.tr("Method"))
        QVBoxLayout(method_group).addWidget(self.method_box)
        self.plan_check = QLabel(objectName="plan_check")
        self.plan_check.setWordWrap(True)
        self.plan_check.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        check_group = QGroupBox(self.tr("What these positions determine (least squares)"))
        QVBoxLayout(check_group).addWidget(self.plan_check)
        self.message = QLabel(objectName="calibration_message")
        self.message.setWordWrap(True)
        left = QWidget()
        column = QVBoxLayout(left)
        column.addWidget(positions_box)
        column.addWidget(method_group)
        column.addWidget(check_group)
        column.addWidget(self.message)
        column.addStretch(1)
        scroll = QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(left)
        scroll.setMinimumWidth(270)

        # --- right, top: what to set now, and the positions so far
        self.prompt = PromptPanel("position_prompt", with_angles=True)
        self.model = PositionsModel(self)
        self.table = QTableView(objectName="positions_table")
        self.table.setModel(self.model)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.verticalHeader().setDefaultSectionSize(self.table.fontMetrics().height() + 6)
        self.table.setMinimumHeight(3 * self.table.verticalHeader().defaultSectionSize())
        self.table.horizontalHeader().setStretchLastSection(True)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.again_button = QPushButton(self.tr("Measure again"), objectName="positions_again")
        self.again_button.setToolTip(self.tr("Record the selected positions again, replacing them"))
        self.remove_button = QPushButton(self.tr("Remove"), objectName="positions_remove")
        self.export_positions = QPushButton(self.tr("Export…"), objectName="positions_export")
        buttons = QHBoxLayout()
        buttons.addWidget(self.again_button)
        buttons.addWidget(self.remove_button)
        buttons.addStretch(1)
        buttons.addWidget(self.export_positions)
        table_box = QGroupBox(self.tr("Positions measured"))
        column = QVBoxLayout(table_box)
        column.setContentsMargins(6, 2, 6, 4)
        column.addWidget(self.table, 1)
        column.addLayout(buttons)

        # --- right, bottom: the result, kept calibrations, apply
        self.stored_box = QComboBox(objectName="stored_calibrations")
        self.stored_box.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.stored_box.setMinimumContentsLength(8)
        self.name = QLineEdit(objectName="calibration_name")
        self.name.setMinimumWidth(60)
        self.name.setPlaceholderText(self.tr("Name"))
        self.keep_button = QPushButton(self.tr("Keep in the session"), objectName="calibration_keep")
        self.apply_channel = QSpinBox(objectName="apply_channel")
        self.apply_channel.setRange(0, 7)
        self.apply_unit = QComboBox(objectName="apply_unit")
        self.apply_unit.addItems(["g", "m/s²"])
        self.apply_button = QPushButton(self.tr("Apply to channel"), objectName="calibration_apply")
        self.apply_button.setToolTip(self.tr("The channel table shows this channel in g or m/s² from now on"))
        header = QHBoxLayout()
        header.addWidget(QLabel(self.tr("Kept:")))
        header.addWidget(self.stored_box, 2)
        header.addWidget(self.name, 1)
        header.addWidget(self.keep_button)
        apply = QHBoxLayout()
        apply.addStretch(1)
        apply.addWidget(self.apply_button)
        apply.addWidget(self.apply_channel)
        apply.addWidget(QLabel(self.tr("in")))
        apply.addWidget(self.apply_unit)
        self.result = ResultView()
        bottom = QWidget()
        column = QVBoxLayout(bottom)
        column.setContentsMargins(4, 4, 4, 4)
        column.addLayout(header)
        column.addWidget(self.result, 1)
        column.addLayout(apply)
        lower = QSplitter(Qt.Orientation.Vertical)
        lower.addWidget(table_box)
        lower.addWidget(bottom)
        lower.setSizes([150, 650])  # scaled to the room there is when first shown
        right = QWidget()
        column = QVBoxLayout(right)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(self.prompt)  # always whole: the angles to set must be readable
        column.addWidget(lower, 1)
        split = QSplitter()
        split.addWidget(scroll)
        split.addWidget(right)
        split.setStretchFactor(1, 1)
        QHBoxLayout(self).addWidget(split)
        self.prompt.listen_for_enter(self)

        # --- wiring
        self.source.currentIndexChanged.connect(self._on_source)
        self.plan_box.changed.connect(self._on_plan_changed)
        self.plan_box.kind.currentIndexChanged.connect(self._on_plan_kind)
        self.method_box.changed.connect(self._on_method_changed)
        self.start_button.clicked.connect(self.start_plan)
        self.continue_button.clicked.connect(self.continue_plan)
        self.prompt.confirmed.connect(self.sequencer.confirm)
        self.prompt.skipped.connect(self.sequencer.skip)
        self.prompt.stopped.connect(self.sequencer.stop)
        self.sequencer.waiting.connect(self._on_waiting)
        self.sequencer.settling.connect(self._on_settling)
        self.sequencer.recording.connect(self._on_recording)
        self.sequencer.recorded.connect(self._on_recorded)
        self.sequencer.ended.connect(self._on_ended)
        self.recordings_source.requested.connect(self.load_from_recordings)
        self.still_source.requested.connect(self.load_still_segments)
        self.csv_source.requested.connect(self.load_csv)
        self.model.included_changed.connect(lambda row, on: self._positions_changed())
        self.again_button.clicked.connect(self.measure_again)
        self.remove_button.clicked.connect(self.remove_selected)
        self.export_positions.clicked.connect(self._export_positions)
        self.keep_button.clicked.connect(lambda: self.keep(self.name.text()))
        self.stored_box.activated.connect(self._on_stored_chosen)
        self.apply_button.clicked.connect(self.apply)
        self.channel.valueChanged.connect(self.apply_channel.setValue)
        self.table.selectionModel().selectionChanged.connect(self._update_buttons)
        self.method_box.set_method(METHOD_OF_PLAN[self.plan_box.current_kind()])
        self._update_buttons()
        self._check_plan()

    # --- positions ---------------------------------------------------------------------------
    @property
    def positions(self) -> list[Position]:
        return self.model.positions

    def set_positions(self, positions: list[Position], steps: list[int | None] | None = None) -> None:
        self.row_step = list(steps) if steps is not None else [None] * len(positions)
        self.model.set_positions(list(flag_spread(number_visits(positions))))
        self._positions_changed()

    def _positions_changed(self) -> None:
        self._update_buttons()
        self.refresh_result()
        if not self._checking_the_plan():
            self._check_plan()

    def _checking_the_plan(self) -> bool:
        """The plan check reads the guided plan while one is set up or going on, else the positions."""
        return self.source.currentIndex() == GUIDED and (bool(self.todo) or not self.positions)

    def remove_selected(self) -> None:
        rows = sorted({i.row() for i in self.table.selectionModel().selectedRows()}, reverse=True)
        positions, steps = list(self.positions), list(self.row_step)
        for row in rows:
            del positions[row], steps[row]
        self.set_positions(positions, steps)

    def _selected_rows(self) -> list[int]:
        return sorted({i.row() for i in self.table.selectionModel().selectedRows()})

    def block(self, blocked: bool) -> None:
        self.blocked = blocked
        self._update_buttons()

    def _update_buttons(self, *_) -> None:
        busy = self.sequencer.active or self.blocked
        selected = bool(self._selected_rows())
        self.again_button.setEnabled(selected and not busy)
        self.remove_button.setEnabled(selected and not busy)
        self.export_positions.setEnabled(bool(self.positions))
        self.start_button.setEnabled(not busy)
        self.continue_button.setEnabled(not busy and bool(self.sequencer.queue) and bool(self.todo))
        self.keep_button.setEnabled(self.run is not None and self.workspace.session is not None)
        self.apply_button.setEnabled(self.run is not None)
        for widget in (
            self.source,
            self.recordings_source,
            self.still_source,
            self.csv_source,
            self.plan_box,
        ):
            widget.setEnabled(not busy)

    def _on_source(self, index: int) -> None:
        self.sources.setCurrentIndex(index)
        self._check_plan()

    def _on_plan_kind(self) -> None:
        self.method_box.set_method(METHOD_OF_PLAN[self.plan_box.current_kind()])

    def _on_plan_changed(self) -> None:
        if self._checking_the_plan():
            self._check_plan()

    def _on_method_changed(self) -> None:
        self._check_plan()
        self.refresh_result()

    # --- a guided plan ----------------------------------------------------------------------------
    def by_hand(self) -> bool:
        """A real head is turned by the operator, who confirms each position; a simulated one turns
        itself."""
        return not self.host.head_panel.controllable

    def start_plan(self) -> None:
        try:
            plan = self.plan_box.plan()
        except CalibrationError as exc:
            self.tell(translated(exc.message))
            return
        except ValueError as exc:
            self.tell(plain_message(exc))
            return
        if self.workspace.session is None:
            return
        self.plan_name = fill(self.tr("{0}, {1} positions"), self.plan_box.kind.currentText(), len(plan))
        self.todo, self._save_as = [Todo(h, d) for h, d in plan], None
        self.set_positions([])
        self.stored_box.setCurrentIndex(-1)
        self._begin(list(range(len(plan))))

    def continue_plan(self) -> None:
        if self.sequencer.queue and self.todo:
            self._begin(list(self.sequencer.queue))

    def measure_again(self) -> None:
        """Record the selected positions again; each new measurement replaces its row."""
        rows = self._selected_rows()
        if not rows or self.workspace.session is None:
            return
        self.plan_name = self.plan_name or self.tr("Calibration")
        start = len(self.todo)
        self.todo += [Todo(self.positions[r].h_deg, self.positions[r].delta_deg, r) for r in rows]
        self._begin(list(range(start, len(self.todo))))

    def _begin(self, steps: list[int]) -> None:
        self.measurements = self.plan_box.measurements.value()
        settings = self.host.settings
        length = self.measurements * settings.step_ms / 1000.0
        ok = self.sequencer.begin(
            steps, length, self.plan_box.settle.value(), self.by_hand(), setup=self._turn_head
        )
        if not ok:
            self.tell(self.tr("A recording is going on: stop it before starting a plan."))
        self._update_buttons()

    def _turn_head(self, step: int) -> None:
        todo = self.todo[step]
        h, d = self.prompt.angles() if self.by_hand() else (todo.h_deg, todo.delta_deg)
        self.host.head_panel.set_angles(h, d)

    def _title(self, step: int) -> str:
        todo = self.todo[step]
        if todo.replaces is not None:
            return fill(self.tr("Measuring position {0} again"), todo.replaces + 1)
        planned = sum(1 for t in self.todo if t.replaces is None)
        return fill(self.tr("Position {0} of {1}"), step + 1, planned)

    def _on_waiting(self, step: int) -> None:
        todo = self.todo[step]
        if self.by_hand():
            state = self.tr(
                "Turn the dividing head to these angles, correct them below if it stands elsewhere, "
                "then press Enter."
            )
        else:
            state = self.tr("The simulated head turns by itself.")
        self.prompt.set_angles(todo.h_deg, todo.delta_deg)
        self.prompt.ask(self._title(step), angles(todo.h_deg, todo.delta_deg), state, self.by_hand())

    def _on_settling(self, step: int, seconds: float) -> None:
        self.prompt.busy(fill(self.tr("Settling for {0:g} s…"), seconds))

    def _on_recording(self, step: int) -> None:
        seconds = self.measurements * self.host.settings.step_ms / 1000.0
        self.prompt.busy(fill(self.tr("Recording {0} measurements ({1:g} s)…"), self.measurements, seconds))

    def _on_recorded(self, step: int, rid: int) -> None:
        session = self.workspace.session
        if session is None:
            return
        channel, measurements = self.channel.value(), self.measurements

        def work(progress, cancelled):
            rec = session.recording(rid)
            return positions_of_recording(rec, head_spans(rec, 0.0), channel, measurements, rec.name, rid)

        self._measuring += 1
        self.jobs.run(
            work,
            lambda found, error, cancelled: self._on_measured(step, found, error),
            describe_error=describe,
        )

    def _on_measured(self, step: int, found: list[Position] | None, error: str) -> None:
        self._measuring -= 1
        if error or not found:
            self.tell(
                error
                or fill(
                    self.tr("The recording at {0} is shorter than one measurement."),
                    angles(self.todo[step].h_deg, self.todo[step].delta_deg),
                )
            )
            return
        positions, steps = list(self.positions), list(self.row_step)
        todo = self.todo[step]
        if todo.replaces is not None and todo.replaces < len(positions):
            positions[todo.replaces : todo.replaces + 1] = found
            steps[todo.replaces : todo.replaces + 1] = [steps[todo.replaces]] * len(found)
        else:  # in plan order, whatever order the jobs end in
            at = sum(1 for s in steps if s is not None and s < step)
            positions[at:at] = found
            steps[at:at] = [step] * len(found)
        self.set_positions(positions, steps)

    def _on_ended(self, completed: bool, reason: str) -> None:
        if completed:
            self.prompt.idle(self.tr("Plan done: every position is measured."), self.tr("Done"))
            self._save_as = self.plan_name or self.tr("Calibration")
            self._maybe_save()
        else:
            words = reason or self.tr("stopped")
            self.prompt.idle(
                fill(
                    self.tr("Plan paused ({0}); {1} positions to go. Continue when ready."),
                    words,
                    len(self.sequencer.queue),
                )
            )
        self._update_buttons()

    # --- positions from what exists -------------------------------------------------------------
    def _load(self, work, what: str) -> None:
        def done(positions, error, cancelled):
            if error:
                self.tell(fill(self.tr("{0}: {1}"), what, error))
            elif positions is not None:
                loaded, notes = positions
                self.todo, self.plan_name, self._save_as = [], what, None
                self.stored_box.setCurrentIndex(-1)
                self.set_positions(list(loaded))
                self.tell(
                    " ".join(
                        [
                            fill(self.tr("{0} positions from {1}."), len(loaded), what),
                            *map(translated, notes),
                        ]
                    )
                )

        self.jobs.run(
            cancellable(work),
            done,
            self.tr("Reading positions…"),
            dialog_parent=self,
            describe_error=describe,
        )

    def load_from_recordings(self, ids: list[int], settle_s: float) -> None:
        session, channel = self.workspace.session, self.channel.value()
        if session is None or not ids:
            return

        def work(progress, cancelled):
            loaded = positions_from_session(session, ids, channel, settle_s, None, progress, cancelled)
            return loaded.positions, loaded.notes

        self._load(work, self.tr("the session's recordings"))

    def load_still_segments(self, rid: int, typed: str, settle_s: float) -> None:
        session, channel = self.workspace.session, self.channel.value()
        if session is None:
            return

        def work(progress, cancelled):
            plan = parse_plan(typed)
            rec = session.recording(rid)
            spans = still_spans(rec, plan, channel, settle_s)
            return positions_of_recording(rec, spans, channel, None, rec.name, rid), ()

        self._load(work, self.tr("still segments"))

    def load_csv(self, path) -> None:
        self._load(lambda progress, cancelled: (read_positions_csv(path), ()), path.name)

    # --- results ---------------------------------------------------------------------------------
    def refresh_result(self) -> None:
        """Recompute the result from the positions as they stand (in a job; one at a time)."""
        if self._result_job is not None:
            self._result_dirty = True
            return
        positions = list(self.positions)
        if not positions:
            self.show_run(None, self.tr("No positions yet."))
            return
        params = self.method_box.params()

        def done(result, error, cancelled):
            self._result_job = None
            if self._result_dirty:
                self._result_dirty = False
                self.refresh_result()
                return
            self.show_run(result, error)
            self._maybe_save()

        self._result_job = self.jobs.run(
            cancellable(lambda progress, cancelled: run(positions, params, progress, cancelled)),
            done,
            describe_error=describe,
        )

    def show_run(self, result: CalibrationRun | None, why: str = "") -> None:
        self.run = result
        self.result.show_run(result, why)
        self._update_buttons()

    def retranslate(self) -> None:
        """The result shown written again in the language just chosen."""
        if self.run is not None:
            self.result.show_run(self.run)

    def _check_plan(self) -> None:
        """What the plan (or the positions loaded) will determine, before any reading matters."""
        if self._check_job is not None:
            self._check_dirty = True
            return
        if self._checking_the_plan():
            try:
                plan = self.plan_box.plan()
            except (CalibrationError, ValueError):
                self.plan_check.setText("")
                return
        else:
            plan = [(p.h_deg, p.delta_deg) for p in self.positions if p.included]
        if not plan:
            self.plan_check.setText(self.tr("No positions yet."))
            return
        terms, nominal = self.method_box.chosen_terms(), self.method_box.nominal_k()
        h, d = [a for a, _ in plan], [b for _, b in plan]

        def done(check, error, cancelled):
            self._check_job = None
            if self._check_dirty:
                self._check_dirty = False
                self._check_plan()
                return
            if check is None:
                self.plan_check.setText(error)
                return
            self.plan_check.setText(self.text.plan_check(check))
            self.method_box.offer_terms(check.identifiable_terms)

        self._check_job = self.jobs.run(
            lambda progress, cancelled: check_plan(h, d, terms, nominal), done, describe_error=describe
        )

    # --- the session ---------------------------------------------------------------------------
    def keep(self, name: str = "") -> int | None:
        """Keep the result shown in the session (under *name*, or one made from the plan)."""
        session = self.workspace.session
        if session is None or self.run is None:
            return None
        name = name.strip() or self.plan_name or self.tr("Calibration")
        name = f"{name} — {datetime.now():%Y-%m-%d %H:%M}"
        try:
            aid = save_calibration(session, self.run, name)
        except (OSError, ValueError) as exc:
            self.tell(fill(self.tr("Could not keep it: {0}"), exc))
            return None
        self.tell(fill(self.tr("Kept in the session as “{0}”."), name))
        self.reload_stored(select=aid)
        return aid

    def _maybe_save(self) -> None:
        """At the end of a plan, keep its result once every position is measured and reduced."""
        if self._save_as is None or self._measuring or self._result_job is not None or self.run is None:
            return
        name, self._save_as = self._save_as, None
        self.keep(name)

    def reload_stored(self, select: int | None = None) -> None:
        session = self.workspace.session
        if session is None:
            self.stored = []
            self.stored_box.clear()
            return

        def done(stored, error, cancelled):
            if stored is None:
                self.tell(error)
                return
            self.stored = stored
            self.stored_box.clear()
            for s in stored:
                self.stored_box.addItem(s.stored.name, s.stored.id)
            if select is not None:
                self.stored_box.setCurrentIndex(self.stored_box.findData(select))
            elif stored and not self.positions and not self.sequencer.active:
                self.stored_box.setCurrentIndex(len(stored) - 1)
                self.show_stored(stored[-1])
            else:
                self.stored_box.setCurrentIndex(-1)

        self.jobs.run(lambda progress, cancelled: stored_calibrations(session), done, describe_error=describe)

    def _on_stored_chosen(self, index: int) -> None:
        if 0 <= index < len(self.stored) and not self.sequencer.active:
            self.show_stored(self.stored[index])

    def show_stored(self, stored: StoredCalibration) -> None:
        """A calibration kept in the session: its positions, parameters and result, as computed."""
        self.todo, self._save_as = [], None
        self.plan_name = stored.stored.name.split(" — ")[0]
        if stored.run is not None:
            self.method_box.set_params(stored.run.params)
        self.row_step = [None] * len(stored.positions)
        self.model.set_positions(list(stored.positions))
        self._update_buttons()
        why = "" if stored.run is not None else self.tr("Its positions no longer give a result.")
        self.show_run(stored.run, why)
        self._check_plan()

    def session_changed(self, session: Session | None) -> None:
        self.sequencer.stop()
        self.todo, self.plan_name, self._save_as = [], "", None
        self.set_positions([])
        self.prompt.idle(self.tr("Nothing to set: start a plan."))
        self.recordings_changed()
        self.reload_stored()

    def recordings_changed(self) -> None:
        session = self.workspace.session
        summaries = session.recordings() if session is not None else []
        self.recordings_source.list.set_recordings(summaries)
        self.still_source.set_recordings(summaries)

    # --- apply ------------------------------------------------------------------------------------
    def apply(self) -> None:
        """The result becomes the channel's scale and offset: the plots, statistics and exports
        show calibrated g (or m/s²), and the metadata says where they came from."""
        if self.run is None:
            return
        try:
            scale = channel_scale(self.run.result)
        except CalibrationError as exc:
            self.tell(translated(exc.message))
            return
        c = self.apply_channel.value()
        specs = list(self.workspace.channels)
        if c >= len(specs):
            self.tell(fill(self.tr("There is no channel {0} in the channel table."), c))
            return
        per_unit = scale.local_g_mps2 if self.apply_unit.currentIndex() == 1 else 1.0
        unit = self.apply_unit.currentText()
        facts = ", ".join(f"{k}={v}" for k, v in scale.to_json().items())
        specs[c] = replace(
            specs[c],
            unit=unit,
            scale=per_unit / scale.scale_v_per_g,
            offset=-per_unit * scale.offset_v / scale.scale_v_per_g,
            source=f"calibration {self.plan_name or scale.method} ({facts})",
        )
        try:
            self.host.apply_channels(tuple(specs))
        except ValueError as exc:
            self.tell(plain_message(exc))
            return
        self.tell(
            fill(
                self.tr("Channel {0} now shows {1}: (U − {2:.6g} V) / {3:.6g} V/g."),
                c,
                unit,
                scale.offset_v,
                scale.scale_v_per_g,
            )
        )

    # --- small things ---------------------------------------------------------------------------
    def tell(self, text: str) -> None:
        self.message.setText(text)

    def _export_positions(self) -> None:
        path = tables.ask_csv(self, "calibration-positions.csv")
        if path is None:
            return
        try:
            tables.write_csv(path, *self.model.table())
        except OSError as exc:
            tables.warn(
                self, self.tr("Export the table"), write_failure_text(exc, f"{path}: {exc.strerror or exc}")
            )
