// examples/restitution_table.cpp: restitution against impact speed for the three laws of Mandal,
// Nicolas & Pouliquen (PNAS 2020) at a common quality factor Q, and for the full JKR law
// (jkr.hpp); then the accuracy of two damping rules for a Hertz contact without adhesion. Prints
// Markdown tables (docs/collision.md, "The laws side by side").
//
//   restitution_table [Q]          (default Q = 10)
//
// Units: d = 1 (particle diameter), m = 1 (mass of ONE particle), g = 1: forces in mg, lengths
// in d, velocities in sqrt(gd). Two identical particles collide, m_eff = m/2.
//   jkr_hooke             k_n = 2e5, N_c = 100, γ_n = sqrt(k_n/m)/Q
//   dmt_hertz             k_n = 1e6, N_c = 100, Q as SI 1 (from_quality_factor)
//   dmt_hooke_hysteretic  k_n = 2e5, k'_n = 2 k_n, N_c = 100, γ_n = sqrt(k_n/m)/Q
//   jkr                   E* = 1.5e6 (so that (4/3)E* sqrt(R*) = 1e6 as dmt_hertz), R* = 0.25,
//                         γ = 100/(3πR*) (pull-off 3πγR* = 100), η_n0 from Q linearised about
//                         the rest overlap: Q = sqrt(k_eq/m_eff)/(η_n0 a_eq) with k_eq the
//                         stiffness and a_eq the contact radius there (the dmt_hertz rule
//                         Q = ω/(damping rate at δ_eq) carried over)
// and, in a second table, the peer codes' laws with the same pull-off scale (about 100 mg):
//   luding                k_1 = 2e5, k̂_2 = 5k_1, k_c = k_1/2, R* = 0.25, φ_f = 2.2e-3 (so
//                         that the largest pull-off, after loading to δ*, is 100),
//                         γ_n = sqrt(k_1/m)/Q
//   hooke + reversible    jkr_hooke k_n = 2e5, N_c = 0, γ_n = sqrt(k_n/m)/Q, with MercuryDPM's
//                         reversible adhesion f_0 = 100, k_a = 2e5 (range 5e-4)
//   hooke + irreversible  the same tail acting only after touch
//   hooke + bridge        a Willett liquid bridge between the two spheres (R = 2R* = 0.5),
//                         V = 1e-3, θ = 0.2 rad, γ_l = 100/(π cos θ) (2πRγ_l cos θ = 100)
//   hertz + sjkr          dmt_hertz k_n = 1e6, N_c = 0, γ_n of the DMT column, LIGGGHTS sjkr lens
//                         cohesion k_coh = 8.862e4 (largest tension 4c³/(27k_n²) = 100,
//                         c = 2πR* k_coh)
#include <cohesive/adhesion_parts.hpp>
#include <cohesive/adhesive.hpp>
#include <cohesive/collision.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/liquid_bridge.hpp>
#include <cohesive/luding.hpp>
#include <cohesive/restitution.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace {

using namespace cohesive;

constexpr double m = 1.0;  // one particle
const double pi = 3.141592653589793238462643383279502884;

jkr<double> make_jkr(double eta) {
  return jkr<double>(jkr<double>::params{1.5e6, 0.25, 100 / (3 * pi * 0.25), eta,
                                         jkr_detachment::force_minimum});
}

std::string cell(const collision_outcome& o) {
  char buf[32];
  if (o.stuck) return "stuck";
  std::snprintf(buf, sizeof buf, "%.4f", o.restitution);
  return buf;
}

std::string velocity(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// A Hertz contact with the LIGGGHTS/EDEM dashpot: N = k_n δ^{3/2} + γ(δ) δ̇ with
/// γ(δ) = −2 sqrt(5/6) β sqrt(S_n m_eff), β = ln e/sqrt(ln²e + π²), S_n = 2E* sqrt(R*δ)
/// = (3/2) k_n sqrt(δ) (k_n = (4/3)E* sqrt(R*)). Not a law of the library: written here to
/// measure the rule with `collide`.
struct liggghts_hertz {
  using scalar_type = double;
  using history_type = stateless_history;
  double k, beta;  // β < 0
  double force(double d, double rate, double meff, history_type&) const noexcept {
    if (!(d > 0)) return 0;
    const double sn = 1.5 * k * std::sqrt(d);
    return k * d * std::sqrt(d) - 2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * meff) * rate;
  }
  double elastic_force(double d, const history_type&) const noexcept {
    return d > 0 ? k * d * std::sqrt(d) : 0;
  }
  double adhesion() const noexcept { return 0; }
};

}  // namespace

int main(int argc, char** argv) try {
  const double q = argc > 1 ? std::atof(argv[1]) : 10.0;
  const auto hooke = jkr_hooke<double>::from_quality_factor(2e5, 100, q, m);
  const auto hertz = dmt_hertz<double>::from_quality_factor(1e6, 100, q, m);
  const auto hyst = dmt_hooke_hysteretic<double>::from_quality_factor(2e5, 4e5, 100, q, m);
  const jkr<double> undamped = make_jkr(0);
  const double d_eq = undamped.equilibrium_overlap();
  const double eta = std::sqrt(undamped.stiffness_at(d_eq) / (m / 2)) / (q * undamped.contact_radius(d_eq));
  const jkr<double> full = make_jkr(eta);

  std::printf("Restitution e against impact speed v (sqrt(gd)), Q = %g; 'stuck' = captured.\n\n", q);
  std::printf("Damping: jkr_hooke γ_n = %.6g, dmt_hertz γ_n = %.6g, hysteretic γ_n = %.6g, jkr η_n0 = %.6g\n\n",
              hooke.damping(), hertz.damping(), hyst.damping(), eta);
  const double vc[4] = {critical_velocity(hooke, m).value, critical_velocity(hertz, m).value,
                        critical_velocity(hyst, m).value, critical_velocity(full, m).value};
  std::printf("| v | jkr_hooke | dmt_hertz | dmt_hooke_hysteretic | jkr |\n|---|---|---|---|---|\n");
  std::printf("| v_c | %.4g | %.4g | %.4g | %.4g |\n", vc[0], vc[1], vc[2], vc[3]);
  for (double v : {0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    std::printf("| %s | %s | %s | %s | %s |\n", velocity(v).c_str(), cell(collide(hooke, m, v)).c_str(),
                cell(collide(hertz, m, v)).c_str(), cell(collide(hyst, m, v)).c_str(),
                cell(collide(full, m, v)).c_str());
  }

  // The peer codes' laws.
  luding<double>::params lp{2e5, 1e6, 1e5, 100 * 1.1e6 / (1e5 * 1e6 * 0.5), 0.25,
                            std::sqrt(2e5 / m) / q, luding_update::exact};
  const luding<double> lud(lp);
  const jkr_hooke<double> spring(2e5, 0, std::sqrt(2e5 / m) / q);
  const auto reversible = add_adhesion(spring, reversible_adhesion<double>(100, 2e5));
  const auto irreversible = add_adhesion(spring, irreversible_adhesion<double>(100, 2e5));
  const double theta = 0.2;
  const auto bridge = add_adhesion(
      spring, liquid_bridge<double>::from_radii(0.5, 0.5, 1e-3, 100 / (pi * std::cos(theta)), theta));
  const dmt_hertz<double> hertz0(1e6, 0, hertz.damping());  // the damping of the DMT column
  const double c = std::cbrt(100 * 27 * 1e12 / 4);
  const auto sjkr = add_adhesion(
      hertz0, sjkr_cohesion<double>(sjkr_cohesion<double>::params{c / (2 * pi * 0.25), 0.5, 0.5,
                                                                  sjkr_area::lens}));
  std::printf("\nThe peer codes' laws, pull-off about 100 mg, Q = %g:\n\n", q);
  std::printf("| v | luding | hooke + reversible | hooke + irreversible | hooke + liquid bridge | hertz + sjkr |\n"
              "|---|---|---|---|---|---|\n");
  const auto thresholds = [](const critical_velocity_result& r) {
    std::string t;
    for (const sticking_threshold& s : r.thresholds) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%s%.4g%s", t.empty() ? "" : ", ", s.velocity,
                    s.sticks_below ? "↑" : "↓");
      t += buf;
    }
    return t.empty() ? std::string(r.regime == sticking_regime::always_sticks ? "always" : "never") : t;
  };
  std::printf("| thresholds | %s | %s | %s | %s | %s |\n", thresholds(critical_velocity(lud, m)).c_str(),
              thresholds(critical_velocity(reversible, m)).c_str(),
              thresholds(critical_velocity(irreversible, m)).c_str(),
              thresholds(critical_velocity(bridge, m)).c_str(), thresholds(critical_velocity(sjkr, m)).c_str());
  for (double v : {0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    std::printf("| %s | %s | %s | %s | %s | %s |\n", velocity(v).c_str(), cell(collide(lud, m, v)).c_str(),
                cell(collide(reversible, m, v)).c_str(), cell(collide(irreversible, m, v)).c_str(),
                cell(collide(bridge, m, v)).c_str(), cell(collide(sjkr, m, v)).c_str());
  }

  // Hertz without adhesion (k_n = 1e6): the damping for a target e by damping_for_restitution
  // (exact to 1e-7 in e), against the first-order estimate of restitution.hpp for dmt_hertz's
  // sqrt(δ) dashpot, and the LIGGGHTS/EDEM rule for its own δ^{1/4} dashpot.
  std::printf("\nHertz without adhesion, k_n = 1e6, v = 1: the restitution each rule actually gives.\n\n");
  std::printf("| target e | dmt_hertz γ_n (solver) | first-order estimate γ_n | e it gives | LIGGGHTS rule: e it gives (v = 0.1, 1, 10) |\n|---|---|---|---|---|\n");
  for (double e : {0.95, 0.9, 0.8, 0.7, 0.5, 0.3, 0.1}) {
    const double v = 1;
    restitution_search_options o;
    o.initial_damping = hertz_damping_estimate(1e6, m / 2, v, e);
    const auto r = damping_for_restitution([](double x) { return dmt_hertz<double>(1e6, 0, x); }, m, v, e, o);
    const double est = hertz_damping_estimate(1e6, m / 2, v, e);
    const double e_est = collide(dmt_hertz<double>(1e6, 0, est), m, v).restitution;
    const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + pi * pi);
    const liggghts_hertz lg{1e6, beta};
    std::printf("| %.2f | %.6g (%s, %lu collisions) | %.6g | %.4f | %.6f, %.6f, %.6f |\n", e, r.damping,
                status_name(r.status), r.collisions, est, e_est, collide(lg, m, 0.1).restitution,
                collide(lg, m, 1.0).restitution, collide(lg, m, 10.0).restitution);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "restitution_table: %s\n", e.what());
  return 1;
}
