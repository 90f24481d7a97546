"""Tab-separated text: a commented metadata header, a column header, then one row per sample.

``.`` is the decimal point unless the export asks for ``,`` (then the metadata says
``decimal_mark: ,``). Channels shown in a unit of their own (g, °C) get a column in it after
the volt columns. Readable by numpy
(``np.loadtxt(f, skiprows=…)``), pandas (``read_csv(f, sep="\\t", comment="#")``), Excel and MATLAB.
A CSV for Excel may begin with UTF-8's byte order mark (:attr:`ExportOptions.bom`).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.storage.atomic import atomic_output
from gyrosoft.storage.chunks import ChunkReader, ExportOptions
from gyrosoft.storage.metadata import as_text

TIME_FORMAT = "%.7f"


def volt_format(conv) -> str | None:
    """printf format for a code recording's volts: enough significant digits to recover every
    code (at least 9); None for a recording held as volts, written in their shortest exact form."""
    if not isinstance(conv, Conversion):
        return None
    largest = max(abs(conv.vmin), abs(conv.vmax)) / conv.gain
    return f"%.{max(9, math.ceil(math.log10(largest / conv.lsb_volts)) + 3)}g"


def column_names(channels: int, options: ExportOptions | None = None) -> list[str]:
    units = options.unit_channels(channels) if options is not None else []
    return (
        ["time_s"]
        + [f"channel_{c}_V" for c in range(channels)]
        + [f"channel_{c}_{unit_token(spec.unit)}" for c, spec in units]
    )


def unit_token(unit: str) -> str:
    """A unit as a column-name suffix: °C → degC, m/s² → m_per_s2, spaces out."""
    return (
        unit.replace("°", "deg").replace("²", "2").replace("/", "_per_").replace(" ", "").replace(",", "")
        or "value"
    )


def write_delimited(reader: ChunkReader, path: Path, separator: str, options: ExportOptions) -> None:
    rec = reader.rec
    channels = rec.channels
    volts = volt_format(rec.conversion)
    units = options.unit_channels(channels)
    comma = options.decimal == ","
    unit_format = "%.10g"
    encoding = "utf-8-sig" if options.bom else "utf-8"
    with atomic_output(path) as tmp, open(tmp, "w", encoding=encoding, newline="\n") as out:
        for key, value in reader.metadata(options):
            out.write(f"# {key}: {as_text(value)}\n")
        out.write(separator.join(column_names(channels, options)) + "\n")
        row_format = (
            separator.join([TIME_FORMAT] + [volts or ""] * channels + [unit_format] * len(units)) + "\n"
        )
        for chunk in reader:
            extra = [spec.value(chunk.volts[:, c]) for c, spec in units]
            if volts is not None:
                flat = np.column_stack((chunk.times, chunk.volts, *extra)).ravel().tolist()
                text = (row_format * len(chunk.times)) % tuple(flat)
            else:  # numpy's shortest round-trip repr: volts come back exactly as they were
                times = np.char.mod(TIME_FORMAT, chunk.times).tolist()
                values = chunk.volts.astype(str).tolist()
                more = np.char.mod(unit_format, np.column_stack(extra)).tolist() if extra else None
                text = "".join(
                    separator.join([t, *v, *(more[i] if more else [])]) + "\n"
                    for i, (t, v) in enumerate(zip(times, values, strict=True))
                )
            out.write(text.replace(".", ",") if comma else text)


def write_text(reader: ChunkReader, path: Path, options: ExportOptions) -> None:
    write_delimited(reader, path, "\t", options)
