#!/usr/bin/env bash
# Installs every Debian package bfsph builds, tests or plots with. Idempotent: packages already
# present are skipped, so `make test` can call it on every run at no cost.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libcgal-dev libgmp-dev libmpfr-dev
  libeigen3-dev libsuitesparse-dev
  libhypre-dev libopenmpi-dev  # BoomerAMG, the multigrid PPE preconditioner (one MPI rank)
  libgmsh-dev gmsh
  libhdf5-dev hdf5-tools
  libvtk9-dev
  libgtest-dev
  libtoml11-dev libcli11-dev
  nlohmann-json3-dev  # summary.json, operators.json
  gnuplot-nox
  python3-h5py python3-numpy
  clang libclang-rt-dev  # make fuzz: clang++ with libFuzzer and the sanitizer runtimes
  time
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
