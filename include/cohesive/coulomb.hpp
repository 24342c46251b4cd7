// cohesive/coulomb.hpp: the normal-force base of the Coulomb limits of an adhesive contact.
//
// A frictional part (tangential, rolling, twisting) slips when its force exceeds μ F_n,crit.
// For an adhesive contact the choice of F_n,crit is a convention; the peers differ
// (/docs/contact.md): LAMMPS uses Thornton's |N_el + 2 N_c| for its JKR and DMT models (Thornton
// 1991; Marshall 2009 Eq. 43), Lethe and Kratos leave the adhesion out, Yade uses the net force's
// magnitude (more friction in tension, which is unphysical and not offered). N_el is the elastic
// (rate-independent) normal force, positive repulsive, and N_c the law's adhesion.
//   thornton   |N_el + 2 N_c|     the default, as LAMMPS; friction survives at the pull-off point
//   repulsive  max(N_el + N_c, 0) the force measured from the pull-off tension (the DMT laws'
//                                 repulsive part exactly)
//   net        max(N_el, 0)       no friction while the contact is in tension
#pragma once

#include <cmath>

#include "config.hpp"
#include "math.hpp"

namespace cohesive {

enum class coulomb_limit { thornton, repulsive, net };

namespace detail {

template <class Scalar>
COHESIVE_HD inline Scalar critical_normal_force(coulomb_limit rule, Scalar elastic,
                                                Scalar adhesion) noexcept {
  using std::fabs;
  switch (rule) {
    case coulomb_limit::repulsive: return max(elastic + adhesion, Scalar(0));
    case coulomb_limit::net: return max(elastic, Scalar(0));
    case coulomb_limit::thornton: break;
  }
  return fabs(elastic + Scalar(2) * adhesion);
}

/// v with its component along the unit normal n removed, rescaled to keep |v| (LAMMPS
/// `rotate_rescale_vec`; Luding 2008 Eq. 17): brings a spring into the current tangent plane.
template <class Vector>
COHESIVE_HD inline Vector rotate_into_plane(const Vector& v, const Vector& n) noexcept {
  using S = typename Vector::Scalar;
  const Vector p = v - v.dot(n) * n;
  const S old_len2 = v.squaredNorm();
  const S new_len2 = p.squaredNorm();
  if (!(new_len2 > S(0))) return Vector::Zero();
  using std::sqrt;
  return p * sqrt(old_len2 / new_len2);
}

}  // namespace detail
}  // namespace cohesive
