"""Gyrosoft: acquisition, calibration and noise analysis of an AT-1104 accelerometer.

Everything outside ``gyrosoft.ui`` is plain Python + numpy/scipy and can be used as a library
without a display; the GUI is a thin layer over it.
"""

__version__ = "0.1.0"
