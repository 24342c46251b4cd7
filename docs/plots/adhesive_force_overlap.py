#!/usr/bin/env python3
"""Draws docs/img/adhesive_force_overlap.png from docs/plots/adhesive_force_overlap.cpp.

    python3 docs/plots/adhesive_force_overlap.py      (from the repository root; needs g++ and
                                                        matplotlib: Debian python3-matplotlib)
"""
import csv
import io
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_data(source):
    with tempfile.TemporaryDirectory() as tmp:
        exe = os.path.join(tmp, "data")
        subprocess.check_call(["g++", "-std=c++17", "-O2", "-I", os.path.join(root, "include"),
                               os.path.join(root, "docs", "plots", source), "-o", exe])
        out = subprocess.run([exe], check=True, capture_output=True, text=True)
        sys.stderr.write(out.stderr)
    curves = {}
    for row in csv.DictReader(io.StringIO(out.stdout)):
        c = curves.setdefault(row["curve"], ([], []))
        c[0].append(float(row["overlap"]))
        c[1].append(float(row["force"]))
    return curves


curves = run_data("adhesive_force_overlap.cpp")
fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
a.plot(*curves["reversible"], "C0-", lw=2, label="Hooke + reversible (both ways)")
a.plot(*curves["irreversible_in"], "C3--", lw=1.5, label="Hooke + irreversible, in")
a.plot(*curves["irreversible_out"], "C3:", lw=1.5, label="Hooke + irreversible, out")
a.axhline(0, color="k", lw=0.5)
a.axvline(0, color="k", lw=0.5)
a.axvline(-0.2, color="grey", lw=0.5, ls="--")
a.text(-0.39, 0.12, "range f$_0$/k$_a$", color="grey")
a.set_xlabel("overlap δ (k$_n$ = 1, f$_0$ = 0.2, k$_a$ = 1)")
a.set_ylabel("normal force N (positive repulsive)")
a.legend(fontsize=8, loc="upper left")
a.set_title("constant pull with a linear tail")
b.plot(*curves["hertz_lens"], "C2-", lw=2, label="Hertz + sjkr (lens area)")
b.plot(*curves["hertz_linear"], "C1-", lw=2, label="Hertz + sjkr2 (2π(2R*)δ)")
b.axhline(0, color="k", lw=0.5)
b.set_xlabel("overlap δ (k$_n$ = 1, R$_i$ = R$_j$ = 1, 2πR*k$_{coh}$ = 0.05)")
b.set_ylabel("normal force N")
b.legend(fontsize=8, loc="upper left")
b.set_title("overlap-area cohesion on Hertz")
fig.tight_layout()
fig.savefig(os.path.join(root, "docs", "img", "adhesive_force_overlap.png"), dpi=110)
