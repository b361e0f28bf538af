#!/usr/bin/env bash
# Installs the Debian 12 packages cgcm builds and tests with. Idempotent: it asks dpkg
# which packages are missing and installs only those (a second run costs ~1 s).
# Root runs apt directly; anyone else goes through sudo.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config   # toolchain
  libeigen3-dev            # small tensors, sparse linear algebra
  libboost-dev             # Boost.Math headers: TOMS 748 root finding (solver/physics), Student t quantiles (figures/fit)
  libfftw3-dev             # FFT preconditioner of the gas pressure solver
  libvtk9-dev              # VTK XML writers for ParaView (.vtp/.vti); also python3-vtk9 for readback tests
  libhdf5-openmpi-dev      # snapshots, checkpoints: the one HDF5 cgcm links (Open MPI flavour), for the serial
                           # writers and the collective MPI-IO ones of a decomposed run (never beside serial libhdf5)
  libsundials-dev          # CVODE / KINSOL / ARKODE for the PTE and two-fluid ODE checks
  libopenmpi-dev openmpi-bin  # domain decomposition (mpi-labelled tests)
  libhypre-dev             # distributed pressure solve (Struct PCG + PFMG) of the domain decomposition
  libgtest-dev libgmock-dev   # unit and physics tests
  libbenchmark-dev         # bench/
  libtoml11-dev            # scene files
  libcli11-dev             # the cgcm command line
  libfmt-dev               # formatting and log lines
  nlohmann-json3-dev       # JSON output of `cgcm info --json`, `cgcm closures`, run summaries
  gnuplot-nox              # PNG plots written by `make reproduce`
  xvfb xauth               # headless X for the VTK snapshot renderings of `make reproduce`
  python3                  # Debian's interpreter (/usr/bin/python3) for the tests and `make reproduce`
)
# The Python modules the project imports, each with its package: scripts/python-modules.txt
# (tests/deps/python_imports_test.py keeps that list complete).
here=$(cd "$(dirname "$0")" && pwd)
while read -r module package _; do
  case "$module" in ''|'#'*) continue ;; esac
  packages+=("$package")
done < "$here/python-modules.txt"

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then SUDO=(); else SUDO=(sudo); fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -qq
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
