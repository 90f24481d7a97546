"""The report's noise and Allan sections against the noise tab: the noise terms' lines on the
plot, a term that was not found read nowhere, and the figures in the channel's unit (g)."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from noise_recordings import with_gaps

from gyrosoft.analysis.noise.allan import NoiseTerm, allan_deviation, term_line
from gyrosoft.analysis.noise.stats import Units
from gyrosoft.report import sections
from gyrosoft.report.document import Figure, Paragraph, Table, english
from gyrosoft.report.sources import TaskResult
from gyrosoft.studies.noise import NoiseParams
from gyrosoft.studies.noise import run as run_noise

SCALE_V_PER_G = 0.5


def white(seed: int = 3, n: int = 20_000) -> np.ndarray:
    return np.random.default_rng(seed).normal(0.0, 1e-3, n)


def noise_json(units: Units | None) -> dict:
    """A noise result as the noise tab stores it: 60 s of white noise at 100 S/s."""
    rec = with_gaps([(0, 2.5 + white(7, 6000)[:, None])])
    return run_noise(rec, 0, params=NoiseParams(units=units)).to_json(curves=True)


def allan_section(j: dict):
    section = sections.allan(english, j)
    figure = next(b for b in section.blocks if isinstance(b, Figure))
    table = next(b for b in section.blocks if isinstance(b, Table))
    return section, figure, table


def test_a_term_the_curve_does_not_show_has_no_tau_it_was_read_at():
    a = allan_deviation([white()], 100.0)
    arw = a.term("acceleration_random_walk")
    assert math.isnan(arw.value) and math.isnan(arw.read_at_tau_s)  # white noise: no +1/2 slope
    assert a.term("vrw").read_at_tau_s == 1.0  # found: read at τ = 1 s
    assert a.to_json()["noise_terms"][3]["read_at_tau_s"] is None


def test_the_report_terms_table_gives_a_tau_only_for_terms_found():
    j = allan_deviation([white()], 100.0).to_json()
    stored_before = [dict(t) for t in j["noise_terms"]]
    stored_before[3]["read_at_tau_s"] = 3.0  # as results stored before this fix say it
    for terms in (j["noise_terms"], stored_before):
        _, _, table = allan_section({**j, "noise_terms": terms})
        rows = {r[0]: r for r in table.rows}
        tau = table.header.index("read at τ, s")
        assert rows["acceleration random walk"][1] == "—" and rows["acceleration random walk"][tau] == "—"
        vrw = next(t for t in terms if t["key"] == "vrw")
        assert rows["velocity random walk"][1] == sections.num(vrw["value"], 4) != "—"
        assert rows["velocity random walk"][tau] == "1"


def test_the_allan_figure_draws_each_found_terms_line_with_a_legend():
    j = allan_deviation([white()], 100.0).to_json()
    _, figure, _ = allan_section(j)
    found = [t for t in j["noise_terms"] if t["value"] is not None]
    assert {t["key"] for t in found} >= {"vrw", "bias_instability"}
    dashed = re.findall(r'<polyline [^>]*stroke="(#[0-9a-f]+)" stroke-dasharray', figure.svg)
    assert sorted(dashed) == sorted(sections.TERM_COLOURS[t["key"]] for t in found)
    legend = re.findall(r"<text [^>]*>([^<]*)</text>", figure.svg)
    for t in found:
        name = sections.term_name(english, t)
        assert any(text.startswith(name) and sections.num(t["value"], 4) in text for text in legend), name
    assert not any(text.startswith("acceleration random walk") for text in legend)  # not found: no line


def test_the_vrw_line_has_slope_minus_one_half():
    j = allan_deviation([white()], 100.0).to_json()
    vrw = NoiseTerm.from_json(next(t for t in j["noise_terms"] if t["key"] == "vrw"))
    t, s = term_line(vrw, np.asarray(j["tau_s"]))
    assert np.polyfit(np.log(t), np.log(s), 1)[0] == pytest.approx(-0.5)
    assert s[0] == pytest.approx(vrw.value / math.sqrt(t[0]))


def test_the_noise_sections_are_in_g_when_the_channel_is():
    j = noise_json(Units(SCALE_V_PER_G))
    stats = sections.statistics(english, TaskResult(j, "stored", "noise"))
    table = next(b for b in stats.blocks if isinstance(b, Table))
    assert table.header == ("Quantity", "Value", "Unit", "In g")
    rows = {r[0]: r for r in table.rows}
    assert rows["standard deviation"][3] == sections.num(j["std"] / SCALE_V_PER_G, 5)
    assert rows["mean"][3] == sections.num(j["mean"] / SCALE_V_PER_G, 7)
    notes = [b.text for b in stats.blocks if isinstance(b, Paragraph)]
    assert any("K = 0.5 V/g" in t and "no bias removed" in t for t in notes)  # the conversion stated

    _, _, terms = allan_section(j)
    assert terms.header[3] == "In g"
    rows = {r[0]: r for r in terms.rows}
    vrw = next(t for t in j["noise_terms"] if t["key"] == "vrw")
    # as the noise tab's "in g" column: the value over K, in the g version of its unit
    assert rows["velocity random walk"][3] == f"{sections.num(vrw['value'] / SCALE_V_PER_G, 4)} g·√s"
    assert sections.num(vrw["in_units"]["g·√s"], 4) in rows["velocity random walk"][3]
    assert rows["acceleration random walk"][3] == "—"


def test_the_noise_sections_stay_in_volts_without_a_unit():
    j = noise_json(None)
    stats = sections.statistics(english, TaskResult(j, "stored", "noise"))
    table = next(b for b in stats.blocks if isinstance(b, Table))
    assert table.header == ("Quantity", "Value", "Unit")
    assert not any("V/g" in b.text for b in stats.blocks if isinstance(b, Paragraph))
    _, _, terms = allan_section(j)
    assert "In g" not in terms.header
