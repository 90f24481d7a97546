"""The lab report as PDF, painted by Qt's own writer: vector plots, a title page, page numbers.

The document (:mod:`gyrosoft.report`) is laid out first into pages of drawing steps, so that
every page can say "n / N"; the figures' SVG is painted by QSvgRenderer, which keeps them
vector in the PDF.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QByteArray, QMarginsF, QRectF, Qt
from PySide6.QtGui import QColor, QFont, QFontMetricsF, QPageSize, QPainter, QPdfWriter, QPen
from PySide6.QtSvg import QSvgRenderer

from gyrosoft import __version__
from gyrosoft.report.document import Figure, Paragraph, Report, Table

DPI = 300
PT = DPI / 72  # device pixels per typographic point
PAGE_W, PAGE_H = 595 * PT, 842 * PT  # A4
MARGIN = 56 * PT
FOOTER = 28 * PT
WIDTH = PAGE_W - 2 * MARGIN
BOTTOM = PAGE_H - MARGIN - FOOTER
FAMILY = "DejaVu Sans"
VERDICT_COLOURS = {"pass": "#1a7f37", "fail": "#c62828", "inconclusive": "#9a6700"}

Step = Callable[[QPainter], None]


def _font(size_pt: float, bold: bool = False, italic: bool = False) -> QFont:
    font = QFont(FAMILY)
    font.setPointSizeF(size_pt)
    font.setBold(bold)
    font.setItalic(italic)
    return font


class _Layout:
    """Places blocks top to bottom, starting a new page where one does not fit."""

    def __init__(self, device: QPdfWriter) -> None:
        self.device = device
        self.pages: list[list[Step]] = [[]]
        self.y = MARGIN

    def metrics(self, font: QFont) -> QFontMetricsF:
        return QFontMetricsF(font, self.device)

    def new_page(self) -> None:
        self.pages.append([])
        self.y = MARGIN

    def room(self, height: float) -> None:
        if self.y + height > BOTTOM and self.y > MARGIN:
            self.new_page()

    def text(self, text: str, font: QFont, colour: str = "#222", gap_pt: float = 4, x: float = 0) -> None:
        flags = int(Qt.TextFlag.TextWordWrap)
        rect = self.metrics(font).boundingRect(QRectF(0, 0, WIDTH - x, 1e6), flags, text)
        self.room(rect.height())
        target = QRectF(MARGIN + x, self.y, WIDTH - x, rect.height() + PT)

        def step(p: QPainter, target=target) -> None:
            p.setFont(font)
            p.setPen(QColor(colour))
            p.drawText(target, flags, text)

        self.pages[-1].append(step)
        self.y += rect.height() + gap_pt * PT

    def table(self, table: Table) -> None:
        font, bold = _font(8.5), _font(8.5, bold=True)
        pad = 3 * PT
        rows = [table.header, *table.rows]
        columns = max(len(r) for r in rows)
        natural = [
            max(
                self.metrics(bold if i == 0 else font).horizontalAdvance(r[c]) if c < len(r) else 0
                for i, r in enumerate(rows)
            )
            + 2 * pad
            for c in range(columns)
        ]
        total = sum(natural)
        widths = natural if total <= WIDTH else _shrunk(natural, WIDTH)
        self.room(3 * self.metrics(font).height() + 4 * pad)
        self.text(table.caption, _font(9, bold=True), gap_pt=2)
        flags = int(Qt.TextFlag.TextWordWrap)
        for i, row in enumerate(rows):
            f = bold if i == 0 else font
            height = (
                max(
                    self.metrics(f).boundingRect(QRectF(0, 0, w - 2 * pad, 1e6), flags, cell).height()
                    for w, cell in zip(widths, row, strict=False)
                )
                + 2 * pad
            )
            self.room(height)
            y = self.y

            def step(p: QPainter, row=row, y=y, height=height, f=f, header=i == 0) -> None:
                x = MARGIN
                p.setFont(f)
                for w, cell in zip(widths, row, strict=False):
                    rect = QRectF(x, y, w, height)
                    if header:
                        p.fillRect(rect, QColor("#eeeeee"))
                    p.setPen(QPen(QColor("#bbbbbb"), 0.5 * PT))
                    p.drawRect(rect)
                    p.setPen(QColor("#222"))
                    p.drawText(rect.adjusted(pad, pad, -pad, -pad), flags, cell)
                    x += w

            self.pages[-1].append(step)
            self.y += height
        self.y += 8 * PT

    def figure(self, figure: Figure) -> None:
        width = WIDTH
        height = width * figure.height / figure.width
        caption = _font(9, italic=True)
        self.room(height + 2 * self.metrics(caption).height())
        rect = QRectF(MARGIN, self.y, width, height)
        data = QByteArray(_defined_clips(figure.svg).encode("utf-8"))

        def step(p: QPainter, rect=rect, data=data) -> None:
            p.save()
            p.setFont(_font(8.5))  # the SVG's text takes the painter's font where it names none
            QSvgRenderer(data).render(p, rect)
            p.restore()

        self.pages[-1].append(step)
        self.y += height + 2 * PT
        self.text(figure.caption, caption, "#444", gap_pt=10)


def _defined_clips(svg: str) -> str:
    """The SVG with its clip paths inside <defs>: QSvgRenderer paints a bare clipPath's rect as a
    black shape (browsers do not)."""
    return re.sub(r"(<clipPath .*?</clipPath>)", r"<defs>\1</defs>", svg, flags=re.DOTALL)


def _shrunk(natural: list[float], width: float) -> list[float]:
    """Column widths that fit *width*: narrow columns keep theirs, the wide ones share the rest."""
    fair = width / len(natural)
    narrow = [w for w in natural if w <= fair]
    rest = width - sum(narrow)
    wide_total = sum(w for w in natural if w > fair)
    return [w if w <= fair else w / wide_total * rest for w in natural]


def _lay_out(report: Report, device: QPdfWriter) -> list[list[Step]]:
    lay = _Layout(device)
    t = report.title_page
    lay.y = MARGIN + 120 * PT
    lay.text(t.title, _font(26, bold=True), gap_pt=8)
    lay.text(t.subtitle, _font(13), "#444", gap_pt=30)
    _facts(lay, t.facts)
    if report.absent:
        lay.y += 16 * PT
        lay.text(report.absent_heading, _font(11, bold=True), gap_pt=4)
        for name in report.absent:
            lay.text(f"•  {name}", _font(10), x=8 * PT, gap_pt=2)
    for number, section in enumerate(report.sections, start=1):
        if number == 1:
            lay.new_page()  # the title page stands alone
        else:
            lay.room(_first_height(section.blocks) + 40 * PT)  # a heading never ends a page
        if lay.y > MARGIN:
            lay.y += 12 * PT
        lay.text(f"{number}. {section.title}", _font(15, bold=True), gap_pt=8)
        for block in section.blocks:
            if isinstance(block, Paragraph):
                lay.text(block.text, _font(10), VERDICT_COLOURS.get(block.verdict or "", "#222"), gap_pt=6)
            elif isinstance(block, Table):
                lay.table(block)
            else:
                lay.figure(block)
    return lay.pages


def _first_height(blocks) -> float:
    """Roughly how tall the section's first block is, to keep its heading with it."""
    first = blocks[0] if blocks else None
    if isinstance(first, Figure):
        return WIDTH * first.height / first.width + 20 * PT
    return 80 * PT


def _facts(lay: _Layout, facts) -> None:
    """The title page's facts: label and value in two columns."""
    label, value = _font(10.5, bold=True), _font(10.5)
    column = max(lay.metrics(label).horizontalAdvance(k) for k, _ in facts) + 14 * PT
    for key, text in facts:
        top = lay.y
        lay.text(key, label, gap_pt=0)
        lay.y = top
        lay.text(text, value, x=column, gap_pt=5)


def write_report_pdf(report: Report, path: Path) -> None:
    """Write *report* to *path* as PDF. Needs a QGuiApplication. Raises OSError when the file
    cannot be written."""
    writer = QPdfWriter(str(path))
    writer.setResolution(DPI)
    writer.setPageSize(QPageSize(QPageSize.PageSizeId.A4))
    writer.setPageMargins(QMarginsF(0, 0, 0, 0))
    writer.setTitle(report.title_page.title)
    writer.setCreator(f"Gyrosoft {__version__}")
    pages = _lay_out(report, writer)
    painter = QPainter()
    if not painter.begin(writer):
        raise OSError(f"{path}: the PDF could not be started")
    try:
        footer = _font(8.5)
        for number, steps in enumerate(pages, start=1):
            if number > 1:
                writer.newPage()
            for step in steps:
                step(painter)
            painter.setFont(footer)
            painter.setPen(QColor("#666"))
            rect = QRectF(MARGIN, PAGE_H - MARGIN - FOOTER / 2, WIDTH, FOOTER)
            painter.drawText(rect, int(Qt.AlignmentFlag.AlignHCenter), f"{number} / {len(pages)}")
    finally:
        painter.end()
