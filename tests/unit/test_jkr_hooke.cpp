// Unit tests of cohesive::jkr_hooke (docs/models.md, "Hookean-JKR"): every closed form against an
// independent computation — a root or minimum found numerically from elastic_force, an energy integrated
// numerically from it, a frequency, quality factor, restitution, duration or depth measured by
// integrating m_eff δ'' = −N(δ, δ') with the RK4 of tests/support/oracles.hpp — over
// log-uniform random parameters with fixed seeds, in float, double and long double.
//
// Parameter ranges: k_n ∈ [1e-6, 1e7] (13 decades), N_c ∈ [1e-3, 1e4] (7 decades), particle
// mass m ∈ [1e-4, 1e4]. The law in T is built from values representable in T; the oracle is the
// same law (or the formula of docs/models.md) in long double with the same values, so that the
// difference measures T's rounding and the oracle's error only.
//
// Tolerances are written c·ε_T·S + (oracle error), where S is the sum of the magnitudes of the
// terms of the formula (the scale that rounding errors are relative to), c a count of roundings
// derived next to each check, and the oracle error is stated per oracle.
#include <catch2/catch.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "oracles.hpp"
#include "test_helpers.hpp"

using cohesive::jkr_hooke;
using oracle::real;

namespace {

constexpr int samples = 200;          // random parameter sets per algebraic check
constexpr int dynamic_samples = 48;   // per check that integrates an ODE

template <class T>
struct draw {
  real k, nc, m;
};

template <class T>
draw<T> draw_parameters(oracle::random_source& r) {
  draw<T> d;
  d.k = oracle::representable<T>(r.log_uniform(1e-6L, 1e7L));
  d.nc = oracle::representable<T>(r.log_uniform(1e-3L, 1e4L));
  d.m = oracle::representable<T>(r.log_uniform(1e-4L, 1e4L));
  return d;
}

/// The law of docs/models.md, "Hookean-JKR", written out here:
/// N = k δ − sqrt(4 N_c k δ) + m_eff γ δ̇ (δ > 0).
real physics_force(real k, real nc, real gamma, real d, real rate, real m_eff) {
  return k * d - std::sqrt(4 * nc * k * d) + m_eff * gamma * rate;
}
/// The magnitudes of its terms: the scale of its rounding error.
real force_scale(real k, real nc, real gamma, real d, real rate, real m_eff) {
  return k * d + std::sqrt(4 * nc * k * d) + std::fabs(m_eff * gamma * rate);
}
/// U(δ) = ½ k δ² − (2/3) sqrt(4 N_c k) δ^{3/2} (docs/models.md, "Hookean-JKR").
real physics_potential(real k, real nc, real d) {
  return k * d * d / 2 - 2 * std::sqrt(4 * nc * k) * d * std::sqrt(d) / 3;
}

/// The equilibrium overlap found numerically: the sign change of the long double law's elastic
/// force, bracketed from the length scale N_c/k_n.
real numerical_equilibrium(const jkr_hooke<real>& law) {
  const auto f = [&](real d) { return law.elastic_force(d); };
  const auto b = oracle::bracket_increasing(f, law.adhesion() / law.stiffness());
  return oracle::bisect(f, b.first, b.second);
}

}  // namespace

// ---- the kernel -------------------------------------------------------------------------

TEMPLATE_TEST_CASE("jkr_hooke: force and elastic_force are the formula of docs/models.md",
                   "[jkr_hooke]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x1a01);
  for (int i = 0; i < samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const real gamma = oracle::representable<T>(std::sqrt(p.k / p.m) / r.log_uniform(0.5L, 1e3L));
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    const real d = oracle::representable<T>(r.log_uniform(1e-6L, 1e6L) * p.nc / p.k);
    const real rate = oracle::representable<T>((r.chance(0.5L) ? 1 : -1) *
                                               r.log_uniform(1e-3L, 1e3L) * d *
                                               std::sqrt(p.k / p.m));
    const real m_eff = oracle::representable<T>(p.m / 2);
    INFO("sample " << i);
    // Rounding: the factored s (k_n s − 2 sqrt(N_c) sqrt(k_n)) has at most 3 ε S (two square
    // roots, two products and the difference, each ½ ε, and the final product); the damping
    // term two products and the sum add ε S: c = 4 for T, and the same for the reference when
    // T is long double itself.
    const real tol_scale = 4 * oracle::eps<T>() + 4 * oracle::eps<real>();
    const real s = force_scale(p.k, p.nc, gamma, d, rate, m_eff);
    typename jkr_hooke<T>::history_type h{};
    COHESIVE_CHECK_NEAR(law.force(static_cast<T>(d), static_cast<T>(rate), static_cast<T>(m_eff), h),
                        physics_force(p.k, p.nc, gamma, d, rate, m_eff), tol_scale * s);
    COHESIVE_CHECK_NEAR(law.force(static_cast<T>(d), static_cast<T>(rate), static_cast<T>(m_eff)),
                        physics_force(p.k, p.nc, gamma, d, rate, m_eff), tol_scale * s);
    COHESIVE_CHECK_NEAR(law.elastic_force(static_cast<T>(d)), physics_force(p.k, p.nc, 0, d, 0, 0),
                        tol_scale * force_scale(p.k, p.nc, 0, d, 0, 0));
  }
}

TEMPLATE_TEST_CASE("jkr_hooke: no contact at overlap <= 0 or NaN", "[jkr_hooke]", float, double,
                   long double) {
  using T = TestType;
  const jkr_hooke<T> law(T(3), T(2), T(1));
  const T nan = std::numeric_limits<T>::quiet_NaN();
  for (const T d : {T(0), -T(0), T(-1e-30), T(-1), -std::numeric_limits<T>::infinity(), nan}) {
    typename jkr_hooke<T>::history_type h{};
    INFO("overlap " << static_cast<long double>(d));
    CHECK(law.force(d, T(5), T(1), h) == T(0));
    CHECK(law.force(d, T(-5), T(1)) == T(0));
    CHECK(law.elastic_force(d) == T(0));
    CHECK(law.separation_work(d) == T(0));
  }
  static_assert(std::is_empty<typename jkr_hooke<T>::history_type>::value,
                "a stateless law carries no history");
  static_assert(std::is_trivially_copyable<typename jkr_hooke<T>::history_type>::value, "");
  static_assert(std::is_same<typename jkr_hooke<T>::scalar_type, T>::value, "");
  static_assert(std::is_same<typename jkr_hooke<T>::params_type,
                             typename jkr_hooke<T>::params>::value, "");
  static_assert(noexcept(law.force(T(1), T(1), T(1))), "kernels never throw");
  static_assert(noexcept(law.elastic_force(T(1))), "kernels never throw");
}

TEMPLATE_TEST_CASE("jkr_hooke: force_parts splits the same force into elastic and viscous parts",
                   "[jkr_hooke]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x1a0e);
  for (int i = 0; i < samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const real gamma = oracle::representable<T>(std::sqrt(p.k / p.m) / r.log_uniform(0.5L, 1e3L));
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    const T d = static_cast<T>(r.log_uniform(1e-6L, 1e6L) * p.nc / p.k);
    const T rate = static_cast<T>(r.uniform(-1, 1) * static_cast<real>(d) * std::sqrt(p.k / p.m));
    const T m_eff = static_cast<T>(p.m / 2);
    typename jkr_hooke<T>::history_type h{};
    const cohesive::normal_force_parts<T> parts = law.force_parts(d, rate, m_eff, h);
    INFO("sample " << i);
    CHECK(parts.total == law.force(d, rate, m_eff));
    CHECK(parts.elastic == law.elastic_force(d));
    CHECK(parts.total == parts.elastic + parts.damping);
    const real viscous = static_cast<real>(m_eff) * gamma * static_cast<real>(rate);
    COHESIVE_CHECK_NEAR(parts.damping, viscous, oracle::eps<T>() * std::fabs(viscous));
  }
  typename jkr_hooke<T>::history_type h{};
  for (const T d : {T(0), T(-1), std::numeric_limits<T>::quiet_NaN()}) {
    const cohesive::normal_force_parts<T> parts = jkr_hooke<T>(T(2), T(1), T(1)).force_parts(d, T(1), T(1), h);
    CHECK(parts.total == T(0));
    CHECK(parts.elastic == T(0));
    CHECK(parts.damping == T(0));
  }
}

// ---- equilibrium, pull-off, energies ----------------------------------------------------

TEMPLATE_TEST_CASE("jkr_hooke: equilibrium_overlap is the root of elastic_force",
                   "[jkr_hooke]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x1a02);
  for (int i = 0; i < samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc));
    const jkr_hooke<real> ref(p.k, p.nc);
    const real root = numerical_equilibrium(ref);
    INFO("sample " << i);
    // 4 N_c / k_n: one rounding in T. The bisection stops at adjacent long doubles of a force
    // computed with error <= 4 ε S, S = 8 N_c at δ_eq, over a slope k_n/2: 64 ε N_c/k = 16 ε δ_eq.
    COHESIVE_CHECK_NEAR(law.equilibrium_overlap(), root,
                        (oracle::eps<T>() + 16 * oracle::eps<real>()) * root);
    // The sign structure around it: attractive inside, repulsive outside.
    CHECK(ref.elastic_force(root / 2) < 0);
    CHECK(ref.elastic_force(root * 2) > 0);
  }
}

TEMPLATE_TEST_CASE("jkr_hooke: pull_off_force and pull_off_overlap are the minimum of elastic_force",
                   "[jkr_hooke]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x1a03);
  for (int i = 0; i < samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc));
    const jkr_hooke<real> ref(p.k, p.nc);
    const real root = numerical_equilibrium(ref);
    const real at = oracle::golden_section_minimum([&](real d) { return ref.elastic_force(d); },
                                                   0, root);
    const real minimum = ref.elastic_force(at);
    INFO("sample " << i);
    // The value at a minimum is insensitive to the location's error: the force's own rounding
    // (4 ε S, S = 3 N_c there) bounds the oracle.
    COHESIVE_CHECK_NEAR(law.pull_off_force(), -minimum, 12 * oracle::eps<real>() * p.nc);
    // Its location is only known to sqrt(ε S / f'') = sqrt(12 ε) N_c/k_n ≈ 1.1e-9 N_c/k_n
    // from function values (f'' = k_n²/(2 N_c)); N_c/k_n itself is one rounding in T.
    COHESIVE_CHECK_NEAR(law.pull_off_overlap(), at,
                        (oracle::eps<T>() + 4 * std::sqrt(oracle::eps<real>())) * at);
    // And the force there is −N_c to the kernel's rounding (4 ε_T S, S = 3 N_c).
    COHESIVE_CHECK_NEAR(law.elastic_force(law.pull_off_overlap()), -p.nc,
                        12 * oracle::eps<T>() * p.nc);
  }
}

TEMPLATE_TEST_CASE("jkr_hooke: separation_work and well_depth are integrals of elastic_force",
                   "[jkr_hooke]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x1a04);
  for (int i = 0; i < samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc));
    const jkr_hooke<real> ref(p.k, p.nc);
    const auto f = [&](real d) { return -ref.elastic_force(d); };
    const real d = oracle::representable<T>(r.log_uniform(1e-4L, 1e4L) * p.nc / p.k);
    const oracle::integral w = oracle::integrate(f, 0, d);
    // The two terms ½ k δ² and (2/3) sqrt(4 N_c k) δ^{3/2} cancel near U = 0: rounding is
    // relative to their sum. In T: the constant 2/3, the stored sqrt(4 N_c k) (3 roundings) and
    // five products or differences, c = 5; the quadrature is asked for 64 ε_ld of ∫|N|, which
    // is at most the same sum, and the integrand's own rounding adds 4 ε_ld.
    const real scale = p.k * d * d / 2 + 2 * std::sqrt(4 * p.nc * p.k) * d * std::sqrt(d) / 3;
    INFO("sample " << i << ", overlap " << d);
    COHESIVE_CHECK_NEAR(law.separation_work(static_cast<T>(d)), w.value,
                        (5 * oracle::eps<T>() + 128 * oracle::eps<real>()) * scale);
    // The well: from rest at the numerically found δ_eq to δ = 0.
    const real root = numerical_equilibrium(ref);
    const oracle::integral well = oracle::integrate(f, 0, root);
    const real well_scale = 7 * well.value;  // ½kδ_eq² + (2/3)… = 8 + 32/3 = 7 · (8/3) N_c²/k
    COHESIVE_CHECK_NEAR(law.well_depth(), well.value,
                        (4 * oracle::eps<T>() + 128 * oracle::eps<real>()) * well_scale);
    COHESIVE_CHECK_NEAR(law.separation_work(law.equilibrium_overlap()), law.well_depth(),
                        8 * oracle::eps<T>() * well_scale);
    // U(δ_eq) = −(2/3) N_c δ_eq (docs/models.md), from the formula.
    COHESIVE_CHECK_NEAR(law.well_depth(), -physics_potential(p.k, p.nc, 4 * p.nc / p.k),
                        (4 * oracle::eps<T>() + 8 * oracle::eps<real>()) * well_scale);
  }
}

// ---- dynamics ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("jkr_hooke: linearised_frequency and quality_factor match small oscillations "
                   "integrated about δ_eq", "[jkr_hooke][dynamics]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x1a05);
  for (int i = 0; i < dynamic_samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const real q_wanted = r.log_uniform(1, 300);
    const real gamma = oracle::representable<T>(std::sqrt(p.k / p.m) / q_wanted);
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    const jkr_hooke<real> ref(p.k, p.nc, gamma);
    const real m_eff = p.m / 2;
    const real centre = numerical_equilibrium(ref);
    // Time step from the numerical stiffness at the centre (a step size, not a checked value).
    const real kappa =
        (ref.elastic_force(centre * (1 + 1e-6L)) - ref.elastic_force(centre * (1 - 1e-6L))) /
        (2e-6L * centre);
    const real period = 2 * cohesive::detail::pi<real>() * std::sqrt(m_eff / kappa);
    const real dt = period / 800;
    const real t_end = std::min(40 * period, 14 / gamma);  // until exp(−Γt/2) ≈ 1e-3
    const auto accel = [&](real x, real v) { return -ref.force(centre + x, v, m_eff) / m_eff; };
    // Amplitude A = 1e-8 δ_eq. The force's nonlinearity biases the linear fit in proportion to
    // A (measured: ≈ 0.15 A/δ_eq at A/δ_eq = 1e-5, 1e-7 and 1e-9), the force's rounding
    // (4 ε_ld · 8 N_c against a signal (k/2) A = 2e-8 N_c) adds ~1e-10; RK4 at 800 steps per
    // period ~1e-11. The tolerance 2 A/δ_eq = 2e-8 bounds the sum with a margin of 10.
    oracle::phase s{1e-8L * centre, 0};
    std::vector<real> x;
    for (long n = 0; static_cast<real>(n) * dt < t_end; ++n) {
      if (n % 50 == 0) x.push_back(s.x);
      s = oracle::rk4_step(accel, s, dt);
    }
    const oracle::oscillation_fit fit = oracle::fit_linear_oscillation(x, 50 * dt);
    INFO("sample " << i << ", Q " << static_cast<long double>(q_wanted));
    const real tol = 8 * oracle::eps<T>() + 2e-8L;
    COHESIVE_CHECK_NEAR(static_cast<real>(law.linearised_frequency(static_cast<T>(p.m))) / fit.natural_frequency, 1,
                        tol);
    // Q = ω0/Γ of the measured oscillation; Γ itself is the dashpot's rate γ_n.
    COHESIVE_CHECK_NEAR(fit.decay_rate / gamma, 1, 2e-8L);
    COHESIVE_CHECK_NEAR(static_cast<real>(law.quality_factor(static_cast<T>(p.m))) /
                            (fit.natural_frequency / fit.decay_rate),
                        1, tol);
  }
}

TEMPLATE_TEST_CASE("jkr_hooke: from_quality_factor and damping_for_quality_factor invert "
                   "quality_factor", "[jkr_hooke]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x1a06);
  for (int i = 0; i < samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const real q = oracle::representable<T>(r.log_uniform(1e-2L, 1e4L));
    const jkr_hooke<T> law = jkr_hooke<T>::from_quality_factor(
        static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(q), static_cast<T>(p.m));
    INFO("sample " << i);
    CHECK(law.stiffness() == static_cast<T>(p.k));
    CHECK(law.adhesion() == static_cast<T>(p.nc));
    // γ_n = sqrt(k_n/m)/Q: division, square root, division: 2 ε; Q back: 2 more.
    COHESIVE_CHECK_NEAR(law.damping(), std::sqrt(p.k / p.m) / q,
                        2 * oracle::eps<T>() * std::sqrt(p.k / p.m) / q);
    COHESIVE_CHECK_NEAR(law.quality_factor(static_cast<T>(p.m)), q, 4 * oracle::eps<T>() * q);
    COHESIVE_CHECK_NEAR(law.damping_for_quality_factor(static_cast<T>(q), static_cast<T>(p.m)),
                        law.damping(), 2 * oracle::eps<T>() * static_cast<real>(law.damping()));
  }
  const jkr_hooke<T> undamped =
      jkr_hooke<T>::from_quality_factor(T(2), T(1), std::numeric_limits<T>::infinity(), T(1));
  CHECK(undamped.damping() == T(0));
  CHECK(undamped.quality_factor(T(1)) == std::numeric_limits<T>::infinity());
}

TEMPLATE_TEST_CASE("jkr_hooke: restitution_without_adhesion and contact_time match a collision "
                   "integrated without adhesion", "[jkr_hooke][dynamics]", float, double,
                   long double) {
  using T = TestType;
  oracle::random_source r(0x1a07);
  for (int i = 0; i < dynamic_samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    // Q from 0.4 (just above the overdamped limit 1/(2√2) ≈ 0.354) to 1e3.
    const real gamma = oracle::representable<T>(std::sqrt(p.k / p.m) / r.log_uniform(0.4L, 1e3L));
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    const jkr_hooke<real> linear(p.k, 0, gamma);  // the N_c → 0 limit
    const real m_eff = p.m / 2;
    const real v0 = r.log_uniform(1e-3L, 1e3L);
    // The law is evaluated at max(δ, tiny): RK4 stages of the last sub-step may poke a hair
    // below δ = 0, where they must see the continuous extension m_eff γ δ̇ of the dashpot.
    const auto accel = [&](real x, real v) {
      return -linear.force(std::max(x, std::numeric_limits<real>::min()), v, m_eff) / m_eff;
    };
    const real t_scale = cohesive::detail::pi<real>() * std::sqrt(m_eff / p.k);
    const oracle::collision_measurement c =
        oracle::collide(accel, [](const oracle::phase&) {}, v0, t_scale / 4000, 200 * t_scale);
    REQUIRE(c.separated);
    const real e = c.rebound_velocity / v0;
    INFO("sample " << i);
    // e = exp(−y): relative rounding y·(few ε) plus ε per operation; RK4 at ~4000 steps per
    // contact has a global error ~ (ω dt)^4 ≈ 4e-13 (measured: 1e-14), the event location is
    // exact to ε_ld: 1e-12 for the oracle.
    const real y = -std::log(e);
    COHESIVE_CHECK_NEAR(law.restitution_without_adhesion(static_cast<T>(p.m)), e,
                        (8 * oracle::eps<T>() * (1 + y) + 1e-12L) * e);
    COHESIVE_CHECK_NEAR(law.contact_time(static_cast<T>(p.m)), c.contact_time,
                        (8 * oracle::eps<T>() + 1e-12L) * c.contact_time);
    // And the form in Q of docs/models.md: e = exp(−π / sqrt(8 Q² − 1)), Q = sqrt(k/m)/γ_n.
    const real q = std::sqrt(p.k / p.m) / gamma;
    COHESIVE_CHECK_NEAR(e, std::exp(-cohesive::detail::pi<real>() / std::sqrt(8 * q * q - 1)),
                        1e-12L * e);
  }
}

TEMPLATE_TEST_CASE("jkr_hooke: without adhesion the pair never separates at Q <= 1/(2√2)",
                   "[jkr_hooke][dynamics]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x1a08);
  for (int i = 0; i < 16; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const real gamma = oracle::representable<T>(std::sqrt(p.k / p.m) / r.uniform(0.05L, 0.35L));
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    CHECK(law.restitution_without_adhesion(static_cast<T>(p.m)) == T(0));
    CHECK(law.contact_time(static_cast<T>(p.m)) == std::numeric_limits<T>::infinity());
    const jkr_hooke<real> linear(p.k, 0, gamma);
    const real m_eff = p.m / 2;
    const auto accel = [&](real x, real v) { return -linear.force(x, v, m_eff) / m_eff; };
    const real t_scale = std::sqrt(m_eff / p.k);
    const oracle::collision_measurement c =
        oracle::collide(accel, [](const oracle::phase&) {}, 1, t_scale / 400, 50 * t_scale);
    CHECK_FALSE(c.separated);
  }
}

TEMPLATE_TEST_CASE("jkr_hooke: max_overlap solves the energy balance ½ m_eff v² = U(δ)",
                   "[jkr_hooke]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x1a09);
  for (int i = 0; i < samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc));
    const real d_eq = 4 * p.nc / p.k;
    // Impact speeds around the well's natural scale sqrt(N_c δ_eq / m), and v = 0.
    const real v = i % 10 == 0 ? 0
                               : oracle::representable<T>(r.log_uniform(1e-3L, 1e3L) *
                                                          std::sqrt(p.nc * d_eq / p.m));
    const real kinetic = p.m * v * v / 4;  // ½ (m/2) v²
    const auto g = [&](real d) { return physics_potential(p.k, p.nc, d) - kinetic; };
    real hi = d_eq;
    while (!(g(hi) > 0)) hi *= 2;
    const real root = oracle::bisect(g, d_eq, hi);
    // Conditioning of the root: (sum of |terms| of g) / (δ g'(δ)), g' = N_el.
    const real cond = (p.k * root * root / 2 + 2 * std::sqrt(4 * p.nc * p.k) * root *
                       std::sqrt(root) / 3 + kinetic) /
                      (root * physics_force(p.k, p.nc, 0, root, 0, 0));
    INFO("sample " << i << ", v " << v << ", cond " << cond);
    COHESIVE_CHECK_NEAR(law.max_overlap(static_cast<T>(p.m), static_cast<T>(v)), root,
                        (8 * oracle::eps<T>() + 16 * oracle::eps<real>()) * cond * root);
  }
}

TEMPLATE_TEST_CASE("jkr_hooke: max_overlap is the depth of an integrated collision (exact "
                   "undamped, an upper bound damped)", "[jkr_hooke][dynamics]", float, double,
                   long double) {
  using T = TestType;
  oracle::random_source r(0x1a0a);
  for (int i = 0; i < dynamic_samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const bool damped = i % 2 == 1;
    const real gamma = damped ? std::sqrt(p.k / p.m) / r.log_uniform(0.5L, 100) : 0;
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc));
    const jkr_hooke<real> ref(p.k, p.nc, gamma);
    const real m_eff = p.m / 2;
    const real d_eq = 4 * p.nc / p.k;
    const real v = oracle::representable<T>(r.log_uniform(1e-1L, 1e2L) *
                                            std::sqrt(p.nc * d_eq / p.m));
    const auto accel = [&](real x, real rate) { return -ref.force(x, rate, m_eff) / m_eff; };
    const real t_scale = std::sqrt(m_eff / p.k);
    const oracle::collision_measurement c =
        oracle::collide(accel, [](const oracle::phase&) {}, v, t_scale / 4000, 400 * t_scale, true);
    const real predicted = static_cast<real>(law.max_overlap(static_cast<T>(p.m), static_cast<T>(v)));
    INFO("sample " << i << (damped ? " damped" : " undamped"));
    // RK4 through the sqrt(δ) singularity of the attraction at first touch is only O(dt^{3/2})
    // accurate (measured: the error falls 8-fold per 4-fold smaller step, ≈ 5e-8 at the 4000
    // steps per sqrt(m_eff/k_n) used here), hence 2e-7 rather than RK4's usual 1e-12.
    if (damped)
      CHECK(c.max_overlap <= predicted * (1 + 2e-7L));
    else
      COHESIVE_CHECK_NEAR(c.max_overlap, predicted, (2e-7L + 16 * oracle::eps<T>()) * predicted);
  }
}

TEMPLATE_TEST_CASE("jkr_hooke: recommended_time_step follows its stated rule",
                   "[jkr_hooke]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x1a0b);
  for (int i = 0; i < samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const real gamma = i % 4 == 0 ? 0
                                  : oracle::representable<T>(std::sqrt(p.k / p.m) /
                                                             r.log_uniform(1e-3L, 1e3L));
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    // docs/models.md: dt = min(t_el/N, 0.1/γ_n), t_el = π sqrt(m_eff/k_max), k_max = k_n.
    // N: the law's steps per elastic half period, a policy constant of the header (chosen by
    // the velocity-Verlet study of docs/collision.md); the rule around it is what is checked.
    const real n_steps = static_cast<real>(jkr_hooke<T>::steps_per_half_period);
    REQUIRE(n_steps >= 50);
    const real t_el = cohesive::detail::pi<real>() * std::sqrt(p.m / 2 / p.k);
    const real expected = gamma > 0 ? std::min(t_el / n_steps, 0.1L / gamma) : t_el / n_steps;
    INFO("sample " << i);
    COHESIVE_CHECK_NEAR(law.recommended_time_step(static_cast<T>(p.m)), expected,
                        6 * oracle::eps<T>() * expected);
    CHECK(law.max_stiffness() == static_cast<T>(p.k));
    // k_n bounds the law's stiffness dN_el/dδ = k_n − sqrt(N_c k_n/δ) everywhere: secant
    // slopes of the long double law over random intervals stay below it.
    const jkr_hooke<real> ref(p.k, p.nc);
    const real a = r.log_uniform(1e-6L, 1e8L) * p.nc / p.k;
    const real b = a * (1 + r.log_uniform(1e-6L, 1));
    CHECK((ref.elastic_force(b) - ref.elastic_force(a)) / (b - a) <= p.k * (1 + 1e-12L));
  }
}

// ---- precision ----------------------------------------------------------------------------

TEST_CASE("jkr_hooke: float agrees with double to the rounding the formula allows",
          "[jkr_hooke][precision]") {
  oracle::random_source r(0x1a0c);
  real worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const draw<float> p = draw_parameters<float>(r);
    const real gamma = oracle::representable<float>(std::sqrt(p.k / p.m) / r.log_uniform(0.5L, 1e3L));
    const jkr_hooke<float> f(static_cast<float>(p.k), static_cast<float>(p.nc),
                             static_cast<float>(gamma));
    const jkr_hooke<double> d(static_cast<double>(p.k), static_cast<double>(p.nc),
                              static_cast<double>(gamma));
    const float delta = static_cast<float>(r.log_uniform(1e-6L, 1e6L) * p.nc / p.k);
    const float rate = static_cast<float>((r.chance(0.5L) ? 1 : -1) * r.log_uniform(1e-3L, 1e3L) *
                                          static_cast<real>(delta) * std::sqrt(p.k / p.m));
    const float m_eff = static_cast<float>(p.m / 2);
    const real nf = static_cast<real>(f.force(delta, rate, m_eff));
    const real nd = static_cast<real>(d.force(static_cast<double>(delta), static_cast<double>(rate),
                                              static_cast<double>(m_eff)));
    // |N_f − N_d| <= 4 ε_f S + 4 ε_d S: the rounding count of the kernel test above, for each
    // precision, with S = k δ + sqrt(4 N_c k δ) + |m_eff γ δ̇| the sum of the terms' magnitudes.
    // The subtraction k δ − sqrt(4 N_c k δ) is ill-conditioned near δ_eq, where N ≪ S: the
    // relative error of N there is unbounded, its error relative to S is not.
    const real s = force_scale(p.k, p.nc, gamma, static_cast<real>(delta), static_cast<real>(rate),
                               static_cast<real>(m_eff));
    INFO("sample " << i);
    COHESIVE_CHECK_NEAR(nf, nd, (4 * oracle::eps<float>() + 4 * oracle::eps<double>()) * s);
    worst = std::max(worst, std::fabs(nf - nd) / (oracle::eps<float>() * s));
  }
  INFO("largest |N_f − N_d| / (ε_f S) " << static_cast<long double>(worst));
  CHECK(worst <= 4);
}

TEMPLATE_TEST_CASE("jkr_hooke: finite input gives finite, accurate output far from δ_eq",
                   "[jkr_hooke][precision]", float, double, long double) {
  using T = TestType;
  // 1e±300 relative to δ_eq in double and long double, 1e±30 in float; cases whose true force
  // or overlap lies outside T's normal range are skipped (and counted).
  const real factor = std::is_same<T, float>::value ? 1e30L : 1e300L;
  oracle::random_source r(0x1a0d);
  int checked = 0;
  for (int i = 0; i < samples; ++i) {
    const draw<T> p = draw_parameters<T>(r);
    const real gamma = oracle::representable<T>(std::sqrt(p.k / p.m) / r.log_uniform(0.5L, 1e3L));
    const jkr_hooke<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    const real d_eq = 4 * p.nc / p.k;
    for (const real rel : {1 / factor, factor}) {
      const real d = oracle::representable<T>(rel * d_eq);
      const real rate = oracle::representable<T>(d * std::sqrt(p.k / p.m));
      const real m_eff = oracle::representable<T>(p.m / 2);
      const real expected = physics_force(p.k, p.nc, gamma, d, rate, m_eff);
      const real s = force_scale(p.k, p.nc, gamma, d, rate, m_eff);
      const real lo = static_cast<real>(std::numeric_limits<T>::min());
      const real hi = static_cast<real>(std::numeric_limits<T>::max());
      if (!(d > 0 && d <= hi && s >= lo && s <= hi)) continue;  // subnormal δ allowed
      ++checked;
      const T n = law.force(static_cast<T>(d), static_cast<T>(rate), static_cast<T>(m_eff));
      INFO("sample " << i << ", δ/δ_eq " << rel);
      CHECK(std::isfinite(n));
      COHESIVE_CHECK_NEAR(n, expected, (4 * oracle::eps<T>() + 4 * oracle::eps<real>()) * s);
      CHECK(std::isfinite(law.elastic_force(static_cast<T>(d))));
      const real work = p.k * d * d / 2 + 2 * std::sqrt(4 * p.nc * p.k) * d * std::sqrt(d) / 3;
      if (work <= hi) CHECK(std::isfinite(law.separation_work(static_cast<T>(d))));
    }
  }
  CHECK(checked >= samples);  // most of the 2·200 cases are representable
}
