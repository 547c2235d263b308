#!/usr/bin/env bash
# Installs the Debian packages tmdfe needs, only those missing. Safe to re-run.
# Must work on a fresh Debian 12 machine as root (or with sudo available).
#   scripts/install-deps.sh            the packages below (build and tests)
#   scripts/install-deps.sh PKG...     those packages instead (install-bench-deps.sh)
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libsuitesparse-dev libspectra-dev libmetis-dev libopenblas-dev
  coinor-libipopt-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libfftw3-dev libnlopt-cxx-dev libmumps-seq-dev libgtest-dev googletest
  ccache
  python3-jsonschema python3-yaml  # the case-schema test (tests/schema/, /usr/bin/python3)
  chromium  # the report's browser test (tests/study/report_browser_test.py)
  zlib1g-dev python3-meshio  # compressed VTU; the VTU read-back test (tests/app/)
  # the PETSc/SLEPc backend (tmdfe run --backend petsc, docs/petsc-backend.md): PETSc and
  # SLEPc 3.18 with MUMPS, PT-Scotch and OpenMPI; its tests run on 2 ranks (tests/petsc/)
  libpetsc-real3.18-dev libslepc-real3.18-dev openmpi-bin
)
[ $# -gt 0 ] && packages=("$@")

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "tmdfe: installing missing packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo_cmd=(sudo); else
    echo "tmdfe: need root to install: apt-get install ${missing[*]}" >&2; exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
