"""The ASCII line format: one sample per line, for firmware that just prints numbers.

A line holds one value per channel, separated by commas, semicolons, tabs or spaces; a value
may carry an Arduino-Serial-Plotter label (``name:value``); ``.`` is the decimal point; lines end
in ``\\n`` (``\\r\\n`` accepted). A line that does not parse, or has the wrong number of values,
is counted and skipped, never half-used. This format cannot reveal a lost line.

The common case, a run of good lines, is parsed in one go: separators are normalised with
``bytes.translate``, labels removed with one regular expression, and every token converted by
numpy. Only when that fails are the lines of that chunk examined one by one.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from gyrosoft.acquisition.protocol import LinkCounters

_SEPARATORS = bytes.maketrans(b",;\t\r", b"    ")
_LABEL = re.compile(rb"[^\s:]*:")
MAX_LINE_BYTES = 4096  # a longer "line" is garbage (or binary data): dropped as it comes


@dataclass
class AsciiLineParser:
    """Bytes → an (n, channels) float array of the values of complete, valid lines."""

    channels: int
    counters: LinkCounters = field(default_factory=LinkCounters)
    _partial: bytes = b""

    def feed(self, data: bytes) -> np.ndarray:
        text = self._partial + data
        cut = text.rfind(b"\n")
        if cut < 0:
            self._partial = self._bounded(text)
            return np.zeros((0, self.channels))
        self._partial = self._bounded(text[cut + 1 :])
        body = text[:cut].translate(_SEPARATORS)
        if b":" in body:
            body = _LABEL.sub(b"", body)
        lines = body.split(b"\n")
        tokens = body.split()
        if len(tokens) == self.channels * len(lines):
            try:
                values = np.array(tokens).astype(np.float64).reshape(len(lines), self.channels)
            except ValueError:
                pass  # some token is not a number: find the lines at fault
            else:
                if np.all(np.isfinite(values)) and all(len(line.split()) == self.channels for line in lines):
                    return values
        return self._line_by_line(lines)

    def _line_by_line(self, lines: list[bytes]) -> np.ndarray:
        rows = []
        for line in lines:
            parts = line.split()
            if not parts:
                continue  # blank lines are no samples and no errors
            if len(parts) != self.channels:
                self.counters.lines_skipped += 1
                continue
            try:
                row = [float(p) for p in parts]
            except ValueError:
                self.counters.lines_skipped += 1
                continue
            if all(np.isfinite(row)):
                rows.append(row)
            else:
                self.counters.lines_skipped += 1
        return np.array(rows, dtype=np.float64).reshape(len(rows), self.channels)

    def _bounded(self, partial: bytes) -> bytes:
        if len(partial) > MAX_LINE_BYTES:
            self.counters.bytes_discarded += len(partial)
            self.counters.lines_skipped += 1
            return b""
        return partial
