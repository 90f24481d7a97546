"""The main window: actions, the tabs on one workspace, the docks and the status bar.

The window owns no acquisition logic and no drawing logic. :class:`Acquisition` keeps the
engine's lifetime, the :class:`AcquisitionTab` draws, :class:`Workspace` says what is shown,
:class:`JobRunner` does long work off the GUI thread, and a 30 Hz display timer ties them
together. Nothing here waits on the device or the disk.
"""

from __future__ import annotations

from dataclasses import replace
from datetime import datetime
from pathlib import Path

import pyqtgraph.exporters as pg_exporters
from PySide6.QtCore import QByteArray, Qt, QTimer, QUrl
from PySide6.QtGui import QAction, QActionGroup, QCloseEvent, QDesktopServices, QGuiApplication, QKeySequence
from PySide6.QtWidgets import (
    QDialog,
    QDockWidget,
    QFileDialog,
    QMainWindow,
    QMessageBox,
    QTabWidget,
)

from gyrosoft import __version__
from gyrosoft.acquisition.device import SupportsHead
from gyrosoft.acquisition.engine import MEMORY_FULL, WRITE_FAILED, State, Status
from gyrosoft.acquisition.recording import HEAD_EVENT, RecordingView, head_angles, position_name
from gyrosoft.channels import ChannelSpec, channels_from_dict, device_kind
from gyrosoft.devices import DeviceSpecError, open_device
from gyrosoft.i18n import Message
from gyrosoft.settings import AcquisitionSettings, SettingsFile
from gyrosoft.storage.atomic import atomic_output
from gyrosoft.storage.output_check import OutputError, check_output
from gyrosoft.storage.spans import rows_between
from gyrosoft.storage.svg_figure import figure_svg
from gyrosoft.ui import report_flow
from gyrosoft.ui.acquisition import Acquisition
from gyrosoft.ui.acquisition_tab import AcquisitionTab
from gyrosoft.ui.axes_dialog import AxesDialog
from gyrosoft.ui.channels_dialog import ChannelsDialog
from gyrosoft.ui.export_flow import ExportDialog, ExportRequest, export_work
from gyrosoft.ui.head_panel import HeadPanel, PositionDialog, next_position
from gyrosoft.ui.icons import standard
from gyrosoft.ui.jobs import JobRunner, plain_message
from gyrosoft.ui.language import (
    LANGUAGES,
    TRANSLATIONS,
    chosen_language,
    fill,
    translated,
    write_failure_text,
)
from gyrosoft.ui.plots import AxesConfig
from gyrosoft.ui.recording_browser import RecordingBrowser
from gyrosoft.ui.retranslate import switch
from gyrosoft.ui.session_manager import IMPORT_SUFFIXES, SessionManager
from gyrosoft.ui.settings_dialog import SettingsDialog
from gyrosoft.ui.shown import show_suffixes
from gyrosoft.ui.status_bar import StatusFields
from gyrosoft.ui.tabs.calibration.tab import CalibrationTab
from gyrosoft.ui.tabs.noise.tab import NoiseTab
from gyrosoft.ui.workspace import Workspace

DISPLAY_INTERVAL_MS = 30  # ≈ 33 redraws a second: a margin over the 30 a smooth display needs
DEFAULT_SIZE = (1280, 800)
STATUS_EVERY_TICKS = 6


class MainWindow(QMainWindow):
    def __init__(self, device_spec: str | None = None, settings_file: SettingsFile | None = None) -> None:
        super().__init__()
        self.setObjectName("main_window")
        self.settings_file = settings_file or SettingsFile()
        sections, warning = self.settings_file.read()
        self.settings, settings_warning = self.settings_file.load_acquisition()
        self.prefs: dict = sections.get("ui", {}) if isinstance(sections.get("ui"), dict) else {}
        # Before any widget exists: every text below is made in this language.
        TRANSLATIONS.install(chosen_language(self.prefs.get("language")))
        self.device_spec, spec_warning = self._initial_device(device_spec)
        self.workspace = Workspace(self)
        self.jobs = JobRunner(self)
        self.acquisition = Acquisition(self)
        self.acquisition.state_changed.connect(self._on_engine_state)
        self.export_job = None
        self.report_job = None
        self.frames = 0  # display updates drawn, for the benchmark and tests
        self._ticks = 0
        self._next_after_stop = False  # "Next position" waits for the run to end
        self._position_dialog: PositionDialog | None = None

        self.sessions = SessionManager(self, self.prefs, lambda: self._store("ui", self.prefs))
        self.sessions.session_closing.connect(self._release_session)
        self.sessions.session_changed.connect(self._on_session)
        self.sessions.imported.connect(self._on_imported)
        self._build_actions()
        self._build_central()
        self._build_menus_and_toolbar()
        self.status = StatusFields(self.statusBar())
        self.setAcceptDrops(True)
        self.timer = QTimer(self)
        self.timer.setInterval(DISPLAY_INTERVAL_MS)
        self.timer.setTimerType(Qt.TimerType.PreciseTimer)
        self.timer.timeout.connect(self.tick)
        self._load_channels()
        self._restore_geometry()
        self._update_title()
        show_suffixes(self)  # the spin boxes' units in the language's symbols
        self._update_actions()
        self._show_idle_status()
        self._show_empty()
        session_warning = self.sessions.open_initial()
        for note in (warning, settings_warning, spec_warning, session_warning):
            if note:
                self.statusBar().showMessage(translated(note) if isinstance(note, Message) else note, 15000)

    # --- construction --------------------------------------------------------------------------
    def _initial_device(self, given: str | None) -> tuple[str, str | None]:
        if given is not None:
            return given, None
        stored = self.prefs.get("device", "sim")
        try:
            open_device(stored)
        except DeviceSpecError as exc:
            return "sim", fill(
                self.tr("Stored device unusable ({0}); using the simulator."), translated(exc.message)
            )
        return stored, None

    def _action(self, name: str, text: str, slot, icon: str | None = None, shortcut=None) -> QAction:
        action = QAction(text, self)
        action.setObjectName(name)
        if icon:
            action.setIcon(standard(icon))
        if shortcut is not None:
            action.setShortcut(QKeySequence(shortcut))
            _tip_with_shortcut(action)
        action.triggered.connect(slot)
        return action

    def _build_actions(self) -> None:
        ctrl, shift = Qt.Modifier.CTRL, Qt.Modifier.SHIFT
        self.action_start = self._action(
            "action_start", self.tr("Start"), self.start, "SP_MediaPlay", Qt.Key.Key_F5
        )
        self.action_stop = self._action(
            "action_stop", self.tr("Stop"), self.stop, "SP_MediaStop", QKeySequence(shift | Qt.Key.Key_F5)
        )
        self.action_next_position = self._action(
            "action_next_position",
            self.tr("Next position"),
            self.next_position,
            "SP_MediaSkipForward",
            Qt.Key.Key_F6,
        )
        self.action_settings = self._action(
            "action_settings",
            self.tr("Settings…"),
            self.edit_settings,
            "SP_FileDialogDetailedView",
            QKeySequence(ctrl | Qt.Key.Key_Comma),
        )
        self.action_channels = self._action(
            "action_channels",
            self.tr("Channels…"),
            self.edit_channels,
            None,
            QKeySequence(ctrl | Qt.Key.Key_K),
        )
        self.action_axes = self._action(
            "action_axes",
            self.tr("Axes…"),
            self.edit_axes,
            "SP_FileDialogListView",
            QKeySequence(ctrl | Qt.Key.Key_G),
        )
        self.action_follow = self._action("action_follow", self.tr("Follow the latest data"), self._on_follow)
        self.action_follow.setCheckable(True)
        self.action_cursors = self._action(
            "action_cursors", self.tr("Cursors"), self._on_cursors, None, QKeySequence(ctrl | Qt.Key.Key_T)
        )
        self.action_cursors.setCheckable(True)
        self.action_overlay = self._action(
            "action_overlay", self.tr("All channels in one plot"), self._on_overlay
        )
        self.action_overlay.setCheckable(True)
        self.action_table = self._action("action_table", self.tr("Table of values"), self._on_table_shown)
        self.action_table.setCheckable(True)
        self.action_readout = self._action("action_readout", self.tr("Statistics"), self._on_readout_shown)
        self.action_readout.setCheckable(True)
        self.action_save_picture = self._action(
            "action_save_picture",
            self.tr("Save picture…"),
            self.save_picture_dialog,
            "SP_DialogSaveButton",
            QKeySequence.StandardKey.Save,
        )
        self.action_export_excel = self._action(
            "action_export_excel",
            self.tr("Export to Excel…"),
            lambda: self.export_dialog(".xlsx"),
            "SP_ArrowDown",
            QKeySequence(ctrl | Qt.Key.Key_E),
        )
        self.action_export_text = self._action(
            "action_export_text",
            self.tr("Export to text…"),
            lambda: self.export_dialog(".txt"),
            "SP_FileIcon",
        )
        self.action_new_session = self._action(
            "action_new_session",
            self.tr("New session"),
            self.sessions.new,
            "SP_FileDialogNewFolder",
            QKeySequence.StandardKey.New,
        )
        self.action_open_session = self._action(
            "action_open_session",
            self.tr("Open session…"),
            self.sessions.open_dialog,
            "SP_DialogOpenButton",
            QKeySequence.StandardKey.Open,
        )
        self.action_save_session_as = self._action(
            "action_save_session_as",
            self.tr("Save session as…"),
            self.sessions.save_as_dialog,
            None,
            QKeySequence.StandardKey.SaveAs,
        )
        self.action_report = self._action("action_report", self.tr("Lab report…"), self.report_dialog)
        self.action_import = self._action(
            "action_import",
            self.tr("Import a table…"),
            lambda: self.sessions.import_dialog(self.settings.sample_rate_hz),
            None,
            QKeySequence(ctrl | Qt.Key.Key_I),
        )
        # Ctrl+Q everywhere: Qt's standard Quit key is empty on Windows.
        self.action_quit = self._action(
            "action_quit", self.tr("Quit"), self.close, None, QKeySequence(ctrl | Qt.Key.Key_Q)
        )
        self.action_about = self._action("action_about", self.tr("About Gyrosoft"), self._about)

    def _build_central(self) -> None:
        self.tabs = QTabWidget(objectName="tabs")
        self.tabs.setDocumentMode(True)
        self.acq_tab = AcquisitionTab(self.workspace, self.jobs)
        self.tabs.addTab(self.acq_tab, self.tr("Acquisition"))
        self.calibration_tab = CalibrationTab(self.workspace, self.jobs, self.acquisition, self)
        self.tabs.addTab(self.calibration_tab, self.tr("Calibration"))
        self.noise_tab = NoiseTab(self.workspace, self.jobs, self.acquisition, self)
        self.tabs.addTab(self.noise_tab, self.tr("Spectra && noise"))
        self.acq_tab.span_changed.connect(self.workspace.set_span)
        self.setCentralWidget(self.tabs)
        self.plots = self.acq_tab.plots
        self.table = self.acq_tab.table
        self.table_model = self.acq_tab.table_model
        self.readout = self.acq_tab.readout
        self.plots.apply_axes(AxesConfig.from_dict(self.prefs.get("axes", {})))
        self.plots.x_moved_by_user.connect(self._sync_follow)
        self._last_auto_mode = self.plots.axes.x_mode if self.plots.axes.x_mode != "fixed" else "all"
        self._sync_follow()
        self.action_overlay.setChecked(self.plots.axes.overlay)
        self.table.setVisible(bool(self.prefs.get("table_shown", True)))
        self.action_table.setChecked(self.table.isVisibleTo(self.acq_tab))
        self.readout.setVisible(bool(self.prefs.get("readout_shown", True)))
        self.action_readout.setChecked(self.readout.isVisibleTo(self.acq_tab))

        head = self.prefs.get("head", [0.0, 0.0])
        self.head_panel = HeadPanel(*_angles(head))
        self.head_panel.head_changed.connect(self._on_head_changed)
        self.head_dock = QDockWidget(self.tr("Dividing head"), self, objectName="dock_head")
        self.head_dock.setWidget(self.head_panel)
        self.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.head_dock)
        self._update_head_controls()
        self.browser = RecordingBrowser()
        self.browser.jobs = self.jobs
        self.workspace.channels_changed.connect(self.browser.set_channels)
        self.browser.selected.connect(self.show_recording)
        self.browser.changed.connect(self._on_browser_changed)
        self.browser_dock = QDockWidget(self.tr("Recordings"), self, objectName="dock_recordings")
        self.browser_dock.setWidget(self.browser)
        self.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.browser_dock)

    def _build_menus_and_toolbar(self) -> None:
        menu = self.menuBar()
        file_menu = menu.addMenu(self.tr("&File"))
        file_menu.addActions([self.action_new_session, self.action_open_session])
        self.recent_menu = file_menu.addMenu(self.tr("Open recent"))
        self.recent_menu.setObjectName("menu_recent")
        self.recent_menu.aboutToShow.connect(self._fill_recent)
        file_menu.addAction(self.action_save_session_as)
        file_menu.addSeparator()
        file_menu.addAction(self.action_import)
        file_menu.addSeparator()
        file_menu.addActions([self.action_save_picture, self.action_export_excel, self.action_export_text])
        file_menu.addAction(self.action_report)
        file_menu.addSeparator()
        file_menu.addAction(self.action_quit)
        run_menu = menu.addMenu(self.tr("&Acquisition"))
        run_menu.addActions([self.action_start, self.action_stop, self.action_next_position])
        run_menu.addSeparator()
        run_menu.addActions([self.action_settings, self.action_channels])
        view_menu = menu.addMenu(self.tr("&View"))
        view_menu.addActions([self.action_axes, self.action_follow, self.action_cursors, self.action_overlay])
        view_menu.addSeparator()
        view_menu.addActions(
            [
                self.action_table,
                self.action_readout,
                self.head_dock.toggleViewAction(),
                self.browser_dock.toggleViewAction(),
            ]
        )
        view_menu.addSeparator()
        self.language_menu = view_menu.addMenu(self.tr("Language"))
        self.language_menu.setObjectName("menu_language")
        group = QActionGroup(self)
        for code, name in LANGUAGES:  # each name in its own language, so anyone finds theirs
            action = self.language_menu.addAction(name)
            action.setObjectName(f"action_language_{code}")
            action.setCheckable(True)
            action.setChecked(code == TRANSLATIONS.language)
            action.setActionGroup(group)
            action.triggered.connect(lambda _checked=False, code=code: self.set_language(code))
        help_menu = menu.addMenu(self.tr("&Help"))
        help_menu.addAction(self.action_about)
        toolbar = self.addToolBar(self.tr("Main"))
        toolbar.setObjectName("toolbar_main")
        toolbar.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        toolbar.addActions([self.action_start, self.action_stop, self.action_next_position])
        toolbar.addSeparator()
        toolbar.addActions(
            [self.action_settings, self.action_channels, self.action_axes, self.action_cursors]
        )
        toolbar.addSeparator()
        toolbar.addActions([self.action_save_picture, self.action_export_excel, self.action_export_text])

    # --- language -------------------------------------------------------------------------------
    def set_language(self, code: str) -> None:
        """Switch the whole window to *code* in place and remember it: the session, the recording
        shown and a running acquisition go on as they were."""
        switch(self, lambda: TRANSLATIONS.install(code))
        self._save_pref("language", code)
        self.findChild(QAction, f"action_language_{TRANSLATIONS.language}").setChecked(True)
        self.retranslate()

    def retranslate(self) -> None:
        """Write again the texts filled in with values, which the switch cannot match."""
        show_suffixes(self)
        for action in self.findChildren(QAction):
            if not action.shortcut().isEmpty():
                _tip_with_shortcut(action)
        self._update_title()
        if self.sessions.session is not None:
            self.browser.refresh()
        if self.workspace.live:
            self._update_status()
        elif self.recording is not None:
            self._show_recording_status(self.recording)
        else:
            self._show_idle_status()
        for tab in (self.acq_tab, self.calibration_tab, self.noise_tab):
            retranslate = getattr(tab, "retranslate", None)
            if callable(retranslate):
                retranslate()

    # --- geometry ---------------------------------------------------------------------------
    def _restore_geometry(self) -> None:
        """The last geometry and dock layout, else the default size; within the screen either way."""
        geometry, state = self.prefs.get("geometry"), self.prefs.get("window_state")
        restored = isinstance(geometry, str) and self.restoreGeometry(
            QByteArray.fromBase64(geometry.encode())
        )
        if isinstance(state, str):
            self.restoreState(QByteArray.fromBase64(state.encode()))
        if not restored:
            self.resize(*DEFAULT_SIZE)
        self.fit_to_screen()

    def fit_to_screen(self) -> None:
        """Keep the window inside the screen's available area (task bar and panels excluded): a
        1280×800 window on a 1366×768 laptop would hang below the screen, status bar and all."""
        screen = self.screen() or QGuiApplication.primaryScreen()
        if screen is None:
            return
        area = screen.availableGeometry()
        frame = self.frameGeometry().size() - self.geometry().size()  # title bar and borders
        width = min(self.width(), area.width() - frame.width())
        height = min(self.height(), area.height() - frame.height())
        self.resize(max(640, width), max(480, height))
        x = min(max(self.x(), area.left()), area.right() - self.frameGeometry().width() + 1)
        y = min(max(self.y(), area.top()), area.bottom() - self.frameGeometry().height() + 1)
        self.move(max(area.left(), x), max(area.top(), y))

    def _save_geometry(self) -> None:
        self.prefs["geometry"] = bytes(self.saveGeometry().toBase64()).decode()
        self.prefs["window_state"] = bytes(self.saveState().toBase64()).decode()
        self._store("ui", self.prefs)

    # --- channels ------------------------------------------------------------------------------
    def _channel_count(self) -> int:
        rec = self.workspace.recording
        if rec is not None and rec.info is not None:
            return rec.channels
        return self.settings.channels

    def _load_channels(self) -> None:
        stored = self.prefs.get("channels", {})
        kind = device_kind(self.device_spec)
        data = stored.get(kind) if isinstance(stored, dict) else None
        count = max(self._channel_count(), len(data) if isinstance(data, list) else 0)
        self.workspace.set_channels(channels_from_dict(data, kind, count))

    def _ensure_channels(self, count: int) -> None:
        """The channel table covers *count* channels (padded with the device's defaults)."""
        if len(self.workspace.channels) < count:
            stored = [s.to_dict() for s in self.workspace.channels]
            self.workspace.set_channels(channels_from_dict(stored, device_kind(self.device_spec), count))

    def edit_channels(self) -> None:
        self._ensure_channels(self._channel_count())
        dialog = ChannelsDialog(self.workspace.channels, self)
        if dialog.exec() == QDialog.DialogCode.Accepted:
            self.apply_channels(dialog.channels())

    def apply_channels(self, specs: tuple[ChannelSpec, ...]) -> None:
        problems = [p for s in specs for p in s.validate()]
        if problems:
            raise ValueError(problems[0])
        self.workspace.set_channels(specs)
        stored = self.prefs.get("channels") if isinstance(self.prefs.get("channels"), dict) else {}
        stored[device_kind(self.device_spec)] = [s.to_dict() for s in specs]
        self._save_pref("channels", stored)

    # --- acquisition -----------------------------------------------------------------------------
    @property
    def engine(self):
        return self.acquisition.engine

    @property
    def recording(self) -> RecordingView | None:
        return self.workspace.recording

    @property
    def running(self) -> bool:
        return self.acquisition.running

    def start(self) -> None:
        if self.running or self.sessions.session is None:
            return
        try:
            device = open_device(self.device_spec)
        except DeviceSpecError as exc:
            self._warn(self.tr("Cannot start"), plain_message(exc))
            return
        h, delta = self.head_panel.angles()
        if isinstance(device, SupportsHead):
            device.set_head(h, delta)
        previous = self._previous_annotations()
        writer = self.sessions.session.new_recording(
            self._unique_name(position_name(h, delta)),
            previous.get("operator", ""),
            previous.get("sensor_serial", ""),
        )
        self.workspace.set_recording(writer, live=True)
        self.acquisition.start(device, self.settings, writer)
        if not isinstance(device, SupportsHead):  # the operator's word for where the head stands
            self.acquisition.note(HEAD_EVENT, {"h_deg": h, "delta_deg": delta, "source": "operator"})
        self._show_empty()
        self._save_pref("device", self.device_spec)  # the next session opens on it
        self.timer.start()
        self._update_actions()
        self.statusBar().showMessage(self.tr("Starting…"))

    def _previous_annotations(self) -> dict[str, str]:
        """Operator and sensor serial of the session's last recording: carried over to the next."""
        session = self.sessions.session
        summaries = session.recordings() if session is not None else []
        if not summaries:
            return {}
        last = summaries[-1]
        return {"operator": last.operator, "sensor_serial": last.sensor_serial}

    def _unique_name(self, wanted: str) -> str:
        names = {s.name for s in self.sessions.session.recordings()} if self.sessions.session else set()
        name, k = wanted, 2
        while name in names:
            name, k = f"{wanted} ({k})", k + 1
        return name

    def _show_empty(self) -> None:
        """Empty plots and table for the configured channels, until data arrives."""
        self._ensure_channels(self.settings.channels)
        self.acq_tab.show_empty(self.settings.sample_rate_hz, self.settings.channels)

    def stop(self) -> None:
        if self.running:
            self.acquisition.stop()
            self.action_stop.setEnabled(False)
            self.statusBar().showMessage(self.tr("Stopping…"))

    def next_position(self) -> None:
        """Stop the run (if any), turn the head to the next position — the simulator's by itself,
        the real one by the operator, who confirms the angles — and record there."""
        if self.running:
            self._next_after_stop = True
            self.stop()
            return
        h, delta = next_position(*self.head_panel.standing())  # from where the head is, not a shown recording
        if self._head_controllable():
            self.head_panel.set_angles(h, delta)
            self.start()
            return
        self._position_dialog = PositionDialog(h, delta, self)
        self._position_dialog.accepted.connect(lambda: self._on_position_confirmed(self._position_dialog))
        self._position_dialog.open()

    def _on_position_confirmed(self, dialog: PositionDialog) -> None:
        self.confirm_position(*dialog.angles())

    def confirm_position(self, h_deg: float, delta_deg: float) -> None:
        """The operator has turned the head to (h, δ): record there."""
        self._position_dialog = None
        self.head_panel.set_angles(h_deg, delta_deg)
        self.start()

    def _on_engine_state(self, state: State, message: Message) -> None:
        engine = self.engine
        if engine is None:
            return
        if state is State.RUNNING and engine.ring is not None and engine.stream is not None:
            self._ensure_channels(engine.stream.channels)
            self.acq_tab.show_live(
                engine.ring,
                engine.stream.sample_rate_hz,
                engine.stream.conversion,
                engine.stream.channels,
                self.recording,
            )
            self.statusBar().showMessage(self.tr("Recording"))
            rid = self.recording.recording_id if self.recording is not None else None
            self.browser.set_busy({rid} if rid is not None else set())
            self.browser.refresh(select=rid)
        elif state in (State.FINISHED, State.FAILED):
            self.timer.stop()
            self.tick()
            self.browser.set_busy(set())
            rid = self.recording.recording_id if self.recording is not None else None
            if rid is not None and self.sessions.session is not None:
                self.browser.refresh(select=rid)
                self.show_recording(rid)
            shown = translated(message)  # the engine's reasons are marked
            if state is State.FAILED or message.text == MEMORY_FULL:
                self._next_after_stop = False
                self.statusBar().showMessage(fill(self.tr("Stopped: {0}"), shown))
                self._warn(self.tr("Acquisition stopped"), self._failure_text(message, shown))
            else:
                self.statusBar().showMessage(fill(self.tr("Stopped: {0}"), shown), 10000)
            if self._next_after_stop:
                self._next_after_stop = False
                QTimer.singleShot(0, self.next_position)
        self._update_actions()

    def _failure_text(self, message: Message, shown: str) -> str:
        if message.text == WRITE_FAILED:  # it says itself what the file kept
            return shown
        n = self.recording.n_samples if self.recording is not None else 0
        return fill(self.tr("{0}\n\nThe {1} samples recorded before this are kept."), shown, f"{n:,}")

    def tick(self) -> None:
        """One display update: plot, table, readout and status bar, from what has arrived."""
        if self.acq_tab.tick(self.running):
            self.frames += 1
        self._ticks += 1
        if self.running and self._ticks % STATUS_EVERY_TICKS:
            return  # counts changing 33 times a second cannot be read: the status follows at 5 Hz
        rec = self.recording
        if rec is not None and rec.recording_id is not None and self.running:
            self.browser.show_length(rec.recording_id, rec.n_samples / rec.sample_rate_hz)
        self._update_status()
        self._update_actions()

    # --- status ------------------------------------------------------------------------------
    def _show_idle_status(self) -> None:
        s = self.settings
        self.status.show(
            Status(State.IDLE, "", s.sample_rate_hz, s.channels, 0, 0, 0.0), [], self._device_name()
        )

    def _device_name(self) -> str:
        if self.engine is not None and self.engine.info is not None:
            return self.engine.info.description
        kind = device_kind(self.device_spec)
        if kind == "sim":
            return self.tr("Simulator")
        return self.device_spec.partition(":")[2] or self.device_spec

    def _update_status(self) -> None:
        if self.engine is None or not self.workspace.live:
            return
        clipped = self.recording.clipped if self.recording is not None and self.recording.info else []
        self.status.show(self.engine.status(), clipped, self._device_name())

    def _update_actions(self) -> None:
        running = self.running
        rec = self.recording
        has_data = rec is not None and rec.n_samples > 0
        self.action_start.setEnabled(not running)
        self.action_stop.setEnabled(running and not self.acquisition.stopping)
        self.action_next_position.setEnabled(not self.acquisition.stopping and self._position_dialog is None)
        self.action_settings.setEnabled(not running)
        self.action_channels.setEnabled(True)
        exporting = self.export_job is not None
        self.action_export_excel.setEnabled((has_data or self._session_has_data()) and not exporting)
        self.action_export_text.setEnabled(has_data and not exporting)
        self.action_save_picture.setEnabled(self.plots.points_drawn() > 0)
        self.action_report.setEnabled(self._session_has_data() and self.report_job is None)
        # The session cannot change under a running recording (it is being written into).
        for action in (self.action_new_session, self.action_open_session, self.action_save_session_as):
            action.setEnabled(not running)
        self.action_import.setEnabled(not running)

    def _session_has_data(self) -> bool:
        return self.browser.count() > 0 if self.sessions.session is not None else False

    def _update_title(self) -> None:
        session = self.sessions.session
        if session is None:
            self.setWindowTitle(self.tr("Gyrosoft"))
        elif self.sessions.is_scratch:
            self.setWindowTitle(self.tr("Scratch session — Gyrosoft"))
        else:
            self.setWindowTitle(fill(self.tr("{0} — Gyrosoft"), session.path.stem))
        self.setWindowFilePath(str(session.path) if session is not None else "")

    # --- settings, axes, head --------------------------------------------------------------------
    def edit_settings(self) -> None:
        dialog = SettingsDialog(self.settings, self.device_spec, self)
        if dialog.exec() == QDialog.DialogCode.Accepted:
            self.apply_device(dialog.device_spec())
            self.apply_settings(dialog.settings())

    def apply_device(self, spec: str) -> None:
        """Use the device *spec* from the next Start on (it must be a valid spec)."""
        open_device(spec)  # raises DeviceSpecError naming what is wrong
        changed_kind = device_kind(spec) != device_kind(self.device_spec)
        self.device_spec = spec
        self._save_pref("device", spec)
        if changed_kind:
            self._load_channels()
        self._update_head_controls()
        self._update_title()
        if not self.running:
            self._show_idle_status()

    def apply_settings(self, settings: AcquisitionSettings) -> None:
        errors = settings.validate()
        if errors:
            raise ValueError(errors[0].message)
        self.settings = settings
        self._store("acquisition", settings.to_dict())
        self._ensure_channels(settings.channels)
        if not self.running:
            self._show_idle_status()
            if self.recording is None:
                self._show_empty()

    def edit_axes(self) -> None:
        AxesDialog(self.plots.axes, self.apply_axes, self).exec()

    def apply_axes(self, axes: AxesConfig) -> None:
        self.plots.apply_axes(axes)
        if axes.x_mode != "fixed":
            self._last_auto_mode = axes.x_mode
        self._sync_follow()
        self.action_overlay.setChecked(axes.overlay)
        self._save_pref("axes", axes.to_dict())

    def _sync_follow(self) -> None:
        self.action_follow.setChecked(self.plots.axes.x_mode != "fixed")

    def _on_follow(self, checked: bool) -> None:
        mode = self._last_auto_mode if checked else "fixed"
        self.apply_axes(replace(self.plots.axes, x_mode=mode))

    def _on_cursors(self, checked: bool) -> None:
        self.plots.set_cursors(self.plots.cursors_in_view() if checked else None)

    def _on_overlay(self, checked: bool) -> None:
        self.apply_axes(replace(self.plots.axes, overlay=checked))

    def _on_table_shown(self, checked: bool) -> None:
        self.table.setVisible(checked)
        self._save_pref("table_shown", checked)

    def _on_readout_shown(self, checked: bool) -> None:
        self.readout.setVisible(checked)
        self._save_pref("readout_shown", checked)
        if checked:
            self.acq_tab.update_readout()

    def _on_head_changed(self, h_deg: float, delta_deg: float) -> None:
        if not self.acquisition.set_head(h_deg, delta_deg):
            # A real head is turned by hand: record what the operator says it was set to.
            self.acquisition.note(HEAD_EVENT, {"h_deg": h_deg, "delta_deg": delta_deg, "source": "operator"})
        self._save_pref("head", [h_deg, delta_deg])
        self.statusBar().showMessage(
            fill(self.tr("Dividing head: h = {0:g}°, δ = {1:g}°"), h_deg, delta_deg), 5000
        )

    def _head_controllable(self) -> bool:
        try:
            return isinstance(open_device(self.device_spec), SupportsHead)
        except DeviceSpecError:
            return False

    def _update_head_controls(self) -> None:
        self.head_panel.set_controllable(self._head_controllable())

    def _save_pref(self, key: str, value) -> None:
        self.prefs[key] = value
        self._store("ui", self.prefs)

    def _store(self, section: str, values: dict) -> None:
        """Keep a section of the settings file; if it cannot be written, say so and go on."""
        warning = self.settings_file.update(section, values)
        if warning is not None:
            self.statusBar().showMessage(translated(warning), 15000)

    # --- pictures and exports ------------------------------------------------------------------
    def save_picture_dialog(self) -> None:
        name, chosen = QFileDialog.getSaveFileName(
            self,
            self.tr("Save picture"),
            str(self._export_folder() / f"gyrosoft-{datetime.now():%Y%m%d-%H%M%S}.png"),
            self.tr("PNG image (*.png);;SVG drawing (*.svg)"),
        )
        if name:
            path = Path(name)
            if path.suffix.lower() not in (".png", ".svg"):
                path = path.with_name(path.name + (".svg" if "svg" in chosen.lower() else ".png"))
            self.save_picture(path)

    def save_picture(self, path: Path) -> None:
        """The plots as PNG (at twice the screen's resolution) or SVG, chosen by extension."""
        path = Path(path)
        try:
            with atomic_output(path) as tmp:
                if path.suffix.lower() == ".svg":
                    self._render_svg(tmp)
                else:
                    exporter = pg_exporters.ImageExporter(self.plots.ci)
                    exporter.parameters()["width"] = max(800, 2 * int(self.plots.width()))
                    exporter.export(str(tmp))
        except OSError as exc:
            self._warn(self.tr("Save picture"), write_failure_text(exc, f"{path}: {exc.strerror or exc}"))
            return
        self.statusBar().showMessage(fill(self.tr("Saved the picture as {0}"), path), 10000)

    def _render_svg(self, path: Path) -> None:
        size = self.plots.size()
        svg = figure_svg(size.width(), size.height(), self.plots.figure(), self.windowTitle())
        path.write_text(svg, encoding="utf-8")

    def _export_folder(self) -> Path:
        folder = Path(self.prefs.get("export_folder", str(Path.home())))
        return folder if folder.is_dir() else Path.home()

    def export_dialog(self, suffix: str) -> None:
        rec = self.recording
        session = self.sessions.session
        count = len(session.recordings()) if session is not None else 0
        if rec is None and count == 0:
            return
        started = rec.info.started_utc.astimezone() if rec is not None and rec.info else datetime.now()
        suggested = self._export_folder() / f"gyrosoft-{started:%Y%m%d-%H%M%S}{suffix}"
        dialog = ExportDialog(
            suffix,
            suggested,
            bool(self.prefs.get("export_legacy", False)),
            bool(self.prefs.get("export_open_after", False)),
            view_span=self.plots.view_span_s() if rec is not None else None,
            parent=self,
            recordings_in_session=count,
            decimal=self.prefs.get("export_decimal"),
            bom=self.prefs.get("export_bom"),
        )
        if rec is None:
            dialog.what.setCurrentIndex(1)
        if dialog.exec() != QDialog.DialogCode.Accepted:
            return
        request = dialog.request()
        if request.span_s is not None and rec is not None:
            request = replace(request, rows=rows_between(rec, *request.span_s))
        if request.path.exists() and not self._confirm(
            self.tr("Replace file?"), fill(self.tr("{0} exists. Replace it?"), request.path)
        ):
            return
        self.prefs["export_legacy"] = (
            request.options.legacy_layout if suffix == ".xlsx" else self.prefs.get("export_legacy", False)
        )
        if suffix != ".xlsx":
            self.prefs["export_decimal"] = request.options.decimal
            self.prefs["export_bom"] = dialog.encoding.currentData()
        self.prefs["export_open_after"] = request.open_after
        self._save_pref("export_folder", str(request.path.parent))
        self.run_export(request)

    def run_export(self, request: ExportRequest):
        """Write *request* in the background: the recording shown, or every one of the session."""
        if request.whole_session:
            session = self.sessions.session
            assert session is not None
            recordings = [session.recording(s.id) for s in session.recordings()]
            rows = sum(r.n_samples for r in recordings)
        else:
            assert self.recording is not None
            recordings = [self.recording]
            rows = (
                min(request.rows[1], self.recording.n_samples) - request.rows[0]
                if request.rows
                else self.recording.n_samples
            )
        work = export_work(recordings, request, self.workspace.channels)
        job = self.jobs.run(
            work,
            lambda path, error, cancelled: self._on_export_done(request, rows, path, error, cancelled),
            fill(self.tr("Writing {0}…"), request.path.name),
            dialog_parent=self,
        )
        self.export_job = job
        self._update_actions()
        return job

    def _on_export_done(self, request: ExportRequest, rows: int, path, error: str, cancelled: bool) -> None:
        self.export_job = None
        if path:
            self.statusBar().showMessage(
                fill(self.tr("Exported {0} samples to {1}"), f"{rows:,}", path), 15000
            )
            if request.open_after:
                QDesktopServices.openUrl(QUrl.fromLocalFile(path))
        elif cancelled:
            self.statusBar().showMessage(self.tr("Export cancelled; no file was written."), 10000)
        else:
            self._warn(self.tr("Export failed"), error)
        self._update_actions()

    # --- the lab report --------------------------------------------------------------------------
    def report_dialog(self) -> None:
        session = self.sessions.session
        if session is None:
            return
        name, chosen = QFileDialog.getSaveFileName(
            self,
            self.tr("Lab report"),
            str(self._export_folder() / f"{session.path.stem}-report.pdf"),
            self.tr("PDF document (*.pdf);;HTML page (*.html)"),
        )
        if name:
            path = Path(name)
            if path.suffix.lower() not in (".pdf", ".html", ".htm"):
                path = path.with_name(path.name + (".html" if "html" in chosen.lower() else ".pdf"))
            self._save_pref("export_folder", str(path.parent))
            self.write_report(path)

    def write_report(self, path: Path):
        """Build the open session's report in the background and write it to *path*."""
        session = self.sessions.session
        assert session is not None
        try:  # before the work, as ``gyrosoft-cli report`` does: a PDF open in a reader, CON.pdf
            check_output(Path(path))
        except OutputError as exc:
            self._warn(self.tr("Lab report"), translated(exc.message) if exc.message else str(exc))
            return None
        self.report_job = self.jobs.run(
            report_flow.report_work(session.path, Path(path)),
            lambda report, error, cancelled: self._on_report_done(Path(path), report, error, cancelled),
            self.tr("Building the lab report…"),
            dialog_parent=self,
        )
        self._update_actions()
        return self.report_job

    def _on_report_done(self, path: Path, report, error: str, cancelled: bool) -> None:
        self.report_job = None
        self._update_actions()
        if report is not None:
            try:
                report_flow.finish(report, path)
            except OSError as exc:
                error = write_failure_text(exc, f"{path}: {exc.strerror or exc}")
            else:
                self.statusBar().showMessage(self.tr("Wrote the lab report to {0}").format(path), 15000)
                return
        if cancelled:
            self.statusBar().showMessage(self.tr("Lab report cancelled; no file was written."), 10000)
        else:
            self._warn(self.tr("Lab report"), error)

    # --- closing and questions -------------------------------------------------------------------
    def _confirm(self, title: str, text: str) -> bool:
        answer = QMessageBox.question(
            self, title, text, QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.No
        )
        return answer == QMessageBox.StandardButton.Yes

    def _warn(self, title: str, text: str) -> None:
        box = QMessageBox(QMessageBox.Icon.Warning, title, text, QMessageBox.StandardButton.Ok, self)
        box.setObjectName("warning_box")
        box.open()  # window-modal but not blocking: the display keeps running

    def _about(self) -> None:
        QMessageBox.about(
            self,
            self.tr("About Gyrosoft"),
            fill(
                self.tr(
                    "Gyrosoft {0}\n\nThe lab program for the AT-1104 accelerometer on an optical dividing "
                    "head: acquisition, statistics and export today, calibration and noise analysis next."
                ),
                __version__,
            ),
        )

    def closeEvent(self, event: QCloseEvent) -> None:
        # Nothing to ask: every sample is already in the session file.
        if self.sessions.session is None:  # closed already
            event.accept()
            return
        self._save_geometry()
        self.jobs.cancel_all_and_wait()
        self.acquisition.shutdown()
        self.timer.stop()
        self.sessions.close()
        event.accept()

    # --- sessions and recordings -------------------------------------------------------------------
    def _release_session(self) -> None:
        """Before the session closes: keep what is typed, and let nothing read it any more."""
        self.browser.set_session(None)
        self.workspace.set_session(None)
        self._show_empty()

    def _on_session(self, session) -> None:
        self.workspace.set_session(session)
        self.browser.set_session(session)
        self._show_empty()
        self._update_title()
        self._update_actions()
        if session.storage_note is not None:  # on a network drive: a rollback journal, one writer
            self.statusBar().showMessage(translated(session.storage_note), 30000)
        summaries = session.recordings()
        if summaries:  # show the latest (select() alone emits nothing if that row was selected already)
            self.browser.select(summaries[-1].id)
            self.show_recording(summaries[-1].id)

    def _on_browser_changed(self) -> None:
        rec = self.recording
        shown = rec.recording_id if rec is not None else None
        if shown is not None and not self.running:
            ids = {s.id for s in self.sessions.session.recordings()}
            if shown not in ids:  # the recording shown was deleted
                self.workspace.set_recording(None)
                self._show_empty()
                self._show_idle_status()
                self._update_actions()
        self.workspace.recordings_edited.emit()

    def _on_imported(self, rid: int) -> None:
        self.browser.refresh(select=rid)
        self.statusBar().showMessage(self.tr("Imported as a new recording of the session"), 10000)

    def show_recording(self, rid: int) -> None:
        """Show a stored recording in the plot and the table (not while acquiring)."""
        if self.running or self.sessions.session is None:
            return
        rec = self.sessions.session.recording(rid)
        self.workspace.set_recording(rec)
        self._ensure_channels(rec.channels)
        if self.plots.axes.x_mode == "fixed":  # a span zoomed into elsewhere means nothing here
            self.apply_axes(replace(self.plots.axes, x_mode=self._last_auto_mode))
        self.acq_tab.show_stored(rec)
        angles = head_angles(rec.events)
        if angles is not None:
            self.head_panel.show_angles(*angles)
        self._show_recording_status(rec)
        self._update_actions()

    def _show_recording_status(self, rec: RecordingView) -> None:
        snap = rec.snapshot()
        self.status.show(
            Status(
                State.IDLE,
                rec.info.device.description,
                rec.sample_rate_hz,
                rec.channels,
                snap.n_samples,
                snap.samples_lost,
                snap.n_samples / rec.sample_rate_hz,
                link=snap.counters if "frames_accepted" in snap.counters else {},
            ),
            list(snap.clipped),
            rec.info.device.description,
        )

    def _fill_recent(self) -> None:
        self.recent_menu.clear()
        for path in self.sessions.recent():
            action = self.recent_menu.addAction(path)
            action.triggered.connect(lambda _=False, p=path: self.sessions.open(Path(p)))
        if not self.recent_menu.actions():
            self.recent_menu.addAction(self.tr("(none yet)")).setEnabled(False)

    def dragEnterEvent(self, event) -> None:
        if self._dropped_files(event):
            event.acceptProposedAction()

    def dropEvent(self, event) -> None:
        for path in self._dropped_files(event):
            if path.suffix.lower() == ".gyro":
                self.sessions.open(path)
            else:
                self.sessions.import_file(path, self.settings.sample_rate_hz)
        event.acceptProposedAction()

    def _dropped_files(self, event) -> list[Path]:
        if self.running or not event.mimeData().hasUrls():
            return []
        paths = [Path(u.toLocalFile()) for u in event.mimeData().urls() if u.isLocalFile()]
        return [p for p in paths if p.suffix.lower() in (*IMPORT_SUFFIXES, ".gyro")]


def _tip_with_shortcut(action: QAction) -> None:
    keys = action.shortcut().toString(QKeySequence.SequenceFormat.NativeText)
    action.setToolTip(f"{action.text()} ({keys})")


def _angles(value) -> tuple[float, float]:
    try:
        h, d = (float(v) for v in value)
    except (TypeError, ValueError):
        return 0.0, 0.0
    return (h if 0.0 <= h <= 90.0 else 0.0), d % 360.0
