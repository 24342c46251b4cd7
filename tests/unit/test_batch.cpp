// batch_force (batch.hpp) against each law's scalar `force`, float and double: random contacts
// over several steps (the hysteretic history included), contacts out of reach and NaN, and the
// exact square root at subnormal and infinite overlaps. Tolerances: a few eps of the sum of the
// magnitudes of the terms (the compiler may contract the scalar code into FMAs differently from
// the packet code: at most one rounding of each product apart).
#include <cohesive/batch.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

namespace {

template <class S>
struct inputs {
  std::vector<S> overlap, rate, mass;
};

/// n contacts: overlaps uniform in (−0.2, 1.8) δ_scale (a tenth out of contact), rates in
/// ±rate_scale, masses in [0.25, 0.5]; an odd n exercises the scalar tail.
template <class S>
inputs<S> random_inputs(std::size_t n, double overlap_scale, double rate_scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  inputs<S> in;
  for (std::size_t i = 0; i < n; ++i) {
    in.overlap.push_back(static_cast<S>(overlap_scale * (2.0 * u(rng) - 0.2)));
    in.rate.push_back(static_cast<S>(rate_scale * (2.0 * u(rng) - 1.0)));
    in.mass.push_back(static_cast<S>(0.25 + 0.25 * u(rng)));
  }
  return in;
}

template <class S>
S eps() {
  return std::numeric_limits<S>::epsilon();
}

}  // namespace

TEMPLATE_TEST_CASE("batch_force of the stateless laws equals the scalar force", "[batch]", float,
                   double) {
  using S = TestType;
  std::mt19937 rng(20261214u);
  const cohesive::jkr_hooke<S> jkr(S(2e5), S(100), S(3));
  const cohesive::dmt_hertz<S> hertz(S(1e6), S(50), S(3));
  const std::size_t n = 1027;
  {
    const auto in = random_inputs<S>(n, double(jkr.equilibrium_overlap()), 1.0, rng);
    std::vector<S> out(n);
    cohesive::batch_force(jkr, n, in.overlap.data(), in.rate.data(), in.mass.data(), out.data());
    for (std::size_t i = 0; i < n; ++i) {
      const S d = in.overlap[i];
      const S scale = jkr.stiffness() * std::fabs(d) +
                      S(2) * std::sqrt(jkr.adhesion() * jkr.stiffness() * std::fabs(d)) +
                      std::fabs(in.mass[i] * jkr.damping() * in.rate[i]);
      INFO("JKR contact " << i << ", δ = " << d);
      if (!(d > S(0))) CHECK(out[i] == S(0));
      CHECK(std::fabs(out[i] - jkr.force(d, in.rate[i], in.mass[i])) <= S(8) * eps<S>() * scale);
    }
  }
  {
    const auto in = random_inputs<S>(n, double(hertz.equilibrium_overlap()), 1.0, rng);
    std::vector<S> out(n);
    cohesive::batch_force(hertz, n, in.overlap.data(), in.rate.data(), in.mass.data(), out.data());
    for (std::size_t i = 0; i < n; ++i) {
      const S d = in.overlap[i];
      const S s = std::sqrt(std::fabs(d));
      const S scale = hertz.stiffness() * std::fabs(d) * s + hertz.adhesion() +
                      s * std::fabs(in.mass[i] * hertz.damping() * in.rate[i]);
      INFO("Hertz contact " << i << ", δ = " << d);
      if (!(d > S(0))) CHECK(out[i] == S(0));
      CHECK(std::fabs(out[i] - hertz.force(d, in.rate[i], in.mass[i])) <= S(8) * eps<S>() * scale);
    }
  }
}

TEMPLATE_TEST_CASE("batch_force of the hysteretic law follows the scalar history over many steps",
                   "[batch]", float, double) {
  using S = TestType;
  std::mt19937 rng(7u);
  const cohesive::dmt_hooke_hysteretic<S> law(S(2e5), S(4e5), S(100), S(3));
  const std::size_t n = 515;
  std::vector<S> d0_batch(n, S(0)), out(n);
  std::vector<typename cohesive::dmt_hooke_hysteretic<S>::history_type> h(n);
  // Overlaps up to 4 N_c/k_n visit all three lines; 30 steps of independent overlaps move δ_0
  // up and down the loading and adhesive lines.
  const double reach = 4.0 * double(law.adhesion() / law.loading_stiffness());
  for (int step = 0; step < 30; ++step) {
    const auto in = random_inputs<S>(n, reach, 1.0, rng);
    cohesive::batch_force(law, n, in.overlap.data(), in.rate.data(), in.mass.data(),
                          d0_batch.data(), out.data());
    for (std::size_t i = 0; i < n; ++i) {
      const S d = in.overlap[i];
      const S expected = law.force(d, in.rate[i], in.mass[i], h[i]);
      const S scale = law.unloading_stiffness() * (std::fabs(d) + std::fabs(h[i].unloading_offset)) +
                      law.adhesion() + std::fabs(in.mass[i] * law.damping() * in.rate[i]);
      INFO("step " << step << ", contact " << i << ", δ = " << d);
      CHECK(std::fabs(out[i] - expected) <= S(8) * eps<S>() * scale);
      CHECK(std::fabs(d0_batch[i] - h[i].unloading_offset) <=
            S(8) * eps<S>() * (std::fabs(d) + law.adhesion() / law.unloading_stiffness()));
      if (!(d > S(0))) {
        CHECK(out[i] == S(0));
        CHECK(d0_batch[i] == S(0));
      }
      d0_batch[i] = h[i].unloading_offset;  // keep the two histories identical from step to step
    }
  }
}

TEMPLATE_TEST_CASE("batch_force: NaN and out-of-reach overlaps give 0 and a fresh history",
                   "[batch]", float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const cohesive::jkr_hooke<S> jkr(S(1), S(1), S(1));
  const cohesive::dmt_hertz<S> hertz(S(1), S(1), S(1));
  const cohesive::dmt_hooke_hysteretic<S> hyst(S(1), S(2), S(1), S(1));
  // 17 lanes: every packet width and a tail; out-of-contact in every position.
  std::vector<S> d(17), v(17, nan), m(17, nan), f(17, nan), d0(17, S(0.5));
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = i % 3 == 0 ? nan : (i % 3 == 1 ? S(0) : -S(i));
  cohesive::batch_force(jkr, d.size(), d.data(), v.data(), m.data(), f.data());
  for (S x : f) CHECK(x == S(0));
  std::fill(f.begin(), f.end(), nan);
  cohesive::batch_force(hertz, d.size(), d.data(), v.data(), m.data(), f.data());
  for (S x : f) CHECK(x == S(0));
  std::fill(f.begin(), f.end(), nan);
  cohesive::batch_force(hyst, d.size(), d.data(), v.data(), m.data(), d0.data(), f.data());
  for (std::size_t i = 0; i < d.size(); ++i) {
    CHECK(f[i] == S(0));
    CHECK(d0[i] == S(0));
  }
}

TEMPLATE_TEST_CASE("batch_force takes exact square roots: subnormal, huge and infinite overlaps",
                   "[batch]", float, double) {
  using S = TestType;
  const S inf = std::numeric_limits<S>::infinity();
  const S tiny = std::numeric_limits<S>::denorm_min();
  const S small = std::numeric_limits<S>::min();
  const cohesive::jkr_hooke<S> jkr(S(1), S(1), S(0));
  const cohesive::dmt_hertz<S> hertz(S(1), S(0), S(0));
  // Each value in every lane position of the widest packet (16 floats), tail included.
  const S special[] = {tiny, S(1000) * tiny, small, S(0.5) * small, inf, S(2),
                       std::numeric_limits<S>::max()};
  std::vector<S> d, zero;
  for (int copy = 0; copy < 19; ++copy)
    for (S x : special) d.push_back(x);
  zero.assign(d.size(), S(0));
  std::vector<S> f(d.size());
  const std::vector<S> mass(d.size(), S(1));
  cohesive::batch_force(hertz, d.size(), d.data(), zero.data(), mass.data(), f.data());
  for (std::size_t i = 0; i < d.size(); ++i) {
    // N = sqrt(δ) k δ − 0: the square root is exact, so N is the scalar value to the last bit
    // (NaN never; +inf at +inf and at max).
    INFO("δ = " << d[i] << ": batch " << f[i] << ", scalar " << hertz.force(d[i], S(0), S(1)));
    CHECK(f[i] == hertz.force(d[i], S(0), S(1)));
  }
  cohesive::batch_force(jkr, d.size(), d.data(), zero.data(), mass.data(), f.data());
  for (std::size_t i = 0; i < d.size(); ++i) {
    // N_c = 0: N = sqrt(δ) (k sqrt(δ) − 0) = sqrt(δ)², exact at every argument (no FMA: one
    // product of two identical roots).
    INFO("δ = " << d[i] << ": batch " << f[i] << ", scalar " << jkr.force(d[i], S(0), S(1)));
    CHECK(f[i] == jkr.force(d[i], S(0), S(1)));
    CHECK(!std::isnan(f[i]));
  }
}
