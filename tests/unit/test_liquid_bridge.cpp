// Unit tests of cohesive::liquid_bridge (liquid_bridge.hpp; docs/models.md, "Liquid
// bridges").
//
// Oracles written here: the published formulas of Willett et al. (Langmuir 2000, Eq. 12–13) and
// Rabinovich et al. (2005, Eq. 19, 20, A3, in their printed form, evaluated in long double),
// the rupture distance of Lian et al. (1993), the Reynolds squeeze-film force of two equal
// spheres, works by adaptive Gauss–Kronrod quadrature (tests/support/oracles.hpp), and the
// undamped sticking threshold from the energy balance ½ m_eff v_c² = ∫_0^{s_c} F ds.
#include <catch2/catch.hpp>
#include <cohesive/adhesive.hpp>
#include <cohesive/batch.hpp>
#include <cohesive/collision.hpp>
#include <cohesive/contact.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/liquid_bridge.hpp>
#include <cohesive/tangential.hpp>

#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "oracles.hpp"

using cohesive::capillary_model;
using cohesive::liquid_bridge;
using oracle::real;

namespace {

constexpr real pi_l = 3.141592653589793238462643383279502884L;

struct bridge_draw {
  real V, g, th, R;
};

template <class T>
bridge_draw draw_bridge(oracle::random_source& rng) {
  bridge_draw d;
  d.R = oracle::representable<T>(rng.log_uniform(1e-6L, 1e-2L));
  d.V = oracle::representable<T>(d.R * d.R * d.R * rng.log_uniform(1e-5L, 1e-1L));
  d.g = oracle::representable<T>(rng.log_uniform(1e-3L, 1.0L));
  d.th = oracle::representable<T>(rng.uniform(0.0L, 1.3L));
  return d;
}

/// Willett et al. (2000), Eq. 12–13, as printed.
real willett(const bridge_draw& b, real s) {
  const real sp = s / 2 * std::sqrt(b.R / b.V);
  return 2 * pi_l * b.R * b.g * std::cos(b.th) / (1 + 2.1L * sp + 10 * sp * sp);
}

/// Rabinovich et al. (2005), Eq. 19, 20 and A3, as printed (H > 0).
real rabinovich(const bridge_draw& b, real H) {
  const real dsp = H / 2 * (-1 + std::sqrt(1 + 2 * b.V / (pi_l * b.R * H * H)));
  const real alpha = std::sqrt(2 * dsp / b.R);
  return 2 * pi_l * b.R * b.g * std::cos(b.th) / (1 + H / (2 * dsp)) +
         2 * pi_l * b.R * b.g * std::sin(alpha) * std::sin(b.th + alpha);
}

template <class T>
liquid_bridge<T> make(const bridge_draw& b, capillary_model m) {
  return liquid_bridge<T>({static_cast<T>(b.V), static_cast<T>(b.g), static_cast<T>(b.th),
                           static_cast<T>(b.R), m});
}

template <class T>
typename liquid_bridge<T>::history_type formed() {
  return {T(1)};
}

}  // namespace

TEMPLATE_TEST_CASE("liquid bridge: Willett and Rabinovich against the printed formulas",
                   "[liquid_bridge]", float, double) {
  using T = TestType;
  oracle::random_source rng(0x11b7);
  for (int i = 0; i < 400; ++i) {
    const bridge_draw b = draw_bridge<T>(rng);
    const auto w = make<T>(b, capillary_model::willett);
    const auto r = make<T>(b, capillary_model::rabinovich);
    const real sc = (1 + b.th / 2) * std::cbrt(b.V);
    INFO("V = " << b.V << ", γ = " << b.g << ", θ = " << b.th << ", R = " << b.R);
    // rupture distance (Lian et al. 1993)
    CHECK(std::fabs(real(w.rupture_distance()) / sc - 1) < 4 * oracle::eps<T>());
    CHECK(real(w.interaction_range()) == real(w.rupture_distance()));
    const real s = oracle::representable<T>(sc * rng.log_uniform(1e-6L, 0.999L));
    // Willett: a handful of roundings
    CHECK(std::fabs(real(w.capillary_force(static_cast<T>(s))) / willett(b, s) - 1) <
          16 * oracle::eps<T>());
    // Rabinovich: the printed form cancels in 1 + 2V/(πRH²) − 1 at large H: evaluated in
    // long double it keeps ε_ld H²πR/V relative; the kernel's rewritten d_sp a few ε_T.
    const real printed_error = 8 * oracle::eps<real>() * (1 + pi_l * b.R * s * s / b.V);
    CHECK(std::fabs(real(r.capillary_force(static_cast<T>(s))) / rabinovich(b, s) - 1) <
          64 * oracle::eps<T>() + printed_error);
    // the immersion depth: Eq. 20 as printed
    const real dsp = s / 2 * (-1 + std::sqrt(1 + 2 * b.V / (pi_l * b.R * s * s)));
    CHECK(std::fabs(real(r.immersion_depth(static_cast<T>(s))) / dsp - 1) <
          16 * oracle::eps<T>() + printed_error);
    // the force as a normal law: −F where the bridge exists, nothing on approach
    auto h = formed<T>();
    CHECK(w.force(static_cast<T>(-s), T(0), T(1), h) == -w.capillary_force(static_cast<T>(s)));
    typename liquid_bridge<T>::history_type fresh{};
    CHECK(w.force(static_cast<T>(-s), T(0), T(1), fresh) == T(0));
    CHECK_FALSE(w.touching(static_cast<T>(-s)));
  }
}

TEMPLATE_TEST_CASE("liquid bridge: force at contact, R = 2R*, the s → 0 limit",
                   "[liquid_bridge]", float, double) {
  using T = TestType;
  oracle::random_source rng(0x22c8);
  for (int i = 0; i < 200; ++i) {
    const bridge_draw b = draw_bridge<T>(rng);
    const auto w = make<T>(b, capillary_model::willett);
    const auto r = make<T>(b, capillary_model::rabinovich);
    const real f0 = 2 * pi_l * b.R * b.g * std::cos(b.th);
    INFO("V = " << b.V << ", θ = " << b.th << ", R = " << b.R);
    // Willett: 2πRγ cos θ at contact and, constant, in contact
    CHECK(std::fabs(real(w.adhesion()) / f0 - 1) < 8 * oracle::eps<T>());
    auto h = formed<T>();
    for (const real d : {0.0L, 1e-9L, 1e-3L, 1.0L})
      CHECK(w.force(static_cast<T>(d * b.R), T(0), T(1), h) == -w.adhesion());
    // Rabinovich at H = 0: F_0 plus the neck term with α_0 = sqrt(2 d_0/R), d_0 = sqrt(V/(2πR))
    const real d0 = std::sqrt(b.V / (2 * pi_l * b.R));
    const real a0 = std::sqrt(2 * d0 / b.R);
    const real neck = 2 * pi_l * b.R * b.g * std::sin(a0) * std::sin(b.th + a0);
    CHECK(std::fabs(real(r.adhesion()) / (f0 + neck) - 1) < 32 * oracle::eps<T>());
    // ... a correction of O(α_0²) = O(sqrt(V/R³)) to the published F_0
    CHECK(neck <= 2 * pi_l * b.R * b.g * a0 * (a0 + b.th) + 1e-30L);
    // s → 0+: both models continuous with their contact value
    const T tiny = static_cast<T>(1e-7L * std::sqrt(b.V / b.R));
    CHECK(std::fabs(real(w.capillary_force(tiny)) / real(w.adhesion()) - 1) < 1e-6L);
    CHECK(std::fabs(real(r.capillary_force(tiny)) / real(r.adhesion()) - 1) < 1e-6L);
    // from_radii: equal spheres of radius R give 2πRγ cos θ; unequal, R = 2R* (4πR*γ cos θ)
    const auto eq = liquid_bridge<T>::from_radii(static_cast<T>(b.R), static_cast<T>(b.R),
                                                 static_cast<T>(b.V), static_cast<T>(b.g),
                                                 static_cast<T>(b.th));
    CHECK(std::fabs(real(eq.adhesion()) / f0 - 1) < 8 * oracle::eps<T>());
    // (a partner down to half the size: smaller ones would make the larger bridges here
    // non-pendular, 2V/(π(2R*)³) ≥ (π/2)⁴, which the constructor rejects)
    const real rj = oracle::representable<T>(b.R * rng.log_uniform(0.5L, 1e2L));
    const auto un = liquid_bridge<T>::from_radii(static_cast<T>(b.R), static_cast<T>(rj),
                                                 static_cast<T>(b.V), static_cast<T>(b.g),
                                                 static_cast<T>(b.th));
    const real rstar = b.R * rj / (b.R + rj);
    CHECK(std::fabs(real(un.adhesion()) / (4 * pi_l * rstar * b.g * std::cos(b.th)) - 1) <
          8 * oracle::eps<T>());
    CHECK(std::fabs(real(un.parameters().radius) / (2 * rstar) - 1) < 4 * oracle::eps<T>());
    CHECK(std::fabs(real(un.parameters().effective_radius) / rstar - 1) < 4 * oracle::eps<T>());
  }
}

TEST_CASE("liquid bridge: the Willett fit's shape; Willett against Rabinovich", "[liquid_bridge]") {
  const bridge_draw b{1e-12L, 0.072L, 0.2L, 1e-3L};  // V/R³ = 1e-3
  const auto w = make<double>(b, capillary_model::willett);
  const auto r = make<double>(b, capillary_model::rabinovich);
  const real ell = std::sqrt(b.V / b.R);  // S⁺ = s/(2ℓ)
  const real f0 = 2 * pi_l * b.R * b.g * std::cos(b.th);
  // at S⁺ = 1: 1/(1 + 2.1 + 10); for S⁺ → ∞ F S⁺² → F_0/10; decreasing
  CHECK(std::fabs(real(w.capillary_force(double(2 * ell))) / f0 - 1 / 13.1L) < 1e-15L);
  const real sp = 1e6L;
  CHECK(std::fabs(real(w.capillary_force(double(2 * ell * sp))) * sp * sp / (f0 / 10) - 1) < 1e-6L);
  double prev_w = w.adhesion(), prev_r = r.adhesion();
  for (int k = 0; k <= 200; ++k) {
    const double s = double(w.rupture_distance()) * k / 200.0;
    CHECK(w.capillary_force(s) <= prev_w);
    CHECK(r.capillary_force(s) <= prev_r);
    prev_w = w.capillary_force(s);
    prev_r = r.capillary_force(s);
  }
  // Initial slopes: Willett −2.1/2 sqrt(R/V) F_0; Rabinovich's first term −F_0/(2 d_0),
  // 1/(2d_0) = sqrt(π/2) sqrt(R/V); the neck term's slope is O(α_0) smaller.
  const real h = 1e-6L * ell;
  const real slope_w = (real(w.adhesion()) - real(w.capillary_force(double(h)))) / h;
  CHECK(std::fabs(slope_w * ell / f0 - 1.05L) < 1e-5L);
  const real slope_r = (real(r.adhesion()) - real(r.capillary_force(double(h)))) / h;
  const real a0 = std::sqrt(2 * std::sqrt(b.V / (2 * pi_l * b.R)) / b.R);
  CHECK(std::fabs(slope_r * ell / f0 - std::sqrt(pi_l / 2)) < 2 * a0);
  // At small separation the two closed forms agree once Rabinovich's neck term n_0/F_0 is
  // taken out: to first order the ratio (F_R/F_W)/(1 + n_0/F_0) moves by (2.507 − 2.1) S⁺ (the
  // fits' slopes: 1/(2d_0) = sqrt(2π) S⁺/s against 2.1 S⁺/s) plus at most 2.507 S⁺ n_0/F_0 from
  // the neck itself (α² ∝ d_sp): 0.6 S⁺ + O(S⁺²) bounds both here.
  const real neck0 = real(r.adhesion()) / f0 - 1;
  INFO("neck term at contact n_0/F_0 = " << neck0);
  CHECK(neck0 > 0.05L);  // V/R³ = 1e-3, θ = 0.2: about 5.7 %, not negligible
  for (const real s_plus : {1e-4L, 1e-3L, 1e-2L, 5e-2L}) {
    const double s = double(2 * ell * s_plus);
    const real ratio = real(r.capillary_force(s)) / real(w.capillary_force(s)) / (1 + neck0);
    INFO("S+ = " << s_plus << ": (Rabinovich/Willett)/(1 + n_0/F_0) = " << ratio);
    CHECK(std::fabs(ratio - 1) < 0.6L * s_plus + 10 * s_plus * s_plus);
  }
}

TEST_CASE("liquid bridge: formation, rupture, the history; NaN and inf; validation",
          "[liquid_bridge]") {
  const auto w = liquid_bridge<double>::from_radii(1e-3, 1e-3, 1e-12, 0.072, 0.3);
  const double sc = w.rupture_distance();
  liquid_bridge<double>::history_type h{};
  CHECK(w.force(-0.5 * sc, 0.0, 1.0, h) == 0.0);  // approaching: no bridge yet
  CHECK(h.formed == 0.0);
  CHECK_FALSE(cohesive::engaged(w, -0.5 * sc, h));
  CHECK(w.force(1e-9, 0.0, 1.0, h) == -w.adhesion());  // touch: it forms
  CHECK(h.formed == 1.0);
  CHECK(w.force(-0.999 * sc, 0.0, 1.0, h) < 0.0);  // held to the rupture distance
  CHECK(w.force(-sc, 0.0, 1.0, h) == 0.0);  // ruptured: nothing, history reset
  CHECK(h.formed == 0.0);
  CHECK(w.force(-0.5 * sc, 0.0, 1.0, h) == 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  h.formed = 1.0;
  CHECK(w.force(nan, 0.0, 1.0, h) == 0.0);
  CHECK(h.formed == 0.0);
  CHECK(w.force(inf, 0.0, 1.0, h) == -w.adhesion());
  CHECK(w.force(-inf, 0.0, 1.0, h) == 0.0);
  CHECK_THROWS_WITH(liquid_bridge<double>({-1.0, 0.07, 0.0, 1e-3}),
                    Catch::Contains("volume") && Catch::Contains("-1"));
  CHECK_THROWS_WITH(liquid_bridge<double>({1e-12, 0.07, 2.0, 1e-3}),
                    Catch::Contains("contact_angle"));
  CHECK_THROWS_WITH(liquid_bridge<double>({1e-12, 0.07, 0.1, 1e-3, capillary_model::willett, 1e-3}),
                    Catch::Contains("effective_radius"));
  CHECK_THROWS_WITH(liquid_bridge<double>({1e-12, 0.07, 0.1, 1e-3, capillary_model::willett, 1e-3,
                                           5e-4, 0.0}),
                    Catch::Contains("minimum_gap"));
  CHECK_THROWS_WITH(liquid_bridge<double>::from_radii(0.0, 1.0, 1e-12, 0.07, 0.1),
                    Catch::Contains("radius_i"));
  // Pendular bridges only: the half-filling angle (2V/(πR³))^{1/4} at contact below π/2, i.e.
  // V/R³ < (π/2)⁵ = 9.56; just below passes, just above (and a huge bridge on a tiny grain) not.
  const double edge = std::pow(std::acos(-1.0) / 2, 5);
  CHECK_NOTHROW(liquid_bridge<double>({0.99 * edge, 0.07, 0.1, 1.0}));
  CHECK_THROWS_WITH(liquid_bridge<double>({1.01 * edge, 0.07, 0.1, 1.0}),
                    Catch::Contains("volume") && Catch::Contains("pendular"));
  CHECK_THROWS_WITH(liquid_bridge<float>({1.0f, 6.66f, 1.5f, 1.4e-45f, capillary_model::rabinovich}),
                    Catch::Contains("volume"));
}

TEST_CASE("liquid bridge: the lubrication force, dimensions and the Reynolds limit",
          "[liquid_bridge]") {
  // Two equal spheres of radius R: Reynolds' squeeze film 3πηR²v/(2h) = 6πηR*²v/h, R* = R/2.
  const double R = 1e-3, V = 1e-12, eta = 1e-3, hmin = 1e-8;
  const auto b = liquid_bridge<double>::from_radii(R, R, V, 0.072, 0.0, capillary_model::willett,
                                                   eta, hmin);
  liquid_bridge<double>::history_type h{1.0};
  for (const double s : {1e-7, 1e-6, 3e-5}) {
    const double v = 0.01;
    const auto p = b.force_parts(-s, v, 1.0, h);
    CHECK(p.damping == Approx(double(3 * pi_l * real(eta) * real(R) * real(R) * real(v) / (2 * real(s)))).epsilon(1e-14));
    CHECK(p.elastic == -b.capillary_force(s));
    CHECK(p.total == p.elastic + p.damping);
  }
  // below h_min and in contact: the gap is h_min
  CHECK(b.force_parts(-1e-9, 0.01, 1.0, h).damping ==
        Approx(double(3 * pi_l * real(eta) * real(R) * real(R) * 0.01L / (2 * real(hmin)))).epsilon(1e-14));
  CHECK(b.force_parts(1e-6, 0.01, 1.0, h).damping ==
        Approx(double(3 * pi_l * real(eta) * real(R) * real(R) * 0.01L / (2 * real(hmin)))).epsilon(1e-14));
  // receding (δ̇ < 0) the film pulls
  CHECK(b.force_parts(-1e-6, -0.01, 1.0, h).damping < 0);
  // Dimensional homogeneity: every length scaled by λ (V by λ³) at fixed velocity scales both
  // the capillary force (∝ γR) and the lubrication force (∝ ηR*²v/s) by λ.
  for (const double lambda : {1e-3, 7.0, 1e4}) {
    const auto big = liquid_bridge<double>::from_radii(
        R * lambda, R * lambda, V * lambda * lambda * lambda, 0.072, 0.0,
        capillary_model::willett, eta, hmin * lambda);
    for (const double s : {0.0, 1e-7, 1e-5}) {
      liquid_bridge<double>::history_type h1{1.0}, h2{1.0};
      const auto p = b.force_parts(-s, 0.01, 1.0, h1);
      const auto q = big.force_parts(-s * lambda, 0.01, 1.0, h2);
      CHECK(q.elastic == Approx(lambda * p.elastic).epsilon(1e-13));
      CHECK(q.damping == Approx(lambda * p.damping).epsilon(1e-13));
    }
  }
}

TEST_CASE("liquid bridge: separation work against quadrature", "[liquid_bridge]") {
  oracle::random_source rng(0x33d9);
  for (int i = 0; i < 40; ++i) {
    const bridge_draw b = draw_bridge<double>(rng);
    const real sc = real(make<double>(b, capillary_model::willett).rupture_distance());
    for (const auto model : {capillary_model::willett, capillary_model::rabinovich}) {
      const auto law = make<double>(b, model);
      const auto f = [&](real s) {
        return model == capillary_model::willett ? willett(b, s) : rabinovich(b, s);
      };
      for (const real u : {-0.3L, 0.0L, 0.4L, 0.95L}) {  // δ = −u s_c (and into contact)
        const real s0 = std::max(u, 0.0L) * sc;
        const real w = oracle::integrate(f, std::max(s0, 1e-30L), sc).value +
                       (u < 0 ? -u * sc * real(law.adhesion()) : 0);
        const real got = real(law.separation_work(double(-u * sc), formed<double>()));
        INFO("model " << int(model) << ", u = " << u);
        // willett: closed form, a few ε; rabinovich: 32 graded Gauss–Legendre panels
        CHECK(std::fabs(got / w - 1) < (model == capillary_model::willett ? 1e-14L : 1e-12L));
      }
    }
  }
}

TEST_CASE("Hooke + liquid bridge: contact, batch, collide and critical_velocity",
          "[liquid_bridge][collision]") {
  using law_t = cohesive::with_adhesion<cohesive::jkr_hooke<double>, liquid_bridge<double>>;
  static_assert(sizeof(law_t::history_type) == sizeof(double), "the bridge flag only");
  const double R = 1e-3, V = 1e-11, gl = 0.072, th = 0.2;
  const double m = 4e-6;  // ONE particle's mass (m_eff = m/2)
  for (const auto model : {capillary_model::willett, capillary_model::rabinovich}) {
    const auto bridge = liquid_bridge<double>::from_radii(R, R, V, gl, th, model);
    const law_t law(cohesive::jkr_hooke<double>(50.0, 0.0, 0.0), bridge);
    const bridge_draw b{real(V), real(gl), real(th), real(R)};
    const real sc = real(bridge.rupture_distance());
    const real w0 = oracle::integrate(
                        [&](real s) {
                          return model == capillary_model::willett ? willett(b, s)
                                                                   : rabinovich(b, s);
                        },
                        1e-30L, sc)
                        .value;
    const real expect = std::sqrt(2 * w0 / (real(m) / 2));
    const auto res = cohesive::critical_velocity(law, m);
    INFO("model " << int(model) << ": v_c = " << res.value << ", energy balance " << double(expect));
    REQUIRE(res.regime == cohesive::sticking_regime::threshold);
    CHECK(std::fabs(real(res.value) / expect - 1) < 1e-7L);
    const auto out = cohesive::collide(law, m, double(2 * expect));
    CHECK_FALSE(out.stuck);
    CHECK(out.separation_overlap == Approx(-double(sc)).epsilon(1e-8));
    CHECK(out.rebound_velocity == Approx(double(std::sqrt(3.0L) * expect)).epsilon(1e-7));
  }
  // with lubrication: more dissipation, a higher threshold, consistent with collide
  // (η = 1e-4, h_min = 1e-6: in contact the film's dashpot 6πηR*²/h_min is 0.02 of critical)
  const auto viscous = liquid_bridge<double>::from_radii(R, R, V, gl, th, capillary_model::willett,
                                                         1e-4, 1e-6);
  const law_t wet(cohesive::jkr_hooke<double>(50.0, 0.0, 0.0), viscous);
  const law_t dry(cohesive::jkr_hooke<double>(50.0, 0.0, 0.0),
                  liquid_bridge<double>::from_radii(R, R, V, gl, th));
  const auto rw = cohesive::critical_velocity(wet, m);
  const auto rd = cohesive::critical_velocity(dry, m);
  REQUIRE(rw.regime == cohesive::sticking_regime::threshold);
  INFO("v_c with lubrication " << rw.value << ", without " << rd.value);
  CHECK(rw.value > rd.value);
  CHECK(cohesive::collide(wet, m, 0.999 * rw.value).stuck);
  CHECK_FALSE(cohesive::collide(wet, m, 1.001 * rw.value).stuck);

  // in a contact: the bridge pulls across the gap without friction
  using contact_t = cohesive::contact<law_t, cohesive::cundall_strack<double, 3>>;
  const contact_t c(dry, cohesive::cundall_strack<double, 3>(10.0, 0.0, 0.5));
  contact_t::history_type h{};
  cohesive::contact_geometry<double, 3> g{};
  g.normal = cohesive::vector_t<double, 3>(0, 0, 1);
  g.tangential_velocity = cohesive::vector_t<double, 3>(1e-3, 0, 0);
  g.relative_rotation = cohesive::vector_t<double, 3>::Zero();
  g.arm_i = g.arm_j = R;
  g.effective_mass = m / 2;
  g.overlap = -1e-6;  // approaching: nothing
  CHECK(c.evaluate(g, 1e-5, h).normal_force == 0.0);
  g.overlap = 1e-6;  // touch: the bridge forms, friction acts
  const auto r1 = c.evaluate(g, 1e-5, h);
  CHECK(r1.force[0] != 0.0);
  CHECK(r1.normal_force == Approx(50.0 * 1e-6 - dry.adhesion_part().adhesion()));
  g.overlap = -1e-6;  // across the gap: capillary pull only
  const auto r2 = c.evaluate(g, 1e-5, h);
  CHECK(r2.normal_force == Approx(-dry.adhesion_part().capillary_force(1e-6)));
  CHECK(r2.force[0] == 0.0);
  CHECK(h.tangential().spring[0] == 0.0);
  CHECK(h.normal().adhesion().formed == 1.0);
  // batch_force (scalar path) equals the kernel
  std::vector<double> d{-2e-4, -1e-6, 1e-6, -1e-6, -1e-3}, v(5, 0.01), me(5, m / 2), f(5);
  std::vector<law_t::history_type> hb(5), hr(5);
  cohesive::batch_force(dry, 5, d.data(), v.data(), me.data(), hb.data(), f.data());
  for (std::size_t i = 0; i < 5; ++i) CHECK(f[i] == dry.force(d[i], v[i], me[i], hr[i]));
}
