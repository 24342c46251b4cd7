// Unit tests of cohesive::dmt_hertz (SI 1 and SI Eq. 1; docs/models.md, "Hertzian-DMT"): every
// closed form against an independent computation (a root, minimum or integral of elastic_force found
// numerically, or a quantity measured by integrating m_eff δ'' = −N(δ, δ') with RK4), over
// log-uniform random parameters with fixed seeds, in float, double and long double.
//
// Parameter ranges: k_n ∈ [1e-6, 1e7] force/length^{3/2} (13 decades), N_c ∈ [1e-3, 1e4]
// (7 decades), particle mass m ∈ [1e-4, 1e4]. Tolerances are c·ε_T·S + (oracle error), S the
// sum of the magnitudes of the formula's terms, as in test_jkr_hooke.cpp.
#include <catch2/catch.hpp>
#include <cohesive/dmt_hertz.hpp>

#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "oracles.hpp"
#include "test_helpers.hpp"

using cohesive::dmt_hertz;
using oracle::real;

namespace {

constexpr int samples = 200;
constexpr int dynamic_samples = 48;

struct draw {
  real k, nc, m;
};

template <class T>
draw draw_parameters(oracle::random_source& r) {
  return {oracle::representable<T>(r.log_uniform(1e-6L, 1e7L)),
          oracle::representable<T>(r.log_uniform(1e-3L, 1e4L)),
          oracle::representable<T>(r.log_uniform(1e-4L, 1e4L))};
}

/// SI Eq. 1 written out: N = k δ^{3/2} − N_c + m_eff γ_n sqrt(δ) δ̇ (δ > 0).
real physics_force(real k, real nc, real gamma, real d, real rate, real m_eff) {
  return k * std::pow(d, 1.5L) - nc + m_eff * gamma * std::sqrt(d) * rate;
}
real force_scale(real k, real nc, real gamma, real d, real rate, real m_eff) {
  return k * std::pow(d, 1.5L) + nc + std::fabs(m_eff * gamma * std::sqrt(d) * rate);
}
/// U(δ) = (2/5) k δ^{5/2} − N_c δ (docs/models.md, "Hertzian-DMT").
real physics_potential(real k, real nc, real d) {
  return 2 * k * std::pow(d, 2.5L) / 5 - nc * d;
}
/// δ_eq from (N_c/k)^{2/3} written with pow (the header uses cbrt).
real physics_equilibrium(real k, real nc) { return std::pow(nc / k, 2.0L / 3.0L); }

real numerical_equilibrium(const dmt_hertz<real>& law) {
  const auto f = [&](real d) { return law.elastic_force(d); };
  const auto b = oracle::bracket_increasing(f, std::cbrt(law.adhesion() / law.stiffness()));
  return oracle::bisect(f, b.first, b.second);
}

/// Relative error of pow(x, p) evaluated in T with the exponent p rounded to T: the exponent's
/// rounding (≤ ½ ε p) costs |ln x| · ½ ε p.
template <class T>
real pow_exponent_error(real x, real p) {
  return oracle::eps<T>() * p * std::fabs(std::log(x)) / 2;
}

}  // namespace

TEMPLATE_TEST_CASE("dmt_hertz: force and elastic_force are SI Eq. 1", "[dmt_hertz]", float,
                   double, long double) {
  using T = TestType;
  oracle::random_source r(0x2b01);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real d_eq = physics_equilibrium(p.k, p.nc);
    const real gamma = oracle::representable<T>(r.log_uniform(1e-3L, 1e3L) * std::sqrt(p.k / p.m) *
                                                std::pow(d_eq, -0.25L));
    const dmt_hertz<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    const real d = oracle::representable<T>(r.log_uniform(1e-6L, 1e6L) * d_eq);
    const real rate = oracle::representable<T>((r.chance(0.5L) ? 1 : -1) *
                                               r.log_uniform(1e-3L, 1e3L) * d *
                                               std::sqrt(p.k * std::sqrt(d) / p.m));
    const real m_eff = oracle::representable<T>(p.m / 2);
    INFO("sample " << i);
    // sqrt(δ) (k δ + m_eff γ δ̇) − N_c: the elastic product carries 4 roundings, the damping
    // product 5, the final difference one more relative to S: ≤ 3 ε S; c = 4, and as much for
    // the reference when T is long double.
    const real tol = (4 * oracle::eps<T>() + 4 * oracle::eps<real>()) *
                     force_scale(p.k, p.nc, gamma, d, rate, m_eff);
    typename dmt_hertz<T>::history_type h{};
    COHESIVE_CHECK_NEAR(law.force(static_cast<T>(d), static_cast<T>(rate), static_cast<T>(m_eff), h),
                        physics_force(p.k, p.nc, gamma, d, rate, m_eff), tol);
    COHESIVE_CHECK_NEAR(law.force(static_cast<T>(d), static_cast<T>(rate), static_cast<T>(m_eff)),
                        physics_force(p.k, p.nc, gamma, d, rate, m_eff), tol);
    COHESIVE_CHECK_NEAR(law.elastic_force(static_cast<T>(d)), physics_force(p.k, p.nc, 0, d, 0, 0),
                        (4 * oracle::eps<T>() + 4 * oracle::eps<real>()) *
                            force_scale(p.k, p.nc, 0, d, 0, 0));
  }
}

TEMPLATE_TEST_CASE("dmt_hertz: force_parts splits the same force into elastic and viscous parts",
                   "[dmt_hertz]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x2b0c);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real d_eq = physics_equilibrium(p.k, p.nc);
    const real gamma = oracle::representable<T>(r.log_uniform(1e-3L, 1e3L) * std::sqrt(p.k / p.m) *
                                                std::pow(d_eq, -0.25L));
    const dmt_hertz<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    const real d = oracle::representable<T>(r.log_uniform(1e-6L, 1e6L) * d_eq);
    const real rate = oracle::representable<T>(r.uniform(-1, 1) * d * std::sqrt(p.k * std::sqrt(d) / p.m));
    const real m_eff = oracle::representable<T>(p.m / 2);
    typename dmt_hertz<T>::history_type h{};
    const cohesive::normal_force_parts<T> parts =
        law.force_parts(static_cast<T>(d), static_cast<T>(rate), static_cast<T>(m_eff), h);
    INFO("sample " << i);
    CHECK(parts.elastic == law.elastic_force(static_cast<T>(d)));
    CHECK(parts.total == parts.elastic + parts.damping);
    // force() factors sqrt(δ) out of both terms: the same value to the rounding of either form.
    const real scale = force_scale(p.k, p.nc, gamma, d, rate, m_eff);
    COHESIVE_CHECK_NEAR(parts.total,
                        law.force(static_cast<T>(d), static_cast<T>(rate), static_cast<T>(m_eff)),
                        8 * oracle::eps<T>() * scale);
    const real viscous = m_eff * gamma * std::sqrt(d) * rate;
    COHESIVE_CHECK_NEAR(parts.damping, viscous, 3 * oracle::eps<T>() * std::fabs(viscous));
  }
  typename dmt_hertz<T>::history_type h{};
  for (const T d : {T(0), T(-1), std::numeric_limits<T>::quiet_NaN()}) {
    const cohesive::normal_force_parts<T> parts = dmt_hertz<T>(T(2), T(1), T(1)).force_parts(d, T(1), T(1), h);
    CHECK(parts.total == T(0));
    CHECK(parts.elastic == T(0));
    CHECK(parts.damping == T(0));
  }
}

TEMPLATE_TEST_CASE("dmt_hertz: no contact at overlap <= 0 or NaN; the adhesion switches on at "
                   "first touch", "[dmt_hertz]", float, double, long double) {
  using T = TestType;
  const dmt_hertz<T> law(T(3), T(2), T(1));
  for (const T d : {T(0), -T(0), T(-1e-30), T(-1), -std::numeric_limits<T>::infinity(),
                    std::numeric_limits<T>::quiet_NaN()}) {
    typename dmt_hertz<T>::history_type h{};
    INFO("overlap " << static_cast<long double>(d));
    CHECK(law.force(d, T(5), T(1), h) == T(0));
    CHECK(law.force(d, T(-5), T(1)) == T(0));
    CHECK(law.elastic_force(d) == T(0));
    CHECK(law.separation_work(d) == T(0));
  }
  // At the smallest positive overlap the full tension N_c acts (the force jumps from 0).
  const T tiny = std::numeric_limits<T>::denorm_min();
  COHESIVE_CHECK_NEAR(law.elastic_force(tiny), -2, 4 * oracle::eps<T>());
  static_assert(std::is_empty<typename dmt_hertz<T>::history_type>::value, "");
  static_assert(std::is_trivially_copyable<typename dmt_hertz<T>::history_type>::value, "");
  static_assert(std::is_same<typename dmt_hertz<T>::scalar_type, T>::value, "");
  static_assert(noexcept(law.force(T(1), T(1), T(1))), "kernels never throw");
}

TEMPLATE_TEST_CASE("dmt_hertz: equilibrium_overlap is the root of elastic_force", "[dmt_hertz]",
                   float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x2b02);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const dmt_hertz<T> law(static_cast<T>(p.k), static_cast<T>(p.nc));
    const real root = numerical_equilibrium(dmt_hertz<real>(p.k, p.nc));
    INFO("sample " << i);
    // cbrt(N_c/k)²: a division (½ ε, a third of it after the root), the cube root, a square
    // (½ ε) that doubles the root's error. glibc's cbrt is not correctly rounded: measured over
    // 1e7 arguments it errs by up to 3.35 ulp in double (0.97 in float), so 2·3.35 + 1 ≈ 8 ε.
    // The bisection's limit: force error 4 ε_ld · 2 N_c over the slope (3/2) N_c/δ_eq.
    COHESIVE_CHECK_NEAR(law.equilibrium_overlap(), root,
                        (8 * oracle::eps<T>() + 8 * oracle::eps<real>()) * root);
    COHESIVE_CHECK_NEAR(root, physics_equilibrium(p.k, p.nc), 16 * oracle::eps<real>() * root);
  }
}

TEMPLATE_TEST_CASE("dmt_hertz: the largest tension is N_c, approached as δ → 0+", "[dmt_hertz]",
                   float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x2b03);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const dmt_hertz<T> law(static_cast<T>(p.k), static_cast<T>(p.nc));
    const dmt_hertz<real> ref(p.k, p.nc);
    const real root = numerical_equilibrium(ref);
    const real at = oracle::golden_section_minimum([&](real d) { return ref.elastic_force(d); },
                                                   0, root);
    INFO("sample " << i);
    // The minimiser runs into the left end: the force increases monotonically from −N_c.
    CHECK(at < 1e-6L * root);
    COHESIVE_CHECK_NEAR(law.pull_off_force(), -ref.elastic_force(at),
                        1e-8L * p.nc);  // k at^{3/2} ≤ 1e-9 N_c there
    CHECK(law.pull_off_overlap() == T(0));
    const real a = r.uniform() * 2 * root;
    const real b = a + r.uniform() * root;
    CHECK(ref.elastic_force(a) <= ref.elastic_force(b));
    CHECK(law.elastic_force(static_cast<T>(a)) >= -static_cast<T>(p.nc));
  }
}

TEMPLATE_TEST_CASE("dmt_hertz: separation_work and well_depth are integrals of elastic_force",
                   "[dmt_hertz]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x2b04);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const dmt_hertz<T> law(static_cast<T>(p.k), static_cast<T>(p.nc));
    const dmt_hertz<real> ref(p.k, p.nc);
    const auto f = [&](real d) { return -ref.elastic_force(d); };
    const real d = oracle::representable<T>(r.log_uniform(1e-4L, 1e4L) *
                                            physics_equilibrium(p.k, p.nc));
    const oracle::integral w = oracle::integrate(f, 0, d);
    // δ (N_c − (2/5) k δ^{3/2}): terms N_c δ and (2/5) k δ^{5/2}; about 6 roundings in T.
    const real scale = p.nc * d + 2 * p.k * std::pow(d, 2.5L) / 5;
    INFO("sample " << i << ", overlap " << d);
    COHESIVE_CHECK_NEAR(law.separation_work(static_cast<T>(d)), w.value,
                        (4 * oracle::eps<T>() + 128 * oracle::eps<real>()) * scale);
    const real root = numerical_equilibrium(ref);
    const oracle::integral well = oracle::integrate(f, 0, root);
    // (3/5) N_c δ_eq: the constant, two products and δ_eq's 2 ε.
    COHESIVE_CHECK_NEAR(law.well_depth(), well.value,
                        (5 * oracle::eps<T>() + 128 * oracle::eps<real>()) * p.nc * root);
    COHESIVE_CHECK_NEAR(law.well_depth(), -physics_potential(p.k, p.nc, root),
                        (5 * oracle::eps<T>() + 16 * oracle::eps<real>()) * p.nc * root);
    COHESIVE_CHECK_NEAR(law.separation_work(law.equilibrium_overlap()), law.well_depth(),
                        8 * oracle::eps<T>() * p.nc * root);
  }
}

TEMPLATE_TEST_CASE("dmt_hertz: linearised_frequency and quality_factor match small oscillations "
                   "integrated about δ_eq", "[dmt_hertz][dynamics]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x2b05);
  for (int i = 0; i < dynamic_samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real q_wanted = r.log_uniform(1, 300);
    const real d_eq = physics_equilibrium(p.k, p.nc);
    // SI 1: Q = sqrt(3) k^{2/3} / (γ m^{1/2} N_c^{1/6}), solved for γ here.
    const real gamma = oracle::representable<T>(std::sqrt(3.0L) * std::pow(p.k, 2.0L / 3.0L) /
                                                (q_wanted * std::sqrt(p.m) *
                                                 std::pow(p.nc, 1.0L / 6.0L)));
    const dmt_hertz<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    const dmt_hertz<real> ref(p.k, p.nc, gamma);
    const real m_eff = p.m / 2;
    const real centre = numerical_equilibrium(ref);
    const real kappa =
        (ref.elastic_force(centre * (1 + 1e-6L)) - ref.elastic_force(centre * (1 - 1e-6L))) /
        (2e-6L * centre);
    const real period = 2 * cohesive::detail::pi<real>() * std::sqrt(m_eff / kappa);
    const real dt = period / 800;
    const real rate = gamma * std::sqrt(centre);  // a step-size scale only
    const real t_end = std::min(40 * period, 14 / rate);
    const auto accel = [&](real x, real v) { return -ref.force(centre + x, v, m_eff) / m_eff; };
    // Amplitude 1e-8 δ_eq: the nonlinearity's bias is proportional to it (see test_jkr_hooke).
    oracle::phase s{1e-8L * centre, 0};
    std::vector<real> x;
    for (long n = 0; static_cast<real>(n) * dt < t_end; ++n) {
      if (n % 50 == 0) x.push_back(s.x);
      s = oracle::rk4_step(accel, s, dt);
    }
    const oracle::oscillation_fit fit = oracle::fit_linear_oscillation(x, 50 * dt);
    INFO("sample " << i << ", Q " << q_wanted << ", δ_eq " << d_eq);
    // In T, δ_eq^{1/2} and the pow with exponents 2/3 and 1/6 rounded to T.
    const real tol = 8 * oracle::eps<T>() + pow_exponent_error<T>(p.k, 2.0L / 3.0L) +
                     pow_exponent_error<T>(p.nc, 1.0L / 6.0L) + 2e-8L;
    COHESIVE_CHECK_NEAR(static_cast<real>(law.linearised_frequency(static_cast<T>(p.m))) / fit.natural_frequency, 1,
                        8 * oracle::eps<T>() + 2e-8L);
    // The linearised dashpot rate is γ_n δ_eq^{1/2} (the damping force is m_eff γ_n sqrt(δ) δ̇).
    COHESIVE_CHECK_NEAR(fit.decay_rate / (gamma * std::sqrt(centre)), 1, 2e-8L);
    COHESIVE_CHECK_NEAR(static_cast<real>(law.quality_factor(static_cast<T>(p.m))) /
                            (fit.natural_frequency / fit.decay_rate),
                        1, tol);
  }
}

TEMPLATE_TEST_CASE("dmt_hertz: from_quality_factor and damping_for_quality_factor invert "
                   "quality_factor (SI 1)", "[dmt_hertz]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x2b06);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real q = oracle::representable<T>(r.log_uniform(1e-2L, 1e4L));
    const dmt_hertz<T> law = dmt_hertz<T>::from_quality_factor(
        static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(q), static_cast<T>(p.m));
    const real gamma = std::sqrt(3.0L) * std::pow(p.k, 2.0L / 3.0L) /
                       (q * std::sqrt(p.m) * std::pow(p.nc, 1.0L / 6.0L));
    INFO("sample " << i);
    // Two pows (each ≤ 1 ulp plus its exponent's rounding), three roundings more.
    const real tol = 5 * oracle::eps<T>() + pow_exponent_error<T>(p.k, 2.0L / 3.0L) +
                     pow_exponent_error<T>(p.nc, 1.0L / 6.0L);
    COHESIVE_CHECK_NEAR(law.damping(), gamma, tol * gamma);
    // Q back: the same pows cancel in ratio up to rounding: 8 ε.
    COHESIVE_CHECK_NEAR(law.quality_factor(static_cast<T>(p.m)), q, 8 * oracle::eps<T>() * q);
    COHESIVE_CHECK_NEAR(law.damping_for_quality_factor(static_cast<T>(q), static_cast<T>(p.m)),
                        law.damping(), 2 * oracle::eps<T>() * static_cast<real>(law.damping()));
  }
  const dmt_hertz<T> undamped =
      dmt_hertz<T>::from_quality_factor(T(2), T(1), std::numeric_limits<T>::infinity(), T(1));
  CHECK(undamped.damping() == T(0));
  CHECK(undamped.quality_factor(T(1)) == std::numeric_limits<T>::infinity());
  // Without adhesion there is no frequency about δ_eq = 0: Q is +∞ whatever γ_n.
  CHECK(dmt_hertz<T>(T(2), T(0), T(1)).quality_factor(T(1)) == std::numeric_limits<T>::infinity());
}

TEMPLATE_TEST_CASE("dmt_hertz: max_overlap solves ½ m_eff v² = U(δ)", "[dmt_hertz]", float,
                   double, long double) {
  using T = TestType;
  oracle::random_source r(0x2b07);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const bool adhesive = i % 5 != 0;
    const real nc = adhesive ? p.nc : 0;
    const dmt_hertz<T> law(static_cast<T>(p.k), static_cast<T>(nc));
    const real d_scale = adhesive ? physics_equilibrium(p.k, nc) : 1;
    const real v = (adhesive && i % 7 == 0)
                       ? 0
                       : oracle::representable<T>(r.log_uniform(1e-3L, 1e3L) *
                                                  std::sqrt(p.k * std::pow(d_scale, 2.5L) / p.m));
    const real kinetic = p.m * v * v / 4;
    const auto g = [&](real d) { return physics_potential(p.k, nc, d) - kinetic; };
    real hi = d_scale;
    while (!(g(hi) > 0)) hi *= 2;
    real lo = d_scale;
    while (g(lo) > 0 && lo > d_scale * 1e-30L) lo /= 2;
    if (adhesive) lo = std::max(lo, physics_equilibrium(p.k, nc));  // beyond the well
    const real root = oracle::bisect(g, lo, hi);
    const real cond = (2 * p.k * std::pow(root, 2.5L) / 5 + nc * root + kinetic) /
                      (root * (p.k * std::pow(root, 1.5L) - nc));
    INFO("sample " << i << ", v " << v << ", cond " << cond);
    COHESIVE_CHECK_NEAR(law.max_overlap(static_cast<T>(p.m), static_cast<T>(v)), root,
                        (8 * oracle::eps<T>() + 16 * oracle::eps<real>()) * cond * root);
    if (v == 0) {  // the overshoot of a pair falling into the well from rest: (5/2)^{2/3} δ_eq
      COHESIVE_CHECK_NEAR(root, std::pow(2.5L, 2.0L / 3.0L) * physics_equilibrium(p.k, nc),
                          64 * oracle::eps<real>() * root);
    }
  }
}

TEMPLATE_TEST_CASE("dmt_hertz: max_overlap and contact_time match integrated collisions",
                   "[dmt_hertz][dynamics]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x2b08);
  for (int i = 0; i < dynamic_samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real m_eff = p.m / 2;
    const real v = oracle::representable<T>(r.log_uniform(1e-3L, 1e3L));
    const dmt_hertz<T> law(static_cast<T>(p.k), static_cast<T>(p.nc));
    // Time scale of a Hertz contact from dimensional analysis: (m_eff² / (k² v))^{1/5}.
    const real t_scale = std::pow(m_eff * m_eff / (p.k * p.k * v), 0.2L);
    INFO("sample " << i);
    {  // Pure Hertz (N_c = 0, undamped): the duration of the contact.
      const dmt_hertz<real> hertz(p.k, 0);
      const auto accel = [&](real x, real rate) { return -hertz.force(x, rate, m_eff) / m_eff; };
      const oracle::collision_measurement c =
          oracle::collide(accel, [](const oracle::phase&) {}, v, t_scale / 4000, 100 * t_scale);
      REQUIRE(c.separated);
      const real predicted = static_cast<real>(law.contact_time(static_cast<T>(p.m),
                                                                static_cast<T>(v)));
      // tgamma (≤ 2 ulp each), pow(·, 2/5) with its exponent's rounding, a few products; RK4
      // with the δ^{1/2} singularity of the stiffness at both ends: measured 1e-10, allowed 1e-9.
      const real x = 5 * (p.m * v * v / 4) / (2 * p.k);
      COHESIVE_CHECK_NEAR(predicted, c.contact_time,
                          (12 * oracle::eps<T>() + pow_exponent_error<T>(x, 0.4L) + 1e-9L) *
                              c.contact_time);
      COHESIVE_CHECK_NEAR(hertz.max_overlap(p.m, v), c.max_overlap, 1e-9L * c.max_overlap);
      // t_c = (4/5) B(2/5, 1/2) δ_max / v ≈ 2.9432 δ_max / v, B from long double tgamma.
      const real beta = std::tgamma(0.4L) * std::sqrt(cohesive::detail::pi<real>()) /
                        std::tgamma(0.9L);
      COHESIVE_CHECK_NEAR(c.contact_time * v / c.max_overlap, 0.8L * beta, 2e-9L);
    }
    {  // With adhesion: undamped, the depth is exact; damped, it is an upper bound.
      for (const bool damped : {false, true}) {
        const real gamma =
            damped ? r.log_uniform(1e-2L, 1) * std::sqrt(p.k / p.m) * std::pow(p.nc / p.k, -1.0L / 6)
                   : 0;
        const dmt_hertz<real> ref(p.k, p.nc, gamma);
        // The force is evaluated at max(x, tiny): the tension N_c acts from the first touch,
        // and the RK4 stage at x = 0 must see it (at x ≤ 0 the law, correctly, gives 0).
        const auto accel = [&](real x, real rate) {
          return -ref.force(std::max(x, std::numeric_limits<real>::min()), rate, m_eff) / m_eff;
        };
        // The faster of the Hertz time and the well's time sqrt(m_eff δ_eq / N_c) sets the
        // step; the deepest point comes after about the faster one.
        const real t_well = std::sqrt(m_eff * physics_equilibrium(p.k, p.nc) / p.nc);
        const oracle::collision_measurement c =
            oracle::collide(accel, [](const oracle::phase&) {}, v, std::min(t_scale, t_well) / 4000,
                            1000 * std::max(t_scale, t_well), true);
        const real predicted =
            static_cast<real>(law.max_overlap(static_cast<T>(p.m), static_cast<T>(v)));
        INFO((damped ? "damped" : "undamped"));
        if (damped)
          CHECK(c.max_overlap <= predicted * (1 + 1e-9L));
        else
          COHESIVE_CHECK_NEAR(c.max_overlap, predicted, (1e-9L + 16 * oracle::eps<T>()) * predicted);
      }
    }
  }
}

TEMPLATE_TEST_CASE("dmt_hertz: stiffness_at and recommended_time_step follow their stated rule",
                   "[dmt_hertz]", float, double, long double) {
  using T = TestType;
  oracle::random_source r(0x2b09);
  for (int i = 0; i < samples; ++i) {
    const draw p = draw_parameters<T>(r);
    const real d_eq = physics_equilibrium(p.k, p.nc);
    const real gamma = i % 4 == 0 ? 0
                                  : oracle::representable<T>(r.log_uniform(1e-3L, 1e3L) *
                                                             std::sqrt(p.k / p.m) *
                                                             std::pow(d_eq, -0.25L));
    const dmt_hertz<T> law(static_cast<T>(p.k), static_cast<T>(p.nc), static_cast<T>(gamma));
    const dmt_hertz<real> ref(p.k, p.nc);
    INFO("sample " << i);
    // stiffness_at against a central difference of the long double force (h = 1e-6 δ: the
    // truncation error is (h/δ)²/16 relative, the rounding ε_ld N_c/(h k δ^{1/2})).
    const real d = r.log_uniform(1e-3L, 1e3L) * d_eq;
    const real h = 1e-6L * d;
    const real slope = (ref.elastic_force(d + h) - ref.elastic_force(d - h)) / (2 * h);
    COHESIVE_CHECK_NEAR(law.stiffness_at(static_cast<T>(d)), slope,
                        (4 * oracle::eps<T>() + 1e-11L) * slope + 1e-11L * p.nc / d);
    // δ* = the undamped depth at the characteristic speed, from the energy balance.
    const real v = i % 3 == 0 ? 0
                              : oracle::representable<T>(r.log_uniform(1e-2L, 1e2L) *
                                                         std::sqrt(p.nc * d_eq / p.m));
    const real kinetic = p.m * v * v / 4;
    const auto g = [&](real x) { return physics_potential(p.k, p.nc, x) - kinetic; };
    real hi = d_eq;
    while (!(g(hi) > 0)) hi *= 2;
    const real depth = oracle::bisect(g, d_eq, hi);
    // docs/models.md: dt = min(t_el/N, 0.1/γ_rate), t_el = π sqrt(m_eff/k(δ*)),
    // k(δ*) = (3/2) k_n sqrt(δ*), γ_rate = γ_n sqrt(δ*).
    const real k_max = 1.5L * p.k * std::sqrt(depth);
    // N: the law's steps per elastic half period, a policy constant of the header (chosen by
    // the velocity-Verlet study of docs/collision.md); the rule around it is what is checked.
    const real n_steps = static_cast<real>(dmt_hertz<T>::steps_per_half_period);
    REQUIRE(n_steps >= 50);
    const real t_el = cohesive::detail::pi<real>() * std::sqrt(p.m / 2 / k_max);
    const real expected =
        gamma > 0 ? std::min(t_el / n_steps, 0.1L / (gamma * std::sqrt(depth))) : t_el / n_steps;
    const real cond = (2 * p.k * std::pow(depth, 2.5L) / 5 + p.nc * depth + kinetic) /
                      (depth * (p.k * std::pow(depth, 1.5L) - p.nc));
    // dt ∝ δ*^{-1/4} or δ*^{-1/2}: half the depth's relative error, plus ~6 roundings.
    COHESIVE_CHECK_NEAR(law.recommended_time_step(static_cast<T>(p.m), static_cast<T>(v)),
                        expected, (6 * oracle::eps<T>() + 4 * oracle::eps<T>() * cond) * expected);
  }
}

// ---- precision ----------------------------------------------------------------------------

TEST_CASE("dmt_hertz: float agrees with double to the rounding the formula allows",
          "[dmt_hertz][precision]") {
  oracle::random_source r(0x2b0a);
  real worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const draw p = draw_parameters<float>(r);
    const real d_eq = physics_equilibrium(p.k, p.nc);
    const real gamma = oracle::representable<float>(r.log_uniform(1e-3L, 1e3L) *
                                                    std::sqrt(p.k / p.m) * std::pow(d_eq, -0.25L));
    const dmt_hertz<float> f(static_cast<float>(p.k), static_cast<float>(p.nc),
                             static_cast<float>(gamma));
    const dmt_hertz<double> d(static_cast<double>(p.k), static_cast<double>(p.nc),
                              static_cast<double>(gamma));
    const float delta = static_cast<float>(r.log_uniform(1e-6L, 1e6L) * d_eq);
    const float rate = static_cast<float>((r.chance(0.5L) ? 1 : -1) * r.log_uniform(1e-3L, 1e3L) *
                                          static_cast<real>(delta) *
                                          std::sqrt(p.k * std::sqrt(static_cast<real>(delta)) / p.m));
    const float m_eff = static_cast<float>(p.m / 2);
    const real nf = static_cast<real>(f.force(delta, rate, m_eff));
    const real nd = static_cast<real>(
        d.force(static_cast<double>(delta), static_cast<double>(rate), static_cast<double>(m_eff)));
    // |N_f − N_d| <= 4 ε_f S + 4 ε_d S with S = k δ^{3/2} + N_c + |m_eff γ sqrt(δ) δ̇| (the
    // kernel's rounding count, above). Near δ_eq the difference k δ^{3/2} − N_c cancels, so
    // the error is bounded relative to S, not to N.
    const real s = force_scale(p.k, p.nc, gamma, static_cast<real>(delta), static_cast<real>(rate),
                               static_cast<real>(m_eff));
    INFO("sample " << i);
    COHESIVE_CHECK_NEAR(nf, nd, (4 * oracle::eps<float>() + 4 * oracle::eps<double>()) * s);
    worst = std::max(worst, std::fabs(nf - nd) / (oracle::eps<float>() * s));
  }
  INFO("largest |N_f − N_d| / (ε_f S) " << worst);
  CHECK(worst <= 4);
}

TEMPLATE_TEST_CASE("dmt_hertz: finite input gives finite, accurate output far from δ_eq",
                   "[dmt_hertz][precision]", float, double, long double) {
  using T = TestType;
  // δ = 1e±300 δ_eq (double, long double) or 1e±30 δ_eq (float). At 1e300 δ_eq the force
  // is 1e450 N_c, so there N_c is drawn from [1e-300, 1e-150] (float: 1e45 N_c, N_c from
  // [1e-37, 1e-8]) for the true force to be representable; at 1e-300 δ_eq it is ≈ −N_c and
  // N_c keeps its usual range. Cases still outside T's range are skipped and counted.
  const bool is_float = std::is_same<T, float>::value;
  const real factor = is_float ? 1e30L : 1e300L;
  oracle::random_source r(0x2b0b);
  int checked_small = 0, checked_large = 0;
  for (int i = 0; i < samples; ++i) {
    for (const real rel : {1 / factor, factor}) {
      const real k = oracle::representable<T>(r.log_uniform(1e-6L, 1e7L));
      const real nc = oracle::representable<T>(
          rel < 1 ? r.log_uniform(1e-3L, 1e4L)
                  : (is_float ? r.log_uniform(1e-37L, 1e-8L) : r.log_uniform(1e-300L, 1e-150L)));
      const real m = oracle::representable<T>(r.log_uniform(1e-4L, 1e4L));
      const real d_eq = physics_equilibrium(k, nc);
      const real gamma = oracle::representable<T>(std::sqrt(k / m) * std::pow(d_eq, -0.25L));
      const dmt_hertz<T> law(static_cast<T>(k), static_cast<T>(nc), static_cast<T>(gamma));
      const real d = oracle::representable<T>(rel * d_eq);
      const real m_eff = oracle::representable<T>(m / 2);
      // A rate making the dashpot term m_eff γ sqrt(δ) δ̇ as large as the elastic one.
      const real rate = oracle::representable<T>(std::sqrt(k / m) * std::pow(d_eq, 0.25L) * d);
      const real s = force_scale(k, nc, gamma, d, rate, m_eff);
      const real lo = static_cast<real>(std::numeric_limits<T>::min());
      const real hi = static_cast<real>(std::numeric_limits<T>::max());
      if (!(d > 0 && d <= hi && rate <= hi && s >= lo && s <= hi)) continue;
      (rel < 1 ? checked_small : checked_large)++;
      const T n = law.force(static_cast<T>(d), static_cast<T>(rate), static_cast<T>(m_eff));
      INFO("sample " << i << ", δ/δ_eq " << rel);
      CHECK(std::isfinite(n));
      COHESIVE_CHECK_NEAR(n, physics_force(k, nc, gamma, d, rate, m_eff),
                          (4 * oracle::eps<T>() + 4 * oracle::eps<real>()) * s);
      CHECK(std::isfinite(law.elastic_force(static_cast<T>(d))));
      if (nc * d + k * std::pow(d, 2.5L) <= hi)
        CHECK(std::isfinite(law.separation_work(static_cast<T>(d))));
    }
  }
  CHECK(checked_small >= samples * 9 / 10);
  CHECK(checked_large >= samples * 9 / 10);
}
