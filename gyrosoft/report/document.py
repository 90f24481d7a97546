"""The report as data: sections of paragraphs, tables and figures, built by pure functions.

Both writers (HTML here, PDF through Qt in the window's package) lay out the same document, so
what the report says is decided once. Every text is already in the reader's language: the
builders pass each marked English string through the translator they are given.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

#: (marked English text, its context: "Report" unless said) -> the text in the reader's language.
#: The notes results carry are messages of the analyses' contexts (Calibration, Noise …).
Translate = Callable[..., str]


def english(text: str, context: str = "Report") -> str:
    """The translator of a report in the source language."""
    return text


@dataclass(frozen=True)
class Paragraph:
    text: str
    verdict: str | None = None  # "pass", "fail", "inconclusive": the writers colour it


@dataclass(frozen=True)
class Table:
    caption: str
    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class Figure:
    """A vector plot: its SVG (from :mod:`gyrosoft.storage.svg_figure`) and size in SVG pixels."""

    caption: str
    svg: str
    width: int
    height: int


Block = Paragraph | Table | Figure


@dataclass(frozen=True)
class Section:
    title: str
    blocks: tuple[Block, ...]


@dataclass(frozen=True)
class TitlePage:
    title: str
    subtitle: str
    facts: tuple[tuple[str, str], ...]  # (label, value): sensor, bench, operator, date …


@dataclass(frozen=True)
class Report:
    title_page: TitlePage
    sections: tuple[Section, ...]
    absent: tuple[str, ...] = field(default_factory=tuple)  # procedures the session had no data for
    absent_heading: str = ""

    @property
    def figures(self) -> list[Figure]:
        return [b for s in self.sections for b in s.blocks if isinstance(b, Figure)]
