// cohesive/pair_law.hpp: laws whose parameters depend on the pair.
//
// With a size distribution, the Hertzian stiffness k_n = (4/3) E* sqrt(R*), the pull-off forces
// 4πγR* (DMT) and 3πγR* (JKR) and the Hertzian damping η_n0 sqrt(R*) change from pair to pair
// with the effective radius R* = R_i R_j/(R_i + R_j) (docs/conventions.md). A host must then get
// each contact's law in its inner loop, without validation, exceptions or allocation:
//
//   const cohesive::pair_law<cohesive::dmt_hertz<>> material({E_eff, gamma, eta_n0});  // checked
//   ...
//   const auto law = material(g.effective_radius);   // per contact: noexcept, COHESIVE_HD
//   const double n = law.force(g.overlap, g.overlap_rate, g.effective_mass);
//
// The material constants are validated once, when the pair_law is built (an error names the
// field, the value and the rule); `law(R*)` assumes a positive, finite R*, which a host's radii
// give. A law models this (the "material law" refinement of docs/concepts.md) with
//
//   Law::material                    an aggregate of material constants
//   Law::check_material(m)           their validation, noexcept (cohesive::parameter_check)
//   Law::at_radius(m, R*)            the law of a pair, noexcept, COHESIVE_HD, unchecked
//
// For one R* the validated forms (`dmt_hertz::from_material`, `jkr_hooke::from_surface_energy`,
// `dmt_hooke_hysteretic::from_surface_energy`) give the same law bit for bit.
#pragma once

#include "config.hpp"
#include "errors.hpp"

namespace cohesive {

template <class Law>
class pair_law {
 public:
  using law_type = Law;
  using scalar_type = typename Law::scalar_type;
  using material_type = typename Law::material;

  /// Validates the material constants; throws invalid_parameter naming the field otherwise.
  explicit pair_law(const material_type& m) : material_(m) {
    detail::throw_if_invalid(Law::check_material(m));
  }

  /// The law of a pair of effective radius R* (> 0 and finite; not checked).
  COHESIVE_HD Law operator()(scalar_type effective_radius) const noexcept {
    return Law::at_radius(material_, effective_radius);
  }

  const material_type& material() const noexcept { return material_; }

 private:
  material_type material_;
};

}  // namespace cohesive
