#!/usr/bin/env bash
# Time per frame of tcvol render on 1..4 MPI ranks against one process (docs/parallel-ranks.md,
# "Figures"): median frame ms, the slowest rank's render ms and the compositing ms, per image
# size, with the machine's load. usage: scripts/bench-ranks.sh [TCVOL] [VOLUME] [FRAMES]
set -euo pipefail
TCVOL=${1:-build/app/tcvol}
VOLUME=${2:-builtin:phantom}
FRAMES=${3:-9}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "# $VOLUME, $FRAMES frames orbiting 10 deg, shading on; $(nproc) cores; load: $(uptime | sed 's/.*load average: //')"
printf "%-9s %-22s %10s %14s %13s %14s\n" size run median_ms max_rank_ms composite_ms samples
for size in 256x256 512x512; do
  runs=("1 process, 2 threads|-|2" "1 process, 1 thread|-|1")
  for n in 1 2 3 4; do runs+=("$n rank(s) x 1 thread|$n|1"); done
  for r in "${runs[@]}"; do
    IFS='|' read -r label np threads <<<"$r"
    args=(render -v "$VOLUME" --size "$size" --shading --frames "$FRAMES" --threads "$threads" --stats "$work/s.json")
    if [ "$np" = - ]; then "$TCVOL" "${args[@]}" >/dev/null
    else mpirun --oversubscribe -np "$np" "$TCVOL" "${args[@]}" >/dev/null; fi
    python3 - "$work/s.json" "$size" "$label" <<'PY'
import json, statistics, sys
j = json.load(open(sys.argv[1]))
f = j["frames"]
rank = statistics.median(max(x["rank_ms"]) for x in f) if "rank_ms" in f[0] else float("nan")
comp = statistics.median(x["composite_ms"] for x in f) if "composite_ms" in f[0] else float("nan")
print(f"{sys.argv[2]:<9} {sys.argv[3]:<22} {j['median_ms']:10.1f} {rank:14.1f} {comp:13.2f} {f[0]['samples']:14d}")
PY
  done
done
echo "# load after: $(uptime | sed 's/.*load average: //')"
