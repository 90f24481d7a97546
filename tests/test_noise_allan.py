"""Overlapping Allan deviation: exact against a straightforward implementation, SP 1065
confidence intervals, noise identification and the noise terms."""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.signal
from scipy.stats import chi2

import gyrosoft
from gyrosoft.analysis.noise.allan import AllanDeviation, allan_deviation, dense_factors, octave_factors
from gyrosoft.analysis.noise.allan_sums import allan_sums
from gyrosoft.analysis.noise.problems import NoiseError

FS = 100.0


def reference_avar(runs: list[np.ndarray], m: int) -> float:
    """σ²(mτ0) = Σ (ȳ_{i+m} − ȳ_i)² / (2 Σ n), the m-sample means ȳ taken in extended precision,
    pooled over runs."""
    total, count = np.longdouble(0), 0
    for y in runs:
        if y.size < 2 * m:
            continue
        c = np.concatenate([[0], np.cumsum(y.astype(np.longdouble))])
        means = (c[m:] - c[:-m]) / m
        d = means[m:] - means[:-m]
        total += np.sum(d * d)
        count += d.size
    return float(total / (2 * count))


def check_exact(runs, result: AllanDeviation) -> None:
    expected = np.sqrt([reference_avar(runs, int(m)) for m in result.m])
    assert np.max(np.abs(result.adev_v / expected - 1)) < 1e-10


def kind_of_data(kind: str, n: int, rng: np.random.Generator) -> np.ndarray:
    """Random walk, white noise, or a Gauss–Markov process (τ = 2 s) on white noise, offset."""
    if kind == "random_walk":
        return 5.0 + np.cumsum(rng.standard_normal(n)) * 1e-3
    if kind == "white":
        return 1.0 + 1e-3 * rng.standard_normal(n)
    phi = math.exp(-0.5 / FS)
    return (
        -2.0 + scipy.signal.lfilter([1e-3], [1, -phi], rng.standard_normal(n)) + 1e-4 * rng.standard_normal(n)
    )


KINDS = ["random_walk", "white", "gauss_markov"]


@pytest.mark.parametrize("taus", ["octave", "dense"])
def test_equals_the_reference_on_random_data(taus):
    rng = np.random.default_rng(1)
    y = 3.0 + rng.standard_normal(300_001) + np.cumsum(rng.standard_normal(300_001)) * 1e-3
    result = allan_deviation([y], FS, taus=taus)
    assert result.m[-1] <= y.size // 4 and result.m[-1] > 32_768  # the coarse, column-wise phase ran
    check_exact([y], result)
    if taus == "dense":  # at least 10 per decade wherever integers allow: steps of at most 10^0.1, rounded
        above = result.m[result.m >= 10].astype(float)
        assert np.max(above[1:] / above[:-1]) <= 1.3
        assert above.size >= 10 * math.log10(above[-1] / above[0])


def test_pooled_gap_free_runs_equal_the_reference_and_differ_from_bridging():
    rng = np.random.default_rng(2)
    runs = [rng.standard_normal(5000), rng.standard_normal(1234) + 40.0, rng.standard_normal(17)]
    result = allan_deviation(runs, FS, taus=[1, 2, 3, 8, 16, 100, 600, 1000])
    check_exact(runs, result)
    assert result.n_terms[-1] == 5000 - 2000 + 1  # only the long run reaches m = 1000
    bridged = allan_deviation([np.concatenate(runs)], FS, taus=[1, 2, 3, 8, 16, 100, 600, 1000])
    assert np.all(bridged.adev_v[3:] > 2 * result.adev_v[3:])  # the step between runs would count


def test_strongly_correlated_data_keeps_its_digits():
    """A steep drift makes the octave identity cancel; those values are summed directly."""
    rng = np.random.default_rng(3)
    y = 1e4 * np.arange(100_000) / 100_000 + 1e-6 * rng.standard_normal(100_000)
    check_exact([y], allan_deviation([y], FS, taus="octave"))


@pytest.mark.parametrize("kind", KINDS)
def test_matches_allantools_on_octave_taus(kind):
    allantools = pytest.importorskip("allantools")
    y = kind_of_data(kind, 200_001, np.random.default_rng(4))
    ours = allan_deviation([y], FS, taus="octave", max_m=y.size // 2)
    taus, dev, _, _ = allantools.oadev(y, rate=FS, data_type="freq", taus=ours.tau_s)
    assert np.allclose(taus, ours.tau_s) and np.max(np.abs(dev / ours.adev_v - 1)) < 1e-9


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("taus", ["octave", "dense"])
def test_pooled_runs_of_awkward_lengths_equal_the_reference(kind, taus):
    """Odd lengths, a run just past a block of 4096, runs shorter than 2m, one- to three-sample
    runs; τ up to the top of the range (2m ≤ the longest run), so that the blocked phases run
    (octave m ≥ 4096, dense m ≥ 32768) and the largest m has a handful of terms."""
    rng = np.random.default_rng(11)
    sizes = [90_001, 12_289, 4097, 1, 2, 3]
    runs = [kind_of_data(kind, n, rng) for n in sizes]
    result = allan_deviation(runs, FS, taus=taus, max_m=sizes[0] // 2)
    assert result.m[-1] >= (40_960 if taus == "dense" else 32_768)
    assert np.all(np.isfinite(result.adev_v)) and np.all(result.adev_v > 0)
    check_exact(runs, result)
    expected = [sum(n - 2 * int(m) + 1 for n in sizes if n >= 2 * m) for m in result.m]
    assert result.n_terms.tolist() == expected
    assert result.n_terms[-1] == sizes[0] - 2 * int(result.m[-1]) + 1


@pytest.mark.parametrize("n", [8192, 8193, 12_287, 16_384, 16_385, 65_535, 65_536 + 8191, 131_073])
def test_lengths_at_the_edges_of_pieces_and_blocks(n):
    """Lengths on either side of the 4096-column rows and the 65,536-position pieces, octave τ
    up to m = n/2: the last (partial) row and piece are counted once, never twice."""
    y = kind_of_data("random_walk", n, np.random.default_rng(n))
    result = allan_deviation([y], FS, taus="octave", max_m=n // 2)
    assert 2 * result.m[-1] <= n < 4 * result.m[-1]
    check_exact([y], result)


def test_the_largest_factor_with_a_single_term():
    y = kind_of_data("gauss_markov", 1 << 15, np.random.default_rng(12))
    result = allan_deviation([y], FS, taus=[1 << 14, 1 << 13])
    assert result.n_terms.tolist() == [(1 << 14) + 1, 1]
    check_exact([y], result)
    halves = y[1 << 14 :].mean() - y[: 1 << 14].mean()  # the one difference of the two means
    assert result.adev_v[1] == pytest.approx(abs(halves) / math.sqrt(2), rel=1e-10)


def test_one_sample_runs_change_nothing():
    rng = np.random.default_rng(13)
    runs = [rng.standard_normal(9000), rng.standard_normal(5000)]
    with_ones = [np.array([7.0]), runs[0], np.array([-3.0]), runs[1], np.array([0.5])]
    for taus in ("octave", "dense"):
        a = allan_deviation(runs, FS, taus=taus).to_json()
        b = allan_deviation(with_ones, FS, taus=taus).to_json()
        assert a == b


def test_any_array_layout_and_dtype_gives_the_same_values():
    """A strided view and float32 samples are summed as contiguous float64."""
    rng = np.random.default_rng(14)
    table = rng.standard_normal((30_000, 3)).astype(np.float32)
    column = table[:, 1]
    assert not column.flags.c_contiguous
    for taus in ("octave", "dense"):
        a = allan_deviation([column], FS, taus=taus)
        b = allan_deviation([np.ascontiguousarray(column, dtype=np.float64)], FS, taus=taus)
        assert np.array_equal(a.adev_v, b.adev_v)


BOUNDS_LENGTHS = (2, 3, 4097, 8192, 8193, 12_287, 65_535, 73_727, 131_073)
BOUNDS_CASES = [(n, octave) for n in BOUNDS_LENGTHS for octave in (True, False)]


def bounds_case_sums(n: int, octave: bool) -> np.ndarray:
    y = np.cumsum(np.random.default_rng(n).standard_normal(n))
    ms = (octave_factors if octave else dense_factors)(n, max_m=n // 2)
    return allan_sums([y], ms, octave)[0]


def run_sums_elsewhere(package_root: Path, env: dict[str, str]) -> list[np.ndarray]:
    """The sums of every bounds case, computed by a new process importing the package from
    *package_root*; which file it imported is checked too."""
    code = (
        "import sys\n"
        f"sys.path.insert(0, {str(Path(__file__).parent)!r})\n"
        "import gyrosoft\n"
        "print(gyrosoft.__file__)\n"
        "from test_noise_allan import BOUNDS_CASES, bounds_case_sums\n"
        "for n, octave in BOUNDS_CASES:\n"
        "    print(' '.join(repr(float(s)) for s in bounds_case_sums(n, octave)))\n"
    )
    env = {**{k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}, **env}
    env["PYTHONPATH"] = str(package_root)
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=package_root
    )
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert Path(lines[0]).parent.parent == package_root, lines[0]
    assert len(lines) == 1 + len(BOUNDS_CASES)
    return [np.array(line.split(), dtype=float) for line in lines[1:]]


def test_without_a_writable_cache_the_sums_compile_and_stay_within_their_arrays(tmp_path):
    """A copy of the package where numba can cache nowhere (its __pycache__ and the user's cache
    folder are files, not folders): importing still works, the loops compiled in the process.
    They are compiled with bounds checks there (NUMBA_BOUNDSCHECK): every length above — pieces,
    rows and blocks cut at every edge — raises no IndexError and gives the same sums (but for the
    order of additions: the checks stop the vectorising)."""
    root = tmp_path / "pkg"
    shutil.copytree(
        Path(gyrosoft.__file__).parent, root / "gyrosoft", ignore=shutil.ignore_patterns("__pycache__")
    )
    (root / "gyrosoft" / "analysis" / "noise" / "__pycache__").write_text("not a folder")
    blocked = tmp_path / "no-cache-here"
    blocked.write_text("not a folder")
    env = {"NUMBA_BOUNDSCHECK": "1", "HOME": str(blocked), "XDG_CACHE_HOME": str(blocked)}
    env |= {"LOCALAPPDATA": str(blocked), "USERPROFILE": str(blocked)}
    for got, (n, octave) in zip(run_sums_elsewhere(root, env), BOUNDS_CASES, strict=True):
        assert np.allclose(got, bounds_case_sums(n, octave), rtol=1e-12, atol=0), (n, octave)
    assert not list(tmp_path.rglob("*.nbi"))


def test_the_compiled_sums_are_cached_on_disk(tmp_path):
    """Compiled once, loaded by the next process (NUMBA_DEBUG_CACHE says which), same sums."""
    cache = tmp_path / "cache"
    env = {"NUMBA_CACHE_DIR": str(cache), "NUMBA_DEBUG_CACHE": "1"}
    root = Path(gyrosoft.__file__).parent.parent
    code = (
        "import numpy as np\n"
        "from gyrosoft.analysis.noise.allan import allan_deviation\n"
        "y = np.random.default_rng(18).standard_normal(20_000)\n"
        "print(repr(float(allan_deviation([y], 100.0, taus='octave').adev_v[-1])))\n"
        "print(repr(float(allan_deviation([y], 100.0, taus='dense').adev_v[-1])))\n"
    )
    runs = []
    for _ in range(2):
        full = {**{k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}, **env}
        full["PYTHONPATH"] = str(root)
        runs.append(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=full))
        assert runs[-1].returncode == 0, runs[-1].stderr
    first, second = (r.stdout for r in runs)
    for kernel in ("_octave_sums", "_dense_sums"):
        assert re.search(rf"data saved to .*{kernel}", first), first
        assert re.search(rf"data loaded from .*{kernel}", second), second
    assert "data saved" not in second
    values = [[ln for ln in out.splitlines() if not ln.startswith("[cache]")] for out in (first, second)]
    assert values[0] == values[1] and len(values[0]) == 2


def sp1065_edf(alpha: int, n: int, m: int) -> float:
    """NIST SP 1065 (2008) Table 5, overlapping Allan variance; N phase points = samples + 1."""
    N = n + 1  # the document's symbol
    if alpha == 2:  # white PM
        return (N + 1) * (N - 2 * m) / (2 * (N - m))
    if alpha == 1:  # flicker PM
        return math.exp((math.log((N - 1) / (2 * m)) * math.log((2 * m + 1) * (N - 1) / 4)) ** 0.5)
    if alpha == 0:  # white FM
        return (3 * (N - 1) / (2 * m) - 2 * (N - 2) / N) * (4 * m * m) / (4 * m * m + 5)
    if alpha == -1:  # flicker FM
        return 2 * (N - 2) / (2.3 * N - 4.9) if m == 1 else 5 * N * N / (4 * m * (N + 3 * m))
    return (N - 2) / m * ((N - 1) ** 2 - 3 * m * (N - 1) + 4 * m * m) / (N - 3) ** 2  # random walk FM


@pytest.mark.parametrize("alpha", [2, 1, 0, -1, -2])
@pytest.mark.parametrize("confidence", [0.683, 0.95])
def test_confidence_intervals_are_sp1065s(alpha, confidence):
    y = np.random.default_rng(5).standard_normal(4000)
    result = allan_deviation([y], FS, taus="octave", confidence=confidence, alpha=alpha)
    rows = zip(result.m, result.adev_v, result.edf, result.adev_low_v, result.adev_high_v, strict=True)
    for m, dev, edf, lo, hi in rows:
        e = sp1065_edf(alpha, y.size, int(m))
        assert edf == pytest.approx(e, rel=1e-12)
        # SP 1065 eq. (45): σ²_min = σ²·edf/χ²(1 − p/2, edf), σ²_max = σ²·edf/χ²(p/2, edf)
        p = 1 - confidence
        assert lo == pytest.approx(dev * math.sqrt(e / chi2.ppf(1 - p / 2, e)), rel=1e-12)
        assert hi == pytest.approx(dev * math.sqrt(e / chi2.ppf(p / 2, e)), rel=1e-12)
        assert lo < dev < hi


def test_edf_of_pooled_runs_is_the_sum():
    rng = np.random.default_rng(6)
    runs = [rng.standard_normal(3000), rng.standard_normal(500)]
    result = allan_deviation(runs, FS, taus=[1, 4, 300], alpha=0)
    assert result.edf[0] == pytest.approx(sp1065_edf(0, 3000, 1) + sp1065_edf(0, 500, 1))
    assert result.edf[2] == pytest.approx(sp1065_edf(0, 3000, 300))  # 500 samples cannot reach m = 300


def test_a_two_sample_run_has_one_degree_of_freedom():
    """SP 1065's random-walk formula has a pole at N = 3 phase points (two samples, m = 1)."""
    y = np.cumsum(np.random.default_rng(17).standard_normal(3000))
    result = allan_deviation([y, np.array([0.0, 1.0])], FS, taus=[1, 2], alpha=-2)
    assert result.edf[0] == pytest.approx(sp1065_edf(-2, 3000, 1) + 1)
    assert result.edf[1] == pytest.approx(sp1065_edf(-2, 3000, 2))


def flicker(n: int, rng) -> np.ndarray:
    spectrum = np.fft.rfft(rng.standard_normal(n))
    f = np.fft.rfftfreq(n)
    spectrum[1:] /= np.sqrt(f[1:])
    spectrum[0] = 0
    return np.fft.irfft(spectrum, n)


@pytest.mark.parametrize(
    ("make", "alpha"),
    [
        (lambda rng, n: np.diff(rng.standard_normal(n + 1)), 2),  # white PM: S_y ∝ f²
        (lambda rng, n: rng.standard_normal(n), 0),  # white FM
        (flicker, -1),
        (lambda rng, n: np.cumsum(rng.standard_normal(n)), -2),  # random walk FM
    ],
)
def test_the_noise_type_is_identified_by_the_lag1_autocorrelation(make, alpha):
    rng = np.random.default_rng(7)
    y = make(rng, 2**16) if make is not flicker else flicker(2**16, rng)
    result = allan_deviation([y], FS, taus="octave")
    identified = result.alpha[:4]  # τ0 … 8τ0: thousands of averages each
    assert np.all(identified == alpha), identified


def test_white_noise_gives_its_velocity_random_walk():
    sigma = 2e-3
    y = 1.0 + sigma * np.random.default_rng(8).standard_normal(200_000)
    result = allan_deviation([y], FS)
    vrw = result.term("vrw")
    assert vrw.value == pytest.approx(sigma / math.sqrt(FS), rel=0.02) and vrw.unit == "V·√s"
    assert result.adev_v[0] == pytest.approx(sigma, rel=0.01)  # σ(τ0) is the white noise's σ
    bi = result.term("bias_instability")
    assert bi.upper_bound and bi.read_at_tau_s == result.tau_s[-1]  # still falling: a bound only
    assert math.isnan(result.term("quantisation").value)
    assert math.isnan(result.term("acceleration_random_walk").value)


def test_random_walk_and_quantisation_terms():
    rng = np.random.default_rng(9)
    n = 400_000
    k = 1e-4  # rate random walk K: σ²(τ) = K²τ/3
    sigma_w = 1e-3
    y = sigma_w * rng.standard_normal(n) + np.cumsum(rng.standard_normal(n)) * k / math.sqrt(FS)
    result = allan_deviation([y], FS)
    assert result.term("acceleration_random_walk").value == pytest.approx(k, rel=0.25)
    assert result.term("vrw").value == pytest.approx(sigma_w / math.sqrt(FS), rel=0.05)
    bi = result.term("bias_instability")
    assert not bi.upper_bound and bi.value == pytest.approx(result.adev_v.min() / 0.664)
    q = 1e-4  # white phase noise of σ q: σ²(τ) = 3q²/τ²
    phase = q * rng.standard_normal(n + 1)
    result = allan_deviation([np.diff(phase) * FS], FS)
    assert result.term("quantisation").value == pytest.approx(q, rel=0.1)


def test_too_little_data_is_refused():
    with pytest.raises(NoiseError, match="too few samples"):
        allan_deviation([np.array([1.0, 2.0, 3.0])], FS, taus=[2])
    with pytest.raises(NoiseError, match="constant"):
        allan_deviation([np.zeros(100)], FS)
    for bad in (np.nan, np.inf):  # the compiled sums are only ever given finite samples
        y = np.random.default_rng(16).standard_normal(1000)
        y[500] = bad
        with pytest.raises(NoiseError, match="not finite"):
            allan_deviation([np.ones(50), y], FS)
    with pytest.raises(NoiseError, match="confidence"):
        allan_deviation([np.arange(100.0)], FS, confidence=1.5)


def test_round_trip():
    y = np.random.default_rng(10).standard_normal(10_000)
    result = allan_deviation([y], FS, taus="dense")
    again = AllanDeviation.from_json(result.to_json(), FS)
    assert again.to_json() == result.to_json()


def test_numba_is_loaded_at_the_first_allan_deviation_not_with_the_window():
    """numba's import and compiler cost about 50 MB and 0.7 s: the window (which loads the noise
    tab) and the other commands do not pay them until an Allan deviation is asked for."""
    code = (
        "import sys\n"
        "import gyrosoft.ui.main_window, gyrosoft.cli, gyrosoft.studies.noise\n"
        "print('numba' in sys.modules)\n"
        "import numpy as np\n"
        "from gyrosoft.analysis.noise.allan import allan_deviation\n"
        "allan_deviation([np.random.default_rng(1).standard_normal(5000)], 100.0)\n"
        "print('numba' in sys.modules)\n"
    )
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen"}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["False", "True"]
