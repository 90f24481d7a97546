"""The one build step pyproject.toml cannot declare: compiling the Qt translations.

The translators' sources (``resources/translations/*.ts``) are committed; the compiled ``.qm``
files the window loads are not. ``build_py`` runs Qt's ``lrelease`` (it ships with PySide6, a
build requirement in pyproject.toml) on every ``.ts`` before the package data is copied, so a
wheel holds the ``.qm`` beside the ``.ts``. An editable install (``pip install -e .``) reads the
package data from the source folder, so there the ``.qm`` are written into it (they are ignored
by git).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

TRANSLATIONS = Path(__file__).resolve().parent / "resources" / "translations"
# PySide6's own wrapper finds the lrelease binary inside the package on every platform.
LRELEASE = "import sys; from PySide6.scripts.pyside_tool import lrelease; sys.exit(lrelease())"


def compile_translations(out_dir: Path) -> list[Path]:
    """Every ``.ts`` compiled to a ``.qm`` of the same name in *out_dir*."""
    out_dir.mkdir(parents=True, exist_ok=True)
    made = []
    for source in sorted(TRANSLATIONS.glob("*.ts")):
        target = out_dir / source.with_suffix(".qm").name
        subprocess.run(
            [sys.executable, "-c", LRELEASE, "-silent", str(source), "-qm", str(target)], check=True
        )
        if not target.is_file():
            raise RuntimeError(f"lrelease wrote no {target}")
        made.append(target)
    return made


class BuildWithTranslations(build_py):
    def run(self) -> None:
        super().run()  # copies the package data; does nothing in editable mode
        if self.editable_mode:
            compile_translations(TRANSLATIONS)
        else:
            compile_translations(Path(self.build_lib) / "gyrosoft" / "resources" / "translations")


setup(cmdclass={"build_py": BuildWithTranslations})
