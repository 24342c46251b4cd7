"""cohesive: contact laws for cohesive granular media, for DEM codes.

The laws (jkr_hooke, dmt_hertz, dmt_hooke_hysteretic, jkr, luding) and the adhesive
compositions (hooke_reversible_adhesion, hooke_irreversible_adhesion, hertz_sjkr,
hooke_liquid_bridge, hertz_liquid_bridge), their closed-form analysis, force and elastic_force on numbers or float64 arrays (the C++ batch kernels), binary
collisions (collide, critical_velocity, restitution_map, damping_for_restitution), the material
helpers, the cohesion and inertial numbers, the mu(I, C_eff) law and the coarse-grained stress.
Conventions as the C++ library's (docs/conventions.md): N > 0 repulsive; gamma is the energy of
ONE surface, w = 2 gamma the work of adhesion; kernels take m_eff, analysis functions the mass m
of ONE of two identical particles; R* = R_i R_j/(R_i + R_j). The calculator is cohesive.calc
(the command cohesive-calc).
"""
from ._cohesive import *  # noqa: F401,F403
from ._cohesive import CollisionError, InvalidParameter, __version__  # noqa: F401
