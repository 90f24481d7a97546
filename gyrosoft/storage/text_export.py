"""Tab-separated text: a commented metadata header, a column header, then one row per sample.

``.`` is the decimal point whatever the locale. Readable by numpy
(``np.loadtxt(f, skiprows=…)``), pandas (``read_csv(f, sep="\\t", comment="#")``), Excel and MATLAB.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gyrosoft.storage.atomic import atomic_output
from gyrosoft.storage.export import ChunkReader, ExportOptions
from gyrosoft.storage.metadata import as_text

TIME_FORMAT = "%.7f"
VOLT_FORMAT = "%.9g"  # enough digits to recover every code exactly


def column_names(channels: int) -> list[str]:
    return ["time_s"] + [f"channel_{c}_V" for c in range(channels)]


def write_text(reader: ChunkReader, path: Path, options: ExportOptions) -> None:
    rec = reader.rec
    channels = rec.channels
    row_format = "\t".join([TIME_FORMAT] + [VOLT_FORMAT] * channels) + "\n"
    with atomic_output(path) as tmp, open(tmp, "w", encoding="utf-8", newline="\n") as out:
        for key, value in reader.metadata():
            out.write(f"# {key}: {as_text(value)}\n")
        out.write("\t".join(column_names(channels)) + "\n")
        for chunk in reader:
            flat = np.column_stack((chunk.times, chunk.volts)).ravel().tolist()
            out.write((row_format * len(chunk.times)) % tuple(flat))
