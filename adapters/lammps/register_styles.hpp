// adapters/lammps/register_styles.hpp: makes the cohesive/* pair styles known to a LAMMPS
// instance, by inserting their creator functions into force->pair_map (and the history fix's
// into modify->fix_map), as LAMMPS's own style registration does at construction.
#pragma once

namespace LAMMPS_NS {
class LAMMPS;
}

namespace cohesive_lammps {

/// Registers the pair style of every law of laws.hpp (all_laws) under its name, the former names
/// of all_aliases, and fix cohesive/history.
void register_styles(LAMMPS_NS::LAMMPS* lmp);

}  // namespace cohesive_lammps
