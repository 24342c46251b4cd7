// Unit tests of cohesive/coarse_graining.hpp (SI 3, SI Eq. 3; docs/analysis.md,
// "Coarse-grained stress"):
//   σ = (1/V) Σ_contacts F_ij ⊗ x_ij + (1/V) Σ_particles m_p (c_p − v)(c_p − v)
// in slab and box bins, with the binning rules of the header (particle centre; a branch split
// among the bins it crosses in proportion to its length inside each; parts outside the grid
// dropped; averages over the frames of a window).
//
// Expected values are analytic, not produced by the accumulator:
//   - a simple cubic lattice of spheres of diameter d, one contact per neighbour pair with force F:
//     σ = F/d² on the diagonal in the bulk (one branch of length d per cell d³), F/(2d²) along the
//     vertical in the end slabs (half of the end branches is outside), zero off the diagonal,
//     solid fraction π/6; under a gravity-like load (contact k carries the weight of the layers
//     above) σ_zz(slab k) = (H − k − ½) mg/d², the hydrostatic weight above the slab's centre;
//   - single branches split by hand (fractions 7/12 and 5/12, 5/13, 3/13 and 5/13, ...);
//   - Σ_bins σ V = Σ_contacts F ⊗ x when every branch lies inside the grid;
//   - kinetic stress of two particles: (m_1 m_2/(m_1 + m_2)) Δc ⊗ Δc / V exactly, and of many
//     particles with Gaussian velocities: the sample statistics (computed here in long double,
//     two passes), which estimate ρ_bulk s_k² δ_kl.
// Tolerances: sums of a few hundred terms of size F d with fractions that sum to 1 up to rounding:
// 1e-12 relative to the scale; the Gaussian checks use 5 standard deviations of the estimator
// (derived next to each check). Allocation: this file replaces the global operator new (and
// enables Eigen's runtime malloc guard) to count heap allocations while accumulating.
#define EIGEN_RUNTIME_NO_MALLOC
#include <cstdio>
#include <cstdlib>
namespace cg_test {
// Eigen's assertions, its malloc guard included, land here: inside the no-allocation test's
// window they are counted (and checked to be none), elsewhere they abort as Eigen's own would.
inline bool counting_eigen_asserts = false;
inline long eigen_assert_failures = 0;
inline void eigen_assertion_failed(const char* expression) {
  if (counting_eigen_asserts) {
    ++eigen_assert_failures;
    return;
  }
  std::fprintf(stderr, "Eigen assertion failed: %s\n", expression);
  std::abort();
}
}  // namespace cg_test
#define eigen_assert(x) ((x) ? static_cast<void>(0) : cg_test::eigen_assertion_failed(#x))

#include <catch2/catch.hpp>
#include <cohesive/coarse_graining.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <functional>
#include <limits>
#include <new>
#include <vector>

#include "flow_support.hpp"
#include "oracles.hpp"
#include "test_helpers.hpp"

// ---- counting allocator (this executable only) ----------------------------------------------
namespace cg_test {
long allocations = 0;  // every operator new of the program, counted; read as differences
}  // namespace cg_test

// AddressSanitizer replaces operator new itself (and reports our free of its allocations as a
// mismatch): under ASan the counting replacement is left out and only Eigen's guard counts.
#if defined(__SANITIZE_ADDRESS__)
#define CG_TEST_COUNTING_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CG_TEST_COUNTING_NEW 0
#endif
#endif
#ifndef CG_TEST_COUNTING_NEW
#define CG_TEST_COUNTING_NEW 1
#endif

#if CG_TEST_COUNTING_NEW
// GCC 12 at -O2 sees the inlined malloc/free pair through these replacements and warns that
// free is called on memory from operator new; the pairing is deliberate (both are ours).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  ++cg_test::allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  ++cg_test::allocations;
  const auto a = static_cast<std::size_t>(alignment);
  const std::size_t rounded = (size + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded == 0 ? a : rounded)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return ::operator new(size, alignment);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif  // CG_TEST_COUNTING_NEW

namespace {

using cg3 = cohesive::coarse_grained_stress<double, 3>;
using cg2 = cohesive::coarse_grained_stress<double, 2>;
using vec3 = cg3::vector;
using mat3 = cg3::matrix;
using vec2 = cg2::vector;
using oracle::real;

constexpr double pi = 3.14159265358979323846;

/// A simple cubic lattice of spheres of diameter d with `axis` as its vertical: columns i, j in
/// [−halo, n + halo) across, layers k in [0, layers) along `axis`; centres at ((i+½)d, (j+½)d,
/// (k+½)d) in (across_1, across_2, axis). Each neighbour pair has one contact; the force on the
/// upper (or +across) particle i from j is along x_i − x_j (repulsive), of magnitude
/// vertical_force(k) between layers k and k+1 and horizontal_force across. With a `base`, a
/// layer k = −1 of glued grains (outside the grid below z = 0, not added as particles) touches
/// layer 0 with vertical_force(−1).
struct lattice {
  double d = 1;
  int n = 4;
  int layers = 6;
  int halo = 2;
  int axis = 2;
  bool base = false;
  double mass = 1;
  std::function<double(int)> vertical_force = [](int) { return 1.0; };
  double horizontal_force = 1;

  vec3 centre(int i, int j, int k) const {
    const auto a = static_cast<Eigen::Index>(static_cast<unsigned>(axis) % 3u);  // (0, 1, 2)
    vec3 x;
    x[a] = (k + 0.5) * d;
    x[(a + 1) % 3] = (i + 0.5) * d;
    x[(a + 2) % 3] = (j + 0.5) * d;
    return x;
  }
  vec3 unit(int direction) const {
    vec3 e = vec3::Zero();
    e[direction] = 1;
    return e;
  }

  template <class Accumulator>
  void add_to(Accumulator& acc) const {
    for (int i = -halo; i < n + halo; ++i)
      for (int j = -halo; j < n + halo; ++j) {
        if (base)
          acc.add_contact(vertical_force(-1) * unit(axis), centre(i, j, 0), centre(i, j, -1));
        for (int k = 0; k < layers; ++k) {
          acc.add_particle(mass, d / 2, centre(i, j, k), vec3::Zero());
          if (k + 1 < layers)
            acc.add_contact(vertical_force(k) * unit(axis), centre(i, j, k + 1), centre(i, j, k));
          if (i + 1 < n + halo)
            acc.add_contact(horizontal_force * unit((axis + 1) % 3), centre(i + 1, j, k),
                            centre(i, j, k));
          if (j + 1 < n + halo)
            acc.add_contact(horizontal_force * unit((axis + 2) % 3), centre(i, j + 1, k),
                            centre(i, j, k));
        }
      }
  }

  /// Slab bins along `axis` covering the n × n columns inside the grid.
  cg3::grid slabs(double lower, double height, int count) const {
    return cg3::slabs(axis, lower, height, count, vec3::Zero(), vec3::Constant(n * d));
  }
};

/// Largest |entry| of a matrix: the scale of the tolerances.
double scale_of(const mat3& m) { return m.cwiseAbs().maxCoeff(); }

#define CHECK_MATRIX_NEAR(actual, expected, tolerance)                                   \
  do {                                                                                   \
    const mat3 a_ = (actual), e_ = (expected);                                           \
    for (int r_ = 0; r_ < 3; ++r_)                                                       \
      for (int c_ = 0; c_ < 3; ++c_) {                                                   \
        INFO("entry (" << r_ << ", " << c_ << ")");                                       \
        COHESIVE_CHECK_NEAR(a_(r_, c_), e_(r_, c_), (tolerance));                        \
      }                                                                                  \
  } while (false)

}  // namespace

// ---- static configurations: contact stress ------------------------------------------------

TEST_CASE("coarse_grained_stress: simple cubic lattice under uniform compression",
          "[coarse_graining]") {
  lattice l;
  l.d = 2;
  l.n = 5;
  l.layers = 6;
  l.axis = GENERATE(0, 1, 2);
  const double force = 3;
  l.vertical_force = [&](int) { return force; };
  l.horizontal_force = force;
  INFO("vertical axis " << l.axis);
  cg3 acc(l.slabs(0, l.d, l.layers));
  REQUIRE(acc.size() == static_cast<std::size_t>(l.layers));
  l.add_to(acc);
  acc.end_frame();

  const double sigma = force / (l.d * l.d);  // F d per cell of volume d³
  const double tol = 1e-12 * sigma;
  const int up = l.axis, a1 = (l.axis + 1) % 3, a2 = (l.axis + 2) % 3;
  for (std::size_t b = 0; b < acc.size(); ++b) {
    INFO("slab " << b);
    const auto r = acc.result(b);
    const bool end = b == 0 || b + 1 == acc.size();
    mat3 expected = mat3::Zero();
    expected(up, up) = end ? sigma / 2 : sigma;  // half of the end branches is outside
    expected(a1, a1) = sigma;                     // across: halo columns complete the rows
    expected(a2, a2) = sigma;
    CHECK_MATRIX_NEAR(r.contact_stress, expected, tol);
    // Off-diagonal entries are exact zeros (axis-aligned forces and branches).
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q)
        if (p != q) CHECK(r.contact_stress(p, q) == 0.0);
    CHECK(r.kinetic_stress == mat3::Zero());
    CHECK_MATRIX_NEAR(r.stress(), expected, tol);
    // Particle-centre rule: n² centres per slab, halo particles outside the grid ignored.
    CHECK(r.particles == static_cast<double>(l.n * l.n));
    COHESIVE_CHECK_NEAR(r.solid_fraction, pi / 6, 1e-14);
    CHECK(r.mean_velocity == vec3::Zero());
    CHECK(r.velocity_rms == 0.0);
    COHESIVE_CHECK_NEAR(r.centre[up], (static_cast<double>(b) + 0.5) * l.d, 1e-14);
    COHESIVE_CHECK_NEAR(r.centre[a1], l.n * l.d / 2, 1e-14);
  }
}

TEST_CASE("coarse_grained_stress: a lattice column under a gravity-like load is hydrostatic",
          "[coarse_graining]") {
  // Every grain weighs mg; the contact between layers k and k+1 carries the weight of the
  // H − 1 − k layers above, the base contact (k = −1) the whole column H mg. Slab k of height d
  // gets half of the branch below its centre and half of the one above:
  //   σ_zz(k) = (F_{k−1} + F_k)/(2 d²) = (2H − 2k − 1) mg/(2 d²) = (H − k − ½) mg/d²,
  // the weight per area above the slab's centre, ρ_bulk g (H d − z) with ρ_bulk = m/d³.
  lattice l;
  l.d = 0.5;
  l.n = 3;
  l.layers = 10;
  l.base = true;
  const double mg = 1.5;
  const int layers = l.layers;
  l.vertical_force = [=](int k) { return (layers - 1 - k) * mg; };
  l.horizontal_force = 0.25;  // a lateral confinement: σ_xx = σ_yy = 0.25/d² everywhere
  cg3 acc(l.slabs(0, l.d, l.layers));
  l.add_to(acc);
  acc.end_frame();
  for (std::size_t b = 0; b < acc.size(); ++b) {
    const auto r = acc.result(b);
    const double k = static_cast<double>(b);
    const double expected = (layers - k - 0.5) * mg / (l.d * l.d);
    INFO("slab " << b);
    COHESIVE_CHECK_NEAR(r.contact_stress(2, 2), expected, 1e-12 * layers * mg / (l.d * l.d));
    // And against the hydrostatic form ρ_bulk g (H d − z) at the slab's centre.
    COHESIVE_CHECK_NEAR(r.contact_stress(2, 2),
                        (l.mass / std::pow(l.d, 3)) * (mg / l.mass) * (layers * l.d - r.centre[2]),
                        1e-12 * layers * mg / (l.d * l.d));
    COHESIVE_CHECK_NEAR(r.contact_stress(0, 0), 0.25 / (l.d * l.d), 1e-12);
    COHESIVE_CHECK_NEAR(r.contact_stress(1, 1), 0.25 / (l.d * l.d), 1e-12);
  }
}

TEST_CASE("coarse_grained_stress: bulk stress of a lattice does not depend on how the slabs "
          "cut it", "[coarse_graining]") {
  // Slabs of any height h from any origin, all between the centres of the bottom and top layers:
  // every height inside is covered by exactly one vertical branch per column, so σ_zz = F/d².
  // Horizontal branches lie at the layers' heights: a slab holding L layer centres has
  // σ_xx = L · n (n d) F / (n d · n d · h) = L F/(d h), and solid fraction L (π/6) d/h.
  oracle::random_source r(0xc0a5);
  for (int trial = 0; trial < 20; ++trial) {
    lattice l;
    l.d = static_cast<double>(r.log_uniform(0.1L, 10));
    l.n = 3;
    l.layers = 14;
    const double force = static_cast<double>(r.log_uniform(0.1L, 10));
    l.vertical_force = [=](int) { return force; };
    l.horizontal_force = force;
    const double lower = static_cast<double>(r.uniform(0.5L, 1.5L)) * l.d;
    const double height = static_cast<double>(r.uniform(0.4L, 2.5L)) * l.d;
    const int count = static_cast<int>(std::floor(((l.layers - 0.5) * l.d - lower) / height));
    REQUIRE(count >= 3);
    cg3 acc(l.slabs(lower, height, count));
    l.add_to(acc);
    acc.end_frame();
    COHESIVE_INFO_VALUE("d", l.d);
    COHESIVE_INFO_VALUE("lower / d", lower / l.d);
    COHESIVE_INFO_VALUE("height / d", height / l.d);
    for (std::size_t b = 0; b < acc.size(); ++b) {
      const double lo = lower + static_cast<double>(b) * height, hi = lo + height;
      int centres = 0;  // layer centres (k + ½) d in [lo, hi)
      for (int k = 0; k < l.layers; ++k)
        if ((k + 0.5) * l.d >= lo && (k + 0.5) * l.d < hi) ++centres;
      INFO("slab " << b << " with " << centres << " layer centres");
      const auto res = acc.result(b);
      const double sigma = force / (l.d * l.d);
      COHESIVE_CHECK_NEAR(res.contact_stress(2, 2), sigma, 1e-12 * sigma);
      COHESIVE_CHECK_NEAR(res.contact_stress(0, 0), centres * force / (l.d * height), 1e-12 * sigma);
      COHESIVE_CHECK_NEAR(res.contact_stress(1, 1), centres * force / (l.d * height), 1e-12 * sigma);
      COHESIVE_CHECK_NEAR(res.solid_fraction, centres * (pi / 6) * l.d / height, 1e-13);
    }
  }
}

TEST_CASE("coarse_grained_stress: a periodic box, boundary contacts added from both sides",
          "[coarse_graining]") {
  // Periodic across x and y with period n d equal to the grid's cross-section. A contact across
  // the periodic boundary passed once, with x_j the image of j, has the part of its branch beyond
  // the boundary outside the grid, and that part is dropped. Passed a second time from the other
  // particle's side (its real position as x_i, the image of the first beside it as x_j, the same
  // force on it), the other part is counted in the bin where it lies: every
  // contact then contributes its whole F ⊗ x once, and σ_xx = σ_yy = F/d² as in the bulk. Passed
  // only once, σ_xx loses half a contact per row: (n − ½)/n F/d².
  const double d = 1.0, force = 2.0, period = 4 * d;
  const int n = 4, layers = 3;
  cg3 both(cg3::slabs(2, 0.0, d, layers, vec3::Zero(), vec3::Constant(period)));
  cg3 once(both.layout());
  const auto centre = [&](int i, int j, int k) {
    return vec3((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < layers; ++k)
        for (int axis = 0; axis < 2; ++axis) {
          const int i2 = axis == 0 ? i + 1 : i, j2 = axis == 1 ? j + 1 : j;
          vec3 f = vec3::Zero();
          f[axis] = force;
          // The force on the (image of the) neighbour at i2, j2 from i, j: repulsive, along +axis.
          const vec3 xi = centre(i2, j2, k), xj = centre(i, j, k);
          const bool crosses = i2 == n || j2 == n;
          for (cg3* acc : {&both, &once}) acc->add_contact(f, xi, xj);
          if (crosses) {
            // The same contact seen from the neighbour's real position (wrapped back into the
            // box), with the image of (i, j) beside it: the same F ⊗ x, the other half inside.
            vec3 wrapped = xi;
            wrapped[axis] -= period;
            vec3 image = xj;
            image[axis] -= period;
            both.add_contact(f, wrapped, image);
          }
        }
  both.end_frame();
  once.end_frame();
  for (std::size_t b = 0; b < both.size(); ++b) {
    INFO("slab " << b);
    COHESIVE_CHECK_NEAR(both.result(b).contact_stress(0, 0), force / (d * d), 1e-13);
    COHESIVE_CHECK_NEAR(both.result(b).contact_stress(1, 1), force / (d * d), 1e-13);
    COHESIVE_CHECK_NEAR(once.result(b).contact_stress(0, 0), (n - 0.5) / n * force / (d * d), 1e-13);
  }
}

// ---- the splitting rule ----------------------------------------------------------------------

TEST_CASE("coarse_grained_stress: a branch is split among bins in proportion to its length",
          "[coarse_graining]") {
  const vec3 f(0.5, -1.0, 2.0);  // any force: the rule is about the branch
  SECTION("a vertical branch across one slab boundary: 0.7/1.2 and 0.5/1.2") {
    cg3 acc(cg3::slabs(2, 0.0, 1.0, 3, vec3::Zero(), vec3::Constant(10)));
    const vec3 xj(5, 5, 0.3), xi(5, 5, 1.5);
    acc.add_contact(f, xi, xj);
    acc.end_frame();
    const mat3 term = f * (xi - xj).transpose();  // V = 10 · 10 · 1 = 100
    CHECK_MATRIX_NEAR(acc.result(0).contact_stress, (7.0 / 12) * term / 100, 1e-15);
    CHECK_MATRIX_NEAR(acc.result(1).contact_stress, (5.0 / 12) * term / 100, 1e-15);
    CHECK(acc.result(2).contact_stress == mat3::Zero());
  }
  SECTION("an oblique branch across three boxes: 5/13, 3/13, 5/13") {
    // From (0.2, 0.5) to (1.5, 1.8) in unit boxes: y = 1 is crossed at t = 0.5/1.3 = 5/13,
    // x = 1 at t = 0.8/1.3 = 8/13.
    cg3 acc(cg3::grid{vec3::Zero(), vec3::Ones(), {2, 2, 1}});
    const vec3 xj(0.2, 0.5, 0.5), xi(1.5, 1.8, 0.5);
    acc.add_contact(f, xi, xj);
    acc.end_frame();
    const mat3 term = f * (xi - xj).transpose();
    const auto at = [&](double x, double y) { return acc.bin_of(vec3(x, y, 0.5)); };
    CHECK_MATRIX_NEAR(acc.result(static_cast<std::size_t>(at(0.5, 0.5))).contact_stress,
                      (5.0 / 13) * term, 1e-14);
    CHECK_MATRIX_NEAR(acc.result(static_cast<std::size_t>(at(0.5, 1.5))).contact_stress,
                      (3.0 / 13) * term, 1e-14);
    CHECK_MATRIX_NEAR(acc.result(static_cast<std::size_t>(at(1.5, 1.5))).contact_stress,
                      (5.0 / 13) * term, 1e-14);
    CHECK(acc.result(static_cast<std::size_t>(at(1.5, 0.5))).contact_stress == mat3::Zero());
  }
  SECTION("a branch through a corner of four boxes: halves in the two it enters") {
    cg3 acc(cg3::grid{vec3::Zero(), vec3::Ones(), {2, 2, 1}});
    const vec3 xj(0.5, 0.5, 0.5), xi(1.5, 1.5, 0.5);
    acc.add_contact(f, xi, xj);
    acc.end_frame();
    const mat3 term = f * (xi - xj).transpose();
    CHECK_MATRIX_NEAR(acc.result(0).contact_stress, 0.5 * term, 1e-15);  // box (0, 0)
    CHECK_MATRIX_NEAR(acc.result(3).contact_stress, 0.5 * term, 1e-15);  // box (1, 1)
    CHECK(acc.result(1).contact_stress == mat3::Zero());
    CHECK(acc.result(2).contact_stress == mat3::Zero());
  }
  SECTION("a branch in 3D through many boxes, against the crossings computed here") {
    // Boxes of size (0.7, 1.1, 0.9), 6 × 5 × 4. The fraction in each box is the length of the
    // segment between consecutive plane crossings, found here by sorting the crossing parameters.
    const vec3 h(0.7, 1.1, 0.9);
    cg3 acc(cg3::grid{vec3::Zero(), h, {6, 5, 4}});
    const vec3 xj(0.1, 0.3, 3.5), xi(4.0, 5.2, 0.2);
    acc.add_contact(f, xi, xj);
    acc.end_frame();
    const vec3 dx = xi - xj;
    std::vector<real> ts{0, 1};
    const int counts[3] = {6, 5, 4};
    for (int k = 0; k < 3; ++k)
      for (int p = 1; p < counts[k]; ++p) {
        const real t = (p * static_cast<real>(h[k]) - static_cast<real>(xj[k])) / static_cast<real>(dx[k]);
        if (t > 0 && t < 1) ts.push_back(t);
      }
    std::sort(ts.begin(), ts.end());
    std::vector<real> fraction(acc.size(), 0);
    for (std::size_t s = 0; s + 1 < ts.size(); ++s) {
      const real mid = (ts[s] + ts[s + 1]) / 2;
      const vec3 x = xj + static_cast<double>(mid) * dx;
      const long b = acc.bin_of(x);
      REQUIRE(b >= 0);
      fraction[static_cast<std::size_t>(b)] += ts[s + 1] - ts[s];
    }
    const mat3 term = f * dx.transpose();
    const double v = h.prod();
    int crossed = 0;
    for (std::size_t b = 0; b < acc.size(); ++b) {
      INFO("box " << b << ", fraction " << static_cast<double>(fraction[b]));
      CHECK_MATRIX_NEAR(acc.result(b).contact_stress, static_cast<double>(fraction[b]) * term / v,
                        1e-13 * scale_of(term) / v);
      if (fraction[b] > 0) ++crossed;
    }
    CHECK(crossed == static_cast<int>(ts.size()) - 1);  // no two crossings coincide here
  }
  SECTION("parts outside the grid are dropped") {
    cg3 acc(cg3::slabs(2, 0.0, 1.0, 2, vec3::Zero(), vec3::Constant(4)));
    const mat3 term = f * vec3(0, 0, 1).transpose();
    // Half below the grid, half inside slab 0.
    acc.add_contact(f, vec3(2, 2, 0.5), vec3(2, 2, -0.5));
    // Above the grid (z in [2.2, 3.2]), beside it (x > 4), and across its whole height from
    // z = −1 to z = 3 (length 4, half of it inside: a quarter in each slab).
    acc.add_contact(f, vec3(2, 2, 3.2), vec3(2, 2, 2.2));
    acc.add_contact(f, vec3(5, 2, 1.5), vec3(5, 2, 0.5));
    acc.add_contact(4 * f, vec3(2, 2, 3), vec3(2, 2, -1));  // (4F) ⊗ (0, 0, 4) = 16 term
    acc.end_frame();
    // Slab volume 4 · 4 · 1 = 16. Slab 0: 0.5 term + (1/4) · 16 term; slab 1: (1/4) · 16 term.
    CHECK_MATRIX_NEAR(acc.result(0).contact_stress, (0.5 + 4.0) * term / 16, 1e-14);
    CHECK_MATRIX_NEAR(acc.result(1).contact_stress, 4.0 * term / 16, 1e-14);
  }
  SECTION("a long branch from far outside: only its inside length counts") {
    // From z = −100 to z = 1.5 (length 101.5) into slabs [0, 1), [1, 2): fractions 1/101.5 and
    // 0.5/101.5 of F ⊗ (0, 0, 101.5), i.e. F ⊗ (0, 0, 1) and F ⊗ (0, 0, 0.5); and the reverse
    // orientation, from inside to far above, the same way.
    cg3 acc(cg3::slabs(2, 0.0, 1.0, 2, vec3::Zero(), vec3::Constant(4)));
    const mat3 term = f * vec3(0, 0, 1).transpose();
    acc.add_contact(f, vec3(2, 2, 1.5), vec3(2, 2, -100));
    acc.add_contact(f, vec3(1, 1, 250.5), vec3(1, 1, 0.5));  // F ⊗ (0, 0, 250): inside 1.5/250
    acc.end_frame();
    CHECK_MATRIX_NEAR(acc.result(0).contact_stress, (1.0 + 0.5) * term / 16, 1e-13);
    CHECK_MATRIX_NEAR(acc.result(1).contact_stress, (0.5 + 1.0) * term / 16, 1e-13);
  }
  SECTION("a branch lying in a bin face belongs to the bin above the face") {
    // Half-open bins [lo, hi): a horizontal branch at z = 1 is in slab 1, at z = 2 (the top of
    // the grid) in none, at z = 0 in slab 0.
    cg3 acc(cg3::slabs(2, 0.0, 1.0, 2, vec3::Zero(), vec3::Constant(4)));
    const vec3 fx(1, 0, 0);
    const mat3 term = fx * vec3(1, 0, 0).transpose();
    acc.add_contact(fx, vec3(2, 2, 1), vec3(1, 2, 1));
    acc.add_contact(fx, vec3(2, 2, 2), vec3(1, 2, 2));
    acc.add_contact(2 * fx, vec3(2, 2, 0), vec3(1, 2, 0));
    acc.end_frame();
    CHECK_MATRIX_NEAR(acc.result(0).contact_stress, 2 * term / 16, 1e-15);
    CHECK_MATRIX_NEAR(acc.result(1).contact_stress, term / 16, 1e-15);
  }
}

TEST_CASE("coarse_grained_stress: sum over bins of sigma V is the sum of F x, and the two "
          "orientations of a contact agree", "[coarse_graining]") {
  oracle::random_source r(0x5a11);
  const vec3 h(0.8, 1.3, 0.6);
  const cg3::grid g{vec3(-1, 2, 0.5), h, {5, 4, 7}};
  cg3 forward(g), backward(g);
  mat3 total = mat3::Zero();
  double scale = 0;
  for (int c = 0; c < 400; ++c) {
    // Both ends strictly inside the grid box; branches up to about three boxes long.
    vec3 xj, xi;
    for (int k = 0; k < 3; ++k) {
      const double lo = g.origin[k], hi = lo + h[k] * g.counts[static_cast<std::size_t>(k)];
      xj[k] = static_cast<double>(r.uniform(static_cast<real>(lo), static_cast<real>(hi)));
      xi[k] = std::min(hi - 1e-9, std::max(lo + 1e-9, xj[k] + static_cast<double>(r.uniform(-2, 2))));
    }
    const vec3 f(static_cast<double>(r.uniform(-1, 1)), static_cast<double>(r.uniform(-1, 1)),
                 static_cast<double>(r.uniform(-1, 1)));
    forward.add_contact(f, xi, xj);
    backward.add_contact(-f, xj, xi);  // the same contact seen from j: (−F) ⊗ (−x)
    total += f * (xi - xj).transpose();
    scale += f.norm() * (xi - xj).norm();
  }
  forward.end_frame();
  backward.end_frame();
  const double v = h.prod();
  mat3 sum_forward = mat3::Zero(), sum_backward = mat3::Zero();
  for (std::size_t b = 0; b < forward.size(); ++b) {
    sum_forward += forward.result(b).contact_stress * v;
    sum_backward += backward.result(b).contact_stress * v;
    CHECK_MATRIX_NEAR(backward.result(b).contact_stress, forward.result(b).contact_stress,
                      1e-13 * scale / v);
  }
  CHECK_MATRIX_NEAR(sum_forward, total, 1e-13 * scale);
  CHECK_MATRIX_NEAR(sum_backward, total, 1e-13 * scale);
}

TEST_CASE("coarse_grained_stress: sign convention, compression positive", "[coarse_graining]") {
  cg3 acc(cg3::grid{vec3::Zero(), vec3::Ones(), {1, 1, 1}});
  // Repulsion: the force on the upper grain points up, away from the lower one.
  acc.add_contact(vec3(0, 0, 2), vec3(0.5, 0.5, 0.75), vec3(0.5, 0.5, 0.25));
  acc.end_frame();
  CHECK(acc.result(0).contact_stress(2, 2) == Approx(2 * 0.5));
  acc.reset();
  // Adhesion (tension): the force on the upper grain points down.
  acc.add_contact(vec3(0, 0, -2), vec3(0.5, 0.5, 0.75), vec3(0.5, 0.5, 0.25));
  acc.end_frame();
  CHECK(acc.result(0).contact_stress(2, 2) == Approx(-2 * 0.5));
}

// ---- kinetic stress, mean velocity, r.m.s. ---------------------------------------------------

TEST_CASE("coarse_grained_stress: kinetic stress of two particles, exactly", "[coarse_graining]") {
  // m_1 = 1, c_1 = (1, 0, 0); m_2 = 3, c_2 = (−1, 2, 0): v = (1·c_1 + 3·c_2)/4 = (−0.5, 1.5, 0);
  // Σ m (c − v)(c − v) = (m_1 m_2/(m_1 + m_2)) Δc Δc^T with Δc = (2, −2, 0), 3/4 · Δc Δc^T =
  // [[3, −3, 0], [−3, 3, 0], 0]; V = 2³ = 8; r.m.s. = sqrt(trace/(M · 3)) = sqrt(6/12).
  cg3 acc(cg3::grid{vec3::Zero(), vec3::Constant(2), {1, 1, 1}});
  acc.add_particle(1, 0.5, vec3(0.5, 0.5, 0.5), vec3(1, 0, 0));
  acc.add_particle(3, 0.5, vec3(1.5, 1.5, 1.5), vec3(-1, 2, 0));
  acc.end_frame();
  const auto r = acc.result(0);
  mat3 expected;
  expected << 3, -3, 0, -3, 3, 0, 0, 0, 0;
  CHECK_MATRIX_NEAR(r.kinetic_stress, expected / 8, 1e-15);
  CHECK(r.contact_stress == mat3::Zero());
  COHESIVE_CHECK_NEAR(r.mean_velocity[0], -0.5, 1e-15);
  COHESIVE_CHECK_NEAR(r.mean_velocity[1], 1.5, 1e-15);
  COHESIVE_CHECK_NEAR(r.mean_velocity[2], 0.0, 1e-15);
  COHESIVE_CHECK_NEAR(r.velocity_rms, std::sqrt(0.5), 1e-15);
  CHECK(r.particles == 2.0);
  COHESIVE_CHECK_NEAR(r.solid_fraction, 2 * (4.0 / 3) * pi * 0.125 / 8, 1e-15);
  // A uniform translation adds nothing to the kinetic stress.
  cg3 moved(acc.layout());
  moved.add_particle(1, 0.5, vec3(0.5, 0.5, 0.5), vec3(1, 0, 0) + vec3(7, -3, 5));
  moved.add_particle(3, 0.5, vec3(1.5, 1.5, 1.5), vec3(-1, 2, 0) + vec3(7, -3, 5));
  moved.end_frame();
  CHECK_MATRIX_NEAR(moved.result(0).kinetic_stress, expected / 8, 1e-13);
  COHESIVE_CHECK_NEAR(moved.result(0).velocity_rms, std::sqrt(0.5), 1e-13);
}

TEST_CASE("coarse_grained_stress: kinetic stress of Gaussian velocities about a mean flow",
          "[coarse_graining]") {
  // N particles of random masses in one box, velocities U + (s_x g_x, s_y g_y, s_z g_z) with g
  // standard normal. Kinetic σ estimates ρ_bulk diag(s²) with ρ_bulk = Σm/V; the mean velocity U;
  // the r.m.s. sqrt((s_x² + s_y² + s_z²)/3). Exactly, σ must equal the mass-weighted sample
  // statistics, computed here in long double by two passes.
  const int count = 20000;
  const vec3 u(2.0, -1.0, 0.5), s(0.5, 0.2, 0.1);
  const vec3 size(10, 8, 6);
  cg3 acc(cg3::grid{vec3::Zero(), size, {1, 1, 1}});
  oracle::random_source r(0x9a55);
  std::vector<real> m(count);
  std::vector<std::array<real, 3>> c(count);
  real total_mass = 0;
  for (int p = 0; p < count; ++p) {
    const auto pp = static_cast<std::size_t>(p);
    m[pp] = oracle::representable<double>(r.uniform(0.5L, 1.5L));
    vec3 x, cv;
    for (int k = 0; k < 3; ++k) {
      x[k] = static_cast<double>(r.uniform(0, static_cast<real>(size[k])));
      cv[k] = u[k] + s[k] * static_cast<double>(flow_support::gaussian(r));
      c[pp][static_cast<std::size_t>(k)] = static_cast<real>(cv[k]);
    }
    acc.add_particle(static_cast<double>(m[pp]), 0.05, x, cv);
    total_mass += m[pp];
  }
  acc.end_frame();
  const auto res = acc.result(0);
  const real v = static_cast<real>(size.prod());
  // Sample statistics.
  std::array<real, 3> mean{0, 0, 0};
  for (int p = 0; p < count; ++p)
    for (std::size_t k = 0; k < 3; ++k) mean[k] += m[static_cast<std::size_t>(p)] * c[static_cast<std::size_t>(p)][k];
  for (real& x : mean) x /= total_mass;
  real sample[3][3] = {};
  for (int p = 0; p < count; ++p)
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t l = 0; l < 3; ++l) {
        const auto pp = static_cast<std::size_t>(p);
        sample[k][l] += m[pp] * (c[pp][k] - mean[k]) * (c[pp][l] - mean[l]);
      }
  const real rho = total_mass / v;
  const real trace = sample[0][0] + sample[1][1] + sample[2][2];
  for (int k = 0; k < 3; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    // Exact: one-pass accumulation in double of |c|² ~ 5 against fluctuations ~ 0.01–0.25:
    // cancellation costs a factor |U|²/s² ≤ 525, over 2e4 terms: 1e-10 relative is ample.
    for (int l = 0; l < 3; ++l)
      COHESIVE_CHECK_NEAR(res.kinetic_stress(k, l), sample[k][static_cast<std::size_t>(l)] / v,
                          1e-10L * rho * static_cast<real>(s[0] * s[0]));
    COHESIVE_CHECK_NEAR(res.mean_velocity[k], mean[kk], 1e-12);
    // Statistical: the mass-weighted mean has standard deviation ≈ s_k/sqrt(N) (the masses'
    // spread, uniform on [0.5, 1.5], raises it by sqrt(<m²>/<m>²) = 1.04); 5 of them.
    COHESIVE_CHECK_NEAR(res.mean_velocity[k], u[k], 5 * 1.04 * s[k] / std::sqrt(count));
    // The variance estimate's standard deviation ≈ sqrt(2 <m²>/<m>² / N) s_k² = 0.0104 s_k²
    // (Gaussian fourth moment 3 s⁴); 5 of them.
    const real sk2 = static_cast<real>(s[k] * s[k]);
    COHESIVE_CHECK_NEAR(res.kinetic_stress(k, k), rho * sk2,
                        5 * std::sqrt(2 * 1.083L / count) * rho * sk2);
    for (int l = k + 1; l < 3; ++l)  // off-diagonal: s_k s_l sqrt(1.083/N)
      COHESIVE_CHECK_NEAR(res.kinetic_stress(k, l), 0.0,
                          5 * std::sqrt(1.083L / count) * rho * static_cast<real>(s[k] * s[l]));
    // Symmetric.
    for (int l = 0; l < 3; ++l) CHECK(res.kinetic_stress(k, l) == res.kinetic_stress(l, k));
  }
  COHESIVE_CHECK_NEAR(res.velocity_rms, std::sqrt(trace / (3 * total_mass)), 1e-12);
  const double rms = std::sqrt((s.squaredNorm()) / 3);
  COHESIVE_CHECK_NEAR(res.velocity_rms, rms, 5 * std::sqrt(1.083 / count) * rms);
  CHECK(res.particles == static_cast<double>(count));
  COHESIVE_CHECK_NEAR(res.solid_fraction, count * (4.0 / 3) * pi * 0.05 * 0.05 * 0.05 / static_cast<double>(v),
                      1e-14);
}

// ---- time averaging, reset, outside the grid -----------------------------------------------

TEST_CASE("coarse_grained_stress: time averaging over the frames of a window",
          "[coarse_graining]") {
  cg3 acc(cg3::grid{vec3::Zero(), vec3::Ones(), {1, 1, 1}});
  CHECK(acc.frames() == 0);
  // Three frames: contact forces 1, 2, 6 along z on a branch of length 0.5 inside; one particle
  // of mass 2 with velocity (1, 0, 0), then (3, 0, 0), then absent (it left the bin).
  const auto contact = [&](double f) {
    acc.add_contact(vec3(0, 0, f), vec3(0.5, 0.5, 0.75), vec3(0.5, 0.5, 0.25));
  };
  contact(1);
  acc.add_particle(2, 0.25, vec3(0.5, 0.5, 0.5), vec3(1, 0, 0));
  acc.end_frame();
  contact(2);
  acc.add_particle(2, 0.25, vec3(0.5, 0.5, 0.5), vec3(3, 0, 0));
  acc.end_frame();
  contact(6);
  acc.end_frame();
  CHECK(acc.frames() == 3);
  const auto r = acc.result(0);
  // Contact stress: (1 + 2 + 6)/3 · 0.5 = 1.5.
  COHESIVE_CHECK_NEAR(r.contact_stress(2, 2), (1 + 2 + 6) / 3.0 * 0.5, 1e-15);
  // Particles: 2 in 3 frames; solid fraction (2/3) · (4/3)π(1/4)³.
  COHESIVE_CHECK_NEAR(r.particles, 2.0 / 3, 1e-15);
  COHESIVE_CHECK_NEAR(r.solid_fraction, (2.0 / 3) * (4.0 / 3) * pi / 64, 1e-15);
  // The window's mean velocity is (2·1 + 2·3)/4 = 2, and the kinetic part is measured against it
  // (the header's rule): Σ m (c − v)² / (V · frames) = (2·1 + 2·1)/3 = 4/3; r.m.s. sqrt(4/(4·3)).
  COHESIVE_CHECK_NEAR(r.mean_velocity[0], 2.0, 1e-15);
  COHESIVE_CHECK_NEAR(r.kinetic_stress(0, 0), 4.0 / 3, 1e-14);
  COHESIVE_CHECK_NEAR(r.velocity_rms, std::sqrt(1.0 / 3), 1e-15);

  // Averaging the same frame k times gives that frame.
  cg3 once(acc.layout()), thrice(acc.layout());
  lattice l;
  l.d = 0.25;
  l.n = 4;
  l.layers = 4;
  l.add_to(once);
  once.end_frame();
  for (int k = 0; k < 3; ++k) {
    l.add_to(thrice);
    thrice.end_frame();
  }
  CHECK_MATRIX_NEAR(thrice.result(0).contact_stress, once.result(0).contact_stress, 1e-13);
  COHESIVE_CHECK_NEAR(thrice.result(0).solid_fraction, once.result(0).solid_fraction, 1e-14);
  COHESIVE_CHECK_NEAR(thrice.result(0).particles, once.result(0).particles, 1e-14);
}

TEST_CASE("coarse_grained_stress: reset clears the window", "[coarse_graining]") {
  const cg3::grid g = cg3::slabs(2, 0.0, 1.0, 3, vec3::Zero(), vec3::Constant(2));
  cg3 acc(g);
  for (std::size_t b = 0; b < acc.size(); ++b) {  // before any frame: zeros
    const auto r = acc.result(b);
    CHECK(r.contact_stress == mat3::Zero());
    CHECK(r.kinetic_stress == mat3::Zero());
    CHECK(r.solid_fraction == 0.0);
    CHECK(r.particles == 0.0);
  }
  lattice l;
  l.n = 2;
  l.layers = 3;
  l.add_to(acc);
  acc.add_particle(1, 0.5, vec3(1, 1, 1.5), vec3(3, 2, 1));
  acc.end_frame();
  acc.end_frame();
  acc.reset();
  CHECK(acc.frames() == 0);
  for (std::size_t b = 0; b < acc.size(); ++b) {
    const auto r = acc.result(b);
    CHECK(r.contact_stress == mat3::Zero());
    CHECK(r.kinetic_stress == mat3::Zero());
    CHECK(r.solid_fraction == 0.0);
    CHECK(r.particles == 0.0);
    CHECK(r.mean_velocity == vec3::Zero());
    CHECK(r.velocity_rms == 0.0);
  }
  // After a reset the accumulator behaves as a new one, to the bit.
  cg3 fresh(g);
  for (cg3* a : {&acc, &fresh}) {
    l.add_to(*a);
    a->add_particle(2, 0.5, vec3(1, 1, 0.5), vec3(-1, 0, 4));
    a->end_frame();
  }
  for (std::size_t b = 0; b < acc.size(); ++b) {
    CHECK(acc.result(b).contact_stress == fresh.result(b).contact_stress);
    CHECK(acc.result(b).kinetic_stress == fresh.result(b).kinetic_stress);
    CHECK(acc.result(b).mean_velocity == fresh.result(b).mean_velocity);
    CHECK(acc.result(b).solid_fraction == fresh.result(b).solid_fraction);
  }
}

TEST_CASE("coarse_grained_stress: particles and branches outside the grid are ignored",
          "[coarse_graining]") {
  const cg3::grid g{vec3(1, 2, 3), vec3(0.5, 0.5, 0.5), {2, 3, 4}};  // [1,2) × [2,3.5) × [3,5)
  cg3 acc(g);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const vec3 outside[] = {vec3(0.99, 2.5, 4), vec3(2.0, 2.5, 4),  // x below, x at the top face
                          vec3(1.5, 1.99, 4), vec3(1.5, 3.5, 4),  // y
                          vec3(1.5, 2.5, 2.99), vec3(1.5, 2.5, 5.0),  // z
                          vec3(nan, 2.5, 4), vec3(-1e300, 1e300, 4)};
  for (const vec3& x : outside) {
    INFO("x = " << x.transpose());
    CHECK(acc.bin_of(x) == -1);
    acc.add_particle(1, 0.1, x, vec3(1, 1, 1));
    // A branch from there to a point further out along x: entirely outside.
    acc.add_contact(vec3(1, 1, 1), x + vec3(x[0] < 1.5 ? -0.5 : 0.5, 0, 0), x);
  }
  acc.end_frame();
  for (std::size_t b = 0; b < acc.size(); ++b) {
    const auto r = acc.result(b);
    CHECK(r.particles == 0.0);
    CHECK(r.solid_fraction == 0.0);
    CHECK(r.contact_stress == mat3::Zero());
    CHECK(r.kinetic_stress == mat3::Zero());
  }
  // The lower faces are inside: (1, 2, 3) is in box 0.
  CHECK(acc.bin_of(vec3(1, 2, 3)) == 0);
  acc.reset();
  acc.add_particle(1, 0.1, vec3(1, 2, 3), vec3::Zero());
  acc.end_frame();
  CHECK(acc.result(0).particles == 1.0);
}

TEST_CASE("coarse_grained_stress: layout, flat index and bin centres", "[coarse_graining]") {
  const cg3::grid g{vec3(-1, 0, 2), vec3(0.5, 2, 1), {3, 2, 4}};
  cg3 acc(g);
  CHECK(acc.size() == 24u);
  CHECK(acc.layout().counts == g.counts);
  // x fastest, then y, then z.
  CHECK(acc.bin_of(vec3(-0.9, 0.1, 2.1)) == 0);
  CHECK(acc.bin_of(vec3(-0.4, 0.1, 2.1)) == 1);
  CHECK(acc.bin_of(vec3(-0.9, 2.1, 2.1)) == 3);
  CHECK(acc.bin_of(vec3(-0.9, 0.1, 3.1)) == 6);
  CHECK(acc.bin_of(vec3(0.4, 3.9, 5.9)) == 23);
  for (std::size_t b = 0; b < acc.size(); ++b) {
    const vec3 c = acc.result(b).centre;
    CHECK(acc.bin_of(c) == static_cast<long>(b));
    const auto ix = static_cast<double>(b % 3), iy = static_cast<double>((b / 3) % 2),
               iz = static_cast<double>(b / 6);
    COHESIVE_CHECK_NEAR(c[0], -1 + (ix + 0.5) * 0.5, 1e-15);
    COHESIVE_CHECK_NEAR(c[1], 0 + (iy + 0.5) * 2, 1e-15);
    COHESIVE_CHECK_NEAR(c[2], 2 + (iz + 0.5) * 1, 1e-15);
  }
  // slabs(): n cells along the axis, one across, the cross-section as given.
  const cg3::grid s = cg3::slabs(1, -3.0, 0.25, 8, vec3(1, 99, 2), vec3(20, 99, 20));
  CHECK(s.counts == cg3::index{1, 8, 1});
  CHECK(s.origin == vec3(1, -3, 2));
  CHECK(s.cell_size == vec3(20, 0.25, 20));
}

TEST_CASE("coarse_grained_stress: invalid grids are rejected, naming the field",
          "[coarse_graining][validation]") {
  const char* f = "coarse_grained_stress";
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double bad : {0.0, -1.0, nan, inf}) {
    flow_support::expect_rejection(
        [&] { return cg3(cg3::grid{vec3::Zero(), vec3(1, bad, 1), {1, 1, 1}}).size(); }, f,
        "cell_size");
    flow_support::expect_rejection(
        [&] { return cg2(cg2::grid{vec2::Zero(), vec2(bad, 1), {1, 1}}).size(); }, f, "cell_size");
  }
  for (const int bad : {0, -2}) {
    flow_support::expect_rejection(
        [&] { return cg3(cg3::grid{vec3::Zero(), vec3::Ones(), {1, 1, bad}}).size(); }, f,
        "counts");
    flow_support::expect_rejection(
        [&] { return cg3(cg3::slabs(2, 0.0, 1.0, bad, vec3::Zero(), vec3::Ones())).size(); }, f,
        "counts");
  }
  for (const double bad : {nan, inf, -inf})
    flow_support::expect_rejection(
        [&] { return cg3(cg3::grid{vec3(0, 0, bad), vec3::Ones(), {1, 1, 1}}).size(); }, f,
        "origin");
  flow_support::expect_rejection(
      [&] { return cg3(cg3::slabs(2, 0.0, -1.0, 4, vec3::Zero(), vec3::Ones())).size(); }, f,
      "cell_size");
}

// ---- 2D ------------------------------------------------------------------------------------

TEST_CASE("coarse_grained_stress<2>: square lattice of disks, kinetic stress",
          "[coarse_graining]") {
  // Disks of diameter d on a square lattice of spacing d, force F per contact: σ = F d / d² =
  // F/d on the diagonal in the bulk, F/(2d) along y in the end slabs, solid fraction π/4.
  const double d = 1.5, force = 2.0;
  const int n = 4, layers = 5, halo = 2;
  cg2 acc(cg2::slabs(1, 0.0, d, layers, vec2::Zero(), vec2::Constant(n * d)));
  const auto centre = [&](int i, int k) { return vec2((i + 0.5) * d, (k + 0.5) * d); };
  for (int i = -halo; i < n + halo; ++i)
    for (int k = 0; k < layers; ++k) {
      acc.add_particle(1, d / 2, centre(i, k), vec2::Zero());
      if (k + 1 < layers) acc.add_contact(vec2(0, force), centre(i, k + 1), centre(i, k));
      if (i + 1 < n + halo) acc.add_contact(vec2(force, 0), centre(i + 1, k), centre(i, k));
    }
  acc.end_frame();
  for (std::size_t b = 0; b < acc.size(); ++b) {
    INFO("slab " << b);
    const auto r = acc.result(b);
    const bool end = b == 0 || b + 1 == acc.size();
    COHESIVE_CHECK_NEAR(r.contact_stress(0, 0), force / d, 1e-13);
    COHESIVE_CHECK_NEAR(r.contact_stress(1, 1), end ? force / (2 * d) : force / d, 1e-13);
    CHECK(r.contact_stress(0, 1) == 0.0);
    CHECK(r.contact_stress(1, 0) == 0.0);
    COHESIVE_CHECK_NEAR(r.solid_fraction, pi / 4, 1e-14);
    CHECK(r.particles == static_cast<double>(n));
  }
  // Kinetic: m_1 = 2, c_1 = (1, 1); m_2 = 2, c_2 = (−1, 3): Δc = (2, −2), reduced mass 1;
  // Σ m (c − v)(c − v) = [[4, −4], [−4, 4]]; V = 1.5 · 6 = 9; r.m.s. sqrt(8/(4·2)) = 1.
  cg2 kin(cg2::grid{vec2::Zero(), vec2(1.5, 6), {1, 1}});
  kin.add_particle(2, 0.1, vec2(0.5, 1), vec2(1, 1));
  kin.add_particle(2, 0.1, vec2(1, 5), vec2(-1, 3));
  kin.end_frame();
  const auto r = kin.result(0);
  COHESIVE_CHECK_NEAR(r.kinetic_stress(0, 0), 4.0 / 9, 1e-15);
  COHESIVE_CHECK_NEAR(r.kinetic_stress(0, 1), -4.0 / 9, 1e-15);
  COHESIVE_CHECK_NEAR(r.kinetic_stress(1, 1), 4.0 / 9, 1e-15);
  COHESIVE_CHECK_NEAR(r.mean_velocity[0], 0.0, 1e-15);
  COHESIVE_CHECK_NEAR(r.mean_velocity[1], 2.0, 1e-15);
  COHESIVE_CHECK_NEAR(r.velocity_rms, 1.0, 1e-15);
  COHESIVE_CHECK_NEAR(r.solid_fraction, 2 * pi * 0.01 / 9, 1e-15);
  // An oblique 2D branch: from (0.2, 0.5) to (1.5, 1.8) in unit squares, 5/13, 3/13, 5/13.
  cg2 split(cg2::grid{vec2::Zero(), vec2::Ones(), {2, 2}});
  split.add_contact(vec2(1, 0), vec2(1.5, 1.8), vec2(0.2, 0.5));
  split.end_frame();
  COHESIVE_CHECK_NEAR(split.result(0).contact_stress(0, 0), 5.0 / 13 * 1.3, 1e-14);
  COHESIVE_CHECK_NEAR(split.result(2).contact_stress(0, 0), 3.0 / 13 * 1.3, 1e-14);  // (0, 1)
  COHESIVE_CHECK_NEAR(split.result(3).contact_stress(0, 0), 5.0 / 13 * 1.3, 1e-14);
  CHECK(split.result(1).contact_stress == cg2::matrix::Zero());
}

// ---- no allocation while accumulating -------------------------------------------------------

TEST_CASE("coarse_grained_stress: no heap allocation after construction", "[coarse_graining]") {
  // Counted by this file's global operator new; Eigen's own allocations (none are expected: the
  // header uses fixed-size types) by EIGEN_RUNTIME_NO_MALLOC, whose guard reports here.
  const long eigen_before = cg_test::eigen_assert_failures;
  const long before_construction = cg_test::allocations;
  cg3 acc(cg3::slabs(2, 0.0, 1.0, 40, vec3::Zero(), vec3::Constant(20)));
  cg2 acc2(cg2::slabs(1, 0.0, 1.0, 40, vec2::Zero(), vec2::Constant(20)));
  const long constructed = cg_test::allocations;
#if CG_TEST_COUNTING_NEW
  CHECK(constructed > before_construction);  // the counter works: the bins were allocated once
#else
  (void)before_construction;
  (void)constructed;
#endif
  oracle::random_source r(0xa110c);
  // Inputs prepared before the counted section.
  std::vector<vec3> x(1000), c(1000);
  for (std::size_t p = 0; p < x.size(); ++p) {
    x[p] = vec3(static_cast<double>(r.uniform(-1, 21)), static_cast<double>(r.uniform(-1, 21)),
                static_cast<double>(r.uniform(-1, 41)));
    c[p] = vec3(static_cast<double>(r.uniform(-1, 1)), static_cast<double>(r.uniform(-1, 1)),
                static_cast<double>(r.uniform(-1, 1)));
  }
  double checksum = 0;
  const long start = cg_test::allocations;
  cg_test::counting_eigen_asserts = true;
  Eigen::internal::set_is_malloc_allowed(false);
  for (int frame = 0; frame < 3; ++frame) {
    for (std::size_t p = 0; p < x.size(); ++p) {
      acc.add_particle(1, 0.5, x[p], c[p]);
      acc.add_contact(c[p], x[p], x[(p + 1) % x.size()]);  // long branches through many slabs
      acc2.add_particle(1, 0.5, vec2(x[p][0], x[p][2]), vec2(c[p][0], c[p][2]));
      acc2.add_contact(vec2(c[p][0], c[p][1]), vec2(x[p][0], x[p][2]),
                       vec2(x[(p + 1) % x.size()][0], x[(p + 1) % x.size()][2]));
    }
    acc.end_frame();
    acc2.end_frame();
    for (std::size_t b = 0; b < acc.size(); ++b) checksum += acc.result(b).stress().trace();
    for (std::size_t b = 0; b < acc2.size(); ++b) checksum += acc2.result(b).stress().trace();
  }
  acc.reset();
  acc2.reset();
  Eigen::internal::set_is_malloc_allowed(true);
  cg_test::counting_eigen_asserts = false;
  const long during = cg_test::allocations - start;
#if CG_TEST_COUNTING_NEW
  CHECK(during == 0);
#else
  (void)during;
#endif
  CHECK(cg_test::eigen_assert_failures == eigen_before);
  CHECK(std::isfinite(checksum));
}

// ---- float -----------------------------------------------------------------------------------

TEST_CASE("coarse_grained_stress<float>: the lattice stress in single precision",
          "[coarse_graining]") {
  // The same square lattice as the 2D test above, in float: σ = F/d, tolerance a few ε_float of
  // F/d (sums of ~10 terms per bin).
  using cgf = cohesive::coarse_grained_stress<float, 2>;
  using vf = cgf::vector;
  const float d = 0.5f, force = 3.0f;
  const int n = 4, layers = 4, halo = 1;
  cgf acc(cgf::slabs(1, 0.0f, d, layers, vf::Zero(), vf::Constant(static_cast<float>(n) * d)));
  const auto centre = [&](int i, int k) {
    return vf((static_cast<float>(i) + 0.5f) * d, (static_cast<float>(k) + 0.5f) * d);
  };
  for (int i = -halo; i < n + halo; ++i)
    for (int k = 0; k < layers; ++k) {
      acc.add_particle(1.0f, d / 2, centre(i, k), vf(0.5f, 0.0f));
      if (k + 1 < layers) acc.add_contact(vf(0.0f, force), centre(i, k + 1), centre(i, k));
      if (i + 1 < n + halo) acc.add_contact(vf(force, 0.0f), centre(i + 1, k), centre(i, k));
    }
  acc.end_frame();
  const real tol = 16 * oracle::eps<float>() * static_cast<real>(force / d);
  for (std::size_t b = 1; b + 1 < acc.size(); ++b) {
    const auto r = acc.result(b);
    COHESIVE_CHECK_NEAR(r.contact_stress(0, 0), force / d, tol);
    COHESIVE_CHECK_NEAR(r.contact_stress(1, 1), force / d, tol);
    COHESIVE_CHECK_NEAR(r.solid_fraction, pi / 4, 16 * oracle::eps<float>());
    COHESIVE_CHECK_NEAR(r.mean_velocity[0], 0.5, 4 * oracle::eps<float>());
    COHESIVE_CHECK_NEAR(r.kinetic_stress(0, 0), 0.0, 16 * oracle::eps<float>());
  }
}

TEST_CASE("coarse_grained_stress::slabs: the axis is validated and named", "[coarse_graining]") {
  for (int axis : {-1, 3}) {
    INFO("axis " << axis);
    CHECK_THROWS_WITH(cg3::slabs(axis, 0.0, 1.0, 2, cg3::vector::Zero(), cg3::vector::Ones()),
                      Catch::Contains("axis"));
  }
  CHECK_THROWS_AS(cg2::slabs(2, 0.0, 1.0, 2, cg2::vector::Zero(), cg2::vector::Ones()),
                  cohesive::invalid_parameter);
  CHECK_NOTHROW(cg2::slabs(1, 0.0, 1.0, 2, cg2::vector::Zero(), cg2::vector::Ones()));
}
