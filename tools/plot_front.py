#!/usr/bin/env python3
"""Front length over time from afpack report.json files, as an SVG line chart.

    tools/plot_front.py OUT.svg LABEL=report.json [LABEL=report.json ...]

Standard library only. Each report's "front_length" holds [particles placed, front nodes]
samples (afpack records one every 16 placements, halving the density past 1024 samples).
"""
import json
import sys

COLORS = ["#4e79a7", "#e15759", "#59a14f", "#f28e2b"]


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    series = []
    for arg in argv[2:]:
        label, _, path = arg.partition("=")
        with open(path) as f:
            series.append((label, json.load(f)["front_length"]))
    xmax = max(p[0] for _, s in series for p in s) or 1
    ymax = max(p[1] for _, s in series for p in s) or 1
    w, h, m = 640, 360, 50
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<line x1="{m}" y1="{h-m}" x2="{w-m}" y2="{h-m}" stroke="black"/>',
           f'<line x1="{m}" y1="{m}" x2="{m}" y2="{h-m}" stroke="black"/>',
           f'<text x="{w/2}" y="{h-12}" text-anchor="middle">particles placed (max {xmax})</text>',
           f'<text x="14" y="{h/2}" transform="rotate(-90 14 {h/2})" text-anchor="middle">front nodes (max {ymax})</text>']
    for k, (label, s) in enumerate(series):
        pts = " ".join(f"{m + (w-2*m)*x/xmax:.1f},{h-m - (h-2*m)*y/ymax:.1f}" for x, y in s)
        c = COLORS[k % len(COLORS)]
        out.append(f'<polyline fill="none" stroke="{c}" stroke-width="1.5" points="{pts}"/>')
        out.append(f'<text x="{w-m-150}" y="{m+16*k}" fill="{c}">{label}</text>')
    out.append("</svg>")
    tmp = argv[1] + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(out) + "\n")
    import os
    os.replace(tmp, argv[1])  # atomic
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
