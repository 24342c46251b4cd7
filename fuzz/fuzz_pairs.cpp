// fuzz/fuzz_pairs.cpp: batch_evaluate_pairs (batch.hpp), a host's pair loop in SIMD lanes, on
// arbitrary scenes.
//
// Input bytes → a law (as fuzz_normal_laws), a Cundall–Strack slider or a Hertz–Mindlin one
// (k_t = 8G*a, both unloading rules, the stored radius as an array), 3D or 2D, float or double;
// 1 … 24 atoms whose positions, velocities, spins, radii and masses are either tame (a jiggled
// row of touching spheres) or anything at all (raw bit patterns, ±inf, NaN, huge, zero,
// negative); 0 … 200 pairs of arbitrary atoms (self pairs, repeats, any order: every block,
// packet and tail shape); histories fresh or arbitrary. All arrays, the index arrays included,
// are heap blocks of exactly their length (AddressSanitizer reports any access past them).
// Checked, besides the sanitizers: a pair that the scalar make_geometry puts out of contact (δ
// NaN, or δ ≤ 0 and not within rounding of 0) leaves exactly a fresh history; a pair of a
// scene whose every input is finite never leaves a NaN spring where the scalar loop's is finite
// and small (|ξ| k_t below the square root of the largest value: batch_evaluate compares squared
// norms, the documented limit of docs/robustness.md).
#include <cohesive/pairs.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include "fuzz_laws.hpp"
#include "fuzz_support.hpp"
#include "robustness_checks.hpp"

namespace {

using fuzz::block;
using fuzz::byte_source;
using fuzz::ld;
using fuzz::L;
using fuzz::to;

template <class T>
bool finite(T x) {
  return x - x == T(0);
}

/// The tangential part: Cundall–Strack with k_t = kt, or Mindlin with G* = kt (k_t = 8G*a).
template <class T, int Dim, bool Mindlin>
using slider_t = std::conditional_t<Mindlin, cohesive::mindlin<T, Dim>, cohesive::cundall_strack<T, Dim>>;

template <class T, int Dim, bool Mindlin>
slider_t<T, Dim, Mindlin> make_slider(byte_source& in, T kt, T gt, T mu) {
  if constexpr (Mindlin) {
    typename cohesive::mindlin<T, Dim>::params p{};
    p.shear_modulus = kt;
    p.damping = gt;
    p.friction = mu;
    p.damping_per_radius = in.flag() ? fuzz::nonnegative<T>(in, -3, 6) : T(0);
    p.unloading = in.flag() ? cohesive::mindlin_unloading::rescale : cohesive::mindlin_unloading::keep;
    return cohesive::mindlin<T, Dim>(p);
  } else {
    (void)in;
    return cohesive::cundall_strack<T, Dim>(kt, gt, mu, cohesive::coulomb_limit::thornton);
  }
}

template <class Law, int Dim, bool Mindlin = false>
void run(byte_source& in) {
  using T = typename Law::scalar_type;
  constexpr std::size_t D = Dim, A = Dim == 3 ? 3 : 1;
  const std::optional<Law> made = fuzz::make_law(in, fuzz::tag<Law>{});
  if (!made) return;
  const Law& law = *made;
  const ld scale = robustness::overlap_scale(law);
  const T kt = fuzz::positive<T>(in, -3, 6), gt = fuzz::nonnegative<T>(in, -3, 3);
  const T mu = to<T>(in.unit() * 1.5L);
  using Slider = slider_t<T, Dim, Mindlin>;
  const Slider slider = make_slider<T, Dim, Mindlin>(in, kt, gt, mu);
  const cohesive::contact<Law, Slider> c(law, slider);
  const T dt = to<T>(in.log_uniform(-7, -2));

  const std::size_t atoms = 1 + in.below(24), n = in.below(201);
  const bool wild = in.below(3) == 0;
  auto x = block<T>(D * atoms), v = block<T>(D * atoms), w = block<T>(A * atoms);
  auto radius = block<T>(atoms), mass = block<T>(atoms);
  auto force = block<T>(D * atoms), torque = block<T>(A * atoms);
  // Tame: a row of spheres of radius ~1, neighbours overlapping by scale (1 − 1.5 u), u uniform
  // (in contact when the input runs dry, u = 0; out of contact by up to scale/2), velocities and
  // spins of a hundred overlaps per unit time. Wild: any field, one time in four.
  ld along = 0.0L, previous = 0.0L;
  for (std::size_t a = 0; a < atoms; ++a) {
    const ld r = 0.9L + 0.2L * in.unit();
    if (a > 0) along += previous + r - scale * (1.0L - 1.5L * in.unit());
    previous = r;
    radius[a] = wild && in.below(4) == 0 ? fuzz::anything<T>(in, 1) : to<T>(r);
    for (std::size_t k = 0; k < D; ++k) {
      const ld tame = k == 0 ? along : scale * (in.unit() - 0.5L);
      x[D * a + k] = wild && in.below(4) == 0 ? fuzz::anything<T>(in, 1) : to<T>(tame);
      v[D * a + k] = wild && in.below(4) == 0 ? fuzz::anything<T>(in, 1)
                                              : to<T>(scale * 1e2L * (in.unit() - 0.5L));
    }
    for (std::size_t k = 0; k < A; ++k)
      w[A * a + k] = wild && in.below(4) == 0 ? fuzz::anything<T>(in, 1)
                                              : to<T>(scale * 1e2L * (in.unit() - 0.5L));
    mass[a] = wild && in.below(4) == 0 ? fuzz::anything<T>(in, 1) : fuzz::positive<T>(in, -3, 3);
  }
  auto first = block<int>(n), second = block<int>(n);
  for (std::size_t p = 0; p < n; ++p) {
    first[p] = static_cast<int>(in.below(static_cast<unsigned>(atoms)));
    // mostly neighbours in the row (touching when tame), sometimes any atom, itself included
    const unsigned next = static_cast<unsigned>(first[p]) + 1u;
    second[p] = static_cast<int>(in.below(4) == 0 || next >= atoms
                                     ? in.below(static_cast<unsigned>(atoms)) : next);
  }
  auto spring = block<T>(D * n), offset = block<T>(n), stored_radius = block<T>(n);
  const bool arbitrary_history = in.below(4) == 0;
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t k = 0; k < D; ++k)
      spring[k * n + p] = arbitrary_history ? fuzz::anything<T>(in, scale) : T(0);
    offset[p] = arbitrary_history ? fuzz::anything<T>(in, scale) : T(0);
    stored_radius[p] = arbitrary_history && Mindlin ? fuzz::anything<T>(in, 1) : T(0);
  }
  cohesive::batch_contact_history<T, Dim> h{};
  h.normal_history = offset.get();
  for (std::size_t k = 0; k < D; ++k) h.spring[k] = spring.get() + k * n;
  if (Mindlin) h.contact_radius = stored_radius.get();
  // The scalar loop's histories, from the same start, for the checks.
  using C = cohesive::contact<Law, Slider>;
  using H = typename C::history_type;
  std::vector<H> scalar(n);
  for (std::size_t p = 0; p < n; ++p) {
    typename Slider::history_type spring_scratch{};
    auto& sp = scalar[p].H::tangential_slot::ref(spring_scratch);
    for (std::size_t k = 0; k < D; ++k) sp.spring[k] = spring[k * n + p];
    if constexpr (Mindlin) sp.radius = stored_radius[p];
    typename Law::history_type normal_scratch{};
    auto& hn = scalar[p].H::normal_slot::ref(normal_scratch);
    if constexpr (!std::is_empty<typename Law::history_type>::value) hn.unloading_offset = offset[p];
    (void)hn;
  }
  const cohesive::batch_atoms<T, Dim> view{x.get(),    v.get(),     w.get(),     radius.get(),
                                           mass.get(), force.get(), torque.get()};
  cohesive::batch_evaluate_pairs(c, n, first.get(), second.get(), view, dt, h);

  robustness::verdict verdict;
  verdict.set_context(robustness::describe(law));
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t i = static_cast<std::size_t>(first[p]), j = static_cast<std::size_t>(second[p]);
    const auto g = cohesive::make_geometry<Dim>(&x[D * i], &x[D * j], &v[D * i], &v[D * j],
                                                &w[A * i], &w[A * j], radius[i], radius[j],
                                                mass[i], mass[j]);
    const T reach = std::fabs(radius[i]) + std::fabs(radius[j]);
    const T ulps = T(64) * std::numeric_limits<T>::epsilon();
    H& sh = scalar[p];
    // out of the law's reach (normal_law.hpp; δ ≤ 0 for the paper's laws), beyond rounding
    const bool out = !cohesive::engaged(law, g.overlap, sh.normal()) &&
                     (g.overlap != g.overlap || !(reach == reach) ||
                      g.overlap < -ulps * (reach + std::fabs(g.overlap) + T(1)) * T(16));
    (void)c.evaluate(g, dt, sh);
    if (!wild && !arbitrary_history) {
      // finite inputs: a NaN spring only where the scalar one is NaN or beyond the squares' range
      T length = T(0);
      bool scalar_finite = true;
      for (std::size_t k = 0; k < D; ++k) {
        scalar_finite = scalar_finite && finite(sh.tangential().spring[k]);
        length = std::max(length, std::fabs(sh.tangential().spring[k]));
      }
      // k_t: kt, or 8 G* a at this step's radius (Mindlin)
      T stiffness = kt;
      if constexpr (Mindlin) stiffness = T(8) * kt * std::fabs(sh.tangential().radius);
      const bool representable =
          finite(stiffness) && stiffness * length < std::sqrt(std::numeric_limits<T>::max()) / T(4);
      for (std::size_t k = 0; k < D; ++k)
        if (scalar_finite && representable)
          verdict.require(finite(spring[k * n + p]), "finite inputs, finite scalar spring: the batch spring must be finite",
                          L(spring[k * n + p]), L(sh.tangential().spring[k]));
    }
    if (!out) continue;
    bool fresh = true;
    for (std::size_t k = 0; k < D; ++k) fresh = fresh && spring[k * n + p] == T(0);
    if constexpr (Mindlin) fresh = fresh && stored_radius[p] == T(0);
    if constexpr (!std::is_empty<typename Law::history_type>::value) fresh = fresh && offset[p] == T(0);
    verdict.require(fresh, "a pair out of contact must leave a fresh history", L(g.overlap), 0);
  }
  fuzz::require(verdict);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  byte_source in(data, size);
  switch (in.below(16)) {
    case 12: run<cohesive::dmt_hertz<float>, 3, true>(in); break;
    case 13: run<cohesive::dmt_hertz<double>, 3, true>(in); break;
    case 14: run<cohesive::jkr_hooke<double>, 2, true>(in); break;
    case 15: run<cohesive::dmt_hooke_hysteretic<float>, 3, true>(in); break;
    case 0: run<cohesive::jkr_hooke<float>, 3>(in); break;
    case 1: run<cohesive::jkr_hooke<double>, 3>(in); break;
    case 2: run<cohesive::dmt_hertz<float>, 3>(in); break;
    case 3: run<cohesive::dmt_hertz<double>, 3>(in); break;
    case 4: run<cohesive::dmt_hooke_hysteretic<float>, 3>(in); break;
    case 5: run<cohesive::dmt_hooke_hysteretic<double>, 3>(in); break;
    case 6: run<cohesive::jkr_hooke<float>, 2>(in); break;
    case 7: run<cohesive::jkr_hooke<double>, 2>(in); break;
    case 8: run<cohesive::dmt_hertz<float>, 2>(in); break;
    case 9: run<cohesive::dmt_hertz<double>, 2>(in); break;
    case 10: run<cohesive::dmt_hooke_hysteretic<float>, 2>(in); break;
    default: run<cohesive::dmt_hooke_hysteretic<double>, 2>(in); break;
  }
  return 0;
}
