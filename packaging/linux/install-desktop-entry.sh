#!/usr/bin/env bash
# Adds Gyrosoft to the desktop's application menu for the current user (Linux, freedesktop.org):
# the desktop entry, the SVG icon and the AppStream metadata, under $XDG_DATA_HOME (~/.local/share).
# Usage: install-desktop-entry.sh [path/to/gyrosoft]
# Without an argument it uses the built folder's gyrosoft when this script sits in it (the
# one-folder build keeps it in gyrosoft/linux/), else the gyrosoft of the .venv of the source tree.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
if [ -x "$here/../gyrosoft" ] && [ ! -d "$here/../gyrosoft" ]; then
  default_exec="$(cd "$here/.." && pwd)/gyrosoft"
else
  default_exec="$root/.venv/bin/gyrosoft"
fi
exec_path="${1:-$default_exec}"
if [ ! -x "$exec_path" ] || [ -d "$exec_path" ]; then
  echo "No gyrosoft program at $exec_path: install it first (see README.md) or give its path." >&2
  exit 1
fi
icon="$here/gyrosoft.svg"  # beside this script in the built folder
[ -f "$icon" ] || icon="$root/resources/icons/gyrosoft.svg"
data="${XDG_DATA_HOME:-$HOME/.local/share}"
mkdir -p "$data/applications" "$data/icons/hicolor/scalable/apps" "$data/metainfo"
sed "s|@EXEC@|\"$exec_path\"|" "$here/gyrosoft.desktop.in" > "$data/applications/gyrosoft.desktop"
cp "$icon" "$data/icons/hicolor/scalable/apps/gyrosoft.svg"
cp "$here/org.gyrosoft.Gyrosoft.metainfo.xml" "$data/metainfo/org.gyrosoft.Gyrosoft.metainfo.xml"
echo "Installed $data/applications/gyrosoft.desktop"
