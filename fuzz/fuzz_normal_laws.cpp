// fuzz/fuzz_normal_laws.cpp: the three scalar normal laws, float and double.
//
// Input bytes → one law (which, type, valid parameters over wide log-uniform ranges; a parameter
// set that check() rejects must be rejected identically by both constructors) → a long sequence
// of kernel calls reusing ONE history: arbitrary overlaps (NaN, ±inf, subnormals, huge, ≤ 0, sign
// flips, small random walks, the law's branch-switch points and their ±1 ulp neighbours),
// arbitrary rates and masses. Every call is checked by robustness::check_step (finiteness where
// representable, agreement with the long double formula, branch bounds, history consistency,
// δ ≤ 0 resets). For the hysteretic law the sequence then drives closed cycles of δ out and back
// and checks ∮ N_el dδ ≥ −(error bound) (no energy gain).
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fuzz_laws.hpp"
#include "fuzz_support.hpp"
#include "robustness_checks.hpp"

namespace {

using fuzz::byte_source;
using fuzz::ld;
using fuzz::L;
using fuzz::to;

/// Overlaps where the law changes character: δ_eq, the pull-off point, the hysteretic law's
/// switch points from the present history.
template <class T>
ld special_overlap(const cohesive::jkr_hooke<T>& l, const typename cohesive::jkr_hooke<T>::history_type&,
                   unsigned which) {
  return which % 2 ? L(l.equilibrium_overlap()) : L(l.pull_off_overlap());
}
template <class T>
ld special_overlap(const cohesive::dmt_hertz<T>& l, const typename cohesive::dmt_hertz<T>::history_type&,
                   unsigned) {
  return L(l.equilibrium_overlap());
}
template <class T>
ld special_overlap(const cohesive::dmt_hooke_hysteretic<T>& l,
                   const typename cohesive::dmt_hooke_hysteretic<T>::history_type& h,
                   unsigned which) {
  const ld k = L(l.loading_stiffness()), kp = L(l.unloading_stiffness()), nc = L(l.adhesion());
  const ld d0 = L(h.unloading_offset);
  switch (which % 4) {
    case 0: return kp * d0 / (kp - k);         // unloading line meets the loading line
    case 1: return (kp * d0 - nc) / (kp - k);  // unloading line meets the adhesive line
    case 2: return d0;                         // its zero-force point
    default: return nc / k;                    // rest point of the adhesive line
  }
}

template <class Law>
void run(byte_source& in) {
  using T = typename Law::scalar_type;
  using H = typename Law::history_type;
  const std::optional<Law> made = fuzz::make_law(in, fuzz::tag<Law>{});
  if (!made) return;
  const Law& law = *made;
  robustness::verdict v;
  v.set_context(robustness::describe(law));

  const ld scale = robustness::overlap_scale(law);
  const T mass = fuzz::positive<T>(in, -6, 6);
  const ld rate_scale = scale * std::sqrt(1e-6L + in.log_uniform(-6, 6));
  H h{};
  T d = to<T>(scale * in.log_uniform(-2, 1));
  T rate = T(0);
  const unsigned steps = 1 + in.below(96);
  for (unsigned i = 0; i < steps && !in.empty(); ++i) {
    switch (in.below(11)) {
      case 0: d = in.raw<T>(); break;
      case 1: d = -d; break;
      case 2: d = to<T>(L(d) * (1 + (in.flag() ? -1 : 1) * in.log_uniform(-16, 0))); break;
      case 3: d = to<T>(scale * in.log_uniform(-12, 6)); break;
      case 4: d = fuzz::anything<T>(in, scale); break;
      case 5: d = std::nextafter(d, in.flag() ? std::numeric_limits<T>::infinity() : -d); break;
      case 6: {
        d = to<T>(special_overlap(law, h, in.below(4)));
        const unsigned ulps = in.below(4);
        for (unsigned u = 0; u < ulps; ++u)
          d = std::nextafter(d, in.flag() ? std::numeric_limits<T>::infinity() : T(0));
        break;
      }
      case 7: d = to<T>(L(d) + (in.flag() ? -1 : 1) * scale * in.log_uniform(-6, 1)); break;
      default: d = to<T>(std::fabs(L(d)) * (1 + (in.flag() ? -0.5L : 0.5L) * in.unit())); break;
    }
    switch (in.below(5)) {
      case 0: rate = T(0); break;
      case 1: rate = fuzz::anything<T>(in, rate_scale); break;
      case 2: rate = -rate; break;
      default: rate = to<T>((in.flag() ? -1 : 1) * rate_scale * in.log_uniform(-6, 2)); break;
    }
    const T m = in.below(16) == 0 ? fuzz::anything<T>(in, 1) : mass;
    robustness::check_step(v, law, d, rate, m, h);
    fuzz::require(v);
  }

  if constexpr (robustness::law_traits<Law>::stateful) {
    // Closed cycles: from a positive δ, a few legs out and back in small steps, then home.
    if (!(d > T(0)) || !std::isfinite(d)) d = to<T>(scale * in.log_uniform(-3, 1));
    if (!(d > T(0))) return;
    std::vector<T> path{d};
    const unsigned legs = 1 + in.below(4);
    const T tiny = std::numeric_limits<T>::denorm_min();
    for (unsigned leg = 0; leg <= legs; ++leg) {
      const T target = leg == legs ? d : to<T>(scale * in.log_uniform(-3, 2));
      const T from = path.back();
      const unsigned n = 1 + in.below(64);
      for (unsigned j = 1; j <= n; ++j) {
        T x = to<T>(L(from) + (L(target) - L(from)) * L(j) / L(n));
        if (!(x > T(0))) x = tiny;
        path.push_back(j == n ? target : x);
      }
    }
    path.back() = d;
    robustness::check_cycle(v, law, path, h);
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
