"""The calibration tab: the calibration on the dividing head, and the frequency check, on one
workspace. It listens to the session and the recordings, and records only through the window's
public methods."""

from __future__ import annotations

from PySide6.QtWidgets import QFrame, QScrollArea, QTabWidget, QVBoxLayout, QWidget

from gyrosoft.acquisition.engine import State
from gyrosoft.i18n import Message
from gyrosoft.ui.acquisition import Acquisition
from gyrosoft.ui.jobs import JobRunner
from gyrosoft.ui.tabs.calibration.bandwidth_page import BandwidthPage
from gyrosoft.ui.tabs.calibration.host import Host
from gyrosoft.ui.tabs.calibration.positions_page import PositionsPage
from gyrosoft.ui.workspace import Workspace


class CalibrationTab(QWidget):
    def __init__(self, workspace: Workspace, jobs: JobRunner, acquisition: Acquisition, host: Host) -> None:
        super().__init__()
        self.setObjectName("calibration_tab")
        self.workspace = workspace
        self.positions = PositionsPage(workspace, jobs, acquisition, host)
        self.bandwidth = BandwidthPage(workspace, jobs, acquisition, host)
        self.pages = QTabWidget(objectName="calibration_pages")
        self.pages.addTab(_scrolled(self.positions), self.tr("Positions and results"))
        self.pages.addTab(_scrolled(self.bandwidth), self.tr("Frequency check"))
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.pages)
        # One plan at a time: while a page records, the other cannot start.
        for page, other in ((self.positions, self.bandwidth), (self.bandwidth, self.positions)):
            page.sequencer.waiting.connect(lambda *_, o=other: o.block(True))
            page.sequencer.ended.connect(lambda *_, o=other: o.block(False))
        workspace.session_changed.connect(self._on_session)
        workspace.recordings_edited.connect(self._on_recordings)
        acquisition.state_changed.connect(self._on_state)
        if workspace.session is not None:
            self._on_session(workspace.session)

    def _on_session(self, session) -> None:
        self.positions.session_changed(session)
        self.bandwidth.session_changed(session)

    def retranslate(self) -> None:
        self.positions.retranslate()
        self.bandwidth.retranslate()

    def _on_recordings(self) -> None:
        self.positions.recordings_changed()
        self.bandwidth.recordings_changed()

    def _on_state(self, state: State, message: Message) -> None:
        if state in (State.FINISHED, State.FAILED):
            self._on_recordings()  # a new recording of the session


def _scrolled(page: QWidget) -> QScrollArea:
    """*page* whole where the screen has room, and scrolled (never squeezed past its minimum, so
    that nothing overlaps) where it has not: the lab's smallest screens are 1024×600."""
    area = QScrollArea()
    area.setFrameShape(QFrame.Shape.NoFrame)
    area.setWidgetResizable(True)
    area.setWidget(page)
    return area
