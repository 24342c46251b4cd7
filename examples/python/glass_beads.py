"""examples/python/glass_beads.py: a worked set-up, cell by cell, with the Python module.

    PYTHONPATH=<build>/python python3 examples/python/glass_beads.py [output directory]

The question: "my grains are 50 um glass beads, E = 60 GPa, nu = 0.23, gamma = 0.1 J/m^2,
density 2500 kg/m^3, restitution 0.8: which law parameters, which time step, do they stick at
1 cm/s?" Each step below is one call of the library (SI units; conventions as docs/python.md).
"""
import os
import sys

import numpy as np

import cohesive as c
from cohesive import calc

out = sys.argv[1] if len(sys.argv) > 1 else "out-python"
os.makedirs(out, exist_ok=True)

# %% 1. The grains: two identical spheres, R* = d/4 (radii, not diameters), m of ONE particle.
d, rho, E, nu, gamma = 50e-6, 2500.0, 60e9, 0.23, 0.1
m = c.sphere_mass(rho, d)
r_eff = c.effective_radius(d / 2, d / 2)
e_eff = c.effective_modulus(E, nu, E, nu)
print(f"m = {m:.4g} kg, R* = {r_eff:.4g} m, E* = {e_eff:.4g} Pa")

# %% 2. The law: Hookean-JKR, with the stiffness of the Hertz contact's largest overlap at the
# impact speed, the JKR pull-off 3 pi gamma R* and the damping of restitution 0.8 (Q(e)).
v = 0.01
k = c.equivalent_hookean_stiffness(e_eff, r_eff, m, v)
q = c.quality_factor_for_restitution(0.8)
law = c.jkr_hooke.from_quality_factor(
    k, c.jkr_hooke.from_surface_energy(k, r_eff, gamma=gamma).adhesion, q, m)
print(law)
print(f"delta_eq/d = {law.equilibrium_overlap() / d:.3g}, Q = {law.quality_factor(m):.4g}, "
      f"dt = {law.recommended_time_step(m):.4g} s")

# %% 3. Do they stick at 1 cm/s? One collision, then the threshold itself.
o = c.collide(law, m, v)
vc = c.critical_velocity(law, m)
print(f"at {v} m/s: {'they stick' if o.stuck else 'they rebound'}; v_c = {vc.value:.4g} m/s")

# %% 4. Restitution against impact speed, around v_c.
speeds = np.geomspace(vc.value / 10, vc.value * 10, 9)
e, stuck = c.restitution_map(law, m, speeds)
for s, ei, st in zip(speeds, e, stuck):
    print(f"  v = {s:9.4g} m/s  {'stuck' if st else f'e = {ei:.4f}'}")

# %% 5. Forces over many contacts at once, from numpy (the C++ batch kernel).
overlap = np.linspace(0.0, 3 * law.equilibrium_overlap(), 10_000)
force = law.force(overlap, np.zeros_like(overlap), np.full_like(overlap, m / 2))
print(f"largest tension {-force.min():.4g} N (N_c = {law.adhesion:.4g} N)")

# %% 6. The same set-up through the calculator, with CSV files and plots.
r = calc.compute("jkr_hooke", youngs=E, poisson=nu, gamma=gamma, density=rho, diameter=d,
                 restitution=0.8, impact_speed=v, pressure=1000.0)
print(calc.format_report(r))
for path in calc.write_csv(r, out):
    print("wrote", path)
try:
    for path in calc.write_plots(r, out):
        print("wrote", path)
except ImportError:
    print("matplotlib not installed: no plots")
