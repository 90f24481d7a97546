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
LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s#]+)(#[^)\s]*)?\)")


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
    shown = images(GUIDES[language])
    prefix = f"images/{language}/"
    assert [s for s in shown if not s.startswith(prefix)] == []
    names = [s.removeprefix(prefix).removesuffix(".png") for s in shown]
    taken = script().all_pictures()
    assert sorted(set(names)) == sorted(taken), (set(taken) - set(names), set(names) - set(taken))


@pytest.mark.parametrize("language", GUIDES)
def test_every_picture_is_in_the_repository_and_nothing_else_is_in_its_folder(language):
    folder = DOCS / "images" / language
    assert sorted(p.stem for p in folder.glob("*.png")) == sorted(script().all_pictures())
    assert sorted(p.name for p in folder.iterdir()) == sorted(f"{n}.png" for n in script().all_pictures())


def test_the_readme_and_the_docs_show_only_pictures_that_exist():
    for page in [ROOT / "README.md", *DOCS.glob("*.md")]:
        for target in images(page):
            assert (page.parent / target).is_file(), f"{page.name}: {target}"


@pytest.mark.parametrize("language", GUIDES)
def test_every_local_link_of_a_guide_leads_to_a_file(language):
    guide = GUIDES[language]
    for target, _ in LINK.findall(guide.read_text(encoding="utf-8")):
        if "://" not in target:
            assert (guide.parent / target).exists(), f"{guide.name}: {target}"
