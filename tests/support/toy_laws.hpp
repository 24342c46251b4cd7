// Two normal laws defined only in the tests, to show that a law written outside the library gets
// every host path (scalar and batch evaluation, whole contacts, collisions, the mini DEM) without
// a change to include/:
//
//   toy_linear_adhesion   stateless, no lane (packet) kernel:
//                           N = k δ − f_0 + m_eff γ δ̇ for δ > 0, 0 otherwise.
//   toy_pull_in_range     acts beyond contact: the contact forms at δ > 0; while it holds, a
//                         constant pull −f_0 acts down to δ = −s (its range), where it breaks:
//                           N = k max(δ, 0) − f_0 + m_eff γ δ̇ while formed, 0 otherwise.
//                         Its history records that the contact formed. It has a lane kernel
//                         (written once, on a value type that is the scalar or a lane).
//
// For collisions (collision_law.hpp) toy_pull_in_range has `separation_work`, so `collide`
// proves capture from the energy; toy_linear_adhesion has none, so it gets the fallback.
#pragma once

#include <cmath>

#include "cohesive/math.hpp"
#include "cohesive/normal_law.hpp"

namespace toy {

template <class Scalar = double>
class toy_linear_adhesion {
 public:
  using scalar_type = Scalar;
  struct params {
    Scalar stiffness;  ///< k
    Scalar adhesion;   ///< f_0
    Scalar damping;    ///< γ (a rate)
  };
  using params_type = params;
  struct history_type {};

  explicit toy_linear_adhesion(const params& p) : p_(p) {}

  cohesive::normal_force_parts<Scalar> force_parts(Scalar d, Scalar v, Scalar me,
                                                   history_type&) const noexcept {
    if (!(d > Scalar(0))) return {Scalar(0), Scalar(0), Scalar(0)};
    const Scalar el = elastic_force(d);
    const Scalar damp = me * p_.damping * v;
    return {el + damp, el, damp};
  }
  Scalar force(Scalar d, Scalar v, Scalar me, history_type& h) const noexcept {
    return force_parts(d, v, me, h).total;
  }
  Scalar force(Scalar d, Scalar v, Scalar me) const noexcept {
    history_type h;
    return force(d, v, me, h);
  }
  Scalar elastic_force(Scalar d, const history_type& = {}) const noexcept {
    if (!(d > Scalar(0))) return Scalar(0);
    return p_.stiffness * d - p_.adhesion;
  }
  Scalar adhesion() const noexcept { return p_.adhesion; }
  Scalar stiffness() const noexcept { return p_.stiffness; }
  Scalar damping() const noexcept { return p_.damping; }
  const params& parameters() const noexcept { return p_; }

 private:
  params p_;
};

/// The history of toy_pull_in_range on a value type T (the scalar, or a lane type): `formed`
/// is 1 while the contact holds, 0 otherwise (a number, so that lanes can hold it).
template <class T>
struct pull_history {
  T formed;
};

template <class Scalar = double>
class toy_pull_in_range {
 public:
  using scalar_type = Scalar;
  struct params {
    Scalar stiffness;  ///< k
    Scalar adhesion;   ///< f_0, the constant pull
    Scalar range;      ///< s, the separation at which the contact breaks
    Scalar damping;    ///< γ (a rate)
  };
  using params_type = params;
  using history_type = pull_history<Scalar>;
  template <class V>
  using history_of = pull_history<V>;

  explicit toy_pull_in_range(const params& p) : p_(p) {}

  /// Formed: held down to −s; not formed: forms at δ > 0.
  template <class V>
  auto engaged(const V& d, const pull_history<V>& h) const noexcept {
    using cohesive::detail::select;
    const V limit = select(V(0) < h.formed, V(-p_.range), V(0));
    return limit < d;
  }
  Scalar interaction_range() const noexcept { return p_.range; }

  /// The one-source kernel: elastic and damping parts, the history updated.
  template <class V>
  cohesive::normal_force_parts<V> force_parts(const V& d, const V& v, const V& me,
                                              pull_history<V>& h) const noexcept {
    using cohesive::detail::max;
    using cohesive::detail::select;
    const auto on = engaged(d, h);
    const V el = V(p_.stiffness) * max(d, V(0)) - V(p_.adhesion);
    const V damp = me * V(p_.damping) * v;
    h.formed = select(on, V(1), V(0));
    return {select(on, el + damp, V(0)), select(on, el, V(0)), select(on, damp, V(0))};
  }
  template <class V>
  V force(const V& d, const V& v, const V& me, pull_history<V>& h) const noexcept {
    return force_parts(d, v, me, h).total;
  }
  Scalar elastic_force(Scalar d, const history_type& h = {}) const noexcept {
    history_type copy = h;
    return force_parts(d, Scalar(0), Scalar(0), copy).elastic;
  }
  /// Work to separate completely (down to δ = −s) once formed: f_0 (δ + s) − ½ k max(δ, 0)²,
  /// −∫_{−s}^{δ} N_el; 0 where the law does not act.
  Scalar separation_work(Scalar d, const history_type& h = {}) const noexcept {
    if (!engaged(d, h)) return Scalar(0);
    const Scalar in = d > Scalar(0) ? d : Scalar(0);
    return p_.adhesion * (d + p_.range) - Scalar(0.5) * p_.stiffness * in * in;
  }
  Scalar adhesion() const noexcept { return p_.adhesion; }
  Scalar stiffness() const noexcept { return p_.stiffness; }
  Scalar damping() const noexcept { return p_.damping; }
  const params& parameters() const noexcept { return p_; }

 private:
  params p_;
};

}  // namespace toy
