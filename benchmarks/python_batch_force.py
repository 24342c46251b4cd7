"""benchmarks/python_batch_force.py: the batch force of 10^6 contacts from numpy, against the
same C++ batch_force call timed in C++, in one process (docs/performance.md).

    PYTHONPATH=<build>/python python3 benchmarks/python_batch_force.py [contacts] [repetitions]

Both sides run cohesive::batch_force on the same float64 arrays; the Python side is
`law.force(overlap, rate, mass, out=out)` (and without `out`, which allocates the result), timed
with time.perf_counter; the C++ side is timed with std::chrono inside the module. Medians of the
repetitions, after one warm-up call each.
"""
import statistics
import sys
import time

import numpy as np

import cohesive as c
from cohesive import _cohesive

n = int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000
reps = int(sys.argv[2]) if len(sys.argv) > 2 else 21
rng = np.random.default_rng(1)
overlap = rng.uniform(-1e-3, 5e-3, n)
rate = rng.uniform(-0.5, 0.5, n)
mass = rng.uniform(0.4, 0.6, n)
out = np.empty(n)


def py_median(call):
    call()
    t = []
    for _ in range(reps):
        t0 = time.perf_counter()
        call()
        t.append(time.perf_counter() - t0)
    return statistics.median(t)


def cpp_median(*args):
    return statistics.median(_cohesive._time_batch_force(*args, reps + 1)[1:])


jkr = c.jkr_hooke(2e5, 100, 3)
hys = c.dmt_hooke_hysteretic(2e5, 4e5, 100, 3)
history = np.zeros(n)
rows = [
    ("jkr_hooke, out=", cpp_median(jkr, overlap, rate, mass, out),
     py_median(lambda: jkr.force(overlap, rate, mass, out=out))),
    ("jkr_hooke, allocating", None, py_median(lambda: jkr.force(overlap, rate, mass))),
    ("dmt_hooke_hysteretic, out=", cpp_median(hys, overlap, rate, mass, history, out),
     py_median(lambda: hys.force(overlap, rate, mass, history, out=out))),
]
rows[1] = (rows[1][0], rows[0][1], rows[1][2])
print(f"{n} contacts, median of {reps}")
print(f"{'call':<28} {'C++ [ms]':>10} {'Python [ms]':>12} {'ratio':>7}")
for name, cpp, py in rows:
    print(f"{name:<28} {cpp * 1e3:10.3f} {py * 1e3:12.3f} {py / cpp:7.3f}")
