"""Comma-separated values: the text export's content with commas, for tools that expect CSV.

The same ``# key: value`` metadata lines as the text export, then a header row
``time_s,channel_0_V,…`` and one row per sample; ``.`` is the decimal point (or, when asked,
``,`` with ``;`` between the columns, as Ukrainian and Russian Excel read them),
``\\n`` ends lines, UTF-8 (with a byte order mark when asked: Excel needs it to read Cyrillic
right; numpy then needs ``encoding="utf-8-sig"``, pandas and Gyrosoft's import skip it).
Readable by pandas (``read_csv(f, comment="#")``), numpy
(``np.loadtxt(f, delimiter=",", skiprows=1 + <number of # lines>)``), Python's ``csv`` module
after skipping the ``#`` lines, MATLAB (``readtable(f, "CommentStyle", "#")``) and Excel.

A recording of ADC codes is written with enough significant digits (at least 9) to give every
code back exactly; a recording held as volts (an imported table) with the shortest decimal that reads
back as the same float64, so that its values survive unchanged.
"""

from __future__ import annotations

from pathlib import Path

from gyrosoft.storage.chunks import ChunkReader, ExportOptions
from gyrosoft.storage.text_export import write_delimited


def write_csv(reader: ChunkReader, path: Path, options: ExportOptions) -> None:
    # With a decimal comma the columns are separated by ";", as Excel does where "," is decimal.
    write_delimited(reader, path, ";" if options.decimal == "," else ",", options)
