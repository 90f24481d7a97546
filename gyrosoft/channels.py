"""What each channel carries: its name, the unit it is shown in, and how volts become that unit.

The ADC's codes are the truth and volts follow from them exactly (:mod:`gyrosoft.acquisition.adc`);
a channel's *unit* is one more, linear step on top: ``value = scale · volts + offset``. The lab
bench's defaults know what is wired where — channel 0 is the AT-1104's current output over a load
resistor, channel 1 its temperature sensor — so that "Temperature, °C" is one click away, and a
calibration can later replace the nominal scale by a measured one. The table is kept per device
kind (simulator, serial board, replay), because a different device means different wiring.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace
from typing import Any

import numpy as np

from gyrosoft.i18n import QT_TRANSLATE_NOOP

CONTEXT = "Channels"

PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2")

#: AT-1104 datasheet: a current output of 1 mA/g (± 15 %), made a voltage by the load resistor.
NOMINAL_SCALE_A_PER_G = 1e-3
DEFAULT_LOAD_OHM = 1000.0
#: AT-1104 temperature output: −2.7 V at normal conditions (20 °C), 8 mV/°C.
TEMP_V_AT_20C = -2.7
TEMP_V_PER_C = 8e-3

MAX_NAME = 40
MAX_UNIT = 12


@dataclass(frozen=True)
class ChannelSpec:
    """One channel as the operator sees it. ``scale`` is units per volt, ``offset`` the value at 0 V."""

    name: str
    unit: str = "V"
    scale: float = 1.0
    offset: float = 0.0
    colour: str = PALETTE[0]
    shown: bool = True
    y_auto: bool = True
    y_min: float = -1.0
    y_max: float = 1.0
    #: Where scale and offset come from ("", "nominal …", "calibration …"), for the exports' metadata.
    source: str = ""

    def value(self, volts: np.ndarray | float) -> np.ndarray | float:
        if self.scale == 1.0 and self.offset == 0.0:
            return volts
        return volts * self.scale + self.offset

    def volts(self, value: float) -> float:
        """The inverse of :meth:`value` (for typed ranges and cursors)."""
        return (value - self.offset) / self.scale

    def step(self, lsb_volts: float | None) -> float | None:
        """The size of one ADC code in this channel's unit (None for values held as volts)."""
        return None if lsb_volts is None else abs(self.scale) * lsb_volts

    @property
    def is_volts(self) -> bool:
        return self.unit == "V" and self.scale == 1.0 and self.offset == 0.0

    def label(self) -> str:
        return f"{self.name}, {self.unit}" if self.unit else self.name

    def validate(self) -> list[str]:
        """Problems, each a sentence naming the field (marked for translation)."""
        problems = []
        if not self.name.strip() or len(self.name) > MAX_NAME:
            problems.append(
                QT_TRANSLATE_NOOP("Channels", "The name must be 1 to {0} characters.").format(MAX_NAME)
            )
        if len(self.unit) > MAX_UNIT:
            problems.append(
                QT_TRANSLATE_NOOP("Channels", "The unit must be at most {0} characters.").format(MAX_UNIT)
            )
        if not (math.isfinite(self.scale) and self.scale != 0.0 and 1e-12 <= abs(self.scale) <= 1e12):
            problems.append(
                QT_TRANSLATE_NOOP("Channels", "The scale must be a number from 1e-12 to 1e12, not 0.")
            )
        if not (math.isfinite(self.offset) and abs(self.offset) <= 1e12):
            problems.append(QT_TRANSLATE_NOOP("Channels", "The offset must be a number within ±1e12."))
        if not self.y_auto and not (
            math.isfinite(self.y_min) and math.isfinite(self.y_max) and self.y_max > self.y_min
        ):
            problems.append(QT_TRANSLATE_NOOP("Channels", "The range's top must be above its bottom."))
        return problems

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: Any, fallback: ChannelSpec) -> ChannelSpec:
        """A stored channel; a missing or ill-typed field keeps *fallback*'s value, and a channel
        that does not validate is *fallback* itself (a settings file is never trusted)."""
        if not isinstance(data, dict):
            return fallback
        values = {}
        for f in fields(cls):
            value, default = data.get(f.name), getattr(fallback, f.name)
            if isinstance(default, bool):
                ok = isinstance(value, bool)
            elif isinstance(default, float):
                ok = isinstance(value, (int, float)) and not isinstance(value, bool)
                value = float(value) if ok else value
            else:
                ok = isinstance(value, str)
            if ok:
                values[f.name] = value
        spec = replace(fallback, **values)
        return spec if not spec.validate() else fallback


def in_g(spec: ChannelSpec, load_ohm: float = DEFAULT_LOAD_OHM) -> ChannelSpec:
    """The AT-1104's output in g from the datasheet's nominal 1 mA/g over *load_ohm*."""
    return replace(
        spec,
        unit="g",
        scale=1.0 / (NOMINAL_SCALE_A_PER_G * load_ohm),
        offset=0.0,
        source=f"nominal 1 mA/g over {load_ohm:g} Ω",
    )


def in_celsius(spec: ChannelSpec) -> ChannelSpec:
    """The temperature output in °C from the datasheet's −2.7 V at 20 °C and 8 mV/°C."""
    return replace(
        spec,
        unit="°C",
        scale=1.0 / TEMP_V_PER_C,
        offset=20.0 - TEMP_V_AT_20C / TEMP_V_PER_C,
        source="nominal −2.7 V at 20 °C, 8 mV/°C",
    )


def in_volts(spec: ChannelSpec) -> ChannelSpec:
    return replace(spec, unit="V", scale=1.0, offset=0.0, source="")


def default_channels(device_kind: str, count: int) -> tuple[ChannelSpec, ...]:
    """What the lab bench wires to each channel: the AT-1104 on 0, its temperature output on 1
    (for the simulator and a serial board alike); further channels are plain inputs in volts."""
    specs = []
    for c in range(count):
        colour = PALETTE[c % len(PALETTE)]
        if device_kind in ("sim", "serial") and c == 0:
            specs.append(ChannelSpec("AT-1104", colour=colour))
        elif device_kind in ("sim", "serial") and c == 1:
            specs.append(ChannelSpec("Temperature", colour=colour))
        elif device_kind == "sim":
            specs.append(ChannelSpec(f"AT-1104 #{c}", colour=colour))
        else:
            specs.append(ChannelSpec(f"Channel {c}", colour=colour))
    return tuple(specs)


def channels_from_dict(data: Any, device_kind: str, count: int) -> tuple[ChannelSpec, ...]:
    """The stored table for a device kind, padded with (or cut to) *count* channels."""
    defaults = default_channels(device_kind, count)
    stored = data if isinstance(data, list) else []
    return tuple(
        ChannelSpec.from_dict(stored[c], defaults[c]) if c < len(stored) else defaults[c]
        for c in range(count)
    )


def device_kind(spec: str) -> str:
    """``sim``, ``serial`` or ``replay`` from a device spec string (the part before the colon)."""
    return spec.split(":", 1)[0].strip().lower() or "sim"
