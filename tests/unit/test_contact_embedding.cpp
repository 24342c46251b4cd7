// The host neighbour loop of docs/contact.md ("Embedding in a host"), compiled and run, so that
// the snippet cannot rot: the code between the `snippet` markers below is the text of the
// documentation's snippet, and the first test checks that docs/contact.md still holds exactly
// this text. The other tests run the loop on a small cohesive pile and check what a host relies
// on: the forces sum to zero, the torques balance the moments of the forces, histories survive a
// neighbour-list rebuild that re-orders the pairs (a plain copy), and pairs that part start
// afresh.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "contact_helpers.hpp"

// snippet: host loop begin
#include <cohesive/contact.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/rolling.hpp>
#include <cohesive/tangential.hpp>

#include <cstddef>
#include <vector>

namespace host {

// The host's own data: plain arrays, 3 doubles per particle for x, v, ω, force and torque.
struct particles {
  std::vector<double> x, v, w, force, torque, radius, mass;
};

using law = cohesive::jkr_hooke<double>;
using contact = cohesive::contact<law, cohesive::cundall_strack<double, 3>,
                                  cohesive::rolling_sds<double, 3>>;

// One entry of the host's contact list: the pair and its history, stored by value
// (trivially copyable: move it with the pair when the list is rebuilt, memcpy it to a device).
struct pair {
  std::size_t i, j;
  contact::history_type history{};  // {} = a fresh contact
};

// Accumulates the contact forces and torques of every listed pair.
inline void accumulate(const contact& c, particles& p, std::vector<pair>& pairs, double dt) {
  for (pair& q : pairs) {
    const std::size_t i = 3 * q.i, j = 3 * q.j;
    const auto g = cohesive::make_geometry<3>(&p.x[i], &p.x[j], &p.v[i], &p.v[j], &p.w[i],
                                              &p.w[j], p.radius[q.i], p.radius[q.j],
                                              p.mass[q.i], p.mass[q.j]);
    // δ ≤ 0 returns zeros and resets q.history: the pair starts afresh if it touches again
    const auto r = c.evaluate(g, dt, q.history);
    double *f_i = &p.force[i], *f_j = &p.force[j], *t_i = &p.torque[i], *t_j = &p.torque[j];
    for (int k = 0; k < 3; ++k) {
      f_i[k] += r.force[k];
      f_j[k] -= r.force[k];  // the force on j is the opposite
      t_i[k] += r.torque_i[k];
      t_j[k] += r.torque_j[k];
    }
  }
}

// Building the contact, once (parameters are validated here; the kernels never throw).
inline contact make_contact() {
  const law normal = law::from_quality_factor(2e5, 100, 10, 1);  // k_n, N_c, Q, particle mass
  return contact(normal, cohesive::cundall_strack<double, 3>::matching(normal, 0.5),
                 cohesive::rolling_sds<double, 3>(1e4, 0, 0.1));
}

}  // namespace host
// snippet: host loop end

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The text between the lines "// snippet: host loop begin" and "... end" (exclusive).
std::string snippet_of(const std::string& text) {
  const std::string begin = "// snippet: host loop begin\n", end = "// snippet: host loop end";
  const auto a = text.find(begin);
  const auto b = text.find(end, a == std::string::npos ? 0 : a);
  if (a == std::string::npos || b == std::string::npos) return {};
  return text.substr(a + begin.size(), b - a - begin.size());
}

std::string source_dir() {
  std::string here = __FILE__;  // .../tests/unit/test_contact_embedding.cpp
  return here.substr(0, here.rfind("/tests/unit/"));
}

/// A loose pile: n particles of radius ~1/2 on a jittered cubic lattice of spacing 0.99 (so that
/// neighbours overlap by about 1%), random velocities and spins.
host::particles make_pile(int side, contact_test::random_source& rng) {
  host::particles p;
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b)
      for (int c = 0; c < side; ++c) {
        const double pos[3] = {0.99 * a, 0.99 * b, 0.99 * c};
        for (int k = 0; k < 3; ++k) {
          p.x.push_back(pos[k] + 0.003 * rng.normal());
          p.v.push_back(0.3 * rng.normal());
          p.w.push_back(2.0 * rng.normal());
        }
        p.radius.push_back(0.5 * (1 + 0.01 * rng.normal()));
        p.mass.push_back(1.0);
      }
  p.force.assign(p.x.size(), 0.0);
  p.torque.assign(p.x.size(), 0.0);
  return p;
}

/// All pairs closer than their radii plus a skin, keeping the histories of pairs already listed.
std::vector<host::pair> rebuild(const host::particles& p, const std::vector<host::pair>& old,
                                double skin) {
  const std::size_t n = p.radius.size();
  std::vector<host::pair> fresh;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double d2 = 0;
      for (std::size_t k = 0; k < 3; ++k) d2 += (p.x[3 * i + k] - p.x[3 * j + k]) * (p.x[3 * i + k] - p.x[3 * j + k]);
      const double reach = p.radius[i] + p.radius[j] + skin;
      if (d2 < reach * reach) {
        host::pair q{i, j, {}};
        for (const host::pair& o : old)
          if (o.i == i && o.j == j) q.history = o.history;  // the pair persists: keep its history
        fresh.push_back(q);
      }
    }
  return fresh;
}

void step(const host::contact& c, host::particles& p, std::vector<host::pair>& pairs, double dt) {
  // velocity Verlet (half kick, drift, forces, half kick), I = 2/5 m R²
  auto kick = [&] {
    for (std::size_t a = 0; a < p.radius.size(); ++a) {
      const double inertia = 0.4 * p.mass[a] * p.radius[a] * p.radius[a];
      for (std::size_t k = 0; k < 3; ++k) {
        p.v[3 * a + k] += 0.5 * dt * p.force[3 * a + k] / p.mass[a];
        p.w[3 * a + k] += 0.5 * dt * p.torque[3 * a + k] / inertia;
      }
    }
  };
  kick();
  for (std::size_t k = 0; k < p.x.size(); ++k) p.x[k] += dt * p.v[k];
  std::fill(p.force.begin(), p.force.end(), 0.0);
  std::fill(p.torque.begin(), p.torque.end(), 0.0);
  host::accumulate(c, p, pairs, dt);
  kick();
}

}  // namespace

TEST_CASE("embedding: docs/contact.md holds the snippet compiled here", "[contact][embedding][docs]") {
  const std::string here = read_file(__FILE__);
  const std::string docs = read_file(source_dir() + "/docs/contact.md");
  REQUIRE(!docs.empty());
  const std::string compiled = snippet_of(here);
  REQUIRE(!compiled.empty());
  CHECK(snippet_of(docs) == compiled);
}

TEST_CASE("embedding: the host loop on a cohesive pile", "[contact][embedding]") {
  contact_test::random_source rng(91);
  const host::contact c = host::make_contact();
  host::particles p = make_pile(3, rng);
  const double dt = c.normal().recommended_time_step(1.0);
  std::vector<host::pair> pairs = rebuild(p, {}, 0.05);
  REQUIRE(pairs.size() > 20);
  int persisted_checks = 0, parted = 0;
  for (int s = 0; s < 300; ++s) {
    step(c, p, pairs, dt);
    // forces sum to zero; torques balance the moments of the forces about the origin
    double fsum[3] = {0, 0, 0}, lsum[3] = {0, 0, 0}, fscale = 0;
    for (std::size_t a = 0; a < p.radius.size(); ++a) {
      const double* x = &p.x[3 * a];
      const double* f = &p.force[3 * a];
      for (int k = 0; k < 3; ++k) fsum[k] += f[k], fscale += std::fabs(f[k]);
      lsum[0] += x[1] * f[2] - x[2] * f[1] + p.torque[3 * a + 0];
      lsum[1] += x[2] * f[0] - x[0] * f[2] + p.torque[3 * a + 1];
      lsum[2] += x[0] * f[1] - x[1] * f[0] + p.torque[3 * a + 2];
    }
    // rounding: a few ε per contribution, lever arms up to ~3
    const double tol = 64 * std::numeric_limits<double>::epsilon() * (fscale + 1);
    for (int k = 0; k < 3; ++k) {
      CHECK(std::fabs(fsum[k]) <= tol);
      CHECK(std::fabs(lsum[k]) <= 4 * tol);
    }
    if (s % 25 == 24) {
      // rebuild the list in another order: histories move with their pairs
      std::vector<host::pair> before = pairs;
      std::reverse(pairs.begin(), pairs.end());
      pairs = rebuild(p, pairs, 0.05);
      for (const host::pair& q : pairs)
        for (const host::pair& o : before)
          if (o.i == q.i && o.j == q.j) {
            CHECK(std::memcmp(&o.history, &q.history, sizeof q.history) == 0);
            ++persisted_checks;
          }
    }
    for (const host::pair& q : pairs) {
      const std::size_t i = 3 * q.i, j = 3 * q.j;
      double d2 = 0;
      for (std::size_t k = 0; k < 3; ++k) d2 += (p.x[i + k] - p.x[j + k]) * (p.x[i + k] - p.x[j + k]);
      const double reach = p.radius[q.i] + p.radius[q.j];
      if (d2 >= reach * reach) {  // apart at the last evaluation: a fresh history
        const host::contact::history_type fresh{};
        CHECK(std::memcmp(&fresh, &q.history, sizeof fresh) == 0);
        ++parted;
      }
    }
  }
  CHECK(persisted_checks > 100);
  CHECK(parted > 0);
}
