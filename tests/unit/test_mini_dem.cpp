// The mini DEM host of examples/mini_dem (docs/embedding.md): its neighbour list against a brute
// force search, the carry-over of contact histories across rebuilds, the conservation laws of a
// closed periodic box without gravity (momentum; kinetic + stored + dissipated energy), and the
// excerpts of docs/embedding.md against the code.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/tangential.hpp>

#include "../../examples/mini_dem/mini_dem.hpp"

namespace {

using jkr = cohesive::jkr_hooke<double>;
using hysteretic = cohesive::dmt_hooke_hysteretic<double>;
template <int Dim>
using jkr_contact = cohesive::contact<jkr, cohesive::cundall_strack<double, Dim>>;
template <int Dim>
using hysteretic_contact = cohesive::contact<hysteretic, cohesive::cundall_strack<double, Dim>>;

// Paper-like parameters in units d = m = g = 1 (SI Fig. S6), softened to k_n = 2·10⁴ mg/d so
// that the runs stay short; Q = 2 and N_c = 5 mg make a gas that dissipates and clusters.
constexpr double stiffness = 2e4, adhesion = 5, quality = 2;

template <int Dim>
jkr_contact<Dim> make_jkr() {
  const jkr n = jkr::from_quality_factor(stiffness, adhesion, quality, 1.0);
  return jkr_contact<Dim>(n, cohesive::cundall_strack<double, Dim>(2.0 / 7.0 * stiffness, n.damping(), 0.5));
}
template <int Dim>
hysteretic_contact<Dim> make_hysteretic() {
  const hysteretic n = hysteretic::from_quality_factor(stiffness, 2 * stiffness, adhesion, quality, 1.0);
  return hysteretic_contact<Dim>(
      n, cohesive::cundall_strack<double, Dim>(2.0 / 7.0 * stiffness, n.damping(), 0.5));
}

/// A box of side `side` along every axis, periodic or open.
template <int Dim>
mini_dem::settings<Dim> box_settings(double side, bool periodic, double dt, double skin = 0.2) {
  mini_dem::settings<Dim> s;
  for (int k = 0; k < Dim; ++k) {
    s.domain.length[static_cast<std::size_t>(k)] = side;
    s.domain.periodic[static_cast<std::size_t>(k)] = periodic;
  }
  s.time_step = dt;
  s.skin = skin;
  s.energy_ledger = true;
  return s;
}

/// n grains of diameter in [0.8, 1.2] (mass d³) at random non-overlapping places in [0, side)^Dim,
/// velocities uniform in [−1, 1] per component, spins in [−1, 1]; fixed seed.
template <class Sim, int Dim>
void fill_gas(Sim& sim, std::size_t n, double side, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  std::vector<std::pair<mini_dem::vector<Dim>, double>> placed;
  while (placed.size() < n) {
    mini_dem::vector<Dim> x;
    for (int k = 0; k < Dim; ++k) x[k] = side * unit(rng);
    const double r = 0.5 * (1 + 0.2 * sym(rng));
    bool free = true;
    for (const auto& p : placed) {
      mini_dem::vector<Dim> d = x - p.first;
      for (int k = 0; k < Dim; ++k) d[k] -= side * std::round(d[k] / side);
      if (d.norm() < r + p.second) { free = false; break; }
    }
    if (!free) continue;
    placed.emplace_back(x, r);
    const std::size_t i = sim.add_grain(x, r, 8 * r * r * r);
    for (int k = 0; k < Dim; ++k) sim.velocity(i)[k] = sym(rng);
    if constexpr (Dim == 3) {
      for (int k = 0; k < 3; ++k) sim.spin(i)[k] = sym(rng);
    } else {
      sim.spin(i) = sym(rng);
    }
  }
  sim.start();
}

/// The touching pairs by an O(N²) minimum-image search.
template <class Sim>
std::set<std::pair<std::size_t, std::size_t>> brute_force_contacts(const Sim& sim) {
  std::set<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < sim.size(); ++i)
    for (std::size_t j = i + 1; j < sim.size(); ++j) {
      const auto xj = sim.nearest_image(sim.position(i), sim.position(j));
      if ((sim.position(i) - xj).norm() < sim.radius(i) + sim.radius(j)) out.emplace(i, j);
    }
  return out;
}

template <class Sim>
std::set<std::pair<std::size_t, std::size_t>> listed_contacts(const Sim& sim) {
  std::set<std::pair<std::size_t, std::size_t>> out;
  for (const auto& c : sim.pairs())
    if (c.touching()) out.emplace(mini_dem::first_of(c.key), mini_dem::second_of(c.key));
  return out;
}

template <class Sim>
double total_energy(const Sim& sim) {
  return sim.kinetic_energy() + sim.stored_energy() + sim.dissipated_energy();
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("mini_dem: the neighbour list holds every touching pair", "[mini_dem]",
                       ((int Dim), Dim), 2, 3) {
  const auto contact = make_jkr<Dim>();
  const double dt = contact.normal().recommended_time_step(0.512);
  const double side = Dim == 3 ? 6.0 : 12.0;
  mini_dem::simulation<jkr_contact<Dim>, Dim> sim(contact, box_settings<Dim>(side, true, dt));
  fill_gas<decltype(sim), Dim>(sim, Dim == 3 ? 90 : 70, side, 7);
  std::size_t checked = 0;
  for (int n = 0; n < 6000; ++n) {
    sim.step();
    if (n % 500 == 0) {
      const auto expected = brute_force_contacts(sim);
      CHECK(listed_contacts(sim) == expected);
      CHECK(sim.contact_count() == expected.size());
      checked += expected.size();
    }
  }
  CHECK(sim.rebuilds() > 3);  // the list was rebuilt along the way
  CHECK(checked > 20);        // and there were contacts to find
}

TEST_CASE("mini_dem: histories carry over across rebuilds (few or many rebuilds, same run)",
          "[mini_dem]") {
  // Open box: no wrapping, so the forces are summed in the same order whatever the skin and the
  // trajectories must agree bit for bit if every history survives every rebuild.
  const auto contact = make_hysteretic<2>();
  const double dt = contact.normal().recommended_time_step(0.512);
  using sim_t = mini_dem::simulation<hysteretic_contact<2>, 2>;
  sim_t often(contact, box_settings<2>(8, false, dt, 0.01));
  sim_t rarely(contact, box_settings<2>(8, false, dt, 1.0));
  fill_gas<sim_t, 2>(often, 40, 8, 3);
  fill_gas<sim_t, 2>(rarely, 40, 8, 3);
  for (int n = 0; n < 20000; ++n) {
    often.step();
    rarely.step();
  }
  CHECK(often.rebuilds() > 10 * rarely.rebuilds());
  bool identical = true;
  for (std::size_t i = 0; i < often.size(); ++i)
    identical = identical && often.position(i) == rarely.position(i) &&
                often.velocity(i) == rarely.velocity(i) && often.spin(i) == rarely.spin(i);
  CHECK(identical);
  CHECK(often.contact_count() > 0);
}

TEMPLATE_TEST_CASE_SIG("mini_dem: a closed periodic box conserves momentum and energy",
                       "[mini_dem]", ((int Dim), Dim), 2, 3) {
  const double side = Dim == 3 ? 6.0 : 12.0;
  const std::size_t grains = Dim == 3 ? 90 : 70;
  const int steps = 20000;

  auto check = [&](const auto& contact, double dt, double& energy_error) {
    using contact_t = std::decay_t<decltype(contact)>;
    mini_dem::simulation<contact_t, Dim> sim(contact, box_settings<Dim>(side, true, dt));
    fill_gas<decltype(sim), Dim>(sim, grains, side, 11);
    const auto p0 = sim.momentum();
    const double e0 = total_energy(sim);
    const double kinetic0 = sim.kinetic_energy();
    double momentum_scale = 0;  // Σ m |v|: what rounding errors in the momentum are relative to
    for (std::size_t i = 0; i < sim.size(); ++i) momentum_scale += sim.mass(i) * sim.velocity(i).norm();
    double worst = 0;
    for (int n = 0; n < steps; ++n) {
      sim.step();
      worst = std::max(worst, std::fabs(total_energy(sim) - e0));
    }
    // momentum: every pair force is applied with both signs, so only rounding remains
    CHECK((sim.momentum() - p0).norm() < 1e-12 * momentum_scale);
    // the energy went somewhere: a good part of it was dissipated
    CHECK(sim.dissipated_energy() > 0.1 * kinetic0);
    energy_error = worst / kinetic0;
  };

  SECTION("Hookean-JKR + Cundall-Strack") {
    const auto contact = make_jkr<Dim>();
    const double dt = contact.normal().recommended_time_step(0.512);
    double coarse = 0, fine = 0;
    check(contact, dt, coarse);
    check(contact, dt / 2, fine);
    INFO("largest |E(t) - E(0)| / kinetic(0): dt " << coarse << ", dt/2 " << fine);
    // the ledger closes to the time-discretisation error, which shrinks with dt
    CHECK(coarse < 0.01);
    CHECK(fine < 0.75 * coarse);
  }
  SECTION("hysteretic Hookean-DMT + Cundall-Strack") {
    const auto contact = make_hysteretic<Dim>();
    const double dt = contact.normal().recommended_time_step(0.512);
    double coarse = 0, fine = 0;
    check(contact, dt, coarse);
    check(contact, dt / 2, fine);
    INFO("largest |E(t) - E(0)| / kinetic(0): dt " << coarse << ", dt/2 " << fine);
    CHECK(coarse < 0.01);
    CHECK(fine < 0.75 * coarse);
  }
}

TEST_CASE("mini_dem: free flight under gravity across a periodic boundary keeps its energy",
          "[mini_dem]") {
  // Velocity Verlet is exact for a constant force; the grain crosses the period many times, so
  // the potential −m g·x must use the unwrapped position (the shifts the rebuilds applied).
  const auto contact = make_jkr<2>();
  mini_dem::settings<2> s = box_settings<2>(10, true, 1e-3);
  s.gravity = mini_dem::vector<2>(0.3, 0.0);  // along the periodic x axis only
  mini_dem::simulation<jkr_contact<2>, 2> sim(contact, s);
  sim.add_grain(mini_dem::vector<2>(5, 5), 0.5, 1.0);
  sim.velocity(0) = mini_dem::vector<2>(-2.0, 1.0);
  sim.start();
  const double e0 = sim.kinetic_energy() + sim.gravity_energy();
  for (int n = 0; n < 40000; ++n) sim.step();  // t = 40: x travels −80 + 240 = 160 = 16 periods
  CHECK(sim.rebuilds() > 100);
  CHECK(sim.position(0).x() > -s.skin / 2);  // wrapped at the rebuilds: within skin/2 of the box
  CHECK(sim.position(0).x() < 10 + s.skin / 2);
  CHECK(sim.velocity(0).x() == Approx(-2.0 + 0.3 * 40).epsilon(1e-9));
  CHECK(sim.kinetic_energy() + sim.gravity_energy() == Approx(e0).epsilon(1e-9));
}

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string source_dir() {
  const std::string here = __FILE__;  // .../tests/unit/test_mini_dem.cpp
  return here.substr(0, here.rfind("/tests/unit/"));
}

}  // namespace

TEST_CASE("mini_dem: the excerpts in docs/embedding.md are the code", "[mini_dem][docs]") {
  // Each excerpt is a line "<!-- excerpt: PATH -->" followed by a ```cpp block.
  const std::string docs = read_file(source_dir() + "/docs/embedding.md");
  REQUIRE(!docs.empty());
  const std::string marker = "<!-- excerpt: ", fence = "```cpp\n", close = "```";
  int excerpts = 0;
  for (auto at = docs.find(marker); at != std::string::npos; at = docs.find(marker, at + 1)) {
    const auto path_end = docs.find(" -->", at);
    const std::string path = docs.substr(at + marker.size(), path_end - at - marker.size());
    const auto body = docs.find(fence, path_end) + fence.size();
    const std::string block = docs.substr(body, docs.find(close, body) - body);
    INFO("excerpt of " << path << ":\n" << block);
    CHECK(read_file(source_dir() + "/" + path).find(block) != std::string::npos);
    ++excerpts;
  }
  CHECK(excerpts >= 6);
}
