#!/usr/bin/env bash
# Installs the Debian 12 packages wearlab needs, only those that are missing (npm bundles three.js
# into the trial viewer at build time; chromium runs the viewer's browser test; clang-format
# checks the layout, scripts/format.sh).
set -euo pipefail

packages=(
  g++ cmake make git pkg-config
  libbullet-dev libeigen3-dev liburdfdom-dev liburdfdom-headers-dev libassimp-dev
  libsundials-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  python3 python3-matplotlib python3-pandas
  pybind11-dev python3-dev python3-numpy python3-pytest
  npm chromium
  clang-format
)

missing=()
for p in "${packages[@]}"; do
  # an npm that came with another Node.js (NodeSource's nodejs bundles it) is fine as it is
  if [ "$p" = npm ] && command -v npm >/dev/null 2>&1; then continue; fi
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "wearlab: all dependencies are installed" >&2
  exit 0
fi

echo "wearlab: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
