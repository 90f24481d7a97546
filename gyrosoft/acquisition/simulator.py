"""The lab bench in software: the default device, so that Gyrosoft works on any machine.

Pacing: in ``realtime`` pace samples are released on the monotonic clock's schedule (see
:mod:`gyrosoft.acquisition.pacing`); in ``fast`` pace blocks come as quickly as they can be
computed (tests, benchmarks).
"""

from __future__ import annotations

import math
import secrets
import threading
import time
from collections.abc import Callable

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.device import Block, DeviceError, DeviceInfo, Event, StreamFormat
from gyrosoft.acquisition.pacing import Pacer
from gyrosoft.acquisition.sim_model import BenchModel, SimParams
from gyrosoft.bench import specific_force
from gyrosoft.settings import AcquisitionSettings

FAST_BLOCK_SAMPLES = 8192


class SimulatorDevice:
    """A seeded, reproducible AT-1104 bench behind the :class:`Device` interface."""

    def __init__(
        self,
        params: SimParams | None = None,
        clock: Callable[[], float] = time.monotonic,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        self.params = params or SimParams()
        self._clock, self._sleep = clock, sleep  # replaceable, to test pacing without waiting
        problems = self.params.validate()
        if problems:
            raise DeviceError("Simulator: " + "; ".join(problems))
        # The seed actually used is recorded with every run, so that any run can be redone.
        self.entropy = self.params.seed if self.params.seed is not None else secrets.randbits(31)
        self._lock = threading.Lock()
        self._head = (self.params.h_deg, self.params.delta_deg % 360.0)
        self._model: BenchModel | None = None
        self._format: StreamFormat | None = None
        self._next = 0
        self._pacer: Pacer | None = None
        self._last_head: tuple[float, float] | None = None

    # --- controls usable from any thread -------------------------------------------------
    def set_head(self, h_deg: float, delta_deg: float) -> None:
        """Set the dividing head; the change takes effect at the start of the next block."""
        if not 0.0 <= h_deg <= 90.0 or not math.isfinite(delta_deg):
            raise ValueError(f"head angles out of range: h={h_deg}° (0…90), δ={delta_deg}°")
        with self._lock:
            self._head = (float(h_deg), float(delta_deg) % 360.0)

    def head(self) -> tuple[float, float]:
        with self._lock:
            return self._head

    # --- the Device interface ----------------------------------------------------------
    def open(self) -> DeviceInfo:
        p = self.params
        return DeviceInfo(
            kind="simulator",
            description=f"Simulator (seed {self.entropy})",
            identification={
                "vendor": "Gyrosoft",
                "model": "AT-1104 bench simulator",
                "seed": self.entropy,
                "pace": p.pace,
                "parameters": {k: v for k, v in vars(p).items() if k not in ("seed", "pace")},
            },
        )

    def configure(self, settings: AcquisitionSettings) -> StreamFormat:
        conversion = Conversion(self.params.bits, settings.vmin, settings.vmax, settings.gain)
        self._format = StreamFormat(settings.channels, settings.sample_rate_hz, conversion)
        return self._format

    def start(self) -> None:
        if self._format is None:
            raise DeviceError("Simulator: configure() must come before start()")
        self._model = BenchModel(
            self.params, self._format.channels, self._format.sample_rate_hz, self.entropy
        )
        self._next = 0
        self._last_head = None
        rate = self._format.sample_rate_hz
        self._pacer = None if self.params.pace == "fast" else Pacer(rate, self._clock, self._sleep)

    def read_block(self, timeout_s: float) -> Block | None:
        if self._model is None or self._format is None:
            raise DeviceError("Simulator: read_block() before start()")
        if self._pacer is None:
            n = FAST_BLOCK_SAMPLES
        else:
            n = self._pacer.due(self._next, timeout_s)
            if n == 0:
                return None
        return self._block(n)

    def stop(self) -> None:
        self._model = None

    def close(self) -> None:
        self._model = None

    # --- internals -----------------------------------------------------------------------
    def _block(self, n: int) -> Block:
        assert self._model is not None and self._format is not None
        head = self.head()
        events: tuple[Event, ...] = ()
        if head != self._last_head:
            events = (Event(self._next, "head", {"h_deg": head[0], "delta_deg": head[1]}),)
            self._last_head = head
        volts = self._model.volts(self._next, n, specific_force(*head))
        block = Block(self._next, self._format.conversion.to_codes(volts), events=events)
        self._next += n
        return block
