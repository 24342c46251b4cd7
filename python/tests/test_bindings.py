"""Every binding against the C++ API: the values of tests/reference.cpp, to rounding."""
import math

import numpy as np
import pytest

import cohesive as c
from conftest import assert_close, close

M, V = 1.0, 0.5  # the particle mass and impact speed of reference.cpp


def make(name, init):
    return {"jkr_hooke": c.jkr_hooke, "dmt_hertz": c.dmt_hertz,
            "dmt_hooke_hysteretic": c.dmt_hooke_hysteretic, "jkr": c.jkr,
            "luding": c.luding}[name](*init)


MEMBERS = {
    "jkr_hooke": {
        "equilibrium_overlap": lambda l: l.equilibrium_overlap(),
        "pull_off_force": lambda l: l.pull_off_force(),
        "pull_off_overlap": lambda l: l.pull_off_overlap(),
        "separation_work": lambda l: l.separation_work(1e-3),
        "well_depth": lambda l: l.well_depth(),
        "linearised_frequency": lambda l: l.linearised_frequency(M),
        "quality_factor": lambda l: l.quality_factor(M),
        "damping_for_quality_factor": lambda l: l.damping_for_quality_factor(7.0, M),
        "restitution_without_adhesion": lambda l: l.restitution_without_adhesion(M),
        "contact_time": lambda l: l.contact_time(M),
        "max_overlap": lambda l: l.max_overlap(M, V),
        "max_stiffness": lambda l: l.max_stiffness(),
        "recommended_time_step": lambda l: l.recommended_time_step(M),
        "from_quality_factor_damping":
            lambda l: c.jkr_hooke.from_quality_factor(2e5, 100, 7, M).damping,
        "from_surface_energy_adhesion":
            lambda l: c.jkr_hooke.from_surface_energy(2e5, 0.25, work_of_adhesion=80).adhesion,
        "effective_adhesion": lambda l: c.effective_adhesion(l, 1.0, M),
    },
    "dmt_hertz": {
        "equilibrium_overlap": lambda l: l.equilibrium_overlap(),
        "pull_off_force": lambda l: l.pull_off_force(),
        "separation_work": lambda l: l.separation_work(1e-3),
        "well_depth": lambda l: l.well_depth(),
        "linearised_frequency": lambda l: l.linearised_frequency(M),
        "quality_factor": lambda l: l.quality_factor(M),
        "damping_for_quality_factor": lambda l: l.damping_for_quality_factor(7.0, M),
        "contact_time": lambda l: l.contact_time(M, V),
        "max_overlap": lambda l: l.max_overlap(M, V),
        "stiffness_at": lambda l: l.stiffness_at(1e-3),
        "recommended_time_step": lambda l: l.recommended_time_step(M, V),
        "from_quality_factor_damping":
            lambda l: c.dmt_hertz.from_quality_factor(1e6, 100, 7, M).damping,
        "from_material": lambda l: (lambda f: [f.stiffness, f.adhesion, f.damping])(
            c.dmt_hertz.from_material(3e10, 1.25e-5, gamma=0.1, viscoelastic_coefficient=2e4)),
        "effective_adhesion": lambda l: c.effective_adhesion(l, 1.0, M),
    },
    "dmt_hooke_hysteretic": {
        "equilibrium_overlap": lambda l: l.equilibrium_overlap(),
        "equilibrium_overlap_after": lambda l: l.equilibrium_overlap(2e-3),
        "minimum_overlap": lambda l: l.minimum_overlap(2e-3),
        "reloading_overlap": lambda l: l.reloading_overlap(1e-3),
        "pull_off_force_after": lambda l: l.pull_off_force(2e-3),
        "separation_work": lambda l: l.separation_work(1e-3, 4e-4),
        "well_depth": lambda l: l.well_depth(),
        "linearised_frequency": lambda l: l.linearised_frequency(M),
        "quality_factor": lambda l: l.quality_factor(M),
        "restitution_without_adhesion": lambda l: l.restitution_without_adhesion(M),
        "contact_time": lambda l: l.contact_time(M),
        "max_overlap": lambda l: l.max_overlap(M, V),
        "recommended_time_step": lambda l: l.recommended_time_step(M),
        "from_quality_factor_damping":
            lambda l: c.dmt_hooke_hysteretic.from_quality_factor(2e5, 4e5, 100, 7, M).damping,
        "from_surface_energy_adhesion":
            lambda l: c.dmt_hooke_hysteretic.from_surface_energy(2e5, 4e5, 0.25, gamma=20).adhesion,
    },
    "jkr": {
        "critical_overlap": lambda l: l.critical_overlap(),
        "critical_contact_radius": lambda l: l.critical_contact_radius(),
        "pull_off_force": lambda l: l.pull_off_force(),
        "detachment_overlap": lambda l: l.detachment_overlap(),
        "equilibrium_overlap": lambda l: l.equilibrium_overlap(),
        "stiffness_at": lambda l: l.stiffness_at(1e-3),
        "contact_radius": lambda l: l.contact_radius(1e-3),
        "separation_work": lambda l: l.separation_work(1e-3, 1.0),
        "from_material_detachment_overlap": lambda l: c.jkr.from_material(
            3e10, 1.25e-5, work_of_adhesion=0.2, viscoelastic_coefficient=1e3,
            detachment="displacement_limit").detachment_overlap(),
    },
    "luding": {
        "plastic_limit": lambda l: l.plastic_limit(),
        "unloading_stiffness_after": lambda l: l.unloading_stiffness(1e-4),
        "plastic_overlap": lambda l: l.plastic_overlap(1e-4),
        "equilibrium_overlap": lambda l: l.equilibrium_overlap(),
        "adhesive_overlap": lambda l: l.adhesive_overlap(1e-4),
        "pull_off_force": lambda l: l.pull_off_force(),
        "loop_energy": lambda l: l.loop_energy(1e-4),
        "well_depth": lambda l: l.well_depth(),
        "max_overlap": lambda l: l.max_overlap(M, V),
        "linearised_frequency": lambda l: l.linearised_frequency(M),
        "damping_for_restitution": lambda l: l.damping_for_restitution(0.7, M),
        "recommended_time_step": lambda l: l.recommended_time_step(M),
    },
}

LAWS = list(MEMBERS)

# The adhesive compositions, built as reference.cpp builds them from its `init` list.
COMPOSITIONS = {
    "hooke_reversible_adhesion": lambda i: c.hooke_reversible_adhesion(*i),
    "hooke_irreversible_adhesion": lambda i: c.hooke_irreversible_adhesion(*i),
    "hertz_sjkr": lambda i: c.hertz_sjkr(*i),
    "hertz_sjkr2": lambda i: c.hertz_sjkr(*i, area="linear"),
    "hooke_liquid_bridge": lambda i: c.hooke_liquid_bridge(
        *i, model="willett", viscosity=1e-3, effective_radius=0.25, minimum_gap=1e-5),
    "hertz_liquid_bridge": lambda i: c.hertz_liquid_bridge.from_radii(*i, model="rabinovich"),
}
STATEFUL_COMPOSITIONS = ("hooke_irreversible_adhesion", "hooke_liquid_bridge",
                         "hertz_liquid_bridge")

COMMON_MEMBERS = {
    "stiffness": lambda l: l.stiffness,
    "damping": lambda l: l.damping,
    "adhesion": lambda l: l.adhesion,
    "pull_off_force": lambda l: l.pull_off_force(),
    "interaction_range": lambda l: l.interaction_range(),
    "equilibrium_overlap": lambda l: l.equilibrium_overlap(),
    "separation_work": lambda l: l.separation_work(1e-3),
    "natural_velocity": lambda l: l.natural_velocity(M),
    "with_damping_critical_velocity":
        lambda l: c.critical_velocity(l.with_damping(2 * l.damping), M).value,
}
SJKR_MEMBERS = {
    "effective_radius": lambda l: l.effective_radius,
    "contact_area": lambda l: l.contact_area(1e-3),
    "area_slope": lambda l: l.area_slope(),
    "overlap_limit": lambda l: l.overlap_limit(),
    "from_material": lambda l: (lambda f: [f.stiffness, f.damping, f.adhesion])(
        c.hertz_sjkr.from_material(3e10, 1e5, 0.4, 0.6, 2e4, area=l.area)),
}
BRIDGE_MEMBERS = {
    "capillary_force": lambda l: l.capillary_force(2e-4),
    "capillary_force_contact": lambda l: l.capillary_force(0.0),
    "reference_force": lambda l: l.reference_force(),
    "rupture_distance": lambda l: l.rupture_distance(),
    "immersion_depth": lambda l: l.immersion_depth(2e-4),
    "gap_work": lambda l: l.gap_work(1e-4, 5e-4),
}
COMPOSITION_MEMBERS = {
    "hooke_reversible_adhesion": {
        **COMMON_MEMBERS,
        "tail_stiffness": lambda l: l.tail_stiffness,
        "tail_work": lambda l: l.tail_work(),
    },
    "hooke_irreversible_adhesion": {
        **COMMON_MEMBERS,
        "tail_stiffness": lambda l: l.tail_stiffness,
        "separation_work_held_tail": lambda l: l.separation_work(-2e-4, 1.0),
    },
    "hertz_sjkr": {**COMMON_MEMBERS, **SJKR_MEMBERS},
    "hertz_sjkr2": {**COMMON_MEMBERS, **SJKR_MEMBERS},
    "hooke_liquid_bridge": {
        **COMMON_MEMBERS, **BRIDGE_MEMBERS,
        "from_radii": lambda l: (lambda f: [f.adhesion, f.radius, f.effective_radius,
                                            f.separation_work(1e-3)])(
            c.hooke_liquid_bridge.from_radii(2e5, 0.4, 0.6, 1e-8, 20, 0.2, 3, viscosity=1e-3,
                                             minimum_gap=1e-5)),
    },
    "hertz_liquid_bridge": {
        **COMMON_MEMBERS, **BRIDGE_MEMBERS,
        "from_material": lambda l: (lambda f: [f.stiffness, f.damping, f.adhesion,
                                               f.separation_work(0.0)])(
            c.hertz_liquid_bridge.from_material(3e10, 0.4, 0.6, 1e-8, 20, 0.2, 2e4)),
    },
}


def law_of(ref, name):
    """A law or a composition of the reference, built from its `init` list."""
    if name in COMPOSITIONS:
        return COMPOSITIONS[name](ref["compositions"][name]["init"])
    return make(name, ref["laws"][name]["init"])


@pytest.mark.parametrize("name", LAWS)
def test_analysis_members(ref, name):
    r = ref["laws"][name]
    law = make(name, r["init"])
    for member, call in MEMBERS[name].items():
        assert_close(call(law), r[member], f"{name}.{member}")


@pytest.mark.parametrize("name", LAWS)
def test_every_reference_value_is_checked(ref, name):
    r = ref["laws"][name]
    kernel_keys = {"init", "force", "elastic_force", "collide_stuck", "collide_restitution",
                   "collide_contact_time", "collide_max_overlap", "critical_velocity"}
    assert set(r) - kernel_keys == set(MEMBERS[name])


def check_kernels(ref, r, law, name, stateless):
    """force and elastic_force of `law` on the reference inputs, as arrays (with and without
    out=) and number by number, against the C++ values r["force"], r["elastic_force"]."""
    inp = ref["inputs"]
    d = np.array(inp["overlap"])
    rate = np.array(inp["overlap_rate"])
    mass = np.array(inp["effective_mass"])
    history = None if stateless else np.zeros(len(d))
    assert_close(law.force(d, rate, mass, history), r["force"], f"{name}.force(arrays)")
    out = np.empty(len(d))
    history = None if stateless else np.zeros(len(d))
    assert law.force(d, rate, mass, history, out=out) is out
    assert_close(out, r["force"], f"{name}.force(out=)")
    assert_close(law.elastic_force(d), r["elastic_force"], f"{name}.elastic_force(array)")
    for i in range(len(d)):
        n = law.force(float(d[i]), float(rate[i]), float(mass[i]))
        n = n if stateless else n[0]
        assert close(n, r["force"][i]), f"{name}.force(number) {i}"
        assert close(law.elastic_force(float(d[i])), r["elastic_force"][i])
    return d


@pytest.mark.parametrize("name", LAWS)
def test_force_arrays_and_numbers(ref, name):
    r = ref["laws"][name]
    check_kernels(ref, r, make(name, r["init"]), name, name in ("jkr_hooke", "dmt_hertz"))


@pytest.mark.parametrize("name", ["dmt_hooke_hysteretic", "jkr", "luding"] +
                         list(STATEFUL_COMPOSITIONS))
def test_histories_along_a_path(ref, name):
    """The batch kernel with the caller's history array, step after step, against the scalar
    kernels of the C++ reference, contact by contact."""
    p = ref["paths"][name]
    law = law_of(ref, name)
    n = 37
    d = np.array(p["overlap"]).reshape(8, n)
    rate = np.array(p["overlap_rate"]).reshape(8, n)
    mass = np.array(p["effective_mass"]).reshape(8, n)
    force = np.array(p["force"]).reshape(8, n)
    hist = np.array(p["history"]).reshape(8, n)
    history = np.zeros(n)
    for t in range(8):
        f = law.force(np.ascontiguousarray(d[t]), np.ascontiguousarray(rate[t]),
                      np.ascontiguousarray(mass[t]), history)
        assert_close(f, force[t], f"{name} step {t} force")
        assert_close(history, hist[t], f"{name} step {t} history")
    # The same path through the scalar form, which returns (N, new history).
    h = 0.0
    for t in range(8):
        f, h = law.force(float(d[t, 5]), float(rate[t, 5]), float(mass[t, 5]), h)
        assert close(f, force[t, 5]) and close(h, hist[t, 5])


@pytest.mark.parametrize("name", LAWS)
def test_collide_and_critical_velocity(ref, name):
    r = ref["laws"][name]
    law = make(name, r["init"])
    o = c.collide(law, M, V)
    assert o.stuck == r["collide_stuck"]
    assert_close(o.restitution, r["collide_restitution"], "restitution")
    assert_close(o.contact_time, r["collide_contact_time"], "contact_time")
    assert_close(o.max_overlap, r["collide_max_overlap"], "max_overlap")
    assert_close(c.critical_velocity(law, M).value, r["critical_velocity"], "v_c")


@pytest.mark.parametrize("name", list(COMPOSITIONS))
def test_composition_members(ref, name):
    r = ref["compositions"][name]
    law = law_of(ref, name)
    for member, call in COMPOSITION_MEMBERS[name].items():
        assert_close(call(law), r[member], f"{name}.{member}")


@pytest.mark.parametrize("name", list(COMPOSITIONS))
def test_every_composition_reference_value_is_checked(ref, name):
    r = ref["compositions"][name]
    kernel_keys = {"init", "force", "elastic_force", "elastic_force_held", "engaged",
                   "engaged_held", "touching_held", "collide_stuck", "collide_restitution",
                   "collide_contact_time", "collide_max_overlap", "critical_velocity"}
    assert set(r) - kernel_keys == set(COMPOSITION_MEMBERS[name])
    assert set(ref["compositions"]) == set(COMPOSITIONS)


@pytest.mark.parametrize("name", list(COMPOSITIONS))
def test_composition_force_arrays_and_numbers(ref, name):
    r = ref["compositions"][name]
    law = law_of(ref, name)
    stateless = name not in STATEFUL_COMPOSITIONS
    d = check_kernels(ref, r, law, name, stateless)
    held = None if stateless else np.ones(len(d))
    assert_close(law.elastic_force(d, held), r["elastic_force_held"],
                 f"{name}.elastic_force(array, held)")
    for i in range(len(d)):
        h = None if stateless else 1.0
        assert close(law.elastic_force(float(d[i]), h), r["elastic_force_held"][i])
        assert law.engaged(float(d[i])) == bool(r["engaged"][i]), f"{name}.engaged {i}"
        assert law.engaged(float(d[i]), h) == bool(r["engaged_held"][i])
        assert law.touching(float(d[i]), h) == bool(r["touching_held"][i])


@pytest.mark.parametrize("name", list(COMPOSITIONS))
def test_composition_collide_and_critical_velocity(ref, name):
    r = ref["compositions"][name]
    law = law_of(ref, name)
    o = c.collide(law, M, V)
    assert o.stuck == r["collide_stuck"]
    assert_close(o.restitution, r["collide_restitution"], "restitution")
    assert_close(o.contact_time, r["collide_contact_time"], "contact_time")
    assert_close(o.max_overlap, r["collide_max_overlap"], "max_overlap")
    assert_close(c.critical_velocity(law, M).value, r["critical_velocity"], "v_c")


def test_composition_restitution_map_and_damping_solve(ref):
    r = ref["collision"]
    law = law_of(ref, "hooke_irreversible_adhesion")
    e, stuck = c.restitution_map(law, M, np.array(r["composition_map_speeds"]))
    assert_close(e, r["composition_map_restitution"], "restitution_map")
    assert [bool(s) for s in stuck] == [bool(s) for s in r["composition_map_stuck"]]
    s = c.damping_for_restitution(c.hooke_reversible_adhesion(2e5, 100, 2e5), M, 1.0, 0.7)
    assert s.ok
    assert_close(s.damping, r["composition_damping_for_restitution"], "damping")
    assert_close(s.restitution, r["composition_damping_for_restitution_e"], "e")


def test_composition_parts_and_repr():
    law = c.hooke_liquid_bridge(2e5, 1e-8, 20, 0.2, 0.5, 3, model="rabinovich")
    assert isinstance(law.repulsive, c.jkr_hooke) and law.repulsive.adhesion == 0.0
    assert law.repulsive.stiffness == 2e5 and law.model == "rabinovich"
    again = eval("c." + repr(law))
    assert repr(again) == repr(law) and again.adhesion == law.adhesion
    for law in (c.hooke_reversible_adhesion(2e5, 100, 2e5, 3),
                c.hertz_sjkr(1e7, 1e5, 0.4, 0.6, 2e3, area="linear"),
                c.hertz_liquid_bridge(1e7, 1e-8, 20, 0.2, 0.48, 2e3)):
        assert repr(eval("c." + repr(law))) == repr(law)
    assert isinstance(c.hertz_sjkr(1e7, 1e5, 0.4, 0.6).repulsive, c.dmt_hertz)
    assert c.hooke_irreversible_adhesion(2e5, 100, 2e5, 3).with_damping(7).damping == 7


def test_composition_invalid_parameters():
    with pytest.raises(c.InvalidParameter) as e:
        c.hooke_reversible_adhesion(2e5, -1.0, 2e5)
    assert e.value.field == "adhesion" and str(e.value).startswith("reversible_adhesion: ")
    with pytest.raises(c.InvalidParameter, match="jkr_hooke: stiffness"):
        c.hooke_irreversible_adhesion(0.0, 100, 2e5)
    with pytest.raises(c.InvalidParameter, match=r"irreversible_adhesion: stiffness"):
        c.hooke_irreversible_adhesion(2e5, 100, 0.0)
    with pytest.raises(c.InvalidParameter, match="sjkr_cohesion: radius_i"):
        c.hertz_sjkr(1e7, 1e5, 0.0, 0.6)
    with pytest.raises(c.InvalidParameter, match="sjkr_cohesion: radius_j"):
        c.hertz_sjkr.from_material(3e10, 1e5, 0.4, -1.0)
    with pytest.raises(c.InvalidParameter, match="dmt_hertz: damping"):
        c.hertz_sjkr(1e7, 1e5, 0.4, 0.6, -1.0)
    with pytest.raises(c.InvalidParameter) as e:
        c.hooke_liquid_bridge(1e5, 1e-3, 1.0, 2.0, 1.0)
    assert str(e.value) == ("liquid_bridge: contact_angle = 2 is invalid: must be in [0, pi/2] "
                            "radians (a wetting liquid)")
    with pytest.raises(c.InvalidParameter, match="liquid_bridge: minimum_gap"):
        c.hertz_liquid_bridge(1e7, 1e-8, 20, 0.2, 0.5, viscosity=1e-3, effective_radius=0.25)
    with pytest.raises(c.InvalidParameter, match="liquid_bridge: radius_j"):
        c.hooke_liquid_bridge.from_radii(2e5, 0.4, 0.0, 1e-8, 20, 0.2)
    with pytest.raises(ValueError, match="model"):
        c.hooke_liquid_bridge(2e5, 1e-8, 20, 0.2, 0.5, model="kelvin")
    with pytest.raises(ValueError, match="area"):
        c.hertz_sjkr(1e7, 1e5, 0.4, 0.6, area="disc")
    with pytest.raises(TypeError, match="this law has no history"):
        c.hertz_sjkr(1e7, 1e5, 0.4, 0.6).separation_work(1e-3, 1.0)


def test_restitution_map_and_damping_solve(ref):
    r = ref["collision"]
    law = make("jkr_hooke", ref["laws"]["jkr_hooke"]["init"])
    e, stuck = c.restitution_map(law, M, np.array(r["map_speeds"]))
    assert_close(e, r["map_restitution"], "restitution_map")
    assert [bool(s) for s in stuck] == [bool(s) for s in r["map_stuck"]]
    s = c.damping_for_restitution(c.dmt_hertz(1e6, 100), M, 1.0, 0.7)
    assert s.status == "found" and s.ok
    assert_close(s.damping, r["damping_for_restitution"], "damping")
    assert_close(s.restitution, r["damping_for_restitution_e"], "e")
    assert_close(c.critical_energy_factor(law, M), r["critical_energy_factor"], "G")


FUNCTIONS = {
    "effective_modulus": lambda: c.effective_modulus(60e9, 0.23, 70e9, 0.17),
    "effective_radius": lambda: c.effective_radius(1e-5, 2e-5),
    "effective_mass": lambda: c.effective_mass(1.0, 3.0),
    "hertz_stiffness": lambda: c.hertz_stiffness(3e10, 1e-5),
    "dmt_pull_off_force": lambda: c.dmt_pull_off_force(1e-5, gamma=0.1),
    "jkr_pull_off_force": lambda: c.jkr_pull_off_force(1e-5, work_of_adhesion=0.2),
    "linear_damping_for_restitution": lambda: c.linear_damping_for_restitution(2e5, 0.5, 0.8),
    "linear_restitution": lambda: c.linear_restitution(2e5, 0.5, 50.0),
    "quality_factor_for_restitution": lambda: c.quality_factor_for_restitution(0.8),
    "restitution_for_quality_factor": lambda: c.restitution_for_quality_factor(3.0),
    "hertz_restitution_estimate": lambda: c.hertz_restitution_estimate(1e6, 0.5, 20.0, 0.5),
    "hertz_damping_estimate": lambda: c.hertz_damping_estimate(1e6, 0.5, 0.5, 0.8),
    "effective_adhesion_of": lambda: c.effective_adhesion_of(100.0, 2e5, 10.0, 1.0, 0.5, 0.25, 1.0),
    "cohesion_number": lambda: c.cohesion_number(100.0, 1e3, 0.1),
    "inertial_number": lambda: c.inertial_number(10.0, 1e-3, 100.0, 2500.0),
    "mu_of_i": lambda: c.mu_of_i(0.1),
    "cohesive_mu_of_i": lambda: c.cohesive_mu_of_i(0.05, 0.1),
    "critical_velocity_F1": lambda: c.critical_velocity_F1(10.0),
    "critical_velocity_F2": lambda: c.critical_velocity_F2(10.0),
    "critical_velocity_F_hysteretic": lambda: c.critical_velocity_F_hysteretic(10.0, 2.0),
    "critical_energy_G_jkr": lambda: c.critical_energy_G_jkr(10.0),
    "critical_energy_G_dmt": lambda: c.critical_energy_G_dmt(10.0),
    "critical_energy_G_hysteretic": lambda: c.critical_energy_G_hysteretic(10.0, 2.0),
    "sphere_mass": lambda: c.sphere_mass(2500.0, 5e-5),
    "equivalent_hookean_stiffness": lambda: c.equivalent_hookean_stiffness(3e10, 1.25e-5,
                                                                           1.6e-10, 0.01),
}


def test_functions(ref):
    assert set(ref["functions"]) == set(FUNCTIONS)
    for name, call in FUNCTIONS.items():
        assert_close(call(), ref["functions"][name], name)


def test_coarse_grained_stress(ref):
    x = np.array([[0.3, 0.5, 0.5], [0.7, 0.5, 0.5], [1.2, 0.4, 0.6], [1.6, 0.5, 0.5]])
    v = np.array([[0.1, 0, 0], [-0.1, 0.2, 0], [0, 0, 0.3], [0.05, -0.1, 0]])
    pairs = [(0, 1), (1, 2), (2, 3)]
    f = np.array([[1.0, 0.1, 0], [0.5, -0.2, 0.3], [2.0, 0, 0.1]])
    xi = np.array([x[a] for a, _ in pairs])
    xj = np.array([x[b] for _, b in pairs])
    r = c.coarse_grained_stress(np.zeros(3), np.ones(3), [2, 1, 1], np.array([1.0, 2, 3, 4]),
                                np.full(4, 0.2), x, v, f, xi, xj)
    assert_close(r["stress"].ravel(), ref["stress"]["stress"], "stress")
    assert_close(r["solid_fraction"], ref["stress"]["solid_fraction"], "solid fraction")
    assert_close(r["mean_velocity"].ravel(), ref["stress"]["mean_velocity"], "velocity")


def test_time_step_rule():
    law = c.jkr_hooke(2e5, 100, 3)
    r = c.time_step_rule(law, M)
    assert r["time_step"] == law.recommended_time_step(M)
    assert r["limited_by"] == "elastic" and r["steps_per_half_period"] == 100
    heavy = law.with_damping(1e4)
    assert c.time_step_rule(heavy, M)["limited_by"] == "damping"


def test_invalid_parameter_is_a_value_error_with_field_value_rule():
    with pytest.raises(c.InvalidParameter) as e:
        c.dmt_hooke_hysteretic(2e5, 1.0, 100)
    assert isinstance(e.value, ValueError)
    assert str(e.value) == ("dmt_hooke_hysteretic: unloading_stiffness = 1 is invalid: must "
                            "exceed loading_stiffness (k'_n > k_n, SI 2)")
    assert e.value.field == "unloading_stiffness" and e.value.value == 1.0
    assert e.value.rule.startswith("must exceed")
    with pytest.raises(c.InvalidParameter, match="work_of_adhesion = -1"):
        c.jkr_hooke.from_surface_energy(1e3, 1e-5, work_of_adhesion=-1.0)
    with pytest.raises(TypeError, match="exactly one of gamma"):
        c.jkr_hooke.from_surface_energy(1e3, 1e-5, gamma=0.1, work_of_adhesion=0.2)
    with pytest.raises(c.InvalidParameter, match="cohesion_number: pressure"):
        c.cohesion_number(1.0, -5.0, 1.0)
    with pytest.raises(ValueError, match="detachment"):
        c.jkr(1e6, 1.0, 1.0, detachment="sometimes")


def test_composition_docstrings_with_units():
    for name in COMPOSITIONS:
        cls = c.hertz_sjkr if name == "hertz_sjkr2" else getattr(c, name)
        assert "[N/m" in cls.__doc__ and "[m/s]" in cls.force.__doc__, name
    assert "[m^3]" in c.hooke_liquid_bridge.__doc__
    assert "[rad]" in c.hertz_liquid_bridge.__init__.__doc__
    assert "[J/m^3]" in c.hertz_sjkr.__doc__ and "[1/s]" in c.hooke_reversible_adhesion.__doc__


def test_docstrings_with_units():
    doc = c.jkr_hooke.__doc__
    assert "N_c [N]" in doc and "[N/m]" in doc and "ONE" in doc
    assert "[1/s]" in c.jkr_hooke.force.__doc__ or "[m/s]" in c.jkr_hooke.force.__doc__
    for name in ("collide", "critical_velocity", "cohesion_number", "restitution_map"):
        assert getattr(c, name).__doc__
    assert math.isinf(c.jkr_hooke(1.0, 0.0).quality_factor(1.0))
