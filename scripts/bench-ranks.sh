#!/usr/bin/env bash
# Time per frame of tcvol render on 1..4 MPI ranks against one process (docs/parallel-ranks.md,
# "Figures"): median frame ms, the slowest rank's render ms and the compositing ms, per image
# size, with the machine's load. usage: scripts/bench-ranks.sh [TCVOL] [VOLUME] [FRAMES]
#   scripts/bench-ranks.sh --memory [TCVOL] [N]: peak RSS per rank on 1, 2 and 4 ranks against
#   one process, for the N^3 phantom (default 1024) written as a raw file that each rank reads
#   its part of (docs/parallel-ranks.md, "What each rank holds"). Further arguments are added
#   to every render (--budget 200: the levels of detail); RANKS="4" picks the rank counts.
set -euo pipefail
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ "${1:-}" = --memory ]; then
  TCVOL=${2:-build/app/tcvol}
  N=${3:-1024}
  shift $(($# < 3 ? $# : 3))
  extra=("$@")
  echo "# builtin:phantom:$N as $work/p.raw (u8), one 256x256 shaded frame, one thread a rank${extra[*]:+, ${extra[*]}}; $(nproc) cores; load: $(uptime | sed 's/.*load average: //')"
  "$TCVOL" convert "builtin:phantom:$N" "$work/p.raw" >/dev/null
  args=(render -v "$work/p.raw" --dims "${N}x${N}x${N}" --type u8 --size 256x256 --shading --threads 1 --stats "$work/s.json" "${extra[@]}")
  /usr/bin/time -f "%M %e" -o "$work/time" "$TCVOL" "${args[@]}" >/dev/null
  read -r kib wall <"$work/time"
  single=$((kib * 1024))
  printf "%-22s %16s %10s %10s\n" run peak_rss_MiB x_single wall_s
  printf "%-22s %16.1f %10.3f %10s\n" "1 process" "$(python3 -c "print($single / 1048576)")" 1 "$wall"
  for n in ${RANKS:-1 2 4}; do
    /usr/bin/time -f "%M %e" -o "$work/time" mpirun --oversubscribe -np "$n" "$TCVOL" "${args[@]}" >/dev/null
    read -r kib wall <"$work/time"
    python3 - "$work/s.json" "$n" "$single" "$wall" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
single = float(sys.argv[3])
rss = [p["peak_rss_bytes"] for p in j["parts"]]
how = sorted(set(p["read"] for p in j["parts"]))
print(f"{sys.argv[2] + ' rank(s), max rank':<22} {max(rss) / 2**20:16.1f} {max(rss) / single:10.3f} {sys.argv[4]:>10}  (ranks: "
      + ", ".join(f"{r / 2**20:.0f}" for r in rss) + f" MiB; read: {', '.join(how)})")
PY
  done
  echo "# load after: $(uptime | sed 's/.*load average: //')"
  exit 0
fi
TCVOL=${1:-build/app/tcvol}
VOLUME=${2:-builtin:phantom}
FRAMES=${3:-9}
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
