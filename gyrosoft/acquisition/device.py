"""The small interface every acquisition device implements, and what crosses it.

Devices are plain classes: no threads, no Qt. The engine's worker thread calls them in the order
open → configure → start → read_block … → stop → close. A device may be read from one thread only,
but its optional controls (such as :class:`SupportsHead`) may be called from any thread.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.i18n import Message, MessageError
from gyrosoft.settings import AcquisitionSettings


class DeviceError(MessageError):
    """A device problem the user must see (port gone, device refused the settings…)."""

    CONTEXT = "Device"


class EndOfStream(Exception):
    """The device has no more samples (a replayed file has ended): the run ends normally."""


@dataclass(frozen=True)
class Event:
    """Something that happened at a sample: the dividing head was set, a segment began…"""

    index: int
    kind: str
    data: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Block:
    """Consecutive samples of all channels, as raw codes.

    ``first_index`` counts samples since the device's start (or its last restart, when
    ``new_segment`` is set). A block that starts after the previous one ended means the device
    lost the samples in between; the engine records that gap and never closes it up.
    """

    first_index: int
    codes: np.ndarray  # shape (n, channels), dtype uint16
    new_segment: bool = False
    events: tuple[Event, ...] = ()

    @property
    def n(self) -> int:
        return int(self.codes.shape[0])


@dataclass(frozen=True)
class StreamFormat:
    """What the configured device will deliver."""

    channels: int
    sample_rate_hz: float
    conversion: Conversion


@dataclass(frozen=True)
class DeviceInfo:
    """Who the device is, for the status bar and every recording's metadata."""

    kind: str
    description: str
    identification: dict[str, Any] = field(default_factory=dict)


class Device(Protocol):
    def open(self) -> DeviceInfo: ...

    def configure(self, settings: AcquisitionSettings) -> StreamFormat: ...

    def start(self) -> None: ...

    def read_block(self, timeout_s: float) -> Block | None:
        """The next block, or None if none arrived within *timeout_s* seconds.

        Raises DeviceError when the device fails, EndOfStream when it has no more samples.
        """
        ...

    def stop(self) -> None: ...

    def close(self) -> None: ...


@runtime_checkable
class SupportsLink(Protocol):
    """A device with a link to watch: its counters (the protocol's) and what it is doing (in
    English, and as a message the window translates)."""

    note: str
    note_message: Message | None

    def link_counters(self) -> dict[str, int]: ...


@runtime_checkable
class SupportsHead(Protocol):
    """A device whose dividing-head angles can be set (the simulator today)."""

    def set_head(self, h_deg: float, delta_deg: float) -> None: ...

    def head(self) -> tuple[float, float]: ...


@runtime_checkable
class SupportsTestSignal(Protocol):
    """A device with a generator feeding a test sine into the sensor (the simulator today)."""

    def set_test_signal(self, freq_hz: float, amp_g: float) -> None: ...

    def test_signal(self) -> tuple[float, float]: ...
