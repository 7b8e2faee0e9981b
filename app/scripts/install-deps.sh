#!/usr/bin/env bash
# Installs the Debian 12 packages LPS Studio builds and tests with. Idempotent and quiet:
# apt runs only when something is missing.
set -euo pipefail

PACKAGES=(
  cmake g++ make ccache pkg-config clang-format  # clang-format: the format check in .ci/run
  qtbase5-dev libqt5opengl5-dev libvtk9-qt-dev libvtk9-dev
  libopencv-dev libhdf5-dev libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libtorch-dev libgtest-dev libgmock-dev libbenchmark-dev
  libopenblas0-openmp  # LibTorch links the reference BLAS otherwise: 14x slower matmul
  xvfb xauth libgl1-mesa-dri mesa-utils
  libzip-dev unzip python3-numpy
  libsqlite3-dev  # the project database: review state, scan locks (model/workflow)
  openmpi-bin libopenmpi-dev  # `mpirun -np N lps predict|eval` (optional: LPS_WITH_MPI)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "Installing: ${missing[*]}"
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
