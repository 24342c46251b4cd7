"""cohesive.calc: the parameters, time step and sticking of a cohesive DEM set-up.

    cohesive-calc --law jkr_hooke --youngs 60e9 --poisson 0.23 --gamma 0.1 \\
        --density 2500 --diameter 50e-6 --restitution 0.8 --impact-speed 0.01 --pressure 1000

(or ``python3 -m cohesive.calc ...``). Every number comes from the library's own functions
(the module cohesive); this file only chooses which ones to call and prints them. SI units.

Conventions (the library's, docs/conventions.md), printed with the results:
  - two identical spheres of diameter d: R* = d/4 (R_i R_j/(R_i + R_j), radii), m = rho pi d^3/6
    the mass of ONE particle, m_eff = m/2; Q is written with m;
  - gamma is the energy of ONE surface; w = 2 gamma the work of adhesion; pull-off
    N_c = 3 pi gamma R* (JKR) for jkr_hooke, 4 pi gamma R* (DMT) for the other two laws;
  - N > 0 is repulsive; delta > 0 in contact;
  - the Hookean laws have no material stiffness: k_n is the linear spring with the Hertz
    contact's largest overlap at the stiffness speed (default: the impact speed), unless
    --stiffness gives it;
  - a restitution e is that of the law WITHOUT adhesion (N_c = 0) at the impact speed: closed
    form Q(e) for jkr_hooke, a collision root search for the other two.
"""

import argparse
import math
import os
import sys

from . import _cohesive as c

LAWS = ("jkr_hooke", "dmt_hertz", "dmt_hooke_hysteretic")

CONVENTIONS = (
    "two identical spheres: R* = d/4, m = rho pi d^3/6 (ONE particle), m_eff = m/2; "
    "Q written with m; gamma per surface (w = 2 gamma); N > 0 repulsive; SI units"
)


def _energy(gamma, work_of_adhesion):
    if (gamma is None) == (work_of_adhesion is None):
        raise TypeError("give exactly one of gamma (ONE surface) and work_of_adhesion (w = 2 gamma)")
    return {"gamma": gamma} if gamma is not None else {"work_of_adhesion": work_of_adhesion}


def build_law(law="jkr_hooke", *, diameter, density, youngs=None, poisson=None, gamma=None,
              work_of_adhesion=None, stiffness=None, adhesion=None, stiffness_ratio=2.0,
              stiffness_speed=None, restitution=None, quality_factor=None, damping=None,
              impact_speed):
    """The law of the set-up and how its stiffness, adhesion and damping were chosen.

    Returns (law, notes, extra): notes maps a parameter to its rule, extra holds the
    geometry (particle_mass, effective_mass, effective_radius, effective_modulus).
    """
    if law not in LAWS:
        raise ValueError(f"law = {law!r} is invalid: must be one of {', '.join(LAWS)}")
    given = [x is not None for x in (restitution, quality_factor, damping)]
    if sum(given) > 1:
        raise TypeError("give at most one of restitution, quality_factor and damping")
    m = c.sphere_mass(density, diameter)
    radius = diameter / 2
    r_eff = c.effective_radius(radius, radius)
    m_eff = c.effective_mass(m, m)
    e_eff = None
    if youngs is not None or poisson is not None:
        if youngs is None or poisson is None:
            raise TypeError("give both youngs and poisson (or neither, with stiffness)")
        e_eff = c.effective_modulus(youngs, poisson, youngs, poisson)
    extra = {"particle_mass": m, "effective_mass": m_eff, "effective_radius": r_eff,
             "effective_modulus": e_eff}
    notes = {}
    has_energy = gamma is not None or work_of_adhesion is not None
    if adhesion is None and not has_energy:
        raise TypeError("give the surface energy (gamma or work_of_adhesion) or the adhesion N_c")

    # Stiffness.
    if stiffness is not None:
        k = stiffness
        notes["stiffness"] = "given"
    elif e_eff is None:
        raise TypeError("give youngs and poisson, or the stiffness")
    elif law == "dmt_hertz":
        k = c.hertz_stiffness(e_eff, r_eff)
        notes["stiffness"] = "k_n = (4/3) E* sqrt(R*) (Hertz)"
    else:
        v_k = impact_speed if stiffness_speed is None else stiffness_speed
        k = c.equivalent_hookean_stiffness(e_eff, r_eff, m, v_k)
        notes["stiffness"] = (f"linear spring with the Hertz largest overlap at {v_k:g} m/s "
                              "(k_n = m_eff v^2/delta_max^2)")

    # Adhesion, as the law's own material constructor has it.
    if law == "jkr_hooke":
        base = (c.jkr_hooke(k, adhesion) if adhesion is not None else
                c.jkr_hooke.from_surface_energy(k, r_eff, **_energy(gamma, work_of_adhesion)))
        notes["adhesion"] = "given" if adhesion is not None else "N_c = 3 pi gamma R* (JKR pull-off)"
        free = c.jkr_hooke(k, 0.0)
    elif law == "dmt_hertz":
        if adhesion is not None:
            base = c.dmt_hertz(k, adhesion)
        elif stiffness is None:
            base = c.dmt_hertz.from_material(e_eff, r_eff, **_energy(gamma, work_of_adhesion))
        else:
            base = c.dmt_hertz(k, c.dmt_pull_off_force(r_eff, **_energy(gamma, work_of_adhesion)))
        notes["adhesion"] = "given" if adhesion is not None else "N_c = 4 pi gamma R* (DMT pull-off)"
        free = c.dmt_hertz(k, 0.0)
    else:
        kp = stiffness_ratio * k
        base = (c.dmt_hooke_hysteretic(k, kp, adhesion) if adhesion is not None else
                c.dmt_hooke_hysteretic.from_surface_energy(k, kp, r_eff,
                                                           **_energy(gamma, work_of_adhesion)))
        notes["adhesion"] = "given" if adhesion is not None else "N_c = 4 pi gamma R* (DMT pull-off)"
        notes["unloading_stiffness"] = f"k'_n = {stiffness_ratio:g} k_n"
        free = c.dmt_hooke_hysteretic(k, kp, 0.0)

    # Damping.
    search = None
    if quality_factor is not None:
        if law == "dmt_hooke_hysteretic":
            chosen = c.dmt_hooke_hysteretic.from_quality_factor(
                base.loading_stiffness, base.unloading_stiffness, base.adhesion, quality_factor, m)
        else:
            chosen = type(base).from_quality_factor(base.stiffness, base.adhesion, quality_factor, m)
        notes["damping"] = f"from the quality factor Q = {quality_factor:g}"
    elif restitution is not None:
        if law == "jkr_hooke":
            q = c.quality_factor_for_restitution(restitution)
            chosen = c.jkr_hooke.from_quality_factor(base.stiffness, base.adhesion, q, m)
            notes["damping"] = (f"Q(e) = sqrt((1 + pi^2/ln^2 e)/8) = {q:.6g}: restitution "
                                f"{restitution:g} without adhesion (closed form)")
        else:
            if law == "dmt_hertz":
                guess = c.hertz_damping_estimate(k, m_eff, impact_speed, restitution)
            else:
                guess = c.linear_damping_for_restitution(k, m_eff, restitution)
            if not guess > 0:
                guess = 1.0
            search = c.damping_for_restitution(free, m, impact_speed, restitution,
                                               initial_damping=guess)
            if search.status not in ("found", "above_undamped"):
                raise ValueError(f"damping_for_restitution: no damping gives e = {restitution:g} "
                                 f"at {impact_speed:g} m/s ({search.status})")
            chosen = base.with_damping(search.damping)
            if search.status == "above_undamped":
                notes["damping"] = (f"0: the undamped law already has e = "
                                    f"{search.undamped_restitution:.6g} < {restitution:g}")
            else:
                notes["damping"] = (f"restitution {restitution:g} without adhesion at "
                                    f"{impact_speed:g} m/s (collision root search, "
                                    f"{search.collisions} collisions)")
    elif damping is not None:
        chosen = base.with_damping(damping)
        notes["damping"] = "given"
    else:
        chosen = base
        notes["damping"] = "none (undamped)"
    extra["restitution_search"] = search
    return chosen, notes, extra


def compute(law="jkr_hooke", *, diameter, density, impact_speed, pressure=None,
            critical=True, **material):
    """Everything the calculator prints, as a dict of numbers and strings (SI units)."""
    chosen, notes, extra = build_law(law, diameter=diameter, density=density,
                                     impact_speed=impact_speed, **material)
    m = extra["particle_mass"]
    out = {"law": law, "conventions": CONVENTIONS, "diameter": diameter,
           "particle_mass": m, "effective_mass": extra["effective_mass"],
           "effective_radius": extra["effective_radius"],
           "effective_modulus": extra["effective_modulus"], "notes": notes}
    if law == "dmt_hooke_hysteretic":
        out["stiffness"] = chosen.loading_stiffness
        out["unloading_stiffness"] = chosen.unloading_stiffness
    else:
        out["stiffness"] = chosen.stiffness
    out["adhesion"] = chosen.adhesion
    out["damping"] = chosen.damping
    out["equilibrium_overlap"] = chosen.equilibrium_overlap()
    out["equilibrium_overlap_over_diameter"] = out["equilibrium_overlap"] / diameter
    out["pull_off_force"] = chosen.pull_off_force()
    out["quality_factor"] = chosen.quality_factor(m)
    out["max_overlap"] = chosen.max_overlap(m, impact_speed)
    out["contact_time"] = chosen.contact_time(m, impact_speed)
    rule = c.time_step_rule(chosen, m, impact_speed)
    out["time_step"] = rule["time_step"]
    out["time_step_elastic_limit"] = rule["elastic_limit"]
    out["time_step_limited_by"] = rule["limited_by"]
    out["steps_per_half_period"] = rule["steps_per_half_period"]
    outcome = c.collide(chosen, m, impact_speed)
    out["impact_speed"] = impact_speed
    out["sticks"] = bool(outcome.stuck)
    out["restitution_at_impact"] = 0.0 if outcome.stuck else outcome.restitution
    out["collision_contact_time"] = outcome.contact_time
    if critical:
        vc = c.critical_velocity(chosen, m)
        out["critical_velocity"] = vc.value
        out["critical_velocity_regime"] = vc.regime
        out["critical_velocity_upper"] = vc.upper_value
    if law in ("jkr_hooke", "dmt_hertz"):
        out["effective_adhesion"] = c.effective_adhesion(chosen, diameter, m)
    if pressure is not None:
        out["pressure"] = pressure
        out["cohesion_number"] = c.cohesion_number(chosen.adhesion, pressure, diameter)
        if "effective_adhesion" in out:
            out["effective_cohesion_number"] = c.cohesion_number(out["effective_adhesion"],
                                                                 pressure, diameter)
    out["_law"] = chosen
    return out


def _time_step_rule_text(r):
    n = r["steps_per_half_period"]
    if r["time_step_limited_by"] == "damping":
        return "damping limit 0.1/(damping rate), below t_el/%d = %.4g s" % (
            n, r["time_step_elastic_limit"])
    return "t_el/%d, t_el = pi sqrt(m_eff/k_max) (elastic half period)" % n


def format_report(r):
    """The printed report of a `compute` result."""
    lines = []
    notes = r["notes"]

    def row(name, value, unit="", note=""):
        if isinstance(value, float):
            text = "%.6g" % value
        else:
            text = str(value)
        lines.append(f"  {name:<34} {text:>14} {unit:<10} {note}".rstrip())

    lines.append(f"cohesive-calc: law {r['law']}")
    lines.append(f"conventions: {r['conventions']}")
    lines.append("geometry and material")
    row("diameter d", r["diameter"], "m")
    row("particle mass m", r["particle_mass"], "kg", "ONE particle")
    row("effective radius R*", r["effective_radius"], "m")
    if r["effective_modulus"] is not None:
        row("effective modulus E*", r["effective_modulus"], "Pa", "E/(2(1 - nu^2))")
    lines.append("law parameters")
    hertz = r["law"] == "dmt_hertz"
    row("stiffness k_n", r["stiffness"], "N/m^1.5" if hertz else "N/m", notes.get("stiffness", ""))
    if "unloading_stiffness" in r:
        row("unloading stiffness k'_n", r["unloading_stiffness"], "N/m",
            notes.get("unloading_stiffness", ""))
    row("adhesion N_c", r["adhesion"], "N", notes.get("adhesion", ""))
    row("damping gamma_n", r["damping"], "1/(s m^.5)" if hertz else "1/s",
        notes.get("damping", ""))
    lines.append("analysis")
    row("equilibrium overlap delta_eq", r["equilibrium_overlap"], "m")
    row("delta_eq / d", r["equilibrium_overlap_over_diameter"], "-")
    row("pull-off force", r["pull_off_force"], "N")
    row("quality factor Q", r["quality_factor"], "-", "Q with m, not m_eff")
    row("largest overlap at impact", r["max_overlap"], "m", "undamped")
    row("contact time", r["contact_time"], "s",
        "Hertz, at the impact speed" if hertz else "N_c -> 0 (linear)")
    row("recommended time step", r["time_step"], "s", _time_step_rule_text(r))
    lines.append(f"collision at the impact speed {r['impact_speed']:g} m/s")
    row("outcome", "STICKS" if r["sticks"] else "rebounds")
    if not r["sticks"]:
        row("restitution", r["restitution_at_impact"], "-", "with adhesion")
        row("contact time", r["collision_contact_time"], "s", "integrated collision")
    if "critical_velocity" in r:
        note = {"threshold": "sticks below v_c",
                "always_sticks": "sticks at every speed scanned",
                "never_sticks": "never sticks"}[r["critical_velocity_regime"]]
        if math.isfinite(r.get("critical_velocity_upper", math.inf)):
            note += "; sticks again above %.4g m/s" % r["critical_velocity_upper"]
        row("critical sticking velocity v_c", r["critical_velocity"], "m/s", note)
    if "effective_adhesion" in r:
        row("effective adhesion N_c^eff", r["effective_adhesion"], "N",
            "main text Eq. 2" if r["law"] == "jkr_hooke" else "SI 6 Eq. 4")
    if "pressure" in r:
        lines.append(f"at the pressure P = {r['pressure']:g} Pa")
        row("cohesion number C", r["cohesion_number"], "-", "N_c/(P d^2)")
        if "effective_cohesion_number" in r:
            row("effective cohesion C_eff", r["effective_cohesion_number"], "-",
                "N_c^eff/(P d^2)")
    return "\n".join(lines)


def curves(r, points=200, speeds=25):
    """Force-overlap curve and restitution against impact speed of a `compute` result."""
    import numpy as np

    law = r["_law"]
    m = r["particle_mass"]
    top = 2.0 * max(r["equilibrium_overlap"], r["max_overlap"])
    load = np.linspace(0.0, top, points)
    path = np.concatenate([load, load[::-1]])
    force = np.empty_like(path)
    history = 0.0
    stateless = r["law"] != "dmt_hooke_hysteretic"
    for i, d in enumerate(path):
        if stateless:
            force[i] = law.elastic_force(float(d))
        else:
            n, history = law.force(float(d), 0.0, r["effective_mass"], history)
            force[i] = n
    centre = r.get("critical_velocity", r["impact_speed"])
    if not (centre > 0 and math.isfinite(centre)):
        centre = r["impact_speed"]
    v = np.geomspace(centre / 30.0, centre * 30.0, speeds)
    e, stuck = c.restitution_map(law, m, v)
    return {"overlap": path, "force": force, "impact_speed": v, "restitution": e, "stuck": stuck}


def write_csv(r, directory):
    k = curves(r)
    os.makedirs(directory, exist_ok=True)
    paths = [os.path.join(directory, f"{r['law']}_force.csv"),
             os.path.join(directory, f"{r['law']}_restitution.csv")]
    with open(paths[0], "w") as f:
        f.write("overlap_m,elastic_force_N\n")
        for d, n in zip(k["overlap"], k["force"]):
            f.write(f"{d:.17g},{n:.17g}\n")
    with open(paths[1], "w") as f:
        f.write("impact_speed_m_per_s,restitution,stuck\n")
        for v, e, s in zip(k["impact_speed"], k["restitution"], k["stuck"]):
            f.write(f"{v:.17g},{e:.17g},{int(s)}\n")
    return paths


def write_plots(r, directory):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k = curves(r)
    os.makedirs(directory, exist_ok=True)
    paths = [os.path.join(directory, f"{r['law']}_force.png"),
             os.path.join(directory, f"{r['law']}_restitution.png")]
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(k["overlap"] / r["diameter"], k["force"] / r["adhesion"] if r["adhesion"] > 0
            else k["force"])
    ax.axhline(0, color="0.6", lw=0.8)
    ax.set_xlabel("overlap / d")
    ax.set_ylabel("elastic force / N_c" if r["adhesion"] > 0 else "elastic force [N]")
    ax.set_title(f"{r['law']}: force against overlap")
    fig.tight_layout()
    fig.savefig(paths[0], dpi=120)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.semilogx(k["impact_speed"], k["restitution"], "o-", ms=3)
    if "critical_velocity" in r and math.isfinite(r["critical_velocity"]):
        ax.axvline(r["critical_velocity"], color="C3", ls="--", label="v_c")
        ax.legend()
    ax.set_xlabel("impact speed [m/s]")
    ax.set_ylabel("restitution (0: stuck)")
    ax.set_title(f"{r['law']}: restitution against impact speed")
    fig.tight_layout()
    fig.savefig(paths[1], dpi=120)
    plt.close(fig)
    return paths


def parser():
    p = argparse.ArgumentParser(
        prog="cohesive-calc",
        description="Contact-law parameters, time step and sticking for a cohesive DEM set-up "
                    "of identical spheres (SI units). " + CONVENTIONS + ".")
    p.add_argument("--law", choices=LAWS, default="jkr_hooke", help="the normal law")
    g = p.add_argument_group("grains")
    g.add_argument("--diameter", type=float, required=True, help="d [m]")
    g.add_argument("--density", type=float, required=True, help="rho [kg/m^3]")
    g.add_argument("--youngs", type=float, help="Young's modulus E [Pa]")
    g.add_argument("--poisson", type=float, help="Poisson's ratio nu [-]")
    s = g.add_mutually_exclusive_group()
    s.add_argument("--gamma", type=float, help="surface energy of ONE surface [J/m^2]")
    s.add_argument("--work-of-adhesion", type=float, help="w = 2 gamma [J/m^2]")
    o = p.add_argument_group("law parameters given directly (override the material's)")
    o.add_argument("--stiffness", type=float, help="k_n [N/m, N/m^1.5 for dmt_hertz]")
    o.add_argument("--adhesion", type=float, help="N_c [N]")
    o.add_argument("--stiffness-ratio", type=float, default=2.0,
                   help="k'_n/k_n of dmt_hooke_hysteretic (default 2)")
    o.add_argument("--stiffness-speed", type=float,
                   help="speed [m/s] of the Hookean stiffness rule (default: the impact speed)")
    d = p.add_argument_group("damping (one of)")
    dd = d.add_mutually_exclusive_group()
    dd.add_argument("--restitution", type=float, help="e without adhesion at the impact speed")
    dd.add_argument("--quality-factor", "-Q", type=float, help="Q [-]")
    dd.add_argument("--damping", type=float, help="gamma_n in the law's unit")
    p.add_argument("--impact-speed", type=float, required=True, help="relative speed [m/s]")
    p.add_argument("--pressure", type=float, help="confining pressure P [Pa]")
    p.add_argument("--no-critical", action="store_true", help="skip the v_c search")
    p.add_argument("--csv", metavar="DIR", help="write force-overlap and restitution CSV files")
    p.add_argument("--plot", metavar="DIR", help="write the same as PNG plots (matplotlib)")
    return p


def main(argv=None):
    a = parser().parse_args(argv)
    try:
        r = compute(a.law, diameter=a.diameter, density=a.density, impact_speed=a.impact_speed,
                    pressure=a.pressure, critical=not a.no_critical, youngs=a.youngs,
                    poisson=a.poisson, gamma=a.gamma, work_of_adhesion=a.work_of_adhesion,
                    stiffness=a.stiffness, adhesion=a.adhesion,
                    stiffness_ratio=a.stiffness_ratio, stiffness_speed=a.stiffness_speed,
                    restitution=a.restitution, quality_factor=a.quality_factor,
                    damping=a.damping)
    except (ValueError, TypeError) as e:
        print(f"cohesive-calc: {e}", file=sys.stderr)
        return 2
    print(format_report(r))
    if a.csv:
        for path in write_csv(r, a.csv):
            print(f"wrote {path}")
    if a.plot:
        for path in write_plots(r, a.plot):
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
