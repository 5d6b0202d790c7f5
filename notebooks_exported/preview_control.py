#!/usr/bin/env python3
"""Figures of ZMP preview control on the default plan, from walk-pattern's CSV (pure Python).

    python3 notebooks_exported/preview_control.py [BUILD_DIR]

runs BUILD_DIR/bin/walk-pattern (default BUILD_DIR: build) on the built-in default plan, with
and without --dynamic-filter, and writes next to this script
  preview_control.lateral.svg   y: reference ZMP, cart-table ZMP, CoM
  preview_control.forward.svg   x: reference ZMP, cart-table ZMP, CoM
  preview_control.filter.svg    y: reference ZMP and the biped's multibody ZMP after the filter
and prints the summaries that preview_control.md quotes. No numpy or matplotlib needed.
"""
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run(build, args):
    out = subprocess.run([os.path.join(build, "bin", "walk-pattern")] + args, check=True,
                         capture_output=True, text=True)
    return out.stdout.strip()


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) if k != "support" else r[k] for r in rows] for k in rows[0]}


def svg(path, title, t, series, ylabel, t_range=None):
    """Line plot of series [(label, colour, values)] against t, as a standalone SVG."""
    w, h, left, right, top, bottom = 860, 360, 70, 20, 40, 50
    lo_t, hi_t = t_range or (t[0], t[-1])
    idx = [i for i, x in enumerate(t) if lo_t <= x <= hi_t]
    values = [v[i] for _, _, v in series for i in idx]
    lo, hi = min(values), max(values)
    pad = 0.05 * (hi - lo or 1.0)
    lo, hi = lo - pad, hi + pad
    sx = lambda x: left + (x - lo_t) / (hi_t - lo_t) * (w - left - right)
    sy = lambda y: top + (hi - y) / (hi - lo) * (h - top - bottom)
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
             f'font-family="sans-serif" font-size="12">',
             f'<rect width="{w}" height="{h}" fill="white"/>',
             f'<text x="{w / 2}" y="22" text-anchor="middle" font-size="14">{title}</text>',
             f'<rect x="{left}" y="{top}" width="{w - left - right}" height="{h - top - bottom}" '
             f'fill="none" stroke="#888"/>']
    for j in range(6):
        y = lo + (hi - lo) * j / 5
        parts.append(f'<text x="{left - 6}" y="{sy(y) + 4:.1f}" text-anchor="end">{y:.3f}</text>')
        x = lo_t + (hi_t - lo_t) * j / 5
        parts.append(f'<text x="{sx(x):.1f}" y="{h - bottom + 16}" text-anchor="middle">'
                     f'{x:.1f}</text>')
    parts.append(f'<text x="{w / 2}" y="{h - 12}" text-anchor="middle">t [s]</text>')
    parts.append(f'<text x="16" y="{h / 2}" transform="rotate(-90 16 {h / 2})" '
                 f'text-anchor="middle">{ylabel}</text>')
    for n, (label, colour, v) in enumerate(series):
        step = max(1, len(idx) // 1500)
        pts = " ".join(f"{sx(t[i]):.1f},{sy(v[i]):.1f}" for i in idx[::step])
        parts.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="1.4"/>')
        parts.append(f'<text x="{left + 10 + 190 * n}" y="{top + 16}" fill="{colour}">{label}</text>')
    parts.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    plain = os.path.join(HERE, "preview_control.default.csv")
    filtered = os.path.join(HERE, "preview_control.filtered.csv")
    print(run(build, ["--out", plain]))
    print(run(build, ["--dynamic-filter", "--out", filtered]))
    print(run(build, ["--format", "json", "--dynamic-filter"]))
    a, b = read(plain), read(filtered)
    svg(os.path.join(HERE, "preview_control.lateral.svg"),
        "Default plan, lateral (y): preview control, T = 5 ms, 1.6 s preview", a["t"],
        [("reference ZMP", "#999999", a["zmp_ref_y"]), ("cart-table ZMP", "#d62728", a["zmp_y"]),
         ("CoM", "#1f77b4", a["com_y"])], "y [m]")
    svg(os.path.join(HERE, "preview_control.forward.svg"),
        "Default plan, forward (x)", a["t"],
        [("reference ZMP", "#999999", a["zmp_ref_x"]), ("cart-table ZMP", "#d62728", a["zmp_x"]),
         ("CoM", "#1f77b4", a["com_x"])], "x [m]")
    svg(os.path.join(HERE, "preview_control.filter.svg"),
        "Dynamic filter, lateral (y): multibody ZMP of the biped after one pass", b["t"],
        [("reference ZMP", "#999999", b["zmp_ref_y"]),
         ("multibody ZMP (filtered)", "#2ca02c", b["mb_zmp_y"]),
         ("CoM (filtered)", "#1f77b4", b["com_y"])], "y [m]", (1.0, 6.0))
    os.remove(plain)
    os.remove(filtered)


if __name__ == "__main__":
    main()
