"""Scripted devices for engine tests: each delivers a fixed list of blocks, then waits."""

from __future__ import annotations

import time

import numpy as np

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.device import Block, DeviceError, DeviceInfo, StreamFormat
from gyrosoft.settings import AcquisitionSettings


def ramp(first: int, n: int, channels: int = 2) -> np.ndarray:
    """Codes that encode their own sample index (mod 4096), so misplacement is visible."""
    index = (first + np.arange(n)) % 4096
    return np.repeat(index[:, None], channels, axis=1).astype(np.uint16)


class ScriptedDevice:
    def __init__(self, blocks: list[Block | Exception], channels: int = 2) -> None:
        self.blocks = list(blocks)
        self.channels = channels
        self.calls: list[str] = []

    def open(self) -> DeviceInfo:
        self.calls.append("open")
        return DeviceInfo("scripted", "Scripted test device", {"model": "test"})

    def configure(self, settings: AcquisitionSettings) -> StreamFormat:
        self.calls.append("configure")
        return StreamFormat(self.channels, settings.sample_rate_hz, Conversion(12, -5, 5, 1))

    def start(self) -> None:
        self.calls.append("start")

    def read_block(self, timeout_s: float) -> Block | None:
        if not self.blocks:
            time.sleep(min(timeout_s, 0.01))
            return None
        item = self.blocks.pop(0)
        if isinstance(item, Exception):
            raise item
        return item

    def stop(self) -> None:
        self.calls.append("stop")

    def close(self) -> None:
        self.calls.append("close")


class FailingOpenDevice(ScriptedDevice):
    def open(self) -> DeviceInfo:
        raise DeviceError("port /dev/ttyUSB9 does not exist")
