#!/usr/bin/env bash
# Installs the Debian 12 packages WLTCL builds and tests with. Idempotent: asks apt only for the
# packages that are not installed yet, so a re-run on a ready machine changes nothing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache clang-format clang libclang-rt-14-dev
  qt6-base-dev qt6-tools-dev qt6-l10n-tools qt6-tools-dev-tools libqt6opengl6-dev libqt6sql6-sqlite
  libvtk9-dev libpcl-dev libceres-dev libmodbus-dev libeigen3-dev nlohmann-json3-dev
  libembree-dev libtinygltf-dev zlib1g-dev
  libgtest-dev googletest libbenchmark-dev
  xvfb xauth libgl1-mesa-dri libglx-mesa0
  mbpoll python3-pymodbus python3-serial-asyncio
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "[deps] all ${#packages[@]} packages already installed"
  exit 0
fi

echo "[deps] installing ${#missing[@]} missing packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "[deps] error: installing packages needs root (run as root or through sudo)" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "[deps] done"
