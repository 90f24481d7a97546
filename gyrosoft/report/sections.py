"""The report's sections, each a pure function of one task's result JSON (see docs/cli.md).

Every English string here is marked for translation in the context ``Report`` and passed
through the translator the caller gives, so the report is in the reader's language.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from gyrosoft.analysis.noise.allan import NoiseTerm, term_line
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.report.document import Paragraph, Section, Table, Translate
from gyrosoft.report.plots import Series, plot
from gyrosoft.report.sources import ReportData, TaskResult
from gyrosoft.report.units import quantity, unit

CONTEXT = "Report"  # for translate() at run time; each mark spells it out, as lupdate reads only literals
Json = dict[str, Any]

VERDICTS = {
    "pass": QT_TRANSLATE_NOOP("Report", "pass"),
    "fail": QT_TRANSLATE_NOOP("Report", "fail"),
    "inconclusive": QT_TRANSLATE_NOOP("Report", "inconclusive"),
}

NOISE_TERMS = {  # the Allan deviation's noise terms by key: their JSON "name" is English
    "quantisation": QT_TRANSLATE_NOOP("Report", "quantisation noise"),
    "vrw": QT_TRANSLATE_NOOP("Report", "velocity random walk"),
    "bias_instability": QT_TRANSLATE_NOOP("Report", "bias instability"),
    "acceleration_random_walk": QT_TRANSLATE_NOOP("Report", "acceleration random walk"),
}


#: The noise terms' lines over the Allan deviation, in the noise tab's colours.
TERM_COLOURS = {
    "quantisation": "#9467bd",
    "vrw": "#d62728",
    "bias_instability": "#2ca02c",
    "acceleration_random_walk": "#ff7f0e",
}


def in_g(j: Json) -> tuple[float, float] | None:
    """(scale factor V/g, local g m/s²) the noise result converted with — the channel's unit in g,
    from the channel table or an applied calibration, as the noise tab had it — or None (volts)."""
    units = j.get("units") or j.get("allan_units")
    if not isinstance(units, dict):
        return None
    k, g = units.get("scale_v_per_g"), units.get("local_g_m_s2")
    if num(k) == "—" or k == 0 or num(g) == "—":
        return None
    return float(k), float(g)


def conversion_note(tr: Translate, j: Json) -> Paragraph | None:
    """The sentence that says how the noise sections' figures in g were obtained."""
    units = in_g(j)
    if units is None:
        return None
    return Paragraph(
        tr(
            QT_TRANSLATE_NOOP(
                "Report",
                "The figures are also given in g: the volts divided by K = {0} V/g "
                "(local g = {1} m/s², no bias removed); the plots are in volts.",
            )
        ).format(num(units[0], 6), num(units[1], 6))
    )


def term_name(tr: Translate, term: Json) -> str:
    """A noise term's name in the reader's language (a term this report does not know: as stored)."""
    key = term.get("key")
    return tr(NOISE_TERMS[key]) if key in NOISE_TERMS else term["name"]


def num(value: Any, digits: int = 5) -> str:
    """A number for a table: *digits* significant figures, "—" where there is none."""
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
        return "—"
    return f"{value:.{digits}g}"


def pm(value: Any, std: Any, digits: int = 5) -> str:
    return num(value, digits) if num(std) == "—" else f"{num(value, digits)} ± {num(std, 2)}"


def verdict(tr: Translate, value: str | None) -> str:
    return tr(VERDICTS[value]) if value in VERDICTS else "—"


def _origin(tr: Translate, task: TaskResult) -> Paragraph:
    if task.origin == "stored":
        return Paragraph(
            tr(QT_TRANSLATE_NOOP("Report", "As stored in the session: “{0}”.")).format(task.name)
        )
    return Paragraph(
        tr(QT_TRANSLATE_NOOP("Report", "Computed from the session's recordings for this report."))
    )


def note_text(tr: Translate, note: Any, context: str = "Noise") -> str:
    """A note a result carries, in the reader's language: a stored message (its context, marked
    text and parameters, see gyrosoft.i18n.Message.to_json) translated and filled in; a bare
    English sentence (a result stored before its notes kept their messages) as it is."""
    if isinstance(note, str):
        return note
    if not isinstance(note, dict) or not isinstance(note.get("text"), str):
        return ""
    context = note.get("context", context)
    params = {
        k: note_text(tr, v, context) if isinstance(v, dict) and "text" in v else v
        for k, v in (note.get("params") or {}).items()
    }
    text = tr(note["text"], context)
    try:
        return text.format(**params) if params else text
    except (KeyError, IndexError, ValueError):  # a translation that lost a field: the English
        return str(note.get("message", ""))


def _notes(tr: Translate, j: Json | list) -> list[Paragraph]:
    """The notes of result *j* (its translatable messages where it has them), or of a list."""
    notes = j if isinstance(j, list) else j.get("note_messages") or j.get("notes", [])
    texts = [note_text(tr, n) for n in notes]
    return [Paragraph(tr(QT_TRANSLATE_NOOP("Report", "Note: {0}")).format(t)) for t in texts if t]


def factory(tr: Translate, task: TaskResult) -> Section:
    j = task.json
    rows = [
        *((f"U{i}", pm(j.get(f"U{i}_V"), j.get(f"U{i}_std_V")), unit(tr, "V")) for i in range(1, 5)),
        ("Ku", pm(j.get("Ku_V_per_g"), j.get("Ku_std_V_per_g")), unit(tr, "V/g")),
        ("Ki", pm(j.get("Ki_A_per_g"), j.get("Ki_std_A_per_g")), unit(tr, "A/g")),
        ("U0", pm(j.get("U0_V"), j.get("U0_std_V")), unit(tr, "V")),
        ("A0", pm(j.get("A0_mg"), j.get("A0_std_mg")), unit(tr, "mg")),
        ("H1", pm(j.get("H1_percent"), j.get("H1_std_percent")), "%"),
        ("H2", pm(j.get("H2_percent"), j.get("H2_std_percent")), "%"),
    ]
    head = (
        tr(QT_TRANSLATE_NOOP("Report", "Quantity")),
        tr(QT_TRANSLATE_NOOP("Report", "Value")),
        tr(QT_TRANSLATE_NOOP("Report", "Unit")),
    )
    limits = (
        (tr(QT_TRANSLATE_NOOP("Report", "Scale factor Ki, 1 mA/g ± 15 %")), j.get("scale_verdict")),
        (tr(QT_TRANSLATE_NOOP("Report", "Null signal |A0| ≤ 20·10⁻³ g")), j.get("bias_verdict")),
        (tr(QT_TRANSLATE_NOOP("Report", "Nonlinearity |H| ≤ 0.1 %")), j.get("nonlinearity_verdict")),
    )
    check = (tr(QT_TRANSLATE_NOOP("Report", "Datasheet limit")), tr(QT_TRANSLATE_NOOP("Report", "Verdict")))
    return Section(
        tr(QT_TRANSLATE_NOOP("Report", "Factory method")),
        (
            _origin(tr, task),
            Paragraph(
                tr(
                    QT_TRANSLATE_NOOP(
                        "Report",
                        "Positions 1–4: h = 0°; δ = 0°, 180°, 90°, 270°; readings per position: {0}.",
                    )
                ).format(", ".join(map(str, j.get("readings_per_position", []))))
            ),
            Table(tr(QT_TRANSLATE_NOOP("Report", "Factory method: results")), head, tuple(rows)),
            Table(
                tr(QT_TRANSLATE_NOOP("Report", "Factory method: against the datasheet")),
                check,
                tuple((name, verdict(tr, v)) for name, v in limits),
            ),
            *_notes(tr, j),
        ),
    )


def static(tr: Translate, task: TaskResult) -> Section:
    j = task.json
    head = (
        tr(QT_TRANSLATE_NOOP("Report", "Quantity")),
        tr(QT_TRANSLATE_NOOP("Report", "Value")),
        tr(QT_TRANSLATE_NOOP("Report", "Unit")),
    )
    rows = (
        ("K0", pm(j.get("K0_V"), j.get("K0_std_V")), unit(tr, "V")),
        ("K1", pm(j.get("K1_V_per_g"), j.get("K1_std_V_per_g")), unit(tr, "V/g")),
        (tr(QT_TRANSLATE_NOOP("Report", "bias")), pm(j.get("bias_mg"), j.get("bias_std_mg")), unit(tr, "mg")),
        ("K2", pm(j.get("K2_V_per_g2"), j.get("K2_std_V_per_g2")), unit(tr, "V/g²")),
        (tr(QT_TRANSLATE_NOOP("Report", "nonlinearity")), num(j.get("nonlinearity_percent")), "%"),
        (tr(QT_TRANSLATE_NOOP("Report", "residual std")), num(j.get("residual_std_V")), unit(tr, "V")),
        (tr(QT_TRANSLATE_NOOP("Report", "hysteresis")), num(j.get("hysteresis_percent")), "%"),
    )
    res = j.get("residuals", [])
    a = np.array([r["input_g"] for r in res], float)
    u = np.array([r["U_V"] for r in res], float)
    blocks: list = [
        _origin(tr, task),
        Table(tr(QT_TRANSLATE_NOOP("Report", "Static characteristic: the line U = K0 + K1·a")), head, rows),
    ]
    if res:
        line_a = np.linspace(a.min(), a.max(), 50)
        k0, k1 = j.get("K0_V") or 0.0, j.get("K1_V_per_g") or 0.0
        blocks.append(
            plot(
                tr(QT_TRANSLATE_NOOP("Report", "Static characteristic U(a)")),
                [
                    Series(tr(QT_TRANSLATE_NOOP("Report", "measured")), a, u, line=False, markers=True),
                    Series(tr(QT_TRANSLATE_NOOP("Report", "fitted line")), line_a, k0 + k1 * line_a),
                ],
                tr(QT_TRANSLATE_NOOP("Report", "input a, g")),
                tr(QT_TRANSLATE_NOOP("Report", "output U, V")),
            )
        )
        blocks.append(
            plot(
                tr(QT_TRANSLATE_NOOP("Report", "Static characteristic: residuals from the line")),
                [Series("", a, [r["residual_V"] * 1e3 for r in res], line=False, markers=True)],
                tr(QT_TRANSLATE_NOOP("Report", "input a, g")),
                tr(QT_TRANSLATE_NOOP("Report", "residual, mV")),
            )
        )
    blocks += _notes(tr, j)
    return Section(tr(QT_TRANSLATE_NOOP("Report", "Static characteristic")), tuple(blocks))


def statistics(tr: Translate, task: TaskResult) -> Section:
    j = task.json
    head = (
        tr(QT_TRANSLATE_NOOP("Report", "Quantity")),
        tr(QT_TRANSLATE_NOOP("Report", "Value")),
        tr(QT_TRANSLATE_NOOP("Report", "Unit")),
    )
    units = in_g(j)

    def volts(key: str, digits: int) -> tuple[str, ...]:
        row = (num(j.get(key), digits), unit(tr, "V"))
        if units is None:
            return row
        value = j.get(key)
        return (*row, num(value / units[0], digits) if num(value) != "—" else "—")

    rows = [
        (tr(QT_TRANSLATE_NOOP("Report", "samples")), str(j.get("samples", "")), ""),
        (tr(QT_TRANSLATE_NOOP("Report", "sample rate")), num(j.get("fs_Hz")), unit(tr, "Hz")),
        (tr(QT_TRANSLATE_NOOP("Report", "mean")), *volts("mean", 7)),
        (tr(QT_TRANSLATE_NOOP("Report", "standard deviation")), *volts("std", 5)),
        (tr(QT_TRANSLATE_NOOP("Report", "RMS instability")), *volts("rms_instability", 5)),
        (tr(QT_TRANSLATE_NOOP("Report", "minimum")), *volts("min", 7)),
        (tr(QT_TRANSLATE_NOOP("Report", "maximum")), *volts("max", 7)),
    ]
    normality = j.get("normality")
    if normality:
        rows.append(
            (tr(QT_TRANSLATE_NOOP("Report", "normality test p-value")), num(normality["p_value"], 3), "")
        )
    if units is not None:
        head = (*head, tr(QT_TRANSLATE_NOOP("Report", "In g")))
        rows = [r if len(r) == len(head) else (*r, "") for r in rows]
    text = tr(
        QT_TRANSLATE_NOOP(
            "Report", "Recording “{0}”, channel {1}: {2} samples at {3} Hz, {4} lost, {5} segment(s)."
        )
    ).format(
        j["recording"], j["channel"], j["samples_in_span"], num(j["fs_Hz"]), j["samples_lost"], j["segments"]
    )
    return Section(
        tr(QT_TRANSLATE_NOOP("Report", "Statistics")),
        tuple(
            b
            for b in (
                _origin(tr, task),
                Paragraph(text),
                conversion_note(tr, j),
                Table(tr(QT_TRANSLATE_NOOP("Report", "Statistics of the signal")), head, tuple(rows)),
            )
            if b is not None
        ),
    )


def histogram(tr: Translate, j: Json) -> Section | None:
    h = j.get("histogram")
    if not h or not h.get("counts"):
        return None
    edges = np.asarray(h["edges_v"], float) * 1e3
    centres = (edges[:-1] + edges[1:]) / 2
    steps_x = np.repeat(edges, 2)[1:-1]
    steps_y = np.repeat(np.asarray(h["density_per_v"], float), 2)
    return Section(
        tr(QT_TRANSLATE_NOOP("Report", "Histogram")),
        (
            plot(
                tr(QT_TRANSLATE_NOOP("Report", "Histogram of the error and the normal density")),
                [
                    Series(tr(QT_TRANSLATE_NOOP("Report", "measured")), steps_x, steps_y),
                    Series(tr(QT_TRANSLATE_NOOP("Report", "normal")), centres, h["normal_density_per_v"]),
                ],
                tr(QT_TRANSLATE_NOOP("Report", "signal − mean, mV")),
                tr(QT_TRANSLATE_NOOP("Report", "density, 1/V")),
            ),
        ),
    )


def _acf_series(j: Json) -> tuple[np.ndarray, np.ndarray] | None:
    acf = j.get("acf") or {}
    if "biased_V2" not in acf:
        return None
    y = np.asarray(acf["biased_V2"], float)
    return np.arange(y.size) * acf["lag_step_s"], y


def acf(tr: Translate, j: Json) -> Section | None:
    series = _acf_series(j)
    if series is None:
        return None
    return Section(
        tr(QT_TRANSLATE_NOOP("Report", "Autocorrelation function")),
        (
            plot(
                tr(QT_TRANSLATE_NOOP("Report", "Autocorrelation function (biased estimate)")),
                [Series("", series[0], series[1] * 1e6)],
                tr(QT_TRANSLATE_NOOP("Report", "lag, s")),
                tr(QT_TRANSLATE_NOOP("Report", "R(τ), mV²")),
            ),
        ),
    )


def psd(tr: Translate, j: Json) -> Section | None:
    p = j.get("psd") or {}
    if "frequency_Hz" not in p:
        return None
    f, s = np.asarray(p["frequency_Hz"], float), np.asarray(p["psd_V2_per_Hz"], float)
    text = tr(
        QT_TRANSLATE_NOOP(
            "Report",
            "Welch's estimate: {0}-sample {1} frames, {2} % overlap, {3} frames; area / variance = {4}.",
        )
    ).format(
        p["segment_samples"],
        p["window"],
        num(100 * p["overlap"], 3),
        p["frames"],
        num(p["parseval_ratio"], 4),
    )
    return Section(
        tr(QT_TRANSLATE_NOOP("Report", "Power spectral density")),
        (
            Paragraph(text),
            plot(
                tr(QT_TRANSLATE_NOOP("Report", "Power spectral density (Welch)")),
                [Series("", f[1:], s[1:])],
                tr(QT_TRANSLATE_NOOP("Report", "frequency, Hz")),
                tr(QT_TRANSLATE_NOOP("Report", "PSD, V²/Hz")),
                x_log=True,
                y_log=True,
            ),
        ),
    )


def models(tr: Translate, j: Json) -> Section | None:
    fitted = j.get("models") or []
    if not fitted:
        return None
    head = (
        tr(QT_TRANSLATE_NOOP("Report", "Model")),
        "AIC",
        tr(QT_TRANSLATE_NOOP("Report", "Parameters")),
        tr(QT_TRANSLATE_NOOP("Report", "Best")),
    )
    rows = tuple(
        (
            m["name"],
            num(m.get("aic"), 5),
            ", ".join(f"{k} = {pm(v, (m.get('stderr') or {}).get(k), 4)}" for k, v in m["params"].items()),
            "✓" if m["name"] == j.get("best") else "",
        )
        for m in fitted
    )
    return Section(
        tr(QT_TRANSLATE_NOOP("Report", "Fitted correlation models")),
        (
            Table(tr(QT_TRANSLATE_NOOP("Report", "The manual's models fitted to the PSD")), head, rows),
            Paragraph(tr(QT_TRANSLATE_NOOP("Report", "Chosen model: {0}.")).format(j.get("best") or "—")),
        ),
    )


def shaping(tr: Translate, j: Json, data: ReportData) -> Section | None:
    f = j.get("shaping_filter")
    if not f:
        return None
    blocks: list = [
        Paragraph(
            tr(QT_TRANSLATE_NOOP("Report", "Shaping filter of the model {0}: {1}")).format(
                f["model"], note_text(tr, f.get("equation_message") or f["equation"])
            )
        )
    ]
    if f.get("problem"):
        blocks += _notes(tr, [f["problem"]])
    sim, measured = data.simulated, _acf_series(j)
    if sim is not None and measured is not None:
        blocks.append(
            plot(
                tr(
                    QT_TRANSLATE_NOOP(
                        "Report", "Autocorrelation: measured and simulated by the shaping filter"
                    )
                ),
                [
                    Series(tr(QT_TRANSLATE_NOOP("Report", "measured")), measured[0], measured[1] * 1e6),
                    Series(tr(QT_TRANSLATE_NOOP("Report", "simulated")), sim.acf_lag_s, sim.acf_v2 * 1e6),
                ],
                tr(QT_TRANSLATE_NOOP("Report", "lag, s")),
                tr(QT_TRANSLATE_NOOP("Report", "R(τ), mV²")),
            )
        )
        p = j["psd"]
        blocks.append(
            plot(
                tr(QT_TRANSLATE_NOOP("Report", "PSD: measured and simulated by the shaping filter")),
                [
                    Series(
                        tr(QT_TRANSLATE_NOOP("Report", "measured")),
                        p["frequency_Hz"][1:],
                        p["psd_V2_per_Hz"][1:],
                    ),
                    Series(
                        tr(QT_TRANSLATE_NOOP("Report", "simulated")), sim.psd_f_hz[1:], sim.psd_v2_per_hz[1:]
                    ),
                ],
                tr(QT_TRANSLATE_NOOP("Report", "frequency, Hz")),
                tr(QT_TRANSLATE_NOOP("Report", "PSD, V²/Hz")),
                x_log=True,
                y_log=True,
            )
        )
    return Section(tr(QT_TRANSLATE_NOOP("Report", "Shaping filter and simulated noise")), tuple(blocks))


def _term_lines(tr: Translate, j: Json, tau: np.ndarray) -> list[Series]:
    """The found noise terms' lines (slope −1, −1/2, 0, +1/2) as the noise tab draws them, each
    named in the legend with its value."""
    out = []
    for t in j.get("noise_terms", []):
        try:
            term = NoiseTerm.from_json(t)
        except (KeyError, TypeError, ValueError):  # a term this report cannot read: not drawn
            continue
        line = term_line(term, tau)
        if line is None:
            continue
        relation = "≤" if term.upper_bound else "="
        label = f"{term_name(tr, t)} {relation} {num(term.value, 4)} {unit(tr, term.unit)}"
        out.append(Series(label, *line, colour=TERM_COLOURS.get(term.key), dash=True))
    return out


def allan(tr: Translate, j: Json) -> Section | None:
    if not j.get("tau_s"):
        return None
    tau = j["tau_s"]
    figure = plot(
        tr(QT_TRANSLATE_NOOP("Report", "Overlapping Allan deviation with its confidence interval")),
        [
            Series(tr(QT_TRANSLATE_NOOP("Report", "Allan deviation")), tau, j["adev"], markers=True),
            Series(tr(QT_TRANSLATE_NOOP("Report", "interval, low")), tau, j["adev_low"], colour="#9ecae1"),
            Series(tr(QT_TRANSLATE_NOOP("Report", "interval, high")), tau, j["adev_high"], colour="#9ecae1"),
            *_term_lines(tr, j, np.asarray(tau, float)),
        ],
        tr(QT_TRANSLATE_NOOP("Report", "τ, s")),
        tr(QT_TRANSLATE_NOOP("Report", "σ(τ), V")),
        x_log=True,
        y_log=True,
        legend_at="below",
    )
    units = in_g(j)
    head = (
        tr(QT_TRANSLATE_NOOP("Report", "Noise term")),
        tr(QT_TRANSLATE_NOOP("Report", "Value")),
        tr(QT_TRANSLATE_NOOP("Report", "Unit")),
        *((tr(QT_TRANSLATE_NOOP("Report", "In g")),) if units else ()),
        tr(QT_TRANSLATE_NOOP("Report", "read at τ, s")),
    )

    def row(t: Json) -> tuple[str, ...]:
        found = num(t.get("value")) != "—"
        in_unit = ()
        if units is not None:
            in_unit = (
                (quantity(tr, num(t["value"] / units[0], 4), t["unit"].replace("V", "g", 1)),)
                if found
                else ("—",)
            )
        return (
            term_name(tr, t)
            + (" (" + tr(QT_TRANSLATE_NOOP("Report", "upper bound")) + ")" if t.get("upper_bound") else ""),
            num(t.get("value"), 4),
            unit(tr, t["unit"]),
            *in_unit,
            # a term not found was read nowhere (a result stored before said its nominal τ)
            num(t.get("read_at_tau_s"), 3) if found else "—",
        )

    blocks = [
        figure,
        conversion_note(tr, j),
        Table(
            tr(QT_TRANSLATE_NOOP("Report", "Noise terms read from the Allan deviation")),
            head,
            tuple(row(t) for t in j.get("noise_terms", [])),
        ),
    ]
    return Section(
        tr(QT_TRANSLATE_NOOP("Report", "Allan deviation")), tuple(b for b in blocks if b is not None)
    )


def least_squares(tr: Translate, task: TaskResult) -> Section:
    j = task.json
    head = (
        tr(QT_TRANSLATE_NOOP("Report", "Parameter")),
        tr(QT_TRANSLATE_NOOP("Report", "Value")),
        tr(QT_TRANSLATE_NOOP("Report", "Unit")),
        tr(QT_TRANSLATE_NOOP("Report", "Estimable")),
    )
    yes, no = tr(QT_TRANSLATE_NOOP("Report", "yes")), tr(QT_TRANSLATE_NOOP("Report", "no"))
    rows = tuple(
        (
            name,
            pm(p.get("value"), p.get("std"), 6),
            unit(tr, p.get("unit", "")),
            yes if p.get("estimable") else no,
        )
        for name, p in (j.get("parameters") or {}).items()
    )
    text = tr(
        QT_TRANSLATE_NOOP(
            "Report", "{0} positions; rank {1} of {2} columns; condition number {3}; residual RMS {4} V."
        )
    ).format(
        j.get("positions"),
        j.get("rank"),
        j.get("columns"),
        num(j.get("condition_number"), 4),
        num(j.get("residual_rms_V"), 3),
    )
    blocks: list = [
        _origin(tr, task),
        Paragraph(text),
        Table(tr(QT_TRANSLATE_NOOP("Report", "Least squares: estimates")), head, rows),
    ]
    confounded = j.get("confounded") or []
    if confounded:
        groups = "; ".join(", ".join(g) for g in confounded)
        blocks.append(
            Paragraph(
                tr(
                    QT_TRANSLATE_NOOP("Report", "Not identifiable apart (they enter only together): {0}.")
                ).format(groups)
            )
        )
    for c in j.get("combinations") or []:
        blocks.append(
            Paragraph(
                tr(QT_TRANSLATE_NOOP("Report", "Estimable combination {0} = {1} {2}.")).format(
                    c["name"], pm(c.get("value"), c.get("std")), unit(tr, c.get("unit", ""))
                )
            )
        )
    terms = j.get("identifiable_terms") or []
    blocks.append(
        Paragraph(
            tr(QT_TRANSLATE_NOOP("Report", "Terms this plan would also identify: {0}.")).format(
                ", ".join(terms) or "—"
            )
        )
    )
    res = j.get("residuals") or []
    if res:
        blocks.append(
            plot(
                tr(QT_TRANSLATE_NOOP("Report", "Least squares: residuals by position")),
                [Series("", np.arange(1, len(res) + 1), [r["residual_V"] * 1e3 for r in res], markers=True)],
                tr(QT_TRANSLATE_NOOP("Report", "position")),
                tr(QT_TRANSLATE_NOOP("Report", "residual, mV")),
            )
        )
    blocks += _notes(tr, j)
    return Section(tr(QT_TRANSLATE_NOOP("Report", "Least squares and identifiability")), tuple(blocks))


def bandwidth(tr: Translate, task: TaskResult) -> Section:
    j = task.json
    pts = j.get("points") or []
    head = (
        tr(QT_TRANSLATE_NOOP("Report", "Frequency, Hz")),
        tr(QT_TRANSLATE_NOOP("Report", "Amplitude, V")),
        tr(QT_TRANSLATE_NOOP("Report", "Ratio")),
        unit(tr, "dB"),
    )
    rows = tuple(
        (
            num(p["f_Hz"]),
            pm(p["amplitude_V"], p.get("amplitude_std_V")),
            num(p["ratio"], 4),
            num(p["ratio_dB"], 3),
        )
        for p in pts
    )
    text = tr(
        QT_TRANSLATE_NOOP(
            "Report",
            "−3 dB frequency: {0} Hz (reference {1} Hz); the datasheet asks for at least {2} Hz: {3}.",
        )
    ).format(
        num(j.get("f3dB_Hz"), 4),
        num(j.get("reference_Hz")),
        num(j.get("required_Hz")),
        verdict(tr, j.get("verdict")),
    )
    return Section(
        tr(QT_TRANSLATE_NOOP("Report", "Bandwidth")),
        (
            _origin(tr, task),
            Paragraph(text, j.get("verdict")),
            Table(tr(QT_TRANSLATE_NOOP("Report", "Amplitude at each generator frequency")), head, rows),
            plot(
                tr(QT_TRANSLATE_NOOP("Report", "Amplitude-frequency response")),
                [Series("", [p["f_Hz"] for p in pts], [p["ratio_dB"] for p in pts], markers=True)],
                tr(QT_TRANSLATE_NOOP("Report", "frequency, Hz")),
                tr(QT_TRANSLATE_NOOP("Report", "ratio, dB")),
                x_log=True,
            ),
            *_notes(tr, j),
        ),
    )


def conversion(tr: Translate, data: ReportData) -> Section | None:
    """The main figures in acceleration: V divided by the scale factor, g times the local g."""
    k, g = data.scale_v_per_g, data.bench.local_g_mps2
    if not k:
        return None
    rows = []

    def volts(label: str, value: Any, volts_unit: str) -> None:
        if isinstance(value, (int, float)):
            rows.append(
                (
                    label,
                    quantity(tr, num(value, 4), volts_unit),
                    quantity(tr, num(value / k * 1e3, 4), "m" + volts_unit.replace("V", "g")),
                    quantity(tr, num(value / k * g, 4), volts_unit.replace("V", "m/s²")),
                )
            )

    for task in (data.factory, data.static):
        if task is not None:
            key = "A0" if task is data.factory else "bias"
            value = task.json.get(f"{key}_g")
            if isinstance(value, (int, float)):
                rows.append(
                    (
                        tr(QT_TRANSLATE_NOOP("Report", "null signal {0}")).format(
                            key if key == "A0" else tr(QT_TRANSLATE_NOOP("Report", "bias"))
                        ),
                        "",
                        quantity(tr, num(value * 1e3, 4), "mg"),
                        quantity(tr, num(value * g, 4), "m/s²"),
                    )
                )
    if data.noise is not None:
        j = data.noise.json
        volts(tr(QT_TRANSLATE_NOOP("Report", "noise standard deviation")), j.get("std"), "V")
        for t in j.get("noise_terms", []):
            if t.get("value") is not None:
                volts(term_name(tr, t), t["value"], t["unit"])
    head = (
        tr(QT_TRANSLATE_NOOP("Report", "Quantity")),
        tr(QT_TRANSLATE_NOOP("Report", "at the output")),
        "g",
        unit(tr, "m/s²"),
    )
    text = tr(QT_TRANSLATE_NOOP("Report", "Scale factor {0} V/g, local g = {1} m/s².")).format(
        num(k, 6), num(g, 7)
    )
    return Section(
        tr(QT_TRANSLATE_NOOP("Report", "Conversion to m/s²")),
        (
            Paragraph(text),
            Table(tr(QT_TRANSLATE_NOOP("Report", "The results in units of acceleration")), head, tuple(rows)),
        ),
    )


def datasheet(tr: Translate, data: ReportData) -> Section | None:
    rows = []
    if data.factory is not None:
        j = data.factory.json
        rows += [
            (
                tr(QT_TRANSLATE_NOOP("Report", "Scale factor Ki, 1 mA/g ± 15 %")),
                quantity(tr, pm(j.get("Ki_A_per_g"), j.get("Ki_std_A_per_g")), "A/g"),
                verdict(tr, j.get("scale_verdict")),
            ),
            (
                tr(QT_TRANSLATE_NOOP("Report", "Null signal |A0| ≤ 20·10⁻³ g")),
                quantity(tr, pm(j.get("A0_mg"), j.get("A0_std_mg")), "mg"),
                verdict(tr, j.get("bias_verdict")),
            ),
            (
                tr(QT_TRANSLATE_NOOP("Report", "Nonlinearity |H| ≤ 0.1 %")),
                pm(j.get("H_percent"), j.get("H_std_percent")) + " %",
                verdict(tr, j.get("nonlinearity_verdict")),
            ),
        ]
    if data.bandwidth is not None:
        j = data.bandwidth.json
        rows.append(
            (
                tr(QT_TRANSLATE_NOOP("Report", "Bandwidth f(−3 dB) ≥ 100 Hz")),
                quantity(tr, num(j.get("f3dB_Hz"), 4), "Hz"),
                verdict(tr, j.get("verdict")),
            )
        )
    if not rows:
        return None
    head = (
        tr(QT_TRANSLATE_NOOP("Report", "Datasheet limit")),
        tr(QT_TRANSLATE_NOOP("Report", "Value")),
        tr(QT_TRANSLATE_NOOP("Report", "Verdict")),
    )
    return Section(
        tr(QT_TRANSLATE_NOOP("Report", "Against the datasheet")),
        (
            Table(tr(QT_TRANSLATE_NOOP("Report", "Pass/fail against the datasheet")), head, tuple(rows)),
            Paragraph(
                tr(
                    QT_TRANSLATE_NOOP(
                        "Report",
                        "A verdict is “pass” only when the value is inside the limit by more than two "
                        "standard uncertainties, “fail” when outside by as much.",
                    )
                )
            ),
        ),
    )
