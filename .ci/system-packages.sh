#!/usr/bin/env bash
# Installs the system libraries Qt (PySide6) needs, when the machine lacks them: those of the
# offscreen platform (tests, screenshots) and of the X11 (xcb) platform that shows the window.
# A desktop Linux has them all; a bare server or container usually does not. Debian/Ubuntu only:
# elsewhere it names what is missing and leaves the installing to you.
set -euo pipefail

# shared library -> Debian package that provides it
declare -A PROVIDER=(
  [libEGL.so.1]=libegl1
  [libGL.so.1]=libgl1
  [libOpenGL.so.0]=libopengl0
  [libxkbcommon.so.0]=libxkbcommon0
  [libfontconfig.so.1]=libfontconfig1
  [libfreetype.so.6]=libfreetype6
  [libglib-2.0.so.0]=libglib2.0-0
  [libdbus-1.so.3]=libdbus-1-3
  [libX11.so.6]=libx11-6
  [libzstd.so.1]=libzstd1
  [libX11-xcb.so.1]=libx11-xcb1
  [libxcb.so.1]=libxcb1
  [libxcb-cursor.so.0]=libxcb-cursor0
  [libxcb-icccm.so.4]=libxcb-icccm4
  [libxcb-image.so.0]=libxcb-image0
  [libxcb-keysyms.so.1]=libxcb-keysyms1
  [libxcb-randr.so.0]=libxcb-randr0
  [libxcb-render.so.0]=libxcb-render0
  [libxcb-render-util.so.0]=libxcb-render-util0
  [libxcb-shape.so.0]=libxcb-shape0
  [libxcb-shm.so.0]=libxcb-shm0
  [libxcb-sync.so.1]=libxcb-sync1
  [libxcb-util.so.1]=libxcb-util1
  [libxcb-xfixes.so.0]=libxcb-xfixes0
  [libxcb-xkb.so.1]=libxcb-xkb1
  [libxkbcommon-x11.so.0]=libxkbcommon-x11-0
)

missing=()
for lib in "${!PROVIDER[@]}"; do
  # ldconfig -p lists "<tab>libname.so.N (arch) => path"
  if ! /sbin/ldconfig -p 2>/dev/null | grep -q "[[:space:]]${lib} "; then
    missing+=("${PROVIDER[$lib]}")
  fi
done
# Fonts, so that text is drawn in offscreen renderings (screenshots, exported pictures).
if ! command -v fc-list >/dev/null 2>&1 || [ -z "$(fc-list 2>/dev/null | head -n 1)" ]; then
  missing+=(fonts-dejavu-core fontconfig)
fi
# Debian and Ubuntu ship venv separately from Python.
if ! python3 -c "import ensurepip, venv" >/dev/null 2>&1; then
  missing+=(python3-venv)
fi

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "Installing system packages Qt needs: ${missing[*]}"
if ! command -v apt-get >/dev/null 2>&1; then
  echo "No apt-get here: install the equivalents of ${missing[*]} with your package manager." >&2
  exit 1
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
