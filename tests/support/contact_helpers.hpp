// tests/support/contact_helpers.hpp: shared machinery of the whole-contact tests
// (tests/unit/test_contact*.cpp): random numbers and rotations, two-body states, the
// compositions under test with paper-typical parameters, access to the parts' histories, the
// independent Coulomb limits, random step sequences and a velocity-Verlet integrator.
//
// Units throughout: particle diameter d = 1 (R = 1/2), mass of one particle m = 1, g = 1
// (docs/models.md, the Hookean-JKR column of the first table: k_n = 2e5 mg/d, N_c = 100 mg,
// Q = 10). Every parameter below is a dyadic rational with at most 24 significant bits, so that
// the float and the double instances of a law hold exactly the same values and
// float-versus-double differences measure rounding only.
#pragma once

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <cohesive/contact.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/rolling.hpp>
#include <cohesive/tangential.hpp>
#include <cohesive/twisting.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>

namespace contact_test {

using cohesive::angular_t;
using cohesive::contact;
using cohesive::contact_geometry;
using cohesive::contact_result;
using cohesive::coulomb_limit;
using cohesive::none;
using cohesive::power_breakdown;
using cohesive::vector_t;

// ---- random numbers -------------------------------------------------------------------------

class random_source {
 public:
  explicit random_source(std::uint64_t seed) : engine_(seed) {}
  /// Uniform on (0, 1).
  double uniform() {
    return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1p-53;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double log_uniform(double lo, double hi) {
    return std::exp(uniform(std::log(lo), std::log(hi)));
  }
  bool chance(double p) { return uniform() < p; }
  double normal() {  // Box–Muller
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }
  template <int Dim>
  Eigen::Matrix<double, Dim, 1> gaussian_vector() {
    Eigen::Matrix<double, Dim, 1> v;
    for (int k = 0; k < Dim; ++k) v[k] = normal();
    return v;
  }
  template <int Dim>
  Eigen::Matrix<double, Dim, 1> unit_vector() {
    Eigen::Matrix<double, Dim, 1> v = gaussian_vector<Dim>();
    while (!(v.norm() > 1e-3)) v = gaussian_vector<Dim>();
    return v / v.norm();
  }

 private:
  std::mt19937_64 engine_;
};

/// A uniformly random proper rotation (det = +1): from a random unit quaternion (Shoemake) in 3D,
/// a random angle in 2D.
template <int Dim>
Eigen::Matrix<double, Dim, Dim> random_rotation(random_source& r) {
  const double two_pi = 2.0 * 3.14159265358979323846;
  Eigen::Matrix<double, Dim, Dim> q;
  if constexpr (Dim == 2) {
    const double a = r.uniform(0.0, two_pi);
    q << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  } else {
    const double u1 = r.uniform(), u2 = r.uniform(), u3 = r.uniform();
    const double x = std::sqrt(1 - u1) * std::sin(two_pi * u2);
    const double y = std::sqrt(1 - u1) * std::cos(two_pi * u2);
    const double z = std::sqrt(u1) * std::sin(two_pi * u3);
    const double w = std::sqrt(u1) * std::cos(two_pi * u3);
    q << 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),  //
        2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),    //
        2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y);
  }
  return q;
}

// ---- angular quantities: a 3-vector in 3D, a scalar in 2D --------------------------------

template <class S, class = std::enable_if_t<std::is_floating_point<S>::value>>
S angular_norm(S w) { return std::fabs(w); }
template <class E>
typename E::Scalar angular_norm(const Eigen::MatrixBase<E>& w) { return w.norm(); }

/// A rotation acts on an angular velocity or torque as on a vector in 3D (proper rotations:
/// pseudovectors transform like vectors) and leaves the 2D scalar unchanged.
template <class S, class M>
S rotate_angular(const M& /*q*/, S w) { return w; }
template <class S, class M>
vector_t<S, 3> rotate_angular(const M& q, const vector_t<S, 3>& w) { return (q * w).eval(); }

inline double to_double(double v) { return v; }
inline double to_double(float v) { return static_cast<double>(v); }
template <class E>
auto to_double(const Eigen::MatrixBase<E>& v) {
  return v.template cast<double>().eval();
}

// ---- two-body states ---------------------------------------------------------------------

template <class S, int Dim>
struct body {
  vector_t<S, Dim> x, v;
  angular_t<S, Dim> w;
  S radius, mass;
};

template <class S, int Dim>
struct pair_state {
  body<S, Dim> i, j;

  template <class T>
  pair_state<T, Dim> cast() const {
    pair_state<T, Dim> p;
    cast_body(i, p.i);
    cast_body(j, p.j);
    return p;
  }

 private:
  template <class T>
  static void cast_body(const body<S, Dim>& b, body<T, Dim>& o) {
    o.x = b.x.template cast<T>();
    o.v = b.v.template cast<T>();
    if constexpr (Dim == 3) o.w = b.w.template cast<T>();
    else o.w = static_cast<T>(b.w);
    o.radius = static_cast<T>(b.radius);
    o.mass = static_cast<T>(b.mass);
  }
};

/// The geometry of the pair. A body j of infinite radius is a flat wall through x_j with normal
/// e_x (the convention of `oblique_collision`), moving at v_j: `make_wall_geometry`.
template <class S, int Dim>
contact_geometry<S, Dim> geometry_of(const pair_state<S, Dim>& p) {
  if (std::isinf(p.j.radius))
    return cohesive::make_wall_geometry<S, Dim>(p.i.x, p.i.v, p.i.w, p.i.radius, p.i.mass, p.j.x,
                                                vector_t<S, Dim>::UnitX(), p.j.v);
  return cohesive::make_geometry<S, Dim>(p.i.x, p.j.x, p.i.v, p.j.v, p.i.w, p.j.w, p.i.radius,
                                         p.j.radius, p.i.mass, p.j.mass);
}

/// The state seen in a frame rotated by q (proper) and shifted by c: x → q x + c, v → q v,
/// ω → q ω (3D), radii and masses unchanged.
template <class S, int Dim, class M, class V>
pair_state<S, Dim> transformed(const pair_state<S, Dim>& p, const M& q, const V& c) {
  pair_state<S, Dim> o = p;
  for (body<S, Dim>* b : {&o.i, &o.j}) {
    b->x = (q * b->x + c).eval();
    b->v = (q * b->v).eval();
    b->w = rotate_angular<S>(q, b->w);
  }
  return o;
}

/// i and j exchanged.
template <class S, int Dim>
pair_state<S, Dim> swapped(const pair_state<S, Dim>& p) {
  pair_state<S, Dim> o;
  o.i = p.j;
  o.j = p.i;
  return o;
}

// ---- the parts' histories ----------------------------------------------------------------

template <class C>
using history_of = typename C::history_type;

template <class C>
constexpr bool has_tangential_state =
    !std::is_empty<typename C::tangential_type::history_type>::value;
template <class C>
constexpr bool has_rolling_state = !std::is_empty<typename C::rolling_type::history_type>::value;
template <class C>
constexpr bool has_twisting_state =
    !std::is_empty<typename C::twisting_type::history_type>::value;
template <class C>
constexpr bool has_normal_state = !std::is_empty<typename C::normal_type::history_type>::value;

/// Mutable access to one part's stored history (the slots of contact<>::history_type are public
/// bases; a host that migrates or rotates histories uses the same access).
template <class C>
auto& tangential_state(history_of<C>& h) {
  return static_cast<typename history_of<C>::tangential_slot&>(h).value;
}
template <class C>
auto& rolling_state(history_of<C>& h) {
  return static_cast<typename history_of<C>::rolling_slot&>(h).value;
}
template <class C>
auto& twisting_state(history_of<C>& h) {
  return static_cast<typename history_of<C>::twisting_slot&>(h).value;
}
template <class C>
auto& normal_state(history_of<C>& h) {
  return static_cast<typename history_of<C>::normal_slot&>(h).value;
}

/// The stored spring vectors as Eigen vectors (zero when the part has no state).
template <class C, int Dim>
vector_t<typename C::scalar_type, Dim> spring_of(const history_of<C>& h) {
  using S = typename C::scalar_type;
  if constexpr (has_tangential_state<C>) {
    return Eigen::Map<const vector_t<S, Dim>>(h.tangential().spring);
  } else {
    return vector_t<S, Dim>::Zero();
  }
}
template <class C, int Dim>
vector_t<typename C::scalar_type, Dim> rolling_of(const history_of<C>& h) {
  using S = typename C::scalar_type;
  if constexpr (has_rolling_state<C>) {
    return Eigen::Map<const vector_t<S, Dim>>(h.rolling().displacement);
  } else {
    return vector_t<S, Dim>::Zero();
  }
}
template <class C>
typename C::scalar_type twist_of(const history_of<C>& h) {
  if constexpr (has_twisting_state<C>) return h.twisting().angle;
  else return typename C::scalar_type(0);
}

template <class C, int Dim>
void set_spring(history_of<C>& h, const vector_t<typename C::scalar_type, Dim>& s) {
  if constexpr (has_tangential_state<C>)
    for (int k = 0; k < Dim; ++k) tangential_state<C>(h).spring[k] = s[k];
}
template <class C, int Dim>
void set_rolling(history_of<C>& h, const vector_t<typename C::scalar_type, Dim>& s) {
  if constexpr (has_rolling_state<C>)
    for (int k = 0; k < Dim; ++k) rolling_state<C>(h).displacement[k] = s[k];
}
template <class C>
void set_twist(history_of<C>& h, typename C::scalar_type a) {
  if constexpr (has_twisting_state<C>) twisting_state<C>(h).angle = a;
}

/// True when every byte of the stateful parts equals those of a fresh `{}` history.
template <class C>
bool is_fresh(const history_of<C>& h) {
  if constexpr (std::is_empty<history_of<C>>::value) {
    return true;
  } else {
    const history_of<C> fresh{};
    return std::memcmp(&h, &fresh, sizeof h) == 0;
  }
}

// ---- the parameters (d = m = g = 1) --------------------------------------------------------

constexpr double particle_radius = 0.5;
constexpr double particle_mass = 1.0;
constexpr double time_step = 0x1p-13;  // 1.22e-4, below every law's recommended_time_step here

/// Normal laws: Hookean-JKR k_n = 2e5, N_c = 100, γ_n = 44.75 (Q = 10.0 for m = 1); Hertzian-DMT
/// k_n = 1e6, N_c = 100, γ_n = 804 (Q = 10.0); hysteretic k_n = 2e5, k'_n = 4e5, N_c = 100,
/// γ_n = 44.75.
template <class S>
cohesive::jkr_hooke<S> jkr_law(double damping = 44.75) {
  return cohesive::jkr_hooke<S>(S(2e5), S(100), static_cast<S>(damping));
}
template <class S>
cohesive::dmt_hertz<S> dmt_law(double damping = 804) {
  return cohesive::dmt_hertz<S>(S(1e6), S(100), static_cast<S>(damping));
}
template <class S>
cohesive::dmt_hooke_hysteretic<S> hysteretic_law(double damping = 44.75) {
  return cohesive::dmt_hooke_hysteretic<S>(S(2e5), S(4e5), S(100), static_cast<S>(damping));
}

/// Tangential spring and rate for each law: k_t ≈ (2/7) of the normal stiffness (for the
/// Hertzian law its tangent stiffness (3/2) k_n δ_eq^{1/2} at δ_eq), γ_t ≈ the normal rate.
struct tangential_numbers {
  double stiffness, damping;
};
template <class Law>
tangential_numbers tangential_for() {
  if constexpr (std::is_same<Law, cohesive::dmt_hertz<typename Law::scalar_type>>::value)
    return {19904.0, 37.25};
  else
    return {57140.0, 44.75};
}

/// Builders of every part, for law `Law` in dimension Dim.
template <class Law, int Dim>
struct parts {
  using S = typename Law::scalar_type;
  using cs = cohesive::cundall_strack<S, Dim>;
  using vc = cohesive::viscous_coulomb<S, Dim>;
  using rs = cohesive::rolling_sds<S, Dim>;
  using ts = cohesive::twisting_sds<S>;
  using tm = cohesive::twisting_marshall<S>;

  static cs cundall_strack(coulomb_limit rule = coulomb_limit::thornton, double damping_scale = 1) {
    const auto t = tangential_for<Law>();
    return cs(S(t.stiffness), static_cast<S>(t.damping * damping_scale), S(0.5), rule);
  }
  static vc viscous(coulomb_limit rule = coulomb_limit::thornton) {
    return vc(S(tangential_for<Law>().damping), S(0.5), rule);
  }
  /// k_r = k_t/4, γ_r = 5.5 force·time/length, μ_r = 0.125.
  static rs rolling(coulomb_limit rule = coulomb_limit::thornton, double damping_scale = 1) {
    return rs(S(tangential_for<Law>().stiffness / 4), static_cast<S>(5.5 * damping_scale), S(0.125),
              rule);
  }
  /// k_tw = 100 torque/rad, γ_tw = 1/32 torque·time, μ_tw = 1/64 length.
  static ts twisting(coulomb_limit rule = coulomb_limit::thornton, double damping_scale = 1) {
    return ts(S(100), static_cast<S>(0.03125 * damping_scale), S(0.015625), rule);
  }
  static tm marshall(coulomb_limit rule = coulomb_limit::thornton, double damping_scale = 1) {
    return tm(cundall_strack(rule, damping_scale));
  }
};

/// The compositions under test, by index: normal only, + Cundall–Strack, + viscous-Coulomb,
/// + CS + rolling, rolling only, and in 3D + CS + rolling + twisting sds, + CS + twisting
/// marshall, twisting sds only.
template <int Dim>
constexpr int composition_count = Dim == 3 ? 8 : 5;

template <int I, int Dim, class Law>
auto make_composition(const Law& law, coulomb_limit rule, double damping_scale) {
  using P = parts<Law, Dim>;
  using cs = typename P::cs;
  using vc = typename P::vc;
  using rs = typename P::rs;
  if constexpr (I == 0) {
    return contact<Law>(law);
  } else if constexpr (I == 1) {
    return contact<Law, cs>(law, P::cundall_strack(rule, damping_scale));
  } else if constexpr (I == 2) {
    return contact<Law, vc>(law, P::viscous(rule));
  } else if constexpr (I == 3) {
    return contact<Law, cs, rs>(law, P::cundall_strack(rule, damping_scale),
                                P::rolling(rule, damping_scale));
  } else if constexpr (I == 4) {
    return contact<Law, none, rs>(law, none{}, P::rolling(rule, damping_scale));
  } else if constexpr (I == 5) {
    return contact<Law, cs, rs, typename P::ts>(law, P::cundall_strack(rule, damping_scale),
                                                P::rolling(rule, damping_scale),
                                                P::twisting(rule, damping_scale));
  } else if constexpr (I == 6) {
    return contact<Law, cs, none, typename P::tm>(law, P::cundall_strack(rule, damping_scale),
                                                  none{}, P::marshall(rule, damping_scale));
  } else {
    return contact<Law, none, none, typename P::ts>(law, none{}, none{},
                                                    P::twisting(rule, damping_scale));
  }
}

inline const char* composition_name(int i) {
  static const char* const names[] = {
      " normal only", " + cundall_strack", " + viscous_coulomb", " + cundall_strack + rolling_sds",
      " + rolling_sds only", " + cundall_strack + rolling_sds + twisting_sds",
      " + cundall_strack + twisting_marshall", " + twisting_sds only"};
  return names[i];
}

namespace detail {
template <int Dim, class Law, class F, int... I>
void each_composition(const Law& law, const std::string& law_name, F& f, coulomb_limit rule,
                      double damping_scale, std::integer_sequence<int, I...>) {
  (f(law_name + composition_name(I), make_composition<I, Dim>(law, rule, damping_scale)), ...);
}
template <int Dim, class LawA, class LawB, class F, int... I>
void each_composition_pair(const LawA& a, const LawB& b, const std::string& law_name, F& f,
                           std::integer_sequence<int, I...>) {
  (f(law_name + composition_name(I), make_composition<I, Dim>(a, coulomb_limit::thornton, 1.0),
     make_composition<I, Dim>(b, coulomb_limit::thornton, 1.0)),
   ...);
}
}  // namespace detail

/// Calls f(name, contact) for each composition of normal law `law` in dimension Dim.
template <int Dim, class Law, class F>
void for_each_composition(const Law& law, const char* law_name, F&& f,
                          coulomb_limit rule = coulomb_limit::thornton, double damping_scale = 1) {
  detail::each_composition<Dim>(law, std::string(law_name), f, rule, damping_scale,
                                std::make_integer_sequence<int, composition_count<Dim>>{});
}

/// Calls f(name, contact_a, contact_b) for each composition built on law a and on law b (the
/// same law in two precisions).
template <int Dim, class LawA, class LawB, class F>
void for_each_composition_pair(const LawA& a, const LawB& b, const char* law_name, F&& f) {
  detail::each_composition_pair<Dim>(a, b, std::string(law_name), f,
                                     std::make_integer_sequence<int, composition_count<Dim>>{});
}

/// The same over the three normal laws.
template <int Dim, class S, class F>
void for_each_composition_all_laws(F&& f, coulomb_limit rule = coulomb_limit::thornton,
                                   double damping_scale = 1) {
  for_each_composition<Dim>(jkr_law<S>(), "jkr_hooke", f, rule, damping_scale);
  for_each_composition<Dim>(dmt_law<S>(), "dmt_hertz", f, rule, damping_scale);
  for_each_composition<Dim>(hysteretic_law<S>(), "dmt_hooke_hysteretic", f, rule, damping_scale);
}

// ---- independent Coulomb limits (coulomb.hpp restated from docs/contact.md) ---------------

inline double critical_normal_force(coulomb_limit rule, double elastic, double adhesion) {
  switch (rule) {
    case coulomb_limit::thornton: return std::fabs(elastic + 2 * adhesion);
    case coulomb_limit::repulsive: return std::max(elastic + adhesion, 0.0);
    case coulomb_limit::net: return std::max(elastic, 0.0);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// ---- random step sequences -----------------------------------------------------------------

/// Random two-body configurations, one per step, that a contact sees over a sequence: the normal
/// drifts (and now and then turns by a large angle), the overlap drifts in [2e-4, 2e-2] with
/// jumps (a deep contact released at once) and losses (δ < 0, the contact breaks and later forms
/// again), velocities are held for a while (so that springs load up to sliding), reversed
/// (sign flips) or drawn anew, with speeds log-uniform in [1e-2, 30].
template <int Dim>
class sequence {
 public:
  using vec = Eigen::Matrix<double, Dim, 1>;
  explicit sequence(random_source& r, double translation = 0) : r_(r) {
    radius_i_ = r_.uniform(0.3, 0.7);
    radius_j_ = r_.chance(0.15) ? r_.uniform(20, 100) : r_.uniform(0.3, 0.7);
    mass_i_ = r_.uniform(0.5, 2.0);
    mass_j_ = r_.chance(0.15) ? std::numeric_limits<double>::infinity() : r_.uniform(0.5, 2.0);
    origin_ = translation * r_.gaussian_vector<Dim>();
    normal_ = r_.unit_vector<Dim>();
    overlap_ = r_.log_uniform(2e-4, 2e-2);
    redraw_velocities();
  }

  /// The next configuration (in double; cast as needed).
  pair_state<double, Dim> next() {
    // normal
    if (r_.chance(0.04)) normal_ = r_.unit_vector<Dim>();
    else {
      normal_ += 0.05 * r_.gaussian_vector<Dim>();
      normal_ /= normal_.norm();
    }
    // overlap
    if (r_.chance(0.08)) overlap_ = -r_.log_uniform(1e-4, 1e-2);  // lost
    else if (!(overlap_ > 0) || r_.chance(0.08)) overlap_ = r_.log_uniform(2e-4, 2e-2);
    else {
      // a log-normal drift reflected (not clamped: no exact repeats of δ) at the range's ends
      double l = std::log(overlap_) + 0.2 * r_.normal();
      const double lo = std::log(2e-4), hi = std::log(2e-2);
      if (l > hi) l = 2 * hi - l;
      if (l < lo) l = 2 * lo - l;
      overlap_ = std::exp(l);
    }
    // velocities
    const double u = r_.uniform();
    if (u < 0.15) redraw_velocities();
    else if (u < 0.3) {
      vi_ = -vi_;
      vj_ = -vj_;
      wi_ = -wi_;
      wj_ = -wj_;
    }
    pair_state<double, Dim> p;
    p.i.radius = radius_i_;
    p.j.radius = radius_j_;
    p.i.mass = mass_i_;
    p.j.mass = mass_j_;
    p.j.x = origin_ + 0.1 * r_.gaussian_vector<Dim>();
    p.i.x = p.j.x + (radius_i_ + radius_j_ - overlap_) * normal_;
    p.i.v = vi_;
    p.j.v = vj_;
    set_w(p.i.w, wi_);
    set_w(p.j.w, wj_);
    return p;
  }

  double mass_i() const { return mass_i_; }

 private:
  using wvec = Eigen::Matrix<double, 3, 1>;
  void redraw_velocities() {
    vi_ = r_.log_uniform(1e-2, 30) * r_.unit_vector<Dim>();
    vj_ = r_.log_uniform(1e-2, 30) * r_.unit_vector<Dim>();
    wi_ = r_.log_uniform(1e-2, 60) * r_.unit_vector<3>();
    wj_ = r_.log_uniform(1e-2, 60) * r_.unit_vector<3>();
  }
  static void set_w(double& w, const wvec& v) { w = v.z(); }
  static void set_w(Eigen::Matrix<double, 3, 1>& w, const wvec& v) { w = v; }

  random_source& r_;
  double radius_i_, radius_j_, mass_i_, mass_j_, overlap_;
  vec origin_, normal_, vi_, vj_;
  wvec wi_, wj_;
};

// ---- velocity Verlet for two spheres --------------------------------------------------------

/// Kinetic energy, translational + rotational, with I = (2/5) m R² (an infinite mass at rest
/// contributes nothing).
template <class S, int Dim>
double kinetic_energy(const pair_state<S, Dim>& p) {
  double e = 0;
  for (const body<S, Dim>* b : {&p.i, &p.j}) {
    const double m = to_double(b->mass);
    if (!std::isfinite(m)) continue;
    const double inertia = 0.4 * m * to_double(b->radius) * to_double(b->radius);
    const double w = angular_norm(b->w);
    e += 0.5 * m * to_double(b->v).squaredNorm() + 0.5 * inertia * w * w;
  }
  return e;
}

/// One step of velocity Verlet with rotation (as LAMMPS fix nve/sphere): half kick with the old
/// forces, drift, forces at the new positions with the half-step velocities, half kick.
/// `force`/`torque_i`/`torque_j` hold the forces of the previous call on entry and the new ones
/// on exit. Bodies of infinite mass do not move.
template <class S, int Dim>
struct verlet {
  using vec = vector_t<S, Dim>;
  using ang = angular_t<S, Dim>;
  vec force = vec::Zero();
  ang torque_i = cohesive::detail::zero_angular<S, Dim>();
  ang torque_j = cohesive::detail::zero_angular<S, Dim>();

  static void kick(body<S, Dim>& b, const vec& f, const ang& t, S half_dt) {
    if (!std::isfinite(b.mass)) return;
    const S inertia = S(2) / S(5) * b.mass * b.radius * b.radius;
    b.v += (half_dt / b.mass) * f;
    b.w += (half_dt / inertia) * t;
  }

  /// Returns the geometry the forces were evaluated at (the new positions, half-step velocities).
  template <class Contact, class Power>
  contact_geometry<S, Dim> step(const Contact& c, pair_state<S, Dim>& p, history_of<Contact>& h,
                                S dt, Power* power) {
    const S half = dt / S(2);
    kick(p.i, force, torque_i, half);
    kick(p.j, vec(-force), torque_j, half);
    if (std::isfinite(p.i.mass)) p.i.x += dt * p.i.v;
    if (std::isfinite(p.j.mass)) p.j.x += dt * p.j.v;
    const contact_geometry<S, Dim> g = geometry_of(p);
    contact_result<S, Dim> r;
    if constexpr (std::is_same<Power, void>::value) r = c.evaluate(g, dt, h);
    else r = c.evaluate(g, dt, h, *power);
    force = r.force;
    torque_i = r.torque_i;
    torque_j = r.torque_j;
    kick(p.i, force, torque_i, half);
    kick(p.j, vec(-force), torque_j, half);
    return g;
  }
};

}  // namespace contact_test

namespace contact_test {

/// The springs' part of stored_energy (what a contact loses when it breaks).
template <class Contact, int Dim>
double springs_energy(const Contact& c, const history_of<Contact>& h,
                      const contact_geometry<typename Contact::scalar_type, Dim>& g) {
  using S = typename Contact::scalar_type;
  double e = 0;
  if constexpr (has_tangential_state<Contact>)
    e += 0.5 * to_double(c.tangential().parameters().stiffness) *
         to_double(spring_of<Contact, Dim>(h).squaredNorm());
  if constexpr (has_rolling_state<Contact>)
    e += 0.5 * to_double(c.rolling().parameters().stiffness) *
         to_double(rolling_of<Contact, Dim>(h).squaredNorm());
  if constexpr (has_twisting_state<Contact>) {
    using W = typename Contact::twisting_type;
    double k = to_double(c.twisting().parameters().stiffness);
    if constexpr (std::is_same<W, cohesive::twisting_marshall<S>>::value)
      k *= 0.5 * to_double(g.effective_radius) * std::max(to_double(g.overlap), 0.0);
    const double phi = to_double(twist_of<Contact>(h));
    e += 0.5 * k * phi * phi;
  }
  return e;
}

/// The elastic energy a contact stores: the normal law's −U (its `separation_work`, negated) and
/// the springs ½ k_t |ξ|², ½ k_r |ψ|², ½ k_tw φ² (marshall: k_tw = ½ k_t R_eff δ).
template <class Contact, int Dim>
double stored_energy(const Contact& c, const history_of<Contact>& h,
                     const contact_geometry<typename Contact::scalar_type, Dim>& g) {
  using S = typename Contact::scalar_type;
  if (!(g.overlap > S(0))) return 0;
  double e = -to_double(c.normal().separation_work(g.overlap, h.normal()));
  e += springs_energy<Contact, Dim>(c, h, g);
  return e;
}

/// What an oblique collision did.
struct collision_record {
  double initial_energy = 0;     ///< kinetic, translational + rotational
  double final_energy = 0;       ///< kinetic at the end
  double final_mechanical = 0;   ///< kinetic + stored (stored_energy) at the end
  double max_mechanical = 0;     ///< the largest kinetic + stored over the run
  double dissipated = 0;         ///< Σ power.total() dt over the steps
  double released = 0;           ///< springs' energy dropped when the contact broke
  double min_power_term = 0;     ///< the most negative single term seen, over all steps
  bool separated = false;        ///< ended apart (false: still in contact at the time limit)
  int steps = 0;
  double normal_speed = 0;       ///< rebound velocity along the line of centres (> 0 receding)
  double tangential_speed = 0;   ///< |relative contact-point velocity| in the tangent plane
  double impact_normal_speed = 0;
};

/// Two spheres (or a sphere and a flat wall: `wall` makes j the plane x = 0, of infinite mass and
/// radius, through make_wall_geometry)
/// meeting with relative speed `speed` at `angle_deg` from the line of centres, j at rest, in
/// the centre-of-mass frame; i may spin (about z) at `spin`. They start 4 steps before touching;
/// the run stops at the first step after separation (δ ≤ 0 and receding) or after `max_steps`.
template <int Dim = 3, class Contact>
collision_record oblique_collision(const Contact& c, double angle_deg, double speed, double dt,
                                   bool wall = false, double spin = 0, int max_steps = 20000) {
  using S = typename Contact::scalar_type;
  using vec = vector_t<S, Dim>;
  const double pi = 3.14159265358979323846;
  const double a = angle_deg * pi / 180;
  pair_state<S, Dim> p;
  p.i.radius = S(particle_radius);
  p.i.mass = S(particle_mass);
  p.j.radius = wall ? std::numeric_limits<S>::infinity() : S(particle_radius);
  p.j.mass = wall ? std::numeric_limits<S>::infinity() : S(particle_mass);
  vec u = vec::Zero();
  u[0] = static_cast<S>(-speed * std::cos(a));
  u[1] = static_cast<S>(-speed * std::sin(a));
  const S share_i = wall ? S(1) : p.j.mass / (p.i.mass + p.j.mass);
  p.i.v = share_i * u;
  p.j.v = wall ? vec(vec::Zero()) : vec(-(S(1) - share_i) * u);
  const S back = S(4) * static_cast<S>(dt);
  vec touch = vec::Zero();
  touch[0] = wall ? p.i.radius : p.i.radius + p.j.radius;  // i touches j (or the plane x = 0)
  p.i.x = touch - back * p.i.v;
  p.j.x = -back * p.j.v;
  if constexpr (Dim == 3) {
    p.i.w = vector_t<S, 3>(0, 0, static_cast<S>(spin));
    p.j.w = vector_t<S, 3>::Zero();
  } else {
    p.i.w = static_cast<S>(spin);
    p.j.w = S(0);
  }
  collision_record rec;
  rec.initial_energy = kinetic_energy(p);
  rec.max_mechanical = rec.initial_energy;
  rec.impact_normal_speed = speed * std::cos(a);
  verlet<S, Dim> integrator;
  history_of<Contact> h{};
  bool touched = false;
  const S sdt = static_cast<S>(dt);
  contact_geometry<S, Dim> g_prev = geometry_of(p);
  for (int k = 0; k < max_steps; ++k) {
    const history_of<Contact> h_prev = h;
    power_breakdown<S> pw;
    // δ, the normal and the history at the step's evaluation (positions are final; the
    // velocities there are the half-step ones, which the energy below does not use)
    const contact_geometry<S, Dim> g = integrator.step(c, p, h, sdt, &pw);
    ++rec.steps;
    rec.dissipated += to_double(pw.total()) * dt;
    for (const S term : {pw.normal_damping, pw.hysteresis, pw.tangential, pw.rolling, pw.twisting})
      rec.min_power_term = std::min(rec.min_power_term, to_double(term));
    const double mech = kinetic_energy(p) + stored_energy<Contact, Dim>(c, h, g);
    rec.max_mechanical = std::max(rec.max_mechanical, mech);
    if (g.overlap > S(0)) touched = true;
    if (touched && !(g.overlap > S(0)) && g_prev.overlap > S(0))
      rec.released += springs_energy<Contact, Dim>(c, h_prev, g_prev);
    g_prev = g;
    if (touched && !(g.overlap > S(0)) && g.overlap_rate < S(0)) {
      rec.separated = true;
      rec.normal_speed = -to_double(g.overlap_rate);
      rec.tangential_speed = to_double(g.tangential_velocity.norm());
      break;
    }
  }
  rec.final_energy = kinetic_energy(p);
  rec.final_mechanical = rec.final_energy + stored_energy<Contact, Dim>(c, h, geometry_of(p));
  return rec;
}

}  // namespace contact_test

namespace contact_test {

/// The worst of many comparisons err <= tol, kept with a description, so that a test makes one
/// CHECK per sequence (Catch2 is slow with millions of assertions) and still says where it failed.
struct worst_case {
  double ratio = 0;   ///< max err/tol seen (> 1: failed)
  std::string where;  ///< what was compared there
  long count = 0;
  template <class Describe>
  void update(double err, double tol, Describe&& describe) {
    ++count;
    const double r = tol > 0 ? err / tol : (err > 0 || std::isnan(err) ? HUGE_VAL : 0.0);
    if (r > ratio || std::isnan(err)) {
      ratio = std::isnan(err) ? HUGE_VAL : r;
      char buf[160];
      std::snprintf(buf, sizeof buf, " | err %.6e tol %.6e", err, tol);
      where = std::string(describe()) + buf;
    }
  }
  bool ok() const { return ratio <= 1; }
  /// With COHESIVE_TEST_VERBOSE set, prints the margin (how close to its tolerance a check came).
  void report(const std::string& what) const {
    if (std::getenv("COHESIVE_TEST_VERBOSE"))
      std::printf("%-70s worst err/tol %.3g over %ld comparisons (%s)\n", what.c_str(), ratio, count,
                  where.c_str());
  }
};

}  // namespace contact_test
