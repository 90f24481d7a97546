"""The live plots repaint only what changed: the part of the view right of the first changed
point, nothing when no point changed, and the picture left on screen equals a full repaint."""

from __future__ import annotations

import numpy as np
import pytest

from gyrosoft.acquisition.adc import Conversion
from gyrosoft.acquisition.ring import RingBuffer
from gyrosoft.channels import default_channels
from gyrosoft.ui import plots as plots_module
from gyrosoft.ui.plots import LivePlots

RATE = 1000.0


@pytest.fixture
def live(qtbot, monkeypatch):
    """Plots of a ring being written, with every curve repaint noted (its left edge, or None
    for the whole view)."""
    updates: list[float | None] = []
    real = plots_module.ViewCurve.update

    def spy(self, *args):
        updates.append(self._repaint_from)
        real(self, *args)

    monkeypatch.setattr(plots_module.ViewCurve, "update", spy)
    ring = RingBuffer(1 << 16, 2)
    plots = LivePlots()
    qtbot.addWidget(plots)
    plots.resize(800, 400)
    plots.set_channels(default_channels("sim", 2))
    plots.set_source(ring, RATE, Conversion(bits=12, vmin=-5.0, vmax=5.0, gain=1.0), 2)
    plots.show()
    qtbot.waitExposed(plots)
    return plots, ring, updates


def on_screen(plots):
    """What the window shows now (its backing store), not a fresh rendering."""
    return plots.screen().grabWindow(plots.winId()).toImage()


def test_a_frame_repaints_from_the_first_changed_point_and_the_picture_stays_right(qtbot, live):
    plots, ring, updates = live
    rng = np.random.default_rng(3)
    n = 0
    for _ in range(60):
        block = (2048 + rng.normal(0, 30, size=(37, 2))).astype(np.uint16)
        ring.write(n, block)
        n += 37
        plots.redraw()
        qtbot.wait(1)
    partial = [u for u in updates if u is not None]
    assert len(partial) > len(updates) / 2  # most frames repaint a strip only
    x0, x1 = plots.plots[0].getViewBox().viewRange()[0]
    assert all(x0 < u < x1 for u in partial)
    left_as_drawn = on_screen(plots)
    plots.viewport().update()  # everything painted afresh
    qtbot.wait(20)
    assert on_screen(plots) == left_as_drawn


def test_a_frame_that_changes_no_point_repaints_nothing(qtbot, live):
    plots, ring, updates = live
    ring.write(0, np.full((500, 2), 2048, np.uint16))
    plots.redraw()
    before = len(updates)
    plots._drawn_key = None  # draw again although nothing was written
    plots.redraw()
    assert len(updates) == before


def test_the_first_change_is_found_with_gaps_and_growth():
    first = plots_module._first_change
    x = np.array([0.0, 1.0, np.nan, 3.0])
    y = np.array([5.0, 6.0, np.nan, 7.0])
    assert first(None, None, x, y) == 0
    assert first(x, y, x.copy(), y.copy()) is None  # NaNs (gaps) compare equal
    assert first(x[:3], y[:3], x, y) == 3  # grown: from the first new point
    changed = y.copy()
    changed[3] = 8.0
    assert first(x, y, x, changed) == 3
    assert first(x, y, x[:2], y[:2]) == 2  # shortened
