#!/usr/bin/env bash
# Installs the Debian packages floquet needs, only those that are missing.
# Works as root on a fresh Debian 12 machine (uses sudo when not root).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev liblapacke-dev libopenblas-dev libopenblas-pthread-dev libslicot-dev gfortran
  libyaml-cpp-dev libcli11-dev libgtest-dev libgmock-dev
  libboost-dev libmuparser-dev libspectra-dev libsuitesparse-dev python3-scipy python3-matplotlib
  libopenmpi-dev openmpi-bin
  libpagmo-dev libnlopt-dev libnlopt-cxx-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml
  clang clang-format libclang-rt-14-dev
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

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
