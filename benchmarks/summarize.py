#!/usr/bin/env python3
"""Summarise bench_laws JSON output (one file per build configuration) as Markdown tables.

usage: summarize.py RESULT.json [RESULT.json ...]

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


def compile_command(context):
    exe = context.get("executable", "")
    build = os.path.dirname(os.path.dirname(os.path.abspath(exe)))
    path = os.path.join(build, "compile_commands.json")
    if not os.path.exists(path):
        return None
    for entry in json.load(open(path)):
        if entry["file"].endswith("bench_laws.cpp"):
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


def main(paths):
    for path in paths:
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


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
