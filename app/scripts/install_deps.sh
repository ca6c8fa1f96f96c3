#!/usr/bin/env bash
# Installs the Debian 12 packages the build, the app and the tests need (only the missing ones).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git clang-format
  libeigen3-dev libbox2d-dev libbullet-dev nlohmann-json3-dev libcli11-dev
  libimgui-dev libglfw3-dev libosmesa6-dev libstb-dev python3-glad
  libpng-dev libisal-dev libegl1 libegl-mesa0 libegl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xdotool imagemagick xauth x11-utils
  slurm-wlm munge parallel  # sweeps: the single-node Slurm cluster test and GNU parallel
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
