#!/usr/bin/env bash
# Adds Gyrosoft to the desktop's application menu for the current user (Linux, freedesktop.org).
# Usage: packaging/linux/install-desktop-entry.sh [path/to/gyrosoft]
# Without an argument it uses the gyrosoft of the virtual environment in .venv beside it.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
exec_path="${1:-$root/.venv/bin/gyrosoft}"
if [ ! -x "$exec_path" ]; then
  echo "No gyrosoft program at $exec_path: install it first (see README.md) or give its path." >&2
  exit 1
fi
data="${XDG_DATA_HOME:-$HOME/.local/share}"
mkdir -p "$data/applications" "$data/icons/hicolor/scalable/apps"
sed "s|@EXEC@|\"$exec_path\"|" "$here/gyrosoft.desktop.in" > "$data/applications/gyrosoft.desktop"
cp "$root/resources/icons/gyrosoft.svg" "$data/icons/hicolor/scalable/apps/gyrosoft.svg"
echo "Installed $data/applications/gyrosoft.desktop"
