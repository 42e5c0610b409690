#!/usr/bin/env bash
# Regenerates the viewer's golden screenshots (assets/golden/*.png) with the tcvol of a
# build folder (default: build). The screenshot tests never write them; run this only when
# a change to the UI or the renderer is meant to change what the default scene looks like,
# look at the new images, and commit them with that change.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
tcvol="$build/app/tcvol"
[ -x "$tcvol" ] || { echo "update-golden: $tcvol not built" >&2; exit 1; }
mkdir -p "$root/assets/golden"
# The same command as ViewerScreenshot.DefaultSceneMatchesGolden.
"$tcvol" view --headless --size 480x320 --frames 3 --screenshot "$root/assets/golden/view-default.png"
echo "update-golden: wrote assets/golden/view-default.png"
