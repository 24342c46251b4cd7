// adapters/lammps/grain_masses.hpp: which grains' masses are not their own in m_eff, as LAMMPS's
// granular styles (pair granular, fix wall/gran) take them.
//
// A grain of a `fix freeze` group does not move: against it m_eff is the moving partner's mass,
// i.e. the frozen grain's mass is infinite. A grain of a rigid body has the body's mass (the
// rigid fix's extract("body") and extract("masstotal")).
#pragma once

#include "lammps_headers.hpp"

namespace cohesive_lammps {

/// The group bit of the first `fix freeze`, 0 if there is none.
inline int frozen_groupbit(LAMMPS_NS::Modify* modify) {
  const int ifreeze = modify->find_fix_by_style("^freeze");
  return ifreeze >= 0 ? modify->fix[ifreeze]->groupbit : 0;
}

/// The first fix that integrates rigid bodies (rigid_flag: fix rigid, rigid/small, ...), or
/// nullptr.
inline LAMMPS_NS::Fix* rigid_bodies(LAMMPS_NS::Modify* modify) {
  for (int k = 0; k < modify->nfix; ++k)
    if (modify->fix[k]->rigid_flag) return modify->fix[k];
  return nullptr;
}

}  // namespace cohesive_lammps
