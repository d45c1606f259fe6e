#!/usr/bin/env bash
# Installs the Debian packages bullet-hydro builds and runs with, if any is missing.
set -euo pipefail
packages=(cmake g++ make pkg-config libbullet-dev libeigen3-dev libassimp-dev libosmesa6-dev libgtest-dev
          libbenchmark-dev libfftw3-dev nlohmann-json3-dev libcli11-dev libhdf5-dev libnetcdf-dev libstb-dev ffmpeg
          python3-matplotlib pybind11-dev python3-dev python3-numpy python3-pytest
          openmpi-bin libopenmpi-dev  # MPI: bhydro sweep and bhydro bem under mpirun (optional at build time)
          clang libclang-rt-14-dev libomp-dev)  # the sanitizer and fuzz builds (docs/development.md)
# Optional: xarray for bhydro.bem(..., as_dataset=True) (a Debian package where the release has it).
apt-cache show python3-xarray >/dev/null 2>&1 && packages+=(python3-xarray)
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
