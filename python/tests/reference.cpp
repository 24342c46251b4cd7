// python/tests/reference.cpp: the values the Python tests compare the bindings with, computed
// here from the C++ API alone and printed as one JSON object (numbers with 17 significant
// digits, so that Python reads back the same doubles; inf and NaN as Infinity and NaN).
//
//   laws       each law's parameters (the `init` list), its analysis members, and force /
//              elastic_force over fixed inputs (scalar kernels, one contact at a time)
//   compositions  the same for the adhesive compositions (with_adhesion of a Hookean or
//              Hertzian spring and an adhesion part), with elastic_force and engaged of a held
//              contact (history flag 1) as well
//   paths      the laws with a history over a loading/unloading path of 8 steps for 37
//              contacts: forces and histories after every step (the compositions' path also
//              separates pairs beyond their range, so that the flags reset)
//   collision  collide, critical_velocity, restitution_map, damping_for_restitution
//   functions  the free functions (material, restitution, scaling, rheology, F and G of SI 9)
//   stress     the coarse-grained stress of a small snapshot
//   calc       the three set-ups of docs/python.md, as the calculator derives them
#include <cohesive/adhesion_parts.hpp>
#include <cohesive/adhesive.hpp>
#include <cohesive/coarse_graining.hpp>
#include <cohesive/collision.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/liquid_bridge.hpp>
#include <cohesive/luding.hpp>
#include <cohesive/material.hpp>
#include <cohesive/restitution.hpp>
#include <cohesive/rheology.hpp>
#include <cohesive/scaling.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace cohesive;
using jh_t = jkr_hooke<double>;
using dh_t = dmt_hertz<double>;
using hy_t = dmt_hooke_hysteretic<double>;
using jk_t = jkr<double>;
using lu_t = luding<double>;
using rev_t = with_adhesion<jh_t, reversible_adhesion<double>>;
using irr_t = with_adhesion<jh_t, irreversible_adhesion<double>>;
using sjkr_t = with_adhesion<dh_t, sjkr_cohesion<double>>;
using hlb_t = with_adhesion<jh_t, liquid_bridge<double>>;
using rlb_t = with_adhesion<dh_t, liquid_bridge<double>>;

const double pi = 3.141592653589793238462643383279502884;

// A minimal JSON writer: keys and values in order, commas handled by `first`.
struct json {
  bool first = true;
  void sep() {
    if (!first) std::printf(",");
    first = false;
  }
  void key(const char* k) {
    sep();
    std::printf("\"%s\":", k);
  }
  static void number(double v) {
    if (std::isnan(v)) std::printf("NaN");
    else if (std::isinf(v)) std::printf(v > 0 ? "Infinity" : "-Infinity");
    else std::printf("%.17g", v);
  }
  void num(const char* k, double v) {
    key(k);
    number(v);
  }
  void boolean(const char* k, bool v) {
    key(k);
    std::printf(v ? "true" : "false");
  }
  void text(const char* k, const char* v) {
    key(k);
    std::printf("\"%s\"", v);
  }
  void list(const char* k, const std::vector<double>& v) {
    key(k);
    std::printf("[");
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) std::printf(",");
      number(v[i]);
    }
    std::printf("]");
  }
  void open(const char* k) {
    key(k);
    std::printf("{");
    first = true;
  }
  void close() {
    std::printf("}");
    first = false;
  }
};

constexpr std::size_t n_contacts = 37;
constexpr double m_one = 1.0;   // the particle mass of the analysis members
constexpr double v_one = 0.5;   // an impact speed

struct inputs {
  std::vector<double> overlap, rate, mass;
};
inputs make_inputs() {
  inputs in;
  for (std::size_t i = 0; i < n_contacts; ++i) {
    const double x = static_cast<double>(i);
    in.overlap.push_back((x - 4.0) * 2.5e-4);  // a few negative: zero force
    in.rate.push_back(std::sin(0.7 * x) * 0.3);
    in.mass.push_back(0.5 + 0.01 * x);
  }
  return in;
}

template <class Law>
void kernels(json& j, const Law& law, const inputs& in) {
  std::vector<double> f, el;
  for (std::size_t i = 0; i < n_contacts; ++i) {
    typename Law::history_type h{};
    f.push_back(law.force(in.overlap[i], in.rate[i], in.mass[i], h));
    el.push_back(law.elastic_force(in.overlap[i], typename Law::history_type{}));
  }
  j.list("force", f);
  j.list("elastic_force", el);
}

// A composition's kernels, and elastic_force / engaged of a held contact: the history a
// contact at δ = 1e-3 leaves (touched, formed: 1; empty for a stateless composition).
template <class Law>
void composition_kernels(json& j, const Law& law, const inputs& in) {
  kernels(j, law, in);
  typename Law::history_type held{};
  law.force(1e-3, 0.0, 0.5, held);
  std::vector<double> el, on, on_held, touch;
  for (std::size_t i = 0; i < n_contacts; ++i) {
    el.push_back(law.elastic_force(in.overlap[i], held));
    on.push_back(law.engaged(in.overlap[i], typename Law::history_type{}) ? 1.0 : 0.0);
    on_held.push_back(law.engaged(in.overlap[i], held) ? 1.0 : 0.0);
    touch.push_back(law.touching(in.overlap[i], held) ? 1.0 : 0.0);
  }
  j.list("elastic_force_held", el);
  j.list("engaged", on);
  j.list("engaged_held", on_held);
  j.list("touching_held", touch);
}

// The members every composition has.
template <class Law>
void composition_members(json& j, const Law& law) {
  j.num("stiffness", law.stiffness());
  j.num("damping", law.damping());
  j.num("adhesion", law.adhesion());
  j.num("pull_off_force", law.pull_off_force());
  j.num("interaction_range", law.interaction_range());
  j.num("equilibrium_overlap", collision_law::natural_length(law));
  j.num("separation_work", collision_law::separation_work(law, 1e-3, {}));
  j.num("natural_velocity", collision_law::natural_velocity(law, m_one));
  j.num("with_damping_critical_velocity",
        critical_velocity(Law(typename Law::repulsive_type(
                                  typename Law::repulsive_type::params{law.stiffness(), 0.0,
                                                                       2 * law.damping()}),
                              law.adhesion_part()),
                          m_one)
            .value);
}

// A liquid bridge's members.
template <class Law>
void bridge_members(json& j, const Law& law) {
  const liquid_bridge<double>& b = law.adhesion_part();
  j.num("capillary_force", b.capillary_force(2e-4));
  j.num("capillary_force_contact", b.capillary_force(0.0));
  j.num("reference_force", b.reference_force());
  j.num("rupture_distance", b.rupture_distance());
  j.num("immersion_depth", b.immersion_depth(2e-4));
  j.num("gap_work", b.gap_work(1e-4, 5e-4));
}

template <class Law>
void collision_members(json& j, const Law& law) {
  const collision_outcome o = collide(law, m_one, v_one);
  j.boolean("collide_stuck", o.stuck);
  j.num("collide_restitution", o.restitution);
  j.num("collide_contact_time", o.contact_time);
  j.num("collide_max_overlap", o.max_overlap);
  j.num("critical_velocity", critical_velocity(law, m_one).value);
}

// The stateful laws along a path: 8 steps, each contact at amplitude a_i times the profile.
constexpr double default_profile[8] = {0.2, 0.6, 1.0, 0.7, 0.3, 0.5, 1.2, -0.1};
/// The restitution (0 where the pair sticks) and the sticking flag at each speed, as lists
/// PREFIX speeds, PREFIX restitution, PREFIX stuck: one collide per speed.
template <class Law>
void restitution_map(json& j, const std::string& prefix, const Law& law, double mass,
                     const std::vector<double>& speeds) {
  std::vector<double> e, stuck;
  for (double v : speeds) {
    const collision_outcome o = collide(law, mass, v);
    e.push_back(o.stuck ? 0.0 : o.restitution);
    stuck.push_back(o.stuck ? 1.0 : 0.0);
  }
  j.list((prefix + "speeds").c_str(), speeds);
  j.list((prefix + "restitution").c_str(), e);
  j.list((prefix + "stuck").c_str(), stuck);
}

template <class Law>
void path(json& j, const char* name, const Law& law,
          const double (&profile)[8] = default_profile) {
  j.open(name);
  std::vector<typename Law::history_type> h(n_contacts);
  std::vector<double> overlaps, rates, masses, forces, histories;
  for (int t = 0; t < 8; ++t) {
    for (std::size_t i = 0; i < n_contacts; ++i) {
      const double a = 1e-3 * (0.2 + 0.05 * static_cast<double>(i));
      const double d = a * profile[t];
      const double r = t < 3 || (t >= 5 && t < 7) ? 0.1 : -0.1;
      const double me = 0.5;
      overlaps.push_back(d);
      rates.push_back(r);
      masses.push_back(me);
      forces.push_back(law.force(d, r, me, h[i]));
      double v;
      static_assert(sizeof(h[i]) == sizeof(double), "one scalar");
      std::memcpy(&v, static_cast<const void*>(&h[i]), sizeof v);
      histories.push_back(v);
    }
  }
  j.list("overlap", overlaps);
  j.list("overlap_rate", rates);
  j.list("effective_mass", masses);
  j.list("force", forces);
  j.list("history", histories);
  j.close();
}

// ---- the calculator's set-ups (docs/python.md), derived as cohesive.calc derives them ------
struct setup {
  double diameter, density, youngs, poisson, gamma, impact_speed, pressure;
};

double hookean_stiffness(double e_eff, double r_eff, double m, double v) {
  const dh_t hertz = dh_t::from_material(e_eff, r_eff, surface_energy<>::per_surface(0.0));
  const double d = hertz.max_overlap(m, v);
  return 0.5 * m * v * v / (d * d);
}

template <class Law>
void calc_common(json& j, const Law& law, const setup& s, double m) {
  j.num("particle_mass", m);
  j.num("adhesion", law.adhesion());
  j.num("damping", law.damping());
  j.num("equilibrium_overlap", law.equilibrium_overlap());
  j.num("pull_off_force", law.pull_off_force());
  j.num("quality_factor", law.quality_factor(m));
  j.num("max_overlap", law.max_overlap(m, s.impact_speed));
  j.num("contact_time", law.contact_time(m, s.impact_speed));
  j.num("time_step", law.recommended_time_step(m, s.impact_speed));
  auto p = law.parameters();
  p.damping = 0;
  j.num("time_step_elastic_limit", Law(p).recommended_time_step(m, s.impact_speed));
  const collision_outcome o = collide(law, m, s.impact_speed);
  j.boolean("sticks", o.stuck);
  j.num("restitution_at_impact", o.stuck ? 0.0 : o.restitution);
  j.num("collision_contact_time", o.contact_time);
  j.num("critical_velocity", critical_velocity(law, m).value);
  j.num("cohesion_number", cohesion_number(law.adhesion(), s.pressure, s.diameter));
}

void calc_cases(json& j) {
  j.open("calc");
  {  // glass beads: jkr_hooke, restitution 0.8 through the closed-form Q(e)
    const setup s{50e-6, 2500, 60e9, 0.23, 0.1, 0.01, 1000};
    const double m = s.density * pi * s.diameter * s.diameter * s.diameter / 6.0;
    const double r = effective_radius(s.diameter / 2, s.diameter / 2);
    const double e = effective_modulus(s.youngs, s.poisson, s.youngs, s.poisson);
    const double k = hookean_stiffness(e, r, m, s.impact_speed);
    const jh_t base = jh_t::from_surface_energy(k, r, surface_energy<>::per_surface(s.gamma));
    const jh_t law = jh_t::from_quality_factor(k, base.adhesion(),
                                               quality_factor_for_restitution(0.8), m);
    j.open("glass_beads");
    j.num("stiffness", law.stiffness());
    calc_common(j, law, s, m);
    const double na = effective_adhesion(law, s.diameter, m);
    j.num("effective_adhesion", na);
    j.num("effective_cohesion_number", cohesion_number(na, s.pressure, s.diameter));
    j.close();
  }
  {  // wet sand: dmt_hertz, restitution 0.5 without adhesion at the impact speed
    const setup s{200e-6, 2650, 70e9, 0.17, 0.072, 0.1, 1000};
    const double m = s.density * pi * s.diameter * s.diameter * s.diameter / 6.0;
    const double r = effective_radius(s.diameter / 2, s.diameter / 2);
    const double e = effective_modulus(s.youngs, s.poisson, s.youngs, s.poisson);
    const dh_t base = dh_t::from_material(e, r, surface_energy<>::per_surface(s.gamma));
    const dh_t free_law(base.stiffness(), 0.0);
    restitution_search_options o;
    o.initial_damping =
        hertz_damping_estimate(base.stiffness(), effective_mass(m, m), s.impact_speed, 0.5);
    const restitution_search_result res = damping_for_restitution(
        [&](double x) { return dh_t(free_law.stiffness(), 0.0, x); }, m, s.impact_speed, 0.5, o);
    const dh_t law(base.stiffness(), base.adhesion(), res.damping);
    j.open("wet_sand");
    j.num("stiffness", law.stiffness());
    calc_common(j, law, s, m);
    const double na = effective_adhesion(law, s.diameter, m);
    j.num("effective_adhesion", na);
    j.num("effective_cohesion_number", cohesion_number(na, s.pressure, s.diameter));
    j.close();
  }
  {  // fine cohesive powder: dmt_hooke_hysteretic, k'_n = 2 k_n, Q = 5
    const setup s{10e-6, 1500, 10e9, 0.3, 0.05, 0.1, 200};
    const double m = s.density * pi * s.diameter * s.diameter * s.diameter / 6.0;
    const double r = effective_radius(s.diameter / 2, s.diameter / 2);
    const double e = effective_modulus(s.youngs, s.poisson, s.youngs, s.poisson);
    const double k = hookean_stiffness(e, r, m, s.impact_speed);
    const hy_t base =
        hy_t::from_surface_energy(k, 2.0 * k, r, surface_energy<>::per_surface(s.gamma));
    const hy_t law = hy_t::from_quality_factor(k, 2.0 * k, base.adhesion(), 5.0, m);
    j.open("fine_powder");
    j.num("stiffness", law.loading_stiffness());
    j.num("unloading_stiffness", law.unloading_stiffness());
    calc_common(j, law, s, m);
    j.close();
  }
  j.close();
}

}  // namespace

int main() {
  json j;
  const inputs in = make_inputs();
  std::printf("{");
  j.open("inputs");
  j.list("overlap", in.overlap);
  j.list("overlap_rate", in.rate);
  j.list("effective_mass", in.mass);
  j.close();

  const jh_t jh(2e5, 100, 3);
  const dh_t dh(1e6, 100, 20);
  const hy_t hy(2e5, 4e5, 100, 3);
  const jk_t jk(jk_t::params{1.5e6, 0.25, 100 / (3 * pi * 0.25), 2.0, jkr_detachment::force_minimum});
  const lu_t lu(2e5, 1e6, 1e5, 2.2e-3, 0.25, 3);

  j.open("laws");
  j.open("jkr_hooke");
  j.list("init", {2e5, 100, 3});
  j.num("equilibrium_overlap", jh.equilibrium_overlap());
  j.num("pull_off_force", jh.pull_off_force());
  j.num("pull_off_overlap", jh.pull_off_overlap());
  j.num("separation_work", jh.separation_work(1e-3));
  j.num("well_depth", jh.well_depth());
  j.num("linearised_frequency", jh.linearised_frequency(m_one));
  j.num("quality_factor", jh.quality_factor(m_one));
  j.num("damping_for_quality_factor", jh.damping_for_quality_factor(7.0, m_one));
  j.num("restitution_without_adhesion", jh.restitution_without_adhesion(m_one));
  j.num("contact_time", jh.contact_time(m_one));
  j.num("max_overlap", jh.max_overlap(m_one, v_one));
  j.num("max_stiffness", jh.max_stiffness());
  j.num("recommended_time_step", jh.recommended_time_step(m_one));
  j.num("from_quality_factor_damping", jh_t::from_quality_factor(2e5, 100, 7, m_one).damping());
  j.num("from_surface_energy_adhesion",
        jh_t::from_surface_energy(2e5, 0.25, surface_energy<>::from_work_of_adhesion(80)).adhesion());
  j.num("effective_adhesion", effective_adhesion(jh, 1.0, m_one));
  kernels(j, jh, in);
  collision_members(j, jh);
  j.close();

  j.open("dmt_hertz");
  j.list("init", {1e6, 100, 20});
  j.num("equilibrium_overlap", dh.equilibrium_overlap());
  j.num("pull_off_force", dh.pull_off_force());
  j.num("separation_work", dh.separation_work(1e-3));
  j.num("well_depth", dh.well_depth());
  j.num("linearised_frequency", dh.linearised_frequency(m_one));
  j.num("quality_factor", dh.quality_factor(m_one));
  j.num("damping_for_quality_factor", dh.damping_for_quality_factor(7.0, m_one));
  j.num("contact_time", dh.contact_time(m_one, v_one));
  j.num("max_overlap", dh.max_overlap(m_one, v_one));
  j.num("stiffness_at", dh.stiffness_at(1e-3));
  j.num("recommended_time_step", dh.recommended_time_step(m_one, v_one));
  j.num("from_quality_factor_damping", dh_t::from_quality_factor(1e6, 100, 7, m_one).damping());
  {
    const dh_t fm = dh_t::from_material(3e10, 1.25e-5, surface_energy<>::per_surface(0.1), 2e4);
    j.list("from_material", {fm.stiffness(), fm.adhesion(), fm.damping()});
  }
  j.num("effective_adhesion", effective_adhesion(dh, 1.0, m_one));
  kernels(j, dh, in);
  collision_members(j, dh);
  j.close();

  j.open("dmt_hooke_hysteretic");
  j.list("init", {2e5, 4e5, 100, 3});
  j.num("equilibrium_overlap", hy.equilibrium_overlap());
  j.num("equilibrium_overlap_after", hy.equilibrium_overlap(2e-3));
  j.num("minimum_overlap", hy.minimum_overlap(2e-3));
  j.num("reloading_overlap", hy.reloading_overlap(1e-3));
  j.num("pull_off_force_after", hy.pull_off_force(2e-3));
  j.num("separation_work", hy.separation_work(1e-3, hysteretic_history<double>{4e-4}));
  j.num("well_depth", hy.well_depth());
  j.num("linearised_frequency", hy.linearised_frequency(m_one));
  j.num("quality_factor", hy.quality_factor(m_one));
  j.num("restitution_without_adhesion", hy.restitution_without_adhesion(m_one));
  j.num("contact_time", hy.contact_time(m_one));
  j.num("max_overlap", hy.max_overlap(m_one, v_one));
  j.num("recommended_time_step", hy.recommended_time_step(m_one));
  j.num("from_quality_factor_damping",
        hy_t::from_quality_factor(2e5, 4e5, 100, 7, m_one).damping());
  j.num("from_surface_energy_adhesion",
        hy_t::from_surface_energy(2e5, 4e5, 0.25, surface_energy<>::per_surface(20)).adhesion());
  kernels(j, hy, in);
  collision_members(j, hy);
  j.close();

  j.open("jkr");
  j.list("init", {1.5e6, 0.25, 100 / (3 * pi * 0.25), 2.0});
  j.num("critical_overlap", jk.critical_overlap());
  j.num("critical_contact_radius", jk.critical_contact_radius());
  j.num("pull_off_force", jk.pull_off_force());
  j.num("detachment_overlap", jk.detachment_overlap());
  j.num("equilibrium_overlap", jk.equilibrium_overlap());
  j.num("stiffness_at", jk.stiffness_at(1e-3));
  j.num("contact_radius", jk.contact_radius(1e-3));
  j.num("separation_work", jk.separation_work(1e-3, jkr_history<double>{1.0}));
  {
    const jk_t fm = jk_t::from_material(
        jk_t::material{3e10, surface_energy<>::from_work_of_adhesion(0.2), 1e3,
                       jkr_detachment::displacement_limit},
        1.25e-5);
    j.num("from_material_detachment_overlap", fm.detachment_overlap());
  }
  kernels(j, jk, in);
  collision_members(j, jk);
  j.close();

  j.open("luding");
  j.list("init", {2e5, 1e6, 1e5, 2.2e-3, 0.25, 3});
  j.num("plastic_limit", lu.plastic_limit());
  j.num("unloading_stiffness_after", lu.unloading_stiffness(1e-4));
  j.num("plastic_overlap", lu.plastic_overlap(1e-4));
  j.num("equilibrium_overlap", lu.equilibrium_overlap());
  j.num("adhesive_overlap", lu.adhesive_overlap(1e-4));
  j.num("pull_off_force", lu.pull_off_force());
  j.num("loop_energy", lu.loop_energy(1e-4));
  j.num("well_depth", lu.well_depth());
  j.num("max_overlap", lu.max_overlap(m_one, v_one));
  j.num("linearised_frequency", lu.linearised_frequency(m_one));
  j.num("damping_for_restitution", lu.damping_for_restitution(0.7, m_one));
  j.num("recommended_time_step", lu.recommended_time_step(m_one));
  kernels(j, lu, in);
  collision_members(j, lu);
  j.close();
  j.close();  // laws

  // The compositions; `init` lists the Python constructor's positional arguments.
  const rev_t rev(rev_t::params{{2e5, 0, 3}, {100, 2e5}});
  const irr_t irr(irr_t::params{{2e5, 0, 3}, {100, 2e5}});
  const sjkr_t lens(sjkr_t::params{{1e7, 0, 2e3}, {1e5, 0.4, 0.6, sjkr_area::lens}});
  const sjkr_t linear(sjkr_t::params{{1e7, 0, 2e3}, {1e5, 0.4, 0.6, sjkr_area::linear}});
  const hlb_t hlb(hlb_t::params{
      {2e5, 0, 3}, {1e-8, 20, 0.2, 0.5, capillary_model::willett, 1e-3, 0.25, 1e-5}});
  const rlb_t rlb(dh_t(1e7, 0, 2e3), liquid_bridge<double>::from_radii(
                                         0.4, 0.6, 1e-8, 20, 0.2, capillary_model::rabinovich));

  j.open("compositions");
  j.open("hooke_reversible_adhesion");
  j.list("init", {2e5, 100, 2e5, 3});
  composition_members(j, rev);
  j.num("tail_stiffness", rev.adhesion_part().parameters().stiffness);
  j.num("tail_work", rev.adhesion_part().tail_work());
  composition_kernels(j, rev, in);
  collision_members(j, rev);
  j.close();

  j.open("hooke_irreversible_adhesion");
  j.list("init", {2e5, 100, 2e5, 3});
  composition_members(j, irr);
  j.num("tail_stiffness", irr.adhesion_part().parameters().stiffness);
  j.num("separation_work_held_tail", irr.separation_work(-2e-4, [&] {
    irr_t::history_type h{};
    irr.force(1e-3, 0.0, 0.5, h);
    return h;
  }()));
  composition_kernels(j, irr, in);
  collision_members(j, irr);
  j.close();

  for (const sjkr_t* law : {&lens, &linear}) {
    j.open(law == &lens ? "hertz_sjkr" : "hertz_sjkr2");
    j.list("init", {1e7, 1e5, 0.4, 0.6, 2e3});
    composition_members(j, *law);
    j.num("effective_radius", law->adhesion_part().effective_radius());
    j.num("contact_area", law->adhesion_part().area(1e-3));
    j.num("area_slope", law->adhesion_part().area_slope());
    j.num("overlap_limit", law->adhesion_part().overlap_limit());
    {
      const sjkr_cohesion<double> part({1e5, 0.4, 0.6, law->adhesion_part().parameters().area});
      const sjkr_t fm(dh_t::from_material(3e10, part.effective_radius(),
                                          surface_energy<>::per_surface(0.0), 2e4),
                      part);
      j.list("from_material", {fm.stiffness(), fm.damping(), fm.adhesion()});
    }
    composition_kernels(j, *law, in);
    collision_members(j, *law);
    j.close();
  }

  j.open("hooke_liquid_bridge");
  j.list("init", {2e5, 1e-8, 20, 0.2, 0.5, 3});
  composition_members(j, hlb);
  bridge_members(j, hlb);
  {
    const hlb_t fr(jh_t(2e5, 0, 3), liquid_bridge<double>::from_radii(
                                        0.4, 0.6, 1e-8, 20, 0.2, capillary_model::willett, 1e-3,
                                        1e-5));
    j.list("from_radii", {fr.adhesion(), fr.adhesion_part().parameters().radius,
                          fr.adhesion_part().parameters().effective_radius,
                          fr.separation_work(1e-3)});
  }
  composition_kernels(j, hlb, in);
  collision_members(j, hlb);
  j.close();

  j.open("hertz_liquid_bridge");
  j.list("init", {1e7, 0.4, 0.6, 1e-8, 20, 0.2, 2e3});
  composition_members(j, rlb);
  bridge_members(j, rlb);
  {
    const liquid_bridge<double> b =
        liquid_bridge<double>::from_radii(0.4, 0.6, 1e-8, 20, 0.2, capillary_model::willett);
    const rlb_t fm(dh_t::from_material(3e10, b.parameters().effective_radius,
                                       surface_energy<>::per_surface(0.0), 2e4),
                   b);
    j.list("from_material", {fm.stiffness(), fm.damping(), fm.adhesion(), fm.separation_work(0.0)});
  }
  composition_kernels(j, rlb, in);
  collision_members(j, rlb);
  j.close();
  j.close();  // compositions

  // Into contact, out beyond each pair's range (the flags reset), back in, and out again.
  const double separating[8] = {0.2, 0.6, 1.0, 0.3, -0.2, -0.6, 0.5, -1.5};
  j.open("paths");
  path(j, "dmt_hooke_hysteretic", hy);
  path(j, "jkr", jk);
  path(j, "luding", lu);
  path(j, "hooke_irreversible_adhesion", irr, separating);
  path(j, "hooke_liquid_bridge", hlb, separating);
  path(j, "hertz_liquid_bridge", rlb, separating);
  j.close();

  j.open("collision");
  {
    restitution_map(j, "map_", jh, m_one, {0.02, 0.05, 0.2, 1.0, 3.0});
    const restitution_search_result r = damping_for_restitution(
        [](double x) { return dh_t(1e6, 100, x); }, m_one, 1.0, 0.7);
    j.num("damping_for_restitution", r.damping);
    j.num("damping_for_restitution_e", r.restitution);
    j.num("critical_energy_factor", critical_energy_factor(jh, m_one));
    const restitution_search_result rc = damping_for_restitution(
        [](double x) { return rev_t(rev_t::params{{2e5, 0, x}, {100, 2e5}}); }, m_one, 1.0, 0.7);
    j.num("composition_damping_for_restitution", rc.damping);
    j.num("composition_damping_for_restitution_e", rc.restitution);
    restitution_map(j, "composition_map_", irr, m_one, {0.1, 0.3, 0.6, 1.0});
  }
  j.close();

  j.open("functions");
  j.num("effective_modulus", effective_modulus(60e9, 0.23, 70e9, 0.17));
  j.num("effective_radius", effective_radius(1e-5, 2e-5));
  j.num("effective_mass", effective_mass(1.0, 3.0));
  j.num("hertz_stiffness", hertz_stiffness(3e10, 1e-5));
  j.num("dmt_pull_off_force", dmt_pull_off_force(1e-5, surface_energy<>::per_surface(0.1)));
  j.num("jkr_pull_off_force", jkr_pull_off_force(1e-5, surface_energy<>::from_work_of_adhesion(0.2)));
  j.num("linear_damping_for_restitution", linear_damping_for_restitution(2e5, 0.5, 0.8));
  j.num("linear_restitution", linear_restitution(2e5, 0.5, 50.0));
  j.num("quality_factor_for_restitution", quality_factor_for_restitution(0.8));
  j.num("restitution_for_quality_factor", restitution_for_quality_factor(3.0));
  j.num("hertz_restitution_estimate", hertz_restitution_estimate(1e6, 0.5, 20.0, 0.5));
  j.num("hertz_damping_estimate", hertz_damping_estimate(1e6, 0.5, 0.5, 0.8));
  j.num("effective_adhesion_of",
        effective_adhesion(100.0, 2e5, 10.0, 1.0, adhesion_exponents<double>{0.5, 0.25, 1.0}));
  j.num("cohesion_number", cohesion_number(100.0, 1e3, 0.1));
  j.num("inertial_number", inertial_number(10.0, 1e-3, 100.0, 2500.0));
  j.num("mu_of_i", mu_of_i<double>::cohesionless()(0.1));
  j.num("cohesive_mu_of_i", cohesive_mu_of_i<double>::paper_fit()(0.05, 0.1));
  j.num("critical_velocity_F1", critical_velocity_F1(10.0));
  j.num("critical_velocity_F2", critical_velocity_F2(10.0));
  j.num("critical_velocity_F_hysteretic", critical_velocity_F_hysteretic(10.0, 2.0));
  j.num("critical_energy_G_jkr", critical_energy_G_jkr(10.0));
  j.num("critical_energy_G_dmt", critical_energy_G_dmt(10.0));
  j.num("critical_energy_G_hysteretic", critical_energy_G_hysteretic(10.0, 2.0));
  j.num("sphere_mass", 2500.0 * pi * 5e-5 * 5e-5 * 5e-5 / 6.0);
  j.num("equivalent_hookean_stiffness", hookean_stiffness(3e10, 1.25e-5, 1.6e-10, 0.01));
  j.close();

  j.open("stress");
  {
    using cg = coarse_grained_stress<double, 3>;
    cg s(cg::grid{cg::vector(0, 0, 0), cg::vector(1, 1, 1), cg::index{2, 1, 1}});
    const double x[4][3] = {{0.3, 0.5, 0.5}, {0.7, 0.5, 0.5}, {1.2, 0.4, 0.6}, {1.6, 0.5, 0.5}};
    const double v[4][3] = {{0.1, 0, 0}, {-0.1, 0.2, 0}, {0, 0, 0.3}, {0.05, -0.1, 0}};
    for (int i = 0; i < 4; ++i)
      s.add_particle(1.0 + i, 0.2, cg::vector(x[i][0], x[i][1], x[i][2]),
                     cg::vector(v[i][0], v[i][1], v[i][2]));
    const int pairs[3][2] = {{0, 1}, {1, 2}, {2, 3}};
    const double f[3][3] = {{1.0, 0.1, 0}, {0.5, -0.2, 0.3}, {2.0, 0, 0.1}};
    for (int c = 0; c < 3; ++c) {
      const auto& a = x[pairs[c][0]];
      const auto& b = x[pairs[c][1]];
      s.add_contact(cg::vector(f[c][0], f[c][1], f[c][2]), cg::vector(a[0], a[1], a[2]),
                    cg::vector(b[0], b[1], b[2]));
    }
    s.end_frame();
    std::vector<double> stress, solid, velocity;
    for (std::size_t b = 0; b < s.size(); ++b) {
      const cg::bin_result r = s.result(b);
      const cg::matrix t = r.stress();
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) stress.push_back(t(i, k));
      solid.push_back(r.solid_fraction);
      for (int i = 0; i < 3; ++i) velocity.push_back(r.mean_velocity[i]);
    }
    j.list("stress", stress);
    j.list("solid_fraction", solid);
    j.list("mean_velocity", velocity);
  }
  j.close();

  calc_cases(j);
  std::printf("}\n");
  return 0;
}
