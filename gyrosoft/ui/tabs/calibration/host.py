"""What the calibration tab uses of the window: its public methods, nothing else."""

from __future__ import annotations

from typing import Protocol

from gyrosoft.channels import ChannelSpec
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.ui.head_panel import HeadPanel
from gyrosoft.ui.recording_browser import RecordingBrowser


class Host(Protocol):
    settings: AcquisitionSettings
    head_panel: HeadPanel
    device_spec: str
    browser: RecordingBrowser

    @property
    def running(self) -> bool: ...

    def start(self) -> None: ...

    def stop(self) -> None: ...

    def apply_settings(self, settings: AcquisitionSettings) -> None: ...

    def apply_channels(self, specs: tuple[ChannelSpec, ...]) -> None: ...
