#!/usr/bin/env bash
# Renders the same configurations with two tcvol binaries and compares the images byte for
# byte (PNG and PFM) and the frame statistics that do not depend on the clock (samples,
# pixels, boundary cells, level). For changes that must not change any image:
#   scripts/compare-binaries.sh OLD_TCVOL NEW_TCVOL [WORKDIR]
# Prints one line per configuration and exits 1 if anything differs.
set -euo pipefail
old=${1:?usage: compare-binaries.sh OLD_TCVOL NEW_TCVOL [WORKDIR]}
new=${2:?usage: compare-binaries.sh OLD_TCVOL NEW_TCVOL [WORKDIR]}
work=${3:-$(mktemp -d)}
mkdir -p "$work"
ch2=/usr/share/mricron/templates/ch2.nii.gz
brain=/usr/share/doc/libvolpack1-dev/examples/brainsmall.den

configs=(
  "efield|-v builtin:efield --size 256x256 --azimuth 30 --elevation 20"
  "efield-shaded|-v builtin:efield --size 256x256 --azimuth 30 --elevation 20 --shading"
  "efield-brute|-v builtin:efield --size 128x128 --mode brute --shading"
  "efield-reference|-v builtin:efield --size 64x64 --mode reference --azimuth 45"
  "efield-noaccel|-v builtin:efield --size 128x128 --optimal-interpolation false --adaptive-depth false --empty-skip false --simd false"
  "efield-adaptive-image|-v builtin:efield --size 128x128 --image-region 3 --schedule balanced"
  "ml|-v builtin:marschner-lobb --size 256x256 --azimuth 10 --elevation 35"
  "ml-shaded|-v builtin:marschner-lobb --size 256x256 --azimuth 10 --elevation 35 --shading"
  "spheres-bg|-v builtin:spheres --size 128x128 --azimuth 200 --zoom 1.5 --pan-x 7 --pan-y -3"
  "ch2|-v $ch2 --size 256x256 --azimuth 30 --elevation 20"
  "ch2-shaded|-v $ch2 --size 256x256 --azimuth 30 --elevation 20 --shading"
  "ch2-orbit|-v $ch2 --size 128x128 --frames 4 --orbit 7.5 --azimuth 0.1"
  "ch2-level1|-v $ch2 --size 256x256 --level 1 --frames 3 --shading"
  "ch2-level3|-v $ch2 --size 256x256 --level 3 --frames 3 --azimuth 60"
  "ch2-level5-ml|-v builtin:marschner-lobb --size 128x128 --level 5 --frames 2"
  "brainsmall|-v $brain --size 256x256 --azimuth 90"
  "brainsmall-shaded|-v $brain --size 256x256 --azimuth 90 --elevation -30 --shading"
  "brainsmall-level2|-v $brain --size 256x256 --level 2 --frames 3"
)

# The clock-free part of a stats file: every frame's counts and level.
counts() {
  python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(json.dumps([{k: f[k] for k in ("samples","samples_needed","viable_pixels","cast_pixels","boundary_cells","level")} for f in j["frames"]]))' "$1"
}

fail=0
for c in "${configs[@]}"; do
  name=${c%%|*}
  read -r -a args <<<"${c#*|}"
  for side in old new; do
    bin=$old
    [ "$side" = new ] && bin=$new
    "$bin" render "${args[@]}" --out "$work/$name.$side.png" --pfm "$work/$name.$side.pfm" \
      --stats "$work/$name.$side.json" >/dev/null
  done
  verdict=""
  cmp -s "$work/$name.old.png" "$work/$name.new.png" || verdict+=" PNG"
  cmp -s "$work/$name.old.pfm" "$work/$name.new.pfm" || verdict+=" PFM"
  [ "$(counts "$work/$name.old.json")" = "$(counts "$work/$name.new.json")" ] || verdict+=" frame-counts"
  if [ -n "$verdict" ]; then verdict="DIFFERS:$verdict"; fail=1; else verdict="bitwise equal (PNG, PFM, counts)"; fi
  printf '%-24s %s\n' "$name" "$verdict"
done
exit $fail
