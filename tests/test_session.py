"""The session file: every sample safe on disk, readable while written, recovered after a kill."""

from __future__ import annotations

import json
import shutil
import sqlite3
import subprocess
import sys
from datetime import datetime
from pathlib import Path

import numpy as np
import pytest
from conftest import wait_for_rows
from fakes import ScriptedDevice, ramp
from processes import stop_recorder

from gyrosoft.acquisition.device import Block, EndOfStream, Event
from gyrosoft.acquisition.engine import Engine, State
from gyrosoft.acquisition.recording import Gap
from gyrosoft.acquisition.sim_model import BenchModel, SimParams
from gyrosoft.acquisition.simulator import SimulatorDevice
from gyrosoft.bench import specific_force
from gyrosoft.settings import AcquisitionSettings
from gyrosoft.storage import session_schema
from gyrosoft.storage.session import Session, SessionError
from gyrosoft.storage.session_writer import lock_path


def record_into(session, device, settings, name=None):
    writer = session.new_recording(name)
    engine = Engine(device, settings, writer)
    engine.start()
    assert engine.wait(60)
    return writer, engine


def test_a_recording_in_the_session_equals_what_the_device_sent(tmp_path):
    session = Session.create(tmp_path / "s.gyro")
    settings = AcquisitionSettings(step_ms=500, points=5000, channels=3, length_s=30)  # 300 k rows
    _, engine = record_into(session, SimulatorDevice(SimParams(seed=8, pace="fast")), settings)
    assert engine.state is State.FINISHED
    [summary] = session.recordings()
    assert (summary.name, summary.state, summary.n_samples) == ("Recording 1", "complete", 300_000)
    rec = session.recording(summary.id)
    index, codes = rec.rows(0, rec.n_samples)
    model = BenchModel(SimParams(seed=8), 3, settings.sample_rate_hz, 8)
    expected = rec.conversion.to_codes(model.volts(0, 300_000, specific_force(0, 0)))
    assert np.array_equal(index, np.arange(300_000)) and np.array_equal(codes, expected)
    assert rec.info.device.identification["seed"] == 8 and rec.info.settings == settings
    assert rec.events == [Event(0, "head", {"h_deg": 0.0, "delta_deg": 0.0})]
    assert rec.end.reason == "recording length reached" and rec.counters["samples_recorded"] == 300_000
    walls = [w for (w,) in session.con.execute("SELECT first_wall_utc FROM chunks ORDER BY first_row")]
    assert all(w is not None for w in walls) and walls == sorted(walls)
    assert walls[0] >= rec.info.started_utc.timestamp() - 1
    chunks = session.con.execute("SELECT COUNT(*) FROM chunks").fetchone()[0]
    assert chunks == -(-300_000 // session_schema.CHUNK_ROWS)  # full chunks, not slivers


def test_gaps_events_and_segments_are_kept(tmp_path):
    session = Session.create(tmp_path / "s.gyro")
    blocks = [
        Block(0, ramp(0, 100), events=(Event(0, "head", {"h_deg": 0.0, "delta_deg": 90.0}),)),
        Block(130, ramp(130, 70)),
        EndOfStream(),
    ]
    record_into(session, ScriptedDevice(blocks), AcquisitionSettings())
    rec = session.recording(session.recordings()[0].id)
    index, codes = rec.rows(0, rec.n_samples)
    assert index.tolist() == list(range(100)) + list(range(130, 200))
    assert np.array_equal(codes[:, 0], index % 4096)
    assert rec.gaps == [Gap(100, 30)] and rec.samples_lost == 30
    assert rec.events == [Event(0, "head", {"h_deg": 0.0, "delta_deg": 90.0})]
    runs = rec.envelope(0, 200, 1000)
    assert [r.index[[0, -1]].tolist() for r in runs] == [[0, 99], [130, 199]]


def test_the_overview_holds_every_extreme(tmp_path):
    session = Session.create(tmp_path / "s.gyro")
    rng = np.random.default_rng(4)
    codes = rng.integers(100, 4000, (400_000, 2)).astype(np.uint16)
    codes[123_457] = (0, 4095)
    blocks = [Block(i, codes[i : i + 50_000]) for i in range(0, 400_000, 50_000)] + [EndOfStream()]
    record_into(session, ScriptedDevice(blocks), AcquisitionSettings())
    rec = session.recording(session.recordings()[0].id)
    runs = rec.envelope(0, 400_000, 800)
    assert len(runs) == 1 and runs[0].index.size <= 4 * 800 + 20
    assert runs[0].codes.min(0).tolist() == [0, codes[:, 1].min()]
    assert runs[0].codes.max(0).tolist() == [codes[:, 0].max(), 4095]
    zoom = rec.envelope(123_000, 124_000, 1000)  # short: from the samples themselves
    assert zoom[0].index.size == 1000 and zoom[0].codes[457].tolist() == [0, 4095]


def test_rename_notes_and_delete(tmp_path):
    session = Session.create(tmp_path / "s.gyro")
    for _ in range(2):
        record_into(session, ScriptedDevice([Block(0, ramp(0, 10)), EndOfStream()]), AcquisitionSettings())
    first, second = (s.id for s in session.recordings())
    session.update(
        first, name="Position 1", operator="Ivanenko", sensor_serial="AT-1104 №117", notes="δ = 0°"
    )
    with pytest.raises(ValueError, match="name"):
        session.update(first, name="  ")
    session.delete(second)
    again = Session.open(tmp_path / "s.gyro")
    [summary] = again.recordings()
    assert (summary.name, summary.operator, summary.sensor_serial, summary.notes) == (
        "Position 1",
        "Ivanenko",
        "AT-1104 №117",
        "δ = 0°",
    )
    assert again.find("Position 1") == first and again.find("1") == first
    with pytest.raises(SessionError, match="no recording 'x'"):
        again.find("x")
    assert (
        again.con.execute("SELECT COUNT(*) FROM chunks WHERE recording_id = ?", (second,)).fetchone()[0] == 0
    )


@pytest.mark.parametrize(
    ("content", "message"), [(b"", "not a Gyrosoft session"), (b"hello", "not a Gyrosoft session")]
)
def test_a_file_that_is_not_a_session_is_refused(tmp_path, content, message):
    path = tmp_path / "bad.gyro"
    path.write_bytes(content * 1000)
    with pytest.raises(SessionError, match=message):
        Session.open(path)


def test_a_missing_session_is_named(tmp_path):
    with pytest.raises(SessionError, match="no such session file"):
        Session.open(tmp_path / "none.gyro")


def test_save_as_copies_everything(tmp_path):
    session = Session.create(tmp_path / "a.gyro")
    record_into(session, ScriptedDevice([Block(0, ramp(0, 1000)), EndOfStream()]), AcquisitionSettings())
    session.save_as(tmp_path / "b.gyro")
    copy = Session.open(tmp_path / "b.gyro")
    rec = copy.recording(copy.recordings()[0].id)
    assert np.array_equal(rec.rows(0, 1000)[1], ramp(0, 1000))
    with pytest.raises(SessionError, match="own file"):
        session.save_as(tmp_path / "a.gyro")


RECORD_1KHZ = ("record", "--step-ms", "100", "--points", "100")


def gyrosoft(*args):
    return subprocess.Popen(
        [sys.executable, "-m", "gyrosoft", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE
    )


def test_a_session_can_be_read_while_it_is_being_written(tmp_path):
    path = tmp_path / "live.gyro"
    proc = gyrosoft(*RECORD_1KHZ, "--device", "sim:seed=2", "--seconds", "20", "--out", str(path))
    try:
        session, summary = wait_for_rows(path, 1000)
        assert summary.state == "recording"  # its writer is alive: not taken for a crash
        rec = session.recording(summary.id)
        first = rec.n_samples
        index, _ = rec.rows(0, first)
        assert np.array_equal(index, np.arange(first)) and rec.end is None
        later, _ = wait_for_rows(path, first + 1000)
        assert later.recordings()[0].n_samples > first
    finally:
        stop_recorder(proc, 60)
    assert proc.returncode == 0
    assert Session.open(path).recordings()[0].state == "complete"


def test_a_killed_recording_is_recovered_bit_identical_to_what_the_device_sent(tmp_path):
    path = tmp_path / "killed.gyro"
    rate = 1000.0
    proc = gyrosoft(
        *RECORD_1KHZ, "--device", "sim:seed=77", "--seconds", "60", "--channels", "2", "--out", str(path)
    )
    session, summary = wait_for_rows(path, 2500)
    started = datetime.fromisoformat(session.recording(summary.id).info.started_utc.isoformat())
    session.close()
    proc.kill()  # SIGKILL; TerminateProcess on Windows
    killed_at = datetime.now(started.tzinfo)
    proc.communicate(timeout=10)
    reopened = Session.open(path)
    assert reopened.recovered == [summary.id]
    [after] = reopened.recordings()
    assert after.state == "recovered"
    rec = reopened.recording(after.id)
    n = rec.n_samples
    due = (killed_at - started).total_seconds() * rate
    assert n >= due - 1.0 * rate - 250  # at most the last second lost (plus the device's 10 ms blocks)
    index, codes = rec.rows(0, n)
    model = BenchModel(SimParams(seed=77), 2, rate, 77)
    expected = rec.conversion.to_codes(model.volts(0, n, specific_force(0, 0)))
    assert np.array_equal(index, np.arange(n)) and np.array_equal(codes, expected)
    assert "recovered" in rec.end.reason
    info = subprocess.run(
        [sys.executable, "-m", "gyrosoft", "info", str(path)], capture_output=True, text=True
    )
    assert json.loads(info.stdout)["recordings"][0]["samples_per_channel"] == n


def test_save_as_over_an_old_session_leaves_nothing_of_it(tmp_path):
    old = tmp_path / "target.gyro"
    previous = Session.create(old)
    for _ in range(3):
        record_into(previous, ScriptedDevice([Block(0, ramp(0, 5)), EndOfStream()]), AcquisitionSettings())
    shutil.copy(old, tmp_path / "keep.gyro")  # its pages, and a -wal as a crash would leave it
    wal = Path(f"{old}-wal")
    wal.write_bytes(Path(f"{old}-wal").read_bytes() if wal.exists() else b"")
    session = Session.create(tmp_path / "new.gyro")
    record_into(session, ScriptedDevice([Block(0, ramp(0, 7)), EndOfStream()]), AcquisitionSettings())
    session.save_as(old)
    copy = Session.open(old)
    assert [s.n_samples for s in copy.recordings()] == [7]


def test_save_as_refuses_a_session_someone_is_recording_into(tmp_path):
    target = tmp_path / "busy.gyro"
    busy = Session.create(target)
    writer = busy.new_recording()
    engine = Engine(SimulatorDevice(SimParams(seed=1)), AcquisitionSettings(), writer)
    engine.start()
    try:
        while writer.recording_id is None:
            engine.wait(0.01)
        with pytest.raises(SessionError, match="recording into it"):
            Session.create(tmp_path / "other.gyro").save_as(target)
    finally:
        engine.stop(2)


def test_a_writer_that_cannot_finish_still_ends_the_run(tmp_path, monkeypatch):
    from gyrosoft.storage import session_writer

    session = Session.create(tmp_path / "s.gyro")
    writer = session.new_recording()

    def broken(self, end=None):
        if end is not None:
            raise sqlite3.OperationalError("disk I/O error")
        return original(self, end)

    original = session_writer.SessionWriter.commit
    monkeypatch.setattr(session_writer.SessionWriter, "commit", broken)
    engine = Engine(ScriptedDevice([Block(0, ramp(0, 10)), EndOfStream()]), AcquisitionSettings(), writer)
    engine.start()
    assert engine.wait(10)
    message = engine.status().message
    assert engine.state is State.FAILED and message.startswith(
        "write error: s.gyro: the disk could not be written"
    )
    assert not lock_path(session.path, writer.recording_id).exists()  # the lock was let go


def test_names_stay_unique_after_a_delete(tmp_path):
    session = Session.create(tmp_path / "s.gyro")
    for _ in range(3):
        record_into(session, ScriptedDevice([Block(0, ramp(0, 5)), EndOfStream()]), AcquisitionSettings())
    session.delete(session.recordings()[0].id)
    assert session.next_name() == "Recording 4"


def test_a_recording_copied_between_sessions_keeps_its_events_and_words(tmp_path, capsys):
    from gyrosoft.cli import main

    source = tmp_path / "a.gyro"
    session = Session.create(source)
    blocks = [
        Block(0, ramp(0, 100), events=(Event(0, "head", {"h_deg": 0.0, "delta_deg": 90.0}),)),
        EndOfStream(),
    ]
    record_into(session, ScriptedDevice(blocks), AcquisitionSettings())
    rid = session.recordings()[0].id
    session.update(rid, name="Position 3", operator="Lysenko", notes="δ = 90°")
    session.close()
    assert main(["export", str(source), str(tmp_path / "b.gyro")]) == 0
    copy = Session.open(tmp_path / "b.gyro")
    [summary] = copy.recordings()
    assert (summary.name, summary.operator, summary.notes) == ("Position 3", "Lysenko", "δ = 90°")
    assert copy.recording(summary.id).events == [Event(0, "head", {"h_deg": 0.0, "delta_deg": 90.0})]
    assert copy.recording(summary.id).end.reason == "end of the device's data"


def test_an_sqlite_file_of_another_program_is_refused_untouched(tmp_path):
    other = tmp_path / "theirs.gyro"
    con = sqlite3.connect(other)
    con.execute("CREATE TABLE t (x)")
    con.commit()
    con.close()
    before = other.read_bytes()
    for opener in (Session.open, Session.create):
        with pytest.raises(SessionError, match="not a Gyrosoft session"):
            opener(other)
    assert other.read_bytes() == before and not Path(f"{other}-wal").exists()


def test_a_worker_thread_lists_the_recordings_and_reads_them(tmp_path):
    """Analysis jobs run in worker threads: listing the session there must not trip SQLite's
    one-connection-per-thread rule."""
    import threading

    session = Session.create(tmp_path / "s.gyro")
    settings = AcquisitionSettings(step_ms=100, points=10, channels=1, length_s=1)
    record_into(session, SimulatorDevice(SimParams(seed=2, pace="fast")), settings, name="h 0°, δ 0°")
    seen = []
    worker = threading.Thread(
        target=lambda: seen.extend((s.name, session.recording(s.id).n_samples) for s in session.recordings())
    )
    worker.start()
    worker.join()
    assert seen == [("h 0°, δ 0°", 100)]


def _steps_to_read(chunks: int, r0: int) -> tuple[int, np.ndarray]:
    """SQLite's virtual-machine steps to read one row at *r0* of a recording of *chunks* chunks of
    100 rows (counted by a progress handler: a measure of work, not of time)."""
    con = sqlite3.connect(":memory:")
    con.executescript(session_schema.SCHEMA)
    con.execute("PRAGMA foreign_keys = OFF")  # chunks alone, without their recording
    rows = [
        (1, k * 100, k * 100, 100, np.full((100, 1), k, "<u2").tobytes(), b"", b"") for k in range(chunks)
    ]
    con.executemany(
        "INSERT INTO chunks (recording_id, first_row, first_index, n, data, ov_index, ov_values)"
        " VALUES (?, ?, ?, ?, ?, ?, ?)",
        rows,
    )
    steps = [0]
    con.set_progress_handler(lambda: steps.__setitem__(0, steps[0] + 1), 10)
    index, values = session_schema.read_rows(con, 1, r0, r0 + 1, np.uint16)
    assert index.tolist() == [r0] and values.tolist() == [[r0 // 100]]
    return steps[0], values


def test_reading_a_row_costs_the_same_however_long_the_recording():
    """The chunk holding a row is found through the primary key: reading the last row of ten
    times as many chunks takes about the same work (it once visited every chunk before it, and
    a binary search made of such reads — the live statistics at a cursor the display buffer no
    longer holds — grew with the recording)."""
    short, _ = _steps_to_read(1_000, 99_950)
    long, _ = _steps_to_read(10_000, 999_950)
    assert long <= 2 * short + 10
