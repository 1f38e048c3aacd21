#!/usr/bin/env bash
# Installs the Debian 12 packages sphwall builds and tests with (see README "Dependencies").
# Idempotent: packages already present are not touched, and apt is not called at all when
# nothing is missing.
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev
  libvtk9-dev
  libosmesa6-dev
  libavformat-dev libavcodec-dev libswscale-dev libavutil-dev
  ffmpeg
  fonts-dejavu-core
  libhdf5-dev
  libfmt-dev
  libgtest-dev libbenchmark-dev
  libtomlplusplus-dev
  libcli11-dev
  libmstch-dev libboost-dev
  nlohmann-json3-dev
  chromium
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO=sudo
  else
    echo "setup: missing packages (${missing[*]}) and not root; install them with apt-get as root" >&2
    exit 1
  fi
else
  SUDO=
fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup: apt-get not found; this script targets Debian 12. Install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
