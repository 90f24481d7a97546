"""Apply: a calibration result as a channel's scale and offset, so volts can be shown as g or m/s².

The linear part of each method's model is inverted: a = (U − offset_v) / scale_v_per_g, in g
(the local g of the calibration; times ``local_g_mps2`` for m/s²). The window's channel table
applies it and records :meth:`ChannelScale.to_json` in the recording's metadata.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from gyrosoft.analysis.calibration.common import CalibrationError, note
from gyrosoft.analysis.calibration.factory import FactoryResult
from gyrosoft.analysis.calibration.fourier import FourierResult
from gyrosoft.analysis.calibration.least_squares import LeastSquaresResult
from gyrosoft.analysis.calibration.static_fit import StaticResult
from gyrosoft.i18n import QT_TRANSLATE_NOOP

CalibrationResult = FactoryResult | StaticResult | LeastSquaresResult | FourierResult


@dataclass(frozen=True)
class ChannelScale:
    scale_v_per_g: float
    offset_v: float
    local_g_mps2: float
    method: str  # "factory", "static", "least_squares" or "fourier"

    def to_g(self, volts: np.ndarray) -> np.ndarray:
        return (np.asarray(volts, float) - self.offset_v) / self.scale_v_per_g

    def to_mps2(self, volts: np.ndarray) -> np.ndarray:
        return self.to_g(volts) * self.local_g_mps2

    def to_json(self) -> dict[str, Any]:
        return {
            "scale_V_per_g": self.scale_v_per_g,
            "offset_V": self.offset_v,
            "g_mps2": self.local_g_mps2,
            "method": self.method,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> ChannelScale:
        return cls(
            float(data["scale_V_per_g"]), float(data["offset_V"]), float(data["g_mps2"]), str(data["method"])
        )


def channel_scale(result: CalibrationResult) -> ChannelScale:
    """The scale and offset a result gives; raises CalibrationError where it leaves one undetermined."""
    if isinstance(result, FactoryResult):
        scale, offset, method = result.ku_v_per_g.value, result.u0_v.value, "factory"
    elif isinstance(result, StaticResult):
        scale, offset, method = result.k1_v_per_g.value, result.k0_v.value, "static"
    elif isinstance(result, FourierResult):
        scale = result.k1_v_per_g.value
        offset, method = scale * result.dc_g.value, "fourier"
    else:
        k, da = result.parameter("K"), result.parameter("da")
        if k.value is None or da.value is None:
            raise CalibrationError(
                note(
                    QT_TRANSLATE_NOOP(
                        "Calibration",
                        "This calibration leaves the bias Δa undetermined, so it gives no offset to apply; "
                        "calibrate with positions at two tilts h.",
                    )
                )
            )
        scale, offset, method = k.value, k.value * da.value, "least_squares"
    if not (math.isfinite(scale) and scale != 0 and math.isfinite(offset)):
        raise CalibrationError(
            note(QT_TRANSLATE_NOOP("Calibration", "The scale factor is zero or not a number."))
        )
    return ChannelScale(float(scale), float(offset), result.local_g_mps2, method)
