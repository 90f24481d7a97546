"""SVG pictures written from plot data."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

from gyrosoft.storage.svg_figure import Axis, Curve, Panel, figure_svg

SVG = "{http://www.w3.org/2000/svg}"


def panel(**changes):
    base = dict(
        left=50.0,
        top=10.0,
        width=200.0,
        height=100.0,
        x=Axis(0.0, 10.0, [(0.0, "0"), (5.0, "5"), (10.0, "10")], "Time (s)"),
        y=Axis(-1.0, 1.0, [(-1.0, "-1"), (0.0, "0"), (1.0, "1")], "Channel 0 (V)"),
        curves=[Curve(np.array([0.0, 5.0, 10.0]), np.array([-1.0, 1.0, 0.0]), "#1f77b4")],
    )
    return Panel(**{**base, **changes})


def test_data_maps_onto_the_panel_and_is_clipped_to_it():
    root = ET.fromstring(figure_svg(300, 150, [panel()], "Test & title"))
    assert root.get("width") == "300" and root.find(f"{SVG}title").text == "Test & title"
    clip = root.find(f"{SVG}clipPath/{SVG}rect")
    assert (clip.get("x"), clip.get("y"), clip.get("width"), clip.get("height")) == (
        "50.00",
        "10.00",
        "200.00",
        "100.00",
    )
    curves = [p for p in root.iter(f"{SVG}polyline") if p.get("stroke") == "#1f77b4"]
    assert len(curves) == 1
    assert curves[0].get("points") == "50.00,110.00 150.00,10.00 250.00,60.00"
    texts = [t.text for t in root.iter(f"{SVG}text")]
    assert {"0", "5", "10", "-1", "1", "Time (s)", "Channel 0 (V)"} <= set(texts)


def test_a_gap_breaks_the_line():
    x = np.array([0.0, 1.0, np.nan, 3.0, 4.0])
    root = ET.fromstring(figure_svg(300, 150, [panel(curves=[Curve(x, np.zeros(5), "red")])]))
    lines = [p.get("points") for p in root.iter(f"{SVG}polyline") if p.get("stroke") == "red"]
    assert len(lines) == 2


@pytest.mark.parametrize("count", [1, 3])
def test_each_panel_gets_its_own_clip(count):
    root = ET.fromstring(figure_svg(300, 500, [panel(top=10.0 + 150 * i) for i in range(count)]))
    assert len(root.findall(f"{SVG}clipPath")) == count
    assert len({g.get("clip-path") for g in root.iter(f"{SVG}g") if g.get("clip-path")}) == count


def test_measured_points_are_dots_without_a_line():
    points = Curve(
        np.array([0.0, 5.0, np.nan]), np.array([-1.0, 1.0, 0.0]), "green", line=False, markers=True
    )
    root = ET.fromstring(figure_svg(300, 150, [panel(curves=[points])]))
    assert not [p for p in root.iter(f"{SVG}polyline") if p.get("stroke") == "green"]
    dots = [(c.get("cx"), c.get("cy")) for c in root.iter(f"{SVG}circle") if c.get("fill") == "green"]
    assert dots == [("50.00", "110.00"), ("150.00", "10.00")]
