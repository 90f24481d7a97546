"""The fault-injection matrix (issue 11): every bad input and every fault gets one clear sentence,
nothing recorded is lost, a read-only command changes nothing.

Each table below is one kind of fault: its rows are (the input or fault, the command, the exit
status and the words expected on stderr, and what must survive). Every run is also checked for
what must never happen: a traceback, a numpy RuntimeWarning, more than one line on stderr, or
JSON on stdout that is not valid JSON. Signals and link faults run the command in a process of
its own (they need one); the rest run in this one, for speed.
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import io
import json
import math
import os
import re
import signal
import subprocess
import sys
import time
import warnings
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import pytest
from fakes import ramp
from processes import KILLED, POSIX_SIGNALS, send, stop_recorder
from serial_emulator import EmulatedDevice

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.device import DeviceInfo, StreamFormat
from gyrosoft.acquisition.engine import Engine
from gyrosoft.acquisition.recording import RecordingInfo
from gyrosoft.cli import main
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.storage import output_check
from gyrosoft.storage.session import Session

FAST = "sim:seed=1,pace=fast"
QUICK = ["--seconds", "0.5", "--step-ms", "100", "--points", "10"]  # 100 S/s for half a second


@dataclass
class Outcome:
    status: int
    out: str
    err: str
    warned: list[str]


def run(*argv: str) -> Outcome:
    """The CLI in this process: exit status, stdout, stderr and any warnings it raised."""
    out, err = io.StringIO(), io.StringIO()
    with (
        warnings.catch_warnings(record=True) as caught,
        contextlib.redirect_stdout(out),
        contextlib.redirect_stderr(err),
    ):
        warnings.simplefilter("always")
        try:
            status = main([str(a) for a in argv])
        except SystemExit as exc:  # the parser's exit 2
            status = int(exc.code or 0)
    return Outcome(status, out.getvalue(), err.getvalue(), [str(w.message) for w in caught])


def well_behaved(result: Outcome) -> None:
    """What every run, good or bad, must be: no traceback, no numpy warning, at most one line on
    stderr for a failure, valid JSON (no NaN or Infinity) on stdout for a success."""
    assert "Traceback" not in result.err and not result.warned, (result.err, result.warned)
    if result.status != 0:
        assert len(result.err.strip().splitlines()) == 1 and result.out == "", result
        assert result.err.startswith("gyrosoft "), result.err  # one prefix style for every command
    else:
        json.loads(result.out, parse_constant=lambda name: pytest.fail(f"{name} in the JSON"))


def folder_state(folder: Path) -> dict[str, str]:
    """Every file in *folder*, by name, with a digest of its bytes: to show nothing changed.
    A ``-shm`` file's bytes are left out: SQLite's shared-memory index of a file another
    program left open, which any reader refreshes (its name still counts)."""
    return {
        p.name: "" if p.name.endswith("-shm") else hashlib.sha1(p.read_bytes()).hexdigest()
        for p in sorted(folder.iterdir())
        if p.is_file()
    }


def table_info(channels=2, rate=100.0) -> RecordingInfo:
    return RecordingInfo(
        AcquisitionSettings(step_ms=1000 / rate, points=1, channels=channels),
        StreamFormat(channels, rate, Conversion(12, -5, 5, 1)),
        DeviceInfo("test", "Test table"),
        datetime.now(timezone.utc),
    )


@pytest.fixture(scope="module")
def inputs(tmp_path_factory) -> dict[str, Path]:
    """One good file of each kind, made once: a Gyrosoft text export, an old table, a session."""
    folder = tmp_path_factory.mktemp("inputs")
    assert run("record", "--device", FAST, *QUICK, "--out", folder / "run.txt").status == 0
    assert run("record", "--device", FAST, *QUICK, "--out", folder / "run.xlsx").status == 0
    assert run("record", "--device", FAST, *QUICK, "--out", folder / "lab.gyro").status == 0
    (folder / "old.txt").write_text("Таблица\n\t0\t1\t2\nКанал 0\t0,5\t0,6\t0,7\n", encoding="cp1251")
    return {p.name: p for p in folder.iterdir()}


# --- each command × each bad-argument class ---------------------------------------------------------

CLASSES = ("zero", "negative", "nan", "inf", "subnormal", "huge", "comma decimal", "negative exponent")
# (command, argument): the value tried for each class and the exit status expected (0 = accepted).
ARGUMENTS = {
    ("record", "--seconds"): ["0", "-1", "nan", "inf", "5e-324", "1e308", "0,5", "-1e-3"],
    ("record", "--step-ms"): ["0", "-100", "nan", "inf", "1e-310", "1e308", "100,0", "-1e-3"],
    ("record", "--points"): ["0", "-10", "nan", "inf", "5e-324", "1e308", "10,5", "-1e-3"],
    ("record", "--channels"): ["0", "-2", "nan", "inf", "5e-324", "1e308", "2,0", "-1e-3"],
    ("record", "--gain"): ["0", "-1", "nan", "inf", "1e-308", "1e308", "2,5", "-1e-3"],
    ("record", "--vmin"): ["0", "-5", "nan", "-inf", "-1e-310", "-1e308", "-0,5", "-1e-3"],
    ("record", "--vmax"): ["0", "-1", "nan", "inf", "1e-310", "1e308", "2,5", "-1e-3"],
    ("export", "--from"): ["0", "-1", "nan", "inf", "5e-324", "1e308", "0,25", "-1e-3"],
    ("export", "--to"): ["0", "-1", "nan", "inf", "5e-324", "1e308", "0,25", "-1e-3"],
    ("export", "--sample-rate"): ["0", "-1", "nan", "inf", "1e-308", "1e308", "100,5", "-1e-3"],
    ("info", "--sample-rate"): ["0", "-1", "nan", "inf", "1e-308", "1e308", "100,5", "-1e-3"],
}
ACCEPTED = {
    ("record", "--seconds"): {"comma decimal"},
    ("record", "--step-ms"): {"comma decimal"},
    ("record", "--gain"): {"comma decimal"},
    ("record", "--vmin"): {"zero", "negative", "comma decimal", "negative exponent"},
    ("record", "--vmax"): {"zero", "negative", "comma decimal", "negative exponent"},
    ("export", "--from"): {"zero", "negative", "comma decimal", "negative exponent"},
    ("export", "--to"): {"huge", "comma decimal"},
    ("export", "--sample-rate"): {"comma decimal"},
    ("info", "--sample-rate"): {"comma decimal"},
}
ARGUMENT_ROWS = [
    (command, argument, kind, value, 0 if kind in ACCEPTED.get((command, argument), ()) else 2)
    for (command, argument), values in ARGUMENTS.items()
    for kind, value in zip(CLASSES, values, strict=True)
]


@pytest.mark.parametrize(("command", "argument", "kind", "value", "status"), ARGUMENT_ROWS)
def test_bad_argument_classes(inputs, tmp_path, command, argument, kind, value, status):
    if command == "record":
        base = {"--seconds": "0.5", "--step-ms": "100", "--points": "10"}
        base[argument] = value
        argv = [
            "record",
            "--device",
            FAST,
            *(x for kv in base.items() for x in kv),
            "--out",
            tmp_path / "r.txt",
        ]
        if argument not in base:
            argv += [argument, value]
    elif command == "export":
        source = inputs["old.txt"] if argument == "--sample-rate" else inputs["run.txt"]
        argv = ["export", source, tmp_path / "out.csv", argument, value]
        if argument == "--to":
            argv += ["--from", "-1"]  # so that the span is the argument's alone to judge
    else:
        argv = ["info", inputs["old.txt"], argument, value]
    result = run(*argv)
    well_behaved(result)
    assert result.status == status, result
    if status == 2:
        assert f"argument {argument}" in result.err or "argument --from/--to" in result.err, result.err
    else:
        summary = json.loads(result.out)
        assert all(
            not isinstance(v, float) or math.isfinite(v) for v in summary.values()
        )  # valid JSON: no Infinity


# --- each reader × each bad-file class --------------------------------------------------------------


def lying_channels(inputs) -> bytes:
    return replaced_line(inputs, "channels", "5")


def replaced_line(inputs, key: str, value: str) -> bytes:
    """The text export with its metadata line *key* saying *value* instead."""
    lines = inputs["run.txt"].read_text().splitlines(keepends=True)
    return "".join(
        f"# {key}: {value}\n" if line.startswith(f"# {key}: ") else line for line in lines
    ).encode()


def junk_gaps(inputs) -> bytes:
    return replaced_line(inputs, "gaps", '[{"index": "soon"}]')


def junk_events(inputs) -> bytes:
    return replaced_line(inputs, "events", "7")


def huge_dimension(inputs, tmp_path) -> bytes:
    """A Gyrosoft xlsx export of 20,000 rows whose sheet's <dimension> claims the whole sheet."""
    import zipfile

    source = tmp_path / "20k.xlsx"
    argv = ["record", "--device", FAST, "--seconds", "200", "--out", source]
    assert run(*argv).status == 0
    out = io.BytesIO()
    with zipfile.ZipFile(source) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename.startswith("xl/worksheets/sheet"):
                data = re.sub(rb"<dimension [^>]*/>", b"", data)
                data = data.replace(b"<sheetData", b'<dimension ref="A1:XFD1048576"/><sheetData', 1)
            dst.writestr(item, data)
    source.unlink()
    return out.getvalue()


def session_truncated(inputs) -> bytes:
    data = inputs["lab.gyro"].read_bytes()
    return data[: len(data) // 2]


RNG = np.random.default_rng(11)
RANDOM = RNG.integers(0, 256, 4096, dtype=np.uint8).tobytes()
# (reader, bad-file class, file name, its bytes, exit status, words on stderr). 0: read as data.
FILE_ROWS = [
    ("text table", "empty", "t.csv", lambda i, t: b"", 1, "empty file"),
    ("text table", "truncated", "t.csv", lambda i, t: b"time,a\n0,1\n0.01,2\n0.0", 1, "line 4"),
    ("text table", "random bytes", "t.csv", lambda i, t: RANDOM, 1, "t.csv"),
    ("text table", "wrong encoding", "t.csv", lambda i, t: "time;а\n0;1\n".encode("utf-16-le"), 1, "t.csv"),
    ("text table", "CR line endings", "t.csv", lambda i, t: b"time,a\r0,1\r0.1,2\r0.2,3\r", 0, ""),
    ("text table", "huge line", "t.csv", lambda i, t: b"time," + b"a" * 200_000 + b"\n0,1\n", 1, "t.csv"),
    ("text table", "huge header", "t.csv", lambda i, t: b"time," + b"c," * 70_000 + b"c\n0,1\n", 1, "t.csv"),
    ("text table", "lying header", "t.csv", lambda i, t: b"time,a,b,c\n0,1\n0.1,2\n", 1, "line 2"),
    (
        "text table",
        "valid but huge",
        "t.csv",
        lambda i, t: (
            b"time,"
            + b",".join([b"c"] * 30)
            + b"\n"
            + b"0,"
            + b",".join([b"1"] * 30)
            + b"\n0.1,"
            + b",".join([b"1"] * 30)
            + b"\n"
        ),
        1,
        "at most 8",
    ),
    ("gyrosoft text", "lying channels", "g.txt", lambda i, t: lying_channels(i), 1, "5 channels"),
    ("gyrosoft text", "junk gaps", "g.txt", lambda i, t: junk_gaps(i), 1, "gaps"),
    ("gyrosoft text", "junk events", "g.txt", lambda i, t: junk_events(i), 1, "events"),
    ("gyrosoft text", "truncated", "g.txt", lambda i, t: i["run.txt"].read_bytes()[:-7], 1, "g.txt"),
    (
        "gyrosoft text",
        "CR line endings",
        "g.txt",
        lambda i, t: i["run.txt"].read_bytes().replace(b"\n", b"\r"),
        0,
        "",
    ),
    ("xlsx", "empty", "x.xlsx", lambda i, t: b"", 1, "empty file"),
    ("xlsx", "truncated", "x.xlsx", lambda i, t: i["run.xlsx"].read_bytes()[:3000], 1, "x.xlsx"),
    ("xlsx", "random bytes", "x.xlsx", lambda i, t: b"PK\x03\x04" + RANDOM, 1, "x.xlsx"),
    ("xlsx", "lying dimension (valid but huge)", "x.xlsx", huge_dimension, 0, ""),
    ("xls", "random bytes", "x.xls", lambda i, t: b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1" + RANDOM, 1, "x.xls"),
    ("xls", "truncated", "x.xls", lambda i, t: b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1" + b"\0" * 100, 1, "x.xls"),
    ("session", "empty", "s.gyro", lambda i, t: b"", 1, "an empty file"),
    ("session", "truncated", "s.gyro", lambda i, t: session_truncated(i), 1, "not a readable Gyrosoft"),
    ("session", "random bytes", "s.gyro", lambda i, t: RANDOM, 1, "not a Gyrosoft session"),
    ("session", "another program's SQLite", "s.gyro", lambda i, t: other_sqlite(t), 1, "not a Gyrosoft"),
]


def other_sqlite(tmp_path: Path) -> bytes:
    import sqlite3

    path = tmp_path / "other.db"
    con = sqlite3.connect(path)
    con.execute("CREATE TABLE notes (text)")
    con.commit()
    con.close()
    data = path.read_bytes()
    path.unlink()
    return data


@pytest.mark.parametrize("command", ["info", "export"])
@pytest.mark.parametrize(("reader", "kind", "name", "make", "status", "words"), FILE_ROWS)
def test_bad_file_classes(inputs, tmp_path, command, reader, kind, name, make, status, words):
    folder = tmp_path / "in"
    folder.mkdir()
    path = folder / name
    path.write_bytes(make(inputs, tmp_path))
    before = folder_state(folder)
    argv = ["info", path] if command == "info" else ["export", path, tmp_path / "out.csv"]
    result = run(*argv)
    well_behaved(result)
    assert result.status == status, result
    assert words in result.err and (status == 0 or path.name in result.err), result.err
    assert folder_state(folder) == before  # a read-only command changes nothing, adds nothing
    assert (tmp_path / "out.csv").exists() == (command == "export" and status == 0)


def test_replaying_a_bad_file_says_why(tmp_path):
    path = tmp_path / "bad.txt"
    path.write_bytes(RANDOM)
    result = run("record", "--device", f"replay:{path}", "--seconds", "1", "--out", tmp_path / "r.csv")
    well_behaved(result)
    assert result.status == 1 and "bad.txt" in result.err and not (tmp_path / "r.csv").exists()


@pytest.mark.skipif(sys.platform == "win32", reason="limits the address space with POSIX setrlimit")
def test_an_xlsx_claiming_the_whole_sheet_takes_the_memory_of_its_cells(inputs, tmp_path):
    """The <dimension> is a hint: 20,000 rows claimed as A1:XFD1048576 read within 1.5 GB of
    address space (openpyxl would pad them to 16,384 columns and a million rows: 7.8 GB)."""
    path = tmp_path / "claims.xlsx"
    path.write_bytes(huge_dimension(inputs, tmp_path))
    code = (
        "import resource, sys; resource.setrlimit(resource.RLIMIT_AS, (1536 << 20, 1536 << 20)); "
        "from gyrosoft.cli import main; sys.exit(main(sys.argv[1:]))"
    )
    done = subprocess.run([sys.executable, "-c", code, "info", str(path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["samples_per_channel"] == 20_000


def test_a_session_left_by_a_crash_is_reported_interrupted_and_left_as_it_was(tmp_path):
    """info on a session whose writer was killed: the file is not changed (a read-only command
    does not recover it); the recording reads as interrupted, and the window will recover it."""
    from conftest import wait_for_rows

    path = tmp_path / "s.gyro"
    argv = [sys.executable, "-m", "gyrosoft", "record", "--device", "sim:seed=1", "--seconds", "30"]
    proc = subprocess.Popen([*argv, "--out", str(path)], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    session, _ = wait_for_rows(path, 100)
    session.close()
    proc.kill()
    proc.communicate()
    before = folder_state(tmp_path)
    result = run("info", path)
    well_behaved(result)
    assert folder_state(tmp_path) == before
    assert result.status == 0 and json.loads(result.out)["recordings"][0]["state"] == "interrupted"
    assert "interrupted" in result.err
    assert Session.open(path).recovered  # a writable open does recover it


# --- each writer × each output fault ----------------------------------------------------------------

WRITERS = (".txt", ".csv", ".xlsx", ".mat", ".gyro")


@pytest.fixture
def read_only_folder(tmp_path):
    """A folder on a read-only bind mount (root ignores permission bits); skipped where the
    system will not mount (then the logic is tested by injecting the OSError, below)."""
    source, target = tmp_path / "src", tmp_path / "ro"
    source.mkdir()
    target.mkdir()
    done = subprocess.run(["mount", "--bind", str(source), str(target)], capture_output=True)
    if done.returncode != 0:
        pytest.skip(f"cannot bind-mount here ({done.stderr.decode().strip()}); see the injected test")
    subprocess.run(["mount", "-o", "remount,bind,ro", str(target)], check=True)
    yield target
    subprocess.run(["umount", "-l", str(target)], check=True)


@pytest.fixture
def small_disk(tmp_path):
    """A 320 KiB tmpfs: a disk that fills within seconds; skipped where mounting is not allowed."""
    target = tmp_path / "small"
    target.mkdir()
    try:
        done = subprocess.run(
            ["mount", "-t", "tmpfs", "-o", "size=320k", "tmpfs", str(target)], capture_output=True
        )
    except OSError as exc:  # no mount program (Windows)
        pytest.skip(f"cannot mount a small tmpfs here ({exc}); see the injected test")
    if done.returncode != 0:
        pytest.skip(
            f"cannot mount a small tmpfs here ({done.stderr.decode().strip()}); see the injected test"
        )
    yield target
    subprocess.run(["umount", "-l", str(target)], check=True)


def no_recording(monkeypatch) -> None:
    """Make starting a recording a test failure: the output must be checked before it."""
    monkeypatch.setattr(Engine, "start", lambda self: pytest.fail("the recording started before the check"))


OUTPUT_FAULTS = {
    "missing folder": (lambda tmp, ext: tmp / "no" / "where" / f"r{ext}", "does not exist"),
    "a folder": (lambda tmp, ext: (tmp / f"d{ext}").mkdir() or tmp / f"d{ext}", "a folder, not a file"),
    "too long a name": (lambda tmp, ext: tmp / ("n" * 300 + ext), "too long"),
}


@pytest.mark.parametrize("ext", WRITERS)
@pytest.mark.parametrize("fault", list(OUTPUT_FAULTS))
@pytest.mark.parametrize("command", ["record", "export"])
def test_output_faults(inputs, tmp_path, monkeypatch, command, fault, ext):
    make, words = OUTPUT_FAULTS[fault]
    out = make(tmp_path, ext)
    if command == "record":
        no_recording(monkeypatch)
        result = run("record", "--device", FAST, *QUICK, "--out", out)
    else:
        result = run("export", inputs["run.txt"], out)
    well_behaved(result)
    assert result.status == 1 and words in result.err, result.err


@pytest.mark.parametrize("ext", WRITERS)
def test_a_read_only_folder_is_refused_before_recording(read_only_folder, monkeypatch, ext):
    no_recording(monkeypatch)
    result = run("record", "--device", FAST, *QUICK, "--out", read_only_folder / f"r{ext}")
    well_behaved(result)
    assert result.status == 1 and "read-only" in result.err, result.err


@pytest.mark.parametrize("ext", WRITERS)
@pytest.mark.parametrize("code", [errno.EROFS, errno.EACCES])
def test_a_folder_that_refuses_files_is_told_in_words(tmp_path, monkeypatch, ext, code):
    """Where no read-only mount can be made: the OSError a read-only folder gives, injected."""
    real_open = os.open

    def refusing(path, flags, *args, **kwargs):
        if str(path).startswith(str(tmp_path)) and flags & os.O_CREAT:
            raise OSError(code, os.strerror(code), str(path))
        return real_open(path, flags, *args, **kwargs)

    monkeypatch.setattr(output_check.os, "open", refusing)
    no_recording(monkeypatch)
    result = run("record", "--device", FAST, *QUICK, "--out", tmp_path / f"r{ext}")
    well_behaved(result)
    assert result.status == 1 and output_check.reason(OSError(code, "")) in result.err, result.err


@pytest.mark.parametrize("ext", [".txt", ".csv", ".xlsx", ".mat"])
def test_disk_full_while_writing_a_file(small_disk, tmp_path, ext):
    """The file does not fit: one sentence, no tracebacks from openpyxl's leftovers, nothing
    left on the disk (not even a hidden partial file)."""
    filler = small_disk / "filler"
    free = os.statvfs(small_disk).f_bavail * os.statvfs(small_disk).f_frsize
    filler.write_bytes(b"\0" * (free - (16 << 10)))  # 16 KiB left
    code = "from gyrosoft.cli import main; import sys; sys.exit(main(sys.argv[1:]))"
    done = subprocess.run(
        [sys.executable, "-c", code, "record", "--device", FAST, "--seconds", "10", "--step-ms", "100",
         "--points", "100", "--channels", "4", "--out", str(small_disk / f"r{ext}")],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert done.returncode == 1 and done.stdout == "", done
    expected = f"gyrosoft record: {small_disk / f'r{ext}'}: cannot be written: the disk is full"
    assert done.stderr.strip().splitlines() == [expected]
    assert list(small_disk.iterdir()) == [filler]


def test_disk_full_while_recording_into_a_session(small_disk):
    """The session fills the disk while recording: the run stops at the first failed commit and
    says so (no success JSON, no traceback); what was committed is kept and reads back."""
    out = small_disk / "lab.gyro"
    done = subprocess.run(
        [sys.executable, "-m", "gyrosoft", "record", "--device", "sim:seed=2", "--seconds", "60",
         "--step-ms", "100", "--points", "2500", "--channels", "4", "--out", str(out)],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert done.returncode == 1 and done.stdout == "", done
    [line] = done.stderr.strip().splitlines()
    assert line.startswith("gyrosoft record: lab.gyro: the disk is full") and "kept in the file" in line
    kept = int(re.search(r"the ([\d,]+) samples per channel", line)[1].replace(",", ""))
    session = Session.open(out, read_only=True)
    [summary] = session.recordings()
    assert summary.n_samples == kept > 0
    rec = session.recording(summary.id)
    assert np.array_equal(rec.rows(0, kept)[0], np.arange(kept))
    assert rec.state in ("complete", "interrupted") and "write error" in (
        rec.end.reason if rec.end else "write error"
    )


def test_disk_full_while_exporting_into_a_session(small_disk, tmp_path):
    session = Session.create(tmp_path / "big.gyro")
    session.add_table("Big", table_info(4), np.arange(200_000), ramp(0, 200_000, 4))
    session.close()
    result = run("export", tmp_path / "big.gyro", small_disk / "copy.gyro")
    well_behaved(result)
    assert result.status == 1 and "full" in result.err, result.err


@pytest.mark.parametrize("ext", [".txt", ".xlsx"])
def test_disk_full_injected(tmp_path, monkeypatch, ext, inputs):
    """Where no small disk can be mounted: the writer's OSError(ENOSPC), injected."""
    from gyrosoft.storage import export as export_module

    def full(reader, path, options):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(export_module, "writers", lambda: {ext: full})
    result = run("export", inputs["run.txt"], tmp_path / f"out{ext}")
    well_behaved(result)
    assert result.status == 1 and "the disk is full" in result.err


# --- each signal during record and export -----------------------------------------------------------


def handlers_installed(pid: int, sig: int) -> bool:
    """Whether process *pid* catches *sig* yet (Linux: the SigCgt mask in /proc)."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    mask = int(next(line.split()[1] for line in status.splitlines() if line.startswith("SigCgt")), 16)
    return bool(mask >> (sig - 1) & 1)


def start_and_signal(argv: list[str], name: str, ready) -> subprocess.CompletedProcess:
    proc = subprocess.Popen(
        [sys.executable, "-m", "gyrosoft", *argv], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    deadline = time.monotonic() + 30
    while not ready(proc) and time.monotonic() < deadline:
        time.sleep(0.02)
    # The handlers are in place before the first sample: let some arrive (the simulator releases
    # 100 a second), else a run ended at once has rightly recorded nothing.
    time.sleep(1.0)
    send(proc, name)
    out, err = proc.communicate(timeout=60)
    return subprocess.CompletedProcess(argv, proc.returncode, out, err)


SIGNALS = ["SIGINT", "SIGTERM", "SIGHUP", "SIGKILL"]


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="needs Linux /proc to see the handlers")
@pytest.mark.parametrize("name", SIGNALS)
def test_a_signal_during_record_writes_what_was_recorded(tmp_path, name):
    out = tmp_path / "run.txt"
    argv = ["record", "--device", "sim:seed=1", "--seconds", "60", "--out", str(out)]
    # Once SIGTERM is caught the run's handlers are in place (SIGINT is caught from the start).
    done = start_and_signal(argv, name, lambda p: handlers_installed(p.pid, signal.SIGTERM))
    if name == "SIGKILL":  # nothing can catch it: the text file is lost, nothing else is left
        assert done.returncode == KILLED and sorted(tmp_path.iterdir()) == []
        return
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    reason = "stopped by the user" if name == "SIGINT" else f"stopped by {name}"
    assert summary["stop_reason"] == reason and summary["samples_per_channel"] > 0
    assert f"# stop_reason: {reason}" in out.read_text()


@pytest.fixture(scope="module")
def big_session(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("big") / "big.gyro"
    session = Session.create(path)
    session.add_table("Big", table_info(4), np.arange(1_000_000), ramp(0, 1_000_000, 4))
    session.close()
    return path


@pytest.mark.parametrize(
    "name", [pytest.param(name, marks=[] if name == "SIGKILL" else [POSIX_SIGNALS]) for name in SIGNALS]
)
def test_a_signal_during_export_leaves_nothing_half_written(big_session, tmp_path, name):
    out = tmp_path / "big.csv"  # a text writer streams: its partial file appears at once
    argv = ["export", str(big_session), str(out)]
    done = start_and_signal(argv, name, lambda p: any(".partial" in f.name for f in tmp_path.iterdir()))
    assert not out.exists()
    if name == "SIGKILL":
        assert done.returncode == KILLED
        [left] = tmp_path.iterdir()  # the killed export's partial file…
        result = run("export", big_session, tmp_path / "small.csv", "--to", "0.01")
        assert result.status == 0 and not left.exists()  # …removed by the next export there
        return
    assert done.returncode == 1 and done.stdout == "" and "Traceback" not in done.stderr
    [line] = done.stderr.strip().splitlines()
    assert line.startswith("gyrosoft export: ") and "not written" in line
    assert list(tmp_path.iterdir()) == []


def test_a_partial_file_being_written_is_never_removed(tmp_path, inputs):
    """Cleaning leftovers takes only those nobody writes: one held by a live export stays."""
    from gyrosoft.storage.atomic import atomic_output

    with atomic_output(tmp_path / "live.txt") as live:
        live.write_text("in progress")
        assert run("export", inputs["run.txt"], tmp_path / "other.csv").status == 0
        assert live.exists()
    assert (tmp_path / "live.txt").read_text() == "in progress"


# --- each link fault --------------------------------------------------------------------------------


def test_a_port_of_garbage_ends_the_run_with_a_reason(board, tmp_path):
    """A port whose far end streams random bytes and never a valid frame (a board at the wrong
    baud rate), answering nothing."""
    noise = board(commands=False, streaming_from_open=True, fmt="noise")
    result = run(
        "record",
        "--device",
        f"serial:{noise.link}?silence_s=1",
        "--seconds",
        "3",
        "--out",
        tmp_path / "r.txt",
    )
    well_behaved(result)
    assert result.status == 1
    assert (
        "bytes arrive but no valid frame in 1 s" in result.err and "wrong baud rate or format?" in result.err
    )


def test_a_silent_port_ends_the_run_with_a_reason(board, tmp_path):
    silent = board(commands=False)  # answers nothing, sends nothing
    result = run(
        "record",
        "--device",
        f"serial:{silent.link}?silence_s=1",
        "--seconds",
        "3",
        "--out",
        tmp_path / "r.txt",
    )
    well_behaved(result)
    assert result.status == 1 and "No data from" in result.err and "for 1 s" in result.err


@pytest.fixture
def board(tmp_path):
    boards = []

    def make(**kwargs):
        device = EmulatedDevice(tmp_path, **kwargs)
        boards.append(device)
        return device

    yield make
    for device in boards:
        device.close()


def record_on_board(
    board, spec_options: str, seconds: float, fault
) -> tuple[subprocess.CompletedProcess, Path]:
    """``gyrosoft record`` from an emulated board in a process of its own; *fault(board)* is
    applied once samples flow."""
    out = board.folder / "run.txt"
    argv = [sys.executable, "-m", "gyrosoft", "record", "--device", f"serial:{board.link}{spec_options}",
            "--seconds", str(seconds), "--step-ms", "500", "--points", "1000", "--out", str(out)]  # fmt: skip
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 30
    while board.samples_sent() < 2000 and time.monotonic() < deadline:
        time.sleep(0.02)
    fault(board)
    stdout, stderr = proc.communicate(timeout=60)
    return subprocess.CompletedProcess(argv, proc.returncode, stdout, stderr), out


def test_unplugged_without_reconnect_keeps_what_was_recorded(board):
    done, out = record_on_board(board(), "", 30, lambda b: b.unplug())
    assert done.returncode == 1 and "Lost the connection" in done.stderr and "Traceback" not in done.stderr
    summary = json.loads(done.stdout)
    assert summary["samples_per_channel"] > 0 and out.exists()


def test_unplugged_for_good_with_reconnect_is_bounded_by_the_length_and_says_it_waits(board):
    """reconnect=1 to a port that never comes back: --seconds still ends the run; the wait is
    said on stderr; the samples that never came count as lost, in the JSON and the file alike."""
    done, out = record_on_board(board(), "?reconnect=1", 4, lambda b: b.unplug())
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    lines = done.stderr.strip().splitlines()
    assert any("reconnecting" in line for line in lines), lines
    assert "not back by the end of the recording length (4 s)" in lines[-1]
    summary = json.loads(done.stdout)
    assert summary["samples_per_channel"] + summary["samples_lost"] == 4 * 2000
    meta = {
        line[2:].split(": ", 1)[0]: line[2:].split(": ", 1)[1]
        for line in out.read_text().splitlines()
        if line.startswith("# ")
    }
    assert (
        json.loads(meta["counters"])["samples_lost"] == summary["samples_lost"] == int(meta["samples_lost"])
    )


def test_unplugged_and_back_with_reconnect_agrees_on_the_samples_lost(board):
    def unplug_and_back(b):
        b.unplug()
        time.sleep(0.5)
        b.plug_in()

    done, out = record_on_board(board(), "?reconnect=1", 4, unplug_and_back)
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    meta = {
        line[2:].split(": ", 1)[0]: line[2:].split(": ", 1)[1]
        for line in out.read_text().splitlines()
        if line.startswith("# ")
    }
    counters = json.loads(meta["counters"])
    assert summary["samples_lost"] > 0
    assert counters["samples_lost"] == summary["samples_lost"] == int(meta["samples_lost"])


# --- sessions: creation race, and copies of recordings still being written ---------------------------


def test_four_recorders_started_at_once_on_a_new_session_are_all_kept(tmp_path):
    out = tmp_path / "new.gyro"
    argv = [sys.executable, "-m", "gyrosoft", "record", "--device", FAST, *QUICK, "--out", str(out)]
    procs = [
        subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for _ in range(4)
    ]
    results = [p.communicate(timeout=60) for p in procs]
    assert [p.returncode for p in procs] == [0] * 4, results
    session = Session.open(out, read_only=True)
    assert len(session.recordings()) == 4
    # Nothing else is left: no half-made session, no lock (SQLite may keep its -wal and -shm).
    assert {f.name for f in tmp_path.iterdir()} <= {"new.gyro", "new.gyro-wal", "new.gyro-shm"}


def test_a_copy_of_a_recording_still_being_written_is_labelled_partial(tmp_path):
    source = tmp_path / "live.gyro"
    proc = subprocess.Popen(
        [sys.executable, "-m", "gyrosoft", "record", "--device", "sim:seed=1", "--seconds", "30",
         "--out", str(source)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        from conftest import wait_for_rows

        session, _ = wait_for_rows(source, 100)
        session.close()
        result = run("export", source, tmp_path / "copy.gyro", "--recording", "1")
        assert result.status == 0, result
        copy = Session.open(tmp_path / "copy.gyro", read_only=True)
        [summary] = copy.recordings()
        assert summary.state == "partial"
        assert copy.recording(summary.id).end.reason == "still recording when copied"
    finally:
        stop_recorder(proc, 60)
