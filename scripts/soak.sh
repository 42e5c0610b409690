#!/usr/bin/env bash
# Memory soak (README.md, "Reliability"): a scripted headless viewer session of random
# events over every panel, and a time-critical `tcvol render --budget` run of many frames.
# Each is run twice with the same input: cut after the warm-up, and in full. The peak RSS of
# the full run ("end") must stay within 5% plus 2 MB of the warm-up run's ("start"): memory
# that grew per frame or per event would show as a larger peak. Peaks, not samples taken at
# some moment, so the result does not depend on the machine's speed or load.
#
#   scripts/soak.sh [EVENTS] [FRAMES] [TCVOL]   defaults: 10000 events, 5000 frames, build/app/tcvol
#   TCVOL_SOAK_WINDOW=1 also runs the viewer in a real window under xvfb-run.
#   TCVOL_SOAK_PARTS="viewer render" (default; "window" is added by TCVOL_SOAK_WINDOW=1) picks
#   the parts, e.g. to run them side by side; TCVOL_SOAK_SIZE=WxH the viewer's window (640x480;
#   smaller hides widgets of the budget panel), TCVOL_SOAK_SCALE its render scale (0.5).
set -euo pipefail
cd "$(dirname "$0")/.."
events=${1:-10000}
frames=${2:-5000}
tcvol=${3:-build/app/tcvol}
work=${TCVOL_SOAK_DIR:-build/soak}
mkdir -p "$work"
[ -x "$tcvol" ] || { echo "soak: no tcvol at $tcvol (build first)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "soak: needs GNU time (Debian: time)" >&2; exit 2; }

# The events: every panel's widgets visited once, then random clicks, drags,
# wheels, double clicks and keys on the widgets of the panel shown. No combo box (view.stereo:
# an open combo takes the next click, so a tab click would only close it): stereo by its keys. Deterministic (awk's
# srand with a fixed seed). Actions that write files, open volumes or record paths are left
# out: they are meant to take memory.
gen() {  # gen COUNT WARMUP_ONLY
  awk -v n="$1" -v warmOnly="$2" 'BEGIN {
    srand(20261215);
    ntabs = split("tracker budget tf view help data", tabs, " ");
    w["tracker"] = "tracker.ball tracker.pad tracker.pitch tracker.roll tracker.x tracker.y tracker.yaw tracker.z tracker.reset view";
    w["budget"] = "budget.adaptive budget.emptyskip budget.level budget.optimal budget.region budget.shading budget.simd budget.slider budget.timecritical budget.plot view";
    w["tf"] = "tf.canvas tf.log tf.recolour view";
    w["view"] = "view.azimuth view.scale view.zoom view.reset view";
    w["help"] = "view";
    w["data"] = "data.current view";
    f = 2; count = 0;
    # Warm-up: each panel, each of its widgets clicked and dragged once, in anaglyph stereo
    # (its two full-size eyes, their refinement buffers and the composed image are the most
    # the worker holds at one render size).
    line("key 2", 3);
    for (t = 1; t <= ntabs; ++t) {
      tab = tabs[t]; line("click @tab." tab " 0.5 0.5", 4);
      m = split(w[tab], ws, " ");
      # Sliders to both ends and back: the largest render size, zoom and budget the random
      # part can reach (the depth buffers and images follow the render size) are in the peak.
      for (i = 1; i <= m; ++i) {
        line("click @" ws[i] " 0.5 0.5", 4); line("drag @" ws[i] " 0.3 0.5 0.7 0.5 3", 7);
        line("drag @" ws[i] " 0.5 0.5 1 1 3", 7); line("drag @" ws[i] " 0.5 0.5 0 0 3", 7);
        line("drag @" ws[i] " 0.5 0.5 0.5 0.5 3", 7);
      }
      line("move @view 0.5 0.5", 1); line("wheel 1", 1); line("wheel -1", 1);
    }
    # Every key of the random part once (a stereo mode allocates the second view).
    line("key 2", 3); line("key 3", 3); line("key 1", 3); line("key equal", 3); line("key minus", 3);
    tab = "help"; line("click @tab.help 0.5 0.5", 4);
    # The warm-up run goes on through the first tenth of the random events (as the render
    # part warms up on a tenth of its frames): what a long run allocates once (TF points,
    # render sizes, stereo buffers, ImGui state) is in its peak, and the full run is the same
    # script continued.
    # Both runs read the same script (the parsed events take memory too: ~0.5 KB each), the
    # warm-up one with a quit after its share.
    warm = int(n / 10);
    count = 0;
    while (count < n) {
      if (warmOnly && count == warm && !quitted) { print f, "quit"; quitted = 1 }
      r = rand();
      if (r < 0.08) { tab = tabs[1 + int(rand() * ntabs)]; line("click @tab." tab " 0.5 0.5", 4); continue }
      m = split(w[tab], ws, " ");
      wd = ws[1 + int(rand() * m)];
      x = sprintf("%.2f", rand()); y = sprintf("%.2f", rand());
      if (r < 0.40) line("click @" wd " " x " " y, 4);
      else if (r < 0.65) { s = 1 + int(rand() * 5); line(sprintf("drag @%s %s %s %.2f %.2f %d", wd, x, y, rand(), rand(), s), s + 4) }
      else if (r < 0.85) {  # over the view (zoom) or the pad (z): a wheel over a panel scrolls widgets away
        line("move @" (tab == "tracker" && rand() < 0.5 ? "tracker.pad" : "view") " " x " " y, 1);
        line(sprintf("wheel %d", int(rand() * 7) - 3), 1);
      }
      else if (r < 0.92) line("dclick @view " x " " y, 6);
      else { k = int(rand() * 5); line(k == 0 ? "key equal" : k == 1 ? "key minus" : "key " (k - 1), 3) }  # zoom; stereo 1-3
    }
    print f + 2, "quit";
  }
  function line(text, len) { print f, text; f += len; ++count }'
}

peak() { /usr/bin/time -f %M -o "$work/rss" "$@" > "$work/log" 2>&1 || { cat "$work/log" >&2; exit 1; }; cat "$work/rss"; }

status=0
check() {  # check NAME START_KB END_KB
  local limit=$(( $2 + $2 / 20 + 2048 ))
  if [ "$3" -le "$limit" ]; then verdict=flat; else verdict="GREW (limit ${limit} KB)"; status=1; fi
  printf 'soak %-18s RSS after warm-up %7d KB, at the end %7d KB (%+.1f%%): %s\n' "$1" "$2" "$3" \
    "$(awk -v a="$2" -v b="$3" 'BEGIN { print 100 * (b - a) / a }')" "$verdict"
}

gen "$events" 1 > "$work/warmup.events"
gen "$events" 0 > "$work/soak.events"
parts=" ${TCVOL_SOAK_PARTS:-viewer render} "
[ "${TCVOL_SOAK_WINDOW:-0}" = 1 ] && parts+="window "
size=${TCVOL_SOAK_SIZE:-640x480}
scale=${TCVOL_SOAK_SCALE:-0.5}
nevents=$(grep -vc quit "$work/soak.events" || true)
# A run that stopped early (a quit key, an error) would measure nothing: each must run to the
# script's end.
ran() {  # ran EVENTS_FILE
  local want got
  want=$(( $(grep -m1 ' quit$' "$1" | cut -d' ' -f1) + 1 ))
  got=$(grep -oE '^(headless|window): [0-9]+' "$work/log" | grep -oE '[0-9]+$' || echo 0)
  [ "$got" = "$want" ] || { echo "soak: ran $got of $want frames of $1" >&2; cat "$work/log" >&2; exit 1; }
}

if [[ $parts == *" viewer "* ]]; then
  view=(view --headless -v builtin:spheres --size "$size" --render-scale "$scale")
  start=$(peak "$tcvol" "${view[@]}" --events "$work/warmup.events")
  ran "$work/warmup.events"
  end=$(peak "$tcvol" "${view[@]}" --events "$work/soak.events")
  ran "$work/soak.events"
  check "viewer($nevents ev)" "$start" "$end"
fi

if [[ $parts == *" window "* ]]; then
  win=(xvfb-run -a -s "-screen 0 1024x768x24" "$tcvol" view -v builtin:spheres --size "$size" --render-scale "$scale")
  start=$(peak "${win[@]}" --events "$work/warmup.events")
  ran "$work/warmup.events"
  end=$(peak "${win[@]}" --events "$work/soak.events")
  ran "$work/soak.events"
  check "window($nevents ev)" "$start" "$end"
fi

if [[ $parts == *" render "* ]]; then
  render=(render -v builtin:marschner-lobb --size 256x256 --budget 20)
  warm=$(( frames / 10 > 20 ? frames / 10 : 20 ))
  start=$(peak "$tcvol" "${render[@]}" --frames "$warm")
  end=$(peak "$tcvol" "${render[@]}" --frames "$frames")
  check "render($frames fr)" "$start" "$end"
fi
exit $status
