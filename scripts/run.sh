#!/usr/bin/env bash
# Installs what is missing, builds (Release) and starts tcvol on a built-in dataset.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh --run
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
if ./build/app/tcvol --help 2>/dev/null | grep -q ' view'; then
  exec ./build/app/tcvol view builtin:efield "$@"
fi
./build/app/tcvol render -v builtin:efield --size 512x512 --azimuth 30 --elevation 20 --shading \
  --out efield.png --stats efield.json
echo "tcvol: wrote $(pwd)/efield.png (the viewer is not built in this version)"
