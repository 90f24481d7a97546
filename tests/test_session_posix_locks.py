"""A session this process has open keeps SQLite's POSIX locks when the program looks at it again.

On POSIX, closing any descriptor of a file drops every lock this process holds on it, SQLite's
among them (SQLite's "How To Corrupt An SQLite Database File", 2.2). Another program that then
closes the session takes itself for the last user, and deletes the write-ahead log this process
still writes into: what is committed after that is lost. Nothing but SQLite may open the file,
then: not the check before a write, not the check that a file is a session."""

from __future__ import annotations

import os
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest

from gyrosoft.storage.output_check import check_output
from gyrosoft.storage.session import Session

pytestmark = pytest.mark.skipif(os.name == "nt", reason="Windows' locks belong to a handle, not a process")


def another_program_reads_and_closes(path: Path) -> None:
    code = (
        "import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); c.execute('SELECT 1 FROM session'); c.close()"
    )
    subprocess.run([sys.executable, "-c", code, str(path)], check=True, timeout=60)


@pytest.mark.parametrize(
    "look",
    [
        pytest.param(check_output, id="the check before a write (record, Save As, a new session)"),
        pytest.param(lambda path: Session.create(path).close(), id="creating it again"),
        pytest.param(
            lambda path: Session.open(path, read_only=True).close(), id="a read-only look (the report)"
        ),
    ],
)
def test_a_second_look_at_an_open_session_keeps_its_write_ahead_log(tmp_path, look):
    path = tmp_path / "open.gyro"
    session = Session.create(path)
    session.con.execute("INSERT INTO session (key, value) VALUES ('before', '1')")
    assert Path(f"{path}-wal").exists()
    look(path)
    another_program_reads_and_closes(path)
    assert Path(f"{path}-wal").exists(), "another program deleted the log this one writes into"
    session.con.execute("INSERT INTO session (key, value) VALUES ('after', '1')")
    fresh = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        keys = {key for (key,) in fresh.execute("SELECT key FROM session")}
    finally:
        fresh.close()
    session.close()
    assert {"before", "after"} <= keys
