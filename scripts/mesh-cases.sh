#!/usr/bin/env bash
# Regenerates the committed Gmsh meshes cases/meshes/*.msh from their .geo files.
# Gmsh is not a build or test dependency (the .msh files are committed); this installs the
# Debian package gmsh only when it is missing. Safe to re-run.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v gmsh >/dev/null 2>&1; then
  echo "tmdfe: installing gmsh"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo_cmd=(sudo); else
      echo "tmdfe: need root to install: apt-get install gmsh" >&2; exit 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends gmsh
fi

for geo in cases/meshes/*.geo; do
  msh="${geo%.geo}.msh"
  # -2: surface mesh; the .geo sets MSH 4.1 ASCII. -v 2: warnings and errors only.
  gmsh -2 -format msh41 -v 2 "$geo" -o "$msh"
  echo "tmdfe: wrote $msh"
done
