// Unit tests of whole contacts (contact.hpp), part 4: oblique collisions of two spheres (and of
// a sphere with a flat wall, make_wall_geometry: LAMMPS's lammps#5007 was a wall), integrated
// with velocity Verlet including
// rotation (I = 2/5 m R², tests/support/contact_helpers.hpp `oblique_collision`) through
// contact::evaluate, frictional and cohesive, for the three normal laws and every composition.
//
// 1. No collision ends with more energy than it began with (LAMMPS's fix wall/gran gained up to
//    34% at grazing angles, lammps/lammps#5007), at impact angles from 0 to 89 degrees. "Energy"
//    is the kinetic energy (translational + rotational) when the pair separates; a pair that stays
//    stuck (or is still in contact at the time limit) also holds the energy stored in the contact
//    (−U of the normal law, its `separation_work`, and ½ k s² of each spring): a stuck cohesive
//    pair rolling in its adhesive well legitimately has more kinetic energy than it came with
//    (the orbit shrinks by δ_eq and the spin-up comes out of the well), so the kinetic energy
//    alone is not the bound there. A separate test checks kinetic + stored ≤ initial at every
//    step. Runs end at separation, or after 1000 steps (2500 for the every-degree sweep) stuck.
//    Time-discretisation tolerance (derived, then checked against the runs' margins):
//      - each crossing of δ = 0 (two per collision) happens between steps: the first (last) step in
//        contact applies for a whole step a force the exact motion applies for part of it, which
//        misplaces at most |U(δ_1)| + |N_el(δ_1)| δ_1 with δ_1 ≤ v_n dt (the overlap one step
//        of impact speed v_n brings): for the Hertzian-DMT law this is ≈ 2 N_c v_n dt (the
//        adhesion switches on at once), for the Hookean-JKR law ≈ (5/3) sqrt(4 N_c k_n) (v_n dt)^{3/2};
//      - in contact, velocity Verlet conserves a shadow energy that differs from the true one by a
//        relative (ω dt)²/8, with ω = π/t_el the law's stiffest frequency (ω dt = π/N at the
//        recommended step, N = the law's steps_per_half_period); allowed: (ω dt)²/4 of
//        (initial + well depth).
//    tol = 2 [|U(v_n dt)| + |N_el(v_n dt)| v_n dt] + (ω dt)²/4 (E_0 + well depth).
//    Each law runs at its own recommended_time_step (the Hertzian law's at the impact speed).
//    The largest excess/tol seen is 0.21 (COHESIVE_TEST_VERBOSE=1 prints it); at 76 degrees the
//    tolerance is 0.4% of the impact energy, so LAMMPS's +34% would exceed it about 100 times.
// 2. Every term of the power breakdown ≥ 0 in these collisions.
// 3. The power breakdown over a whole collision: Σ power.total() dt = E_0 − E_final within the
//    time-discretisation error, which is estimated from the run itself (Richardson, first order):
//    runs at h = dt/4 and h/2 (dt the Hookean-JKR law's recommended step), error
//    e(h/2) ≤ 2 |e(h) − e(h/2)| + 2 (crossing error at h/2).
//    Any part of the mismatch that does not shrink with the step is not discretisation.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <string>
#include <type_traits>

#include "contact_helpers.hpp"

namespace cz = cohesive;
using namespace contact_test;

namespace {

const double pi = 3.14159265358979323846;

/// The energy one boundary crossing may misplace: |U(δ_1)| + |N_el(δ_1)| δ_1, δ_1 = v_n dt.
template <class Law>
double crossing_error(const Law& law, double normal_speed, double dt) {
  const double d = std::fabs(normal_speed) * dt;
  return std::fabs(law.separation_work(d)) + std::fabs(law.elastic_force(d)) * d;
}

/// The law's recommended step for these collisions, and its stiffest elastic half period.
template <class Law>
double time_step_for(const Law& law, double speed) {
  if constexpr (std::is_same<Law, cz::dmt_hertz<double>>::value)
    return law.recommended_time_step(particle_mass, speed);
  else
    return law.recommended_time_step(particle_mass);
}
template <class Law>
double half_period(const Law& law, double speed) {
  double k;
  if constexpr (std::is_same<Law, cz::dmt_hertz<double>>::value)
    k = law.stiffness_at(law.max_overlap(particle_mass, speed));
  else
    k = law.max_stiffness();
  return pi * std::sqrt(particle_mass / 2 / k);
}

template <class Contact>
double energy_tolerance(const Contact& c, const collision_record& r, double dt, double speed) {
  const double omega_dt = pi * dt / half_period(c.normal(), speed);
  const double shadow = omega_dt * omega_dt / 4;
  return 2 * crossing_error(c.normal(), r.impact_normal_speed, dt) +
         shadow * (r.initial_energy + c.normal().well_depth());
}

struct sweep_result {
  worst_case energy, per_step, power;
  int separated = 0, stuck = 0;
};

/// Sweeps impact angles (every `angle_step` degrees from 0, and 89) for one contact, speed, wall
/// and spin; accumulates the energy margins.
template <class Contact>
void sweep(const std::string& name, const Contact& c, double speed, bool wall, double spin,
           int angle_step, double dt, sweep_result& out, int max_steps = 2500) {
  for (int angle = 0; angle <= 89; angle = (angle + angle_step > 89 && angle < 89) ? 89 : angle + angle_step) {
    const collision_record r = oblique_collision(c, angle, speed, dt, wall, spin, max_steps);
    const double tol = energy_tolerance(c, r, dt, speed);
    const double end = r.separated ? r.final_energy : r.final_mechanical;
    char where[240];
    std::snprintf(where, sizeof where, "%s, v = %g, %s, spin %g, angle %d deg: %s, E0 %.6g, E_end %.6g",
                  name.c_str(), speed, wall ? "wall" : "two spheres", spin, angle,
                  r.separated ? "separated" : "stuck", r.initial_energy, end);
    out.energy.update(std::max(end - r.initial_energy, 0.0), tol, [&] { return std::string(where); });
    out.per_step.update(std::max(r.max_mechanical - r.initial_energy, 0.0), tol,
                        [&] { return std::string(where) + " (max over the steps of kinetic + stored)"; });
    // power terms: rounding relative to the power scale E0/dt
    out.power.update(std::max(-r.min_power_term, 0.0), 1e-12 * r.initial_energy / dt,
                     [&] { return std::string(where) + ", most negative power term " + std::to_string(r.min_power_term); });
    (r.separated ? out.separated : out.stuck) += 1;
  }
}

template <class Law>
void sweep_law(const Law& law, const char* law_name, double speed, sweep_result& out,
               int angle_step, std::initializer_list<double> spins = {0.0},
               std::initializer_list<bool> walls = {false}) {
  const double dt = time_step_for(law, speed);
  for_each_composition<3>(law, law_name, [&](const std::string& name, const auto& c) {
    for (bool wall : walls)
      for (double spin : spins) sweep(name, c, speed, wall, spin, angle_step, dt, out, 1000);
  });
}

}  // namespace

TEST_CASE("oblique collisions, 0 to 89 degrees: never more energy at the end than at the start "
          "(lammps#5007)",
          "[contact][collision][energy]") {
  const double dt = jkr_law<double>().recommended_time_step(particle_mass);
  sweep_result res;
  SECTION("the example's contact: Hookean-JKR + cundall_strack::matching, every degree") {
    using L = cz::jkr_hooke<double>;
    const L law = jkr_law<double>();
    const auto cs = cz::cundall_strack<double, 3>::matching(law, 0.5);
    const contact<L, cz::cundall_strack<double, 3>> c(law, cs);
    for (bool wall : {false, true}) sweep("jkr_hooke + cundall_strack::matching", c, 2.0, wall, 0.0, 1, dt, res);
    sweep("jkr_hooke + cundall_strack::matching", c, 2.0, false, 40.0, 2, dt, res);
    // slower: most of these stick at grazing angles
    sweep("jkr_hooke + cundall_strack::matching", c, 0.8, false, -40.0, 6, dt, res, 1000);
  }
  SECTION("every composition of the three laws (damped, Q = 10), every 10 degrees") {
    sweep_law(jkr_law<double>(), "jkr_hooke", 2.0, res, 10, {0.0}, {false, true});
    sweep_law(dmt_law<double>(), "dmt_hertz", 2.0, res, 10);
    sweep_law(hysteretic_law<double>(), "dmt_hooke_hysteretic", 2.0, res, 10);
  }
  SECTION("undamped normal laws (friction the only loss), spinning, every 10 degrees") {
    sweep_law(jkr_law<double>(0), "jkr_hooke (undamped)", 2.0, res, 10, {0.0, 40.0});
    sweep_law(dmt_law<double>(0), "dmt_hertz (undamped)", 2.0, res, 10, {40.0}, {true});
  }
  res.energy.report("energy at the end");
  INFO(res.separated << " collisions separated, " << res.stuck << " stuck");
  INFO("energy at the end: " << res.energy.where << " (worst excess/tol " << res.energy.ratio << ")");
  CHECK(res.energy.ok());
  CHECK(res.separated > 0);
  CHECK(res.stuck > 0);
}

TEST_CASE("oblique collisions: kinetic + stored energy never exceeds the initial energy, at any step",
          "[contact][collision][energy]") {
  // Stricter than the end state: the energy stored in the contact (normal −U and the springs)
  // plus the kinetic energy can only fall. Fails with the damped springs (the same cause as the
  // negative power terms, docs/contact.md "Known issues"): a spinning sphere grazing at impact has
  // m_eff γ_t |v_t| ≫ μ F_crit, and the slip rule ξ = −(F_t + m_eff γ_t v_t)/k_t loads the spring
  // with (m_eff γ_t |v_t| − μ F_crit)²/(2 k_t) in one step (e.g. 6.8 of an initial 82).
  const double dt = jkr_law<double>().recommended_time_step(particle_mass);
  using L = cz::jkr_hooke<double>;
  const L law = jkr_law<double>();
  const contact<L, cz::cundall_strack<double, 3>> c(law, cz::cundall_strack<double, 3>::matching(law));
  sweep_result res;
  for (bool wall : {false, true}) sweep("jkr_hooke + cundall_strack::matching", c, 2.0, wall, 40.0, 4, dt, res, 1000);
  res.per_step.report("energy at every step");
  INFO("energy at every step: " << res.per_step.where);
  CHECK(res.per_step.ok());
}

TEST_CASE("oblique collisions: every term of the power breakdown is non-negative",
          "[contact][collision][power]") {
  // Fails with the damped springs (see test_contact_coulomb.cpp and docs/contact.md, "Known
  // issues"): a spinning sphere slides at impact with m_eff γ_t |v_t| > μ F_crit.
  const double dt = jkr_law<double>().recommended_time_step(particle_mass);
  using L = cz::jkr_hooke<double>;
  const L law = jkr_law<double>();
  sweep_result res;
  for (double spin : {0.0, 40.0})
    sweep("jkr_hooke + cundall_strack::matching",
          contact<L, cz::cundall_strack<double, 3>>(law, cz::cundall_strack<double, 3>::matching(law)),
          2.0, false, spin, 6, dt, res, 1000);
  res.power.report("power terms");
  INFO(res.power.where);
  CHECK(res.power.ok());
}

namespace {

/// ∫ power dt against the energy lost, at h and h/2; returns (error at h/2, its tolerance).
struct integral_check {
  double error = 0, tolerance = 0, released = 0;
  bool separated = false;
};

template <class Contact>
integral_check power_integral(const Contact& c, double angle, double speed, bool wall, double spin,
                              double h) {
  const collision_record a = oblique_collision(c, angle, speed, h, wall, spin, 40000);
  const collision_record b = oblique_collision(c, angle, speed, h / 2, wall, spin, 80000);
  integral_check out;
  out.separated = a.separated && b.separated;
  const double ea = a.dissipated - (a.initial_energy - a.final_energy);
  const double eb = b.dissipated - (b.initial_energy - b.final_energy);
  out.error = std::fabs(eb);
  out.tolerance = 2 * std::fabs(ea - eb) + 2 * 2 * crossing_error(c.normal(), b.impact_normal_speed, h / 2) +
                  1e-9 * b.initial_energy;
  out.released = b.released;
  return out;
}

}  // namespace

TEST_CASE("power breakdown: its integral over a collision is the energy lost",
          "[contact][collision][power]") {
  const double h = jkr_law<double>().recommended_time_step(particle_mass) / 4;
  worst_case plain;
  int cases = 0;
  auto run = [&](const std::string& name, const auto& c) {
    using C = std::decay_t<decltype(c)>;
    // the compositions with a tangential part, and the normal law alone (control)
    if (std::is_same<typename C::tangential_type, none>::value &&
        !std::is_same<typename C::rolling_type, none>::value)
      return;
    if (std::is_same<typename C::tangential_type, none>::value &&
        !std::is_same<typename C::twisting_type, none>::value)
      return;
    for (double angle : {30.0, 60.0})
      for (bool wall : {angle > 45}) {
        const integral_check r = power_integral(c, angle, 2.0, wall, 0.0, h);
        if (!r.separated) continue;
        ++cases;
        char where[200];
        std::snprintf(where, sizeof where, "%s, angle %g, %s: |Σ P dt − ΔE| %.4g, springs' energy released at separation %.4g",
                      name.c_str(), angle, wall ? "wall" : "two spheres", r.error, r.released);
        plain.update(r.error, r.tolerance, [&] { return std::string(where); });
      }
  };
  for_each_composition<3>(jkr_law<double>(), "jkr_hooke", run);
  for_each_composition<3>(dmt_law<double>(), "dmt_hertz", run);
  for_each_composition<3>(hysteretic_law<double>(), "dmt_hooke_hysteretic", run);
  plain.report("Σ P dt = ΔE");
  CHECK(cases >= 30);
  // The identity as the breakdown promises it: the step in which the contact breaks reports the
  // energy left in the springs (dropped with the history) as dissipated (contact.hpp), so
  // Σ power dt equals the energy lost to the discretisation error.
  INFO("Σ power dt vs energy lost: " << plain.where);
  CHECK(plain.ok());
}

TEST_CASE("oblique collision in 2D: the same bound", "[contact][collision][energy]") {
  const double dt = jkr_law<double>().recommended_time_step(particle_mass);
  using L = cz::jkr_hooke<double>;
  const L law = jkr_law<double>();
  using C = contact<L, cz::cundall_strack<double, 2>, cz::rolling_sds<double, 2>>;
  const C c(law, cz::cundall_strack<double, 2>::matching(law), parts<L, 2>::rolling());
  worst_case w;
  for (int angle = 0; angle <= 89; angle += 4) {
    for (double spin : {0.0, 40.0}) {
      const collision_record r = oblique_collision<2>(c, angle, 2.0, dt, false, spin, 2500);
      const double end = r.separated ? r.final_energy : r.final_mechanical;
      w.update(std::max(end - r.initial_energy, 0.0), energy_tolerance(c, r, dt, 2.0),
               [&] { return "angle " + std::to_string(angle) + " spin " + std::to_string(spin); });
    }
  }
  INFO(w.where);
  CHECK(w.ok());
}
