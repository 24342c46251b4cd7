// python/src/laws.cpp: the normal laws as Python classes: construction (from parameters, from a
// quality factor, from material constants), the closed-form analysis, and `force` /
// `elastic_force` on numbers or on float64 arrays through the batch kernels (batch.hpp).
#include <cohesive/batch.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/luding.hpp>
#include <cohesive/material.hpp>

#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "common.hpp"
#include "laws.hpp"
#include "kernels.hpp"

namespace cohesive_python {

// The one scalar of each history of these laws (δ_0, formed, δ_max), for the arrays and
// numbers of the kernels (kernels.hpp).
template <>
struct history_scalar<cohesive::hysteretic_history<double>> {
  static double get(const cohesive::hysteretic_history<double>& h) { return h.unloading_offset; }
  static cohesive::hysteretic_history<double> make(double v) { return {v}; }
};
template <>
struct history_scalar<cohesive::jkr_history<double>> {
  static double get(const cohesive::jkr_history<double>& h) { return h.formed; }
  static cohesive::jkr_history<double> make(double v) { return {v}; }
};
template <>
struct history_scalar<cohesive::luding_history<double>> {
  static double get(const cohesive::luding_history<double>& h) { return h.max_overlap; }
  static cohesive::luding_history<double> make(double v) { return {v}; }
};

namespace {



// Members common to the laws with a particle-mass analysis.
template <class Law, class Class>
void def_time_analysis(Class& c) {
  c.def("linearised_frequency", &Law::linearised_frequency, py::arg("particle_mass"),
        "Angular frequency [rad/s] of small oscillations about the rest point for two particles "
        "of mass `particle_mass` [kg] each (m_eff = m/2).");
  c.def("max_overlap", &Law::max_overlap, py::arg("particle_mass"), py::arg("impact_velocity"),
        "Largest overlap [m] of an undamped head-on collision of two particles of mass "
        "`particle_mass` [kg] at relative speed `impact_velocity` [m/s].");
  c.def("recommended_time_step", &Law::recommended_time_step, py::arg("particle_mass"),
        py::arg("characteristic_velocity") = 0.0,
        "Explicit (velocity-Verlet) time step [s]: min(t_el/N, 0.1/damping rate), "
        "t_el = pi sqrt(m_eff/k_max), N = steps_per_half_period; `particle_mass` [kg] is ONE "
        "particle's mass, the velocity [m/s] matters for the Hertzian law only.");
  c.def_property_readonly_static(
      "steps_per_half_period", [](py::object) { return Law::steps_per_half_period; },
      "Time steps per elastic half period in recommended_time_step.");
}

template <class Law>
Law with_damping(const Law& law, double damping) {
  auto p = law.parameters();
  p.damping = damping;
  return Law(p);
}

}  // namespace

void bind_laws(py::module_& m) {
  // ---- jkr_hooke -------------------------------------------------------------------------
  py::class_<jkr_hooke> jh(m, "jkr_hooke", R"doc(
The Hookean-JKR law of Mandal, Nicolas & Pouliquen, PNAS 117 (2020), main text:

    N(delta, rate) = k_n delta - sqrt(4 N_c k_n delta) + m_eff gamma_n rate   (delta > 0)

N > 0 repulsive. Units are the caller's (SI here): stiffness k_n [N/m], adhesion N_c [N]
(the pull-off force), damping gamma_n [1/s]. Analysis members take `particle_mass`, the mass
m of ONE of two identical particles (m_eff = m/2); Q = sqrt(k_n/m)/gamma_n.
Invalid parameters raise cohesive.InvalidParameter (a ValueError) naming field, value, rule.
)doc");
  jh.def(py::init<double, double, double>(), py::arg("stiffness"), py::arg("adhesion"),
         py::arg("damping") = 0.0,
         "jkr_hooke(stiffness, adhesion, damping=0): k_n [N/m] > 0, N_c [N] >= 0, "
         "gamma_n [1/s] >= 0.")
      .def_static("from_quality_factor", &jkr_hooke::from_quality_factor, py::arg("stiffness"),
                  py::arg("adhesion"), py::arg("quality_factor"), py::arg("particle_mass"),
                  "The law with gamma_n = sqrt(k_n/m)/Q: stiffness [N/m], adhesion [N], Q [-] "
                  "(inf: undamped), particle_mass m [kg] of ONE particle.")
      .def_static(
          "from_surface_energy",
          [](double stiffness, double effective_radius, std::optional<double> gamma,
             std::optional<double> work_of_adhesion, double damping) {
            return jkr_hooke::from_surface_energy(
                stiffness, effective_radius,
                energy_from("jkr_hooke.from_surface_energy", gamma, work_of_adhesion), damping);
          },
          py::arg("stiffness"), py::arg("effective_radius"), py::kw_only(),
          py::arg("gamma") = py::none(), py::arg("work_of_adhesion") = py::none(),
          py::arg("damping") = 0.0,
          "The law with the JKR pull-off force N_c = 3 pi gamma R* (Johnson, Kendall & Roberts "
          "1971): stiffness k_n [N/m], effective_radius R* = R_i R_j/(R_i + R_j) [m], and exactly "
          "one of gamma (ONE surface) or work_of_adhesion (w = 2 gamma) [J/m^2]; damping [1/s].")
      .def_property_readonly("stiffness", &jkr_hooke::stiffness, "k_n [N/m]")
      .def_property_readonly("adhesion", &jkr_hooke::adhesion, "N_c [N], the pull-off force")
      .def_property_readonly("damping", &jkr_hooke::damping, "gamma_n [1/s]")
      .def("with_damping", &with_damping<jkr_hooke>, py::arg("damping"),
           "The same law with damping gamma_n [1/s].")
      .def("equilibrium_overlap", &jkr_hooke::equilibrium_overlap,
           "delta_eq = 4 N_c/k_n [m], where the elastic force vanishes.")
      .def("pull_off_force", &jkr_hooke::pull_off_force, "The largest tension N_c [N].")
      .def("pull_off_overlap", &jkr_hooke::pull_off_overlap,
           "The overlap N_c/k_n [m] of the largest tension.")
      .def("separation_work", [](const jkr_hooke& l, double d) { return l.separation_work(d); },
           py::arg("overlap"), "Quasi-static work [J] to pull the pair from overlap [m] to 0.")
      .def("well_depth", &jkr_hooke::well_depth, "Energy well depth (8/3) N_c^2/k_n [J].")
      .def("quality_factor", &jkr_hooke::quality_factor, py::arg("particle_mass"),
           "Q = sqrt(k_n/m)/gamma_n [-], m [kg] ONE particle's mass; inf undamped.")
      .def("damping_for_quality_factor", &jkr_hooke::damping_for_quality_factor,
           py::arg("quality_factor"), py::arg("particle_mass"),
           "gamma_n = sqrt(k_n/m)/Q [1/s].")
      .def("restitution_without_adhesion", &jkr_hooke::restitution_without_adhesion,
           py::arg("particle_mass"), "exp(-pi/sqrt(8 Q^2 - 1)) [-], the N_c -> 0 restitution.")
      .def("contact_time", &jkr_hooke::contact_time, py::arg("particle_mass"),
           py::arg("impact_velocity") = 0.0,
           "Contact duration [s] for N_c -> 0: pi/sqrt(2 k_n/m - gamma_n^2/4).")
      .def("max_stiffness", &jkr_hooke::max_stiffness, "The largest slope dN_el/d(delta) [N/m].")
      .def("__repr__", [](const jkr_hooke& l) {
        return "jkr_hooke(stiffness=" + number(l.stiffness()) + ", adhesion=" +
               number(l.adhesion()) + ", damping=" + number(l.damping()) + ")";
      });
  def_time_analysis<jkr_hooke>(jh);
  def_kernels<jkr_hooke>(jh, "jkr_hooke", "Stateless: no history.");

  // ---- dmt_hertz -------------------------------------------------------------------------
  py::class_<dmt_hertz> dh(m, "dmt_hertz", R"doc(
The Hertzian-DMT law (Mandal, Nicolas & Pouliquen, PNAS 117 (2020), SI Eq. 1):

    N(delta, rate) = k_n delta^{3/2} + m_eff gamma_n sqrt(delta) rate - N_c   (delta > 0)

N > 0 repulsive. stiffness k_n [N/m^{3/2}], adhesion N_c [N], damping gamma_n
[1/(s m^{1/2})]. From material constants (as LAMMPS `dmt`): k_n = (4/3) E* sqrt(R*),
N_c = 4 pi gamma R* (gamma of ONE surface), gamma_n = eta_n0 sqrt(R*).
Q = sqrt(3) k_n^{2/3}/(gamma_n m^{1/2} N_c^{1/6}) with m ONE particle's mass (SI 1).
)doc");
  dh.def(py::init<double, double, double>(), py::arg("stiffness"), py::arg("adhesion"),
         py::arg("damping") = 0.0,
         "dmt_hertz(stiffness, adhesion, damping=0): k_n [N/m^{3/2}] > 0, N_c [N] >= 0, "
         "gamma_n [1/(s m^{1/2})] >= 0.")
      .def_static("from_quality_factor", &dmt_hertz::from_quality_factor, py::arg("stiffness"),
                  py::arg("adhesion"), py::arg("quality_factor"), py::arg("particle_mass"),
                  "The law with the damping of quality factor Q (SI 1); N_c > 0 unless Q = inf.")
      .def_static(
          "from_material",
          [](double effective_modulus, double effective_radius, std::optional<double> gamma,
             std::optional<double> work_of_adhesion, double viscoelastic_coefficient) {
            return dmt_hertz::from_material(
                effective_modulus, effective_radius,
                energy_from("dmt_hertz.from_material", gamma, work_of_adhesion),
                viscoelastic_coefficient);
          },
          py::arg("effective_modulus"), py::arg("effective_radius"), py::kw_only(),
          py::arg("gamma") = py::none(), py::arg("work_of_adhesion") = py::none(),
          py::arg("viscoelastic_coefficient") = 0.0,
          "k_n = (4/3) E* sqrt(R*), N_c = 4 pi gamma R*, gamma_n = eta_n0 sqrt(R*): "
          "effective_modulus E* [Pa], effective_radius R* [m], exactly one of gamma (ONE "
          "surface) or work_of_adhesion (w = 2 gamma) [J/m^2], eta_n0 [1/(s m)].")
      .def_property_readonly("stiffness", &dmt_hertz::stiffness, "k_n [N/m^{3/2}]")
      .def_property_readonly("adhesion", &dmt_hertz::adhesion, "N_c [N]")
      .def_property_readonly("damping", &dmt_hertz::damping, "gamma_n [1/(s m^{1/2})]")
      .def("with_damping", &with_damping<dmt_hertz>, py::arg("damping"),
           "The same law with damping gamma_n [1/(s m^{1/2})].")
      .def("equilibrium_overlap", &dmt_hertz::equilibrium_overlap,
           "delta_eq = (N_c/k_n)^{2/3} [m].")
      .def("pull_off_force", &dmt_hertz::pull_off_force, "N_c [N].")
      .def("pull_off_overlap", &dmt_hertz::pull_off_overlap, "0: the tension is largest at touch.")
      .def("separation_work", [](const dmt_hertz& l, double d) { return l.separation_work(d); },
           py::arg("overlap"), "Quasi-static work [J] to pull the pair from overlap [m] to 0.")
      .def("well_depth", &dmt_hertz::well_depth, "(3/5) N_c delta_eq [J].")
      .def("quality_factor", &dmt_hertz::quality_factor, py::arg("particle_mass"),
           "Q [-] of SI 1, m [kg] ONE particle's mass; inf without damping or adhesion.")
      .def("damping_for_quality_factor", &dmt_hertz::damping_for_quality_factor,
           py::arg("quality_factor"), py::arg("particle_mass"), "gamma_n for Q (SI 1).")
      .def("contact_time", &dmt_hertz::contact_time, py::arg("particle_mass"),
           py::arg("impact_velocity"), "Hertz contact duration [s] at the impact speed [m/s].")
      .def("stiffness_at", &dmt_hertz::stiffness_at, py::arg("overlap"),
           "dN_el/d(delta) = (3/2) k_n sqrt(delta) [N/m].")
      .def("__repr__", [](const dmt_hertz& l) {
        return "dmt_hertz(stiffness=" + number(l.stiffness()) + ", adhesion=" +
               number(l.adhesion()) + ", damping=" + number(l.damping()) + ")";
      });
  def_time_analysis<dmt_hertz>(dh);
  def_kernels<dmt_hertz>(dh, "dmt_hertz", "Stateless: no history.");

  // ---- dmt_hooke_hysteretic --------------------------------------------------------------
  py::class_<hysteretic> hy(m, "dmt_hooke_hysteretic", R"doc(
The hysteretic Hookean-DMT law (Mandal, Nicolas & Pouliquen, PNAS 117 (2020), SI 2): loading
line k_n delta, unloading/reloading lines of slope k'_n > k_n, adhesive line k_n delta - N_c,
plus m_eff gamma_n rate. loading_stiffness k_n, unloading_stiffness k'_n [N/m], adhesion N_c
[N], damping gamma_n [1/s]. History: delta_0 [m], the zero-force overlap of the present
unloading line, one float per contact kept by the caller (0: a fresh contact).
)doc");
  hy.def(py::init<double, double, double, double>(), py::arg("loading_stiffness"),
         py::arg("unloading_stiffness"), py::arg("adhesion"), py::arg("damping") = 0.0,
         "dmt_hooke_hysteretic(loading_stiffness, unloading_stiffness, adhesion, damping=0): "
         "k_n, k'_n > k_n [N/m], N_c [N], gamma_n [1/s].")
      .def_static("from_quality_factor", &hysteretic::from_quality_factor,
                  py::arg("loading_stiffness"), py::arg("unloading_stiffness"),
                  py::arg("adhesion"), py::arg("quality_factor"), py::arg("particle_mass"),
                  "gamma_n = sqrt(k_n/m)/Q with the LOADING stiffness (a convention, SI 7).")
      .def_static(
          "from_surface_energy",
          [](double k, double kp, double effective_radius, std::optional<double> gamma,
             std::optional<double> work_of_adhesion, double damping) {
            return hysteretic::from_surface_energy(
                k, kp, effective_radius,
                energy_from("dmt_hooke_hysteretic.from_surface_energy", gamma, work_of_adhesion),
                damping);
          },
          py::arg("loading_stiffness"), py::arg("unloading_stiffness"),
          py::arg("effective_radius"), py::kw_only(), py::arg("gamma") = py::none(),
          py::arg("work_of_adhesion") = py::none(), py::arg("damping") = 0.0,
          "The law with the DMT pull-off N_c = 4 pi gamma R* (gamma of ONE surface, or "
          "work_of_adhesion w = 2 gamma [J/m^2]); R* [m].")
      .def_property_readonly("loading_stiffness", &hysteretic::loading_stiffness, "k_n [N/m]")
      .def_property_readonly("stiffness", &hysteretic::stiffness, "k_n [N/m] (loading)")
      .def_property_readonly("unloading_stiffness", &hysteretic::unloading_stiffness,
                             "k'_n [N/m]")
      .def_property_readonly("adhesion", &hysteretic::adhesion, "N_c [N]")
      .def_property_readonly("damping", &hysteretic::damping, "gamma_n [1/s]")
      .def("with_damping", &with_damping<hysteretic>, py::arg("damping"),
           "The same law with damping gamma_n [1/s].")
      .def("minimum_overlap", &hysteretic::minimum_overlap, py::arg("max_overlap"),
           "Zero-force overlap [m] of the unloading line from max_overlap [m].")
      .def("reloading_overlap", &hysteretic::reloading_overlap, py::arg("min_overlap"),
           "Where reloading from min_overlap [m] meets the loading line [m].")
      .def("equilibrium_overlap",
           [](const hysteretic& l, std::optional<double> mx) {
             return mx ? l.equilibrium_overlap(*mx) : l.equilibrium_overlap();
           },
           py::arg("max_overlap") = py::none(),
           "N_c/k_n [m] (a pair at rest on the adhesive line), or the rest overlap after "
           "loading to max_overlap [m].")
      .def("pull_off_force",
           [](const hysteretic& l, std::optional<double> mx) {
             return mx ? l.pull_off_force(*mx) : l.pull_off_force();
           },
           py::arg("max_overlap") = py::none(), "N_c [N] (or after loading to max_overlap).")
      .def("pull_off_overlap", &hysteretic::pull_off_overlap, "0 [m].")
      .def("separation_work",
           [](const hysteretic& l, double d, double h) {
             return l.separation_work(d, history_of<hysteretic>(h));
           },
           py::arg("overlap"), py::arg("history") = 0.0,
           "Quasi-static work [J] to pull apart from overlap [m] on the line of history delta_0.")
      .def("well_depth", &hysteretic::well_depth, "Energy well depth [J].")
      .def("branch",
           [](const hysteretic& l, double d, double h) {
             switch (l.branch(d, history_of<hysteretic>(h))) {
               case cohesive::hysteretic_branch::loading: return "loading";
               case cohesive::hysteretic_branch::unloading: return "unloading";
               case cohesive::hysteretic_branch::adhesive: return "adhesive";
             }
             return "unknown";
           },
           py::arg("overlap"), py::arg("history") = 0.0,
           "'loading', 'unloading' or 'adhesive': the line the elastic force follows.")
      .def("quality_factor", &hysteretic::quality_factor, py::arg("particle_mass"),
           "Q = sqrt(k_n/m)/gamma_n [-] (loading stiffness; a convention, SI 7).")
      .def("damping_for_quality_factor", &hysteretic::damping_for_quality_factor,
           py::arg("quality_factor"), py::arg("particle_mass"), "gamma_n = sqrt(k_n/m)/Q [1/s].")
      .def("restitution_without_adhesion", &hysteretic::restitution_without_adhesion,
           py::arg("particle_mass"), "exp(-pi/sqrt(8 Q^2 - 1)) [-] for N_c -> 0.")
      .def("contact_time", &hysteretic::contact_time, py::arg("particle_mass"),
           py::arg("impact_velocity") = 0.0, "Contact duration [s] for N_c -> 0.")
      .def("max_stiffness", &hysteretic::max_stiffness, "k'_n [N/m].")
      .def("__repr__", [](const hysteretic& l) {
        return "dmt_hooke_hysteretic(loading_stiffness=" + number(l.loading_stiffness()) +
               ", unloading_stiffness=" + number(l.unloading_stiffness()) +
               ", adhesion=" + number(l.adhesion()) + ", damping=" + number(l.damping()) + ")";
      });
  def_time_analysis<hysteretic>(hy);
  def_kernels<hysteretic>(hy, "dmt_hooke_hysteretic",
                          "History: delta_0 [m]; with numbers pass it as a float (default 0) "
                          "and get (N, new delta_0); with arrays pass a writable float64 array, "
                          "updated in place.");

  // ---- jkr (full theory) -----------------------------------------------------------------
  const auto detachment_of = [](const std::string& s) {
    if (s == "force_minimum") return cohesive::jkr_detachment::force_minimum;
    if (s == "displacement_limit") return cohesive::jkr_detachment::displacement_limit;
    throw py::value_error("jkr: detachment = '" + s +
                          "' is invalid: must be 'force_minimum' or 'displacement_limit'");
  };
  py::class_<jkr_law> jk(m, "jkr", R"doc(
The full JKR theory (Johnson, Kendall & Roberts, Proc. R. Soc. A 324 (1971) 301; LAMMPS `jkr`):
N = 4 E* a^3/(3 R*) - 4 sqrt(pi gamma E* a^3) + eta_n0 m_eff a rate, a(delta) in closed form,
held in tension down to -delta_c ('force_minimum') or -3^{2/3} delta_c ('displacement_limit').
effective_modulus E* [Pa], effective_radius R* [m], surface_energy gamma of ONE surface
[J/m^2] (pull-off 3 pi gamma R*), damping eta_n0 [1/(s m)]. History: `formed` (1 while the
contact holds, 0 otherwise), one float per contact kept by the caller.
)doc");
  jk.def(py::init([detachment_of](double e, double r, double g, double damping,
                                  const std::string& det) {
           return jkr_law(jkr_law::params{e, r, g, damping, detachment_of(det)});
         }),
         py::arg("effective_modulus"), py::arg("effective_radius"), py::arg("surface_energy"),
         py::arg("damping") = 0.0, py::arg("detachment") = "force_minimum",
         "jkr(effective_modulus, effective_radius, surface_energy, damping=0, "
         "detachment='force_minimum'): E* [Pa], R* [m], gamma of ONE surface [J/m^2], "
         "eta_n0 [1/(s m)].")
      .def_static(
          "from_material",
          [detachment_of](double e, double r, std::optional<double> gamma,
                          std::optional<double> w, double eta, const std::string& det) {
            return jkr_law::from_material(
                jkr_law::material{e, energy_from("jkr.from_material", gamma, w), eta,
                                  detachment_of(det)},
                r);
          },
          py::arg("effective_modulus"), py::arg("effective_radius"), py::kw_only(),
          py::arg("gamma") = py::none(), py::arg("work_of_adhesion") = py::none(),
          py::arg("viscoelastic_coefficient") = 0.0, py::arg("detachment") = "force_minimum",
          "The law from E* [Pa], R* [m] and exactly one of gamma (ONE surface) or "
          "work_of_adhesion (w = 2 gamma) [J/m^2]; eta_n0 [1/(s m)].")
      .def_property_readonly("effective_modulus",
                             [](const jkr_law& l) { return l.parameters().effective_modulus; },
                             "E* [Pa]")
      .def_property_readonly("effective_radius",
                             [](const jkr_law& l) { return l.parameters().effective_radius; },
                             "R* [m]")
      .def_property_readonly("surface_energy",
                             [](const jkr_law& l) { return l.parameters().surface_energy; },
                             "gamma of ONE surface [J/m^2]")
      .def_property_readonly("damping", &jkr_law::damping, "eta_n0 [1/(s m)]")
      .def_property_readonly("adhesion", &jkr_law::adhesion, "F_c = 3 pi gamma R* [N]")
      .def_property_readonly(
          "detachment",
          [](const jkr_law& l) {
            return l.detachment() == cohesive::jkr_detachment::force_minimum
                       ? "force_minimum"
                       : "displacement_limit";
          },
          "'force_minimum' or 'displacement_limit'")
      .def("with_damping", &with_damping<jkr_law>, py::arg("damping"),
           "The same law with damping eta_n0 [1/(s m)].")
      .def("critical_overlap", &jkr_law::critical_overlap,
           "delta_c = a_c^2/(3 R*) [m] (JKR 1971).")
      .def("critical_contact_radius", &jkr_law::critical_contact_radius,
           "a_c = (9 pi gamma R*^2/(4 E*))^{1/3} [m].")
      .def("pull_off_force", &jkr_law::pull_off_force, "F_c = 3 pi gamma R* [N].")
      .def("detachment_overlap", &jkr_law::detachment_overlap,
           "Where a formed contact breaks [m] (< 0).")
      .def("interaction_range", &jkr_law::interaction_range,
           "The largest separation [m] at which the law acts.")
      .def("equilibrium_overlap", &jkr_law::equilibrium_overlap,
           "Zero elastic force: 4^{2/3} delta_c [m].")
      .def("stiffness_at", &jkr_law::stiffness_at, py::arg("overlap"),
           "dN_el/d(delta) on the stable branch [N/m].")
      .def("contact_radius",
           [](const jkr_law& l, double d) { return l.contact_radius(d); }, py::arg("overlap"),
           "JKR contact radius a(delta) [m].")
      .def("separation_work",
           [](const jkr_law& l, double d, double h) {
             return l.separation_work(d, history_of<jkr_law>(h));
           },
           py::arg("overlap"), py::arg("history") = 1.0,
           "Quasi-static work [J] to pull the pair apart from overlap [m] (history: formed).")
      .def("__repr__", [](const jkr_law& l) {
        return "jkr(effective_modulus=" + number(l.parameters().effective_modulus) +
               ", effective_radius=" + number(l.parameters().effective_radius) +
               ", surface_energy=" + number(l.parameters().surface_energy) +
               ", damping=" + number(l.damping()) + ")";
      });
  def_kernels<jkr_law>(jk, "jkr",
                       "History: formed (1 while held, 0 otherwise); with numbers pass a float "
                       "(default 0) and get (N, new formed); with arrays a writable float64 "
                       "array, updated in place.");

  // ---- luding ----------------------------------------------------------------------------
  const auto update_of = [](const std::string& s) {
    if (s == "exact") return cohesive::luding_update::exact;
    if (s == "first_order") return cohesive::luding_update::first_order;
    throw py::value_error("luding: update = '" + s +
                          "' is invalid: must be 'exact' or 'first_order'");
  };
  py::class_<luding> lu(m, "luding", R"doc(
Luding's elasto-plastic adhesive law (Luding, Granular Matter 10 (2008) 235; LIGGGHTS `luding`,
MercuryDPM): loading k_1 delta, unloading k_2(delta_max)(delta - delta_0), adhesive -k_c delta,
plus m_eff gamma_n rate. loading_stiffness k_1, unloading_stiffness k^_2 (at delta*),
adhesive_stiffness k_c [N/m], plastic_depth phi_f [-] (plastic overlap over 2R*),
effective_radius R* [m], damping gamma_n [1/s]. History: delta_max [m], one float per contact.
)doc");
  lu.def(py::init([update_of](double k1, double k2, double kc, double phi, double r, double g,
                              const std::string& u) {
           return luding(k1, k2, kc, phi, r, g, update_of(u));
         }),
         py::arg("loading_stiffness"), py::arg("unloading_stiffness"),
         py::arg("adhesive_stiffness"), py::arg("plastic_depth"), py::arg("effective_radius"),
         py::arg("damping") = 0.0, py::arg("update") = "exact",
         "luding(k_1, k^_2, k_c [N/m], phi_f [-], R* [m], damping=0 [1/s], update='exact').")
      .def_property_readonly("loading_stiffness", &luding::loading_stiffness, "k_1 [N/m]")
      .def_property_readonly("stiffness", &luding::stiffness, "k_1 [N/m]")
      .def_property_readonly("adhesive_stiffness", &luding::adhesive_stiffness, "k_c [N/m]")
      .def_property_readonly("damping", &luding::damping, "gamma_n [1/s]")
      .def_property_readonly("adhesion", &luding::adhesion,
                             "The largest pull-off force [N] (after loading to delta*).")
      .def("with_damping", &with_damping<luding>, py::arg("damping"),
           "The same law with damping gamma_n [1/s].")
      .def("plastic_limit", &luding::plastic_limit, "delta* [m].")
      .def("unloading_stiffness",
           [](const luding& l, std::optional<double> mx) {
             return mx ? l.unloading_stiffness(*mx) : l.unloading_stiffness();
           },
           py::arg("max_overlap") = py::none(), "k_2(delta_max) [N/m] (k^_2 without argument).")
      .def("plastic_overlap", &luding::plastic_overlap, py::arg("max_overlap"),
           "delta_0(delta_max) [m].")
      .def("equilibrium_overlap",
           [](const luding& l, std::optional<double> mx) {
             return mx ? l.equilibrium_overlap(*mx) : l.equilibrium_overlap();
           },
           py::arg("max_overlap") = py::none(), "The rest overlap [m].")
      .def("adhesive_overlap", &luding::adhesive_overlap, py::arg("max_overlap"),
           "Where unloading meets the adhesive line [m].")
      .def("pull_off_force",
           [](const luding& l, std::optional<double> mx) {
             return mx ? l.pull_off_force(*mx) : l.pull_off_force();
           },
           py::arg("max_overlap") = py::none(), "The pull-off force [N].")
      .def("pull_off_overlap", &luding::pull_off_overlap, "[m]")
      .def("loop_energy", &luding::loop_energy, py::arg("max_overlap"),
           "Energy [J] dissipated by a loop to max_overlap [m].")
      .def("separation_work",
           [](const luding& l, double d, double h) {
             return l.separation_work(d, history_of<luding>(h));
           },
           py::arg("overlap"), py::arg("history") = 0.0, "[J]")
      .def("well_depth", &luding::well_depth, "[J]")
      .def("damping_for_restitution", &luding::damping_for_restitution, py::arg("restitution"),
           py::arg("particle_mass"),
           "gamma_n [1/s] of a linear k_1 spring-dashpot with restitution e (LIGGGHTS's rule).")
      .def("max_stiffness", &luding::max_stiffness, "k^_2 [N/m].")
      .def("__repr__", [](const luding& l) {
        return "luding(loading_stiffness=" + number(l.loading_stiffness()) +
               ", unloading_stiffness=" + number(l.unloading_stiffness()) +
               ", adhesive_stiffness=" + number(l.adhesive_stiffness()) +
               ", plastic_depth=" + number(l.parameters().plastic_depth) +
               ", effective_radius=" + number(l.parameters().effective_radius) +
               ", damping=" + number(l.damping()) + ")";
      });
  def_time_analysis<luding>(lu);
  def_kernels<luding>(lu, "luding",
                      "History: delta_max [m]; with numbers pass a float (default 0) and get "
                      "(N, new delta_max); with arrays a writable float64 array, updated in "
                      "place.");
}

}  // namespace cohesive_python
