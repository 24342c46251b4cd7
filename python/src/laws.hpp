// python/src/laws.hpp: the normal laws the module binds (laws.cpp), as the other binding
// sources name them, and the one surface-energy argument they share.
#pragma once

#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/luding.hpp>
#include <cohesive/material.hpp>

#include <optional>
#include <string>

#include "common.hpp"

namespace cohesive_python {

using jkr_hooke = cohesive::jkr_hooke<double>;
using dmt_hertz = cohesive::dmt_hertz<double>;
using hysteretic = cohesive::dmt_hooke_hysteretic<double>;
using jkr_law = cohesive::jkr<double>;
using luding = cohesive::luding<double>;

/// The surface energy of exactly one of gamma (ONE surface) and work_of_adhesion (w = 2 gamma),
/// else TypeError naming `function`.
inline cohesive::surface_energy<double> energy_from(const std::string& function,
                                                    const std::optional<double>& gamma,
                                                    const std::optional<double>& work_of_adhesion) {
  if (gamma.has_value() == work_of_adhesion.has_value())
    throw py::type_error(function +
                         ": give exactly one of gamma (the energy of ONE surface, J/m^2) and "
                         "work_of_adhesion (w = 2 gamma, J/m^2)");
  return gamma ? cohesive::surface_energy<double>::per_surface(*gamma)
               : cohesive::surface_energy<double>::from_work_of_adhesion(*work_of_adhesion);
}

}  // namespace cohesive_python
