"""The whole report of a session: its title page, the sections its data allow, what is absent."""

from __future__ import annotations

from gyrosoft import __version__
from gyrosoft.i18n import QT_TRANSLATE_NOOP
from gyrosoft.report import sections as s
from gyrosoft.report.document import Report, TitlePage, Translate, english
from gyrosoft.report.sections import num
from gyrosoft.report.sources import ReportData
from gyrosoft.report.units import quantity

PROCEDURES = (  # (the procedure's name, the sections it gives)
    QT_TRANSLATE_NOOP("Report", "Factory method"),
    QT_TRANSLATE_NOOP("Report", "Static characteristic"),
    QT_TRANSLATE_NOOP("Report", "Noise analysis (statistics, histogram, ACF, PSD, models, shaping filter)"),
    QT_TRANSLATE_NOOP("Report", "Allan deviation"),
    QT_TRANSLATE_NOOP("Report", "Least squares"),
    QT_TRANSLATE_NOOP("Report", "Bandwidth"),
)


def title_page(tr: Translate, data: ReportData) -> TitlePage:
    b = data.bench
    simple = {k: v for k, v in b.identification.items() if isinstance(v, (str, int, float))}
    ident = ", ".join(f"{k}: {v}" for k, v in simple.items()) or "—"  # nested parts are the device's own
    volts = "—" if b.vmin_v is None else quantity(tr, f"{num(b.vmin_v)} … {num(b.vmax_v)}", "V")
    facts = (
        (tr(QT_TRANSLATE_NOOP("Report", "Session")), data.file_name),
        (tr(QT_TRANSLATE_NOOP("Report", "Sensor serial number")), b.serial or "—"),
        (tr(QT_TRANSLATE_NOOP("Report", "Operator")), b.operator or "—"),
        (tr(QT_TRANSLATE_NOOP("Report", "Date (UTC)")), b.date_utc[:19].replace("T", " ") or "—"),
        (tr(QT_TRANSLATE_NOOP("Report", "Local g")), quantity(tr, num(b.local_g_mps2, 7), "m/s²")),
        (tr(QT_TRANSLATE_NOOP("Report", "Amplifier gain")), num(b.gain)),
        (tr(QT_TRANSLATE_NOOP("Report", "ADC input range")), volts),
        (
            tr(QT_TRANSLATE_NOOP("Report", "Step, points")),
            f"{quantity(tr, num(b.step_ms), 'ms')}, {b.points if b.points else '—'}",
        ),
        (tr(QT_TRANSLATE_NOOP("Report", "Device")), b.device or "—"),
        (
            tr(QT_TRANSLATE_NOOP("Report", "Device identification")),
            ident,
        ),
        (tr(QT_TRANSLATE_NOOP("Report", "Recordings")), str(len(b.recordings))),
        (tr(QT_TRANSLATE_NOOP("Report", "Program")), f"Gyrosoft {__version__}"),
    )
    return TitlePage(
        tr(QT_TRANSLATE_NOOP("Report", "Lab report")),
        tr(QT_TRANSLATE_NOOP("Report", "AT-1104 accelerometer on an optical dividing head")),
        facts,
    )


def build_report(data: ReportData, tr: Translate = english) -> Report:
    """The report of *data* in the language of *tr*: a section for each task that has data."""
    noise = data.noise.json if data.noise is not None else None
    parts = [
        s.factory(tr, data.factory) if data.factory else None,
        s.static(tr, data.static) if data.static else None,
    ]
    if noise is not None:
        parts += [
            s.statistics(tr, data.noise),
            s.histogram(tr, noise),
            s.acf(tr, noise),
            s.psd(tr, noise),
            s.models(tr, noise),
            s.shaping(tr, noise, data),
            s.allan(tr, noise),
        ]
    parts += [
        s.least_squares(tr, data.least_squares) if data.least_squares else None,
        s.bandwidth(tr, data.bandwidth) if data.bandwidth else None,
        s.conversion(tr, data),
        s.datasheet(tr, data),
    ]
    has = (
        data.factory,
        data.static,
        noise and noise.get("psd"),
        noise and noise.get("tau_s"),
        data.least_squares,
        data.bandwidth,
    )
    absent = tuple(tr(name) for name, present in zip(PROCEDURES, has, strict=True) if not present)
    return Report(
        title_page(tr, data),
        tuple(p for p in parts if p is not None),
        absent,
        tr(QT_TRANSLATE_NOOP("Report", "Procedures without data in this session")),
    )
