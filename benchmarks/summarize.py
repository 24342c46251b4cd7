#!/usr/bin/env python3
"""Summarise bench_laws and bench_matrix JSON output (one file per build configuration) as
Markdown tables.

usage: summarize.py RESULT.json [RESULT.json ...]
       summarize.py --csv OUT.csv MATRIX.json [MATRIX.json ...]   (also write the plot's data)

A bench_matrix file (benchmark names law/..., contact/..., ceiling/...; run with repetitions and
without --benchmark_report_aggregates_only) gives one table per case: the median over
repetitions of each variant's ns per contact, the median of each per-repetition ratio (all
variants of a case run in the same iterations, so these ratios are paired), contacts per second,
and the fraction of the roofline limit, max(bytes/B, flops/F) / time, with B the stream-copy
bandwidth of the same footprint and F the FMA peak of the same scalar, both measured in the same
run.

For each file: the median time per contact of every kernel (CPU time of one iteration over
n contacts, divided by n; CPU rather than wall time because the machine may be time-shared),
the ratio of the library's and the hand-written medians, and the median of the paired ratio
(both kernels timed alternately within each iteration; the robust number), the library/hand-written ratio of those medians (> 1: the library
is slower), and the coefficient of variation over the repetitions. The compile command of
bench_laws.cpp is read from compile_commands.json in the build directory named in the file's
context (executable path), when present.
"""
import json
import os
import re
import sys

UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
NAME = re.compile(r"^(?P<law>[a-z_]+)/(?P<scalar>double|float)/(?P<variant>[a-z_]+)/"
                  r"contacts:(?P<n>\d+)$")


def load(path):
    with open(path) as f:
        data = json.load(f)
    rows = {}
    for b in data["benchmarks"]:
        if b.get("run_type") != "aggregate":
            continue
        m = NAME.match(b["run_name"])
        if not m:
            continue
        key = (m["law"], m["scalar"], int(m["n"]), m["variant"])
        entry = rows.setdefault(key, {})
        if b["aggregate_name"] == "median":
            entry["ns"] = b["cpu_time"] * UNIT_NS[b["time_unit"]] / int(m["n"])
            entry["reps"] = b["repetitions"]
            if "ratio" in b:  # a paired benchmark: its own counters
                entry["ratio"] = b["ratio"]
                entry["library_ns"] = b["library_ns"]
                entry["reference_ns"] = b["reference_ns"]
        elif b["aggregate_name"] == "cv":
            entry["cv"] = b["cpu_time"]
            if "ratio" in b:
                entry["ratio_cv"] = b["ratio"]
    return data["context"], rows


def compile_command(context, source="bench_laws.cpp"):
    exe = context.get("executable", "")
    build = os.path.dirname(os.path.dirname(os.path.abspath(exe)))
    path = os.path.join(build, "compile_commands.json")
    if not os.path.exists(path):
        return None
    for entry in json.load(open(path)):
        if entry["file"].endswith(source):
            cmd = entry.get("command") or " ".join(entry["arguments"])
            cmd = re.sub(r"\s-o\s\S+", "", cmd)
            cmd = re.sub(r"\s-c\s\S+", "", cmd)
            cmd = re.sub(r"\s-I\S+|\s-isystem\s\S+", "", cmd)
            return cmd.strip()
    return None


def pct(x):
    return "%.1f%%" % (100 * x) if x is not None else "n/a"


def table(rows):
    laws = ["jkr_hooke", "dmt_hertz", "dmt_hooke_hysteretic"]
    header = ("| law | scalar | contacts | library ns/contact | %s ns/contact | ratio of medians | "
              "**paired ratio** | CV library | CV %s | CV paired ratio |")
    rule = "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
    keys = sorted({(k[0], k[1], k[2]) for k in rows},
                  key=lambda k: (laws.index(k[0]) if k[0] in laws else 9, k[1] != "double", -k[2]))

    def lines(reference, paired):
        out = []
        for law, scalar, n in keys:
            lib = rows.get((law, scalar, n, "library"))
            ref = rows.get((law, scalar, n, reference))
            pair = rows.get((law, scalar, n, paired), {})
            if not lib or not ref:
                continue
            ratio = pair.get("ratio")
            out.append("| `%s` | %s | %d | %.3f | %.3f | %.3f | **%s** | %s | %s | %s |" % (
                law, scalar, n, lib["ns"], ref["ns"], lib["ns"] / ref["ns"],
                "%.3f" % ratio if ratio is not None else "n/a", pct(lib.get("cv")),
                pct(ref.get("cv")), pct(pair.get("ratio_cv"))))
        return out

    out = [header % ("hand-written", "hand"), rule] + lines("hand", "paired")
    extra = lines("hand_clamp", "paired_clamp")
    if extra:
        out += ["", "The hysteretic kernel against the branch-free clamp form `hand_clamp` (not the "
                "library's formulation; see the text):", "",
                header % ("hand_clamp", "hand_clamp"), rule] + extra
    return "\n".join(out)


# ---- bench_matrix -----------------------------------------------------------------------------
LEVELS = ["L1", "L2", "L3", "mem"]
CASE = re.compile(r"^(?P<case>(law|contact)/.+)/(?P<scalar>double|float)/(?P<level>L1|L2|L3|mem)"
                  r"(/iterations:\d+)?$")


def median(xs):
    xs = sorted(xs)
    m = len(xs) // 2
    return xs[m] if len(xs) % 2 else 0.5 * (xs[m - 1] + xs[m])


def load_matrix(path):
    with open(path) as f:
        data = json.load(f)
    reps = {}
    for b in data["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        reps.setdefault(b["run_name"], []).append(b)
    return data["context"], reps


def matrix_ceilings(reps):
    bw, peak = {}, {}
    for name, runs in reps.items():
        if name.startswith("ceiling/copy/"):
            bw[name.split("/")[-1]] = median([r["bytes_per_second"] for r in runs])
        elif name.startswith("ceiling/fma/"):
            peak[name.split("/")[-1]] = median([r["flops_per_second"] for r in runs])
    return bw, peak


def matrix_rows(reps, bw, peak):
    """{case: [(scalar, level, row)]} with medians of variant times and of paired ratios."""
    cases = {}
    for name, runs in reps.items():
        m = CASE.match(name)
        if not m:
            continue
        variants = [k[:-3] for k in runs[0] if k.endswith("_ns")]
        row = {"n": int(runs[0]["contacts"]), "reps": len(runs),
               "bytes": runs[0]["bytes_per_contact"], "flops": runs[0]["flops_per_contact"],
               "diff": max(r.get("max_difference", 0.0) for r in runs)}
        for v in variants:
            row[v] = median([r[v + "_ns"] for r in runs])
        for a, b in [("library", "hand"), ("virtual", "library"), ("library", "batch"),
                     ("library", "bare")]:
            if a in variants and b in variants:
                row[a + "/" + b] = median([r[a + "_ns"] / r[b + "_ns"] for r in runs])
        limit_ns = 1e9 * max(row["bytes"] / bw.get(m["level"], float("inf")),
                             row["flops"] / peak.get(m["scalar"], float("inf")))
        for v in variants:
            row["roof_" + v] = limit_ns / row[v]
        row["bound"] = "memory" if row["bytes"] / bw.get(m["level"], 1) > \
            row["flops"] / peak.get(m["scalar"], 1) else "arithmetic"
        cases.setdefault(m["case"], []).append((m["scalar"], m["level"], row))
    for rows in cases.values():
        rows.sort(key=lambda r: (r[0] != "double", LEVELS.index(r[1])))
    return cases


def fmt(x, digits=3):
    return ("%%.%df" % digits) % x if x is not None else "–"


def matrix_table(case, rows):
    has_batch = any("batch" in r for _, _, r in rows)
    has_bare = any("bare" in r for _, _, r in rows)
    other = "batch" if has_batch else ("bare" if has_bare else None)
    head = ["scalar", "fits", "contacts", "hand ns", "library ns", "virtual ns"]
    if other:
        head.append("%s ns" % other)
    head += ["library Mcontacts/s", "**library/hand**", "**virtual/library**"]
    if other:
        head.append("**library/%s**" % other)
    head += ["roofline library"]
    if has_batch:
        head.append("roofline batch")
    head += ["bound", "max diff"]
    out = ["| " + " | ".join(head) + " |",
           "|" + "---|" * 2 + "---:|" * (len(head) - 4) + "---|---:|"]
    for scalar, level, r in rows:
        cells = [scalar, level, str(r["n"]), fmt(r.get("hand")), fmt(r.get("library")),
                 fmt(r.get("virtual"))]
        if other:
            cells.append(fmt(r.get(other)))
        cells += ["%.0f" % (1e3 / r["library"]), "**%s**" % fmt(r.get("library/hand")),
                  "**%s**" % fmt(r.get("virtual/library"))]
        if other:
            cells.append("**%s**" % fmt(r.get("library/" + other)))
        cells.append(pct(r.get("roof_library")))
        if has_batch:
            cells.append(pct(r.get("roof_batch")))
        cells += [r["bound"], "%.1e" % r["diff"]]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def matrix_main(path, csv_rows):
    context, reps = load_matrix(path)
    bw, peak = matrix_ceilings(reps)
    config = os.path.splitext(os.path.basename(path))[0]
    print("### Build `%s`\n" % config)
    print("- date %s, host CPUs %s at %s MHz, load average at start %s" % (
        context.get("date"), context.get("num_cpus"), context.get("mhz_per_cpu"),
        ", ".join("%.2f" % x for x in context.get("load_avg", []))))
    print("- compiler: %s; packets (Eigen): %s" % (context.get("compiler", "?"),
                                                 context.get("packets", "?")))
    cmd = compile_command(context, "bench_matrix.cpp")
    if cmd:
        print("- compile command: `%s`" % cmd)
    print("- ceilings: stream copy %s GB/s (L1, L2, L3, mem); FMA peak %s GFLOP/s (double, float)"
          % (", ".join("%.0f" % (bw.get(l, 0) / 1e9) for l in LEVELS),
             ", ".join("%.1f" % (peak.get(s, 0) / 1e9) for s in ["double", "float"])))
    cases = matrix_rows(reps, bw, peak)
    reps_n = sorted({r["reps"] for rows in cases.values() for _, _, r in rows})
    print("- repetitions per benchmark: %s (medians)\n" % ", ".join(map(str, reps_n)))
    for case in sorted(cases, key=lambda c: (not c.startswith("law/"), c)):
        print("#### `%s` (%s)\n" % (case, config))
        print(matrix_table(case, cases[case]))
        print()
        for scalar, level, r in cases[case]:
            for v in ["hand", "library", "virtual", "batch", "bare"]:
                if v in r:
                    csv_rows.append((config, case, scalar, level, r["n"], v, r[v]))


def main(paths):
    csv_path = None
    if paths and paths[0] == "--csv":
        csv_path, paths = paths[1], paths[2:]
    csv_rows = []
    for path in paths:
        with open(path) as f:
            names = [b["name"] for b in json.load(f)["benchmarks"]]
        if any(n.startswith(("law/", "contact/", "ceiling/")) for n in names):
            matrix_main(path, csv_rows)
            continue
        context, rows = load(path)
        print("### Build `%s`\n" % os.path.splitext(os.path.basename(path))[0])
        print("- date %s, host CPUs %s at %s MHz, load average at start %s" % (
            context.get("date"), context.get("num_cpus"), context.get("mhz_per_cpu"),
            ", ".join("%.2f" % x for x in context.get("load_avg", []))))
        print("- compiler: %s" % context.get("compiler", "?"))
        cmd = compile_command(context)
        if cmd:
            print("- compile command: `%s`" % cmd)
        reps = {r.get("reps") for r in rows.values()}
        print("- repetitions per benchmark: %s (medians; CV = coefficient of variation)\n" %
              ", ".join(str(r) for r in sorted(x for x in reps if x)))
        print(table(rows))
        print()
    if csv_path:
        with open(csv_path, "w") as f:
            f.write("config,case,scalar,level,contacts,variant,ns_per_contact\n")
            for row in csv_rows:
                f.write("%s,%s,%s,%s,%d,%s,%.4f\n" % row)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
