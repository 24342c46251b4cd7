#!/usr/bin/env python3
"""Draws docs/img/liquid_bridge_force.png from docs/plots/liquid_bridge_force.cpp.

    python3 docs/plots/liquid_bridge_force.py        (from the repository root; needs g++ and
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

with tempfile.TemporaryDirectory() as tmp:
    exe = os.path.join(tmp, "data")
    subprocess.check_call(["g++", "-std=c++17", "-O2", "-I", os.path.join(root, "include"),
                           os.path.join(root, "docs", "plots", "liquid_bridge_force.cpp"),
                           "-o", exe])
    out = subprocess.run([exe], check=True, capture_output=True, text=True)
    sys.stderr.write(out.stderr)
curves = {}
for row in csv.DictReader(io.StringIO(out.stdout)):
    c = curves.setdefault(row["curve"], ([], []))
    c[0].append(float(row["x"]))
    c[1].append(float(row["y"]))

fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
for colour, vr in zip(("C0", "C1", "C2"), ("0.0001", "0.001", "0.01")):
    xw, yw = curves["willett_" + vr]
    xr, yr = curves["rabinovich_" + vr]
    a.plot(xw, yw, colour + "-", lw=2, label="Willett, V/R³ = " + vr)
    a.plot(xr, yr, colour + "--", lw=1.5, label="Rabinovich, V/R³ = " + vr)
    a.plot([xw[-1], xw[-1]], [yw[-1], 0], colour + ":", lw=1)  # rupture at s_c
a.set_xlabel("separation s / sqrt(V/R)  (rupture s$_c$ = (1 + θ/2) V$^{1/3}$ dotted)")
a.set_ylabel("F / (2πRγ$_l$ cos θ)")
a.set_xlim(0, None)
a.set_ylim(0, None)
a.legend(fontsize=7)
a.set_title("capillary force, θ = 0.2 rad")
b.plot(*curves["cycle_in"], "C3--", lw=1.5, label="in: nothing until touch")
b.plot(*curves["cycle_out"], "C0-", lw=2, label="out: the bridge holds to s$_c$")
b.axhline(0, color="k", lw=0.5)
b.axvline(0, color="k", lw=0.5)
b.set_xlabel("overlap δ (R = 1, k$_n$ = 200, V/R³ = 1e-3, Willett)")
b.set_ylabel("normal force N (positive repulsive)")
b.legend(fontsize=8, loc="upper left")
b.set_title("Hooke + liquid bridge")
fig.tight_layout()
fig.savefig(os.path.join(root, "docs", "img", "liquid_bridge_force.png"), dpi=110)
