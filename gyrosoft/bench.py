"""The bench's physics: local gravity and what the dividing head makes the sensor feel.

Shared by the simulator and (in later work) the calibration, so that both use the same
geometry. Angles follow the lab manual: h tilts the table's rotation axis (0…90°), δ turns the
table (0…360°). Specific force, in the table's x y z axes, at rest:

    f = g·(−sin δ cos h,  sin h,  cos δ cos h)

so an accelerometer along z reads +g with δ = 0, h = 0 (position 1 of the factory method).
"""

from __future__ import annotations

import math

import numpy as np

STANDARD_GRAVITY = 9.80665  # m/s²: the "g" of datasheets and of "mA/g"
KYIV_LATITUDE_DEG = 50.45
KYIV_HEIGHT_M = 180.0


def normal_gravity(latitude_deg: float, height_m: float = 0.0) -> float:
    """WGS-84 normal gravity (Somigliana) with the free-air height correction, in m/s²."""
    s2 = math.sin(math.radians(latitude_deg)) ** 2
    gamma = 9.7803253359 * (1 + 0.00193185265241 * s2) / math.sqrt(1 - 0.00669437999013 * s2)
    return gamma - 3.086e-6 * height_m


def specific_force(h_deg: float, delta_deg: float) -> np.ndarray:
    """Unit specific-force vector (x, y, z) in the table frame for head angles h, δ."""
    h = math.radians(h_deg)
    d = math.radians(delta_deg)
    return np.array([-math.sin(d) * math.cos(h), math.sin(h), math.cos(d) * math.cos(h)])
