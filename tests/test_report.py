"""The lab report: a session through every procedure gives every section and figure, in PDF
(read back) and HTML (one file), in English, Ukrainian and Russian; sections without data are left
out and named; bad input gives one sentence and the documented exit status."""

from __future__ import annotations

import contextlib
import io
import json
import re
import shutil
from xml.etree import ElementTree

import pypdf
import pytest
from report_session import every_procedure, noise_record
from sim_plans import record_plan, two_tilt_plan

from gyrosoft.cli import main
from gyrosoft.commands.report import LANGUAGES
from gyrosoft.report.build import build_report
from gyrosoft.report.document import Table
from gyrosoft.report.html import report_html
from gyrosoft.report.sources import report_data
from gyrosoft.settings import SettingsFile
from gyrosoft.storage.session import Session
from gyrosoft.studies.noise import run as run_noise
from gyrosoft.studies.noise_store import save_noise
from gyrosoft.ui.language import CODES, TRANSLATIONS
from gyrosoft.ui.main_window import MainWindow

SECTIONS = [
    "Factory method",
    "Static characteristic",
    "Statistics",
    "Histogram",
    "Autocorrelation function",
    "Power spectral density",
    "Fitted correlation models",
    "Shaping filter and simulated noise",
    "Allan deviation",
    "Least squares and identifiability",
    "Bandwidth",
    "Conversion to m/s²",
    "Against the datasheet",
]
FIGURES = [
    "Static characteristic U(a)",
    "Static characteristic: residuals from the line",
    "Histogram of the error and the normal density",
    "Autocorrelation function (biased estimate)",
    "Power spectral density (Welch)",
    "Autocorrelation: measured and simulated by the shaping filter",
    "PSD: measured and simulated by the shaping filter",
    "Overlapping Allan deviation with its confidence interval",
    "Least squares: residuals by position",
    "Amplitude-frequency response",
]

# What a translator of the report reads, written out here rather than looked up in the .ts files.
UKRAINIAN_SECTIONS = [
    "Заводська методика",
    "Статична характеристика",
    "Статистика",
    "Гістограма",
    "Автокореляційна функція",
    "Спектральна густина потужності",
    "Апроксимовані кореляційні моделі",
    "Формувальний фільтр і змодельований шум",
    "Девіація Аллана",
    "Метод найменших квадратів та ідентифіковність",
    "Смуга пропускання",
    "Перерахунок у м/с²",
    "Порівняння з паспортом",
]
UKRAINIAN_FIGURES = [
    "Статична характеристика U(a)",
    "Гістограма похибки та нормальна густина",
    "Спектральна густина потужності (за Велчем)",
    "СГП: виміряна та змодельована формувальним фільтром",
    "Девіація Аллана з перекриттям і її довірчий інтервал",
    "Амплітудно-частотна характеристика",
]
RUSSIAN_SECTIONS = [
    "Заводская методика",
    "Статическая характеристика",
    "Статистика",
    "Гистограмма",
    "Автокорреляционная функция",
    "Спектральная плотность мощности",
    "Аппроксимированные корреляционные модели",
    "Формирующий фильтр и смоделированный шум",
    "Девиация Аллана",
    "Метод наименьших квадратов и идентифицируемость",
    "Полоса пропускания",
    "Пересчёт в м/с²",
    "Сравнение с паспортом",
]
RUSSIAN_FIGURES = [
    "Статическая характеристика U(a)",
    "Гистограмма погрешности и нормальная плотность",
    "Спектральная плотность мощности (по Уэлчу)",
    "СПМ: измеренная и смоделированная формирующим фильтром",
    "Девиация Аллана с перекрытием и её доверительный интервал",
    "Амплитудно-частотная характеристика",
]


@pytest.fixture
def english_after():
    """Whatever language a test installed, the next test starts in English."""
    yield
    TRANSLATIONS.install("en")


LIGATURES = str.maketrans({"ﬀ": "ff", "ﬁ": "fi", "ﬂ": "fl", "ﬃ": "ffi", "ﬄ": "ffl"})


@pytest.fixture(scope="module")
def full_session(tmp_path_factory):
    path = tmp_path_factory.mktemp("report") / "lab.gyro"
    every_procedure(path)
    with contextlib.redirect_stdout(io.StringIO()):  # one result kept by the user, the rest computed
        assert main(["factory", str(path), "--save", "Factory, first try"]) == 0
    return path


def run(*args: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main(list(args))
        except SystemExit as exc:
            status = exc.code
    return status, out.getvalue(), err.getvalue()


def pdf_text(path) -> list[str]:
    """Each page's text, with ligatures undone and runs of white space made one space."""
    pages = pypdf.PdfReader(path).pages
    return [re.sub(r"\s+", " ", p.extract_text().translate(LIGATURES)) for p in pages]


def test_the_pdf_has_a_title_page_every_section_and_figure_and_page_numbers(full_session, tmp_path):
    out = tmp_path / "report.pdf"
    status, stdout, err = run("report", str(full_session), "--out", str(out))
    assert status == 0, err
    summary = json.loads(stdout)
    assert summary["sections"] == SECTIONS and summary["figures"] == FIGURES and summary["absent"] == []
    pages = pdf_text(out)
    assert "Lab report" in pages[0] and "AT-0042" in pages[0] and "I. Petrenko" in pages[0]
    assert "Factory method" not in pages[0]  # the title page stands alone
    text = " ".join(pages)
    for number, title in enumerate(SECTIONS, start=1):
        assert f"{number}. {title}" in text, title
    for caption in FIGURES:
        assert caption in text, caption
    for number, page in enumerate(pages, start=1):
        assert f"{number} / {len(pages)}" in page
    assert "As stored in the session: “Factory, first try”." in text
    assert "Computed from the session's recordings for this report." in text
    assert "−3 dB frequency: 1" in text  # the simulator's second-order response: about 150 Hz


def test_the_html_is_one_file_with_its_figures_inline(full_session, tmp_path):
    out = tmp_path / "report.html"
    status, _, err = run("report", str(full_session), "--out", str(out))
    assert status == 0, err
    assert [p.name for p in tmp_path.iterdir()] == ["report.html"]
    html = out.read_text(encoding="utf-8")
    svgs = re.findall(r"<svg .*?</svg>", html, flags=re.DOTALL)
    assert len(svgs) == len(FIGURES)
    for svg in svgs:
        ElementTree.fromstring(svg)  # each well-formed
    ids = re.findall(r'id="([^"]+)"', html)
    assert len(ids) == len(set(ids)) >= len(FIGURES)  # each figure clipped to its own panel
    assert all(f'id="{ref}"' in html for ref in re.findall(r"url\(#([^)]+)\)", html))
    assert not re.search(r"\b(src|href)=", html.replace('xmlns="http://www.w3.org/2000/svg"', ""))
    for title in SECTIONS:
        assert title in html
    for caption in FIGURES:
        assert f"<figcaption>{caption}</figcaption>" in html


def test_sections_without_data_are_left_out_and_named(tmp_path):
    path = tmp_path / "noise-only.gyro"
    noise_record(path, seconds=20)
    session = Session.open(path, read_only=True)
    try:
        report = build_report(report_data(session))
    finally:
        session.close()
    titles = [s.title for s in report.sections]
    assert titles == SECTIONS[2:9]  # statistics … Allan: no calibration, no frequency check
    assert report.absent == ("Factory method", "Static characteristic", "Least squares", "Bandwidth")
    html = report_html(report)
    assert "Procedures without data in this session" in html and "<li>Bandwidth</li>" in html
    assert "Conversion to m/s²" not in html  # no scale factor without a calibration


def test_a_session_without_recordings_gives_one_sentence(tmp_path):
    path = tmp_path / "empty.gyro"
    Session.create(path).close()
    status, stdout, err = run("report", str(path), "--out", str(tmp_path / "r.html"))
    assert (status, stdout) == (1, "")
    assert err == f"gyrosoft report: {path}: the session holds no recordings\n"
    assert not (tmp_path / "r.html").exists()


@pytest.mark.parametrize(
    ("make", "reason"),
    [
        (lambda p: p, "no such session file"),
        (lambda p: (p.write_text("time,U\n0,1\n"), p)[1], "not"),
        (lambda p: (p.mkdir(), p)[1], "that is a folder"),
        (lambda p: (p.write_bytes(b"SQLite format 3\x00" + b"\xff" * 200), p)[1], "not"),
    ],
    ids=["missing", "not-a-session", "folder", "damaged"],
)
def test_a_file_that_is_not_a_readable_session_gives_status_1_and_one_line(tmp_path, make, reason):
    path = make(tmp_path / "in.gyro")
    status, stdout, err = run("report", str(path), "--out", str(tmp_path / "r.pdf"))
    assert (status, stdout) == (1, "")
    assert err.startswith(f"gyrosoft report: {path}") and reason in err and err.count("\n") == 1
    assert "Traceback" not in err


def test_an_output_folder_that_does_not_exist_gives_status_1(full_session, tmp_path):
    out = tmp_path / "nowhere" / "r.pdf"
    status, _, err = run("report", str(full_session), "--out", str(out))
    assert status == 1
    assert err == f"gyrosoft report: {out}: the folder {out.parent} does not exist\n"


@pytest.mark.parametrize("name", ["r.docx", "r"])
def test_an_unknown_extension_is_a_bad_argument(full_session, tmp_path, name):
    status, _, err = run("report", str(full_session), "--out", str(tmp_path / name))
    assert status == 2
    assert err.startswith("gyrosoft report: error: argument --out:") and err.count("\n") == 1
    assert not (tmp_path / name).exists()


def test_a_channel_the_session_does_not_have_is_a_bad_argument(full_session, tmp_path):
    status, _, err = run("report", str(full_session), "--out", str(tmp_path / "r.html"), "--channel", "3")
    assert status == 2 and "argument --channel" in err


def test_every_text_of_the_report_goes_through_the_translator(full_session):
    session = Session.open(full_session, read_only=True)
    try:
        data = report_data(session)
    finally:
        session.close()
    report = build_report(data, lambda text, context="Report": f"«{text}»")
    assert all(s.title.startswith("«") for s in report.sections)
    assert all(f.caption.startswith("«") for f in report.figures)
    assert report.title_page.title == "«Lab report»"
    assert all(label.startswith("«") for label, _ in report.title_page.facts)
    tables = [b for s in report.sections for b in s.blocks if isinstance(b, Table)]
    assert all(t.caption.startswith("«") and t.header[0].startswith("«") for t in tables)


def test_the_window_writes_the_report_of_its_session(qtbot, full_session, tmp_path, config_dir):
    copy = tmp_path / "lab.gyro"
    shutil.copy(full_session, copy)
    window = MainWindow(device_spec="sim:seed=5", settings_file=SettingsFile(config_dir / "settings.json"))
    qtbot.addWidget(window)
    assert window.sessions.open(copy)
    assert window.action_report.isEnabled()
    assert window.action_report in window.menuBar().actions()[0].menu().actions()
    out = tmp_path / "from-the-window.pdf"
    window.write_report(out)
    assert not window.action_report.isEnabled()  # one report at a time
    qtbot.waitUntil(lambda: window.report_job is None, timeout=60_000)
    text = " ".join(pdf_text(out))
    assert all(title in text for title in SECTIONS) and all(caption in text for caption in FIGURES)
    assert window.action_report.isEnabled()
    window.close()


def test_a_noise_result_kept_in_the_session_is_the_one_reported(tmp_path):
    path = tmp_path / "kept.gyro"
    noise_record(path, seconds=20)
    session = Session.open(path)
    try:
        kept = run_noise(session.recording(session.recordings()[0].id), 0, (2.0, 12.0))
        save_noise(session, kept, "Ten seconds")
        report = build_report(report_data(session))
    finally:
        session.close()
    stats = next(s for s in report.sections if s.title == "Statistics")
    assert stats.blocks[0].text == "As stored in the session: “Ten seconds”."
    assert "1000 samples at 100 Hz" in stats.blocks[1].text  # the stored span, not the whole record


def test_the_window_writes_the_report_in_its_language(
    monkeypatch, qtbot, full_session, tmp_path, config_dir, english_after
):
    copy = tmp_path / "lab.gyro"
    shutil.copy(full_session, copy)
    monkeypatch.setenv("GYROSOFT_LANGUAGE", "uk")  # the window's language, as a user's choice would be
    window = MainWindow(device_spec="sim:seed=5", settings_file=SettingsFile(config_dir / "settings.json"))
    qtbot.addWidget(window)
    assert TRANSLATIONS.language == "uk"
    assert window.sessions.open(copy)
    out = tmp_path / "звіт.pdf"
    window.write_report(out)
    qtbot.waitUntil(lambda: window.report_job is None, timeout=60_000)
    pages = pdf_text(out)
    assert (
        "Лабораторний звіт" in pages[0] and "Акселерометр AT-1104 на оптичній ділильній головці" in pages[0]
    )
    assert "Серійний номер датчика" in pages[0] and "AT-0042" in pages[0]
    text = " ".join(pages)
    for number, title in enumerate(UKRAINIAN_SECTIONS, start=1):
        assert f"{number}. {title}" in text, title
    for caption in UKRAINIAN_FIGURES:
        assert caption in text, caption
    assert "Як збережено в сеансі: «Factory, first try»." in text
    assert "Висновок «відповідає» дається лише тоді" in text
    assert "випадкове блукання швидкості" in text  # a noise term by its key, not its JSON name
    assert "Lab report" not in text and "Factory method" not in text  # nothing left in English
    window.close()


def test_the_command_writes_the_report_in_the_language_asked_for(full_session, tmp_path, english_after):
    out = tmp_path / "report.pdf"
    status, stdout, err = run("report", str(full_session), "--out", str(out), "--language", "ru")
    assert status == 0, err
    summary = json.loads(stdout)
    assert summary["sections"] == RUSSIAN_SECTIONS and summary["absent"] == []
    assert all(caption in summary["figures"] for caption in RUSSIAN_FIGURES)
    pages = pdf_text(out)
    assert "Лабораторный отчёт" in pages[0] and "Серийный номер датчика" in pages[0]
    text = " ".join(pages)
    for number, title in enumerate(RUSSIAN_SECTIONS, start=1):
        assert f"{number}. {title}" in text, title
    for caption in RUSSIAN_FIGURES:
        assert caption in text, caption
    assert "Вычислено по записям сеанса для этого отчёта." in text


def test_the_html_report_says_its_language(full_session, tmp_path, english_after):
    out = tmp_path / "report.html"
    status, _, err = run("report", str(full_session), "--out", str(out), "--language", "uk")
    assert status == 0, err
    html = out.read_text(encoding="utf-8")
    assert '<html lang="uk">' in html
    assert all(title in html for title in UKRAINIAN_SECTIONS)
    assert all(f"<figcaption>{caption}</figcaption>" in html for caption in UKRAINIAN_FIGURES)


def test_the_report_is_in_english_unless_asked(full_session, tmp_path):
    out = tmp_path / "report.html"
    status, stdout, err = run("report", str(full_session), "--out", str(out), "--language", "en")
    assert status == 0, err
    assert json.loads(stdout)["sections"] == SECTIONS and '<html lang="en">' in out.read_text(
        encoding="utf-8"
    )


@pytest.mark.parametrize("code", ["de", "UK", ""])
def test_an_unknown_language_is_a_bad_argument(full_session, tmp_path, code):
    status, stdout, err = run(
        "report", str(full_session), "--out", str(tmp_path / "r.html"), "--language", code
    )
    assert (status, stdout) == (2, "")
    sentence = f"argument --language: expected en, uk or ru, not {code!r}"
    assert err == f"gyrosoft report: error: {sentence} (see gyrosoft report --help)\n"
    assert not (tmp_path / "r.html").exists()


def test_a_missing_compiled_translation_gives_status_1(monkeypatch, full_session, tmp_path, english_after):
    import gyrosoft.ui.language as language

    monkeypatch.setattr(language, "translations_folder", lambda: tmp_path)  # an installation without .qm
    status, stdout, err = run(
        "report", str(full_session), "--out", str(tmp_path / "r.pdf"), "--language", "uk"
    )
    assert (status, stdout) == (1, "")
    assert err == "gyrosoft report: this installation has no compiled uk translation\n"
    assert not (tmp_path / "r.pdf").exists()


def test_a_calibration_command_closes_the_session(tmp_path):
    """``factory --save`` closes the session, whether it succeeds or fails: no -wal is left beside
    it, so a copy of the file holds the kept result (the window's report tests copy the session)."""
    good, bad = tmp_path / "good", tmp_path / "bad"
    good.mkdir(), bad.mkdir()
    record_plan(good / "lab.gyro", two_tilt_plan(90.0), seconds=1.0)
    status, _, err = run("factory", str(good / "lab.gyro"), "--save", "kept")
    assert status == 0, err
    noise_record(bad / "lab.gyro", seconds=2)  # one position: not the factory four
    status, _, err = run("factory", str(bad / "lab.gyro"), "--save", "kept")
    assert status == 1, err
    assert [p.name for p in good.iterdir()] == [p.name for p in bad.iterdir()] == ["lab.gyro"]


def test_the_report_speaks_the_languages_of_the_interface():
    assert LANGUAGES == CODES
