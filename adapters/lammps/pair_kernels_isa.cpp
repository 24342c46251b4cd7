// adapters/lammps/pair_kernels_isa.cpp: one instruction set's batch kernel (pair_kernels.hpp).
// Compiled once per ISA, with COHESIVE_LAMMPS_KERNEL the name of its entry function and the
// namespaces cohesive, cohesive_lammps and Eigen renamed on the command line.
#include <array>
#include <cstddef>
#include <new>
#include <tuple>
#include <utility>

#include "cohesive/contact.hpp"
#include "cohesive/pairs.hpp"
#include "cohesive/tangential.hpp"
#include "laws.hpp"
#include "pair_kernels.hpp"

namespace cohesive_lammps {
namespace {

using cohesive_lammps_kernels::pair_batch;

/// The doubles before `member` in `whole` (both trivially copyable objects of one history).
template <class Whole, class Member>
std::size_t field_of(const Whole& whole, const Member& member) noexcept {
  return static_cast<std::size_t>(reinterpret_cast<const unsigned char*>(&member) -
                                  reinterpret_cast<const unsigned char*>(&whole)) /
         sizeof(double);
}

/// A type pair's contact, built once: step() runs a step of its contacts.
struct prepared {
  virtual ~prepared() = default;
  virtual void step(const pair_batch& b) const noexcept = 0;
};

/// Source: a contact (one R* for every contact) or a per_radius_contact; the history's fields
/// at normal_field (npos for a stateless law) and spring_field … + 2.
template <class Source>
struct prepared_source final : prepared {
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  Source source;
  std::size_t normal_field, spring_field;
  prepared_source(const Source& s, std::size_t normal, std::size_t spring)
      : source(s), normal_field(normal), spring_field(spring) {}
  void step(const pair_batch& b) const noexcept override {
    const std::size_t k = spring_field;
    const cohesive::batch_contact_history<double, 3> arrays{
        normal_field == npos ? nullptr : b.history[normal_field],
        {b.history[k], b.history[k + 1], b.history[k + 2]}};
    const cohesive::batch_atoms<double, 3> atoms{b.position, b.velocity, b.angular_velocity,
                                                 b.radius,   b.mass,     b.force,
                                                 b.torque};
    cohesive::batch_evaluate_pairs(source, b.count, b.first, b.second, atoms, b.dt, arrays);
  }
};

template <class Law>
void* prepare_law(const cohesive_lammps_kernels::law_spec& spec) noexcept {
  using normal_type = typename contact_of<Law>::normal_type;
  using tangential_type = typename contact_of<Law>::tangential_type;
  using contact_type = typename contact_of<Law>::contact_type;
  using history_type = typename contact_of<Law>::history_type;
  constexpr std::size_t normal_fields =
      cohesive::detail::history_fields<typename normal_type::history_type, double>;
  if constexpr (!cohesive::detail::lane_contact<contact_type> || normal_fields > 1) {
    (void)spec;
    return nullptr;
  } else {
    if (spec.per_radius != 0 && !per_radius_lanes<Law>) return nullptr;
    std::array<double, Law::normal_count> c{};
    for (std::size_t k = 0; k < c.size(); ++k) c[k] = spec.normal[k];
    const history_type h{};
    const std::size_t normal =
        normal_fields == 1 ? field_of(h, h.normal()) : prepared_source<contact_type>::npos;
    const std::size_t spring = field_of(h, h.tangential().spring[0]);
    try {  // (validated when the pair style read them: this does not throw)
      const typename Law::material m = Law::make_material(c);
      const tangential_type t(spec.tangential[0], spec.tangential[1], spec.tangential[2],
                              static_cast<cohesive::coulomb_limit>(spec.limit));
      if constexpr (per_radius_lanes<Law>) {
        if (spec.per_radius != 0) {  // a size distribution: each contact's law from its own R*
          using source = cohesive::per_radius_contact<normal_type, tangential_type>;
          return new prepared_source<source>(source{m, t}, normal, spring);
        }
      }
      const contact_type law(law_between<Law>(m, spec.radius_i, spec.radius_j,
                                              cohesive::effective_radius(spec.radius_i,
                                                                         spec.radius_j)),
                             t);
      return new prepared_source<contact_type>(law, normal, spring);
    } catch (...) {
      return nullptr;
    }
  }
}

template <std::size_t... I>
void* dispatch(const cohesive_lammps_kernels::law_spec& spec, std::index_sequence<I...>) noexcept {
  void* made = nullptr;
  ((spec.law == I ? (made = prepare_law<std::tuple_element_t<I, all_laws>>(spec), 0) : 0), ...);
  return made;
}

void* prepare(const cohesive_lammps_kernels::law_spec& spec) noexcept {
  return dispatch(spec, std::make_index_sequence<std::tuple_size<all_laws>::value>());
}
void run(const void* made, const pair_batch& b) noexcept {
  static_cast<const prepared*>(made)->step(b);
}
void release(void* made) noexcept { delete static_cast<prepared*>(made); }

}  // namespace
}  // namespace cohesive_lammps

cohesive_lammps_kernels::kernel cohesive_lammps_kernels::COHESIVE_LAMMPS_KERNEL() {
  return {&cohesive_lammps::prepare, &cohesive_lammps::run, &cohesive_lammps::release};
}
