#!/usr/bin/env python3
"""Plot of `tcvol bench-budget`'s results: mean PSNR against the frame budget, one panel per
volume and camera path, one line per policy, each point labelled with the share of frames
within 1.1x the budget. Reads budget.csv, writes an SVG (standard library only).

    python3 bench/plot_budget.py bench/results/budget.csv bench/results/budget.svg
"""
import csv
import math
import os
import sys
from collections import defaultdict
from xml.sax.saxutils import escape

COLOURS = {"controller": "#1f77b4", "fixed-level": "#7f7f7f", "vtk-isd": "#d62728"}
PW, PH, ML, MR, MT, MB = 460, 300, 54, 14, 34, 44


def panel(x0, y0, title, series, budgets, lo, hi):
    out = [f'<text x="{x0 + ML}" y="{y0 + 20}" font-size="13">{escape(title)}</text>']
    w, h = PW - ML - MR, PH - MT - MB
    bx, by = x0 + ML, y0 + MT
    lb0, lb1 = math.log(min(budgets)), math.log(max(budgets))
    X = lambda b: bx + w * (math.log(b) - lb0) / (lb1 - lb0 or 1)
    Y = lambda p: by + h * (1 - (p - lo) / (hi - lo or 1))
    out.append(f'<rect x="{bx}" y="{by}" width="{w}" height="{h}" fill="none" stroke="#999"/>')
    for b in budgets:
        out.append(f'<line x1="{X(b):.1f}" y1="{by + h}" x2="{X(b):.1f}" y2="{by + h + 4}" stroke="#333"/>')
        out.append(f'<text x="{X(b):.1f}" y="{by + h + 16}" text-anchor="middle">{b:g}</text>')
    for p in range(int(math.ceil(lo / 5) * 5), int(hi) + 1, 5):
        out.append(f'<line x1="{bx - 4}" y1="{Y(p):.1f}" x2="{bx + w}" y2="{Y(p):.1f}" stroke="#eee"/>')
        out.append(f'<text x="{bx - 6}" y="{Y(p) + 4:.1f}" text-anchor="end">{p}</text>')
    out.append(f'<text x="{bx + w / 2}" y="{by + h + 34}" text-anchor="middle">frame budget, ms (log)</text>')
    out.append(f'<text x="{x0 + 14}" y="{by + h / 2}" transform="rotate(-90 {x0 + 14} {by + h / 2})" '
               'text-anchor="middle">mean PSNR, dB</text>')
    for policy, pts in sorted(series.items()):
        pts = sorted(pts)
        c = COLOURS.get(policy, "#2ca02c")
        path = " ".join(f"{'M' if i == 0 else 'L'}{X(b):.1f},{Y(p):.1f}" for i, (b, p, _) in enumerate(pts))
        out.append(f'<path d="{path}" fill="none" stroke="{c}" stroke-width="1.6"/>')
        for b, p, within in pts:
            out.append(f'<circle cx="{X(b):.1f}" cy="{Y(p):.1f}" r="3" fill="{c}"/>')
            out.append(f'<text x="{X(b) + 4:.1f}" y="{Y(p) - 5:.1f}" font-size="9" fill="{c}">{within:.0f}%</text>')
    return out


def read(src):
    data = defaultdict(lambda: defaultdict(list))
    try:
        with open(src, newline="") as f:
            for n, r in enumerate(csv.DictReader(f), start=2):
                try:
                    psnr = float(r["mean_psnr"])
                    point = (float(r["budget_ms"]), psnr, 100 * float(r["within_1.1"]))
                    key = (os.path.basename(r["volume"]).split(".")[0], r["path"].replace(".path", ""))
                    policy = r["policy"]
                except KeyError as e:
                    sys.exit(f"{src}: no column {e} (not a tcvol bench-budget budget.csv?)")
                except (TypeError, ValueError):
                    sys.exit(f"{src}:{n}: not a number where one is expected")
                if math.isfinite(psnr) and psnr > 0 and point[0] > 0:  # else: a run without references
                    data[key][policy].append(point)
    except OSError as e:
        sys.exit(f"{src}: {e.strerror}")
    return data


def main(src, dst):
    data = read(src)
    if not data:
        sys.exit(f"{src}: no rows with a PSNR (was the bench run with --no-reference?)")
    budgets = sorted({b for s in data.values() for pts in s.values() for b, _, _ in pts})
    psnrs = [p for s in data.values() for pts in s.values() for _, p, _ in pts]
    lo, hi = math.floor(min(psnrs) / 5) * 5, math.ceil(max(psnrs) / 5) * 5
    cols = 2
    rows = (len(data) + cols - 1) // cols
    W, H = cols * PW, 46 + rows * PH
    s = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="11">',
         '<rect width="100%" height="100%" fill="white"/>',
         '<text x="12" y="22" font-size="15">tcvol bench-budget: mean PSNR against the frame budget '
         '(labels: frames within 1.1x the budget)</text>']
    lx = W - 330
    for policy, c in COLOURS.items():
        s.append(f'<line x1="{lx}" y1="36" x2="{lx + 18}" y2="36" stroke="{c}" stroke-width="2"/>'
                 f'<text x="{lx + 22}" y="40">{policy}</text>')
        lx += 105
    for i, (key, series) in enumerate(sorted(data.items())):
        s += panel((i % cols) * PW, 40 + (i // cols) * PH, f"{key[0]}, {key[1]} path", series, budgets, lo, hi)
    s.append("</svg>")
    tmp = dst + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(s) + "\n")
    os.replace(tmp, dst)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_budget.py budget.csv out.svg")
    main(sys.argv[1], sys.argv[2])
