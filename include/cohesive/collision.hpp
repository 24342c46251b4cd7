// cohesive/collision.hpp: head-on binary collisions and the critical sticking velocity
// (Mandal, Nicolas & Pouliquen, PNAS 117 (2020), SI 9), for any normal law. Include this
// header; it brings every part:
//
//   collision_types.hpp       options, outcomes, ode_stepper
//   collision_law.hpp         what is asked of a law: customisation points and fallbacks
//   collide.hpp               `collide`
//   critical_velocity.hpp     `critical_velocity`, `critical_energy`, F1, F2, F_h, G
//   detail/gsl_ode.hpp        GSL odeiv2 wrappers;  detail/collision_system.hpp  the scaled ODE
//   detail/illinois.hpp       the one root finder (events in a step, thresholds in v)
//
// Two identical particles of mass m (reduced mass m_eff = m/2) touch at δ = 0 approaching with
// relative speed v. The overlap obeys
//     m_eff δ̈ = −N(δ, δ̇, h)                                       (SI Eq. 1, 6, 7)
// with N the law's normal force (positive repulsive). They stay glued when v is below the
// critical velocity v_c; made dimensionless v_c depends on Q alone (and on k'_n/k_n for the
// hysteretic law) (SI 9):
//     Hookean-JKR    v_c = δ_eq sqrt(k_n/m) F1(Q)                      (SI Eq. 6)
//     Hertzian-DMT   v_c = δ_eq sqrt(k_n/m) (N_c/k_n)^{1/6} F2(Q)      (SI Eq. 7)
//     hysteretic     v_c = (N_c/k_n) sqrt(k_n/m) F_h(Q, k'_n/k_n)      (our scaling)
//     E_c = ½ m v_c² = N_c δ_eq G(Q)   (SI Eq. 8; m is ONE particle's mass, as the paper writes;
//     in terms of the reduced mass E_c = m_eff v_c², so G is twice the "½ m_eff v_c²" factor).
//
// Where the law acts (normal_law.hpp): the collision ends when the law is no longer `engaged`
// while the pair recedes: at δ = 0 for a law acting in contact only (the three shipped laws),
// at some δ < 0, down to −interaction_range, for a law that holds its contact beyond touch.
//
// How a collision is decided (docs/collision.md). With E = ½ m_eff δ̇² − W(δ, h), where W is the
// quasi-static work still needed to separate the pair completely along the present branches
// (collision_law::separation_work), dE/dt ≤ 0 for every dissipative law (viscous damping and,
// for the hysteretic law, loading past δ_max only remove energy), and E = ½ m_eff δ̇² ≥ 0 at
// separation. So E < 0 proves capture. Conversely the outcome is settled within the first
// contact: the receding pair either is let go (separation) or turns round while engaged (where
// W > 0, hence E < 0: captured). A law with a `separation_work` member gets the proof at every
// step; without it W is a quadrature of the elastic force, evaluated only at the receding
// turning point, where the outcome is then settled.
//
// Integration: GSL odeiv2 adaptive steppers on the scaled state (δ/L, δ̇/V), with a relative
// error control. A law's history (the hysteretic law's δ_0, a formed contact) is frozen during
// each step (the right-hand side is then continuous and piecewise smooth) and advanced after it
// by the law's own kernel; such a law restarts at the maximum overlap, where the force may
// switch branch (the hysteretic law leaves its loading line), so no step straddles that switch.
// Events (release receding, δ̇ = 0) are located to the tolerance by re-integrating the last step
// from its start with a root search on its length. GSL's default error handler (which aborts)
// is switched off for the duration of each call and restored afterwards (process-global state:
// do not run collision analysis concurrently with other GSL code that relies on the handler).
//
// Double precision only. Requires GSL (target cohesive::collision).
#pragma once

#include "collide.hpp"
#include "collision_law.hpp"
#include "collision_types.hpp"
#include "critical_velocity.hpp"
#include "dmt_hertz.hpp"
#include "dmt_hooke_hysteretic.hpp"
#include "errors.hpp"
#include "jkr_hooke.hpp"
