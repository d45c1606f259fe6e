#!/usr/bin/env bash
# Installs the Debian packages bullet-hydro builds and runs with, if any is missing.
set -euo pipefail
packages=(cmake g++ make pkg-config libbullet-dev libeigen3-dev libassimp-dev libosmesa6-dev libgtest-dev
          libbenchmark-dev libfftw3-dev nlohmann-json3-dev libcli11-dev libhdf5-dev libnetcdf-dev libstb-dev ffmpeg
          python3-matplotlib
          clang libclang-rt-14-dev libomp-dev)  # the sanitizer and fuzz builds (docs/development.md)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bullet-hydro: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
