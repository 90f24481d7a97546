"""Noise results kept in the session: written (also from a worker thread), read back whole, and
what happens when the file does not take them or holds one this version cannot read."""

from __future__ import annotations

import json
import threading

import pytest
from sim_plans import record_plan

from gyrosoft.storage.analyses import add_analysis, analyses
from gyrosoft.storage.session import Session, SessionError
from gyrosoft.studies.noise import NoiseParams, run
from gyrosoft.studies.noise_store import NOISE, save_noise, stored_noise


@pytest.fixture
def session_path(tmp_path):
    path = tmp_path / "noise.gyro"
    record_plan(path, [(0.0, 0.0)], seconds=20.0)
    return path


def test_a_noise_result_is_kept_whole_and_read_back(session_path):
    session = Session.open(session_path)
    (summary,) = session.recordings()
    result = run(session.recording(summary.id), 0, (2.0, 18.0), NoiseParams(allan_taus="dense"))
    kept = save_noise(session, result, "Position 1 · 2–18 s")
    session.close()

    again = Session.open(session_path)
    (item,) = stored_noise(again)
    assert item.stored.id == kept and item.stored.kind == NOISE and item.stored.name == "Position 1 · 2–18 s"
    assert item.stored.recording_ids == (summary.id,)
    assert item.stored.parameters == {
        "channel": 0,
        "span_s": [2.0, 18.0],
        "params": json.loads(json.dumps(result.params.to_json())),
    }
    assert item.result.to_json() == result.to_json() == item.stored.result
    assert item.result.allan.taus == "dense" and item.result.best == result.best
    # It stands after its recording is deleted.
    again.delete(summary.id)
    assert stored_noise(again)[0].result.to_json() == result.to_json()


def test_a_result_can_be_written_from_a_worker_thread(session_path):
    session = Session.open(session_path)
    result = run(session.recording(session.recordings()[0].id), 0, params=NoiseParams(spectra=False))
    kept: list[int] = []
    worker = threading.Thread(target=lambda: kept.append(save_noise(session, result, "from a job")))
    worker.start()
    worker.join()
    assert [a.id for a in analyses(session, NOISE)] == kept


def test_a_session_that_takes_nothing_is_said_to_by_name(session_path):
    writable = Session.open(session_path)
    result = run(writable.recording(writable.recordings()[0].id), 0, params=NoiseParams(spectra=False))
    writable.close()
    read_only = Session.open(session_path, read_only=True)
    with pytest.raises(SessionError, match=r"noise\.gyro: the result could not be stored"):
        save_noise(read_only, result, "nowhere")


def test_a_stored_result_this_version_cannot_read_is_listed_without_a_result(session_path):
    session = Session.open(session_path)
    add_analysis(session, NOISE, "from elsewhere", [], {}, {"format": "something else"})
    add_analysis(session, NOISE, "cut short", [], {}, {"format": "gyrosoft-noise-result", "fs_Hz": 100.0})
    items = stored_noise(session)
    assert [i.stored.name for i in items] == ["from elsewhere", "cut short"]
    assert [i.result for i in items] == [None, None]
