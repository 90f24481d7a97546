"""Comma-separated values: the text export's content with commas, for tools that expect CSV.

The same ``# key: value`` metadata lines as the text export, then a header row
``time_s,channel_0_V,…`` and one row per sample; ``.`` is the decimal point whatever the locale,
``\\n`` ends lines, UTF-8. Readable by pandas (``read_csv(f, comment="#")``), numpy
(``np.loadtxt(f, delimiter=",", comments="#", skiprows=1)``), Python's ``csv`` module after
skipping the ``#`` lines, MATLAB (``readtable(f, "CommentStyle", "#")``) and Excel.

A recording of ADC codes is written with 9 significant digits, which give every code back
exactly; a recording held as volts (an imported table) with the shortest decimal that reads
back as the same float64, so that its values survive unchanged.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.storage.atomic import atomic_output
from gyrosoft.storage.export import ChunkReader, ExportOptions
from gyrosoft.storage.metadata import as_text
from gyrosoft.storage.text_export import TIME_FORMAT, VOLT_FORMAT, column_names


def write_csv(reader: ChunkReader, path: Path, options: ExportOptions) -> None:
    rec = reader.rec
    channels = rec.channels
    codes = isinstance(rec.conversion, Conversion)
    row_format = ",".join([TIME_FORMAT] + [VOLT_FORMAT] * channels) + "\n"
    with atomic_output(path) as tmp, open(tmp, "w", encoding="utf-8", newline="\n") as out:
        for key, value in reader.metadata():
            out.write(f"# {key}: {as_text(value)}\n")
        out.write(",".join(column_names(channels)) + "\n")
        for chunk in reader:
            if codes:
                flat = np.column_stack((chunk.times, chunk.volts)).ravel().tolist()
                out.write((row_format * len(chunk.times)) % tuple(flat))
            else:
                times = np.char.mod(TIME_FORMAT, chunk.times).tolist()
                volts = chunk.volts.astype(str).tolist()  # numpy's shortest round-trip repr
                out.write("".join(f"{t},{','.join(v)}\n" for t, v in zip(times, volts, strict=True)))
