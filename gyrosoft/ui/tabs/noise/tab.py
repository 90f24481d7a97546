"""The Spectra & noise tab: the random component of one channel over the span selected, by the
methods of the manual's tasks 5–14 and the Allan deviation.

It listens to the workspace (the recording shown, the span selected in the plot, the channel
table, the session) and runs every analysis through the window's job runner, with progress and
Cancel. Each result is kept in the session (written by the job itself: a long record's result is
megabytes of JSON) and listed, so that it is shown again when the session is reopened. The
one-click task recording uses the window's own Start; the live spectrum follows the recording
being made.
"""

from __future__ import annotations

import math
from dataclasses import replace
from datetime import datetime

import numpy as np
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import QLabel, QScrollArea, QSplitter, QTabWidget, QVBoxLayout, QWidget

from gyrosoft.analysis.noise.shaping import ShapingFilter, discrete_acf, shaping_filter
from gyrosoft.analysis.noise.stats import Units
from gyrosoft.storage.analyses import delete_analysis
from gyrosoft.storage.session import Session, SessionError
from gyrosoft.studies import noise as noise_study
from gyrosoft.studies.noise import NoiseResult, simulated_component
from gyrosoft.studies.noise_store import save_noise, stored_noise
from gyrosoft.studies.segments import channel_segments
from gyrosoft.ui.acquisition import Acquisition
from gyrosoft.ui.jobs import JobCancelled, JobRunner, plain_message
from gyrosoft.ui.language import fill
from gyrosoft.ui.shown import shown_label, shown_name
from gyrosoft.ui.tabs.noise import curves
from gyrosoft.ui.tabs.noise.allan_view import AllanView
from gyrosoft.ui.tabs.noise.figure import ExportPlace, PlotPanel
from gyrosoft.ui.tabs.noise.form import NoiseForm
from gyrosoft.ui.tabs.noise.live import LiveRequest, LiveSpectrum
from gyrosoft.ui.tabs.noise.models_view import ModelsView
from gyrosoft.ui.tabs.noise.simulation_view import SimulationView
from gyrosoft.ui.tabs.noise.spectra_views import CorrelationView, SpectrumView
from gyrosoft.ui.tabs.noise.stats_view import StatsView
from gyrosoft.ui.tabs.noise.tables import TablePanel
from gyrosoft.ui.tabs.noise.task_recording import RunsRecordings, TaskRecorder
from gyrosoft.ui.tabs.noise.text import count, error_text, fmt, problem_text
from gyrosoft.ui.workspace import Workspace

SIMULATED_SAMPLES = 1 << 20  # the simulation (task 14) is at most this long
EXCERPT_SAMPLES = 2000  # measured and simulated samples overlaid in time


class NoiseTab(QWidget):
    #: A result is shown (a NoiseResult): analysed, chosen from those kept, or restored.
    result_shown = Signal(object)
    #: The simulated component (task 14) is drawn.
    simulation_shown = Signal()

    def __init__(
        self, workspace: Workspace, jobs: JobRunner, acquisition: Acquisition, window: RunsRecordings
    ) -> None:
        super().__init__()
        self.setObjectName("tab_noise")
        self.workspace = workspace
        self.jobs = jobs
        self.window = window
        self.place = ExportPlace()
        self.result: NoiseResult | None = None
        self.model: str | None = None
        self.shaping: ShapingFilter | None = None
        self.source = None  # the recording the result shown was computed from, when known
        self.job = None
        self.kept: dict[int, NoiseResult | None] = {}
        self.sim_seed = 0
        self._sim_job = None
        self._sim_wanted = 0  # generation of the simulation asked for last
        self._loading = None

        self.form = NoiseForm()
        scroll = QScrollArea(objectName="noise_controls", widgetResizable=True)
        scroll.setWidget(self.form)
        scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        # Always there: a scroll bar that comes and goes changes the width the wrapped labels
        # have, hence their height, hence whether it is needed — a layout that never settles.
        scroll.setVerticalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOn)
        scroll.setMinimumWidth(
            self.form.minimumSizeHint().width() + scroll.verticalScrollBar().sizeHint().width() + 4
        )
        self.title = QLabel(objectName="noise_title", wordWrap=True)
        self.stats_view = StatsView(self.place)
        self.acf_view = CorrelationView(self.place)
        self.psd_view = SpectrumView(self.place)
        self.models_view = ModelsView(self.place)
        self.sim_view = SimulationView(self.place)
        self.allan_view = AllanView(self.place)
        self.views = QTabWidget(objectName="noise_views")
        for view, text in (
            (self.stats_view, self.tr("Statistics")),
            (self.acf_view, self.tr("Correlation")),
            (self.psd_view, self.tr("Spectrum")),
            (self.models_view, self.tr("Models")),
            (self.sim_view, self.tr("Shaping && simulation")),
            (self.allan_view, self.tr("Allan deviation")),
        ):
            self.views.addTab(view, text)
        right = QWidget()
        column = QVBoxLayout(right)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(self.title)
        column.addWidget(self.views, 1)
        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(scroll)
        splitter.addWidget(right)
        splitter.setStretchFactor(1, 1)
        splitter.setCollapsible(1, False)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(splitter)

        self.task = TaskRecorder(window, acquisition, self)
        self.task.recorded.connect(self._on_task_recorded)
        self.task.failed.connect(self._on_task_failed)
        self.live = LiveSpectrum(workspace, jobs, self._live_request, self)
        self.live.updated.connect(self.psd_view.show_live)
        f = self.form
        f.analyse.clicked.connect(lambda: self.analyse())
        f.cancel.clicked.connect(self.cancel)
        f.task_record.clicked.connect(self.record_for_task)
        f.live.toggled.connect(self._on_live_toggled)
        f.stored.activated.connect(lambda _i: self.show_kept(f.stored.currentData()))
        f.delete.clicked.connect(self.delete_kept)
        self.models_view.model_chosen.connect(self.choose_model)
        self.sim_view.again.clicked.connect(lambda: self.simulate(self.sim_seed + 1))
        workspace.session_changed.connect(self._on_session)
        workspace.recording_changed.connect(lambda _r: self._on_recording())
        workspace.span_changed.connect(lambda _s: self._show_span())
        workspace.channels_changed.connect(lambda _c: self._on_channels())
        self.clear()
        self._on_recording()

    # --- what is analysed ----------------------------------------------------------------------
    def _channel_count(self) -> int:
        rec = self.workspace.recording
        if rec is not None and rec.info is not None:
            return rec.channels
        return len(self.workspace.channels)

    def _on_channels(self) -> None:
        self._fill_channels()
        if self.result is not None:
            self.stats_view.show_result(self.result, self.workspace.channel(self.result.data.channel))
            self._show_title()

    def _fill_channels(self) -> None:
        combo = self.form.channel
        current = max(0, combo.currentIndex())
        combo.blockSignals(True)
        combo.clear()
        for c in range(self._channel_count()):
            spec = self.workspace.channel(c)
            combo.addItem(shown_label(spec) if spec is not None else fill(self.tr("Channel {0}"), c), c)
        combo.setCurrentIndex(min(current, combo.count() - 1))
        combo.blockSignals(False)

    def _on_recording(self) -> None:
        self._fill_channels()
        self._show_span()

    def _span(self) -> tuple[float | None, float | None]:
        span = self.workspace.span_s
        if span is None or not self.form.use_span.isChecked():
            return (None, None)
        return span

    def _show_span(self) -> None:
        rec, span = self.workspace.recording, self.workspace.span_s
        if rec is None:
            self.form.span_label.setText(self.tr("No recording shown: choose one in Recordings, or record."))
        elif span is None:
            self.form.span_label.setText(fill(self.tr("“{0}”, all of it."), rec.name))
        else:
            self.form.span_label.setText(
                fill(self.tr("“{0}”, selected: {1} s … {2} s."), rec.name, fmt(span[0], 6), fmt(span[1], 6))
            )

    def _units(self, channel: int) -> Units | None:
        """g, mg and m/s² from the channel table's scale when the channel is shown in g."""
        spec = self.workspace.channel(channel)
        if spec is None or spec.unit != "g" or spec.scale == 0:
            return None
        return Units(1.0 / spec.scale)

    # --- analysis ------------------------------------------------------------------------------
    def analyse(self, rec=None, whole: bool = False):
        """Analyse the recording shown (or *rec*) over the span selected (or all of it); the job."""
        rec = rec if rec is not None else self.workspace.recording
        if self.job is not None:
            return None
        if rec is None or rec.info is None or rec.n_samples == 0:
            self._say(self.tr("Nothing to analyse: choose a recording in Recordings, or record one."))
            return None
        channel = max(0, self.form.channel.currentIndex())
        span = (None, None) if whole else self._span()
        params = self.form.params(self._units(channel))
        session = self.workspace.session
        name = self._name(rec, channel, span)

        def work(progress, cancelled):
            try:
                result = noise_study.run(rec, channel, span, params, progress, cancelled)
            except noise_study.Cancelled:
                raise JobCancelled() from None
            kept_id, problem = None, ""
            if session is not None and result.data.recording_id is not None:
                try:
                    kept_id = save_noise(session, result, name)
                except SessionError as exc:
                    problem = plain_message(exc)
            return result, kept_id, problem

        self.job = self.jobs.run(
            work,
            lambda out, error, cancelled: self._analysed(rec, session, name, out, error, cancelled),
            self.tr("Analysing the random component…"),
            dialog_parent=self,
            describe_error=error_text,
        )
        self._busy(True)
        self._say(fill(self.tr("Analysing “{0}”…"), name))
        return self.job

    def cancel(self) -> None:
        if self.job is not None:
            self.job.cancel()

    def _busy(self, busy: bool) -> None:
        self.form.analyse.setEnabled(not busy)
        self.form.cancel.setEnabled(busy)
        self.form.task_record.setEnabled(not busy and not self.task.active)

    def _name(self, rec, channel: int, span) -> str:
        spec = self.workspace.channel(channel)
        where = self.tr("all") if span == (None, None) else f"{fmt(span[0], 5)}–{fmt(span[1], 5)} s"
        return f"{rec.name or self.tr('recording')} · {spec.name if spec else channel} · {where}"

    def _analysed(self, rec, session, name: str, out, error: str, cancelled: bool) -> None:
        self.job = None
        self._busy(False)
        if cancelled:
            self._say(self.tr("Cancelled; nothing was kept."))
            return
        if error:
            self._say(fill(self.tr("Could not analyse: {0}"), error))
            return
        result, kept_id, problem = out
        self.source = rec
        if kept_id is not None and session is self.workspace.session:
            self.kept[kept_id] = result
            self.form.stored.addItem(f"{datetime.now():%Y-%m-%d %H:%M} · {name}", kept_id)
            self.form.stored.setCurrentIndex(self.form.stored.count() - 1)
            self.form.delete.setEnabled(True)
        self.show_result(result)
        said = [fill(self.tr("Analysed {0} samples."), count(result.stats.n_samples))]
        if kept_id is not None:
            said.append(self.tr("Kept in the session."))
        if problem:
            said.append(fill(self.tr("Not kept in the session: {0}"), problem))
        said += [problem_text(p) for p in result.notes]
        self._say(" ".join(said))

    def _say(self, text: str) -> None:
        self.form.status.setText(text)

    # --- showing a result --------------------------------------------------------------------
    def clear(self) -> None:
        self.result, self.model, self.shaping = None, None, None
        self.title.setText(self.tr("No result yet: choose a recording and a span, then Analyse."))
        for view in (
            self.stats_view,
            self.acf_view,
            self.psd_view,
            self.models_view,
            self.sim_view,
            self.allan_view,
        ):
            view.clear()

    def show_result(self, result: NoiseResult) -> None:
        self.result = result
        self.model = result.best
        self._show_title()
        self.stats_view.show_result(result, self.workspace.channel(result.data.channel))
        self.acf_view.show_result(result, self.model)
        self.psd_view.show_result(result, self.model)
        self.models_view.show_result(result, self.model)
        self.allan_view.show_result(result)
        self._update_shaping()
        self.result_shown.emit(result)

    def retranslate(self) -> None:
        """The result shown written again in the language just chosen; nothing is recomputed."""
        r, model = self.result, self.model
        if r is None:
            return
        self._show_title()
        self.stats_view.show_result(r, self.workspace.channel(r.data.channel))
        self.acf_view.show_result(r, model)
        self.psd_view.show_result(r, model)
        self.models_view.show_result(r, model)
        self.allan_view.show_result(r)
        self.sim_view.show_filter(model, self.shaping)

    def _show_title(self) -> None:
        d = self.result.data
        spec = self.workspace.channel(d.channel)
        self.title.setText(
            fill(
                self.tr("<b>{0}</b>, channel {1} ({2}): {3} s … {4} s, {5} samples at {6} S/s."),
                d.recording,
                d.channel,  # numbered from 0, as everywhere in the window
                shown_name(spec.name) if spec is not None else "?",
                fmt(d.span_s[0], 6),
                fmt(d.span_s[1], 6),
                count(d.samples_in_span),
                fmt(d.sample_rate_hz, 6),
            )
        )

    def choose_model(self, name: str) -> None:
        """Draw model *name* (one of those fitted) over the estimates, and shape and simulate it."""
        if self.result is None or curves.psd_fit(self.result, name) is None:
            return
        self.model = name
        self.acf_view.show_result(self.result, name)
        self.psd_view.show_result(self.result, name)
        self.models_view.set_model(name)
        self._update_shaping()

    def _update_shaping(self) -> None:
        r, model = self.result, self.model
        if r is None or model is None:
            self.shaping = None
        elif model == r.best and r.shaping is not None:
            self.shaping = r.shaping
        else:
            fit = curves.psd_fit(r, model)
            self.shaping = shaping_filter(model, fit.params, curves.floor_of(fit)) if fit else None
        self.sim_view.show_filter(model, self.shaping)
        self.simulate(0)

    # --- task 14: the simulated component ------------------------------------------------------
    def simulate(self, seed: int) -> None:
        """Simulate the shaping filter shown (seed *seed*) and draw it over the measured component."""
        r, f, model = self.result, self.shaping, self.model
        self.sim_seed = seed
        self._sim_wanted += 1
        if r is None or f is None or not f.valid or r.acf is None or r.welch is None:
            for panel in self.sim_view.panels():
                panel.clear()
            return
        if self._sim_job is not None:  # the one running is stale: start this one when it ends
            return
        generation = self._sim_wanted
        n = int(min(r.data.longest_segment, SIMULATED_SAMPLES))
        rec = self._source_recording(r)

        def work(progress, cancelled):
            sim = simulated_component(replace(r, shaping=f), seed, n)
            model_acf = discrete_acf(f, np.arange(r.acf.biased_v2.size), r.data.sample_rate_hz)
            measured = None
            if rec is not None and not cancelled():
                measured = measured_excerpt(rec, r)
            return sim, measured, model_acf

        self.sim_view.show_waiting(fill(self.tr("Simulating {0} samples…"), count(n)))
        self._sim_job = self.jobs.run(
            work,
            lambda out, e, c: self._simulated(generation, r, model, seed, out, e),
            describe_error=error_text,
        )

    def _simulated(self, generation: int, r, model, seed: int, out, error: str) -> None:
        self._sim_job = None
        if generation != self._sim_wanted:
            self.simulate(self.sim_seed)
            return
        if error or out is None:
            self.sim_view.show_waiting(fill(self.tr("Could not simulate: {0}"), error) if error else "")
            return
        sim, measured, model_acf = out
        self.sim_view.show_simulation(r, model, sim, measured, model_acf, seed)
        self.simulation_shown.emit()

    def _source_recording(self, r: NoiseResult):
        """The recording *r* was computed from, if it can still be read."""
        src = self.source
        if src is not None and src.recording_id == r.data.recording_id and src.name == r.data.recording:
            return src
        session, rid = self.workspace.session, r.data.recording_id
        if session is not None and rid is not None and rid in {s.id for s in session.recordings()}:
            return session.recording(rid)
        return None

    # --- the manual's task, and live -----------------------------------------------------------
    def record_for_task(self) -> None:
        error = self.task.start(self.form.task())
        if error:
            self._say(error)
            return
        plan = self.form.task()
        self.form.task_record.setEnabled(False)
        self._say(
            fill(
                self.tr("Recording {0} s at {1} ms for the task; it is analysed when it ends."),
                fmt(plan.length_s, 4),
                fmt(plan.period_ms, 4),
            )
        )

    def _on_task_failed(self, text: str) -> None:
        self._busy(self.job is not None)
        self._say(fill(self.tr("The task's recording failed: {0}"), text))

    def _on_task_recorded(self, rec) -> None:
        self._busy(False)
        self.analyse(rec, whole=True)

    def _live_request(self) -> LiveRequest:
        return LiveRequest(
            max(0, self.form.channel.currentIndex()), self.form.live_seconds.value(), self.form.params(None)
        )

    def _on_live_toggled(self, on: bool) -> None:
        self.live.set_enabled(on)
        if on:
            self.views.setCurrentWidget(self.psd_view)

    # --- results kept in the session -----------------------------------------------------------
    def _on_session(self, session: Session | None) -> None:
        self.kept.clear()
        self.form.stored.clear()
        self.form.delete.setEnabled(False)
        self.source = None
        self.clear()
        if session is None:
            return

        def work(progress, cancelled):
            return stored_noise(session)

        self._loading = self.jobs.run(work, lambda items, e, c: self._on_kept(session, items, e))

    def _on_kept(self, session: Session, items, error: str) -> None:
        self._loading = None
        if session is not self.workspace.session:
            return
        if error:
            self._say(fill(self.tr("The results kept in the session could not be read: {0}"), error))
            return
        for item in items:
            self.kept[item.stored.id] = item.result
            label = f"{kept_time(item.stored.created_utc)} · {item.stored.name}"
            if item.result is None:
                label = fill(self.tr("{0} (unreadable)"), label)
            self.form.stored.addItem(label, item.stored.id)
        self.form.delete.setEnabled(bool(items))
        if items and self.result is None:
            self.form.stored.setCurrentIndex(len(items) - 1)
            self.show_kept(items[-1].stored.id)

    def show_kept(self, kept_id: int | None) -> None:
        result = self.kept.get(kept_id) if kept_id is not None else None
        if result is None:
            if kept_id is not None:
                self._say(self.tr("That result cannot be read by this version of Gyrosoft."))
            return
        self.show_result(result)
        self._say(self.tr("Shown as kept in the session."))

    def delete_kept(self) -> None:
        kept_id = self.form.stored.currentData()
        session = self.workspace.session
        if kept_id is None or session is None:
            return
        delete_analysis(session, kept_id)
        self.kept.pop(kept_id, None)
        self.form.stored.removeItem(self.form.stored.currentIndex())
        self.form.delete.setEnabled(self.form.stored.count() > 0)

    # --- for saving and tests ----------------------------------------------------------------
    def plot_panels(self) -> list[PlotPanel]:
        return self.findChildren(PlotPanel)

    def table_panels(self) -> list[TablePanel]:
        return self.findChildren(TablePanel)


def kept_time(created_utc: str) -> str:
    """When a result was kept, in local time to the minute (the stored ISO time if unreadable)."""
    try:
        return f"{datetime.fromisoformat(created_utc).astimezone():%Y-%m-%d %H:%M}"
    except ValueError:
        return created_utc


def measured_excerpt(rec, r: NoiseResult, n: int = EXCERPT_SAMPLES) -> np.ndarray | None:
    """The first *n* samples of the result's span (its first gap-free stretch), minus the mean."""
    d = r.data
    fs = d.sample_rate_hz
    read = channel_segments(rec, d.channel, d.span_s[0], d.span_s[0] + (n + 1) / fs)
    if not read.segments or not math.isfinite(r.stats.mean_v):
        return None
    return read.segments[0].volts[:n] - r.stats.mean_v
