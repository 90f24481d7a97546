"""From raw ADC codes to volts: the one place that knows the conversion.

Convention (kept by the simulator, the exports and every later analysis): a ``bits``-bit ADC
spans the input range [vmin, vmax) in 2**bits steps of q_in = (vmax − vmin)/2**bits; code c
stands for the input voltage vmin + c·q_in (an ideal ADC whose code transitions lie half an LSB
either side of that value, so a quantised reading is unbiased). The amplifier gain sits before
the ADC and is divided out: U = (vmin + c·q_in)/gain. Codes 0 and 2**bits − 1 may be clipped
readings, not measurements.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Conversion:
    """How one channel's codes map to sensor volts."""

    bits: int
    vmin: float
    vmax: float
    gain: float

    def __post_init__(self) -> None:
        if not 1 <= self.bits <= 16:
            raise ValueError(f"ADC resolution must be 1…16 bits, got {self.bits}")
        if not self.vmax > self.vmin:
            raise ValueError(f"ADC range upper end {self.vmax} must be above lower end {self.vmin}")
        if not self.gain > 0:
            raise ValueError(f"gain must be positive, got {self.gain}")

    @property
    def levels(self) -> int:
        return 1 << self.bits

    @property
    def max_code(self) -> int:
        return self.levels - 1

    @property
    def lsb_volts(self) -> float:
        """One code step in sensor volts (after dividing out the gain)."""
        return (self.vmax - self.vmin) / self.levels / self.gain

    def to_volts(self, codes: np.ndarray) -> np.ndarray:
        """Sensor volts (float64) for an array of codes of any shape."""
        return (
            self.vmin + np.asarray(codes, dtype=np.float64) * ((self.vmax - self.vmin) / self.levels)
        ) / self.gain

    def to_codes(self, volts: np.ndarray) -> np.ndarray:
        """Quantise sensor volts the way the ADC does: nearest code, clipped to the range."""
        q_in = (self.vmax - self.vmin) / self.levels
        codes = np.rint((np.asarray(volts, dtype=np.float64) * self.gain - self.vmin) / q_in)
        return np.clip(codes, 0, self.max_code).astype(np.uint16)


@dataclass(frozen=True)
class VoltsAsRecorded:
    """Samples kept as volts, for tables imported from other programs that give no ADC codes.

    The values are stored exactly as read (float64): there is no code grid to snap them to and
    no clipping to detect.
    """

    bits = None
    max_code = None
    lsb_volts = None

    def to_volts(self, values: np.ndarray) -> np.ndarray:
        return np.asarray(values, dtype=np.float64)


Scale = Conversion | VoltsAsRecorded
