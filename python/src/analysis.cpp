// python/src/analysis.cpp: what is computed from a law or from numbers: binary collisions, the
// critical sticking velocity, restitution against impact speed, the damping for a target
// restitution, the material helpers, the dimensionless numbers and the μ(I, C_eff) law, the
// coarse-grained stress of a snapshot, and the few quantities the calculator needs that the
// library leaves to its caller (each with its source).
#include <cohesive/coarse_graining.hpp>
#include <cohesive/collision.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/luding.hpp>
#include <cohesive/material.hpp>
#include <cohesive/restitution.hpp>
#include <cohesive/rheology.hpp>
#include <cohesive/scaling.hpp>
#include <cohesive/batch.hpp>

#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common.hpp"
#include "laws.hpp"
#include "compositions.hpp"

namespace cohesive_python {

namespace {



template <class Law>
Law with_damping(const Law& law, double damping) {
  auto p = law.parameters();
  p.damping = damping;
  return Law(p);
}
/// A composition's damping is its repulsive law's.
template <class Repulsive, class Adhesion>
cohesive::with_adhesion<Repulsive, Adhesion> with_damping(
    const cohesive::with_adhesion<Repulsive, Adhesion>& law, double damping) {
  return composition_with_damping(law, damping);
}

cohesive::collision_options collision_options_of(double tolerance) {
  cohesive::collision_options o;
  o.tolerance = tolerance;
  return o;
}

const char* regime_name(cohesive::sticking_regime r) {
  switch (r) {
    case cohesive::sticking_regime::threshold: return "threshold";
    case cohesive::sticking_regime::always_sticks: return "always_sticks";
    case cohesive::sticking_regime::never_sticks: return "never_sticks";
  }
  return "unknown";
}

const char* end_name(cohesive::collision_end e) {
  switch (e) {
    case cohesive::collision_end::separated: return "separated";
    case cohesive::collision_end::captured: return "captured";
    case cohesive::collision_end::time_limit: return "time_limit";
    case cohesive::collision_end::never_separates: return "never_separates";
  }
  return "unknown";
}

// The functions defined for every law (collide, critical_velocity, ...), one overload each.
template <class Law>
void def_collision(py::module_& m) {
  m.def(
      "collide",
      [](const Law& law, double particle_mass, double impact_velocity, double tolerance) {
        py::gil_scoped_release unlocked;
        return cohesive::collide(law, particle_mass, impact_velocity,
                                 collision_options_of(tolerance));
      },
      py::arg("law"), py::arg("particle_mass"), py::arg("impact_velocity"),
      py::arg("tolerance") = 1e-10,
      "collide(law, particle_mass, impact_velocity, tolerance=1e-10) -> CollisionOutcome\n\n"
      "The head-on collision of two identical particles of mass `particle_mass` [kg] each "
      "(m_eff = m/2) at relative speed `impact_velocity` [m/s] (SI 9), integrated with GSL.");
  m.def(
      "critical_velocity",
      [](const Law& law, double particle_mass, double relative_tolerance) {
        cohesive::critical_velocity_options o;
        o.relative_tolerance = relative_tolerance;
        py::gil_scoped_release unlocked;
        return cohesive::critical_velocity(law, particle_mass, o);
      },
      py::arg("law"), py::arg("particle_mass"), py::arg("relative_tolerance") = 1e-8,
      "critical_velocity(law, particle_mass, relative_tolerance=1e-8) -> CriticalVelocity\n\n"
      "The relative impact speed v_c [m/s] below which two particles of mass `particle_mass` "
      "[kg] each stay glued (SI 9), found by a scan and a root search on collisions.");
  m.def(
      "critical_energy_factor",
      [](const Law& law, double particle_mass) {
        py::gil_scoped_release unlocked;
        return cohesive::critical_energy_factor(law, particle_mass);
      },
      py::arg("law"), py::arg("particle_mass"),
      "G = E_c/(N_c L) [-] (SI Eq. 8), E_c = m v_c^2/2, L the law's natural length.");
  m.def(
      "restitution_map",
      [](const Law& law, double particle_mass, py::handle speeds, double tolerance) {
        const array_view v = float64_array(speeds, "restitution_map", "impact_velocity");
        auto e = new_array(v.size);
        py::array_t<bool> stuck(static_cast<py::ssize_t>(v.size));
        double* pe = e.mutable_data();
        bool* ps = stuck.mutable_data();
        {
          py::gil_scoped_release unlocked;
          const auto o = collision_options_of(tolerance);
          for (std::size_t i = 0; i < v.size; ++i) {
            const cohesive::collision_outcome r = cohesive::collide(law, particle_mass, v.data[i], o);
            ps[i] = r.stuck;
            pe[i] = r.stuck ? 0.0 : r.restitution;
          }
        }
        return py::make_tuple(std::move(e), std::move(stuck));
      },
      py::arg("law"), py::arg("particle_mass"), py::arg("impact_velocity"),
      py::arg("tolerance") = 1e-10,
      "restitution_map(law, particle_mass, impact_velocity, tolerance=1e-10) -> (e, stuck)\n\n"
      "Restitution e [-] (0 where stuck) and the stuck flags, one `collide` per impact speed "
      "of the float64 array `impact_velocity` [m/s]; particle_mass [kg] of ONE particle.");
  m.def(
      "damping_for_restitution",
      [](const Law& law, double particle_mass, double impact_velocity, double restitution,
         double tolerance, double initial_damping) {
        cohesive::restitution_search_options o;
        o.tolerance = tolerance;
        o.initial_damping = initial_damping;
        py::gil_scoped_release unlocked;
        return cohesive::damping_for_restitution(
            [&law](double x) { return with_damping(law, x); }, particle_mass, impact_velocity,
            restitution, o);
      },
      py::arg("law"), py::arg("particle_mass"), py::arg("impact_velocity"),
      py::arg("restitution"), py::arg("tolerance") = 1e-7, py::arg("initial_damping") = 1.0,
      "damping_for_restitution(law, particle_mass, impact_velocity, restitution, "
      "tolerance=1e-7, initial_damping=1) -> RestitutionSearch\n\n"
      "The damping x (in the law's own damping unit) for which `collide(law.with_damping(x), "
      "m, v)` rebounds with the target restitution (restitution.hpp); the law's own damping "
      "is ignored. A guess near the answer as initial_damping saves collisions.");
}

// The elastic-or-damping rule behind recommended_time_step, without a second copy of it: the
// undamped law gives the elastic limit t_el/N, and dt below it means 0.1/rate bound it
// (math.hpp, explicit_time_step).
template <class Law>
void def_time_step_rule(py::module_& m) {
  m.def(
      "time_step_rule",
      [](const Law& law, double particle_mass, double velocity) {
        const double dt = law.recommended_time_step(particle_mass, velocity);
        const double dt_el = with_damping(law, 0.0).recommended_time_step(particle_mass, velocity);
        py::dict d;
        d["time_step"] = dt;
        d["elastic_limit"] = dt_el;
        d["steps_per_half_period"] = Law::steps_per_half_period;
        d["limited_by"] = dt < dt_el ? "damping" : "elastic";
        return d;
      },
      py::arg("law"), py::arg("particle_mass"), py::arg("characteristic_velocity") = 0.0,
      "time_step_rule(law, particle_mass, characteristic_velocity=0) -> dict\n\n"
      "recommended_time_step [s] and what bounds it: 'elastic' (t_el/N, t_el = pi "
      "sqrt(m_eff/k_max), N = steps_per_half_period) or 'damping' (0.1 over the damping rate); "
      "elastic_limit is t_el/N.");
}

}  // namespace

void bind_analysis(py::module_& m) {
  // ---- result types -----------------------------------------------------------------------
  py::class_<cohesive::collision_outcome>(m, "CollisionOutcome",
                                          "The outcome of one `collide` (SI units as given).")
      .def_readonly("stuck", &cohesive::collision_outcome::stuck, "True unless separated")
      .def_readonly("rebound_velocity", &cohesive::collision_outcome::rebound_velocity,
                    "Relative receding speed [m/s] where the law lets go (0 when stuck)")
      .def_readonly("restitution", &cohesive::collision_outcome::restitution,
                    "rebound_velocity / impact velocity [-]")
      .def_readonly("contact_time", &cohesive::collision_outcome::contact_time,
                    "Touch to separation [s]; inf when stuck")
      .def_readonly("max_overlap", &cohesive::collision_outcome::max_overlap,
                    "Largest overlap reached [m]")
      .def_readonly("escape_energy", &cohesive::collision_outcome::escape_energy,
                    "Relative kinetic energy left at release [J] (< 0: the margin of capture)")
      .def_readonly("steps", &cohesive::collision_outcome::steps, "Accepted integration steps")
      .def_property_readonly("end", [](const cohesive::collision_outcome& o) {
        return end_name(o.end);
      }, "'separated', 'captured', 'time_limit' or 'never_separates'")
      .def("__repr__", [](const cohesive::collision_outcome& o) {
        return std::string("CollisionOutcome(stuck=") + (o.stuck ? "True" : "False") +
               ", restitution=" + std::to_string(o.restitution) +
               ", contact_time=" + std::to_string(o.contact_time) + ")";
      });
  py::class_<cohesive::critical_velocity_result>(m, "CriticalVelocity",
                                                 "The result of `critical_velocity`.")
      .def_readonly("value", &cohesive::critical_velocity_result::value,
                    "v_c [m/s]: stuck below; inf: always sticks; 0: never sticks")
      .def_readonly("error_estimate", &cohesive::critical_velocity_result::error_estimate,
                    "Absolute error bound on v_c [m/s]")
      .def_readonly("upper_value", &cohesive::critical_velocity_result::upper_value,
                    "Above it the pair sticks again (Hertzian window) [m/s]; inf if none")
      .def_readonly("collisions", &cohesive::critical_velocity_result::collisions,
                    "Collisions integrated")
      .def_readonly("natural_velocity", &cohesive::critical_velocity_result::natural_velocity,
                    "The law's velocity unit [m/s]")
      .def_property_readonly("regime", [](const cohesive::critical_velocity_result& r) {
        return regime_name(r.regime);
      }, "'threshold', 'always_sticks' or 'never_sticks'")
      .def_property_readonly("thresholds", [](const cohesive::critical_velocity_result& r) {
        std::vector<std::pair<double, bool>> t;
        for (const auto& s : r.thresholds) t.emplace_back(s.velocity, s.sticks_below);
        return t;
      }, "Every switch found: (velocity [m/s], sticks_below)")
      .def("__repr__", [](const cohesive::critical_velocity_result& r) {
        return std::string("CriticalVelocity(value=") + std::to_string(r.value) + ", regime='" +
               regime_name(r.regime) + "')";
      });
  py::class_<cohesive::restitution_search_result>(m, "RestitutionSearch",
                                                  "The result of `damping_for_restitution`.")
      .def_property_readonly("status", [](const cohesive::restitution_search_result& r) {
        return cohesive::status_name(r.status);
      }, "'found', 'above_undamped', 'sticks_without_damping', 'sticks_before_target', "
         "'discontinuity', 'not_bracketed' or 'iteration_limit'")
      .def_readonly("damping", &cohesive::restitution_search_result::damping,
                    "The damping found, in the law's damping unit")
      .def_readonly("restitution", &cohesive::restitution_search_result::restitution,
                    "e measured at that damping")
      .def_readonly("error_estimate", &cohesive::restitution_search_result::error_estimate,
                    "Absolute error bound on the damping")
      .def_readonly("undamped_restitution",
                    &cohesive::restitution_search_result::undamped_restitution, "e at zero damping")
      .def_readonly("collisions", &cohesive::restitution_search_result::collisions,
                    "Collisions integrated")
      .def_property_readonly("ok", &cohesive::restitution_search_result::ok,
                             "True when status is 'found'")
      .def("__repr__", [](const cohesive::restitution_search_result& r) {
        return std::string("RestitutionSearch(status='") + cohesive::status_name(r.status) +
               "', damping=" + std::to_string(r.damping) + ")";
      });

  def_collision<jkr_hooke>(m);
  def_collision<dmt_hertz>(m);
  def_collision<hysteretic>(m);
  def_collision<jkr_law>(m);
  def_collision<luding>(m);
  def_collision<hooke_reversible_adhesion>(m);
  def_collision<hooke_irreversible_adhesion>(m);
  def_collision<hertz_sjkr>(m);
  def_collision<hooke_liquid_bridge>(m);
  def_collision<hertz_liquid_bridge>(m);
  def_time_step_rule<jkr_hooke>(m);
  def_time_step_rule<dmt_hertz>(m);
  def_time_step_rule<hysteretic>(m);
  def_time_step_rule<luding>(m);

  // ---- the paper's scaling functions of the critical velocity ----------------------------
  m.def("critical_velocity_F1", [](double q) { return cohesive::critical_velocity_F1(q); },
        py::arg("quality_factor"),
        "F1(Q) = v_c/(delta_eq sqrt(k_n/m)) of the Hookean-JKR law (SI Eq. 6).");
  m.def("critical_velocity_F2", [](double q) { return cohesive::critical_velocity_F2(q); },
        py::arg("quality_factor"), "F2(Q) of the Hertzian-DMT law (SI 9).");
  m.def("critical_velocity_F_hysteretic",
        [](double q, double ratio) { return cohesive::critical_velocity_F_hysteretic(q, ratio); },
        py::arg("quality_factor"), py::arg("stiffness_ratio"),
        "F_h(Q, k'_n/k_n) of the hysteretic law (SI 9).");
  m.def("critical_energy_G_jkr", [](double q) { return cohesive::critical_energy_G_jkr(q); },
        py::arg("quality_factor"), "G(Q) = E_c/(N_c delta_eq) of the Hookean-JKR law (SI Eq. 8).");
  m.def("critical_energy_G_dmt", [](double q) { return cohesive::critical_energy_G_dmt(q); },
        py::arg("quality_factor"), "G(Q) of the Hertzian-DMT law (SI Eq. 8).");
  m.def("critical_energy_G_hysteretic",
        [](double q, double ratio) { return cohesive::critical_energy_G_hysteretic(q, ratio); },
        py::arg("quality_factor"), py::arg("stiffness_ratio"),
        "G(Q, k'_n/k_n) of the hysteretic law (SI Eq. 8).");

  // ---- material ---------------------------------------------------------------------------
  m.def("effective_modulus", &cohesive::effective_modulus<double>, py::arg("youngs_i"),
        py::arg("poisson_i"), py::arg("youngs_j"), py::arg("poisson_j"),
        "E* = 1/((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j) [Pa] (Johnson, Contact Mechanics, "
        "Eq. 4.22); identical spheres: E/(2(1 - nu^2)).");
  m.def("effective_radius", &cohesive::effective_radius<double>, py::arg("radius_i"),
        py::arg("radius_j"), "R* = R_i R_j/(R_i + R_j) [m]: RADII, not diameters (R/2 for two "
        "identical spheres, R_i on a wall: radius_j = inf).");
  m.def("effective_mass", &cohesive::effective_mass<double>, py::arg("mass_i"), py::arg("mass_j"),
        "m_eff = m_i m_j/(m_i + m_j) [kg] (m/2 for two identical particles).");
  m.def("hertz_stiffness",
        [](double e, double r) { return cohesive::hertz_stiffness(e, r); },
        py::arg("effective_modulus"), py::arg("effective_radius"),
        "k_n = (4/3) E* sqrt(R*) [N/m^{3/2}] (Johnson Eq. 4.23).");
  m.def("dmt_pull_off_force",
        [](double r, std::optional<double> g, std::optional<double> w) {
          return cohesive::dmt_pull_off_force(r, energy_from("dmt_pull_off_force", g, w));
        },
        py::arg("effective_radius"), py::kw_only(), py::arg("gamma") = py::none(),
        py::arg("work_of_adhesion") = py::none(),
        "4 pi gamma R* = 2 pi w R* [N] (Derjaguin, Muller & Toporov 1975).");
  m.def("jkr_pull_off_force",
        [](double r, std::optional<double> g, std::optional<double> w) {
          return cohesive::jkr_pull_off_force(r, energy_from("jkr_pull_off_force", g, w));
        },
        py::arg("effective_radius"), py::kw_only(), py::arg("gamma") = py::none(),
        py::arg("work_of_adhesion") = py::none(),
        "3 pi gamma R* = (3/2) pi w R* [N] (Johnson, Kendall & Roberts 1971).");

  // ---- restitution closed forms -----------------------------------------------------------
  m.def("linear_damping_for_restitution", &cohesive::linear_damping_for_restitution<double>,
        py::arg("stiffness"), py::arg("effective_mass"), py::arg("restitution"),
        "gamma_n = -2 ln e sqrt(k/m_eff)/sqrt(pi^2 + ln^2 e) [1/s] of a linear spring-dashpot "
        "(Schaefer, Dippel & Wolf, J. Phys. I France 6 (1996) 5); m_eff [kg] the REDUCED mass.");
  m.def("linear_restitution", &cohesive::linear_restitution<double>, py::arg("stiffness"),
        py::arg("effective_mass"), py::arg("damping"),
        "e = exp(-pi zeta/sqrt(1 - zeta^2)), zeta = gamma_n/(2 sqrt(k/m_eff)) [-].");
  m.def("quality_factor_for_restitution", &cohesive::quality_factor_for_restitution<double>,
        py::arg("restitution"),
        "Q(e) = sqrt((1 + pi^2/ln^2 e)/8): the Q of jkr_hooke / dmt_hooke_hysteretic whose "
        "restitution without adhesion is e.");
  m.def("restitution_for_quality_factor", &cohesive::restitution_for_quality_factor<double>,
        py::arg("quality_factor"), "e(Q) = exp(-pi/sqrt(8 Q^2 - 1)), 0 when overdamped.");
  m.def("hertz_restitution_estimate", &cohesive::hertz_restitution_estimate<double>,
        py::arg("stiffness"), py::arg("effective_mass"), py::arg("damping"),
        py::arg("impact_velocity"),
        "First-order e of the viscous Hertz contact m_eff gamma_n sqrt(delta) rate "
        "(restitution.hpp); an estimate.");
  m.def("hertz_damping_estimate", &cohesive::hertz_damping_estimate<double>,
        py::arg("stiffness"), py::arg("effective_mass"), py::arg("impact_velocity"),
        py::arg("restitution"), "The inverse of hertz_restitution_estimate [1/(s m^{1/2})].");

  // ---- scaling and rheology ---------------------------------------------------------------
  m.def(
      "effective_adhesion",
      [](const jkr_hooke& law, double d, double mass, std::optional<double> a,
         std::optional<double> b) {
        auto e = cohesive::adhesion_exponents<double>::hookean_jkr();
        if (a) e.a = *a;
        if (b) e.b = *b;
        return cohesive::effective_adhesion(law, d, mass, e);
      },
      py::arg("law"), py::arg("diameter"), py::arg("particle_mass"), py::arg("a") = py::none(),
      py::arg("b") = py::none(),
      "N_c^eff = N_c (N_c/(k_n d))^a Q^-b [N] of the Hookean-JKR law, a = 1/2, b = 1/4 (main "
      "text Eq. 2); d the particle DIAMETER [m], particle_mass [kg] ONE particle's mass.");
  m.def(
      "effective_adhesion",
      [](const dmt_hertz& law, double d, double mass, std::optional<double> a,
         std::optional<double> b) {
        auto e = cohesive::adhesion_exponents<double>::hertzian_dmt();
        if (a) e.a = *a;
        if (b) e.b = *b;
        return cohesive::effective_adhesion(law, d, mass, e);
      },
      py::arg("law"), py::arg("diameter"), py::arg("particle_mass"), py::arg("a") = py::none(),
      py::arg("b") = py::none(),
      "N_c^eff = N_c (N_c/(k_n d^{3/2}))^a Q^-b [N] of the Hertzian-DMT law, a = 1/3, "
      "b = 3/4 (SI 6, Eq. 4).");
  m.def(
      "effective_adhesion_of",
      [](double adhesion, double stiffness, double q, double d, double a, double b, double c) {
        return cohesive::effective_adhesion(adhesion, stiffness, q, d,
                                            cohesive::adhesion_exponents<double>{a, b, c});
      },
      py::arg("adhesion"), py::arg("stiffness"), py::arg("quality_factor"), py::arg("diameter"),
      py::arg("a"), py::arg("b"), py::arg("length_power"),
      "N_c (N_c/(k_n d^c))^a Q^-b from raw numbers (main text Eq. 2; SI 6 Eq. 4).");
  m.def("cohesion_number", &cohesive::cohesion_number<double>, py::arg("adhesion"),
        py::arg("pressure"), py::arg("diameter"),
        "C = N_c/(P d^2) [-] (main text); pass N_c^eff for C_eff. P [Pa], d the DIAMETER [m].");
  m.def("inertial_number", &cohesive::inertial_number<double>, py::arg("shear_rate"),
        py::arg("diameter"), py::arg("pressure"), py::arg("density"),
        "I = shear_rate d/sqrt(P/rho) [-] (GDR MiDi 2004): 1/s, m, Pa, kg/m^3.");
  m.def(
      "mu_of_i",
      [](double i, double mu_s, double mu_m, double i0) {
        return cohesive::mu_of_i<double>{mu_s, mu_m, i0}(i);
      },
      py::arg("inertial_number"), py::arg("static_friction") = 0.36,
      py::arg("limit_friction") = 0.75, py::arg("reference_inertial") = 0.37,
      "mu(I) = mu_s + (mu_m - mu_s)/(1 + I_0/I) (Jop, Forterre & Pouliquen 2006); defaults: "
      "SI 8's cohesionless fit.");
  m.def(
      "cohesive_mu_of_i",
      [](double c, double i, double mu_s, double mu_m, double i0, double beta, double alpha,
         double prefactor) {
        return cohesive::cohesive_mu_of_i<double>{{mu_s, mu_m, i0}, beta, alpha, prefactor}(c, i);
      },
      py::arg("effective_cohesion"), py::arg("inertial_number"), py::arg("static_friction") = 0.37,
      py::arg("limit_friction") = 0.76, py::arg("reference_inertial") = 0.34,
      py::arg("beta") = 4.0, py::arg("alpha") = 0.1, py::arg("prefactor") = 1.31,
      "mu(C_eff, I) of Berger et al. (EPL 2016) as SI Eq. 5; defaults: SI 8's cohesive fit. "
      "NaN outside I < (1 + alpha C_eff)^{1/2}.");

  // ---- coarse-grained stress of one snapshot (3D) -----------------------------------------
  m.def(
      "coarse_grained_stress",
      [](py::handle origin, py::handle cell_size, std::vector<int> counts, py::handle mass,
         py::handle radius, py::handle position, py::handle velocity, py::handle force,
         py::handle position_i, py::handle position_j) {
        using cg = cohesive::coarse_grained_stress<double, 3>;
        const std::string fn = "coarse_grained_stress";
        const array_view o = float64_array(origin, fn, "origin");
        const array_view c = float64_array(cell_size, fn, "cell_size");
        if (o.size != 3 || c.size != 3 || counts.size() != 3)
          throw py::value_error(fn + ": origin, cell_size and counts must have 3 elements each");
        cg::grid g{cg::vector(o.data[0], o.data[1], o.data[2]),
                   cg::vector(c.data[0], c.data[1], c.data[2]),
                   cg::index{counts[0], counts[1], counts[2]}};
        const array_view pm = float64_array(mass, fn, "mass");
        const array_view pr = float64_array(radius, fn, "radius");
        const array_view px = float64_rows(position, fn, "position", 3);
        const array_view pv = float64_rows(velocity, fn, "velocity", 3);
        require_same_size(fn, "radius", pr, "mass", pm);
        require_same_size(fn, "position", px, "mass", pm);
        require_same_size(fn, "velocity", pv, "mass", pm);
        const array_view cf = float64_rows(force, fn, "force", 3);
        const array_view ci = float64_rows(position_i, fn, "position_i", 3);
        const array_view cj = float64_rows(position_j, fn, "position_j", 3);
        require_same_size(fn, "position_i", ci, "force", cf);
        require_same_size(fn, "position_j", cj, "force", cf);
        cg s(g);
        const auto vec = [](const double* p, std::size_t i) {
          return cg::vector(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
        };
        for (std::size_t i = 0; i < pm.size; ++i)
          s.add_particle(pm.data[i], pr.data[i], vec(px.data, i), vec(pv.data, i));
        for (std::size_t k = 0; k < cf.size; ++k)
          s.add_contact(vec(cf.data, k), vec(ci.data, k), vec(cj.data, k));
        s.end_frame();
        const auto nb = static_cast<py::ssize_t>(s.size());
        py::array_t<double> contact({nb, py::ssize_t(3), py::ssize_t(3)});
        py::array_t<double> kinetic({nb, py::ssize_t(3), py::ssize_t(3)});
        py::array_t<double> centre({nb, py::ssize_t(3)});
        py::array_t<double> mean_velocity({nb, py::ssize_t(3)});
        py::array_t<double> solid(nb), rms(nb), count(nb);
        double *pc = contact.mutable_data(), *pk = kinetic.mutable_data(),
               *pce = centre.mutable_data(), *pmv = mean_velocity.mutable_data(),
               *ps = solid.mutable_data(), *prms = rms.mutable_data(), *pn = count.mutable_data();
        for (std::size_t b = 0; b < s.size(); ++b) {
          const cg::bin_result r = s.result(b);
          for (int i = 0; i < 3; ++i) {
            const auto ui = static_cast<std::size_t>(i);
            pce[3 * b + ui] = r.centre[i];
            pmv[3 * b + ui] = r.mean_velocity[i];
            for (int j = 0; j < 3; ++j) {
              const auto uj = static_cast<std::size_t>(j);
              pc[9 * b + 3 * ui + uj] = r.contact_stress(i, j);
              pk[9 * b + 3 * ui + uj] = r.kinetic_stress(i, j);
            }
          }
          ps[b] = r.solid_fraction;
          prms[b] = r.velocity_rms;
          pn[b] = r.particles;
        }
        py::dict d;
        d["contact_stress"] = contact;
        d["kinetic_stress"] = kinetic;
        d["stress"] = contact.attr("__add__")(kinetic);
        d["solid_fraction"] = solid;
        d["mean_velocity"] = mean_velocity;
        d["velocity_rms"] = rms;
        d["particles"] = count;
        d["centre"] = centre;
        return d;
      },
      py::arg("origin"), py::arg("cell_size"), py::arg("counts"), py::arg("mass"),
      py::arg("radius"), py::arg("position"), py::arg("velocity"), py::arg("force"),
      py::arg("position_i"), py::arg("position_j"),
      "coarse_grained_stress(origin, cell_size, counts, mass, radius, position, velocity, "
      "force, position_i, position_j) -> dict\n\n"
      "sigma = (1/V) sum F_ij x_ij + (1/V) sum m (c - v)(c - v) per bin of a regular 3D grid "
      "(SI Eq. 3; positive in compression), for one snapshot: particles (mass [kg], radius "
      "[m], position and velocity (n, 3)), contacts (force on i from j [N], the centres "
      "x_i and x_j, (c, 3) each). Bins are flat-indexed with the x index fastest. Returns "
      "arrays per bin: contact_stress, kinetic_stress, stress (nb, 3, 3) [Pa], "
      "solid_fraction, mean_velocity (nb, 3), velocity_rms, particles, centre (nb, 3).");

  // ---- the calculator's helpers -----------------------------------------------------------
  m.def(
      "sphere_mass",
      [](double density, double diameter) {
        cohesive::detail::throw_if_invalid(cohesive::detail::first_violation(
            {cohesive::detail::require_positive_finite("sphere_mass", "density", density),
             cohesive::detail::require_positive_finite("sphere_mass", "diameter", diameter)}));
        // m = rho pi d^3/6, the mass of a solid sphere of diameter d.
        return density * cohesive::detail::pi<double>() * diameter * diameter * diameter / 6.0;
      },
      py::arg("density"), py::arg("diameter"),
      "m = rho pi d^3/6 [kg]: density [kg/m^3], DIAMETER [m].");
  m.def(
      "equivalent_hookean_stiffness",
      [](double effective_modulus, double effective_radius, double particle_mass,
         double impact_velocity) {
        cohesive::detail::throw_if_invalid(cohesive::detail::require_positive_finite(
            "equivalent_hookean_stiffness", "impact_velocity", impact_velocity));
        // The linear spring with Hertz's largest overlap at speed v: ½ m_eff v² = ½ k δ_max²
        // with δ_max of the Hertz impact (Johnson, Contact Mechanics, §11.4;
        // dmt_hertz::max_overlap without adhesion).
        const dmt_hertz hertz =
            dmt_hertz::from_material(effective_modulus, effective_radius,
                                     cohesive::surface_energy<double>::per_surface(0.0));
        const double d = hertz.max_overlap(particle_mass, impact_velocity);
        return 0.5 * particle_mass * impact_velocity * impact_velocity / (d * d);
      },
      py::arg("effective_modulus"), py::arg("effective_radius"), py::arg("particle_mass"),
      py::arg("impact_velocity"),
      "k_n [N/m] of the Hookean spring whose largest overlap at impact_velocity [m/s] equals "
      "that of the Hertz contact of E* [Pa] and R* [m]: k_n = m_eff v^2/delta_max^2, "
      "m_eff = m/2 (particle_mass [kg] ONE particle's mass).");

  // ---- the benchmark's C++ side: the batch call timed in C++, in this process ------------
  m.def(
      "_time_batch_force",
      [](const jkr_hooke& law, py::handle overlap, py::handle rate, py::handle mass,
         py::handle out, int repetitions) {
        const std::string fn = "_time_batch_force";
        const array_view d = float64_array(overlap, fn, "overlap");
        const array_view r = float64_array(rate, fn, "overlap_rate");
        const array_view em = float64_array(mass, fn, "effective_mass");
        const array_view o = float64_array(out, fn, "out", true);
        require_same_size(fn, "overlap_rate", r, "overlap", d);
        require_same_size(fn, "effective_mass", em, "overlap", d);
        require_same_size(fn, "out", o, "overlap", d);
        std::vector<double> seconds;
        py::gil_scoped_release unlocked;
        for (int k = 0; k < repetitions; ++k) {
          const auto t0 = std::chrono::steady_clock::now();
          cohesive::batch_force(law, d.size, d.data, r.data, em.data, o.data);
          const auto t1 = std::chrono::steady_clock::now();
          seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
        }
        return seconds;
      },
      py::arg("law"), py::arg("overlap"), py::arg("overlap_rate"), py::arg("effective_mass"),
      py::arg("out"), py::arg("repetitions"),
      "Seconds per batch_force call, timed in C++ (the benchmark's reference).");
  m.def(
      "_time_batch_force",
      [](const hysteretic& law, py::handle overlap, py::handle rate, py::handle mass,
         py::handle history, py::handle out, int repetitions) {
        const std::string fn = "_time_batch_force";
        const array_view d = float64_array(overlap, fn, "overlap");
        const array_view r = float64_array(rate, fn, "overlap_rate");
        const array_view em = float64_array(mass, fn, "effective_mass");
        const array_view h = float64_array(history, fn, "history", true);
        const array_view o = float64_array(out, fn, "out", true);
        require_same_size(fn, "overlap_rate", r, "overlap", d);
        require_same_size(fn, "effective_mass", em, "overlap", d);
        require_same_size(fn, "history", h, "overlap", d);
        require_same_size(fn, "out", o, "overlap", d);
        std::vector<double> seconds;
        py::gil_scoped_release unlocked;
        for (int k = 0; k < repetitions; ++k) {
          const auto t0 = std::chrono::steady_clock::now();
          cohesive::batch_force(law, d.size, d.data, r.data, em.data, h.data, o.data);
          const auto t1 = std::chrono::steady_clock::now();
          seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
        }
        return seconds;
      },
      py::arg("law"), py::arg("overlap"), py::arg("overlap_rate"), py::arg("effective_mass"),
      py::arg("history"), py::arg("out"), py::arg("repetitions"),
      "Seconds per batch_force call with histories, timed in C++.");
}

}  // namespace cohesive_python
