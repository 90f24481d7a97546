"""Which session file the window works in: the scratch session, New, Open, Save As, recent files,
and importing tables into it (from the menu or dropped on the window).

Nothing depends on remembering to save: a new window works in the scratch session in the user's
data folder, and every recording goes to disk as it is made. Save As copies the session to a
place the user chooses and carries on there.
"""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

from PySide6.QtCore import QObject, Signal
from PySide6.QtWidgets import QFileDialog, QInputDialog, QMessageBox, QWidget

from gyrosoft.settings import data_dir
from gyrosoft.storage.importing import import_table
from gyrosoft.storage.reading import FileFormatError
from gyrosoft.storage.session import Session, SessionError
from gyrosoft.storage.table_recording import table_info
from gyrosoft.ui.jobs import plain_message
from gyrosoft.ui.language import fill

SCRATCH_NAME = "Scratch session.gyro"
RECENT_KEPT = 8
IMPORT_SUFFIXES = (".txt", ".tsv", ".csv", ".xlsx", ".xls")


class SessionManager(QObject):
    session_closing = Signal()  # the Session in use is about to close: stop reading it
    session_changed = Signal(object)  # the Session now in use
    imported = Signal(int)  # the id of a recording just imported

    def __init__(self, window: QWidget, prefs: dict, save_prefs) -> None:
        super().__init__(window)
        self.window = window
        self.prefs = prefs
        self._save_prefs = save_prefs
        self.session: Session | None = None

    # --- which file ------------------------------------------------------------------------------
    @staticmethod
    def scratch_path() -> Path:
        return data_dir() / SCRATCH_NAME

    @property
    def is_scratch(self) -> bool:
        return self.session is not None and self.session.path == self.scratch_path()

    def open_initial(self) -> str | None:
        """The last session used, or the scratch one; a warning if the last could not be opened."""
        last = self.prefs.get("session")
        if isinstance(last, str) and Path(last).is_file():
            try:
                self._use(Session.open(last))
                return None
            except SessionError as exc:
                warning = fill(
                    self.tr("Could not reopen the last session ({0}); working in the scratch session."), exc
                )
                self._use(Session.create(self.scratch_path()))
                return warning
        self._use(Session.create(self.scratch_path()))
        return None

    def _use(self, session: Session) -> None:
        if self.session is not None and self.session is not session:
            self.session_closing.emit()
            self.session.close()
        self.session = session
        path = str(session.path)
        recent = [p for p in self.prefs.get("recent_sessions", []) if p != path and Path(p).is_file()]
        self.prefs["recent_sessions"] = [path, *recent][:RECENT_KEPT]
        self.prefs["session"] = path
        self._save_prefs()
        if session.recovered:
            QMessageBox.information(
                self.window,
                self.tr("Recordings recovered"),
                fill(
                    self.tr(
                        "{0} recording(s) in {1} were left unfinished when Gyrosoft ended unexpectedly. "
                        "Everything written up to the last second before that is kept; they are marked "
                        "“recovered after a crash”."
                    ),
                    len(session.recovered),
                    session.path.name,
                ),
            )
        self.session_changed.emit(session)

    def recent(self) -> list[str]:
        return [p for p in self.prefs.get("recent_sessions", []) if Path(p).is_file()]

    def new(self) -> None:
        path = data_dir() / f"Session {datetime.now():%Y-%m-%d %H.%M.%S}.gyro"
        self._use(Session.create(path))

    def open_dialog(self) -> None:
        name, _ = QFileDialog.getOpenFileName(
            self.window, self.tr("Open session"), str(self._folder()), self.tr("Gyrosoft sessions (*.gyro)")
        )
        if name:
            self.open(Path(name))

    def open(self, path: Path) -> bool:
        try:
            session = Session.open(path)
        except SessionError as exc:
            QMessageBox.warning(self.window, self.tr("Cannot open the session"), plain_message(exc))
            return False
        self._use(session)
        return True

    def save_as_dialog(self) -> None:
        assert self.session is not None
        name, _ = QFileDialog.getSaveFileName(
            self.window,
            self.tr("Save session as"),
            str(self._folder() / self.session.path.name),
            self.tr("Gyrosoft sessions (*.gyro)"),
        )
        if name:
            self.save_as(Path(name))

    def save_as(self, target: Path) -> bool:
        assert self.session is not None
        if target.suffix.lower() != ".gyro":
            target = target.with_name(target.name + ".gyro")
        try:
            self.session.save_as(target)
            copy = Session.open(target)
        except (SessionError, OSError) as exc:
            QMessageBox.warning(self.window, self.tr("Cannot save the session"), plain_message(exc))
            return False
        self.prefs["session_folder"] = str(target.parent)
        self._use(copy)
        return True

    def _folder(self) -> Path:
        """Where Open and Save As start: the last folder used, else the sessions' own folder."""
        default = data_dir() if data_dir().is_dir() else Path.home()
        folder = Path(self.prefs.get("session_folder", str(default)))
        return folder if folder.is_dir() else default

    # --- importing -----------------------------------------------------------------------------
    def import_dialog(self, default_rate: float) -> None:
        name, _ = QFileDialog.getOpenFileName(
            self.window,
            self.tr("Import a table"),
            str(self._folder()),
            self.tr("Tables (*.txt *.tsv *.csv *.xlsx *.xls);;All files (*)"),
        )
        if name:
            self.import_file(Path(name), default_rate)

    def import_file(self, path: Path, default_rate: float, rate: float | None = None) -> int | None:
        """Import *path* as a new recording; asks for the sample rate if the file does not say."""
        assert self.session is not None
        try:
            table = import_table(path, rate)
        except FileFormatError as exc:
            if rate is None and "sample rate" in str(exc):
                asked, ok = QInputDialog.getDouble(
                    self.window,
                    self.tr("Sample rate"),
                    fill(
                        self.tr("{0} does not say how fast it was sampled.\nSamples per second per channel:"),
                        path.name,
                    ),
                    default_rate,
                    1e-6,
                    1e7,
                    6,
                )
                return self.import_file(path, default_rate, asked) if ok else None
            QMessageBox.warning(self.window, self.tr("Cannot import"), plain_message(exc))
            return None
        info = table_info(
            path, table.format, table.sample_rate_hz, table.values.shape[1], table.conversion, table.metadata
        )
        rid = self.session.add_table(
            table.name, info, table.index, table.values, table.metadata, source=str(path)
        )
        self.imported.emit(rid)
        return rid

    def close(self) -> None:
        if self.session is not None:
            self.session_closing.emit()
            self.session.close()
            self.session = None
