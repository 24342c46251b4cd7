// adapters/lammps/register_styles.cpp: see register_styles.hpp.
#include "register_styles.hpp"

#include <cstring>
#include <string>
#include <tuple>

#include "contact_history_fix.hpp"
#include "laws.hpp"
#include "pair_cohesive.hpp"
#include "wall_fix.hpp"

namespace cohesive_lammps {

namespace {

template <class Law, class = void>
struct has_retired_syntax : std::false_type {};
template <class Law>
struct has_retired_syntax<Law, std::void_t<decltype(Law::retired_normal_count)>> : std::true_type {};

/// The pair style of a law under its canonical name. A law that took over a former style's name
/// (cohesive/jkr) stops at a pair_coeff in the former syntax (Law::retired_normal_count numbers
/// before `tangential`) with Law::retired_message, instead of a bare "Expected floating point".
template <class Law>
class pair_style : public pair_cohesive<Law> {
 public:
  using pair_cohesive<Law>::pair_cohesive;
  static LAMMPS_NS::Pair* creator(LAMMPS_NS::LAMMPS* host) { return new pair_style(host); }

  void coeff(int narg, char** arg) override {
    if constexpr (has_retired_syntax<Law>::value) {
      const int at = 2 + Law::retired_normal_count;  // after I J and the former numbers
      if (narg > at && std::strcmp(arg[at], "tangential") == 0)
        this->error->all(FLERR, std::string(Law::retired_message));
    }
    pair_cohesive<Law>::coeff(narg, arg);
  }
};

/// The same pair style under a former name (laws.hpp, all_aliases), for one release: it warns,
/// on rank 0, that the name is deprecated.
template <class Alias>
class pair_alias : public pair_style<typename Alias::law> {
 public:
  using pair_style<typename Alias::law>::pair_style;
  static LAMMPS_NS::Pair* creator(LAMMPS_NS::LAMMPS* host) { return new pair_alias(host); }

  void settings(int narg, char** arg) override {
    if (this->comm->me == 0)
      this->error->warning(FLERR, std::string("pair_style ") + Alias::name +
                                      " is deprecated and will be removed in the next release: "
                                      "it is pair_style " + Alias::law::name +
                                      ", with the same parameters");
    pair_style<typename Alias::law>::settings(narg, arg);
  }
};

template <class... Laws>
void register_laws(LAMMPS_NS::Force::PairCreatorMap& pairs, std::tuple<Laws...>* /*laws*/) {
  ((pairs[Laws::name] = &pair_style<Laws>::creator), ...);
}
template <class... Aliases>
void register_aliases(LAMMPS_NS::Force::PairCreatorMap& pairs, std::tuple<Aliases...>* /*aliases*/) {
  ((pairs[Aliases::name] = &pair_alias<Aliases>::creator), ...);
}

LAMMPS_NS::Fix* create_history_fix(LAMMPS_NS::LAMMPS* host, int narg, char** arg) {
  return new contact_history_fix(host, narg, arg);
}

}  // namespace

void register_styles(LAMMPS_NS::LAMMPS* lmp) {
  auto& pairs = *lmp->force->pair_map;
  register_laws(pairs, static_cast<all_laws*>(nullptr));
  register_aliases(pairs, static_cast<all_aliases*>(nullptr));
  (*lmp->modify->fix_map)[contact_history_fix::style_name] = &create_history_fix;
  (*lmp->modify->fix_map)[wall_fix_style_name] = &create_wall_fix;
}

}  // namespace cohesive_lammps
