#!/usr/bin/env bash
# Installs gyropanel's build and test dependencies from Debian 12's own packages.
# Does nothing (no apt-get at all) when every package is already installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libsdl2-dev libimgui-dev libeigen3-dev libcli11-dev libtomlplusplus-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libgeographiclib-dev
  libexpat1-dev  # the XML parser of the GPX and KML track readers (gyropanel import)
  gpsbabel  # reads the exports back in the interop tests
  clang libclang-rt-14-dev
  clang-format  # scripts/check-format.sh, run by .ci/run
  fonts-dejavu-core
  xvfb xauth xdotool python3-xlib  # the live drag-and-drop test (tests/live/)
  python3  # the style and layer checks, and the manual page written from --help (packaging/)
  desktop-file-utils appstream  # validate the desktop entry and the metainfo (tests/packaging/)
  file  # dpkg-shlibdeps, which finds the .deb's dependencies (cpack, packaging/make-deb.sh)
)
# lintian, for packaging/make-deb.sh, only with --ci (it is large and only checks the package).
if [[ "${1:-}" == "--ci" ]]; then
  packages+=(lintian)
fi
# Extra tools for the documentation images (the editor screenshot) and benchmarks; only with --extras.
if [[ "${1:-}" == "--extras" ]]; then
  packages+=(imagemagick python3-numpy librsvg2-bin)  # librsvg2-bin: packaging/make-icons.sh
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
