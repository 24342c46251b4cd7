// Unit tests of cohesive::jkr (docs/models.md, "Full JKR"): the inversion a(δ) against the JKR
// relation δ(a) written in the dimensional variables, the landmarks of the reduced curve, the
// history (forms at δ > 0, held down to the detachment overlap, reset beyond), validation, the
// damping, and the undamped sticking velocity of `critical_velocity` against energy
// conservation with the separation work integrated independently (Simpson in a, in long double,
// from the dimensional formulas).
//
// Tolerances: a backward error is measured relative to the scale S of the terms of the formula
// (the magnitude the rounding errors are relative to) in units of ε_T; a y rounded to T already
// gives 3y⁴ an error of 2ε_T relative, so 8 ε_T S allows the Newton step's own roundings and
// those of a_c, δ_c (each a few roundings).
#include <catch2/catch.hpp>
#include <cohesive/batch.hpp>
#include <cohesive/collision.hpp>
#include <cohesive/detail/lanes.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/pair_law.hpp>
#include <cohesive/pairs.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using cohesive::jkr;
using cohesive::jkr_detachment;

namespace {

using real = long double;

const real pi_l = 3.141592653589793238462643383279502884L;

/// A value of the law's type in the oracle's precision (an explicit widening).
template <class X>
real L(X x) {
  return static_cast<real>(x);
}

template <class T>
typename jkr<T>::history_type formed() {
  typename jkr<T>::history_type h;
  h.formed = T(1);
  return h;
}

template <class T>
jkr<T> make(T e, T r, T g, jkr_detachment rule = jkr_detachment::force_minimum, T eta = T(0)) {
  typename jkr<T>::params p{e, r, g, eta, rule};
  return jkr<T>(p);
}

// −∫ F dδ from a_lo to a_hi along a, with δ(a) = a²/R − 2 sqrt(πγa/E) and
// F(a) = 4Ea³/(3R) − 4 sqrt(πγEa³) (JKR, γ per surface), composite Simpson in s = sqrt(a) (the
// integrand in s is a polynomial of degree 9: Simpson's error ~ h⁴, 4000 panels give < 1e-14).
real work_by_quadrature(real e, real r, real g, real a_lo, real a_hi) {
  const auto integrand = [&](real s) {
    const real a = s * s;
    const real f = 4 * e * a * a * a / (3 * r) - 4 * std::sqrt(pi_l * g * e * a * a * a);
    const real ddelta_da = 2 * a / r - std::sqrt(pi_l * g / (e * a));
    return -f * ddelta_da * 2 * s;  // da = 2 s ds
  };
  const int n = 4000;
  const real lo = std::sqrt(a_lo), hi = std::sqrt(a_hi), h = (hi - lo) / n;
  real sum = integrand(lo) + integrand(hi);
  for (int i = 1; i < n; ++i) sum += integrand(lo + i * h) * (i % 2 ? 4 : 2);
  return sum * h / 3;
}

}  // namespace

TEMPLATE_TEST_CASE("jkr: the reduced root solves 3y^4 - 4y = delta to rounding", "[jkr]", float,
                   double) {
  using T = TestType;
  const real eps = L(std::numeric_limits<T>::epsilon());
  const T lower = -std::cbrt(T(9));  // −3^{2/3}
  std::mt19937_64 rng(20260001);
  std::uniform_real_distribution<double> decade(-12.0, 12.0), unit(0.0, 1.0);
  real worst = 0;
  for (int i = 0; i < 100000; ++i) {
    T d;
    if (i % 3 == 0) d = T(lower * T(unit(rng)));                  // the tensile branch
    else if (i % 3 == 1) d = T(std::pow(10.0, decade(rng)));       // compressive, log-uniform
    else d = T(-std::pow(10.0, decade(rng) / 2 - 6.0));            // near first touch, δ < 0
    if (!(d > lower)) continue;
    const real y = L(jkr<T>::reduced_root(d));
    REQUIRE(y >= real(1) / std::cbrt(real(3)) * (1 - 2 * eps));
    const real residual = 3 * y * y * y * y - 4 * y - real(d);
    const real scale = 3 * y * y * y * y + 4 * y;
    worst = std::max(worst, std::fabs(residual) / (eps * scale));
  }
  INFO("worst backward error " << worst << " eps");
  CHECK(worst < 8);
  // The ends of the domain and beyond.
  const real y_min = real(jkr<T>::reduced_root(lower));
  CHECK(std::fabs(y_min - 1 / std::cbrt(real(3))) < 2 * eps);
  CHECK(jkr<T>::reduced_root(T(-10)) == jkr<T>::reduced_root(lower));
  CHECK(jkr<T>::reduced_root(std::numeric_limits<T>::quiet_NaN()) == jkr<T>::reduced_root(lower));
  CHECK(std::isinf(jkr<T>::reduced_root(std::numeric_limits<T>::infinity())));
  const real y_big = L(jkr<T>::reduced_root(std::numeric_limits<T>::max()));
  CHECK(std::fabs(3 * y_big * y_big * y_big * y_big / L(std::numeric_limits<T>::max()) - 1) <
        8 * eps);
}

TEMPLATE_TEST_CASE("jkr: contact_radius inverts delta(a) over the range, in extreme units",
                   "[jkr]", float, double) {
  using T = TestType;
  const real eps = L(std::numeric_limits<T>::epsilon());
  struct units {
    T e, r, g;
  };
  // µm powder in SI (E* 1e10 Pa, R* 1e-6 m, γ 0.1 J/m²), cm grains, and d = 1 units.
  const units cases[] = {{T(1e10), T(1e-6), T(0.1)}, {T(7e10), T(5e-3), T(0.05)},
                         {T(1), T(1), T(1)}, {T(1e3), T(1), T(1e-2)}};
  std::mt19937_64 rng(20260002);
  std::uniform_real_distribution<double> decade(-6.0, 12.0), unit(0.0, 1.0);
  for (const units& u : cases) {
    const auto law = make<T>(u.e, u.r, u.g, jkr_detachment::displacement_limit);
    const real dc = L(law.critical_overlap());
    REQUIRE(std::isfinite(dc));
    REQUIRE(dc > 0);
    real worst = 0;
    for (int i = 0; i < 20000; ++i) {
      const T d = i % 2 ? T(dc * L(std::pow(10.0, decade(rng))))
                        : T(L(law.detachment_overlap()) * L(unit(rng)));
      const real a = L(law.contact_radius(d));
      const real first = a * a / L(u.r);
      const real second = 2 * std::sqrt(pi_l * L(u.g) * a / L(u.e));
      worst = std::max(worst, std::fabs(first - second - real(d)) / (eps * (first + second)));
    }
    INFO("E* = " << u.e << ", R* = " << u.r << ", gamma = " << u.g << ": worst " << worst << " eps");
    CHECK(worst < 16);  // 8 for the root, plus the roundings of a_c, δ_c and δ/δ_c
  }
}

TEMPLATE_TEST_CASE("jkr: landmarks of the force curve", "[jkr]", float, double) {
  using T = TestType;
  const real eps = L(std::numeric_limits<T>::epsilon());
  for (const auto& e : {std::make_tuple(T(1e10), T(1e-6), T(0.1)), std::make_tuple(T(1), T(1), T(1))}) {
    const T E = std::get<0>(e), R = std::get<1>(e), g = std::get<2>(e);
    const auto fm = make<T>(E, R, g, jkr_detachment::force_minimum);
    const auto dl = make<T>(E, R, g, jkr_detachment::displacement_limit);
    const real fc = L(fm.pull_off_force()), dc = L(fm.critical_overlap());
    CHECK(std::fabs(fc / (3 * pi_l * L(g) * L(R)) - 1) < 4 * eps);
    CHECK(std::fabs(real(fm.critical_contact_radius()) /
                        std::cbrt(9 * pi_l * L(g) * L(R) * L(R) / (4 * L(E))) - 1) < 8 * eps);
    CHECK(std::fabs(dc / (L(fm.critical_contact_radius()) * L(fm.critical_contact_radius()) / (3 * L(R))) - 1) <
          8 * eps);
    CHECK(fm.adhesion() == fm.pull_off_force());
    // First touch (formed, δ = 0): −(8/9) F_c; just inside a fresh contact the same.
    CHECK(std::fabs(L(fm.elastic_force(T(0), formed<T>())) / fc + real(8) / 9) < 16 * eps);
    typename jkr<T>::history_type fresh{};
    const T tiny = T(dc * 1e-3L);
    CHECK(std::fabs(L(fm.force(tiny, T(0), T(1), fresh)) / fc + real(8) / 9) < 2e-3L);  // slope 0.2 F_c/δ_c
    // Equilibrium overlap 4^{2/3} δ_c: zero force (relative to the two terms, 2 F_c each... F_c scale).
    CHECK(std::fabs(real(fm.equilibrium_overlap()) / (std::cbrt(real(16)) * dc) - 1) < 4 * eps);
    CHECK(std::fabs(L(fm.elastic_force(fm.equilibrium_overlap(), formed<T>())) / fc) < 32 * eps);
    // Force minimum −F_c at −δ_c (held there by the displacement rule; the force-minimum rule
    // lets go at exactly −δ_c, so just above it the force is −F_c to second order).
    CHECK(std::fabs(L(dl.elastic_force(T(-dc), formed<T>())) / fc + 1) < 32 * eps);
    const T above = std::nextafter(fm.detachment_overlap(), T(0));
    CHECK(std::fabs(L(fm.elastic_force(above, formed<T>())) / fc + 1) < 32 * eps);
    CHECK(fm.elastic_force(fm.detachment_overlap(), formed<T>()) == T(0));
    // The minimum is a minimum: the force is above −F_c on both sides.
    CHECK(dl.elastic_force(T(-0.9L * dc), formed<T>()) > dl.elastic_force(T(-dc), formed<T>()));
    CHECK(dl.elastic_force(T(-1.1L * dc), formed<T>()) > dl.elastic_force(T(-dc), formed<T>()));
    // The end of the stable branch −3^{2/3} δ_c: −(5/9) F_c; y there has a square-root
    // sensitivity to δ, so one ulp above it moves N by ~2 sqrt(ε) F_c.
    CHECK(std::fabs(real(dl.detachment_overlap()) / (-std::cbrt(real(9)) * dc) - 1) < 4 * eps);
    CHECK(std::fabs(real(fm.detachment_overlap()) / (-dc) - 1) < 4 * eps);
    CHECK(fm.interaction_range() == -fm.detachment_overlap());
    const T end_above = std::nextafter(dl.detachment_overlap(), T(0));
    CHECK(std::fabs(L(dl.elastic_force(end_above, formed<T>())) / fc + real(5) / 9) <
          8 * std::sqrt(eps));
    const real y_end = L(jkr<T>::reduced_root(-std::cbrt(T(9))));
    CHECK(std::fabs(y_end * y_end * y_end * (y_end * y_end * y_end - 2) + real(5) / 9) < 16 * eps);
    // dδ/da = 0 there: the slope dN/dδ grows without bound as δ approaches the branch end.
    // (δ − δ_end ∝ (y − y_end)², so dN/dδ ∝ (δ − δ_end)^{−1/2}: ten times closer, sqrt(10)
    // times steeper.)
    const T k3 = dl.stiffness_at(T(0.999L * real(dl.detachment_overlap())));
    const T k4 = dl.stiffness_at(T(0.9999L * real(dl.detachment_overlap())));
    CHECK(k3 < T(0));
    CHECK(k4 / k3 > T(2.9));
    CHECK(k4 / k3 < T(3.4));
    CHECK(fm.stiffness_at(fm.equilibrium_overlap()) > T(0));
  }
}

TEMPLATE_TEST_CASE("jkr: the contact forms at touch, is held to the detachment overlap, resets",
                   "[jkr]", float, double) {
  using T = TestType;
  for (const auto rule : {jkr_detachment::force_minimum, jkr_detachment::displacement_limit}) {
    const auto law = make<T>(T(1e10), T(1e-6), T(0.1), rule);
    const T dc = law.critical_overlap(), det = law.detachment_overlap();
    typename jkr<T>::history_type h{};
    // Not formed: nothing at δ ≤ 0 (within the range too), the history stays empty.
    CHECK_FALSE(law.engaged(T(0), h));
    CHECK(law.force(T(-0.5) * dc, T(0), T(1), h) == T(0));
    CHECK(h.formed == T(0));
    CHECK(law.force(T(0), T(0), T(1), h) == T(0));
    CHECK(h.formed == T(0));
    CHECK(law.separation_work(T(-0.5) * dc, h) == T(0));
    // Forms at δ > 0.
    CHECK(law.force(T(2) * dc, T(0), T(1), h) < T(0));  // below the equilibrium 4^{2/3} δ_c
    CHECK(h.formed == T(1));
    CHECK(law.force(T(10) * dc, T(0), T(1), h) > T(0));
    CHECK(h.formed == T(1));
    // Held below touch, down to the detachment overlap.
    CHECK(law.engaged(T(-0.5) * dc, h));
    const T held = law.force(T(-0.5) * dc, T(0), T(1), h);
    CHECK(held < T(0));
    CHECK(h.formed == T(1));
    const T near_end = T(0.99) * det;
    CHECK(law.force(near_end, T(0), T(1), h) < T(0));
    CHECK(h.formed == T(1));
    CHECK(law.separation_work(near_end, h) > T(0));
    // Breaks beyond (and at) it, and resets.
    CHECK(law.force(det, T(0), T(1), h) == T(0));
    CHECK(h.formed == T(0));
    // Does not re-form at δ < 0.
    CHECK(law.force(T(-0.5) * dc, T(0), T(1), h) == T(0));
    CHECK(h.formed == T(0));
    CHECK(law.elastic_force(T(-0.5) * dc, h) == T(0));
    // Out of domain: NaN gives 0 and resets; +inf gives +inf.
    h = formed<T>();
    CHECK(law.force(std::numeric_limits<T>::quiet_NaN(), T(0), T(1), h) == T(0));
    CHECK(h.formed == T(0));
    const T inf = std::numeric_limits<T>::infinity();
    CHECK(law.force(inf, T(0), T(1), h) == inf);
    CHECK(law.force(inf, T(1), T(1), h) == inf);
  }
}

TEMPLATE_TEST_CASE("jkr: viscoelastic damping eta m_eff a rate, also at the neck", "[jkr]", float,
                   double) {
  using T = TestType;
  const real eps = L(std::numeric_limits<T>::epsilon());
  const T eta = T(3e5), me = T(2e-15), rate = T(0.7);
  const auto law = make<T>(T(1e10), T(1e-6), T(0.1), jkr_detachment::force_minimum, eta);
  for (const T d : {T(3) * law.critical_overlap(), T(-0.5) * law.critical_overlap()}) {
    auto h = formed<T>();
    const auto parts = law.force_parts(d, rate, me, h);
    const real expect = L(eta) * L(me) * L(law.contact_radius(d)) * L(rate);
    CHECK(std::fabs(L(parts.damping) / expect - 1) < 8 * eps);
    CHECK(parts.elastic == law.elastic_force(d, formed<T>()));
    CHECK(parts.total == parts.elastic + parts.damping);
    auto h2 = formed<T>();
    CHECK(law.force(d, rate, me, h2) == parts.total);
  }
}

TEST_CASE("jkr: validation names the field", "[jkr]") {
  using P = jkr<double>::params;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto field_of = [](const P& p) -> std::string {
    try {
      jkr<double> law(p);
      (void)law;
    } catch (const cohesive::invalid_parameter& e) {
      CHECK(std::string(jkr<double>::check(p).field) == e.field());
      CHECK(std::string(e.what()).find(e.field()) != std::string::npos);
      return e.field();
    }
    CHECK(jkr<double>::check(p).ok());
    return "";
  };
  CHECK(field_of(P{1, 1, 1}) == "");
  CHECK(field_of(P{0, 1, 1}) == "effective_modulus");
  CHECK(field_of(P{nan, 1, 1}) == "effective_modulus");
  CHECK(field_of(P{1, -1, 1}) == "effective_radius");
  CHECK(field_of(P{1, std::numeric_limits<double>::infinity(), 1}) == "effective_radius");
  CHECK(field_of(P{1, 1, 0}) == "surface_energy");
  CHECK(field_of(P{1, 1, -0.1}) == "surface_energy");
  CHECK(field_of(P{1, 1, 1, -1}) == "damping");
  CHECK(field_of(P{1, 1, 1, 0, static_cast<jkr_detachment>(7)}) == "detachment");
  // A pull-off force beyond the range of float.
  CHECK_THROWS_AS(jkr<float>(jkr<float>::params{1e30f, 1e30f, 1e30f}), cohesive::invalid_parameter);
  CHECK(std::string(jkr<float>::check(jkr<float>::params{1e30f, 1e30f, 1e30f}).field) ==
        "surface_energy");
}

TEST_CASE("jkr: pair_law and from_material give the law of the params, gamma per surface",
          "[jkr]") {
  using J = jkr<double>;
  const J::material m{1e9, cohesive::surface_energy<double>::per_surface(0.04), 2e6,
                      jkr_detachment::displacement_limit};
  const cohesive::pair_law<J> per_pair(m);
  for (const double given : {1e-7, 3e-4, 0.5}) {
    // Opaque to the compiler: a cbrt folded at compile time (correctly rounded) may differ by
    // an ulp from the library call at run time, which both laws below use.
    volatile double opaque = given;
    const double r = opaque;
    const J direct(J::params{1e9, r, 0.04, 2e6, jkr_detachment::displacement_limit});
    const J viaPair = per_pair(r), viaMaterial = J::from_material(m, r);
    for (const J* l : {&viaPair, &viaMaterial}) {
      CHECK(l->pull_off_force() == direct.pull_off_force());
      CHECK(l->critical_overlap() == direct.critical_overlap());
      CHECK(l->detachment_overlap() == direct.detachment_overlap());
      CHECK(l->damping() == direct.damping());
    }
    // The pull-off force is 3πγR* with γ the energy of ONE surface: a work of adhesion w
    // builds the same law from w = 2γ, not from γ = w.
    const J::material mw{1e9, cohesive::surface_energy<double>::from_work_of_adhesion(0.08), 2e6,
                         jkr_detachment::displacement_limit};
    CHECK(J::from_material(mw, r).pull_off_force() == direct.pull_off_force());
    CHECK(std::fabs(direct.pull_off_force() / (3 * std::acos(-1.0) * 0.04 * r) - 1) < 1e-15);
  }
  const auto field_of = [](const J::material& bad) -> std::string {
    try {
      const cohesive::pair_law<J> p(bad);
      (void)p;
    } catch (const cohesive::invalid_parameter& e) {
      return e.field();
    }
    return "";
  };
  CHECK(field_of(J::material{-1, cohesive::surface_energy<double>::per_surface(0.04)}) ==
        "effective_modulus");
  CHECK(field_of(J::material{1, cohesive::surface_energy<double>::per_surface(0)}) ==
        "surface_energy");
  CHECK(field_of(J::material{1, cohesive::surface_energy<double>::per_surface(1), -2}) ==
        "viscoelastic_coefficient");
  CHECK_THROWS_AS(J::from_material(m, -1.0), cohesive::invalid_parameter);
}

TEST_CASE("jkr: separation work against an independent quadrature", "[jkr]") {
  const double E = 2.0, R = 0.5, g = 0.3;
  for (const auto rule : {jkr_detachment::force_minimum, jkr_detachment::displacement_limit}) {
    const auto law = make<double>(E, R, g, rule);
    const real ac = std::cbrt(9 * pi_l * L(g) * L(R) * L(R) / (4 * L(E)));
    const real a_det = rule == jkr_detachment::force_minimum ? ac : ac / std::cbrt(real(9));
    const real a0 = std::cbrt(4 * pi_l * L(g) * L(R) * L(R) / L(E));  // δ(a0) = 0: a0³ = 4πγR²/E
    const real fcdc = L(law.pull_off_force()) * L(law.critical_overlap());
    const real w_quad = work_by_quadrature(L(E), L(R), L(g), a_det, a0);
    // The closed forms of the brief.
    const real w_closed =
        rule == jkr_detachment::force_minimum
            ? (real(6) / 5 * std::pow(real(4) / 3, real(4) / 3) - real(4) / 5) * fcdc
            : (real(6) / 5 * std::pow(real(4) / 3, real(4) / 3) +
               real(4) / 5 * std::pow(real(3), -real(4) / 3)) * fcdc;
    CHECK(std::fabs(w_quad / w_closed - 1) < 1e-12L);
    CHECK(std::fabs(L(law.separation_work(0.0, formed<double>())) / w_quad - 1) < 1e-13L);
    // From deeper overlaps: W(δ) − W(0) = −∫_0^δ N_el, the quadrature from a0 to a(δ).
    for (const double d : {0.5, 3.0, 40.0}) {
      const double delta = d * law.critical_overlap();
      const real w = work_by_quadrature(L(E), L(R), L(g), a_det, L(law.contact_radius(delta)));
      CHECK(std::fabs(L(law.separation_work(delta, formed<double>())) / w - 1) < 1e-12L);
    }
  }
}

TEST_CASE("jkr: undamped critical velocity from energy conservation; Thornton-Ning", "[jkr]") {
  // Undamped, the stable branch is conservative: the pair leaves δ = 0 with the impact speed and
  // must then climb the tensile tail down to the detachment overlap: ½ m_eff v_c² = W(0),
  // m_eff = m/2. The scan's root search is to relative_tolerance 1e-8 (default options) and the
  // integrator's tolerance 1e-11; the force jumps from 0 to −(8/9)F_c at touch, which the
  // event location resolves; 1e-7 (ten times the root search's tolerance) allows both
  // (observed: 4e-11 and 2e-9).
  const double E = 1.0, R = 1.0, g = 1.0, m = 1.0;
  for (const auto rule : {jkr_detachment::force_minimum, jkr_detachment::displacement_limit}) {
    const auto law = make<double>(E, R, g, rule);
    const real ac = std::cbrt(9 * pi_l * L(g) * L(R) * L(R) / (4 * L(E)));
    const real a_det = rule == jkr_detachment::force_minimum ? ac : ac / std::cbrt(real(9));
    const real w = work_by_quadrature(L(E), L(R), L(g), a_det, std::cbrt(4 * pi_l * L(g) * L(R) * L(R) / L(E)));
    const double expect = double(std::sqrt(2 * w / L(m / 2)));
    const auto res = cohesive::critical_velocity(law, m);
    INFO("rule " << static_cast<int>(rule) << ": v_c = " << res.value << ", expected " << expect);
    REQUIRE(res.regime == cohesive::sticking_regime::threshold);
    CHECK(std::fabs(res.value / expect - 1) < 1e-7);
    CHECK(cohesive::collide(law, m, 0.99 * expect).stuck);
    CHECK_FALSE(cohesive::collide(law, m, 1.01 * expect).stuck);
  }
  // Thornton & Ning (1998): V_s = 1.84 (w⁵/(ρ³E*²R*⁵))^{1/6}, w = 2γ, m_eff = (4/3)πρR*³, for
  // breakage at the end of the stable branch. The exact coefficient from W(0) is
  // sqrt((3/2) W' π^{2/3} (9/4)^{2/3}) 2^{−5/6}, W' = W/(F_c δ_c) ≈ 1.9459: 1.8402, so 1.84 is it
  // rounded (|Δ| < 0.005).
  const double rho = 2500, Es = 1e10, Rs = 1e-6, gs = 0.1;
  const auto law = make<double>(Es, Rs, gs, jkr_detachment::displacement_limit);
  const double m_eff = 4.0 / 3.0 * 3.141592653589793 * rho * Rs * Rs * Rs;
  const double v = std::sqrt(2 * law.separation_work(0.0, formed<double>()) / m_eff);
  const double unit = std::pow(std::pow(2 * gs, 5) / (rho * rho * rho * Es * Es * std::pow(Rs, 5)),
                               1.0 / 6.0);
  INFO("Thornton-Ning coefficient " << v / unit);
  CHECK(std::fabs(v / unit - 1.84) < 0.005);
  const auto res = cohesive::critical_velocity(law, 2 * m_eff);
  REQUIRE(res.regime == cohesive::sticking_regime::threshold);
  CHECK(std::fabs(res.value / v - 1) < 1e-7);
}

TEST_CASE("jkr in a whole contact: friction while held, the batch drivers' scalar path",
          "[jkr][contact]") {
  // The law composes with Cundall-Strack and goes through batch_evaluate_pairs with one history
  // object per pair; the
  // contact acts (with its friction) while the law holds it, below δ = 0 too.
  using law_t = jkr<double>;
  using contact_t = cohesive::contact<law_t, cohesive::cundall_strack<double, 3>>;
  const law_t law({1e7, 5e-3, 0.05, 0.0});
  const contact_t c(law, cohesive::cundall_strack<double, 3>(1e4, 0.0, 0.5));
  const double dc = law.critical_overlap();
  contact_t::history_type h{};
  cohesive::contact_geometry<double, 3> g{};
  g.normal = cohesive::vector_t<double, 3>(1, 0, 0);
  g.tangential_velocity = cohesive::vector_t<double, 3>(0, 1e-3, 0);
  g.relative_rotation = cohesive::vector_t<double, 3>::Zero();
  g.arm_i = g.arm_j = 5e-3;
  g.effective_mass = 1e-6;
  g.overlap = 2 * dc;  // forms
  (void)c.evaluate(g, 1e-6, h);
  REQUIRE(h.normal().formed == 1.0);
  g.overlap = -0.5 * dc;  // held in tension beyond contact: normal force and friction act
  const auto r = c.evaluate(g, 1e-6, h);
  CHECK(r.normal_force < 0);
  CHECK(r.force[1] != 0.0);
  CHECK(cohesive::engaged(law, g.overlap, h.normal()));
  CHECK(cohesive::interaction_range(law) == Approx(dc));
  // batch_evaluate_pairs with one history object per pair equals contact::evaluate
  std::vector<double> x{0, 0, 0, 2 * 5e-3 + 0.5 * dc, 0, 0}, v(6, 0.0), w(6, 0.0),
      radius{5e-3, 5e-3}, mass{2e-6, 2e-6}, f(6, 0.0), t(6, 0.0);
  v[1] = 1e-3;
  const int first[] = {0}, second[] = {1};
  std::vector<contact_t::history_type> objects(1);
  static_cast<contact_t::history_type::normal_slot&>(objects[0]).value = law_t::history_type{1.0};
  const cohesive::batch_atoms<double, 3> atoms{x.data(), v.data(), w.data(), radius.data(),
                                               mass.data(), f.data(), t.data()};
  cohesive::batch_evaluate_pairs(c, 1, first, second, atoms, 1e-6, objects.data());
  contact_t::history_type scalar{};
  static_cast<contact_t::history_type::normal_slot&>(scalar).value = law_t::history_type{1.0};
  const auto gs = cohesive::make_geometry<3>(&x[0], &x[3], &v[0], &v[3], &w[0], &w[3], radius[0],
                                             radius[1], mass[0], mass[1]);
  const auto rs = c.evaluate(gs, 1e-6, scalar);
  for (int k = 0; k < 3; ++k) CHECK(f[static_cast<std::size_t>(k)] == rs.force[k]);
  CHECK(objects[0].normal().formed == scalar.normal().formed);
  CHECK(rs.normal_force < 0);
}

// ---- lanes -------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("jkr: lane kernels equal the scalar kernels bit for bit", "[jkr][generic]",
                   float, double) {
  using S = TestType;
  using V = cohesive::detail::lanes<S>;
  constexpr std::size_t W = V::width;
  STATIC_REQUIRE(cohesive::detail::lane_law<jkr<S>> == cohesive::detail::packet_info<S>::vectorised);
  for (const jkr_detachment rule : {jkr_detachment::force_minimum, jkr_detachment::displacement_limit}) {
    const jkr<S> law({S(1e9), S(5e-6), S(0.05), S(3e5), rule});
    const S dc = law.critical_overlap();
    std::mt19937 rng(17);
    // from beyond the break (−2.5 δ_c) to deep loading (above the Δ = 1000 switch), small walks
    // across the landmarks and jumps
    std::uniform_real_distribution<double> u(-2.5, 1500), rate(-1, 1), small(-0.05, 0.05);
    std::vector<cohesive::jkr_history<S>> scalar_h(W);
    cohesive::jkr_history<V> lane_h{};
    S d[W];
    for (std::size_t k = 0; k < W; ++k) d[k] = static_cast<S>(u(rng)) * dc;
    for (int step = 0; step < 6000; ++step) {
      S v[W], m[W], out[W], el[W], damp[W], hist[W];
      for (std::size_t k = 0; k < W; ++k) {
        d[k] = step % 40 == 0 ? static_cast<S>(u(rng) / (step % 80 == 0 ? 1 : 300)) * dc
                              : d[k] + static_cast<S>(small(rng)) * dc;
        v[k] = static_cast<S>(rate(rng));
        m[k] = S(2e-12);
        hist[k] = scalar_h[k].formed;
      }
      if (step % 13 == 0) d[0] = std::numeric_limits<S>::quiet_NaN();
      if (step % 17 == 0) d[W - 1] = law.detachment_overlap();  // exactly at the break
      if (step % 19 == 0) d[W / 2] = std::numeric_limits<S>::infinity();
      if (step % 23 == 0) d[W / 2] = S(0);  // exactly at touch
      lane_h.formed = V::load(hist);
      const auto parts = law.force_parts(V::load(d), V::load(v), V::load(m), lane_h);
      parts.total.store(out);
      parts.elastic.store(el);
      parts.damping.store(damp);
      lane_h.formed.store(hist);
      for (std::size_t k = 0; k < W; ++k) {
        auto copy = scalar_h[k];
        const auto sp = law.force_parts(d[k], v[k], m[k], scalar_h[k]);
        const S f = law.force(d[k], v[k], m[k], copy);
        INFO("δ/δ_c = " << d[k] / dc);
        CHECK(std::memcmp(&out[k], &sp.total, sizeof(S)) == 0);
        CHECK(std::memcmp(&el[k], &sp.elastic, sizeof(S)) == 0);
        CHECK(std::memcmp(&damp[k], &sp.damping, sizeof(S)) == 0);
        CHECK(std::memcmp(&hist[k], &scalar_h[k].formed, sizeof(S)) == 0);
        CHECK(std::memcmp(&f, &sp.total, sizeof(S)) == 0);  // (NaN at δ = +inf with δ̇ < 0)
      }
    }
  }
}

TEMPLATE_TEST_CASE("jkr: batch_force in lanes equals the scalar loop, histories included",
                   "[jkr][generic]", float, double) {
  using S = TestType;
  const jkr<S> law({S(1e9), S(5e-6), S(0.05), S(3e5)});
  const S dc = law.critical_overlap();
  const std::size_t n = 37;  // packets and a tail
  std::vector<S> d(n), v(n), m(n, S(2e-12)), f(n), scalar_f(n), flat(n), fflat(n);
  std::vector<cohesive::jkr_history<S>> objects(n), scalar(n);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 8), rate(-1, 1);
  for (int step = 0; step < 300; ++step) {
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = static_cast<S>(u(rng)) * dc;
      v[i] = static_cast<S>(rate(rng));
      scalar_f[i] = law.force(d[i], v[i], m[i], scalar[i]);
    }
    cohesive::batch_force(law, n, d.data(), v.data(), m.data(), objects.data(), f.data());
    cohesive::batch_force(law, n, d.data(), v.data(), m.data(), flat.data(), fflat.data());
    for (std::size_t i = 0; i < n; ++i) {
      CHECK(f[i] == scalar_f[i]);
      CHECK(fflat[i] == scalar_f[i]);
      CHECK(objects[i].formed == scalar[i].formed);
      CHECK(flat[i] == scalar[i].formed);
    }
  }
}
