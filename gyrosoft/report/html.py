"""The report as one HTML file: the figures inline as SVG, so nothing else is needed to read it."""

from __future__ import annotations

import re
from html import escape
from pathlib import Path

from gyrosoft.report.document import Figure, Paragraph, Report, Table
from gyrosoft.storage.atomic import atomic_output

STYLE = """
body { font-family: "DejaVu Sans", Arial, sans-serif; max-width: 60em; margin: 2em auto; color: #222; }
h1 { font-size: 1.8em; } h2 { border-bottom: 1px solid #bbb; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.8em 0; } caption { text-align: left; font-weight: bold; }
td, th { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; }
figure { margin: 1em 0; } figcaption { font-style: italic; }
.pass { color: #1a7f37; } .fail { color: #c62828; } .inconclusive { color: #9a6700; }
.title td:first-child { font-weight: bold; }
"""


def _svg(figure: Figure, number: int) -> str:
    """The figure's SVG without its XML prologue, scaled to the page's width, its clip paths'
    ids made unique in the page (ids are the document's, not each SVG's)."""
    svg = re.sub(r"^<\?xml[^>]*>\s*", "", figure.svg)
    svg = svg.replace('id="panel', f'id="f{number}-panel').replace("url(#panel", f"url(#f{number}-panel")
    return svg.replace("<svg ", '<svg style="max-width:100%;height:auto" ', 1)


def report_html(report: Report, language: str = "en") -> str:
    t = report.title_page
    out = [
        f'<!DOCTYPE html>\n<html lang="{escape(language)}">\n<head>\n<meta charset="utf-8">',
        f"<title>{escape(t.title)}</title>\n<style>{STYLE}</style>\n</head>\n<body>",
        f"<h1>{escape(t.title)}</h1>\n<p>{escape(t.subtitle)}</p>",
        '<table class="title">',
        *(f"<tr><td>{escape(k)}</td><td>{escape(v)}</td></tr>" for k, v in t.facts),
        "</table>",
    ]
    if report.absent:
        out.append(f"<h2>{escape(report.absent_heading)}</h2>\n<ul>")
        out += [f"<li>{escape(a)}</li>" for a in report.absent]
        out.append("</ul>")
    figures = 0
    for number, section in enumerate(report.sections, start=1):
        out.append(f"<h2>{number}. {escape(section.title)}</h2>")
        for block in section.blocks:
            if isinstance(block, Paragraph):
                cls = f' class="{block.verdict}"' if block.verdict else ""
                out.append(f"<p{cls}>{escape(block.text)}</p>")
            elif isinstance(block, Table):
                out.append(f"<table>\n<caption>{escape(block.caption)}</caption>")
                out.append("<tr>" + "".join(f"<th>{escape(h)}</th>" for h in block.header) + "</tr>")
                out += [
                    "<tr>" + "".join(f"<td>{escape(c)}</td>" for c in row) + "</tr>" for row in block.rows
                ]
                out.append("</table>")
            else:
                figures += 1
                caption = f"<figcaption>{escape(block.caption)}</figcaption>"
                out.append(f"<figure>\n{_svg(block, figures)}{caption}\n</figure>")
    out.append("</body>\n</html>\n")
    return "\n".join(out)


def write_html(report: Report, path: Path, language: str = "en") -> None:
    """Write the report to *path* (whole or not at all). Raises OSError as the file system does."""
    with atomic_output(path) as tmp:
        tmp.write_text(report_html(report, language), encoding="utf-8")
