// python/src/compositions.hpp: the adhesive compositions the module binds (adhesive.hpp's
// with_adhesion of a repulsive law and an adhesion part), named as the library's LAMMPS pair
// styles: a Hookean spring–dashpot (jkr_hooke with N_c = 0) or a Hertzian one (dmt_hertz with
// N_c = 0) plus the constant pull with a tail (reversible, irreversible), the overlap-area
// cohesion (lens or linear area) or a liquid bridge.
#pragma once

#include <cohesive/adhesion_parts.hpp>
#include <cohesive/adhesive.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/liquid_bridge.hpp>

namespace cohesive_python {

using hooke_law = cohesive::jkr_hooke<double>;  // with N_c = 0: k_n delta + m_eff gamma_n rate
using hertz_law = cohesive::dmt_hertz<double>;  // with N_c = 0
using hooke_reversible_adhesion =
    cohesive::with_adhesion<hooke_law, cohesive::reversible_adhesion<double>>;
using hooke_irreversible_adhesion =
    cohesive::with_adhesion<hooke_law, cohesive::irreversible_adhesion<double>>;
using hertz_sjkr = cohesive::with_adhesion<hertz_law, cohesive::sjkr_cohesion<double>>;
using hooke_liquid_bridge = cohesive::with_adhesion<hooke_law, cohesive::liquid_bridge<double>>;
using hertz_liquid_bridge = cohesive::with_adhesion<hertz_law, cohesive::liquid_bridge<double>>;

/// The same composition with the repulsive law's damping replaced (validated by the law) and
/// the same adhesion part.
template <class Repulsive, class Adhesion>
cohesive::with_adhesion<Repulsive, Adhesion> composition_with_damping(
    const cohesive::with_adhesion<Repulsive, Adhesion>& law, double damping) {
  auto p = law.repulsive().parameters();
  p.damping = damping;
  return cohesive::with_adhesion<Repulsive, Adhesion>(Repulsive(p), law.adhesion_part());
}

}  // namespace cohesive_python
