"""Makes packaging/windows/gyrosoft.ico from the program's SVG icon (resources/icons/gyrosoft.svg).

Run it again after the SVG changes, and commit the result: the Windows build takes the .ico from
git, so building needs no image tool. Each size is drawn from the vector (sharper than scaling
one picture down) and stored as PNG, which Windows reads in icons since Vista.

    python packaging/windows/make_icon.py
"""

from __future__ import annotations

import struct
import sys
from pathlib import Path

from PySide6.QtCore import QBuffer, QByteArray, QIODevice, Qt
from PySide6.QtGui import QGuiApplication, QImage, QPainter
from PySide6.QtSvg import QSvgRenderer

ROOT = Path(__file__).resolve().parents[2]
SVG = ROOT / "resources" / "icons" / "gyrosoft.svg"
ICO = Path(__file__).resolve().parent / "gyrosoft.ico"
SIZES = (16, 20, 24, 32, 40, 48, 64, 128, 256)  # Explorer, taskbar and title bar at 100–200 %


def png(renderer: QSvgRenderer, size: int) -> bytes:
    image = QImage(size, size, QImage.Format.Format_ARGB32)
    image.fill(Qt.GlobalColor.transparent)
    painter = QPainter(image)
    painter.setRenderHint(QPainter.RenderHint.Antialiasing)
    renderer.render(painter)
    painter.end()
    data = QByteArray()
    buffer = QBuffer(data)
    buffer.open(QIODevice.OpenModeFlag.WriteOnly)
    image.save(buffer, "PNG")
    return bytes(data.data())


def ico(images: dict[int, bytes]) -> bytes:
    """The ICO container: a header, one 16-byte entry per size, then the PNGs (a width or
    height of 256 is written as 0, as the format says)."""
    header = struct.pack("<HHH", 0, 1, len(images))
    offset = len(header) + 16 * len(images)
    entries, blobs = b"", b""
    for size, blob in images.items():
        side = 0 if size >= 256 else size
        entries += struct.pack("<BBBBHHII", side, side, 0, 0, 1, 32, len(blob), offset)
        offset += len(blob)
        blobs += blob
    return header + entries + blobs


def main() -> int:
    app = QGuiApplication.instance() or QGuiApplication(sys.argv[:1])  # QPainter needs one
    renderer = QSvgRenderer(str(SVG))
    if not renderer.isValid():
        print(f"{SVG}: not an SVG Qt can draw", file=sys.stderr)
        return 1
    ICO.write_bytes(ico({size: png(renderer, size) for size in SIZES}))
    print(f"wrote {ICO} ({', '.join(map(str, SIZES))} px)")
    del app
    return 0


if __name__ == "__main__":
    sys.exit(main())
