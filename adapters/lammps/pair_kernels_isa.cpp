// adapters/lammps/pair_kernels_isa.cpp: one instruction set's batch kernel (pair_kernels.hpp).
// Compiled once per ISA, with COHESIVE_LAMMPS_KERNEL the name of its entry function and the
// namespaces cohesive, cohesive_lammps and Eigen renamed on the command line.
#include <array>
#include <cstddef>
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

template <class Law>
bool run(const pair_batch& b) noexcept {
  using normal_type = typename contact_of<Law>::normal_type;
  using tangential_type = typename contact_of<Law>::tangential_type;
  using contact_type = typename contact_of<Law>::contact_type;
  using history_type = typename contact_of<Law>::history_type;
  constexpr std::size_t normal_fields =
      cohesive::detail::history_fields<typename normal_type::history_type, double>;
  if constexpr (!cohesive::detail::lane_contact<contact_type> || normal_fields > 1) {
    (void)b;
    return false;
  } else {
    std::array<double, Law::normal_count> c{};
    for (std::size_t k = 0; k < c.size(); ++k) c[k] = b.normal[k];
    try {  // (validated when the pair style read them: this does not throw)
      const contact_type law(
          law_between<Law>(Law::make_material(c), b.radius_i, b.radius_j, b.effective_radius),
          tangential_type(b.tangential[0], b.tangential[1], b.tangential[2],
                          static_cast<cohesive::coulomb_limit>(b.limit)));
      const history_type h{};
      const std::size_t spring = field_of(h, h.tangential().spring[0]);
      cohesive::batch_contact_history<double, 3> arrays{
          normal_fields == 1 ? b.history[field_of(h, h.normal())] : nullptr,
          {b.history[spring], b.history[spring + 1], b.history[spring + 2]}};
      const cohesive::batch_atoms<double, 3> atoms{b.position, b.velocity, b.angular_velocity,
                                                   b.radius,   b.mass,     b.force,
                                                   b.torque};
      if constexpr (per_radius_lanes<Law>) {
        if (b.per_radius != 0) {  // a size distribution: each contact's law from its own R*
          const cohesive::per_radius_contact<normal_type, tangential_type> source{
              Law::make_material(c), law.tangential()};
          cohesive::batch_evaluate_pairs(source, b.count, b.first, b.second, atoms, b.dt, arrays);
          return true;
        }
      }
      if (b.per_radius != 0) return false;
      cohesive::batch_evaluate_pairs(law, b.count, b.first, b.second, atoms, b.dt, arrays);
      return true;
    } catch (...) {
      return false;
    }
  }
}

template <std::size_t... I>
bool dispatch(const pair_batch& b, std::index_sequence<I...>) noexcept {
  bool done = false;
  ((b.law == I ? (done = run<std::tuple_element_t<I, all_laws>>(b), 0) : 0), ...);
  return done;
}

bool entry(const pair_batch& b) noexcept {
  return dispatch(b, std::make_index_sequence<std::tuple_size<all_laws>::value>());
}

}  // namespace
}  // namespace cohesive_lammps

cohesive_lammps_kernels::kernel cohesive_lammps_kernels::COHESIVE_LAMMPS_KERNEL() {
  return &cohesive_lammps::entry;
}
