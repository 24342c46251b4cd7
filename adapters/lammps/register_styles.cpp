// adapters/lammps/register_styles.cpp: see register_styles.hpp.
#include "register_styles.hpp"

#include "contact_history_fix.hpp"
#include "laws.hpp"
#include "pair_cohesive.hpp"

namespace cohesive_lammps {

namespace {
LAMMPS_NS::Fix* create_history_fix(LAMMPS_NS::LAMMPS* host, int narg, char** arg) {
  return new contact_history_fix(host, narg, arg);
}
}  // namespace

void register_styles(LAMMPS_NS::LAMMPS* lmp) {
  auto& pairs = *lmp->force->pair_map;
  pairs[jkr_law::name] = &pair_cohesive<jkr_law>::creator;
  pairs[dmt_law::name] = &pair_cohesive<dmt_law>::creator;
  pairs[hysteretic_law::name] = &pair_cohesive<hysteretic_law>::creator;
  (*lmp->modify->fix_map)[contact_history_fix::style_name] = &create_history_fix;
}

}  // namespace cohesive_lammps
