// python/src/adhesive.cpp: the adhesive compositions (adhesive.hpp's with_adhesion) as Python
// classes, named as the library's LAMMPS pair styles: hooke_reversible_adhesion,
// hooke_irreversible_adhesion, hertz_sjkr (lens or linear area: LIGGGHTS sjkr and sjkr2),
// hooke_liquid_bridge and hertz_liquid_bridge. Each is built from the parameters of its two
// parts (each part validating its own), exposes the members the C++ composition and its parts
// have, and `force` / `elastic_force` on numbers or float64 arrays through the batch kernels
// (kernels.hpp). The physics is the headers'; nothing here computes a force or a length.
#include <cohesive/collision_law.hpp>
#include <cohesive/material.hpp>

#include <pybind11/stl.h>

#include <string>
#include <utility>

#include "common.hpp"
#include "compositions.hpp"
#include "kernels.hpp"

namespace cohesive_python {

// The one scalar of the compositions' histories: the irreversible adhesion's `touched` flag and
// the liquid bridge's `formed` flag (the repulsive laws are stateless).
template <>
struct history_scalar<cohesive::irreversible_adhesion_history<double>> {
  static double get(const cohesive::irreversible_adhesion_history<double>& h) {
    return h.touched;
  }
  static cohesive::irreversible_adhesion_history<double> make(double v) { return {v}; }
};
template <>
struct history_scalar<cohesive::liquid_bridge_history<double>> {
  static double get(const cohesive::liquid_bridge_history<double>& h) { return h.formed; }
  static cohesive::liquid_bridge_history<double> make(double v) { return {v}; }
};
template <class Adhesion>
struct history_scalar<cohesive::adhesive_history<cohesive::stateless_history, Adhesion>> {
  using history = cohesive::adhesive_history<cohesive::stateless_history, Adhesion>;
  static double get(const history& h) { return history_scalar<Adhesion>::get(h.adhesion()); }
  static history make(double v) {
    history h{};
    Adhesion scratch{};
    h.adhesion_ref(scratch) = history_scalar<Adhesion>::make(v);
    return h;
  }
};

namespace {

using reversible_part = cohesive::reversible_adhesion<double>;
using irreversible_part = cohesive::irreversible_adhesion<double>;
using sjkr_part = cohesive::sjkr_cohesion<double>;
using bridge_part = cohesive::liquid_bridge<double>;

/// An optional history argument as the law's history ({} for None); TypeError for a stateless
/// law given one.
template <class Law>
typename Law::history_type history_arg(const std::string& fn, const py::object& history) {
  typename Law::history_type h{};
  if (history.is_none()) return h;
  if constexpr (stateless<Law>) {
    throw py::type_error(fn + ": this law has no history");
  } else {
    return history_of<Law>(history.cast<double>());
  }
}

cohesive::sjkr_area area_of(const std::string& s) {
  if (s == "lens") return cohesive::sjkr_area::lens;
  if (s == "linear") return cohesive::sjkr_area::linear;
  throw py::value_error("hertz_sjkr: area = '" + s + "' is invalid: must be 'lens' (LIGGGHTS sjkr) "
                        "or 'linear' (sjkr2)");
}
const char* area_name(cohesive::sjkr_area a) {
  return a == cohesive::sjkr_area::lens ? "lens" : "linear";
}

cohesive::capillary_model model_of(const std::string& fn, const std::string& s) {
  if (s == "willett") return cohesive::capillary_model::willett;
  if (s == "rabinovich") return cohesive::capillary_model::rabinovich;
  throw py::value_error(fn + ": model = '" + s + "' is invalid: must be 'willett' or 'rabinovich'");
}
const char* model_name(cohesive::capillary_model m) {
  return m == cohesive::capillary_model::willett ? "willett" : "rabinovich";
}

/// The repulsive law's parameters with N_c = 0 (each validates when the composition is built).
hooke_law::params hooke_params(double stiffness, double damping) {
  return hooke_law::params{stiffness, 0.0, damping};
}
hertz_law::params hertz_params(double stiffness, double damping) {
  return hertz_law::params{stiffness, 0.0, damping};
}

/// The Hertzian spring of E* and R* without adhesion (dmt_hertz::from_material with gamma = 0).
hertz_law hertz_from_material(double effective_modulus, double effective_radius,
                              double viscoelastic_coefficient) {
  return hertz_law::from_material(effective_modulus, effective_radius,
                                  cohesive::surface_energy<double>::per_surface(0.0),
                                  viscoelastic_coefficient);
}

// The members every composition has: the repulsive law's stiffness and damping, the sum's N_c,
// range, rest overlap, separation work, velocity unit, engaged / touching, and the kernels.
template <class Law, class Class>
void def_composition(Class& c, const std::string& name, const char* stiffness_doc,
                     const char* damping_doc, const char* history_doc, const char* where_zero) {
  const std::string fn = name;
  c.def_property_readonly("stiffness", [](const Law& l) { return l.stiffness(); }, stiffness_doc)
      .def_property_readonly("damping", [](const Law& l) { return l.damping(); }, damping_doc)
      .def_property_readonly(
          "adhesion", [](const Law& l) { return l.adhesion(); },
          "N_c [N] of the sum: the adhesion part's constant pull (f_0; F(0) for a bridge), or, "
          "for the overlap-area cohesion, the largest tension of a fresh contact found at "
          "construction; the N_c of the Coulomb limits and of the collision analysis.")
      .def_property_readonly(
          "repulsive", [](const Law& l) { return l.repulsive(); },
          "The repulsive law alone (N_c = 0), as a jkr_hooke or dmt_hertz object.")
      .def(
          "with_damping",
          [](const Law& l, double damping) { return composition_with_damping(l, damping); },
          py::arg("damping"), "The same composition with the repulsive law's damping replaced.")
      .def("pull_off_force", [](const Law& l) { return l.pull_off_force(); },
           "The largest tension over fresh contacts [N]: the adhesion N_c.")
      .def("interaction_range", [](const Law& l) { return l.interaction_range(); },
           "The larger of the parts' ranges [m]: the largest separation -delta at which the "
           "sum acts (0 for a part acting in contact only).")
      .def(
          "equilibrium_overlap",
          [](const Law& l) { return cohesive::collision_law::natural_length(l); },
          "The rest overlap [m] of a fresh contact: the zero of its elastic force on delta > 0, "
          "found numerically (to 1e-12 relative) as collide's length unit; 0 if there is none.")
      .def(
          "separation_work",
          [fn](const Law& l, double overlap, py::object history) {
            return cohesive::collision_law::separation_work(
                l, overlap, history_arg<Law>(fn + ".separation_work", history));
          },
          py::arg("overlap"), py::arg("history") = py::none(),
          "Quasi-static work [J] to separate the pair from overlap [m] until the sum no longer "
          "acts (the parts' own closed forms where both have one, else the library's "
          "quadrature of the elastic force); history as in force (None: a fresh pair).")
      .def(
          "natural_velocity",
          [](const Law& l, double particle_mass) {
            return cohesive::collision_law::natural_velocity(l, particle_mass);
          },
          py::arg("particle_mass"),
          "The velocity unit [m/s] of critical_velocity's scan for two particles of mass "
          "`particle_mass` [kg] each: sqrt(4 W(0+)/m) where the sum has a closed-form "
          "separation work W, else the rest overlap times sqrt(k/m).")
      .def(
          "engaged",
          [fn](const Law& l, double overlap, py::object history) {
            return l.engaged(overlap, history_arg<Law>(fn + ".engaged", history));
          },
          py::arg("overlap"), py::arg("history") = py::none(),
          "Whether either part acts at overlap [m] with this history (None: a fresh pair).")
      .def(
          "touching",
          [fn](const Law& l, double overlap, py::object history) {
            return l.touching(overlap, history_arg<Law>(fn + ".touching", history));
          },
          py::arg("overlap"), py::arg("history") = py::none(),
          "Whether the grains touch (friction acts): either part says so; an adhesion part "
          "pulling across a gap does not.");
  def_kernels<Law>(c, name.c_str(), history_doc, where_zero);
}

// The tail's parameters and members, shared by the reversible and irreversible compositions.
template <class Law, class Class>
void def_tail(Class& c, const char* name) {
  c.def(py::init([](double stiffness, double adhesion, double tail_stiffness, double damping) {
          return Law(typename Law::params{hooke_params(stiffness, damping),
                                          {adhesion, tail_stiffness}});
        }),
        py::arg("stiffness"), py::arg("adhesion"), py::arg("tail_stiffness"),
        py::arg("damping") = 0.0,
        "(stiffness, adhesion, tail_stiffness, damping=0): k_n [N/m] > 0, f_0 [N] > 0, "
        "k_a [N/m] > 0, gamma_n [1/s] >= 0. Errors name the part: jkr_hooke's stiffness or "
        "damping, the adhesion part's adhesion (f_0) or stiffness (k_a).")
      .def_property_readonly(
          "tail_stiffness", [](const Law& l) { return l.adhesion_part().parameters().stiffness; },
          "k_a [N/m], the tail's slope")
      .def("__repr__", [name](const Law& l) {
        return std::string(name) + "(stiffness=" + number(l.stiffness()) +
               ", adhesion=" + number(l.adhesion_part().adhesion()) +
               ", tail_stiffness=" + number(l.adhesion_part().parameters().stiffness) +
               ", damping=" + number(l.damping()) + ")";
      });
}

// A liquid bridge's parameters and members, shared by the Hookean and Hertzian compositions.
template <class Law, class Class>
void def_bridge(Class& c, const char* name, const char* stiffness_unit,
                const char* damping_unit) {
  using repulsive_params = typename Law::repulsive_type::params;
  const std::string fn = name;
  const auto rep = [](double stiffness, double damping) {
    return repulsive_params{stiffness, 0.0, damping};
  };
  c.def(py::init([fn, rep](double stiffness, double volume, double surface_tension,
                           double contact_angle, double radius, double damping,
                           const std::string& model, double viscosity, double effective_radius,
                           double minimum_gap) {
          return Law(typename Law::params{
              rep(stiffness, damping),
              bridge_part::params{volume, surface_tension, contact_angle, radius,
                                  model_of(fn, model), viscosity, effective_radius,
                                  minimum_gap}});
        }),
        py::arg("stiffness"), py::arg("volume"), py::arg("surface_tension"),
        py::arg("contact_angle"), py::arg("radius"), py::arg("damping") = 0.0, py::kw_only(),
        py::arg("model") = "willett", py::arg("viscosity") = 0.0,
        py::arg("effective_radius") = 0.0, py::arg("minimum_gap") = 0.0,
        (std::string("(stiffness, volume, surface_tension, contact_angle, radius, damping=0, *, "
                     "model='willett', viscosity=0, effective_radius=0, minimum_gap=0): k_n ") +
         stiffness_unit + ", the bridge volume V [m^3], the liquid's surface tension gamma_l "
         "[N/m], the contact angle theta [rad] in [0, pi/2], the radius R of the capillary "
         "formula [m] (2R* for two spheres: see from_radii), gamma_n " + damping_unit +
         "; model 'willett' or 'rabinovich'; the lubrication force (viscosity eta [Pa s] > 0) "
         "needs effective_radius R* [m] and minimum_gap h_min [m] > 0. Errors name the part "
         "(liquid_bridge: volume, ...).")
            .c_str());
  c.def_static(
      "from_radii",
      [fn, rep](double stiffness, double radius_i, double radius_j, double volume,
                double surface_tension, double contact_angle, double damping,
                const std::string& model, double viscosity, double minimum_gap) {
        const typename Law::repulsive_type spring(rep(stiffness, damping));
        return Law(spring,
                   bridge_part::from_radii(radius_i, radius_j, volume, surface_tension,
                                           contact_angle, model_of(fn, model), viscosity,
                                           minimum_gap));
      },
      py::arg("stiffness"), py::arg("radius_i"), py::arg("radius_j"), py::arg("volume"),
      py::arg("surface_tension"), py::arg("contact_angle"), py::arg("damping") = 0.0,
      py::kw_only(), py::arg("model") = "willett", py::arg("viscosity") = 0.0,
      py::arg("minimum_gap") = 0.0,
      "The bridge between two spheres of radii R_i, R_j [m] (liquid_bridge::from_radii): "
      "R = 2R* (the harmonic mean, Derjaguin) in the capillary formula and R* in the "
      "lubrication force; the other arguments as the constructor's.");
  c.def_property_readonly(
       "volume", [](const Law& l) { return l.adhesion_part().parameters().volume; }, "V [m^3]")
      .def_property_readonly(
          "surface_tension",
          [](const Law& l) { return l.adhesion_part().parameters().surface_tension; },
          "gamma_l [N/m]")
      .def_property_readonly(
          "contact_angle",
          [](const Law& l) { return l.adhesion_part().parameters().contact_angle; },
          "theta [rad]")
      .def_property_readonly(
          "radius", [](const Law& l) { return l.adhesion_part().parameters().radius; },
          "R of the capillary formula [m]")
      .def_property_readonly(
          "model", [](const Law& l) { return model_name(l.adhesion_part().parameters().model); },
          "'willett' or 'rabinovich'")
      .def_property_readonly(
          "viscosity", [](const Law& l) { return l.adhesion_part().parameters().viscosity; },
          "eta [Pa s] of the lubrication force (0: none)")
      .def_property_readonly(
          "effective_radius",
          [](const Law& l) { return l.adhesion_part().parameters().effective_radius; },
          "R* [m] of the lubrication force")
      .def_property_readonly(
          "minimum_gap", [](const Law& l) { return l.adhesion_part().parameters().minimum_gap; },
          "h_min [m], the lubrication's gap cut-off")
      .def(
          "capillary_force",
          [](const Law& l, double separation) {
            return l.adhesion_part().capillary_force(separation);
          },
          py::arg("separation"),
          "F(s) [N] >= 0, the capillary pull at separation s = -delta [m] (F(0) in contact) by "
          "the chosen model, without rupture.")
      .def("reference_force", [](const Law& l) { return l.adhesion_part().reference_force(); },
           "F_0 = 2 pi R gamma_l cos(theta) [N].")
      .def("rupture_distance", [](const Law& l) { return l.adhesion_part().rupture_distance(); },
           "s_c = (1 + theta/2) V^{1/3} [m] (Lian, Thornton & Adams 1993).")
      .def(
          "immersion_depth",
          [](const Law& l, double gap) { return l.adhesion_part().immersion_depth(gap); },
          py::arg("gap"), "d_sp(H) [m] of Rabinovich et al. (2005, Eq. 20) at gap H >= 0 [m].")
      .def(
          "gap_work",
          [](const Law& l, double s1, double s2) { return l.adhesion_part().gap_work(s1, s2); },
          py::arg("s1"), py::arg("s2"),
          "The capillary work [J] between separations 0 <= s1 <= s2 [m] (Willett in closed "
          "form, Rabinovich by quadrature).")
      .def("__repr__", [fn](const Law& l) {
        const auto& p = l.adhesion_part().parameters();
        return fn + "(stiffness=" + number(l.stiffness()) + ", volume=" + number(p.volume) +
               ", surface_tension=" + number(p.surface_tension) +
               ", contact_angle=" + number(p.contact_angle) + ", radius=" + number(p.radius) +
               ", damping=" + number(l.damping()) + ", model='" + model_name(p.model) +
               "', viscosity=" + number(p.viscosity) +
               ", effective_radius=" + number(p.effective_radius) +
               ", minimum_gap=" + number(p.minimum_gap) + ")";
      });
}

}  // namespace

void bind_adhesive(py::module_& m) {
  const char* hooke_k = "k_n [N/m] of the Hookean spring";
  const char* hooke_g = "gamma_n [1/s] of the dashpot m_eff gamma_n rate";
  const char* hertz_k = "k_n [N/m^{3/2}] of the Hertzian spring";
  const char* hertz_g = "gamma_n [1/(s m^{1/2})] of the dashpot m_eff gamma_n sqrt(delta) rate";

  // ---- Hooke + constant pull with a tail -----------------------------------------------------
  py::class_<hooke_reversible_adhesion> rev(m, "hooke_reversible_adhesion", R"doc(
A Hookean spring-dashpot plus the reversible adhesion (adhesive.hpp, adhesion_parts.hpp; the
reversible adhesive interaction of MercuryDPM; LAMMPS style cohesive/hooke_reversible_adhesion):

    N = k_n delta + m_eff gamma_n rate                 (delta > 0)
      - f_0                                            (delta >= 0)
      - k_a (delta + f_0/k_a)                          (-f_0/k_a < delta < 0)

N > 0 repulsive. stiffness k_n [N/m], adhesion f_0 [N] (the pull in contact), tail_stiffness
k_a [N/m] (range f_0/k_a [m]), damping gamma_n [1/s]. Stateless: the tail acts on approach
as well. collide's impact speed is the speed AT TOUCH (it already holds the tail's work).
)doc");
  def_tail<hooke_reversible_adhesion>(rev, "hooke_reversible_adhesion");
  rev.def("tail_work", [](const hooke_reversible_adhesion& l) {
    return l.adhesion_part().tail_work();
  }, "The work the tail does between delta = -f_0/k_a and touch: f_0^2/(2 k_a) [J].");
  def_composition<hooke_reversible_adhesion>(
      rev, "hooke_reversible_adhesion", hooke_k, hooke_g, "Stateless: no history.",
      "0 where overlap <= -adhesion/tail_stiffness (beyond the tail).");

  py::class_<hooke_irreversible_adhesion> irr(m, "hooke_irreversible_adhesion", R"doc(
A Hookean spring-dashpot plus the irreversible adhesion (adhesive.hpp, adhesion_parts.hpp; the
irreversible adhesive interaction of MercuryDPM; LAMMPS style
cohesive/hooke_irreversible_adhesion): the pull of hooke_reversible_adhesion, -f_0 in contact
and -k_a (delta + f_0/k_a) on the tail, but only once the pair has touched (delta > 0), held
down to delta = -f_0/k_a; nothing on approach. stiffness k_n [N/m], adhesion f_0 [N],
tail_stiffness k_a [N/m], damping gamma_n [1/s]. History: `touched` (1 once the pair has
touched, until it separates beyond the tail; 0 otherwise), one float per contact kept by the
caller.
)doc");
  def_tail<hooke_irreversible_adhesion>(irr, "hooke_irreversible_adhesion");
  def_composition<hooke_irreversible_adhesion>(
      irr, "hooke_irreversible_adhesion", hooke_k, hooke_g,
      "History: touched (1 once touched, 0 otherwise); with numbers pass a float (default 0) "
      "and get (N, new touched); with arrays a writable float64 array, updated in place.",
      "0 before the pair has touched and once it has separated beyond the tail "
      "(overlap <= -adhesion/tail_stiffness).");

  // ---- Hertz + overlap-area cohesion (LIGGGHTS sjkr, sjkr2) ---------------------------------
  py::class_<hertz_sjkr> sj(m, "hertz_sjkr", R"doc(
A Hertzian spring-dashpot plus the overlap-area cohesion of LIGGGHTS (adhesive.hpp,
adhesion_parts.hpp; LAMMPS styles cohesive/hertz_sjkr and cohesive/hertz_sjkr2):

    N = k_n delta^{3/2} + m_eff gamma_n sqrt(delta) rate - k_coh A(delta)     (delta > 0)

area='lens' (LIGGGHTS `sjkr`): A = pi a^2, the circle in which the two spheres intersect;
area='linear' (`sjkr2`): A = 4 pi R* delta, twice the lens at small overlap. stiffness k_n
[N/m^{3/2}], cohesion_energy_density k_coh [J/m^3] (an energy per VOLUME, not the surface
energy), radius_i, radius_j R_i, R_j [m] (the lens needs both), damping gamma_n
[1/(s m^{1/2})]. Stateless. The pull-off (`adhesion`) is the largest tension of a fresh
contact, found once at construction. Undamped the sum is conservative and acts in contact only:
a pair never sticks.
)doc");
  sj.def(py::init([](double stiffness, double k_coh, double radius_i, double radius_j,
                     double damping, const std::string& area) {
           return hertz_sjkr(hertz_sjkr::params{hertz_params(stiffness, damping),
                                                {k_coh, radius_i, radius_j, area_of(area)}});
         }),
         py::arg("stiffness"), py::arg("cohesion_energy_density"), py::arg("radius_i"),
         py::arg("radius_j"), py::arg("damping") = 0.0, py::kw_only(), py::arg("area") = "lens",
         "hertz_sjkr(stiffness, cohesion_energy_density, radius_i, radius_j, damping=0, *, "
         "area='lens'): k_n [N/m^{3/2}] > 0, k_coh [J/m^3] > 0, R_i, R_j [m] > 0, gamma_n "
         "[1/(s m^{1/2})] >= 0; area 'lens' (sjkr) or 'linear' (sjkr2). Errors name the part "
         "(dmt_hertz: stiffness, damping; sjkr_cohesion: cohesion_energy_density, radius_i, "
         "radius_j).")
      .def_static(
          "from_material",
          [](double effective_modulus, double k_coh, double radius_i, double radius_j,
             double viscoelastic_coefficient, const std::string& area) {
            const sjkr_part cohesion({k_coh, radius_i, radius_j, area_of(area)});
            return hertz_sjkr(hertz_from_material(effective_modulus, cohesion.effective_radius(),
                                                  viscoelastic_coefficient),
                              cohesion);
          },
          py::arg("effective_modulus"), py::arg("cohesion_energy_density"), py::arg("radius_i"),
          py::arg("radius_j"), py::arg("viscoelastic_coefficient") = 0.0, py::kw_only(),
          py::arg("area") = "lens",
          "The Hertzian spring of dmt_hertz.from_material without adhesion, k_n = (4/3) E* "
          "sqrt(R*), gamma_n = eta_n0 sqrt(R*), at R* = R_i R_j/(R_i + R_j): effective_modulus "
          "E* [Pa], k_coh [J/m^3], R_i, R_j [m], eta_n0 [1/(s m)] (as LAMMPS's E eta_n0 ... "
          "k_coh).")
      .def_property_readonly(
          "cohesion_energy_density",
          [](const hertz_sjkr& l) {
            return l.adhesion_part().parameters().cohesion_energy_density;
          },
          "k_coh [J/m^3]")
      .def_property_readonly(
          "radius_i", [](const hertz_sjkr& l) { return l.adhesion_part().parameters().radius_i; },
          "R_i [m]")
      .def_property_readonly(
          "radius_j", [](const hertz_sjkr& l) { return l.adhesion_part().parameters().radius_j; },
          "R_j [m]")
      .def_property_readonly(
          "area",
          [](const hertz_sjkr& l) { return area_name(l.adhesion_part().parameters().area); },
          "'lens' (LIGGGHTS sjkr) or 'linear' (sjkr2)")
      .def_property_readonly(
          "effective_radius",
          [](const hertz_sjkr& l) { return l.adhesion_part().effective_radius(); },
          "R* = R_i R_j/(R_i + R_j) [m]")
      .def(
          "contact_area",
          [](const hertz_sjkr& l, double overlap) { return l.adhesion_part().area(overlap); },
          py::arg("overlap"), "A(delta) [m^2] of the cohesion (0 for delta <= 0).")
      .def("area_slope", [](const hertz_sjkr& l) { return l.adhesion_part().area_slope(); },
           "dA/d(delta) at delta = 0+ [m]: 2 pi R* (lens) or 4 pi R* (linear).")
      .def("overlap_limit", [](const hertz_sjkr& l) { return l.adhesion_part().overlap_limit(); },
           "2 min(R_i, R_j) [m], where the lens closes (the pull-off search's upper bound).")
      .def("__repr__", [](const hertz_sjkr& l) {
        const auto& p = l.adhesion_part().parameters();
        return "hertz_sjkr(stiffness=" + number(l.stiffness()) +
               ", cohesion_energy_density=" + number(p.cohesion_energy_density) +
               ", radius_i=" + number(p.radius_i) + ", radius_j=" + number(p.radius_j) +
               ", damping=" + number(l.damping()) + ", area='" + area_name(p.area) + "')";
      });
  def_composition<hertz_sjkr>(sj, "hertz_sjkr", hertz_k, hertz_g, "Stateless: no history.",
                              "0 where overlap <= 0.");

  // ---- liquid bridges --------------------------------------------------------------------
  const char* bridge_history =
      "History: formed (1 while the bridge exists, 0 otherwise); with numbers pass a float "
      "(default 0) and get (N, new formed); with arrays a writable float64 array, updated in "
      "place.";
  const char* bridge_zero =
      "0 before the bridge forms (at touch, overlap > 0) and once it ruptures, at separation "
      "-overlap >= rupture_distance().";
  py::class_<hooke_liquid_bridge> hb(m, "hooke_liquid_bridge", R"doc(
A Hookean spring-dashpot plus a pendular liquid bridge (adhesive.hpp, liquid_bridge.hpp;
MercuryDPM's LiquidBridgeWilletInteraction; LAMMPS style cohesive/hooke_liquid_bridge):

    N = k_n delta + m_eff gamma_n rate   (delta > 0)   - F(s) + lubrication   (bridge formed)

F(s) the capillary force at separation s = -delta (F(0) in contact), by Willett et al.,
Langmuir 16 (2000) 9396 (model='willett') or Rabinovich et al., Langmuir 21 (2005) 10992
('rabinovich'); the bridge forms at touch and ruptures at s_c = (1 + theta/2) V^{1/3}. The
optional lubrication force 6 pi eta R*^2 rate/max(s, h_min) acts while the bridge exists.
stiffness k_n [N/m], damping gamma_n [1/s], volume V [m^3], surface_tension gamma_l [N/m],
contact_angle theta [rad], radius R [m] (2R* for two spheres: from_radii). History: `formed`,
one float per contact kept by the caller.
)doc");
  def_bridge<hooke_liquid_bridge>(hb, "hooke_liquid_bridge", "[N/m]", "[1/s]");
  def_composition<hooke_liquid_bridge>(hb, "hooke_liquid_bridge", hooke_k, hooke_g,
                                       bridge_history, bridge_zero);

  py::class_<hertz_liquid_bridge> rb(m, "hertz_liquid_bridge", R"doc(
A Hertzian spring-dashpot plus a pendular liquid bridge (adhesive.hpp, liquid_bridge.hpp;
LAMMPS style cohesive/hertz_liquid_bridge): as hooke_liquid_bridge with the repulsive part
k_n delta^{3/2} + m_eff gamma_n sqrt(delta) rate: stiffness k_n [N/m^{3/2}], damping gamma_n
[1/(s m^{1/2})]; the bridge's parameters as hooke_liquid_bridge's. History: `formed`.
)doc");
  def_bridge<hertz_liquid_bridge>(rb, "hertz_liquid_bridge", "[N/m^{3/2}]", "[1/(s m^{1/2})]");
  rb.def_static(
      "from_material",
      [](double effective_modulus, double radius_i, double radius_j, double volume,
         double surface_tension, double contact_angle, double viscoelastic_coefficient,
         const std::string& model, double viscosity, double minimum_gap) {
        const bridge_part bridge = bridge_part::from_radii(
            radius_i, radius_j, volume, surface_tension, contact_angle,
            model_of("hertz_liquid_bridge", model), viscosity, minimum_gap);
        return hertz_liquid_bridge(
            hertz_from_material(effective_modulus, bridge.parameters().effective_radius,
                                viscoelastic_coefficient),
            bridge);
      },
      py::arg("effective_modulus"), py::arg("radius_i"), py::arg("radius_j"), py::arg("volume"),
      py::arg("surface_tension"), py::arg("contact_angle"),
      py::arg("viscoelastic_coefficient") = 0.0, py::kw_only(), py::arg("model") = "willett",
      py::arg("viscosity") = 0.0, py::arg("minimum_gap") = 0.0,
      "The Hertzian spring of dmt_hertz.from_material without adhesion at R* = R_i R_j/(R_i + "
      "R_j) (effective_modulus E* [Pa], eta_n0 [1/(s m)]) plus the bridge of from_radii.");
  def_composition<hertz_liquid_bridge>(rb, "hertz_liquid_bridge", hertz_k, hertz_g,
                                       bridge_history, bridge_zero);
}

}  // namespace cohesive_python
