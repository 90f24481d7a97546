"""Real-time pacing for devices that make their own samples (the simulator, file replay).

Sample k is due at start + k/rate on the monotonic clock. The schedule is absolute, so sleep
errors never accumulate into drift: a late wake-up just releases more samples at once.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

MIN_LATENCY_S = 0.01  # release samples in blocks of at least ~10 ms …
MAX_BLOCK_S = 0.2  # … and at most 200 ms, so that a late reader catches up in steps


class Pacer:
    def __init__(
        self,
        rate_hz: float,
        clock: Callable[[], float] = time.monotonic,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        self.rate = rate_hz
        self._clock, self._sleep = clock, sleep
        self._t0 = clock()
        self._min_n = max(1, math.ceil(rate_hz * MIN_LATENCY_S))
        self._max_n = max(self._min_n, math.ceil(rate_hz * MAX_BLOCK_S))

    def due(self, released: int, timeout_s: float) -> int:
        """Sleep until enough samples are due (or *timeout_s* passes); how many to release."""
        deadline = self._clock() + timeout_s
        while True:
            now = self._clock()
            due = self._due_at(now) - released
            if due >= self._min_n:
                return min(due, self._max_n)
            ready_at = self._t0 + (released + self._min_n) / self.rate
            if ready_at > deadline:
                if now < deadline:
                    self._sleep(deadline - now)
                due = self._due_at(self._clock()) - released
                return max(0, min(due, self._max_n))
            self._sleep(max(0.0, ready_at - now))

    def _due_at(self, now: float) -> int:
        # A hair of tolerance: waking exactly at a sample's time must count that sample, or a
        # rounding error (0.29999… · 100 = 29.999…) would have the loop sleep zero seconds forever.
        return math.floor((now - self._t0) * self.rate + 1e-6)
