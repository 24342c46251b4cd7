"""Shared by the Python tests: the reference values of the C++ API (tests/reference.cpp, run
once per session) and the comparison to rounding."""
import json
import math
import os
import subprocess

import pytest

# A few ulp: the bindings call the same C++ code, so the values agree to rounding (the batch
# kernels run in SIMD lanes, the reference's scalar kernels one contact at a time).
ULPS = 4


def close(a, b, ulps=ULPS):
    """a == b to `ulps` units in the last place (NaN equals NaN, infinities equal)."""
    a, b = float(a), float(b)
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if a == b:
        return True
    return abs(a - b) <= ulps * 2.220446049250313e-16 * max(abs(a), abs(b))


def assert_close(actual, expected, what=""):
    actual = list(actual) if hasattr(actual, "__len__") else [actual]
    expected = list(expected) if hasattr(expected, "__len__") else [expected]
    assert len(actual) == len(expected), what
    for i, (a, b) in enumerate(zip(actual, expected)):
        assert close(a, b), f"{what}[{i}]: {a!r} != {b!r} (C++)"


@pytest.fixture(scope="session")
def ref():
    exe = os.environ.get("COHESIVE_REFERENCE")
    if not exe:
        pytest.skip("COHESIVE_REFERENCE (the reference program) is not set; run through ctest")
    out = subprocess.run([exe], check=True, capture_output=True, text=True).stdout
    return json.loads(out)
