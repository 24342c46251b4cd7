// fuzz/fuzz_batch.cpp: batch_force (batch.hpp, Eigen packets) against the scalar kernels.
//
// Input bytes → one law (as fuzz_normal_laws) and n contacts (0 … 67: every packet width and
// tail) of arbitrary overlaps, rates, masses and (hysteretic) histories, the histories also taken
// from a previous scalar step so that they are ones the kernel can produce. The arrays are heap
// blocks of exactly n elements (AddressSanitizer catches any read or write past them). Checked:
// every force equals the scalar kernel's to rounding (or both NaN), every history equals the
// scalar kernel's bit for bit (or both NaN), δ ≤ 0 or NaN gives exactly 0 and δ_0 = 0; a second
// batch call on the returned histories agrees with a second scalar step (histories reused).
#include <cohesive/batch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>

#include "fuzz_laws.hpp"
#include "fuzz_support.hpp"
#include "robustness_checks.hpp"

namespace {

using fuzz::block;
using fuzz::byte_source;
using fuzz::ld;
using fuzz::L;
using fuzz::to;

/// Batch and scalar agree: equal, both NaN, or within the rounding of the terms (the compiler
/// may contract differently); for finite inputs whose terms are representable.
/// (F6, Eigen's inexact float psqrt, and F1, the JKR root, are fixed in batch.hpp: no gates.)
template <class T>
void compare(robustness::verdict& v, T batch, T scalar, ld scale, std::size_t i, T d, T rate,
             T mass, T d0, int ulps = 8) {
  if (robustness::same(batch, scalar)) return;
  const ld tol = ulps * robustness::num<T>::eps() * scale + 16 * robustness::num<T>::denorm();
  if (std::fabs(L(batch) - L(scalar)) <= tol) return;
  char text[256];
  std::snprintf(text, sizeof text, "contact %zu of δ = %.17Lg, δ̇ = %.17Lg, m = %.17Lg, δ0 = %.17Lg: ",
                i, L(d), L(rate), L(mass), L(d0));
  const std::string saved = v.context();
  v.set_context(saved + text);
  v.require(false, "batch_force differs from the scalar kernel", L(batch), L(scalar), tol);
  v.set_context(saved);
}

template <class T>
T draw_overlap(byte_source& in, ld scale) {
  switch (in.below(4)) {
    case 0: return fuzz::anything<T>(in, scale);
    case 1: return -to<T>(scale * in.log_uniform(-6, 2));
    default: return to<T>(scale * in.log_uniform(-6, 2));
  }
}

template <class Law>
void run(byte_source& in) {
  using T = typename Law::scalar_type;
  const std::optional<Law> made = fuzz::make_law(in, fuzz::tag<Law>{});
  if (!made) return;
  const Law& law = *made;
  const ld scale = robustness::overlap_scale(law);
  const std::size_t n = in.below(68);
  auto d = block<T>(n), rate = block<T>(n), mass = block<T>(n), out = block<T>(n);
  auto d0 = block<T>(n), scalar_d0 = block<T>(n);
  const T m = fuzz::positive<T>(in, -6, 6);
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = draw_overlap<T>(in, scale);
    rate[i] = in.below(4) == 0 ? fuzz::anything<T>(in, scale) : to<T>(scale * (in.unit() - 0.5L));
    mass[i] = in.below(8) == 0 ? fuzz::anything<T>(in, 1) : m;
    d0[i] = T(0);
  }
  robustness::verdict v;
  v.set_context(robustness::describe(law));
  for (int round = 0; round < 2; ++round) {
    if constexpr (robustness::law_traits<Law>::stateful) {
      if (round == 0) {
        // Histories: fresh, arbitrary, or left by a scalar step at another overlap.
        for (std::size_t i = 0; i < n; ++i) {
          switch (in.below(3)) {
            case 0: d0[i] = T(0); break;
            case 1: d0[i] = fuzz::anything<T>(in, scale); break;
            default: {
              typename Law::history_type h{};
              (void)law.force(draw_overlap<T>(in, scale), T(0), T(0), h);
              d0[i] = h.unloading_offset;
            }
          }
        }
      } else {
        for (std::size_t i = 0; i < n; ++i) d[i] = draw_overlap<T>(in, scale);  // reuse histories
      }
      for (std::size_t i = 0; i < n; ++i) scalar_d0[i] = d0[i];
      cohesive::batch_force(law, n, d.get(), rate.get(), mass.get(), d0.get(), out.get());
      for (std::size_t i = 0; i < n; ++i) {
        typename Law::history_type h{scalar_d0[i]};
        const T f = law.force(d[i], rate[i], mass[i], h);
        const robustness::reference r = robustness::reference_of(law, d[i], rate[i], mass[i],
                                                                 scalar_d0[i]);
        compare(v, out[i], f, r.elastic_scale + r.damping_intermediate, i, d[i], rate[i], mass[i],
                scalar_d0[i]);
        v.require(robustness::same(d0[i], h.unloading_offset),
                  "batch history differs from the scalar kernel's", L(d0[i]),
                  L(h.unloading_offset));
        if (!(d[i] > T(0)))
          v.require(out[i] == T(0) && d0[i] == T(0), "δ ≤ 0 or NaN: batch must give 0 and δ0 = 0",
                    L(out[i]), 0);
        scalar_d0[i] = h.unloading_offset;
      }
    } else {
      if (round == 1) break;
      cohesive::batch_force(law, n, d.get(), rate.get(), mass.get(), out.get());
      for (std::size_t i = 0; i < n; ++i) {
        const T f = law.force(d[i], rate[i], mass[i]);
        const robustness::reference r = robustness::reference_of(law, d[i], rate[i], mass[i]);
        compare(v, out[i], f, r.elastic_scale + r.damping_intermediate, i, d[i], rate[i], mass[i],
                T(0));
        if (!(d[i] > T(0)))
          v.require(out[i] == T(0), "δ ≤ 0 or NaN: batch must give 0", L(out[i]), 0);
      }
    }
    fuzz::require(v);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  byte_source in(data, size);
  switch (in.below(6)) {
    case 0: run<cohesive::jkr_hooke<float>>(in); break;
    case 1: run<cohesive::jkr_hooke<double>>(in); break;
    case 2: run<cohesive::dmt_hertz<float>>(in); break;
    case 3: run<cohesive::dmt_hertz<double>>(in); break;
    case 4: run<cohesive::dmt_hooke_hysteretic<float>>(in); break;
    default: run<cohesive::dmt_hooke_hysteretic<double>>(in); break;
  }
  return 0;
}
