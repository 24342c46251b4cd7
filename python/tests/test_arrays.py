"""The array interface: float64, one-dimensional, C-contiguous, one length; anything else is
rejected with an exception that names the argument, never silently cast."""
import numpy as np
import pytest

import cohesive as c

N = 10


def arrays(n=N):
    return np.linspace(-1e-4, 1e-3, n), np.full(n, 0.1), np.full(n, 0.5)


LAW = c.jkr_hooke(2e5, 100, 3)
HYST = c.dmt_hooke_hysteretic(2e5, 4e5, 100, 3)


@pytest.mark.parametrize("which", [0, 1, 2])
@pytest.mark.parametrize("dtype", [np.float32, np.int64, np.complex128, object])
def test_wrong_dtype_is_a_type_error_naming_the_argument(which, dtype):
    a = list(arrays())
    a[which] = a[which].astype(dtype)
    name = ["overlap", "overlap_rate", "effective_mass"][which]
    with pytest.raises(TypeError, match=f"{name} must have dtype float64"):
        LAW.force(*a)


def test_big_endian_is_rejected():
    d, r, m = arrays()
    with pytest.raises(TypeError, match="overlap must have dtype float64"):
        LAW.force(d.astype(">f8"), r, m)


@pytest.mark.parametrize("which", [1, 2])
def test_mismatched_lengths_are_a_value_error(which):
    a = list(arrays())
    a[which] = a[which][:N - 3]
    name = ["overlap", "overlap_rate", "effective_mass"][which]
    with pytest.raises(ValueError, match=f"{name} has 7 elements but overlap has 10"):
        LAW.force(*a)


BRIDGE = c.hooke_liquid_bridge(2e5, 1e-8, 20, 0.2, 0.5, 3)
TAIL = c.hooke_reversible_adhesion(2e5, 100, 2e5, 3)


@pytest.mark.parametrize("law", [HYST, BRIDGE, c.hooke_irreversible_adhesion(2e5, 100, 2e5, 3)])
def test_history_and_out_are_checked(law):
    d, r, m = arrays()
    name = type(law).__name__
    with pytest.raises(TypeError, match=f"{name}.force: history is required"):
        law.force(d, r, m)
    with pytest.raises(ValueError, match="history has 9 elements but overlap has 10"):
        law.force(d, r, m, np.zeros(N - 1))
    with pytest.raises(TypeError, match="history must have dtype float64"):
        law.force(d, r, m, np.zeros(N, dtype=np.int64))
    ro = np.zeros(N)
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="history must be writable"):
        law.force(d, r, m, ro)
    with pytest.raises(ValueError, match="history must be C-contiguous"):
        law.force(d, r, m, np.zeros(2 * N)[::2])
    with pytest.raises(ValueError, match="history has 9 elements"):
        law.elastic_force(d, np.zeros(N - 1))
    with pytest.raises(ValueError, match="out must be writable"):
        out = np.zeros(N)
        out.flags.writeable = False
        law.force(d, r, m, np.zeros(N), out=out)
    # a read-only history is fine where it is only read
    assert law.elastic_force(d, ro).shape == (N,)


def test_out_and_a_stateless_law_are_checked():
    d, r, m = arrays()
    with pytest.raises(ValueError, match="out has 3 elements"):
        LAW.force(d, r, m, out=np.zeros(3))
    with pytest.raises(TypeError, match="this law has no history"):
        LAW.force(d, r, m, np.zeros(N))


def test_stateless_composition_rejects_a_history_and_bad_arrays():
    d, r, m = arrays()
    with pytest.raises(TypeError, match="hooke_reversible_adhesion.force: this law has no history"):
        TAIL.force(d, r, m, np.zeros(N))
    with pytest.raises(TypeError, match="this law has no history"):
        TAIL.elastic_force(d, np.zeros(N))
    with pytest.raises(TypeError, match="overlap_rate must have dtype float64"):
        TAIL.force(d, r.astype(np.float32), m)
    with pytest.raises(ValueError, match="effective_mass has 7 elements but overlap has 10"):
        TAIL.force(d, r, m[:7])
    with pytest.raises(TypeError, match="all numbers or all float64 arrays"):
        TAIL.force(d, r, 0.5)


def test_composition_sizes_around_the_lane_width():
    """The lanes and the scalar tail give the scalar kernel's values, histories included."""
    for n in range(0, 19):
        d, r, m = arrays(n)
        assert [TAIL.force(float(a), float(b), float(k)) for a, b, k in zip(d, r, m)] == \
            list(TAIL.force(d, r, m))
        h = np.zeros(n)
        f = BRIDGE.force(d, r, m, h)
        scalar = [BRIDGE.force(float(a), float(b), float(k), 0.0) for a, b, k in zip(d, r, m)]
        assert [x for x, _ in scalar] == list(f) and [y for _, y in scalar] == list(h)


def test_layout_and_kinds_of_argument():
    d, r, m = arrays(2 * N)
    with pytest.raises(ValueError, match="overlap must be C-contiguous"):
        LAW.force(d[::2], r[::2], m[::2])
    with pytest.raises(ValueError, match="must be one-dimensional"):
        LAW.force(d.reshape(2, N), r.reshape(2, N), m.reshape(2, N))
    with pytest.raises(TypeError, match="overlap must be a numpy array"):
        LAW.force(list(d), r, m)
    with pytest.raises(TypeError, match="all numbers or all float64 arrays"):
        LAW.force(d, 0.1, m)


def test_numbers_and_empty_arrays():
    assert LAW.force(0.0, 1.0, 1.0) == 0.0
    assert isinstance(LAW.force(1e-3, 0.0, 0.5), float)
    e = np.empty(0)
    assert LAW.force(e, e, e).shape == (0,)
    assert isinstance(HYST.force(1e-3, 0.1, 0.5), tuple)


def test_sizes_around_the_lane_width():
    """Tails of every length: the lanes and the scalar tail give the scalar kernel's values."""
    for n in range(0, 19):
        d, r, m = arrays(n)
        f = LAW.force(d, r, m)
        assert [LAW.force(float(a), float(b), float(k)) for a, b, k in zip(d, r, m)] == list(f)


def test_restitution_map_checks_its_array():
    with pytest.raises(TypeError, match="impact_velocity must have dtype float64"):
        c.restitution_map(LAW, 1.0, np.array([1, 2]))


def test_coarse_grained_stress_checks_shapes():
    x = np.zeros((2, 3))
    with pytest.raises(ValueError, match=r"position must have shape \(n, 3\)"):
        c.coarse_grained_stress(np.zeros(3), np.ones(3), [1, 1, 1], np.ones(2), np.ones(2),
                                np.zeros((2, 2)), x, np.zeros((0, 3)), np.zeros((0, 3)),
                                np.zeros((0, 3)))
    with pytest.raises(ValueError, match="radius has 3 elements but mass has 2"):
        c.coarse_grained_stress(np.zeros(3), np.ones(3), [1, 1, 1], np.ones(2), np.ones(3),
                                x, x, np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3)))
