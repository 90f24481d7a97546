"""The tab's jobs: a study's cancellation as the job runner's, and its failures as one sentence."""

from __future__ import annotations

from gyrosoft.analysis.calibration.common import CalibrationError
from gyrosoft.studies.progress import Cancelled
from gyrosoft.ui.jobs import JobCancelled, Work, plain_message
from gyrosoft.ui.tabs.calibration.texts import translated


def describe(exc: BaseException) -> str:
    """A job's failure as one sentence: the core's message translated."""
    if isinstance(exc, CalibrationError):
        return translated(exc.message)
    return plain_message(exc)


def cancellable(work: Work) -> Work:
    """A study's work as a job's: its Cancelled becomes the job runner's JobCancelled."""

    def job(progress, cancelled):
        try:
            return work(progress, cancelled)
        except Cancelled:
            raise JobCancelled from None

    return job
