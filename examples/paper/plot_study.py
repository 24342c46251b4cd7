#!/usr/bin/env python3
"""Figures and numbers of docs/paper.md from the output of paper_study.

    python3 examples/paper/plot_study.py OUT [--docs DOCS]

Reads OUT/runs.csv, profiles.csv, mu_of_i.csv, r2_map_<law>.csv, results.md and the series of
each run (OUT/runs/NAME/series.csv), all written by paper_study, which computes every number;
this script only draws them. With --docs DOCS (the repository's docs/ directory) it writes the
figures to DOCS/img/paper_*.png, copies the analysis files to DOCS/data/paper/ and replaces the
generated block of DOCS/paper.md (between "<!-- results: begin -->" and "<!-- results: end -->")
with OUT/results.md. Without --docs the figures go to OUT/.
"""
import argparse
import csv
import os
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LAWS = {"jkr": "Hookean-JKR", "dmt": "Hertzian-DMT"}
STYLE = {"eff": "-", "nc": "--", "rep": ":"}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def label(run):
    return (f"{run['name']}: N_c={float(run['adhesion']):.3g}, k_n={float(run['stiffness']):.3g}, "
            f"Q={float(run['quality']):.3g}, N_c^eff={float(run['effective_adhesion']):.3g}")


def profiles_figure(law, runs, profiles, path):
    """Fig. S4's three panels: v_x(z), φ(z), u(z), steady window, ± error over the time sets."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.8), sharey=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    mine = [r for r in runs if r["law"] == law]
    for n, run in enumerate(mine):
        rows = [p for p in profiles if p["run"] == run["name"] and float(p["z"]) >= 1.5
                and float(p["solid_fraction"]) >= 0.05]  # above the base
        z = [float(p["z"]) for p in rows]
        for ax, key in zip(axes, ("vx", "solid_fraction", "u_rms")):
            y = [float(p[key]) for p in rows]
            e = [float(p[key + "_error"]) for p in rows]
            ax.plot(y, z, STYLE.get(run["set"], "-"), color=colours[n % len(colours)],
                    label=label(run) if key == "vx" else None)
            ax.fill_betweenx(z, [a - b for a, b in zip(y, e)], [a + b for a, b in zip(y, e)],
                             color=colours[n % len(colours)], alpha=0.25, linewidth=0)
    axes[0].set_xlabel("v_x / (gd)^{1/2}")
    axes[1].set_xlabel("solid fraction φ")
    axes[2].set_xlabel("u / (gd)^{1/2}")
    axes[0].set_ylabel("z / d")
    axes[1].set_xlim(0.3, 0.9)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.legend(loc="lower center", ncol=2, fontsize=7.5, frameon=False)
    fig.suptitle(f"{LAWS[law]}: profiles over each run's steady window (or its last 100 time units "
                 "if none); solid: same N_c^eff, dashed: same N_c, dotted: another seed", fontsize=10)
    fig.tight_layout(rect=(0, 0.17, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def series_figure(out, runs, path):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), sharey=True)
    for ax, law in zip(axes, LAWS):
        for run in (r for r in runs if r["law"] == law):
            s = read(os.path.join(out, "runs", run["name"], "series.csv"))
            line, = ax.plot([float(r["t"]) for r in s], [float(r["mean_vx"]) for r in s],
                            STYLE.get(run["set"], "-"), linewidth=1, label=run["name"])
            t0, t1 = float(run["window_start"]), float(run["window_end"])
            ax.axvspan(t0, t1, ymin=0, ymax=0.03, color=line.get_color(), alpha=0.6)
            ax.hlines(float(run["mean_vx"]), t0, t1, color=line.get_color(), linewidth=2.5, alpha=0.5)
        ax.set_title(f"{LAWS[law]}: mean v_x; thick: the steady window's mean", fontsize=10)
        ax.set_xlabel("t / (d/g)^{1/2}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("mean v_x / (gd)^{1/2}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def mu_figure(points, path):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
    markers = {"jkr": "o", "dmt": "s"}
    for law in LAWS:
        p = [x for x in points if x["law"] == law]
        if not p:
            continue
        i = [float(x["inertial_number"]) for x in p]
        c = [float(x["effective_cohesion"]) for x in p]
        mu = [float(x["mu"]) for x in p]
        paper = [float(x["mu_paper_fit"]) for x in p]
        sc = axes[0].scatter(i, mu, c=c, marker=markers[law], cmap="viridis", vmin=0,
                             vmax=max(float(x["effective_cohesion"]) for x in points),
                             label=f"{LAWS[law]}: measured", edgecolors="k", linewidths=0.3)
        axes[0].scatter(i, paper, c=c, marker=markers[law], cmap="viridis", vmin=sc.norm.vmin,
                        vmax=sc.norm.vmax, facecolors="none", alpha=0.6, s=14,
                        label=f"{LAWS[law]}: SI Eq. 5 at the same (I, C^eff)")
        axes[1].scatter(paper, mu, marker=markers[law], label=LAWS[law], s=14)
    fig.colorbar(sc, ax=axes[0], label="C^eff = N_c^eff / (σ_zz d)")
    axes[0].set_xlabel("I")
    axes[0].set_ylabel("μ = −σ_xz / σ_zz")
    axes[0].legend(fontsize=7)
    lo = min(min(float(x["mu"]), float(x["mu_paper_fit"])) for x in points if x["mu_paper_fit"] != "nan")
    hi = max(max(float(x["mu"]), float(x["mu_paper_fit"])) for x in points if x["mu_paper_fit"] != "nan")
    axes[1].plot([lo, hi], [lo, hi], "k-", linewidth=0.8)
    axes[1].set_xlabel("μ(C^eff, I) of SI Eq. 5, SI 8's parameters")
    axes[1].set_ylabel("μ measured")
    axes[1].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def r2_figure(out, path):
    laws = [law for law in LAWS if os.path.exists(os.path.join(out, f"r2_map_{law}.csv"))]
    if not laws:
        return False
    fig, axes = plt.subplots(1, len(laws), figsize=(5.5 * len(laws), 4.4), squeeze=False)
    paper = {"jkr": (0.5, 0.25), "dmt": (1 / 3, 0.75)}
    for ax, law in zip(axes[0], laws):
        m = read(os.path.join(out, f"r2_map_{law}.csv"))
        a = sorted({float(r["a"]) for r in m})
        b = sorted({float(r["b"]) for r in m})
        grid = {(float(r["a"]), float(r["b"])): float(r["combined_r2"]) for r in m}
        z = [[grid[(x, y)] for x in a] for y in b]
        cs = ax.contourf(a, b, z, levels=20, cmap="magma")
        fig.colorbar(cs, ax=ax, label="combined R²")
        # the maximum is a ridge: for each a, the b of the largest R²
        ridge = [max(b, key=lambda y, x=x: grid[(x, y)]) for x in a]
        ax.plot(a, ridge, "c-", linewidth=1.5, label="ridge: best b for each a")
        ax.plot(*paper[law], "wx", markersize=9, mew=2, label=f"paper ({paper[law][0]:.3f}, {paper[law][1]:.3f})")
        ax.set_xlabel("a")
        ax.set_ylabel("b")
        ax.set_title(f"{LAWS[law]}: R² of v^s and ⟨v_x⟩ against N_c^eff(a, b)", fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", help="paper_study's output directory")
    parser.add_argument("--docs", help="the repository's docs/ directory: figures, data, paper.md")
    args = parser.parse_args()
    out = args.out
    runs = read(os.path.join(out, "runs.csv"))
    profiles = read(os.path.join(out, "profiles.csv"))
    points = read(os.path.join(out, "mu_of_i.csv"))
    img = os.path.join(args.docs, "img") if args.docs else out
    os.makedirs(img, exist_ok=True)
    for law in LAWS:
        if any(r["law"] == law for r in runs):
            profiles_figure(law, runs, profiles, os.path.join(img, f"paper_profiles_{law}.png"))
    series_figure(out, runs, os.path.join(img, "paper_series.png"))
    if points:
        mu_figure(points, os.path.join(img, "paper_mu_of_i.png"))
    if not r2_figure(out, os.path.join(img, "paper_r2_map.png")) and os.path.exists(
            os.path.join(img, "paper_r2_map.png")):
        os.remove(os.path.join(img, "paper_r2_map.png"))
    if not args.docs:
        return
    data = os.path.join(args.docs, "data", "paper")
    os.makedirs(data, exist_ok=True)
    for name in os.listdir(data):  # nothing left from an earlier study
        if name.endswith(".csv") or name == "results.md":
            os.remove(os.path.join(data, name))
    for name in os.listdir(out):
        if name.endswith(".csv") or name == "results.md":
            shutil.copy(os.path.join(out, name), data)
    paper = os.path.join(args.docs, "paper.md")
    with open(os.path.join(out, "results.md")) as f:
        results = f.read()
    with open(paper) as f:
        text = f.read()
    begin, end = "<!-- results: begin -->", "<!-- results: end -->"
    if begin not in text or end not in text:
        raise SystemExit(f"{paper}: no '{begin}' ... '{end}' block")
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    with open(paper, "w") as f:
        f.write(head + begin + "\n" + results + end + tail)


if __name__ == "__main__":
    main()
