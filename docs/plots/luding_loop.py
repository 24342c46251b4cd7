#!/usr/bin/env python3
"""docs/plots/luding_loop.py: docs/img/luding_loop.png from the CSV of docs/plots/luding_loop.cpp.

    python3 docs/plots/luding_loop.py DATA.csv docs/img/luding_loop.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(data, image):
    paths = {}
    with open(data, newline="") as f:
        for row in csv.DictReader(f):
            p = paths.setdefault(row["path"], ([], []))
            p[0].append(float(row["overlap"]))
            p[1].append(float(row["force"]))
    k1, k2, kc, plastic = 1.0, 5.0, 0.5, 0.8  # units of k_1 and δ*
    fig, ax = plt.subplots(figsize=(9, 6), dpi=100)
    xs = [0, 1.6]
    ax.plot([0, 1], [0, k1], color="#1a9641", lw=1.5, ls="--", label="loading  k₁δ (plastic)")
    ax.plot([1, 1.6], [k1, k1 + k2 * 0.6], color="#2b83ba", lw=1.5, ls="--",
            label="beyond δ*: elastic  k̂₂(δ − φ_f 2R*)")
    ax.plot(xs, [-kc * x for x in xs], color="#d7191c", lw=1.5, ls="--", label="adhesive  −k_c δ")
    styles = {
        "loop_0.3": ("#555555", "δ_max = 0.3 δ*"),
        "loop_0.6": ("#7b3294", "δ_max = 0.6 δ*"),
        "loop_1.4": ("#000000", "δ_max = 1.4 δ* (k₂ = k̂₂)"),
        "cycle": ("#e66101", "load 0.8 δ*, unload onto −k_cδ to 0.12 δ*, reload"),
    }
    for name, (colour, label) in styles.items():
        x, y = paths[name]
        ax.plot(x, y, color=colour, lw=2, label=label)
    ax.axhline(0, color="#888888", lw=1)
    ax.axvline(1, color="#bbbbbb", lw=1, ls=":")
    ax.text(1.01, -0.95, "δ*", color="#666666")
    ax.axvline(plastic, color="#bbbbbb", lw=1, ls=":")
    ax.text(plastic + 0.01, -0.95, "φ_f 2R*", color="#666666")
    ax.set_xlim(0, 1.6)
    ax.set_ylim(-1.0, 4.2)
    ax.set_xlabel("δ / δ*")
    ax.set_ylabel("N / (k₁ δ*)   (positive = repulsive)")
    ax.set_title("Luding's elasto-plastic adhesive law: k̂₂ = 5k₁, k_c = k₁/2 (forces without damping)")
    ax.grid(color="#dddddd")
    ax.legend(loc="upper left", framealpha=1)
    fig.tight_layout()
    fig.savefig(image)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
