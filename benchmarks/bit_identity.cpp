// benchmarks/bit_identity.cpp: prints, as hexadecimal floats, what the paper's three laws and
// their whole contacts compute over fixed random inputs: scalar forces, force parts, elastic
// forces and histories along random paths, make_geometry, contact::evaluate with every part
// (and the power breakdown), batch_force, batch_evaluate and batch_evaluate_pairs. Compiled
// against two revisions of include/ (benchmarks/compare_revisions.sh's worktrees, or any two
// checkouts), the two outputs must be identical wherever a revision claims unchanged results:
//
//   g++ -std=c++17 -O2 -I OLD/include -I/usr/include/eigen3 benchmarks/bit_identity.cpp -o old
//   g++ -std=c++17 -O2 -I NEW/include -I/usr/include/eigen3 benchmarks/bit_identity.cpp -o new
//   ./old > old.txt; ./new > new.txt; cmp old.txt new.txt
//
// Sections are printed one per line with their name, so that a difference names its kernel.
// Compare builds without FMA (the default x86-64 flags): with -march=native the compiler
// contracts multiplications and additions into FMAs where the code's shape lets it, which
// differs from one revision's code to the next and changes last bits.
#include <cohesive/batch.hpp>
#include <cohesive/contact.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/rolling.hpp>
#include <cohesive/tangential.hpp>
#include <cohesive/twisting.hpp>
#if __has_include(<cohesive/pairs.hpp>)
#include <cohesive/pairs.hpp>
#endif

#include <cstdio>
#include <random>
#include <vector>

namespace {

std::mt19937_64 rng(2026);
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

void put(const char* what, double x) { std::printf("%s %a\n", what, x); }

template <class Law, class History>
void law_path(const char* name, const Law& law, History h, double scale) {
  for (int s = 0; s < 2000; ++s) {
    const double d = scale * uniform(-0.3, 2.0), v = uniform(-1, 1), m = uniform(0.2, 0.6);
    History copy = h;
    put(name, law.elastic_force(d, h));
    const auto parts = law.force_parts(d, v, m, copy);
    put(name, parts.total);
    put(name, parts.elastic);
    put(name, parts.damping);
    put(name, law.force(d, v, m, h));
  }
}

template <class Contact>
void contact_path(const char* name, const Contact& c) {
  typename Contact::history_type h{};
  for (int s = 0; s < 3000; ++s) {
    cohesive::vector_t<double, 3> xi(0, 0, 0), xj, vi, vj, wi, wj;
    for (int k = 0; k < 3; ++k) {
      xj[k] = uniform(-0.6, 0.6);
      vi[k] = uniform(-1, 1);
      vj[k] = uniform(-1, 1);
      wi[k] = uniform(-3, 3);
      wj[k] = uniform(-3, 3);
    }
    const double ri = uniform(0.4, 0.6), rj = uniform(0.4, 0.6);
    const auto g = cohesive::make_geometry<double, 3>(xi, xj, vi, vj, wi, wj, ri, rj, 1.0, 1.5);
    put(name, g.overlap);
    put(name, g.overlap_rate);
    put(name, g.effective_mass);
    for (int k = 0; k < 3; ++k) put(name, g.tangential_velocity[k]);
    cohesive::power_breakdown<double> p;
    const auto r = c.evaluate(g, 1e-4, h, p);
    for (int k = 0; k < 3; ++k) {
      put(name, r.force[k]);
      put(name, r.torque_i[k]);
      put(name, r.torque_j[k]);
    }
    put(name, p.total());
  }
}

template <class Law>
void batch_rows(const char* name, const Law& law, double scale) {
  const std::size_t n = 1003;
  std::vector<double> d(n), v(n), m(n), f(n), d0(n, 0.0);
  for (int step = 0; step < 5; ++step) {
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = scale * uniform(-0.3, 2.0);
      v[i] = uniform(-1, 1);
      m[i] = uniform(0.2, 0.6);
    }
    if constexpr (std::is_empty<typename Law::history_type>::value)
      cohesive::batch_force(law, n, d.data(), v.data(), m.data(), f.data());
    else
      cohesive::batch_force(law, n, d.data(), v.data(), m.data(), d0.data(), f.data());
    for (std::size_t i = 0; i < n; ++i) {
      put(name, f[i]);
      put(name, d0[i]);
    }
  }
}

template <class Law>
void pairs_rows(const char* name, const Law& normal) {
  const cohesive::contact<Law, cohesive::cundall_strack<double, 3>> c(
      normal, cohesive::cundall_strack<double, 3>(3e4, 2.0, 0.5));
  const std::size_t atoms = 300;
  std::vector<double> x(3 * atoms), v(3 * atoms), w(3 * atoms), r(atoms), mass(atoms),
      f(3 * atoms, 0.0), t(3 * atoms, 0.0);
  for (std::size_t a = 0; a < atoms; ++a) {
    for (int k = 0; k < 3; ++k) {
      x[3 * a + static_cast<std::size_t>(k)] = uniform(0, 4);
      v[3 * a + static_cast<std::size_t>(k)] = uniform(-1, 1);
      w[3 * a + static_cast<std::size_t>(k)] = uniform(-2, 2);
    }
    r[a] = uniform(0.4, 0.6);
    mass[a] = uniform(0.5, 1.5);
  }
  std::vector<int> first, second;
  for (std::size_t a = 0; a < atoms; ++a)
    for (std::size_t b = a + 1; b < atoms; ++b) {
      double d2 = 0;
      for (std::size_t k = 0; k < 3; ++k) d2 += (x[3 * a + k] - x[3 * b + k]) * (x[3 * a + k] - x[3 * b + k]);
      if (d2 < 1.3) {
        first.push_back(static_cast<int>(a));
        second.push_back(static_cast<int>(b));
      }
    }
  const std::size_t n = first.size();
  std::vector<double> d0(n, 0.0), sx(n, 0.0), sy(n, 0.0), sz(n, 0.0);
  const cohesive::batch_contact_history<double, 3> h{d0.data(), {sx.data(), sy.data(), sz.data()}};
  const cohesive::batch_atoms<double, 3> view{x.data(), v.data(), w.data(), r.data(), mass.data(),
                                              f.data(), t.data()};
  for (int step = 0; step < 5; ++step) cohesive::batch_evaluate_pairs(c, n, first.data(), second.data(), view, 1e-4, h);
  for (std::size_t k = 0; k < f.size(); ++k) {
    put(name, f[k]);
    put(name, t[k]);
  }
  for (std::size_t p = 0; p < n; ++p) {
    put(name, sx[p]);
    put(name, d0[p]);
  }
}

}  // namespace

int main() {
  const auto jkr = cohesive::jkr_hooke<>::from_quality_factor(2e5, 100, 10, 1);
  const auto hertz = cohesive::dmt_hertz<>::from_quality_factor(1e6, 100, 10, 1);
  const auto hyst = cohesive::dmt_hooke_hysteretic<>::from_quality_factor(2e5, 4e5, 100, 0.94, 1);
  law_path("jkr", jkr, cohesive::jkr_hooke<>::history_type{}, jkr.equilibrium_overlap());
  law_path("hertz", hertz, cohesive::dmt_hertz<>::history_type{}, hertz.equilibrium_overlap());
  law_path("hyst", hyst, cohesive::dmt_hooke_hysteretic<>::history_type{}, 4 * 100 / 2e5);
  using cs = cohesive::cundall_strack<double, 3>;
  using rs = cohesive::rolling_sds<double, 3>;
  using ts = cohesive::twisting_sds<double>;
  contact_path("contact/jkr", cohesive::contact<cohesive::jkr_hooke<>, cs, rs, ts>(
                                  jkr, cs(3e4, 2.0, 0.5), rs(1e3, 0.5, 0.1), ts(10, 0.1, 0.05)));
  contact_path("contact/hyst", cohesive::contact<cohesive::dmt_hooke_hysteretic<>, cs>(
                                   hyst, cs(3e4, 2.0, 0.5)));
  batch_rows("batch/jkr", jkr, jkr.equilibrium_overlap());
  batch_rows("batch/hertz", hertz, hertz.equilibrium_overlap());
  batch_rows("batch/hyst", hyst, 4 * 100 / 2e5);
  pairs_rows("pairs/jkr", jkr);
  pairs_rows("pairs/hyst", hyst);
  return 0;
}
