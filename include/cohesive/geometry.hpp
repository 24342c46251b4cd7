// cohesive/geometry.hpp: the geometry and kinematics of a contact between two spheres, 2D and 3D.
//
// Conventions (docs/contact.md):
//   n      unit normal from j to i, n = (x_i − x_j)/|x_i − x_j|; the force on i is N n + F_t
//   δ      overlap R_i + R_j − |x_i − x_j|, > 0 in contact
//   a_i    lever arm from the centre of i to the contact point, a_i = R_i − δ/2 (likewise a_j)
//   v_c    velocity of i's material point at the contact relative to j's:
//          v_c = v_i − v_j − (a_i ω_i + a_j ω_j) × n
//   δ̇      = −v_c·n, > 0 while approaching;   v_t = v_c − (v_c·n) n, the sliding velocity
//   R_eff = 1/(1/R_i + 1/R_j), m_eff = 1/(1/m_i + 1/m_j) (an infinite R_j or m_j gives R_i, m_i)
// A flat wall is not a sphere of infinite radius at a finite centre: use `make_wall_geometry`,
// the R_j → ∞ limit of the sphere–sphere geometry (same n, δ, δ̇, v_t and lever arm a_i).
// In 2D (Dim = 2) positions and velocities have two components and the angular velocity is a
// scalar (about the out-of-plane axis); ω × r = ω (−r_y, r_x).
// Coincident centres (|x_i − x_j| = 0) give n = e_x: the result stays finite. The distance is
// computed without squaring overflow or underflow (detail::stable_norm), so centres up to the
// type's range apart (float: 3.4e38, not 1.8e19) or as close as its subnormals are resolved.
// Out of domain: a non-finite position, velocity, radius or mass gives a non-finite geometry
// (no trap, no exception); a zero or negative radius or mass is not checked (R_eff, m_eff are
// then meaningless).
#pragma once

#include <Eigen/Core>
#include <type_traits>

#include "config.hpp"
#include "math.hpp"
#include "normal_law.hpp"

namespace cohesive {

template <class Scalar, int Dim>
using vector_t = Eigen::Matrix<Scalar, Dim, 1>;

/// The angular velocity (and torque) type: a 3-vector in 3D, a scalar in 2D.
template <class Scalar, int Dim>
using angular_t = std::conditional_t<Dim == 3, vector_t<Scalar, 3>, Scalar>;

namespace detail {

/// ω × r (written out: Eigen's cross() needs <Eigen/Geometry>).
template <class Scalar>
COHESIVE_HD inline vector_t<Scalar, 3> cross(const vector_t<Scalar, 3>& w,
                                             const vector_t<Scalar, 3>& r) noexcept {
  return vector_t<Scalar, 3>(w.y() * r.z() - w.z() * r.y(), w.z() * r.x() - w.x() * r.z(),
                             w.x() * r.y() - w.y() * r.x());
}
template <class Scalar>
COHESIVE_HD inline vector_t<Scalar, 2> cross(Scalar w, const vector_t<Scalar, 2>& r) noexcept {
  return vector_t<Scalar, 2>(-w * r.y(), w * r.x());
}
/// a × b as a torque (a 3-vector in 3D, the out-of-plane scalar in 2D).
template <class Scalar>
COHESIVE_HD inline Scalar cross(const vector_t<Scalar, 2>& a, const vector_t<Scalar, 2>& b) noexcept {
  return a.x() * b.y() - a.y() * b.x();
}
}  // namespace detail

/// The zero angular velocity or torque: the zero 3-vector in 3D, 0 in 2D.
template <class Scalar, int Dim>
COHESIVE_HD inline angular_t<Scalar, Dim> zero_angular() noexcept {
  if constexpr (Dim == 3) return vector_t<Scalar, 3>::Zero();
  else return Scalar(0);
}

namespace detail {

using cohesive::zero_angular;

/// Dim == 3 ? 3 : 1: the components of an angular velocity or a torque.
template <int Dim>
constexpr int angular_components = Dim == 3 ? 3 : 1;

template <class V, int Dim>
struct vector_of<V, Dim, false> {
  using type = Eigen::Matrix<V, Dim, 1>;
};

/// The torques of a force F on i applied at the contact point (contact.hpp, step 2):
/// −a_i n × F added to torque_i and −a_j n × F to torque_j (3-vectors in 3D, scalars in 2D).
/// Any vector type with `cross` (Eigen's or lanes.hpp's lane_vector).
template <class Vector, class Arm, class Angular>
COHESIVE_HD COHESIVE_INLINE void add_lever_torques(const Vector& n, const Vector& f,
                                                   const Arm& arm_i, const Arm& arm_j,
                                                   Angular& torque_i, Angular& torque_j) noexcept {
  const Angular nxf = cross(n, f);
  torque_i -= arm_i * nxf;
  torque_j -= arm_j * nxf;
}

/// 1/(1/a + 1/b) for finite a, b > 0, with one division: lo·(hi/(lo + hi)), lo the smaller
/// (symmetric in a and b bit for bit; hi/(lo + hi) ≤ 1: nothing overflows unless lo + hi does).
/// V is the scalar or a lane type.
template <class V>
COHESIVE_HD COHESIVE_INLINE V harmonic_finite(const V& a, const V& b) noexcept {
  const auto a_smaller = a < b;
  const V lo = choose(a_smaller, a, b), hi = choose(a_smaller, b, a);
  return lo * (hi / (lo + hi));  // NaN if a or b is NaN (lo + hi holds both)
}

/// Where x is +∞ (a positive number that x − x does not cancel).
template <class V>
COHESIVE_HD COHESIVE_INLINE auto positive_infinite(const V& x) noexcept {
  return V(0) < x && !(x - x == V(0));
}

/// harmonic_finite, where an infinite b (or a) gives the other one (a wall, a frozen grain).
/// V is the scalar or a lane type.
template <class V>
COHESIVE_HD COHESIVE_INLINE V harmonic(const V& a, const V& b) noexcept {
  const V h = harmonic_finite(a, b);
  return choose(positive_infinite(b), a, choose(positive_infinite(a), b, h));
}

}  // namespace detail

/// Everything the contact parts need to know about one pair, computed once per step.
template <class Scalar, int Dim>
struct contact_geometry {
  static_assert(Dim == 2 || Dim == 3, "contact geometry is 2D or 3D");
  using vector = vector_t<Scalar, Dim>;
  using angular = angular_t<Scalar, Dim>;

  vector normal;               ///< n, unit, from j to i
  Scalar overlap;              ///< δ
  Scalar overlap_rate;         ///< δ̇ = −v_c·n
  vector tangential_velocity;  ///< v_t
  angular relative_rotation;   ///< ω_i − ω_j
  Scalar arm_i, arm_j;         ///< lever arms a_i = R_i − δ/2, a_j = R_j − δ/2
  Scalar effective_radius;     ///< R_eff
  Scalar effective_mass;       ///< m_eff

  COHESIVE_HD bool in_contact() const noexcept { return overlap > Scalar(0); }
};

namespace detail {

/// contact_geometry's fields on a value type V with its vector and angular types: for lanes
/// (lanes.hpp's lane_geometry); for a scalar the kernels use contact_geometry itself.
template <class V, class Vector, class Angular>
struct basic_geometry {
  Vector normal;
  V overlap, overlap_rate;
  Vector tangential_velocity;
  Angular relative_rotation;
  V arm_i, arm_j, effective_radius, effective_mass;
};

/// The geometry from the differences d = x_i − x_j and Δv = v_i − v_j, into g (a
/// contact_geometry for a scalar, a lane geometry for lanes), with the formulas of the header
/// comment as Eigen's vector expressions (lanes.hpp's lane vectors for lanes). The common path:
/// tiny < |d|² < huge, and a finite m_eff. One infinite mass (a frozen grain) gives the other one
/// as m_eff, in lanes as in the scalar code. For a scalar the rest is handled in place (|d| by stable_norm, n = e_x
/// at coincident centres); lanes off the common path are returned as a mask, for the caller to
/// take through the scalar code.
template <class V, class Vector, class Angular, class Geometry>
COHESIVE_HD COHESIVE_INLINE mask_of<V> geometry_kernel(const Vector& d, const Vector& dv,
                                                      const Angular& w_i, const Angular& w_j,
                                                      const V& radius_i, const V& radius_j,
                                                      const V& mass_i, const V& mass_j,
                                                      Geometry& g) noexcept {
  using S = typename scalar_of<V>::type;
  using std::sqrt;
  const V sum = d.squaredNorm();
  const mask_of<V> in_range =
      V(square_range<S>::tiny()) < sum && sum < V(square_range<S>::huge());
  V r = sqrt(sum);
  g.normal = d * (V(1) / r);  // one division for all components
  mask_of<V> rare = !in_range;
  if constexpr (!is_lanes<V>::value) {
    if (!in_range) {  // |d|² under- or overflowed: the scaled norm (math.hpp)
      r = stable_norm_scaled(d, sum);
      if (r > square_range<S>::tiny()) g.normal = d * (S(1) / r);
      else g.normal = r > S(0) ? Vector(d / r) : Vector(Vector::UnitX());
    }
    rare = false;
  }
  g.overlap = radius_i + radius_j - r;
  g.arm_i = radius_i - g.overlap / V(2);
  g.arm_j = radius_j - g.overlap / V(2);
  // v_c = Δv − (a_i ω_i + a_j ω_j) × n;  δ̇ = −v_c·n;  v_t = v_c − (v_c·n) n
  const Angular w_arm = g.arm_i * w_i + g.arm_j * w_j;
  const Vector vc = dv - cross(w_arm, g.normal);
  const V vn = vc.dot(g.normal);
  g.overlap_rate = -vn;
  g.tangential_velocity = vc - vn * g.normal;
  g.relative_rotation = w_i - w_j;
  g.effective_radius = harmonic(radius_i, radius_j);
  g.effective_mass = harmonic(mass_i, mass_j);  // (one infinite mass: a frozen grain)
  // Two infinite masses give an infinite m_eff, whose dashpots the scalar code takes through
  // its scaled forms: those lanes leave the common path.
  if constexpr (is_lanes<V>::value) rare = rare || positive_infinite(g.effective_mass);
  return rare;
}

/// make_geometry from the differences d = x_i − x_j and Δv = v_i − v_j (its first two
/// operations; what a host that gathers differences passes): the same result bit for bit.
template <class Scalar, int Dim>
COHESIVE_HD COHESIVE_INLINE contact_geometry<Scalar, Dim> geometry_from_differences(
    const vector_t<Scalar, Dim>& d, const vector_t<Scalar, Dim>& dv,
    const angular_t<Scalar, Dim>& w_i, const angular_t<Scalar, Dim>& w_j, Scalar radius_i,
    Scalar radius_j, Scalar mass_i, Scalar mass_j) noexcept {
  contact_geometry<Scalar, Dim> g;
  (void)geometry_kernel(d, dv, w_i, w_j, radius_i, radius_j, mass_i, mass_j, g);
  return g;
}

}  // namespace detail

/// The geometry of spheres i and j from Eigen vectors.
template <class Scalar, int Dim>
COHESIVE_HD COHESIVE_INLINE contact_geometry<Scalar, Dim> make_geometry(
    const vector_t<Scalar, Dim>& x_i, const vector_t<Scalar, Dim>& x_j,
    const vector_t<Scalar, Dim>& v_i, const vector_t<Scalar, Dim>& v_j,
    const angular_t<Scalar, Dim>& w_i, const angular_t<Scalar, Dim>& w_j, Scalar radius_i,
    Scalar radius_j, Scalar mass_i, Scalar mass_j) noexcept {
  using vector = vector_t<Scalar, Dim>;
  return detail::geometry_from_differences<Scalar, Dim>(vector(x_i - x_j), vector(v_i - v_j), w_i,
                                                        w_j, radius_i, radius_j, mass_i, mass_j);
}

/// Sphere i against a flat wall through `wall_point` with unit normal `wall_normal` (pointing to
/// the side where i is), moving at `wall_velocity` without rotating: the R_j, m_j → ∞ limit of
/// make_geometry, n = wall_normal, δ = R_i − (x_i − wall_point)·n, a_i = R_i − δ/2, a_j = 0,
/// R_eff = R_i, m_eff = m_i. The torque on the wall is not computed (torque_j is 0).
template <class Scalar, int Dim>
COHESIVE_HD COHESIVE_INLINE contact_geometry<Scalar, Dim> make_wall_geometry(
    const vector_t<Scalar, Dim>& x_i, const vector_t<Scalar, Dim>& v_i,
    const angular_t<Scalar, Dim>& w_i, Scalar radius_i, Scalar mass_i,
    const vector_t<Scalar, Dim>& wall_point, const vector_t<Scalar, Dim>& wall_normal,
    const vector_t<Scalar, Dim>& wall_velocity) noexcept {
  using vector = vector_t<Scalar, Dim>;
  contact_geometry<Scalar, Dim> g;
  g.normal = wall_normal;
  g.overlap = radius_i - (x_i - wall_point).dot(wall_normal);
  g.arm_i = radius_i - g.overlap / Scalar(2);
  g.arm_j = Scalar(0);
  const angular_t<Scalar, Dim> w_arm = g.arm_i * w_i;
  const vector vc = v_i - wall_velocity - detail::cross(w_arm, g.normal);
  const Scalar vn = vc.dot(g.normal);
  g.overlap_rate = -vn;
  g.tangential_velocity = vc - vn * g.normal;
  g.relative_rotation = w_i;
  g.effective_radius = radius_i;
  g.effective_mass = mass_i;
  return g;
}

/// The same from plain arrays (a host with its own vector type calls this without copying):
/// x, v point to Dim scalars, w to 3 scalars in 3D and 1 in 2D.
template <int Dim, class Scalar>
COHESIVE_HD COHESIVE_INLINE contact_geometry<Scalar, Dim> make_geometry(const Scalar* x_i, const Scalar* x_j,
                                                        const Scalar* v_i, const Scalar* v_j,
                                                        const Scalar* w_i, const Scalar* w_j,
                                                        Scalar radius_i, Scalar radius_j,
                                                        Scalar mass_i, Scalar mass_j) noexcept {
  using vmap = Eigen::Map<const vector_t<Scalar, Dim>>;
  if constexpr (Dim == 3) {
    using wmap = Eigen::Map<const vector_t<Scalar, 3>>;
    return make_geometry<Scalar, 3>(vmap(x_i), vmap(x_j), vmap(v_i), vmap(v_j), wmap(w_i),
                                    wmap(w_j), radius_i, radius_j, mass_i, mass_j);
  } else {
    return make_geometry<Scalar, 2>(vmap(x_i), vmap(x_j), vmap(v_i), vmap(v_j), *w_i, *w_j,
                                    radius_i, radius_j, mass_i, mass_j);
  }
}

}  // namespace cohesive
