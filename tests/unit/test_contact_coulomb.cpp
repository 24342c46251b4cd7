// Unit tests of whole contacts (contact.hpp, tangential.hpp, rolling.hpp, twisting.hpp),
// part 3, over random step sequences (tests/support/contact_helpers.hpp `sequence`: the normal
// drifts and now and then turns at once, the overlap drifts, jumps and is lost (δ < 0, the contact
// breaks and forms again), velocities are held (springs load up to sliding), reversed (sign flips)
// or drawn anew):
//   - the Coulomb bound at every call: |F_t| ≤ μ F_n,crit, |F_r| ≤ μ_r F_n,crit,
//     |M| ≤ μ_tw F_n,crit (sds) or (2/3) μ_t a F_n,crit (marshall, a = sqrt(R_eff δ)), with
//     F_n,crit recomputed here from the normal law's elastic force and the rule of each option;
//   - each part's force and history against an independent implementation of the equations of
//     docs/contact.md (rotation into the tangent plane, spring, dashpot, slider, slip rule);
//   - history invariants: after each step the springs ξ, ψ lie in the tangent plane and
//     |ξ| ≤ (μ F_crit + m_eff γ_t |v_t|)/k_t, |ψ| ≤ (μ_r F_crit + γ_r |v_roll|)/k_r,
//     |φ| ≤ (μ_tw F_crit + γ_tw |ω_tw|)/k_tw; a lost contact leaves {} (test_contact.cpp);
//   - every term of the power breakdown ≥ −tiny (rounding) at every call;
//   - float against double on the same inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <type_traits>

#include "contact_helpers.hpp"

namespace cz = cohesive;
using namespace contact_test;

namespace {

template <class S>
constexpr double eps = static_cast<double>(std::numeric_limits<S>::epsilon());

const char* rule_name(coulomb_limit r) {
  switch (r) {
    case coulomb_limit::thornton: return "thornton";
    case coulomb_limit::repulsive: return "repulsive";
    case coulomb_limit::net: return "net";
  }
  return "?";
}

/// The parts' parameters as doubles (μ, k, γ), zero for an absent part.
template <class C>
struct part_numbers {
  double mu_t = 0, k_t = 0, g_t = 0;   // tangential (γ_t a rate)
  double mu_r = 0, k_r = 0, g_r = 0;   // rolling (γ_r a coefficient)
  double mu_w = 0, k_w = 0, g_w = 0;   // twisting sds; marshall: from the tangential parameters
  bool marshall = false;
  coulomb_limit rule_t = coulomb_limit::thornton, rule_r = coulomb_limit::thornton,
                rule_w = coulomb_limit::thornton;
  explicit part_numbers(const C& c) {
    using T = typename C::tangential_type;
    using R = typename C::rolling_type;
    using W = typename C::twisting_type;
    if constexpr (!std::is_same<T, none>::value) {
      const auto& p = c.tangential().parameters();
      mu_t = to_double(p.friction);
      g_t = to_double(p.damping);
      rule_t = p.limit;
      if constexpr (has_tangential_state<C>) k_t = to_double(p.stiffness);
    }
    if constexpr (!std::is_same<R, none>::value) {
      const auto& p = c.rolling().parameters();
      mu_r = to_double(p.friction), k_r = to_double(p.stiffness), g_r = to_double(p.damping);
      rule_r = p.limit;
    }
    if constexpr (!std::is_same<W, none>::value) {
      const auto& p = c.twisting().parameters();
      mu_w = to_double(p.friction), k_w = to_double(p.stiffness), g_w = to_double(p.damping);
      rule_w = p.limit;
      marshall = std::is_same<W, cz::twisting_marshall<typename C::scalar_type>>::value;
    }
  }
};

/// Runs `sequences` random sequences of `steps` steps on contact c and checks, at every call,
/// the Coulomb bounds, the history invariants and the signs of the power terms.
template <int Dim, class C>
void check_bounds(const std::string& name, const C& c, random_source& rng, int sequences = 8,
                  int steps = 80, bool check_power = true) {
  using S = typename C::scalar_type;
  using H = history_of<C>;
  const part_numbers<C> pn(c);
  const double dt = time_step;
  const double e = eps<S>;
  const double adhesion = to_double(c.normal().adhesion());
  worst_case coulomb, model, plane, length, power_n, power_t, power_r, power_w;
  for (int s = 0; s < sequences; ++s) {
    sequence<Dim> seq(rng);
    H h{};
    for (int k = 0; k < steps; ++k) {
      const auto p = seq.next().template cast<S>();
      const auto g = geometry_of(p);
      const H before = h;
      power_breakdown<S> pw;
      const auto r = c.evaluate(g, S(dt), h, pw);
      if (!(g.overlap > S(0))) continue;  // zeros and a reset: test_contact.cpp
      const double n_el = to_double(c.normal().elastic_force(g.overlap, before.normal()));
      const auto at = [&] { return name + ", sequence " + std::to_string(s) + " step " + std::to_string(k); };
      const vector_t<double, Dim> n = to_double(g.normal);
      const vector_t<double, Dim> F = to_double(r.force);
      const double N = to_double(r.normal_force);
      const double R_eff = to_double(g.effective_radius);
      const double m_eff = to_double(g.effective_mass);
      const double arm_i = to_double(g.arm_i);
      const vector_t<double, Dim> vt = to_double(g.tangential_velocity);

      // ---- tangential: F_t = F − N n (rounding ε |N| per component) ----------------------
      const vector_t<double, Dim> ft = F - N * n;
      const double crit_t = critical_normal_force(pn.rule_t, n_el, adhesion);
      if constexpr (!std::is_same<typename C::tangential_type, none>::value) {
        // F_n,crit of the law rounds ~4 times on |N_el| + 2 N_c
        const double tol = 8 * e * (pn.mu_t * (std::fabs(n_el) + 2 * adhesion) + std::fabs(N) + ft.norm());
        coulomb.update(std::max(ft.norm() - pn.mu_t * crit_t, 0.0), tol,
                       [&] { return "|F_t| ≤ μ F_crit (" + std::string(rule_name(pn.rule_t)) + "), " + at(); });
      } else {
        coulomb.update(ft.norm(), 8 * e * std::fabs(N), [&] { return "no tangential force, " + at(); });
      }
      // ---- twisting (3D): M = τ_i·n; rolling: what remains of τ_i + a_i n × F_t ----------
      double m_tw = 0;
      double roll_torque = 0;
      double omega_tw = 0;
      vector_t<double, Dim> fr, vroll;  // the rolling force (from the torque) and velocity
      if constexpr (Dim == 3) {
        const vector_t<double, 3> ti = to_double(r.torque_i);
        const vector_t<double, 3> w = to_double(g.relative_rotation);
        m_tw = ti.dot(n);
        omega_tw = w.dot(n);
        vroll = R_eff * cz::detail::cross(w, n);
        const vector_t<double, 3> nxfr = (ti + arm_i * cz::detail::cross(n, ft) - m_tw * n) / R_eff;
        roll_torque = R_eff * nxfr.norm();
        fr = cz::detail::cross(nxfr, n);  // F_r ⟂ n: (n × F_r) × n = F_r
      } else {
        const double ti = to_double(r.torque_i);
        const double w = to_double(g.relative_rotation);
        const vector_t<double, 2> t_hat(-n.y(), n.x());  // n × t_hat = 1
        vroll = R_eff * w * t_hat;
        const double tr = ti + arm_i * cz::detail::cross(n, ft);
        roll_torque = std::fabs(tr);
        fr = tr / R_eff * t_hat;
      }
      const double v_roll = vroll.norm();
      // rounding of τ_i and of F_t = F − N n (ε |N| per component), times the arm
      const double torque_round = 16 * e * (angular_norm(to_double(r.torque_i)) + arm_i * (ft.norm() + std::fabs(N)));
      // rolling
      const double crit_r = critical_normal_force(pn.rule_r, n_el, adhesion);
      coulomb.update(std::max(roll_torque - R_eff * pn.mu_r * crit_r, 0.0),
                     torque_round + 8 * e * R_eff * pn.mu_r * (std::fabs(n_el) + 2 * adhesion),
                     [&] { return "|F_r| R_eff ≤ μ_r F_crit R_eff (" + std::string(rule_name(pn.rule_r)) + "), " + at(); });
      // twisting
      const double crit_w = critical_normal_force(pn.rule_w, n_el, adhesion);
      const double a = std::sqrt(R_eff * to_double(g.overlap));
      const double mu_w = pn.marshall ? 2.0 / 3.0 * pn.mu_w * a : pn.mu_w;
      const double k_w = pn.marshall ? 0.5 * pn.k_w * a * a : pn.k_w;
      const double g_w = pn.marshall ? 0.5 * m_eff * pn.g_w * a * a : pn.g_w;
      coulomb.update(std::max(std::fabs(m_tw) - mu_w * crit_w, 0.0),
                     torque_round + 8 * e * mu_w * (std::fabs(n_el) + 2 * adhesion),
                     [&] { return "|M| ≤ μ_tw F_crit (" + std::string(rule_name(pn.rule_w)) + "), " + at(); });

      // ---- the parts against an independent implementation of docs/contact.md -------------
      // rotate into the plane keeping the length, add the step, spring + dashpot, Coulomb cap,
      // and on slip the spring that matches. Rounding: a few ε of every term, plus the
      // ill-conditioning of the rotation, ε |s|²/|s − (s·n) n| (the normal turned by a lot).
      {
        using vec = vector_t<double, Dim>;
        auto rotated = [&](const vec& v, double& amplification) -> vec {
          const vec q = v - v.dot(n) * n;
          const double qn = q.norm();
          amplification = qn > 0 ? v.norm() / qn : 0.0;
          return qn > 0 ? vec(q * (v.norm() / qn)) : vec(vec::Zero());
        };
        auto slider = [](const vec& trial, const vec& f_damp, double stiffness, double limit, vec& after) {
          vec f = -stiffness * trial + f_damp;
          after = trial;
          if (f.norm() > limit) {
            f *= limit / f.norm();
            // the spring keeps at most what the slider transmits (tangential.hpp, step 4)
            if (stiffness * after.norm() > limit) after *= limit / (stiffness * after.norm());
          }
          return f;
        };
        using T = typename C::tangential_type;
        if constexpr (has_tangential_state<C>) {
          double amp = 0;
          const vec xb = to_double(spring_of<C, Dim>(before));
          const vec trial = rotated(xb, amp) + vt * dt;
          const vec fd = -(m_eff * pn.g_t) * vt;
          vec xi_expected;
          const vec f = slider(trial, fd, pn.k_t, pn.mu_t * crit_t, xi_expected);
          const double scale = pn.k_t * (trial.norm() + xb.norm() * (1 + amp)) + fd.norm() + pn.mu_t * crit_t;
          model.update((ft - f).norm(), 32 * e * (scale + std::fabs(N)), [&] { return "F_t as documented, " + at(); });
          model.update(pn.k_t * (to_double(spring_of<C, Dim>(h)) - xi_expected).norm(), 32 * e * scale,
                       [&] { return "ξ as documented (k_t ξ), " + at(); });
        } else if constexpr (!std::is_same<T, none>::value) {  // viscous-Coulomb
          vec f = -(m_eff * pn.g_t) * vt;
          if (f.norm() > pn.mu_t * crit_t) f *= pn.mu_t * crit_t / f.norm();
          model.update((ft - f).norm(), 32 * e * (f.norm() + pn.mu_t * crit_t + m_eff * pn.g_t * vt.norm() + std::fabs(N)),
                       [&] { return "F_t (viscous) as documented, " + at(); });
        }
        if constexpr (has_rolling_state<C>) {
          double amp = 0;
          const vec sb = to_double(rolling_of<C, Dim>(before));
          const vec trial = rotated(sb, amp) + vroll * dt;
          const vec fd = -pn.g_r * vroll;
          vec psi_expected;
          const vec f = slider(trial, fd, pn.k_r, pn.mu_r * crit_r, psi_expected);
          const double scale = pn.k_r * (trial.norm() + sb.norm() * (1 + amp)) + fd.norm() + pn.mu_r * crit_r;
          model.update((fr - f).norm(), 32 * e * scale + 2 * torque_round / R_eff, [&] { return "F_r as documented, " + at(); });
          model.update(pn.k_r * (to_double(rolling_of<C, Dim>(h)) - psi_expected).norm(), 32 * e * scale,
                       [&] { return "ψ as documented (k_r ψ), " + at(); });
        }
        if constexpr (has_twisting_state<C>) {
          const double phi_b = to_double(twist_of<C>(before));
          double phi = phi_b + omega_tw * dt;
          double m = -k_w * phi - g_w * omega_tw;
          const double limit = mu_w * crit_w;
          if (std::fabs(m) > limit) {
            m = m > 0 ? limit : -limit;
            // the twist spring keeps at most what the slider transmits (twisting.hpp)
            if (k_w * std::fabs(phi) > limit) phi *= limit / (k_w * std::fabs(phi));
          }
          // (marshall: k_tw, γ_tw and the limit are recomputed here from a = sqrt(R_eff δ), each a
          // few roundings away from the header's)
          const double scale = k_w * (std::fabs(phi_b) + std::fabs(omega_tw) * dt + std::fabs(phi)) +
                               g_w * std::fabs(omega_tw) + limit;
          model.update(std::fabs(m_tw - m), 64 * e * scale + torque_round, [&] { return "M as documented, " + at(); });
          model.update(k_w * std::fabs(to_double(twist_of<C>(h)) - phi), 64 * e * scale,
                       [&] { return "φ as documented (k_tw φ), " + at(); });
        }
      }

      // ---- history invariants -------------------------------------------------------------
      if constexpr (has_tangential_state<C>) {
        const vector_t<double, Dim> xi = to_double(spring_of<C, Dim>(h));
        // Rounding of ξ·n after the step: the projection p = ξ − (ξ·n) n leaves ε |ξ| along n,
        // which the rescaling to |ξ| multiplies by |ξ|/|p| (large when the normal turned a lot);
        // v_t ⟂ n up to ε |v_c| (v_c includes the normal velocity), added as v_t dt; on slip
        // ξ = −(F_t + m γ_t v_t)/k_t from a trial force of size k_t |ξ_trial| + m γ_t |v_t|.
        const vector_t<double, Dim> xb = to_double(spring_of<C, Dim>(before));
        const double pb = (xb - xb.dot(n) * n).norm();
        const double amplify = pb > 0 ? xb.norm() / pb : 0.0;
        const double step = (vt.norm() + std::fabs(to_double(g.overlap_rate))) * dt;
        plane.update(std::fabs(xi.dot(n)),
                     16 * e * (xb.norm() * (1 + amplify) + xi.norm() + step + m_eff * pn.g_t * vt.norm() / pn.k_t),
                     [&] { return "ξ·n = 0, " + at(); });
        const double bound = (pn.mu_t * crit_t + m_eff * pn.g_t * vt.norm()) / pn.k_t;
        length.update(std::max(xi.norm() - bound, 0.0), 16 * e * (bound + (std::fabs(n_el) + 2 * adhesion) / pn.k_t),
                      [&] { return "|ξ| ≤ (μ F_crit + m γ_t |v_t|)/k_t, " + at(); });
      }
      if constexpr (has_rolling_state<C>) {
        const vector_t<double, Dim> psi = to_double(rolling_of<C, Dim>(h));
        const vector_t<double, Dim> sb = to_double(rolling_of<C, Dim>(before));
        const double pb = (sb - sb.dot(n) * n).norm();
        const double amplify = pb > 0 ? sb.norm() / pb : 0.0;
        const double step = R_eff * angular_norm(to_double(g.relative_rotation)) * dt;
        plane.update(std::fabs(psi.dot(n)),
                     16 * e * (sb.norm() * (1 + amplify) + psi.norm() + step + pn.g_r * v_roll / pn.k_r),
                     [&] { return "ψ·n = 0, " + at(); });
        const double bound = (pn.mu_r * crit_r + pn.g_r * v_roll) / pn.k_r;
        length.update(std::max(psi.norm() - bound, 0.0), 16 * e * (bound + (std::fabs(n_el) + 2 * adhesion) / pn.k_r),
                      [&] { return "|ψ| ≤ (μ_r F_crit + γ_r |v_roll|)/k_r, " + at(); });
      }
      if constexpr (has_twisting_state<C>) {
        const double phi = to_double(twist_of<C>(h));
        const double bound = (mu_w * crit_w + g_w * std::fabs(omega_tw)) / k_w;
        length.update(std::max(std::fabs(phi) - bound, 0.0), 16 * e * (bound + mu_w * (std::fabs(n_el) + 2 * adhesion) / k_w),
                      [&] { return "|φ| ≤ (μ_tw F_crit + γ_tw |ω_tw|)/k_tw, " + at(); });
      }

      // ---- power terms ≥ −(rounding) ------------------------------------------------------
      if (check_power) {
        // Each term is a product force × velocity minus, for the springs, Δ(½ k s²)/dt; its
        // rounding is a few ε times |F||v| + k (|s_before|² + |s_after|²)/dt.
        const double xi_b = to_double(spring_of<C, Dim>(before).norm()), xi_a = to_double(spring_of<C, Dim>(h).norm());
        const double psi_b = to_double(rolling_of<C, Dim>(before).norm()), psi_a = to_double(rolling_of<C, Dim>(h).norm());
        const double phi_b = std::fabs(to_double(twist_of<C>(before))), phi_a = std::fabs(to_double(twist_of<C>(h)));
        const double n_scale = std::fabs(N) * std::fabs(to_double(g.overlap_rate)) + adhesion * std::fabs(to_double(g.overlap_rate));
        const double t_scale = ft.norm() * vt.norm() + pn.k_t * (xi_b * xi_b + xi_a * xi_a) / dt;
        const double r_scale = roll_torque / std::max(R_eff, 1e-300) * v_roll + pn.k_r * (psi_b * psi_b + psi_a * psi_a) / dt;
        const double w_scale = std::fabs(m_tw * omega_tw) + k_w * (phi_b * phi_b + phi_a * phi_a) / dt;
        auto neg = [](S x) { return std::max(-to_double(x), 0.0); };
        power_n.update(neg(pw.normal_damping), 8 * e * n_scale, [&] { return "normal damping power ≥ 0, " + at(); });
        power_n.update(neg(pw.hysteresis), 8 * e * n_scale, [&] { return "hysteresis power ≥ 0, " + at(); });
        power_t.update(neg(pw.tangential), 16 * e * t_scale, [&] {
          char b[200];
          std::snprintf(b, sizeof b, " (|F_t| %.4g, μF_crit %.4g, m γ_t |v_t| %.4g, |ξ| %.3g → %.3g)", ft.norm(),
                        pn.mu_t * crit_t, m_eff * pn.g_t * vt.norm(), xi_b, xi_a);
          return "tangential power ≥ 0, " + at() + b;
        });
        power_r.update(neg(pw.rolling), 16 * e * r_scale, [&] { return "rolling power ≥ 0, " + at(); });
        power_w.update(neg(pw.twisting), 16 * e * w_scale, [&] { return "twisting power ≥ 0, " + at(); });
      }
    }
  }
  for (const worst_case* w : {&coulomb, &model, &plane, &length}) {
    w->report(name);
    INFO(w->where);
    CHECK(w->ok());
  }
  if (check_power) {
    for (const worst_case* w : {&power_n, &power_t, &power_r, &power_w}) {
      w->report(name);
      INFO(w->where);
      CHECK(w->ok());
    }
  }
}

template <int Dim, class S>
void check_bounds_all(std::uint64_t seed, bool check_power, double damping_scale,
                      std::initializer_list<coulomb_limit> rules = {coulomb_limit::thornton,
                                                                    coulomb_limit::repulsive,
                                                                    coulomb_limit::net}) {
  random_source rng(seed);
  for (coulomb_limit rule : rules) {
    for_each_composition_all_laws<Dim, S>(
        [&](const std::string& name, const auto& c) {
          check_bounds<Dim>(name + " [" + rule_name(rule) + "]", c, rng, 6, 80, check_power);
        },
        rule, damping_scale);
  }
}

}  // namespace

TEST_CASE("Coulomb bounds and history invariants at every call, 3D", "[contact][coulomb]") {
  SECTION("double") { check_bounds_all<3, double>(61, false, 1.0); }
  SECTION("float") { check_bounds_all<3, float>(62, false, 1.0); }
  SECTION("double, damping x 20") { check_bounds_all<3, double>(63, false, 20.0); }
}

TEST_CASE("Coulomb bounds and history invariants at every call, 2D", "[contact][coulomb]") {
  SECTION("double") { check_bounds_all<2, double>(64, false, 1.0); }
  SECTION("float") { check_bounds_all<2, float>(65, false, 1.0); }
}

TEST_CASE("power breakdown: every term is non-negative at every call", "[contact][power]") {
  // A slip rule that resets the spring to −(F + dashpot)/k (LAMMPS's) stores energy no work paid
  // for once the dashpot alone exceeds the limit, and shows here as a negative term; the
  // paper-typical dampings reach that regime in the tangential and rolling parts, the heavier
  // ones (x 20) in the twisting parts too (γ_tw |ω_tw| > μ_tw F_crit).
  // (The Coulomb rule does not matter here: Thornton's only.)
  const auto thornton = {coulomb_limit::thornton};
  SECTION("3D, damped springs") { check_bounds_all<3, double>(66, true, 1.0, thornton); }
  SECTION("2D, damped springs") { check_bounds_all<2, double>(67, true, 1.0, thornton); }
  SECTION("3D, heavily damped springs (x 20)") { check_bounds_all<3, double>(70, true, 20.0, thornton); }
  // Without tangential, rolling and twisting damping (the normal laws keep theirs) every term is
  // non-negative: the slip rule alone is energy-consistent.
  SECTION("3D, undamped springs") { check_bounds_all<3, double>(68, true, 0.0, thornton); }
  SECTION("2D, undamped springs") { check_bounds_all<2, double>(69, true, 0.0, thornton); }
}

// ============================================================================================
// float against double
// ============================================================================================

namespace {

template <class Law>
double max_normal_stiffness(const Law& law) {
  if constexpr (std::is_same<Law, cz::dmt_hertz<typename Law::scalar_type>>::value) {
    (void)law;
    return 0.0;  // dN/dδ = (3/2)(N_el + N_c)/δ, covered below
  } else {
    return to_double(law.max_stiffness());
  }
}

/// The same sequence through a float and a double contact with identical parameters (exact in
/// float, tests/support/contact_helpers.hpp) and identical inputs (drawn in double, rounded to
/// float, the double run gets the rounded values). The float run's error, to first order:
///   the overlap δ = R_i + R_j − r carries ~4 ε_f L (L = R_i + R_j + |x_i| + |x_j|), moving the
///   normal force by K·4 ε_f L with K = k_max + 2(|N_el| + |N_damp| + N_c)/δ (a bound on |dN/dδ|
///   for the three laws); the normal turns by ~4 ε_f L / r, every other force moves by its own size
///   times that; the springs add ~ε_f of themselves per step (≤ 80 steps between resets, but
///   they saturate at the Coulomb limit, which forgets errors).
///   tol_F = 8 ε_f [F_scale (1 + L/r) + K L],   F_scale = |N_el| + |N_damp| + 3 N_c + |F| + k|s|
///   torques: tol_F times the lever arms. The largest err/tol seen is 0.06
///   (COHESIVE_TEST_VERBOSE=1 prints the margins); a double-only or a float-only error of
///   the size of the forces would be ~1e5 times the tolerance.
template <int Dim, class Cf, class Cd>
void compare_precisions(const std::string& name, const Cf& cf, const Cd& cd, random_source& rng) {
  using Hf = history_of<Cf>;
  using Hd = history_of<Cd>;
  const double ef = eps<float>;
  worst_case w;
  for (int s = 0; s < 6; ++s) {
    sequence<Dim> seq(rng);
    Hf hf{};
    Hd hd{};
    for (int k = 0; k < 80; ++k) {
      const pair_state<float, Dim> pf = seq.next().template cast<float>();
      const pair_state<double, Dim> pd = pf.template cast<double>();
      const auto gd = geometry_of(pd);
      const Hd before = hd;
      const auto rf = cf.evaluate(geometry_of(pf), float(time_step), hf);
      const auto rd = cd.evaluate(gd, double(float(time_step)), hd);
      typename Cd::normal_type::history_type hn = before.normal();
      const auto np = cd.normal().force_parts(gd.overlap, gd.overlap_rate, gd.effective_mass, hn);
      const double adhesion = cd.normal().adhesion();
      const double L = pd.i.radius + pd.j.radius + pd.i.x.norm() + pd.j.x.norm();
      const double r = std::max(pd.i.radius + pd.j.radius - gd.overlap, 0.1);
      const double K = max_normal_stiffness(cd.normal()) +
                       2 * (std::fabs(np.elastic) + std::fabs(np.damping) + adhesion) / std::max(gd.overlap, 1e-12);
      double k_s = 0;
      if constexpr (has_tangential_state<Cd>) k_s += cd.tangential().parameters().stiffness * spring_of<Cd, Dim>(hd).norm();
      if constexpr (has_rolling_state<Cd>) k_s += cd.rolling().parameters().stiffness * rolling_of<Cd, Dim>(hd).norm();
      const double f_scale = std::fabs(np.elastic) + std::fabs(np.damping) + 3 * adhesion + rd.force.norm() + k_s;
      const double tol_f = 8 * ef * (f_scale * (1 + L / r) + K * L);
      const double tol_t = tol_f * (pd.i.radius + pd.j.radius) +
                           8 * ef * (angular_norm(rd.torque_i) + angular_norm(rd.torque_j)) * (1 + L / r);
      const auto at = [&] { return name + ", sequence " + std::to_string(s) + " step " + std::to_string(k); };
      w.update((to_double(rf.force) - rd.force).norm(), tol_f, [&] { return "force, " + at(); });
      w.update(std::fabs(to_double(rf.normal_force) - rd.normal_force), tol_f, [&] { return "normal force, " + at(); });
      w.update(angular_norm(to_double(rf.torque_i) - rd.torque_i), tol_t, [&] { return "torque_i, " + at(); });
      w.update(angular_norm(to_double(rf.torque_j) - rd.torque_j), tol_t, [&] { return "torque_j, " + at(); });
      if constexpr (has_tangential_state<Cd>) {
        const double kt = cd.tangential().parameters().stiffness;
        w.update(kt * (to_double(spring_of<Cf, Dim>(hf)) - spring_of<Cd, Dim>(hd)).norm(), tol_f,
                 [&] { return "spring (as k_t ξ), " + at(); });
      }
    }
  }
  w.report("float vs double " + name);
  INFO(w.where);
  CHECK(w.ok());
}

template <int Dim>
void compare_precisions_all(std::uint64_t seed) {
  random_source rng(seed);
  auto f = [&](const std::string& name, const auto& cf, const auto& cd) {
    compare_precisions<Dim>(name, cf, cd, rng);
  };
  for_each_composition_pair<Dim>(jkr_law<float>(), jkr_law<double>(), "jkr_hooke", f);
  for_each_composition_pair<Dim>(dmt_law<float>(), dmt_law<double>(), "dmt_hertz", f);
  for_each_composition_pair<Dim>(hysteretic_law<float>(), hysteretic_law<double>(),
                                 "dmt_hooke_hysteretic", f);
}

}  // namespace

TEST_CASE("float against double on the same inputs", "[contact][precision]") {
  compare_precisions_all<3>(71);
  compare_precisions_all<2>(72);
}
