"""A board that streams but no longer reads commands is told apart from a port where nothing answers."""

from __future__ import annotations

import numpy as np
import pytest

from gyrosoft.acquisition.device import DeviceError
from gyrosoft.acquisition.protocol import encode_frame
from gyrosoft.acquisition.serial_device import SerialDevice, SerialOptions
from gyrosoft.settings import AcquisitionSettings


class ScriptedPort:
    """A port whose board answers *IDN? and CONF, then on START either streams without ever
    answering (``deaf``) or falls silent. Each read moves the shared clock by the timeout."""

    def __init__(self, clock: list[float], deaf: bool) -> None:
        self.clock = clock
        self.deaf = deaf
        self.dtr = self.rts = True
        self.timeout = 0.05
        self.out = b""
        self.streaming = False
        self.seq = 0

    def open(self) -> None:
        pass

    def close(self) -> None:
        pass

    @property
    def in_waiting(self) -> int:
        return len(self.out)

    def reset_input_buffer(self) -> None:
        self.out = b""

    def write(self, data: bytes) -> int:
        command = data.decode().strip()
        if command == "*IDN?":
            self.out += b"OK Gyrosoft,Pico-ADC,0,1.0.0\n"
        elif command.startswith("CONF"):
            self.out += b"OK\n"
        elif command == "START":
            self.streaming = self.deaf
        return len(data)

    def read(self, n: int) -> bytes:
        self.clock[0] += self.timeout
        if self.streaming:
            self.out += encode_frame(self.seq, np.full((10, 2), 2048, np.uint16), bits=12)
            self.seq += 10
        data, self.out = self.out[:n], self.out[n:]
        return data


def open_board(deaf: bool) -> SerialDevice:
    clock = [0.0]
    device = SerialDevice(
        SerialOptions(url="scripted://board"),
        open_port=lambda url, **kw: ScriptedPort(clock, deaf),
        clock=lambda: clock[0],
    )
    device.open()
    device.configure(AcquisitionSettings())
    return device


def test_a_board_streaming_without_answering_start_is_called_busy():
    device = open_board(deaf=True)
    with pytest.raises(DeviceError) as caught:
        device.start()
    message = str(caught.value)
    assert "kept sending" in message and "did not answer START within 2 s" in message
    assert "too busy streaming" in message and "longer sample period" in message


def test_a_board_that_sends_nothing_after_start_is_called_silent():
    device = open_board(deaf=False)
    with pytest.raises(DeviceError) as caught:
        device.start()
    message = str(caught.value)
    assert "did not answer START within 2 s and sent nothing" in message
    assert "kept sending" not in message
