"""MATLAB / Octave ``.mat`` files (format 5, compressed), written with scipy.io.savemat.

Variables:

- ``time_s`` (n×1 double): seconds from the start, ``index / sample_rate_hz`` (gaps show as jumps);
- ``volts`` (n×C double): sensor volts;
- ``codes`` (n×C uint16): the raw ADC codes, only when the recording has them (not for a table
  imported as volts);
- ``sample_rate_hz`` (double);
- ``metadata`` (struct): the export metadata, one field per key; numbers as doubles, everything
  else as text (lists and mappings as JSON).

savemat cannot stream, so the arrays are built whole, once, in the recording's chunks (with
progress and cancel), then handed to it: n·(8 + 8·C + 2·C) bytes for the arrays, plus, while
savemat compresses one variable, up to about three times that variable's size (its uncompressed
image, a column-major copy, the compressed result). For 1 million samples of 2 channels that is
about 28 MB + 48 MB. An export whose estimate exceeds half the machine's memory, or whose
``volts`` would pass format 5's 4 GiB per variable, is refused before anything is written.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.recording import default_memory_budget
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.storage.atomic import atomic_output
from gyrosoft.storage.chunks import ChunkReader, ExportError, ExportOptions
from gyrosoft.storage.metadata import as_text

MAT5_MAX_VARIABLE_BYTES = 1 << 32  # format 5 stores a variable's byte count in 32 bits
SAVEMAT_COPIES = 3  # transient copies of the largest variable while savemat writes it


def memory_needed(samples: int, channels: int, codes: bool) -> int:
    """Peak bytes a .mat export of this size takes (the arrays, and savemat's working copies)."""
    arrays = samples * (8 + 8 * channels + (2 * channels if codes else 0))
    return arrays + SAVEMAT_COPIES * 8 * samples * channels


def write_mat(reader: ChunkReader, path: Path, options: ExportOptions) -> None:
    from scipy.io import savemat

    rec = reader.rec
    n, channels = reader.total, rec.channels
    has_codes = isinstance(rec.conversion, Conversion)
    if 8 * n * channels >= MAT5_MAX_VARIABLE_BYTES:
        raise ExportError(
            QT_TRANSLATE_NOOP(
                "Export",
                "{file}: {n:,} samples × {channels} channels are too many for a MATLAB format 5 file "
                "(4 GiB a variable); export a time span, or use .csv",
            ),
            file=path.name,
            n=n,
            channels=channels,
        )
    need, budget = memory_needed(n, channels, has_codes), default_memory_budget()
    if need > budget:
        raise ExportError(
            QT_TRANSLATE_NOOP(
                "Export",
                "{file}: a .mat export of {n:,} samples needs about {need:.1f} GiB of memory, more than "
                "the {budget:.1f} GiB allowed (half of this machine's); export a time span, or use "
                ".csv, which streams",
            ),
            file=path.name,
            n=n,
            need=need / 2**30,
            budget=budget / 2**30,
        )
    time_s = np.empty((n, 1), dtype=np.float64)
    volts = np.empty((n, channels), dtype=np.float64)
    codes = np.empty((n, channels), dtype=np.uint16) if has_codes else None
    row = 0
    for chunk in reader:
        k = chunk.times.shape[0]
        time_s[row : row + k, 0] = chunk.times
        volts[row : row + k] = chunk.volts
        if codes is not None:
            codes[row : row + k] = chunk.codes
        row += k
    variables: dict[str, Any] = {"time_s": time_s, "volts": volts}
    if codes is not None:
        variables["codes"] = codes
    variables["sample_rate_hz"] = float(rec.sample_rate_hz)
    variables["metadata"] = {key: mat_value(value) for key, value in reader.metadata(options)}
    reader.check_cancel()  # savemat itself cannot be interrupted
    with atomic_output(path) as tmp, open(tmp, "wb") as out:
        savemat(out, variables, format="5", do_compression=True, long_field_names=True, oned_as="column")


def mat_value(value: Any) -> float | str:
    """A metadata value as MATLAB takes it best: numbers as doubles, the rest as text."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    return as_text(value)
