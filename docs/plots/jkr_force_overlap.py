#!/usr/bin/env python3
"""docs/plots/jkr_force_overlap.py: docs/img/jkr_force_overlap.png from the CSV of
docs/plots/jkr_force_overlap.cpp.

    python3 docs/plots/jkr_force_overlap.py DATA.csv docs/img/jkr_force_overlap.png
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
    fig, ax = plt.subplots(figsize=(9, 6), dpi=100)
    # the whole JKR curve, both branches, in reduced variables: δ = 3y⁴ − 4y, N = y⁶ − 2y³
    ys = [0.2 + 1.3 * i / 400 for i in range(401)]
    ax.plot([3 * y**4 - 4 * y for y in ys], [y**6 - 2 * y**3 for y in ys], color="#bbbbbb",
            lw=4, label="JKR: δ/δ_c = 3y⁴ − 4y, N/F_c = y⁶ − 2y³ (both branches)")
    styles = {
        "force_minimum_approach": ("#1a9641", "-", "approach (both rules): forms at δ = 0⁺"),
        "force_minimum_retraction": ("#d7191c", "--", "retraction, force_minimum: breaks at −δ_c"),
        "displacement_limit_retraction": ("#2b83ba", ":",
                                          "retraction, displacement_limit: breaks at −3^{2/3}δ_c"),
    }
    for name, (color, ls, label) in styles.items():
        x, y = paths[name]
        ax.plot(x, y, color=color, ls=ls, lw=1.8, label=label)
    marks = [(0, -8 / 9, "first touch −8/9"), (4 ** (2 / 3), 0, "equilibrium 4^{2/3}δ_c"),
             (-1, -1, "force minimum −F_c"), (-(3 ** (2 / 3)), -5 / 9, "end of stable branch −5/9")]
    for x, y, text in marks:
        ax.plot([x], [y], "ko", ms=4)
        ax.annotate(text, (x, y), textcoords="offset points", xytext=(6, -12), fontsize=9)
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_xlim(-2.6, 5.2)
    ax.set_ylim(-1.3, 3.0)
    ax.set_xlabel("overlap δ / δ_c")
    ax.set_ylabel("elastic force N_el / F_c (positive repulsive)")
    ax.set_title("Full JKR (jkr.hpp): the force along a quasi-static approach and retraction")
    ax.legend(loc="upper left", fontsize=9)
    fig.tight_layout()
    fig.savefig(image)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
