"""Playing a recorded file back as a device, at its recorded rate (demos, tests, teaching).

The file's codes, gaps and channel count come back as they were recorded; the settings' Step,
Points and Channels do not apply (the file says what it holds). When the file ends, the run ends.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from gyrosoft.acquisition.device import Block, DeviceError, DeviceInfo, EndOfStream, StreamFormat
from gyrosoft.acquisition.pacing import Pacer
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.storage.reading import FileFormatError, LoadedRecording, read_recording


class ReplayDevice:
    def __init__(
        self,
        path: Path,
        clock: Callable[[], float] = time.monotonic,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        self.path = Path(path)
        self._clock, self._sleep = clock, sleep
        self._file: LoadedRecording | None = None
        self._pacer: Pacer | None = None
        self._row = 0

    def open(self) -> DeviceInfo:
        try:
            self._file = read_recording(self.path)
        except (FileFormatError, OSError) as exc:
            raise DeviceError(
                QT_TRANSLATE_NOOP("Device", "Cannot replay {file}: {reason}"),
                file=self.path,
                reason=getattr(exc, "message", exc),
            ) from exc
        meta = self._file.metadata
        return DeviceInfo(
            kind="replay",
            description=f"Replay of {self.path.name}",
            identification={"file": str(self.path), "recorded_device": meta.get("device", "")},
        )

    def configure(self, settings: AcquisitionSettings) -> StreamFormat:
        assert self._file is not None
        return StreamFormat(self._file.channels, self._file.sample_rate_hz, self._file.conversion)

    def start(self) -> None:
        assert self._file is not None
        self._row = 0
        self._pacer = Pacer(self._file.sample_rate_hz, self._clock, self._sleep)

    def read_block(self, timeout_s: float) -> Block | None:
        f = self._file
        assert f is not None and self._pacer is not None
        if self._row >= f.index.size:
            raise EndOfStream()
        origin = int(f.index[0])
        released = int(f.index[self._row]) - origin  # samples of time already played
        n = self._pacer.due(released, timeout_s)
        if n == 0:
            return None
        # Up to n samples of time, but not across a gap: a gap starts the next block.
        end = int(np.searchsorted(f.index, origin + released + n, side="left"))
        run = self._row + 1
        while run < end and f.index[run] == f.index[run - 1] + 1:
            run += 1
        block = Block(int(f.index[self._row]) - origin, f.codes[self._row : run])
        self._row = run
        return block

    def stop(self) -> None:
        self._pacer = None

    def close(self) -> None:
        self._file = None
