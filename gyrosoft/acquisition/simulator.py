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
from gyrosoft.i18n import QT_TRANSLATE_NOOP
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
            raise DeviceError(
                QT_TRANSLATE_NOOP("Device", "Simulator: {problems}"),
                problems="; ".join(p.english for p in problems),
            )
        # The seed actually used is recorded with every run, so that any run can be redone.
        self.entropy = self.params.seed if self.params.seed is not None else secrets.randbits(31)
        self._lock = threading.Lock()
        self._head = (self.params.h_deg, self.params.delta_deg % 360.0)
        self._generator = (float(self.params.test_hz), float(self.params.test_amp_g))
        self._last_generator: tuple[float, float] | None = None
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

    def set_test_signal(self, freq_hz: float, amp_g: float) -> None:
        """Set the generator's sine (frequency, equivalent input in g; 0 turns it off); the change
        takes effect at the start of the next block and is recorded as a ``generator`` event."""
        if not (math.isfinite(freq_hz) and freq_hz >= 0 and math.isfinite(amp_g) and amp_g >= 0):
            raise ValueError(f"test signal out of range: {freq_hz} Hz, {amp_g} g (both 0 or more)")
        with self._lock:
            self._generator = (float(freq_hz), float(amp_g))

    def test_signal(self) -> tuple[float, float]:
        with self._lock:
            return self._generator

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
            raise DeviceError(QT_TRANSLATE_NOOP("Device", "Simulator: configure() must come before start()"))
        self._model = BenchModel(
            self.params, self._format.channels, self._format.sample_rate_hz, self.entropy
        )
        self._next = 0
        self._last_head = None
        self._last_generator = float(self.params.test_hz), float(self.params.test_amp_g)
        rate = self._format.sample_rate_hz
        self._pacer = None if self.params.pace == "fast" else Pacer(rate, self._clock, self._sleep)

    def read_block(self, timeout_s: float) -> Block | None:
        if self._model is None or self._format is None:
            raise DeviceError(QT_TRANSLATE_NOOP("Device", "Simulator: read_block() before start()"))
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
        events: list[Event] = []
        if head != self._last_head:
            events.append(Event(self._next, "head", {"h_deg": head[0], "delta_deg": head[1]}))
            self._last_head = head
        generator = self.test_signal()
        if generator != self._last_generator or (self._next == 0 and all(generator)):
            events.append(Event(self._next, "generator", {"f_hz": generator[0], "amp_g": generator[1]}))
            if generator != self._last_generator:
                self._model.set_test_signal(self._next, *generator)
            self._last_generator = generator
        volts = self._model.volts(self._next, n, specific_force(*head))
        block = Block(self._next, self._format.conversion.to_codes(volts), events=tuple(events))
        self._next += n
        return block
