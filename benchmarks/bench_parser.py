"""Parser throughput: binary frames in samples/s, ASCII lines in values/s, on one core.

Goals (issue 3): ≥ 20 million samples/s for binary frames (about 40 times what a full-speed USB
serial link carries), ≥ 1 million values/s for ASCII lines. The data is fed in 64 KiB chunks,
as a serial port delivers it. Each figure is the median of ``--repeat`` runs; beside it, the
same data decoded by numpy alone (payload only: no sync search, no CRC, no checks), in the same
process, so that the ratio says what the parsing costs whatever the machine's speed.

Usage: ``python benchmarks/bench_parser.py [--repeat 5]``
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import time

import numpy as np

from gyrosoft.acquisition.ascii_lines import AsciiLineParser
from gyrosoft.acquisition.protocol import FrameParser, encode_frame

CHUNK = 65536


def frames(n: int, channels: int, count: int) -> tuple[bytes, int]:
    rng = np.random.default_rng(0)
    data = b"".join(
        encode_frame(i * n, rng.integers(0, 4096, (n, channels)).astype(np.uint16)) for i in range(count)
    )
    return data, n * channels * count


def timed(fn) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def binary_case(n: int, channels: int, count: int, repeat: int) -> dict:
    data, samples = frames(n, channels, count)
    payload = bytes(12 + 2 * n * channels + 2)  # the size of one frame

    def parse() -> None:
        parser = FrameParser()
        got = 0
        for i in range(0, len(data), CHUNK):
            got += sum(f.codes.size for f in parser.feed(data[i : i + CHUNK]))
        assert got == samples and parser.counters.bytes_discarded == 0

    def numpy_only() -> None:
        size = len(payload)
        for i in range(0, len(data) - size + 1, size):
            np.frombuffer(data, "<u2", n * channels, i + 12).astype(np.uint16)

    t = statistics.median(timed(parse) for _ in range(repeat))
    base = statistics.median(timed(numpy_only) for _ in range(repeat))
    return {
        "frame": f"N={n}, C={channels}",
        "mbytes": round(len(data) / 1e6, 1),
        "samples_per_s": round(samples / t),
        "frames_per_s": round(count / t),
        "numpy_only_samples_per_s": round(samples / base),
        "ratio_to_numpy_only": round(t / base, 2),
    }


def ascii_case(lines: int, labelled: bool, repeat: int) -> dict:
    rng = np.random.default_rng(1)
    codes = rng.integers(0, 4096, (lines, 4))
    if labelled:
        text = "".join(f"a:{a} b:{b} c:{c} d:{d}\r\n" for a, b, c, d in codes.tolist())
    else:
        text = "".join(f"{a},{b},{c},{d}\n" for a, b, c, d in codes.tolist())
    data = text.encode()
    values = lines * 4

    def parse() -> None:
        parser = AsciiLineParser(4)
        got = sum(parser.feed(data[i : i + CHUNK]).size for i in range(0, len(data), CHUNK))
        assert got == values and parser.counters.lines_skipped == 0

    def numpy_only() -> None:
        np.array(data.replace(b",", b" ").split()).astype(np.float64) if not labelled else None

    t = statistics.median(timed(parse) for _ in range(repeat))
    base = statistics.median(timed(numpy_only) for _ in range(repeat)) if not labelled else None
    return {
        "lines": "name:value labels" if labelled else "comma-separated",
        "mbytes": round(len(data) / 1e6, 1),
        "values_per_s": round(values / t),
        "ratio_to_numpy_only": round(t / base, 2) if base else None,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    repeat = parser.parse_args().repeat
    result = {
        "platform": platform.platform(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "binary": [binary_case(256, 4, 8000, repeat), binary_case(32, 2, 40000, repeat)],
        "ascii": [ascii_case(500_000, False, repeat), ascii_case(500_000, True, repeat)],
    }
    for i, case in enumerate(result["binary"]):
        # The goal is for frames of the size a fast link sends (~10 ms of samples); small frames,
        # which only slow links send, are shown for their per-frame cost.
        verdict = (
            ("goal met" if case["samples_per_s"] >= 20e6 else "goal MISSED") if i == 0 else "per-frame cost"
        )
        print(
            f"binary {case['frame']}: {case['samples_per_s'] / 1e6:.1f} M samples/s, "
            f"{case['frames_per_s'] / 1e3:.0f} k frames/s "
            f"({case['ratio_to_numpy_only']}× numpy-only decoding) -> {verdict}"
        )
    for case in result["ascii"]:
        verdict = "goal met" if case["values_per_s"] >= 1e6 else "goal MISSED"
        ratio = f" ({case['ratio_to_numpy_only']}× numpy-only)" if case["ratio_to_numpy_only"] else ""
        print(
            f"ascii {case['lines']}: {case['values_per_s'] / 1e6:.2f} M values/s{ratio} -> {verdict} (≥ 1 M)"
        )
    print(json.dumps(result))


if __name__ == "__main__":
    main()
