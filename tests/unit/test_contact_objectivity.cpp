// Unit tests of whole contacts (contact.hpp), part 2: objectivity. Rotating (a random proper
// rotation Q, fixed seeds) and translating (by c) the whole configuration, i.e. positions
// x → Q x + c, velocities v → Q v, angular velocities ω → Q ω (3D; the 2D scalar is unchanged),
// and the stored history vectors (the tangential spring ξ and the rolling displacement ψ) ξ → Q ξ,
// must rotate the force and the torques and change nothing else: the normal force, the twist
// angle, the hysteretic δ_0, every term of the power breakdown. Checked over many random
// configurations and sequences of steps (contacts lost and formed again, velocities reversed,
// the normal turning), for every composition of the three normal laws in 3D and 2D, from a
// random non-fresh initial history.
//
// Tolerance. The two frames differ by rounding only. Rotating and shifting the inputs perturbs the
// positions by ε L (L = |x_i| + |x_j| + R_i + R_j + |c|), hence δ by ~ε L and n by ε L / r; the
// normal force then moves by K ε L with K a bound on |dN/dδ| (k_max + 2(|N_el| + |N_damp| + N_c)/δ
// covers the three laws), and every other force by its own size times ε L / r; the springs carry
// these errors over the steps since the last reset (≤ 60 here). Hence per step
//   tol_F = c ε [F_scale (1 + L/r) + K L],  c = 32 (the largest err/tol seen is 0.02; COHESIVE_TEST_VERBOSE=1 prints each margin),
// with F_scale = |N_el| + |N_damp| + N_c + |F_t| + μ-bounds (μ F_crit) + k|ξ| + damping forces;
// torques get tol_F times the lever arms; powers tol_F times the velocities and |ξ|/dt (the
// spring-energy rate).
#include <catch2/catch.hpp>

#include <Eigen/LU>  // determinant of the random rotations
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "contact_helpers.hpp"

namespace cz = cohesive;
using namespace contact_test;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

template <class Law>
double max_normal_stiffness(const Law& law) {
  if constexpr (std::is_same<Law, cz::dmt_hertz<double>>::value) {
    (void)law;
    return 0.0;  // covered by 2(|N_el| + N_c)/δ: dN/dδ = (3/2)(N_el + N_c)/δ
  } else {
    return law.max_stiffness();
  }
}

template <class C>
double part_stiffness_sum(const C& c) {
  double k = 0;
  if constexpr (has_tangential_state<C>) k += c.tangential().parameters().stiffness;
  if constexpr (has_rolling_state<C>) k += c.rolling().parameters().stiffness;
  return k;
}

/// The twisting spring's stiffness at this geometry (sds: k_tw; marshall: ½ k_t R_eff δ).
template <class C, class G>
double twist_stiffness(const C& c, const G& g) {
  using T = typename C::twisting_type;
  if constexpr (std::is_same<T, cz::twisting_sds<double>>::value) {
    return c.twisting().parameters().stiffness;
  } else if constexpr (std::is_same<T, cz::twisting_marshall<double>>::value) {
    return c.twisting().parameters().stiffness * g.effective_radius * std::max(g.overlap, 0.0) / 2;
  } else {
    (void)c, (void)g;
    return 1.0;
  }
}

template <int Dim, class C>
void check_objectivity(const std::string& name, const C& c, random_source& rng) {
  using vec = vector_t<double, Dim>;
  using H = history_of<C>;
  const double dt = time_step;
  worst_case w;
  for (int s = 0; s < 12; ++s) {
    sequence<Dim> seq(rng);
    const Eigen::Matrix<double, Dim, Dim> q = random_rotation<Dim>(rng);
    const vec shift = 5.0 * rng.gaussian_vector<Dim>();
    // a random, non-fresh history in frame A and the same one rotated in frame B
    H ha{}, hb{};
    {
      const vec xi = 2e-3 * rng.gaussian_vector<Dim>();
      const vec psi = 2e-3 * rng.gaussian_vector<Dim>();
      const double phi = 1e-2 * rng.normal();
      set_spring<C, Dim>(ha, xi);
      set_spring<C, Dim>(hb, vec(q * xi));
      set_rolling<C, Dim>(ha, psi);
      set_rolling<C, Dim>(hb, vec(q * psi));
      set_twist<C>(ha, phi);
      set_twist<C>(hb, phi);
      if constexpr (has_normal_state<C>) {
        const double d0 = rng.uniform(0, 5e-3);
        normal_state<C>(ha).unloading_offset = d0;
        normal_state<C>(hb).unloading_offset = d0;
      }
    }
    for (int k = 0; k < 60; ++k) {
      const pair_state<double, Dim> pa = seq.next();
      const pair_state<double, Dim> pb = transformed(pa, q, shift);
      const auto ga = geometry_of(pa);
      const auto gb = geometry_of(pb);
      // the scales of this step (from frame A, before the update)
      const H h_before = ha;
      typename C::normal_type::history_type hn = h_before.normal();
      const auto np = c.normal().force_parts(ga.overlap, ga.overlap_rate, ga.effective_mass, hn);
      const double adhesion = c.normal().adhesion();
      const double spring_before = spring_of<C, Dim>(h_before).norm();
      const double roll_before = rolling_of<C, Dim>(h_before).norm();

      power_breakdown<double> pwa, pwb;
      const auto ra = c.evaluate(ga, dt, ha, pwa);
      const auto rb = c.evaluate(gb, dt, hb, pwb);

      const double L = pa.i.x.norm() + pa.j.x.norm() + pa.i.radius + pa.j.radius + shift.norm();
      const double r = std::max(pa.i.radius + pa.j.radius - ga.overlap, 0.1);
      const double delta = std::max(ga.overlap, 1e-12);
      const double K = max_normal_stiffness(c.normal()) +
                       2 * (std::fabs(np.elastic) + std::fabs(np.damping) + adhesion) / delta;
      const double spring_after = spring_of<C, Dim>(ha).norm();
      const double roll_after = rolling_of<C, Dim>(ha).norm();
      const double k_parts = part_stiffness_sum(c);
      const double v = ga.tangential_velocity.norm() + std::fabs(ga.overlap_rate) +
                       angular_norm(ga.relative_rotation) * (pa.i.radius + pa.j.radius);
      const double f_scale = std::fabs(np.elastic) + std::fabs(np.damping) + 3 * adhesion +
                             ra.force.norm() + k_parts * (spring_before + spring_after + roll_before + roll_after) +
                             ga.effective_mass * 100 * v;
      const double tol_f = 32 * eps * (f_scale * (1 + L / r) + K * L);
      const double arms = pa.i.radius + pa.j.radius;
      const double tol_t = tol_f * arms + 32 * eps * (angular_norm(ra.torque_i) + angular_norm(ra.torque_j)) * (1 + L / r);
      const double tol_p = tol_f * (v + 2 * (spring_before + spring_after + roll_before + roll_after) / dt) +
                           tol_t * (angular_norm(ga.relative_rotation) +
                                    2 * (std::fabs(twist_of<C>(h_before)) + std::fabs(twist_of<C>(ha))) / dt);

      auto at = [&] { return name + ", sequence " + std::to_string(s) + " step " + std::to_string(k); };
      w.update((rb.force - q * ra.force).norm(), tol_f, [&] { return "force, " + at(); });
      w.update(std::fabs(rb.normal_force - ra.normal_force), tol_f, [&] { return "normal force, " + at(); });
      w.update(std::fabs(rb.force.norm() - ra.force.norm()), tol_f, [&] { return "|F|, " + at(); });
      w.update(angular_norm(rb.torque_i - rotate_angular<double>(q, ra.torque_i)), tol_t, [&] { return "torque_i, " + at(); });
      w.update(angular_norm(rb.torque_j - rotate_angular<double>(q, ra.torque_j)), tol_t, [&] { return "torque_j, " + at(); });
      if constexpr (has_tangential_state<C>) {
        const double kt = c.tangential().parameters().stiffness;
        w.update(kt * (spring_of<C, Dim>(hb) - q * spring_of<C, Dim>(ha)).norm(), tol_f,
                 [&] { return "spring ξ (as k_t ξ), " + at(); });
      }
      if constexpr (has_rolling_state<C>) {
        const double kr = c.rolling().parameters().stiffness;
        w.update(kr * (rolling_of<C, Dim>(hb) - q * rolling_of<C, Dim>(ha)).norm(), tol_f,
                 [&] { return "rolling ψ (as k_r ψ), " + at(); });
      }
      w.update(std::fabs(twist_of<C>(hb) - twist_of<C>(ha)),
               32 * eps * std::fabs(twist_of<C>(ha)) * (1 + L / r) + tol_t / std::max(twist_stiffness(c, ga), 1e-300),
               [&] { return "twist φ, " + at(); });
      if constexpr (has_normal_state<C>) {
        w.update(std::fabs(normal_state<C>(hb).unloading_offset - normal_state<C>(ha).unloading_offset),
                 32 * eps * L, [&] { return "δ_0, " + at(); });
      }
      w.update(std::fabs(pwb.normal_damping - pwa.normal_damping), tol_p, [&] { return "power normal, " + at(); });
      w.update(std::fabs(pwb.hysteresis - pwa.hysteresis), tol_p, [&] { return "power hysteresis, " + at(); });
      w.update(std::fabs(pwb.tangential - pwa.tangential), tol_p, [&] { return "power tangential, " + at(); });
      w.update(std::fabs(pwb.rolling - pwa.rolling), tol_p, [&] { return "power rolling, " + at(); });
      w.update(std::fabs(pwb.twisting - pwa.twisting), tol_p, [&] { return "power twisting, " + at(); });
    }
  }
  w.report("objectivity " + name);
  INFO(w.where << " (" << w.count << " comparisons, worst err/tol " << w.ratio << ")");
  CHECK(w.ok());
}

}  // namespace

TEST_CASE("objectivity, 3D: rotating and translating the configuration rotates the result",
          "[contact][objectivity]") {
  random_source rng(51);
  // the random rotations are proper and orthonormal
  for (int k = 0; k < 20; ++k) {
    const auto q = random_rotation<3>(rng);
    CHECK((q.transpose() * q - Eigen::Matrix3d::Identity()).norm() <= 1e-14);
    CHECK(std::fabs(q.determinant() - 1) <= 1e-14);
  }
  for_each_composition_all_laws<3, double>(
      [&](const std::string& name, const auto& c) { check_objectivity<3>(name, c, rng); });
}

TEST_CASE("objectivity, 2D: rotating and translating the configuration rotates the result",
          "[contact][objectivity]") {
  random_source rng(52);
  for_each_composition_all_laws<2, double>(
      [&](const std::string& name, const auto& c) { check_objectivity<2>(name, c, rng); });
}

TEST_CASE("objectivity also holds for each Coulomb rule and with heavy damping",
          "[contact][objectivity]") {
  random_source rng(53);
  for (coulomb_limit rule : {coulomb_limit::repulsive, coulomb_limit::net}) {
    for_each_composition<3>(jkr_law<double>(), "jkr_hooke", [&](const std::string& name, const auto& c) {
      check_objectivity<3>(name + (rule == coulomb_limit::net ? " [net]" : " [repulsive]"), c, rng);
    }, rule);
  }
  for_each_composition<3>(hysteretic_law<double>(), "dmt_hooke_hysteretic",
                          [&](const std::string& name, const auto& c) {
                            check_objectivity<3>(name + " [damping x 20]", c, rng);
                          },
                          coulomb_limit::thornton, 20.0);
}
