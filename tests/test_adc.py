from __future__ import annotations

import numpy as np
import pytest

from gyrosoft.acquisition.adc import Conversion


def test_twelve_bit_five_volt_lsb_matches_the_manuals_table():
    conv = Conversion(12, -5.0, 5.0, 1.0)
    assert conv.lsb_volts == pytest.approx(10 / 4096)
    assert conv.max_code == 4095
    # The manual's example reads -1.289 and -1.292 V: neighbouring codes of this ADC.
    codes = conv.to_codes(np.array([-1.289, -1.292]))
    assert np.all(np.abs(conv.to_volts(codes) - [-1.289, -1.292]) <= conv.lsb_volts / 2)


def test_gain_is_divided_out():
    conv = Conversion(12, -5.0, 5.0, 10.0)
    assert conv.lsb_volts == pytest.approx(10 / 4096 / 10)
    volts = np.array([0.1234, -0.25])
    assert np.all(np.abs(conv.to_volts(conv.to_codes(volts)) - volts) <= conv.lsb_volts / 2 + 1e-15)


def test_codes_round_trip_exactly():
    conv = Conversion(12, 0.0, 3.3, 2.0)
    codes = np.arange(4096, dtype=np.uint16)
    assert np.array_equal(conv.to_codes(conv.to_volts(codes)), codes)


def test_out_of_range_input_clips_to_the_end_codes():
    conv = Conversion(12, -5.0, 5.0, 1.0)
    assert conv.to_codes(np.array([-100.0, 100.0])).tolist() == [0, 4095]


@pytest.mark.parametrize(
    ("bits", "vmin", "vmax", "gain"), [(0, 0, 1, 1), (17, 0, 1, 1), (12, 1, 1, 1), (12, 0, 1, 0)]
)
def test_impossible_conversions_are_refused(bits, vmin, vmax, gain):
    with pytest.raises(ValueError):
        Conversion(bits, vmin, vmax, gain)
