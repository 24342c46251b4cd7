// Unit tests of cohesive::mindlin (docs/models.md, "Hertz–Mindlin tangential
// stiffness"): k_t = 8G*a with a = sqrt(R*δ) (Hertz, from the geometry) and with the full JKR
// law's own contact radius; the Coulomb limit; stick–slip sequences with a varying overlap (so a
// varying k_t) against a hand-written integration of the same rules in long double, in both
// unloading modes (keep, LAMMPS-style rescale); the power bookkeeping (it telescopes to the work
// of F_t); whole contacts with dmt_hertz and jkr normal laws (torques, a held JKR contact in
// tension, the reset on break); the LAMMPS viscoelastic dashpot; validation; float and double;
// batch_evaluate in lanes against contact::evaluate (the step written once on a value type).
#include <catch2/catch.hpp>
#include <cohesive/batch.hpp>
#include <cohesive/contact.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/mindlin.hpp>
#include <cohesive/mixing.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

using cohesive::contact;
using cohesive::contact_geometry;
using cohesive::coulomb_limit;
using cohesive::dmt_hertz;
using cohesive::jkr;
using cohesive::mindlin;
using cohesive::mindlin_unloading;

namespace {

using real = long double;

template <class T>
using vec3 = Eigen::Matrix<T, 3, 1>;

/// A contact along z: n = e_z, overlap δ, sliding velocity (vx, vy, 0).
template <class T>
contact_geometry<T, 3> geometry(T overlap, T vx, T vy = T(0), T radius = T(0.25), T mass = T(0.5)) {
  contact_geometry<T, 3> g;
  g.normal = vec3<T>(T(0), T(0), T(1));
  g.overlap = overlap;
  g.overlap_rate = T(0);
  g.tangential_velocity = vec3<T>(vx, vy, T(0));
  g.relative_rotation = vec3<T>::Zero();
  g.arm_i = T(0.5) - overlap / T(2);
  g.arm_j = T(0.5) - overlap / T(2);
  g.effective_radius = radius;
  g.effective_mass = mass;
  return g;
}

template <class T>
typename mindlin<T>::params plain(T shear, T friction, T damping = T(0)) {
  typename mindlin<T>::params p{};
  p.shear_modulus = shear;
  p.damping = damping;
  p.friction = friction;
  return p;
}

template <class T>
T eps() {
  return std::numeric_limits<T>::epsilon();
}

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  return std::exp(u(rng));
}

template <class T>
jkr<T> make_jkr() {
  // E* = 1.5e6, R* = 0.25, γ such that 3πγR* ≈ 100 (d = m = g = 1)
  typename jkr<T>::params p{T(1.5e6), T(0.25), T(42.44131815783876), T(0),
                            cohesive::jkr_detachment::force_minimum};
  return jkr<T>(p);
}

}  // namespace

TEMPLATE_TEST_CASE("mindlin: k_t = 8 G* a with the Hertz radius sqrt(R* delta)", "[mindlin]", float,
                   double) {
  using T = TestType;
  std::mt19937_64 rng(20263001);
  for (int i = 0; i < 2000; ++i) {
    const T shear = T(log_uniform(rng, 1e3, 1e11)), radius = T(log_uniform(rng, 1e-6, 1.0));
    const T overlap = radius * T(log_uniform(rng, 1e-9, 1e-1));
    const T dx = overlap * T(log_uniform(rng, 1e-9, 1e-3));  // v_t dt, far below slip
    const mindlin<T> part(plain(shear, T(1e6)));
    const real a = std::sqrt(static_cast<real>(radius) * static_cast<real>(overlap));
    const real kt = 8 * static_cast<real>(shear) * a;
    CHECK(std::fabs(static_cast<real>(part.stiffness(overlap, radius)) - kt) <= 4 * static_cast<real>(eps<T>()) * kt);
    CHECK(part.contact_radius(overlap, radius) == cohesive::hertz_contact_radius<T>{}.contact_radius(overlap, radius));
    typename mindlin<T>::history_type h{};
    const auto g = geometry<T>(overlap, dx, T(0), radius);
    const vec3<T> f = part.force(g, T(1), T(1e30), T(0), h);
    // F = −k_t ξ with ξ = v_t dt: one product more than k_t
    CHECK(std::fabs(static_cast<real>(f.x()) + kt * static_cast<real>(dx)) <=
          6 * static_cast<real>(eps<T>()) * kt * static_cast<real>(dx));
    CHECK(f.y() == T(0));
    CHECK(f.z() == T(0));
    CHECK(h.spring[0] == dx);
    CHECK(h.radius == part.contact_radius(overlap, radius));
  }
  // no contact radius at δ ≤ 0 or NaN: the spring carries nothing
  const mindlin<T> part(plain(T(1e9), T(0.5)));
  CHECK(part.stiffness(T(0), T(1)) == T(0));
  CHECK(part.stiffness(T(-1), T(1)) == T(0));
  CHECK(part.stiffness(std::numeric_limits<T>::quiet_NaN(), T(1)) == T(0));
  CHECK(std::isinf(part.stiffness(std::numeric_limits<T>::infinity(), T(1))));
}

TEMPLATE_TEST_CASE("mindlin: k_t = 8 G* a with the full JKR law's own contact radius", "[mindlin]",
                   float, double) {
  using T = TestType;
  const jkr<T> law = make_jkr<T>();
  auto part = cohesive::mindlin_for<3>(law, plain(T(4e5), T(0.5)));
  static_assert(std::is_same<decltype(part), mindlin<T, 3, cohesive::law_contact_radius<jkr<T>>>>::value,
                "mindlin_for picks the law's radius where it has one");
  static_assert(std::is_same<decltype(cohesive::mindlin_for<3>(dmt_hertz<T>(T(1), T(0)), plain(T(1), T(1)))),
                             mindlin<T, 3>>::value,
                "and the Hertz radius where it has none");
  static_assert(!cohesive::detail::has_contact_radius<dmt_hertz<T>>::value, "dmt_hertz reports no radius");
  const T dc = law.critical_overlap();
  for (T x : {T(-0.99), T(-0.5), T(0.01), T(1), T(4), T(30), T(1000)}) {
    const T overlap = x * dc;
    const T a = law.contact_radius(overlap);
    CHECK(part.contact_radius(overlap, T(123)) == a);  // R* of the geometry is not used
    CHECK(part.stiffness(overlap, T(123)) == T(8) * T(4e5) * a);
    CHECK(a > T(0));
  }
  // at δ = 0 the JKR radius is (4/3)^{1/3}... a_c y² with y³ = 4/3, not the Hertz 0
  const T a0 = law.contact_radius(T(0));
  CHECK(static_cast<real>(a0) == Approx(static_cast<double>(law.critical_contact_radius()) * std::cbrt(16.0 / 9.0)).epsilon(8 * eps<T>()));
}

TEMPLATE_TEST_CASE("mindlin: the Coulomb limit", "[mindlin]", float, double) {
  using T = TestType;
  std::mt19937_64 rng(20263002);
  for (int i = 0; i < 1000; ++i) {
    const T shear = T(log_uniform(rng, 1e3, 1e9)), radius = T(0.25), overlap = T(log_uniform(rng, 1e-6, 1e-2));
    const T mu = T(log_uniform(rng, 1e-2, 1.0)), n_el = T(log_uniform(rng, 1e-3, 1e3));
    const T nc = T(log_uniform(rng, 1e-3, 1e2));
    const mindlin<T> part(plain(shear, mu));
    const T kt = part.stiffness(overlap, radius);
    const T limit = mu * std::fabs(n_el + T(2) * nc);  // Thornton's |N_el + 2 N_c|
    const T stretch = T(10) * limit / kt;              // far into slip
    typename mindlin<T>::history_type h{};
    const vec3<T> f = part.force(geometry<T>(overlap, stretch, stretch / T(2), radius), T(1), n_el, nc, h);
    CHECK(std::fabs(f.norm() - limit) <= T(8) * eps<T>() * limit);
    CHECK(f.dot(vec3<T>(T(1), T(0.5), T(0))) < T(0));  // opposes the displacement
    // the spring is cut back to what the slider transmits
    const T spring = std::sqrt(h.spring[0] * h.spring[0] + h.spring[1] * h.spring[1]);
    CHECK(std::fabs(kt * spring - limit) <= T(8) * eps<T>() * limit);
    // with the net rule and a tensile N_el the limit is 0: F_t = 0
    typename mindlin<T>::params p = plain(shear, mu);
    p.limit = coulomb_limit::net;
    typename mindlin<T>::history_type h2{};
    CHECK(mindlin<T>(p).force(geometry<T>(overlap, stretch, T(0), radius), T(1), -n_el, nc, h2).norm() == T(0));
  }
}

TEMPLATE_TEST_CASE("mindlin: stick-slip with a varying contact radius against a hand integration",
                   "[mindlin]", float, double) {
  using T = TestType;
  // Normal overlap δ(t) oscillates (a loads and unloads), sliding velocity v(t) = V cos(ω t)
  // along x: the spring sticks, slips, reverses. The reference applies the same rules in long
  // double, written from the equations: rescale (if asked), ξ += v dt, k_t = 8 G sqrt(R δ),
  // F = −k_t ξ − c v, |F| ≤ μ N_crit, ξ shortened to μ N_crit/k_t on slip.
  const T shear = T(2e7), radius = T(0.25), mu = T(0.4), gamma_t = T(30), mass = T(0.5);
  const T n_el = T(50), nc = T(10);
  const int steps = 4000;
  const T dt = T(1e-5);
  for (mindlin_unloading mode : {mindlin_unloading::keep, mindlin_unloading::rescale}) {
    typename mindlin<T>::params p = plain(shear, mu, gamma_t);
    p.unloading = mode;
    const mindlin<T> part(p);
    typename mindlin<T>::history_type h{};
    real xi = 0, a_prev = 0, worst = 0, scale = 0;
    int slipped = 0, stuck = 0;
    for (int s = 0; s < steps; ++s) {
      const T t = T(s) * dt;
      const T overlap = T(1e-3) * (T(1.2) + std::sin(T(900) * t));
      const T v = T(0.3) * std::cos(T(1500) * t);
      const vec3<T> f = part.force(geometry<T>(overlap, v, T(0), radius, mass), dt, n_el, nc, h);
      // reference
      const real a = std::sqrt(static_cast<real>(radius) * static_cast<real>(overlap));
      if (mode == mindlin_unloading::rescale && a < a_prev) xi *= a / a_prev;
      xi += static_cast<real>(v) * static_cast<real>(dt);
      const real k = 8 * static_cast<real>(shear) * a;
      real force = -k * xi - static_cast<real>(mass) * static_cast<real>(gamma_t) * static_cast<real>(v);
      const real limit = static_cast<real>(mu) * std::fabs(static_cast<real>(n_el) + 2 * static_cast<real>(nc));
      if (std::fabs(force) > limit) {
        force = force > 0 ? limit : -limit;
        if (k * std::fabs(xi) > limit) xi = xi > 0 ? limit / k : -limit / k;
        ++slipped;
      } else {
        ++stuck;
      }
      a_prev = a;
      scale = std::max(scale, limit);
      worst = std::max(worst, std::fabs(static_cast<real>(f.x()) - force));
    }
    INFO("mode " << static_cast<int>(mode) << " slipped " << slipped << " stuck " << stuck);
    CHECK(slipped > steps / 10);
    CHECK(stuck > steps / 10);
    // Each slip resets ξ to μN/k_t in both, so the roundings do not accumulate over the
    // sticking stretches between slips beyond a few: measured 3 ε_T μN in float and double.
    CHECK(worst <= 64 * static_cast<real>(eps<T>()) * scale);
  }
}

TEMPLATE_TEST_CASE("mindlin: the power telescopes to the work of the tangential force", "[mindlin]",
                   float, double) {
  using T = TestType;
  const T dt = T(1e-5);
  for (bool constant_overlap : {true, false}) {
    const mindlin<T> part(plain(T(2e7), T(0.4), T(30)));
    typename mindlin<T>::history_type h{};
    real work = 0, dissipated = 0;
    real min_power = 0, max_energy = 0;
    for (int s = 0; s < 3000; ++s) {
      const T t = T(s) * dt;
      const T overlap = constant_overlap ? T(1e-3) : T(1e-3) * (T(1.2) + std::sin(T(900) * t));
      const T v = T(0.3) * std::cos(T(1500) * t);
      T power = 0;
      const auto g = geometry<T>(overlap, v);
      const vec3<T> f = part.template force<true>(g, dt, T(50), T(10), h, &power);
      work += -static_cast<real>(f.dot(g.tangential_velocity)) * static_cast<real>(dt);
      dissipated += static_cast<real>(power) * static_cast<real>(dt);
      min_power = std::min(min_power, static_cast<real>(power));
      max_energy = std::max(max_energy, static_cast<real>(part.stored_energy(h)));
    }
    const real stored = static_cast<real>(part.stored_energy(h));
    INFO("constant overlap " << constant_overlap << " closure " << static_cast<double>(std::fabs(work - dissipated - stored) / work) << " work " << static_cast<double>(work)
                             << " dissipated " << static_cast<double>(dissipated) << " stored "
                             << static_cast<double>(stored) << " min power " << static_cast<double>(min_power));
    // Σ P dt = W − E_spring(end): the bookkeeping closes (measured 2e-10 in float, 2e-18 in
    // double, relative to W)
    const real e_t = static_cast<real>(eps<T>());
    CHECK(std::fabs(work - dissipated - stored) <= 16 * e_t * std::fabs(work));
    if (constant_overlap) {
      // constant k_t: the spring–slider only dissipates, up to the rounding of the energy
      // difference over dt
      CHECK(min_power >= -4 * e_t * max_energy / static_cast<real>(dt));
    } else {
      // a growing k_t with a stretched spring stores energy no tangential work put in
      CHECK(min_power < -4 * e_t * max_energy / static_cast<real>(dt));
    }
  }
}

TEMPLATE_TEST_CASE("mindlin: whole contact with dmt_hertz", "[mindlin]", float, double) {
  using T = TestType;
  const T shear = cohesive::mixing::effective_shear_modulus(T(4e6), T(0.3), T(4e6), T(0.3));
  const dmt_hertz<T> normal(T(1e6), T(100), T(0));
  const mindlin<T> tangential(plain(shear, T(0.5)));
  const contact<dmt_hertz<T>, mindlin<T>> c(normal, tangential);
  typename contact<dmt_hertz<T>, mindlin<T>>::history_type h{};
  const T overlap = T(0.004), v = T(0.01), dt = T(1e-4);
  auto g = geometry<T>(overlap, v);
  const auto r = c.evaluate(g, dt, h);
  const T a = std::sqrt(g.effective_radius * overlap);
  const T ft = -T(8) * shear * a * v * dt;
  CHECK(r.force.x() == Approx(static_cast<double>(ft)).epsilon(8 * eps<T>()));
  CHECK(r.normal_force == Approx(1e6 * std::pow(0.004, 1.5) - 100).epsilon(8 * eps<T>()));
  // torque on i: −a_i n × F_t = −a_i (e_z × F_x e_x) = −a_i F_x e_y
  CHECK(r.torque_i.y() == Approx(static_cast<double>(-g.arm_i * r.force.x())).epsilon(8 * eps<T>()));
  CHECK(h.tangential().radius == a);
  // with the power breakdown: the tangential power is −F_t·v_t − Δ(½k_t|ξ|²)/dt, here (fresh
  // spring, stretched by v dt) −F_t v − ½ k_t (v dt)²/dt = ½ k_t v² dt
  typename contact<dmt_hertz<T>, mindlin<T>>::history_type hp{};
  cohesive::power_breakdown<T> pw;
  (void)c.evaluate(g, dt, hp, pw);
  const T kt = T(8) * shear * a;
  CHECK(pw.tangential == Approx(static_cast<double>(kt * v * v * dt / T(2))).epsilon(64 * eps<T>()));
  // separation resets the history, and the spring's energy is released as dissipation
  (void)c.evaluate(geometry<T>(T(-1e-6), v), dt, hp, pw);
  CHECK(pw.tangential == Approx(static_cast<double>(kt * v * v * dt / T(2))).epsilon(64 * eps<T>()));
  // separation resets the history
  g.overlap = T(-1e-6);
  (void)c.evaluate(g, dt, h);
  CHECK(h.tangential().spring[0] == T(0));
  CHECK(h.tangential().radius == T(0));
}

TEMPLATE_TEST_CASE("mindlin: whole contact with jkr, held in tension beyond touch", "[mindlin]", float,
                   double) {
  using T = TestType;
  const jkr<T> normal = make_jkr<T>();
  const auto tangential = cohesive::mindlin_for<3>(normal, plain(T(1e6), T(0.5)));
  using C = contact<jkr<T>, std::decay_t<decltype(tangential)>>;
  const C c(normal, tangential);
  typename C::history_type h{};
  const T dc = normal.critical_overlap(), dt = T(1e-4), v = T(1e-4);
  // form the contact, then pull to δ = −0.5 δ_c: held, a > 0, tension
  (void)c.evaluate(geometry<T>(T(2) * dc, T(0)), dt, h);
  const auto r = c.evaluate(geometry<T>(-T(0.5) * dc, v), dt, h);
  const T a = normal.contact_radius(-T(0.5) * dc);
  CHECK(r.normal_force < T(0));
  CHECK(h.tangential().radius == a);
  CHECK(r.force.x() == Approx(static_cast<double>(-T(8) * T(1e6) * a * v * dt)).epsilon(8 * eps<T>()));
  // the Coulomb limit there is μ |N_el + 2 F_c| > 0 although N < 0: a large slide saturates it
  typename C::history_type h2 = h;
  const auto big = c.evaluate(geometry<T>(-T(0.5) * dc, T(1e6)), dt, h2);
  const T n_el = normal.elastic_force(-T(0.5) * dc, h.normal());
  CHECK(std::fabs(big.force.x()) == Approx(static_cast<double>(T(0.5) * std::fabs(n_el + T(2) * normal.pull_off_force()))).epsilon(8 * eps<T>()));
  // beyond −δ_c the contact breaks: history reset
  (void)c.evaluate(geometry<T>(-T(1.01) * dc, v), dt, h);
  CHECK(h.normal().formed == T(0));
  CHECK(h.tangential().radius == T(0));
  CHECK(h.tangential().spring[0] == T(0));
}

TEMPLATE_TEST_CASE("mindlin: in 2D", "[mindlin]", float, double) {
  using T = TestType;
  const mindlin<T, 2> part(typename mindlin<T, 2>::params{T(1e7), T(0), T(0.5)});
  contact_geometry<T, 2> g;
  g.normal = Eigen::Matrix<T, 2, 1>(T(0), T(1));
  g.overlap = T(1e-3);
  g.overlap_rate = T(0);
  g.tangential_velocity = Eigen::Matrix<T, 2, 1>(T(0.01), T(0));
  g.relative_rotation = T(0);
  g.arm_i = g.arm_j = T(0.5);
  g.effective_radius = T(0.25);
  g.effective_mass = T(0.5);
  typename mindlin<T, 2>::history_type h{};
  const T dt = T(1e-4);
  const auto f = part.force(g, dt, T(100), T(0), h);
  const T a = std::sqrt(T(0.25)) * std::sqrt(T(1e-3));
  CHECK(f.x() == Approx(static_cast<double>(-T(8) * T(1e7) * a * T(0.01) * dt)).epsilon(8 * eps<T>()));
  CHECK(f.y() == T(0));
  // a full contact in 2D with a Hookean normal law and the Hertz-radius fallback
  const contact<cohesive::jkr_hooke<T>, mindlin<T, 2>> c(cohesive::jkr_hooke<T>(T(2e5), T(100)), part);
  typename contact<cohesive::jkr_hooke<T>, mindlin<T, 2>>::history_type hc{};
  const auto r = c.evaluate(g, dt, hc);
  CHECK(r.force.x() == f.x());
}

TEST_CASE("mindlin: the LAMMPS viscoelastic dashpot x_gt eta_n0 m_eff a", "[mindlin]") {
  const double x_gt = 0.7, eta = 40, mass = 0.5, overlap = 1e-3, radius = 0.25, v = 2e-3, dt = 1e-6;
  const auto part = mindlin<double>::lammps_viscoelastic(1e7, x_gt, eta, 0.5);
  const double a = std::sqrt(radius * overlap);
  CHECK(part.dashpot(a, mass) == Approx(x_gt * eta * mass * a).epsilon(1e-15));
  mindlin<double>::history_type h{};
  const auto f = part.force(geometry<double>(overlap, v, 0.0, radius, mass), dt, 1e3, 0.0, h);
  CHECK(f.x() == Approx(-8e7 * a * v * dt - x_gt * eta * mass * a * v).epsilon(1e-14));
  // a rate and a per-radius coefficient add
  mindlin<double>::params p{};
  p.shear_modulus = 1e7;
  p.damping = 5;
  p.damping_per_radius = x_gt * eta;
  CHECK(mindlin<double>(p).dashpot(a, mass) == Approx(mass * (5 + x_gt * eta * a)).epsilon(1e-15));
}

TEST_CASE("mindlin: validation names the field", "[mindlin]") {
  using cohesive::invalid_parameter;
  const auto field_of = [](const mindlin<double>::params& p) -> std::string {
    try {
      mindlin<double> part(p);
      (void)part;
    } catch (const invalid_parameter& e) {
      return e.field();
    }
    return "";
  };
  mindlin<double>::params ok{};
  ok.shear_modulus = 1;
  CHECK(field_of(ok).empty());
  auto p = ok;
  p.shear_modulus = 0;
  CHECK(field_of(p) == "shear_modulus");
  p = ok;
  p.damping = -1;
  CHECK(field_of(p) == "damping");
  p = ok;
  p.friction = std::numeric_limits<double>::quiet_NaN();
  CHECK(field_of(p) == "friction");
  p = ok;
  p.damping_per_radius = std::numeric_limits<double>::infinity();
  CHECK(field_of(p) == "damping_per_radius");
  p = ok;
  p.unloading = static_cast<mindlin_unloading>(7);
  CHECK(field_of(p) == "unloading");
  CHECK_THROWS_AS(mindlin<double>::lammps_viscoelastic(1, -1, 1, 0.5), invalid_parameter);
}

TEST_CASE("mindlin: non-finite geometry gives a defined result", "[mindlin]") {
  const mindlin<double> part(plain(1e7, 0.5, 3.0));
  mindlin<double>::history_type h{};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // NaN overlap: no radius (k_t = 0), the dashpot alone acts
  const auto f = part.force(geometry<double>(nan, 1.0), 1e-6, 10.0, 0.0, h);
  CHECK(f.x() == Approx(-0.5 * 3.0));
  CHECK(h.radius == 0);
}

namespace {

/// batch_evaluate (lanes and a scalar tail) of contact<Normal, Tangential> in 3D against
/// contact::evaluate, contact by contact, one step at a time (the scalar histories carried into
/// the arrays): the normal force and history bit for bit, the spring–slider to rounding
/// (batch.hpp), the stored radius bit for bit. Overlaps walk across touch and, for JKR, the
/// held region in tension.
template <class Normal, class Tangential>
void check_mindlin_batch(const Normal& normal, const Tangential& tangential, double lo, double hi,
                         double scale, std::uint32_t seed) {
  using T = typename Normal::scalar_type;
  using C = contact<Normal, Tangential>;
  STATIC_REQUIRE(cohesive::detail::lane_contact<C> == cohesive::detail::packet_info<T>::vectorised);
  const C c(normal, tangential);
  const T dt = T(1e-4);
  const std::size_t n = 45;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi), w(-1, 1);
  std::vector<T> nx(n), ny(n), nz(n), d(n), dd(n), vx(n), vy(n), vz(n), ai(n), aj(n), me(n),
      re(n);
  std::vector<T> nh(n, T(0)), sx(n, T(0)), sy(n, T(0)), sz(n, T(0)), rad(n, T(0));
  std::vector<T> fx(n), fy(n), fz(n), tix(n), tiy(n), tiz(n), tjx(n), tjy(n), tjz(n), fn(n);
  std::vector<typename C::history_type> hist(n);
  int slipped = 0, stuck = 0, apart = 0, unloaded = 0;
  for (int step = 0; step < 200; ++step) {
    for (std::size_t i = 0; i < n; ++i) {
      // a random normal, a velocity partly along it (the rotation into the plane acts)
      vec3<T> nn(T(w(rng)), T(w(rng)), T(w(rng)) + T(2));
      nn.normalize();
      nx[i] = nn.x(); ny[i] = nn.y(); nz[i] = nn.z();
      d[i] = step % 10 == 0 || step == 0 ? T(u(rng) * scale) : d[i] + T(0.05 * w(rng) * scale);
      dd[i] = T(w(rng));
      const T slide = T(std::pow(10.0, 3.0 * w(rng)));  // from far below to far above the slip
      vx[i] = slide * T(w(rng)); vy[i] = slide * T(w(rng)); vz[i] = slide * T(w(rng)) * T(0.1);
      ai[i] = aj[i] = T(0.5);
      me[i] = T(0.5);
      re[i] = T(0.25);
    }
    cohesive::batch_geometry<T, 3> g{};
    g.normal[0] = nx.data(); g.normal[1] = ny.data(); g.normal[2] = nz.data();
    g.overlap = d.data();
    g.overlap_rate = dd.data();
    g.tangential_velocity[0] = vx.data(); g.tangential_velocity[1] = vy.data();
    g.tangential_velocity[2] = vz.data();
    g.arm_i = ai.data();
    g.arm_j = aj.data();
    g.effective_mass = me.data();
    g.effective_radius = re.data();
    cohesive::batch_contact_history<T, 3> h{nh.data(), {sx.data(), sy.data(), sz.data()},
                                            rad.data()};
    cohesive::batch_contact_result<T, 3> out{{fx.data(), fy.data(), fz.data()},
                                            {tix.data(), tiy.data(), tiz.data()},
                                            {tjx.data(), tjy.data(), tjz.data()},
                                            fn.data()};
    cohesive::batch_evaluate(c, n, g, dt, h, out);
    for (std::size_t i = 0; i < n; ++i) {
      contact_geometry<T, 3> one{};
      one.normal = vec3<T>(nx[i], ny[i], nz[i]);
      one.tangential_velocity = vec3<T>(vx[i], vy[i], vz[i]);
      one.relative_rotation = vec3<T>::Zero();
      one.overlap = d[i];
      one.overlap_rate = dd[i];
      one.arm_i = ai[i];
      one.arm_j = aj[i];
      one.effective_mass = me[i];
      one.effective_radius = re[i];
      const T radius_before = hist[i].tangential().radius;
      const auto r = c.evaluate(one, dt, hist[i]);
      const auto& th = hist[i].tangential();
      INFO("step " << step << ", contact " << i << ", δ = " << d[i]);
      CHECK(std::memcmp(&fn[i], &r.normal_force, sizeof(T)) == 0);
      CHECK(std::memcmp(&rad[i], &th.radius, sizeof(T)) == 0);
      T spring_len = T(0);
      for (int k = 0; k < 3; ++k) spring_len += th.spring[k] * th.spring[k];
      const T kt = T(8) * tangential.parameters().shear_modulus * th.radius;
      const T tol = T(64) * eps<T>() *
                    (std::fabs(r.normal_force) + normal.adhesion() + kt * std::sqrt(spring_len) +
                     r.force.norm());
      const T f[3] = {fx[i], fy[i], fz[i]}, s[3] = {sx[i], sy[i], sz[i]};
      for (int k = 0; k < 3; ++k) {
        CHECK(std::fabs(f[k] - r.force[k]) <= tol);
        CHECK(std::fabs(s[k] - th.spring[k]) * kt <= tol);
      }
      CHECK(std::fabs(tiy[i] - r.torque_i[1]) <= tol);
      CHECK(std::fabs(tjz[i] - r.torque_j[2]) <= tol);
      if (th.radius == T(0)) {
        ++apart;
      } else {
        const T ft = (r.force - r.normal_force * one.normal).norm();
        const T limit = tangential.slider_limit(
            normal.elastic_force(one.overlap, hist[i].normal()), normal.adhesion());
        (ft >= limit * (T(1) - T(1e-3)) ? slipped : stuck) += 1;
        if (th.radius < radius_before) ++unloaded;
      }
      // one step compared at a time: the scalar histories into the arrays
      if constexpr (!std::is_empty<typename Normal::history_type>::value)
        std::memcpy(&nh[i], &hist[i].normal(), sizeof(T));
      sx[i] = th.spring[0]; sy[i] = th.spring[1]; sz[i] = th.spring[2];
      rad[i] = th.radius;
    }
  }
  CHECK(slipped > 300);
  CHECK(stuck > 300);
  CHECK(apart > 300);
  CHECK(unloaded > 300);
}

}  // namespace

TEMPLATE_TEST_CASE("mindlin: batch_evaluate in lanes equals contact::evaluate",
                   "[mindlin][batch]", float, double) {
  using T = TestType;
  // Hertz radius from the geometry, both unloading rules, a dashpot of both kinds
  const dmt_hertz<T> hertz(T(1e6), T(100), T(3));
  auto p = plain(T(4e5), T(0.5), T(2));
  p.damping_per_radius = T(30);
  check_mindlin_batch(hertz, mindlin<T>(p), -0.3, 1.0, 0.004, 1u);
  p.unloading = mindlin_unloading::rescale;
  check_mindlin_batch(hertz, mindlin<T>(p), -0.3, 1.0, 0.004, 2u);
  // the JKR law's own radius: held in tension down to −δ_c
  const jkr<T> full = make_jkr<T>();
  check_mindlin_batch(full, cohesive::mindlin_for<3>(full, p), -1.5, 3.0,
                      double(full.critical_overlap()), 3u);
}
