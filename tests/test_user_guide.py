"""The user's guides and their screenshot script agree: every picture a guide shows is one the
script takes (so it can be made again), every picture the script takes is shown by both guides,
each guide shows its own language's pictures, and every local link of the guides leads somewhere.
The script itself is not run here (it drives the window for minutes)."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
GUIDES = {"en": DOCS / "user-guide.md", "uk": DOCS / "user-guide.uk.md"}
IMAGE = re.compile(r"!\[[^\]]*\]\(([^)\s]+)\)")


def script():
    spec = importlib.util.spec_from_file_location("screenshots", DOCS / "screenshots.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def images(guide: Path) -> list[str]:
    return IMAGE.findall(guide.read_text(encoding="utf-8"))


def test_the_script_names_each_picture_once():
    names = script().all_pictures()
    assert len(names) == len(set(names)), [n for n in names if names.count(n) > 1]


@pytest.mark.parametrize("language", GUIDES)
def test_a_guide_shows_every_picture_the_script_takes_and_no_other(language):
    """Its own language's pictures, all of them; another language's only to show that language
    (the English guide's Languages section shows the window in Ukrainian)."""
    taken = script().all_pictures()
    own, other = [], []
    for target in images(GUIDES[language]):
        folder, _, name = target.removeprefix("images/").partition("/")
        assert target.startswith("images/") and folder in GUIDES and name.endswith(".png"), target
        (own if folder == language else other).append(name.removesuffix(".png"))
    assert sorted(set(own)) == sorted(taken), (set(taken) - set(own), set(own) - set(taken))
    assert set(other) <= set(taken), set(other) - set(taken)


@pytest.mark.parametrize("language", GUIDES)
def test_every_picture_is_in_the_repository_and_nothing_else_is_in_its_folder(language):
    folder = DOCS / "images" / language
    assert sorted(p.stem for p in folder.glob("*.png")) == sorted(script().all_pictures())
    assert sorted(p.name for p in folder.iterdir()) == sorted(f"{n}.png" for n in script().all_pictures())


def test_the_readme_and_the_docs_show_only_pictures_that_exist():
    for page in [ROOT / "README.md", *DOCS.glob("*.md")]:
        for target in images(page):
            assert (page.parent / target).is_file(), f"{page.name}: {target}"


def slugs(page: Path) -> set[str]:
    """The anchors GitHub gives a page's headings: lower case, punctuation dropped, spaces to
    hyphens (letters of every script kept)."""
    headings, fenced = [], False
    for line in page.read_text(encoding="utf-8").splitlines():
        if line.startswith("```"):
            fenced = not fenced
        elif not fenced and re.match(r"#+ ", line):
            headings.append(line.lstrip("#").strip())
    return {re.sub(r"[^\w\- ]", "", h.lower()).replace(" ", "-") for h in headings}


@pytest.mark.parametrize("language", GUIDES)
def test_every_local_link_of_a_guide_leads_to_a_file_and_its_heading(language):
    guide = GUIDES[language]
    links = re.findall(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)", guide.read_text(encoding="utf-8"))
    assert len(links) > 40
    for link in links:
        if "://" in link:
            continue
        target, _, anchor = link.partition("#")
        page = guide.parent / target if target else guide
        assert page.exists(), f"{guide.name}: {link}"
        if anchor:
            assert anchor in slugs(page), f"{guide.name}: {link}"


def test_only_refuses_a_picture_the_script_does_not_take(capsys):
    with pytest.raises(SystemExit) as stop:
        script().main(["--only", "noise-allan", "noise-alan"])
    assert stop.value.code == 2
    assert "--only: no picture or scene named 'noise-alan'" in capsys.readouterr().err
