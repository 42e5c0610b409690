#!/usr/bin/env bash
# Memory, open time, TF re-preparation and the worst frame under a budget, for ch2, ch2better
# and the 1024^3 phantom (docs/renderer.md, "Memory"), and the phantom's open as a raw file. Prints and records to
# bench/results/memory.txt. Usage: scripts/bench-memory.sh [TCVOL_BINARY] [--quick]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/app/tcvol}
quick=${2:-}
out=bench/results/memory.txt
vols=(/usr/share/mricron/templates/ch2.nii.gz /usr/share/mricron/templates/ch2better.nii.gz)
[ "$quick" = --quick ] && big=builtin:phantom:384 || big=builtin:phantom:1024
vols+=("$big")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
{
  echo "# tcvol memory bench, $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores"
  echo "load before: $(uptime | sed 's/.*load average: //')"
  for v in "${vols[@]}"; do
    echo "## $v"
    /usr/bin/time -f "info --memory: %e s wall, peak RSS %M KiB" "$bin" info --memory --shading "$v" 2>&1
    /usr/bin/time -f "render (one frame, 512x512 shaded): %e s wall, peak RSS %M KiB" \
      "$bin" render -v "$v" --size 512x512 --shading --stats "$tmp/one.json" >/dev/null 2>"$tmp/time1" || true
    cat "$tmp/time1"
    python3 -c "import json;d=json.load(open('$tmp/one.json'));print('  first image %.0f ms after the command started (read %.0f ms)'%(d['first_image_ms'],d['read_ms']))"
    /usr/bin/time -f "render --budget 33 (60 frames of an orbit, 512x512 shaded): %e s wall, peak RSS %M KiB" \
      "$bin" render -v "$v" --size 512x512 --shading --budget 33 --frames 60 --orbit 3 --stats "$tmp/b.json" >/dev/null 2>"$tmp/time2" || true
    cat "$tmp/time2"
    python3 -c "
import json;d=json.load(open('$tmp/b.json'));ms=sorted(f['ms'] for f in d['frames'])
within=sum(1 for m in ms if m<=1.1*33)/len(ms)
print('  budget 33 ms: worst frame %.1f ms, median %.1f ms, %.1f%% within 1.1x the budget, first image %.0f ms'%(ms[-1],ms[len(ms)//2],100*within,d['first_image_ms']))"
  done
  # The same phantom as a headerless raw file (written once, then in the page cache): the
  # raw read path's open time (README, "Opening a large volume").
  n=${big##*:}
  raw=$tmp/phantom$n.raw
  "$bin" convert "$big" "$raw" >/dev/null
  cat "$raw" >/dev/null
  echo "## $raw (--dims ${n}x${n}x${n} --type u8), load $(uptime | sed 's/.*load average: //')"
  /usr/bin/time -f "render (one frame, 512x512 shaded): %e s wall, %U s user, %S s sys, peak RSS %M KiB, %R minor faults" \
    "$bin" render -v "$raw" --dims "${n}x${n}x${n}" --type u8 --size 512x512 --shading --stats "$tmp/raw.json" >/dev/null 2>"$tmp/time3" || true
  cat "$tmp/time3"
  python3 -c "import json;d=json.load(open('$tmp/raw.json'));print('  first image %.0f ms after the command started (read %.0f ms)'%(d['first_image_ms'],d['read_ms']))"
  echo "load after: $(uptime | sed 's/.*load average: //')"
} | tee "$out"
