// Tests of collide and critical_velocity on laws written outside the library (toy_laws.hpp),
// against closed forms derived here, independently of the library:
//
//   toy_linear_adhesion, N = k δ − f_0 + m_eff γ δ̇ for δ > 0. With x = δ − f_0/k the contact is a
//   damped linear oscillator x'' + γ x' + ω² x = 0, ω² = k/m_eff, from x(0) = −f_0/k, x'(0) = v;
//   it separates where x returns to −f_0/k (δ = 0) receding. Undamped the energy
//   ½ m_eff δ̇² + ½ k δ² − f_0 δ is the same at δ = 0 on the way out: it never sticks. Damped,
//   x is monotone between its extrema, so it sticks iff the first minimum after the maximum,
//   −x_max e^{−γπ/(2ω_d)}, stays above −f_0/k.
//   toy_pull_in_range: the same oscillator while δ > 0, then (−s < δ ≤ 0) the constant pull
//   m_eff δ̈ = f_0 − m_eff γ δ̇ until δ = −s. Undamped: the pair leaves δ = 0 at the impact speed
//   v and escapes iff ½ m_eff v² > f_0 s, v_c = sqrt(2 f_0 s / m_eff), with rebound speed
//   sqrt(v² − 2 a s), a = f_0/m_eff, after t_1 = 2φ/ω (φ = atan2(v/ω, −f_0/k)) plus
//   t_2 = (v − sqrt(v² − 2 a s))/a. Damped: leaving δ = 0 at speed u, δ̇ = a/γ − (u + a/γ) e^{−γt}
//   stops at δ = (a/γ²) ln(1 + γu/a) − u/γ, so it escapes iff u/γ − (a/γ²) ln(1 + γu/a) > s.
//
// A "bare" wrapper hides every optional member (elastic_force, stiffness, separation_work, ...)
// so that every fallback of collision_law.hpp runs; its results must match the toys'.
#include <catch2/catch.hpp>

#include <cmath>
#include <utility>

#include <cohesive/collision.hpp>

#include "toy_laws.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;

/// The linear phase (δ > 0) of either toy: the damped oscillator about δ_e = f_0/k.
struct linear_phase {
  double k, f0, gamma, m_eff, v;
  double omega() const { return std::sqrt(k / m_eff); }
  double omega_d() const { return std::sqrt(k / m_eff - 0.25 * gamma * gamma); }
  double de() const { return f0 / k; }
  double A() const { return -de(); }
  double B() const { return (v + 0.5 * gamma * A()) / omega_d(); }
  double x(double t) const {
    const double w = omega_d();
    return std::exp(-0.5 * gamma * t) * (A() * std::cos(w * t) + B() * std::sin(w * t));
  }
  double xdot(double t) const {
    const double w = omega_d();
    const double D = A() * w + 0.5 * gamma * B();
    return std::exp(-0.5 * gamma * t) * (v * std::cos(w * t) - D * std::sin(w * t));
  }
  /// Time of the maximum overlap: the first zero of x', ω_d t_1 = atan2(v, D).
  double t_max() const { return std::atan2(v, A() * omega_d() + 0.5 * gamma * B()) / omega_d(); }
  double max_overlap() const { return de() + x(t_max()); }
  /// Whether δ returns to 0: the next minimum, −x_max e^{−γπ/(2ω_d)}, is below −δ_e.
  bool returns() const { return x(t_max()) * std::exp(-0.5 * gamma * pi / omega_d()) > de(); }
  /// The return time (x monotone between t_max and t_max + π/ω_d) by bisection.
  double t_return() const {
    double a = t_max(), b = t_max() + pi / omega_d();
    for (int i = 0; i < 200; ++i) {
      const double c = 0.5 * (a + b);
      (x(c) > -de() ? a : b) = c;
    }
    return 0.5 * (a + b);
  }
  double return_speed() const { return -xdot(t_return()); }
};

/// Bisection for the impact speed where `escapes(v)` turns true (false below).
template <class F>
double threshold(F&& escapes, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double c = 0.5 * (lo + hi);
    (escapes(c) ? hi : lo) = c;
  }
  return 0.5 * (lo + hi);
}

/// Whether the pull phase of toy_pull_in_range lets a pair leaving δ = 0 at speed u escape.
bool pull_escapes(double u, double f0, double s, double gamma, double m_eff) {
  const double a = f0 / m_eff;
  if (!(gamma > 0)) return 0.5 * u * u > a * s;
  return u / gamma - a / (gamma * gamma) * std::log1p(gamma * u / a) > s;
}

/// Hides every optional member of a law: only the concept's force, adhesion and range remain.
template <class Law>
class bare {
 public:
  using scalar_type = double;
  using history_type = typename Law::history_type;
  explicit bare(const Law& l) : l_(l) {}
  double force(double d, double v, double me, history_type& h) const noexcept {
    return l_.force(d, v, me, h);
  }
  double adhesion() const noexcept { return l_.adhesion(); }
  template <class H, class L = Law>
  auto engaged(double d, const H& h) const noexcept
      -> decltype(std::declval<const L&>().engaged(d, h)) {
    return l_.engaged(d, h);
  }
  template <class L = Law>
  auto interaction_range() const noexcept -> decltype(std::declval<const L&>().interaction_range()) {
    return l_.interaction_range();
  }

 private:
  Law l_;
};

using lin = toy::toy_linear_adhesion<double>;
using pull = toy::toy_pull_in_range<double>;

const double k = 1.0, f0 = 0.25, m = 1.0, m_eff = 0.5;

}  // namespace

TEST_CASE("generic: customisation points detect members and fall back", "[collision][generic]") {
  namespace cl = cohesive::collision_law;
  const lin l({k, f0, 0.0});
  const pull p({k, f0, 0.5, 0.0});
  // toy_linear_adhesion has neither natural_length nor equilibrium_overlap: the zero of N_el.
  CHECK(cl::natural_length(l) == Approx(f0 / k).epsilon(1e-11));
  CHECK(cl::stiffness_scale(l, 0.3) == Approx(k).epsilon(1e-12));  // secant of a linear force
  CHECK(cl::natural_velocity(l, m) == Approx(f0 / k * std::sqrt(k / m)).epsilon(1e-11));
  // Undamped max overlap δ_e + sqrt(δ_e² + m_eff v²/k) from the numerical energy balance.
  CHECK(cl::max_overlap(l, m, 0.8) ==
        Approx(linear_phase{k, f0, 0, m_eff, 0.8}.max_overlap()).epsilon(1e-10));
  CHECK_FALSE(cl::proves_capture_early<lin>);
  CHECK(cl::proves_capture_early<pull>);
  CHECK_FALSE(cl::has_history<lin>);
  CHECK(cl::has_history<pull>);
  CHECK(cl::release_overlap(l) == 0.0);
  CHECK(cl::release_overlap(p) == -0.5);
  // The quadrature fallback of the separation work equals the toy's own closed form.
  const toy::pull_history<double> formed{1.0};
  for (double d : {-0.4, -0.1, 0.1, 0.3, 0.7}) {
    CHECK(cl::separation_work(bare<pull>(p), d, formed) ==
          Approx(p.separation_work(d, formed)).epsilon(1e-12).margin(1e-15));
  }
  CHECK(cl::separation_work(l, 0.1, {}) == Approx(f0 * 0.1 - 0.5 * k * 0.01).epsilon(1e-12));
  // The shipped laws keep the units of SI 9.
  const auto jkr = cohesive::jkr_hooke<double>::from_quality_factor(2.0, 0.5, 10, 1.0);
  CHECK(cl::natural_velocity(jkr, 1.0) == jkr.equilibrium_overlap() * std::sqrt(2.0 / 1.0));
  const auto dmt = cohesive::dmt_hertz<double>::from_quality_factor(2.0, 0.5, 10, 1.0);
  CHECK(cl::natural_velocity(dmt, 1.0) ==
        Approx(dmt.equilibrium_overlap() * std::sqrt(2.0) * std::pow(0.25, 1.0 / 6.0)).epsilon(1e-14));
}

TEST_CASE("generic: toy_linear_adhesion undamped never sticks", "[collision][generic]") {
  const lin l({k, f0, 0.0});
  for (double v : {0.01, 0.3, 2.0}) {
    const auto o = cohesive::collide(l, m, v);
    const linear_phase ph{k, f0, 0, m_eff, v};
    REQUIRE_FALSE(o.stuck);
    CHECK(o.restitution == Approx(1).epsilon(1e-8));
    CHECK(o.max_overlap == Approx(ph.max_overlap()).epsilon(1e-8));
    CHECK(o.contact_time == Approx(ph.t_return()).epsilon(1e-8));
    CHECK(o.separation_overlap == Approx(0).margin(1e-12));
  }
  const auto r = cohesive::critical_velocity(l, m);
  CHECK(r.regime == cohesive::sticking_regime::never_sticks);
  CHECK(r.value == 0.0);
}

TEST_CASE("generic: toy_linear_adhesion damped matches the piecewise solution",
          "[collision][generic]") {
  for (double gamma : {0.05, 0.3}) {
    const lin l({k, f0, gamma});
    const double vc = threshold(
        [&](double v) { return linear_phase{k, f0, gamma, m_eff, v}.returns(); }, 1e-6, 100.0);
    const auto r = cohesive::critical_velocity(l, m);
    REQUIRE(r.regime == cohesive::sticking_regime::threshold);
    CHECK(r.value == Approx(vc).epsilon(1e-7));
    CHECK(std::fabs(r.value - vc) <= 10 * r.error_estimate + 1e-9 * vc);
    for (double f : {0.5, 0.99, 1.01, 3.0}) {
      const linear_phase ph{k, f0, gamma, m_eff, f * vc};
      const auto o = cohesive::collide(l, m, f * vc);
      CHECK(o.stuck == (f < 1));
      CHECK(o.max_overlap == Approx(ph.max_overlap()).epsilon(1e-8));
      if (f > 1) {
        CHECK(o.rebound_velocity == Approx(ph.return_speed()).epsilon(1e-6));
        CHECK(o.contact_time == Approx(ph.t_return()).epsilon(1e-8));
      } else {
        CHECK(o.end == cohesive::collision_end::captured);
      }
    }
  }
}

TEST_CASE("generic: toy_pull_in_range undamped ends at δ = −s", "[collision][generic]") {
  for (double s : {0.1, 0.5, 2.0}) {
    const pull p({k, f0, s, 0.0});
    const double a = f0 / m_eff;
    const double vc = std::sqrt(2 * f0 * s / m_eff);
    for (double f : {1.05, 1.5, 4.0}) {
      const double v = f * vc;
      const linear_phase ph{k, f0, 0, m_eff, v};
      const double phi = std::atan2(v / ph.omega(), -ph.de());
      const double t2 = (v - std::sqrt(v * v - 2 * a * s)) / a;
      const auto o = cohesive::collide(p, m, v);
      REQUIRE_FALSE(o.stuck);
      CHECK(o.separation_overlap == Approx(-s).epsilon(1e-9));
      CHECK(o.max_overlap == Approx(ph.max_overlap()).epsilon(1e-8));
      CHECK(o.contact_time == Approx(2 * phi / ph.omega() + t2).epsilon(1e-8));
      CHECK(o.rebound_velocity == Approx(std::sqrt(v * v - 2 * a * s)).epsilon(1e-7));
    }
    for (double f : {0.3, 0.95}) {
      const auto o = cohesive::collide(p, m, f * vc);
      CHECK(o.stuck);
      CHECK(o.end == cohesive::collision_end::captured);
    }
    const auto r = cohesive::critical_velocity(p, m);
    REQUIRE(r.regime == cohesive::sticking_regime::threshold);
    CHECK(r.value == Approx(vc).epsilon(1e-7));
    CHECK(cohesive::critical_energy(p, m) == Approx(0.5 * m * vc * vc).epsilon(2e-7));
  }
}

TEST_CASE("generic: toy_pull_in_range damped matches the piecewise solution",
          "[collision][generic]") {
  const double s = 0.5, gamma = 0.2;
  const pull p({k, f0, s, gamma});
  const auto escapes = [&](double v) {
    const linear_phase ph{k, f0, gamma, m_eff, v};
    return ph.returns() && pull_escapes(ph.return_speed(), f0, s, gamma, m_eff);
  };
  const double vc = threshold(escapes, 1e-6, 100.0);
  const auto r = cohesive::critical_velocity(p, m);
  REQUIRE(r.regime == cohesive::sticking_regime::threshold);
  CHECK(r.value == Approx(vc).epsilon(1e-7));
  // The same law with every optional member hidden: every fallback, same answers.
  const bare<pull> b(p);
  const auto rb = cohesive::critical_velocity(b, m);
  REQUIRE(rb.regime == cohesive::sticking_regime::threshold);
  CHECK(rb.value == Approx(vc).epsilon(1e-7));
  for (double f : {0.9, 1.1, 2.0}) {
    const auto o = cohesive::collide(p, m, f * vc);
    const auto ob = cohesive::collide(b, m, f * vc);
    CHECK(o.stuck == (f < 1));
    CHECK(ob.stuck == o.stuck);
    CHECK(ob.max_overlap == Approx(o.max_overlap).epsilon(1e-8));
    if (f > 1) {
      CHECK(ob.contact_time == Approx(o.contact_time).epsilon(1e-8));
      CHECK(ob.rebound_velocity == Approx(o.rebound_velocity).epsilon(1e-6));
      CHECK(o.separation_overlap == Approx(-s).epsilon(1e-9));
    }
  }
}

TEST_CASE("generic: the bare toy_linear_adhesion gets the same threshold", "[collision][generic]") {
  const lin l({k, f0, 0.3});
  const auto r = cohesive::critical_velocity(l, m);
  const auto rb = cohesive::critical_velocity(bare<lin>(l), m);
  CHECK(rb.value == Approx(r.value).epsilon(1e-8));
  CHECK(rb.natural_velocity == Approx(r.natural_velocity).epsilon(1e-10));
}

TEST_CASE("generic: critical_energy_factor is G of SI Eq. 8", "[collision][generic]") {
  const auto jkr = cohesive::jkr_hooke<double>::from_quality_factor(1.0, 0.25, 10, 1.0);
  CHECK(cohesive::critical_energy_factor(jkr, 1.0) ==
        Approx(cohesive::critical_energy_G_jkr(10)).epsilon(1e-14));
  const auto dmt = cohesive::dmt_hertz<double>::from_quality_factor(1.0, 1.0, 10, 1.0);
  CHECK(cohesive::critical_energy_factor(dmt, 1.0) ==
        Approx(cohesive::critical_energy_G_dmt(10)).epsilon(1e-14));
}
