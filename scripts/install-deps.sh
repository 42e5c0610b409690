#!/usr/bin/env bash
# Installs the Debian 12 packages tcvol needs to build, test, view and benchmark
# (--run: only what building and running the viewer needs).
# Works as root or as a user with sudo; installs only what is missing.
set -euo pipefail

# What building and running the viewer needs (scripts/run.sh: install-deps.sh --run) ...
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libgtest-dev libgmock-dev libbenchmark-dev
  libglm-dev libglfw3-dev libimgui-dev libosmesa6-dev libgl-dev
  libteem-dev libnifti2-dev zlib1g-dev
  libgdcm-dev libtiff-dev libvtk9-dev
  libstb-dev libcli11-dev nlohmann-json3-dev
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  mricron-data libvolpack1-dev
  python3
)
# ... and what only the tests need (the default; scripts/test.sh):
# openmpi-bin, libopenmpi-dev and paraview-dev (for IceT, its compositing library): tcvol render
# under mpirun (docs/parallel-ranks.md; without them the build leaves that part out with a
# message); paraview-dev is ~100 packages, ~890 MB. clang with its sanitizer runtime and
# OpenMP: the sanitizer and fuzz build. xvfb: the viewer in a real window; time: the soak.
if [ "${1:-}" != --run ]; then
  PACKAGES+=(openmpi-bin libopenmpi-dev paraview-dev clang libclang-rt-14-dev libomp-dev xvfb xauth time)
fi
# libvtk9-dev (MetaImage, .vti, NIfTI-2; docs/file-formats.md) brings python3-vtk9 with it;
# the benchmark's VTK peer needs numpy as well: set TCVOL_WITH_VTK=1 to install it.
if [ "${TCVOL_WITH_VTK:-0}" = 1 ]; then PACKAGES+=(python3-vtk9 python3-numpy); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then SUDO=(); else
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -qq
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
