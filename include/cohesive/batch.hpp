// cohesive/batch.hpp: structure-of-arrays evaluation of the normal laws over n contacts.
//
// The same physics as each law's `force`, vectorised whatever the user's flags. A plain loop
// over std::sqrt is not vectorised by GCC or Clang without -fno-math-errno (it may set errno), and
// a header-only library cannot choose its users' flags; Eigen's high-level `select` is not
// vectorised in Eigen 3.4 either (its boolean comparisons have no packet form). So the loops are
// written on Eigen's packet primitives (Eigen/src/Core/GenericPacketMath.h: psqrt, pmax,
// pcmp_lt, pand, pselect), which map to SSE2/AVX/AVX-512/NEON instructions as the target allows;
// a scalar tail (and scalar types without packets, such as long double) calls the scalar kernel.
// Branch-free: δ ≤ 0 (or NaN) is a mask, and the hysteretic law's three branches are the clamp
// of the unloading line between the adhesive and loading lines (dmt_hooke_hysteretic.hpp), its
// history update two selects.
// Inputs: overlap δ, overlap rate δ̇, effective mass m_eff, each n long; the hysteretic law also
// reads and writes its history δ_0 as an array (structure of arrays). Output: N (> 0 repulsive).
// Results agree with the scalar kernels to rounding (the compiler may contract the scalar code
// into FMAs differently); δ ≤ 0 or NaN gives N = 0 and δ_0 = 0.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "dmt_hertz.hpp"
#include "dmt_hooke_hysteretic.hpp"
#include "jkr_hooke.hpp"

namespace cohesive {

namespace detail {
template <class Scalar>
struct packet_info {
  using packet = typename Eigen::internal::packet_traits<Scalar>::type;
  static constexpr bool vectorised = Eigen::internal::packet_traits<Scalar>::Vectorizable;
  static constexpr std::size_t width =
      vectorised ? static_cast<std::size_t>(Eigen::internal::unpacket_traits<packet>::size) : 1;
};
}  // namespace detail

/// Hookean-JKR: N = sqrt(δ)(k_n sqrt(δ) − sqrt(4 N_c k_n)) + m_eff γ_n δ̇ for δ > 0, else 0.
template <class Scalar>
void batch_force(const jkr_hooke<Scalar>& law, std::size_t n, const Scalar* overlap,
                 const Scalar* overlap_rate, const Scalar* effective_mass, Scalar* force) noexcept {
  using info = detail::packet_info<Scalar>;
  std::size_t i = 0;
  if constexpr (info::vectorised) {
    using namespace Eigen::internal;
    using P = typename info::packet;
    const P zero = pset1<P>(Scalar(0)), k = pset1<P>(law.stiffness()), g = pset1<P>(law.damping());
    const P root = pset1<P>(Scalar(2) * std::sqrt(law.adhesion()) * std::sqrt(law.stiffness()));
    for (; i + info::width <= n; i += info::width) {
      const P d = ploadu<P>(overlap + i);
      const P contact = pcmp_lt(zero, d);
      const P s = psqrt(pmax(d, zero));
      const P damp = pmul(pmul(ploadu<P>(effective_mass + i), g), ploadu<P>(overlap_rate + i));
      pstoreu(force + i, pand(contact, padd(pmul(s, psub(pmul(k, s), root)), damp)));
    }
  }
  for (; i < n; ++i) force[i] = law.force(overlap[i], overlap_rate[i], effective_mass[i]);
}

/// Hertzian-DMT: N = sqrt(δ)(k_n δ + m_eff γ_n δ̇) − N_c for δ > 0, else 0.
template <class Scalar>
void batch_force(const dmt_hertz<Scalar>& law, std::size_t n, const Scalar* overlap,
                 const Scalar* overlap_rate, const Scalar* effective_mass, Scalar* force) noexcept {
  using info = detail::packet_info<Scalar>;
  std::size_t i = 0;
  if constexpr (info::vectorised) {
    using namespace Eigen::internal;
    using P = typename info::packet;
    const P zero = pset1<P>(Scalar(0)), k = pset1<P>(law.stiffness()), g = pset1<P>(law.damping());
    const P nc = pset1<P>(law.adhesion());
    for (; i + info::width <= n; i += info::width) {
      const P d = ploadu<P>(overlap + i);
      const P contact = pcmp_lt(zero, d);
      const P s = psqrt(pmax(d, zero));
      const P damp = pmul(pmul(ploadu<P>(effective_mass + i), g), ploadu<P>(overlap_rate + i));
      pstoreu(force + i, pand(contact, psub(pmul(s, padd(pmul(k, d), damp)), nc)));
    }
  }
  for (; i < n; ++i) force[i] = law.force(overlap[i], overlap_rate[i], effective_mass[i]);
}

/// Hysteretic Hookean-DMT: N = clamp(k'_n(δ − δ_0), k_n δ − N_c, k_n δ) + m_eff γ_n δ̇, with δ_0
/// (`unloading_offset`, in and out) moved as by the scalar kernel; δ ≤ 0 gives 0 and δ_0 = 0.
template <class Scalar>
void batch_force(const dmt_hooke_hysteretic<Scalar>& law, std::size_t n, const Scalar* overlap,
                 const Scalar* overlap_rate, const Scalar* effective_mass, Scalar* unloading_offset,
                 Scalar* force) noexcept {
  using info = detail::packet_info<Scalar>;
  std::size_t i = 0;
  if constexpr (info::vectorised) {
    using namespace Eigen::internal;
    using P = typename info::packet;
    const Scalar kn = law.loading_stiffness(), kpn = law.unloading_stiffness();
    const P zero = pset1<P>(Scalar(0)), k = pset1<P>(kn), kp = pset1<P>(kpn);
    const P nc = pset1<P>(law.adhesion()), g = pset1<P>(law.damping());
    const P slope = pset1<P>((kpn - kn) / kpn), shift = pset1<P>(law.adhesion() / kpn);
    for (; i + info::width <= n; i += info::width) {
      const P d = ploadu<P>(overlap + i);
      const P d0 = ploadu<P>(unloading_offset + i);
      const P contact = pcmp_lt(zero, d);
      const P loading = pmul(k, d);
      const P adhesive = psub(loading, nc);
      const P unloading = pmul(kp, psub(d, d0));
      const P on_line = pmul(slope, d);
      const P moved = pselect(pcmp_le(loading, unloading), on_line,
                              pselect(pcmp_le(unloading, adhesive), padd(on_line, shift), d0));
      const P elastic = pmin(pmax(unloading, adhesive), loading);
      const P damp = pmul(pmul(ploadu<P>(effective_mass + i), g), ploadu<P>(overlap_rate + i));
      pstoreu(unloading_offset + i, pand(contact, moved));
      pstoreu(force + i, pand(contact, padd(elastic, damp)));
    }
  }
  for (; i < n; ++i) {
    typename dmt_hooke_hysteretic<Scalar>::history_type h{unloading_offset[i]};
    force[i] = law.force(overlap[i], overlap_rate[i], effective_mass[i], h);
    unloading_offset[i] = h.unloading_offset;
  }
}

}  // namespace cohesive
