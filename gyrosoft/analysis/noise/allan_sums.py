"""The sums behind the overlapping Allan deviation: Σ_i D_m(i)² for each averaging factor m, where
D_m(i) = B_m(i+m) − B_m(i) and B_m(i) = Σ_{j<m} (y_{i+j} − c) is the moving sum of width m of the
samples less a centre c near their mean (D does not depend on c; it keeps the sums small).

Every value is the exact sum over all N − 2m + 1 positions (no decimation), in float64, by
compiled loops (numba) that make one pass per τ over data held in the cache:

- Octave τ: B_2m(i) = B_m(i) + B_m(i+m), so a single loop over B_m adds D_m(i)² to the sum and
  writes B_2m(i) — one pass per τ. The levels up to m = M/2 (M = :data:`COARSE_M`) run along the
  record in pieces of :data:`CHUNK` positions, each piece carrying the overlap its levels need.
  Above that, B_M is laid out as a matrix of M columns (i = q·M + r): B_m and D_m for m = w·M
  then pair rows q and q + w of the same column, so the same loop runs over a block of columns
  small enough for the cache, one block at a time.
- Any other τ (dense lists): D_m(i) = (X_{i+2m} − X_{i+m}) − (X_{i+m} − X_i) from the running sum
  X (X_0 = 0), taken in pieces so that the three points stay in the cache; for m a multiple of
  M above 8·M, over blocks of columns of X laid out with M columns as above.

The loops reorder the additions of the sum (vector lanes, per-piece partial sums), nothing else.
The machine code is cached on disk (see :func:`_compile_kernels`): the first call on a machine
compiles it (about 5 s; docs/benchmarks.md), later processes load it (0.3 s for numba to start).
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence

import numpy as np

CHUNK = 1 << 16  # positions per in-cache piece
COARSE_M = 1 << 12  # columns of the matrix layout for large m (a power of two)
COARSE_CELLS = 1 << 17  # doubles per block of columns (two blocks fit the 2 MB L2 cache)
FINE_TOP = COARSE_M.bit_length() - 2  # octave levels up to M/2 run along the record
CENTRE_SAMPLES = 4096  # the data are centred on the mean of about this many, evenly spaced
FAST = {"reassoc", "contract"}  # vectorised sums of squares (their order of additions only)

_KERNELS: list[tuple[str, bool]] = []  # the loops below, in order (callees before callers)
_compile_lock = threading.Lock()
_compiled_yet = False


def _compiled(fastmath: bool = False) -> Callable[[Callable], Callable]:
    """Mark a loop for numba: :func:`_compile_kernels` compiles it at the first Allan deviation."""

    def mark(fn: Callable) -> Callable:
        _KERNELS.append((fn.__name__, fastmath))
        return fn

    return mark


def _compile_kernels() -> None:
    """Replace the marked loops by numba's compiled ones, once per process, at the first use.

    numba is imported here and not with the module: its import and compiler cost about 50 MB and
    0.7 s, which a window that is only recording (it loads the noise tab) should not pay. Each
    loop is numba.njit, releasing the GIL, its machine code cached on disk where numba finds a
    writable place: beside this file, else the user's cache folder (~/.cache/numba, or under
    %LOCALAPPDATA% on Windows). Where neither is writable numba refuses to cache (it raises when
    the function is decorated); the loops are then compiled in each process instead. The loops
    call each other through this module's globals, which numba reads when it compiles a caller.
    """
    global _compiled_yet
    with _compile_lock:
        if _compiled_yet:
            return
        import numba  # late on purpose: see above

        space = globals()
        for name, fastmath in _KERNELS:
            options = {"nogil": True, "fastmath": FAST if fastmath else False}
            try:
                space[name] = numba.njit(cache=True, **options)(space[name])
            except RuntimeError:  # "cannot cache function …: no locator available for file …"
                space[name] = numba.njit(**options)(space[name])
        _compiled_yet = True


@_compiled(fastmath=True)
def _pairs(src: np.ndarray, dst: np.ndarray, shift: int, n_sum: int, n_out: int) -> float:
    """Σ (src[i+shift] − src[i])² for i < *n_sum*, writing dst[i] = src[i] + src[i+shift] for
    i < *n_out* (≥ *n_sum*): one level of the octave sums."""
    lo = src[:n_out]  # slices rather than i + shift: numba then knows every index is in range
    hi = src[shift : shift + n_out]
    out = dst[:n_out]
    total = 0.0
    for i in range(n_sum):
        a = lo[i]
        b = hi[i]
        d = b - a
        total += d * d
        out[i] = a + b
    for i in range(n_sum, n_out):
        out[i] = lo[i] + hi[i]
    return total


@_compiled(fastmath=True)
def _second_differences(x: np.ndarray, shift: int, n: int) -> float:
    """Σ ((x[i+2s] − x[i+s]) − (x[i+s] − x[i]))² for i < *n*, s = *shift*."""
    lo = x[:n]
    mid = x[shift : shift + n]
    hi = x[2 * shift : 2 * shift + n]
    total = 0.0
    for i in range(n):
        d = (hi[i] - mid[i]) - (mid[i] - lo[i])
        total += d * d
    return total


@_compiled()
def _block_width(rows: int) -> int:
    """Columns per block: a power of two, at most M, with rows × width ≤ COARSE_CELLS."""
    width = COARSE_M
    while width > 1 and rows * width > COARSE_CELLS:
        width //= 2
    return width


@_compiled()
def _gather(flat: np.ndarray, r0: int, width: int, out: np.ndarray) -> None:
    """Columns r0 … r0 + width − 1 of *flat* seen as rows of M, as a compact rows × width block
    (out[q·width + j] = flat[q·M + r0 + j]; zero past the end)."""
    for q in range(out.size // width):
        start = q * COARSE_M + r0
        src = flat[start : start + width]  # slices, not start + j: no negative-index handling
        row = out[q * width : (q + 1) * width]
        for j in range(src.size):
            row[j] = src[j]
        for j in range(src.size, width):
            row[j] = 0.0


@_compiled()
def _valid(last: int, r0: int, width: int) -> int:
    """How many leading elements of a block (columns r0 …, rows of M) are positions ≤ *last*:
    the whole rows before the first that reaches past it, then that row's first columns."""
    reach = last - r0  # position of column r0 in row q is q·M + r0
    if reach < 0:
        return 0
    full = (reach - width + 1) // COARSE_M + 1 if reach >= width - 1 else 0
    return full * width + min(width, max(0, reach - full * COARSE_M + 1))


@_compiled()
def _octave_sums(y: np.ndarray, mean: float, top: int, b_big: np.ndarray) -> np.ndarray:
    """Σ D_m² for m = 2^k, k = 0 … *top* (2^(top+1) ≤ y.size), of *y* − *mean*; *b_big* holds
    B_M (y.size − M + 1 positions) when top reaches the blocked levels."""
    n = y.size
    out = np.zeros(top + 1)
    coarse = top > FINE_TOP
    last_fine = min(top, FINE_TOP)
    span = CHUNK + 2 * (1 << last_fine) - 1  # a piece and the overlap its levels need
    bufs = (np.empty(span), np.empty(span))
    held = b_big.size
    for c in range(0, n, CHUNK):
        piece = y[c : c + span]
        length = piece.size
        cur = bufs[0]
        for i in range(length):
            cur[i] = piece[i] - mean
        which = 1
        for k in range(last_fine + 1):
            m = 1 << k
            owned = min(CHUNK, n - 2 * m + 1 - c)  # positions c … c + owned − 1 of D_m
            if owned <= 0:
                break
            length -= m  # B_2m is held from c on for that many positions
            nxt = bufs[which]
            out[k] += _pairs(cur, nxt, m, owned, length)
            cur, which = nxt, 1 - which
        if coarse and held > c:
            count = min(CHUNK, held - c)
            b_big[c : c + count] = cur[:count]
    if coarse:
        rows = -(-held // COARSE_M)
        width = _block_width(rows)
        blocks = (np.empty(rows * width), np.empty(rows * width))
        for r0 in range(0, COARSE_M, width):
            _gather(b_big, r0, width, blocks[0])
            which = 0
            for k in range(FINE_TOP + 1, top + 1):
                m = 1 << k
                count = _valid(n - 2 * m, r0, width)
                if count == 0:
                    break
                out[k] += _pairs(blocks[which], blocks[1 - which], m // COARSE_M * width, count, count)
                which = 1 - which
    return out


@_compiled()
def _dense_sums(y: np.ndarray, mean: float, ms: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Σ D_m² for any averaging factors *ms* (2m ≤ y.size) of *y* − *mean*, with *x* (y.size + 1
    elements) for the running sum."""
    n = y.size
    x[0] = 0.0
    running, after = 0.0, x[1:]
    for i in range(n):
        running += y[i] - mean
        after[i] = running
    out = np.zeros(ms.size)
    coarse = (ms >= 8 * COARSE_M) & (ms % COARSE_M == 0)
    for c in range(0, n + 1, CHUNK):
        for j in range(ms.size):
            m = ms[j]
            count = min(CHUNK, n - 2 * m + 1 - c)
            if not coarse[j] and count > 0:
                out[j] += _second_differences(x[c:], m, count)
    if np.any(coarse):
        rows = n // COARSE_M + 1
        width = _block_width(rows)
        block = np.empty(rows * width)
        for r0 in range(0, COARSE_M, width):
            _gather(x, r0, width, block)
            for j in range(ms.size):
                if coarse[j]:
                    m = ms[j]
                    out[j] += _second_differences(block, m // COARSE_M * width, _valid(n - 2 * m, r0, width))
    return out


def allan_sums(runs: Sequence[np.ndarray], ms: np.ndarray, octave: bool) -> tuple[np.ndarray, np.ndarray]:
    """(Σ D², n) for each averaging factor (ascending; powers of two when *octave*), pooled over
    runs (each gap-free).

    Each run is centred on the mean of a few thousand evenly spaced samples: as good for that as
    the mean of all, which would cost a tenth of the time in reading the record once more. The
    large scratch arrays come from numpy, whose big allocations ask the system for huge pages (a
    fresh 80 MB array from numba's allocator costs 25–30 ms in page faults)."""
    _compile_kernels()
    sums = np.zeros(ms.size)
    counts = np.zeros(ms.size, dtype=np.int64)
    for run in runs:
        usable = ms[2 * ms <= run.size]
        if usable.size == 0:
            continue
        y = np.ascontiguousarray(run, dtype=np.float64)
        mean = float(np.mean(y[:: max(1, y.size // CENTRE_SAMPLES)]))
        if octave:
            levels = np.log2(usable).astype(np.int64)
            b_big = np.empty(y.size - COARSE_M + 1 if levels[-1] > FINE_TOP else 0)
            part = _octave_sums(y, mean, int(levels[-1]), b_big)[levels]
        else:
            part = _dense_sums(y, mean, usable.astype(np.int64), np.empty(y.size + 1))
        sums[: usable.size] += part
        counts[: usable.size] += run.size - 2 * usable + 1
    return sums, counts
