// cohesive/batch.hpp: structure-of-arrays evaluation over n contacts, of the normal laws alone
// and of whole contacts (normal law + Cundall–Strack friction, 2D and 3D), and a host's whole
// pair loop (`batch_evaluate_pairs`: atoms' arrays and a pair list in, forces added to the atoms).
//
// The same physics as each law's `force` and as `contact::evaluate`, vectorised whatever the
// user's flags. A plain loop over std::sqrt is not vectorised by GCC or Clang without
// -fno-math-errno (it may set errno), and a header-only library cannot choose its users' flags;
// Eigen's high-level `select` is not vectorised in Eigen 3.4 either (its boolean comparisons have
// no packet form). So the loops are written on Eigen's packet primitives
// (Eigen/src/Core/GenericPacketMath.h: pmul, pdiv, pcmp_lt, pand, pselect), which map to
// SSE2/AVX/AVX-512/NEON instructions as the target allows; a scalar tail (and scalar types
// without packets, such as long double) calls the scalar kernel.
//
// Square roots are exact (correctly rounded, IEEE 754 §5.4.1): Eigen's psqrt under its default
// EIGEN_FAST_MATH is an rsqrt estimate plus one Newton step for float (SSE, AVX, AVX-512) and for
// double under AVX-512 (a few ulps; subnormals flushed to 0, NaN at +inf), so `exact_sqrt` calls
// sqrtps/sqrtpd (_mm*_sqrt_p*) directly, and lane by lane std::sqrt on other targets.
//
// Branch-free: δ ≤ 0 (or NaN) is a mask; the hysteretic law's history update is the clamp of δ_0
// (dmt_hooke_hysteretic.hpp) and its force the clamp of the unloading line; the Coulomb slider's
// slip and the spring's shortening are selects.
//
// Normal laws (`batch_force`): overlap δ, overlap rate δ̇, effective mass m_eff in, each n long;
// the hysteretic law also reads and writes its history δ_0 as an array. Out: N (> 0 repulsive).
//
// Whole contacts (`batch_evaluate`, for contact<Normal, cundall_strack<S, Dim>>): the fields of
// contact_geometry as arrays (`batch_geometry`: n, δ, δ̇, v_t, a_i, a_j, m_eff; vectors as one
// array per component), the histories as arrays (`batch_contact_history`: δ_0 for the hysteretic
// law, ξ per component), and out the force on i, the torques on i and j and N
// (`batch_contact_result`), as contact::evaluate computes them (contact.hpp, steps 1–2;
// tangential.hpp, steps 1–4).
//
// A host's pair loop (`batch_evaluate_pairs`, for the same contacts): the pair list as two index
// arrays, the atoms' arrays as the host stores them (`batch_atoms`: position, velocity, angular
// velocity, radius, mass in; force and torque added to), the histories as arrays by pair. The
// geometry (geometry.hpp's make_geometry) is computed in the lanes too; the results are added
// to the atoms pair after pair, in the order of the list (docs/embedding.md, "Many contacts at
// once").
//
// Results agree with the scalar kernels to rounding (the compiler may contract the scalar code
// into FMAs differently); δ ≤ 0 or NaN gives zeros and fresh histories.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "contact.hpp"
#include "coulomb.hpp"
#include "dmt_hertz.hpp"
#include "dmt_hooke_hysteretic.hpp"
#include "geometry.hpp"
#include "jkr_hooke.hpp"
#include "tangential.hpp"

namespace cohesive {

namespace detail {

template <class Scalar>
struct packet_info {
  using packet = typename Eigen::internal::packet_traits<Scalar>::type;
  static constexpr bool vectorised = Eigen::internal::packet_traits<Scalar>::Vectorizable;
  static constexpr std::size_t width =
      vectorised ? static_cast<std::size_t>(Eigen::internal::unpacket_traits<packet>::size) : 1;
};

/// Correctly rounded square root of every lane (see the header comment).
template <class Packet>
inline Packet exact_sqrt(const Packet& x) noexcept {
  using Scalar = typename Eigen::internal::unpacket_traits<Packet>::type;
  constexpr int width = Eigen::internal::unpacket_traits<Packet>::size;
  Scalar lane[width];
  Eigen::internal::pstoreu(lane, x);
  for (int k = 0; k < width; ++k) lane[k] = std::sqrt(lane[k]);
  return Eigen::internal::ploadu<Packet>(lane);
}
#if defined(EIGEN_VECTORIZE_SSE2)
inline Eigen::internal::Packet4f exact_sqrt(const Eigen::internal::Packet4f& x) noexcept {
  return _mm_sqrt_ps(x);
}
inline Eigen::internal::Packet2d exact_sqrt(const Eigen::internal::Packet2d& x) noexcept {
  return _mm_sqrt_pd(x);
}
#endif
#if defined(EIGEN_VECTORIZE_AVX)
inline Eigen::internal::Packet8f exact_sqrt(const Eigen::internal::Packet8f& x) noexcept {
  return _mm256_sqrt_ps(x);
}
inline Eigen::internal::Packet4d exact_sqrt(const Eigen::internal::Packet4d& x) noexcept {
  return _mm256_sqrt_pd(x);
}
#endif
#if defined(EIGEN_VECTORIZE_AVX512)
// (The zero-masked forms: GCC 12's _mm512_sqrt_p* pass _mm512_undefined_p*(), which it then
// reports as maybe-uninitialized, GCC PR 105593.)
inline Eigen::internal::Packet16f exact_sqrt(const Eigen::internal::Packet16f& x) noexcept {
  return _mm512_maskz_sqrt_ps(static_cast<__mmask16>(0xFFFF), x);
}
inline Eigen::internal::Packet8d exact_sqrt(const Eigen::internal::Packet8d& x) noexcept {
  return _mm512_maskz_sqrt_pd(static_cast<__mmask8>(0xFF), x);
}
#endif

/// detail::max and detail::min (math.hpp) lane by lane: a < b ? b : a, so a NaN in the first
/// argument is kept. (Selects, not Eigen's pmax/pmin: the same semantics on every target, and
/// no _mm512_undefined_p* for GCC 12 to warn about.)
template <class Packet>
inline Packet lane_max(const Packet& a, const Packet& b) noexcept {
  return Eigen::internal::pselect(Eigen::internal::pcmp_lt(a, b), b, a);
}
template <class Packet>
inline Packet lane_min(const Packet& a, const Packet& b) noexcept {
  return Eigen::internal::pselect(Eigen::internal::pcmp_lt(b, a), b, a);
}

/// Whether any lane of a comparison's mask is set (Eigen's generic predux_any sums the lanes,
/// and its AVX-512 horizontal sum trips GCC 12's PR 105593 warning).
template <class Packet>
inline bool lane_any(const Packet& mask) noexcept {
  using Scalar = typename Eigen::internal::unpacket_traits<Packet>::type;
  constexpr int width = Eigen::internal::unpacket_traits<Packet>::size;
  Scalar lane[width];
  Eigen::internal::pstoreu(lane, mask);
  bool any = false;
  for (int k = 0; k < width; ++k) any = any || lane[k] != Scalar(0) || lane[k] != lane[k];
  return any;
}
#if defined(EIGEN_VECTORIZE_SSE2)
inline bool lane_any(const Eigen::internal::Packet4f& mask) noexcept {
  return _mm_movemask_ps(mask) != 0;
}
inline bool lane_any(const Eigen::internal::Packet2d& mask) noexcept {
  return _mm_movemask_pd(mask) != 0;
}
#endif
#if defined(EIGEN_VECTORIZE_AVX)
inline bool lane_any(const Eigen::internal::Packet8f& mask) noexcept {
  return _mm256_movemask_ps(mask) != 0;
}
inline bool lane_any(const Eigen::internal::Packet4d& mask) noexcept {
  return _mm256_movemask_pd(mask) != 0;
}
#endif
#if defined(EIGEN_VECTORIZE_AVX512)
inline bool lane_any(const Eigen::internal::Packet16f& mask) noexcept {
  const __m512i bits = _mm512_castps_si512(mask);
  return _mm512_test_epi32_mask(bits, bits) != 0;
}
inline bool lane_any(const Eigen::internal::Packet8d& mask) noexcept {
  const __m512i bits = _mm512_castpd_si512(mask);
  return _mm512_test_epi64_mask(bits, bits) != 0;
}
#endif

/// sqrt(max(δ, 0)) lane by lane (math.hpp's sqrt_nonneg): 0 for δ ≤ 0 and for NaN.
template <class Packet>
inline Packet packet_sqrt_nonneg(const Packet& d) noexcept {
  using namespace Eigen::internal;
  const Packet zero = pzero(d);
  return exact_sqrt(pselect(pcmp_lt(zero, d), d, zero));
}

/// One normal law on packets: `force` as the law's `force`, `parts` as its `force_parts`
/// (elastic and damping apart, as contact::evaluate needs them). `d0` is the hysteretic law's
/// history δ_0 (ignored by the stateless laws); every function requires the contact mask to be
/// applied by the caller (the lanes with δ ≤ 0 hold garbage). (Templated on the law alone: a
/// packet type such as __m128 as a template argument loses its alignment attributes.)
template <class Law>
struct packet_normal;

template <class Scalar>
struct packet_normal<jkr_hooke<Scalar>> {
  using Packet = typename packet_info<Scalar>::packet;
  static constexpr bool has_history = false;
  Packet k, g, half_root;
  explicit packet_normal(const jkr_hooke<Scalar>& law) noexcept
      : k(Eigen::internal::pset1<Packet>(law.stiffness())),
        g(Eigen::internal::pset1<Packet>(law.damping())),
        half_root(Eigen::internal::pset1<Packet>(std::sqrt(law.adhesion()) *
                                                 std::sqrt(law.stiffness()))) {}
  // N_el = 2 s (½ k_n s − r), s = sqrt(δ), r = sqrt(N_c k_n) (= s (k_n s − sqrt(4 N_c k_n)), the
  // scalar kernel's grouping, jkr_hooke.hpp); N_damp = m_eff γ_n δ̇
  void parts(const Packet& d, const Packet& v, const Packet& m, Packet& /*d0*/, Packet& elastic,
             Packet& damping) const noexcept {
    using namespace Eigen::internal;
    const Packet s = packet_sqrt_nonneg(d);
    const Packet half = pset1<Packet>(Scalar(0.5)), two = pset1<Packet>(Scalar(2));
    elastic = pmul(two, pmul(s, psub(pmul(pmul(k, s), half), half_root)));
    damping = pmul(pmul(m, g), v);
  }
  Packet force(const Packet& d, const Packet& v, const Packet& m, Packet& d0) const noexcept {
    Packet elastic, damping;
    parts(d, v, m, d0, elastic, damping);
    return Eigen::internal::padd(elastic, damping);
  }
};

template <class Scalar>
struct packet_normal<dmt_hertz<Scalar>> {
  using Packet = typename packet_info<Scalar>::packet;
  static constexpr bool has_history = false;
  Packet k, g, nc;
  explicit packet_normal(const dmt_hertz<Scalar>& law) noexcept
      : k(Eigen::internal::pset1<Packet>(law.stiffness())),
        g(Eigen::internal::pset1<Packet>(law.damping())),
        nc(Eigen::internal::pset1<Packet>(law.adhesion())) {}
  // N_el = s (k_n δ) − N_c, N_damp = s ((m_eff γ_n) δ̇), s = sqrt(δ) (SI Eq. 1; the scalar
  // kernel's groupings, dmt_hertz.hpp)
  void parts(const Packet& d, const Packet& v, const Packet& m, Packet& /*d0*/, Packet& elastic,
             Packet& damping) const noexcept {
    using namespace Eigen::internal;
    const Packet s = packet_sqrt_nonneg(d);
    elastic = psub(pmul(s, pmul(k, d)), nc);
    damping = pmul(s, pmul(pmul(m, g), v));
  }
  // N = sqrt(δ)(k_n δ + m_eff γ_n δ̇) − N_c (one square root; dmt_hertz.hpp)
  Packet force(const Packet& d, const Packet& v, const Packet& m, Packet& /*d0*/) const noexcept {
    using namespace Eigen::internal;
    const Packet s = packet_sqrt_nonneg(d);
    return psub(pmul(s, padd(pmul(k, d), pmul(pmul(m, g), v))), nc);
  }
};

template <class Scalar>
struct packet_normal<dmt_hooke_hysteretic<Scalar>> {
  using Packet = typename packet_info<Scalar>::packet;
  static constexpr bool has_history = true;
  Packet k, kp, nc, g, slope, shift;
  explicit packet_normal(const dmt_hooke_hysteretic<Scalar>& law) noexcept
      : k(Eigen::internal::pset1<Packet>(law.loading_stiffness())),
        kp(Eigen::internal::pset1<Packet>(law.unloading_stiffness())),
        nc(Eigen::internal::pset1<Packet>(law.adhesion())),
        g(Eigen::internal::pset1<Packet>(law.damping())),
        slope(Eigen::internal::pset1<Packet>((law.unloading_stiffness() - law.loading_stiffness()) /
                                             law.unloading_stiffness())),
        shift(Eigen::internal::pset1<Packet>(law.adhesion() / law.unloading_stiffness())) {}
  // N_el = clamp(k'_n (δ − δ_0), k_n δ − N_c, k_n δ); δ_0 ← clamp(δ_0, (1 − k_n/k'_n) δ,
  // (1 − k_n/k'_n) δ + N_c/k'_n) (SI 2; dmt_hooke_hysteretic.hpp); N_damp = m_eff γ_n δ̇
  void parts(const Packet& d, const Packet& v, const Packet& m, Packet& d0, Packet& elastic,
             Packet& damping) const noexcept {
    using namespace Eigen::internal;
    const Packet loading = pmul(k, d);
    const Packet adhesive = psub(loading, nc);
    const Packet unloading = pmul(kp, psub(d, d0));
    const Packet on_line = pmul(slope, d);
    // The scalar kernel's line choice, made on the forces (dmt_hooke_hysteretic.hpp: the force
    // stays in the band and δ_0 never moves on the unloading line, ties included); a NaN δ_0
    // fails both comparisons and stays NaN.
    const Packet on_loading = pcmp_le(loading, unloading);
    const Packet on_adhesive = pandnot(pcmp_le(unloading, adhesive), on_loading);
    d0 = pselect(on_loading, on_line, pselect(on_adhesive, padd(on_line, shift), d0));
    elastic = lane_min(lane_max(unloading, adhesive), loading);
    damping = pmul(pmul(m, g), v);
  }
  Packet force(const Packet& d, const Packet& v, const Packet& m, Packet& d0) const noexcept {
    Packet elastic, damping;
    parts(d, v, m, d0, elastic, damping);
    return Eigen::internal::padd(elastic, damping);
  }
};

/// The normal-law loop shared by the three `batch_force` overloads; `d0` may be nullptr for a
/// stateless law.
template <class Law, class Scalar>
void batch_normal_loop(const Law& law, std::size_t n, const Scalar* overlap,
                       const Scalar* overlap_rate, const Scalar* effective_mass, Scalar* d0,
                       Scalar* force) noexcept {
  using info = packet_info<Scalar>;
  std::size_t i = 0;
  if constexpr (info::vectorised) {
    using namespace Eigen::internal;
    using P = typename info::packet;
    const packet_normal<Law> kernel(law);
    const P zero = pset1<P>(Scalar(0));
    for (; i + info::width <= n; i += info::width) {
      const P d = ploadu<P>(overlap + i);
      const P contact = pcmp_lt(zero, d);
      P offset = zero;
      if constexpr (packet_normal<Law>::has_history) offset = ploadu<P>(d0 + i);
      const P f = kernel.force(d, ploadu<P>(overlap_rate + i), ploadu<P>(effective_mass + i), offset);
      if constexpr (packet_normal<Law>::has_history) pstoreu(d0 + i, pand(contact, offset));
      pstoreu(force + i, pand(contact, f));
    }
  }
  for (; i < n; ++i) {
    typename Law::history_type h{};
    if constexpr (!std::is_empty<typename Law::history_type>::value) h.unloading_offset = d0[i];
    force[i] = law.force(overlap[i], overlap_rate[i], effective_mass[i], h);
    if constexpr (!std::is_empty<typename Law::history_type>::value) d0[i] = h.unloading_offset;
  }
}

}  // namespace detail

/// Hookean-JKR: N = 2 s (½ k_n s − sqrt(N_c k_n)) + m_eff γ_n δ̇, s = sqrt(δ), for δ > 0, else 0.
template <class Scalar>
void batch_force(const jkr_hooke<Scalar>& law, std::size_t n, const Scalar* overlap,
                 const Scalar* overlap_rate, const Scalar* effective_mass, Scalar* force) noexcept {
  detail::batch_normal_loop(law, n, overlap, overlap_rate, effective_mass,
                            static_cast<Scalar*>(nullptr), force);
}

/// Hertzian-DMT: N = sqrt(δ)(k_n δ + m_eff γ_n δ̇) − N_c for δ > 0, else 0.
template <class Scalar>
void batch_force(const dmt_hertz<Scalar>& law, std::size_t n, const Scalar* overlap,
                 const Scalar* overlap_rate, const Scalar* effective_mass, Scalar* force) noexcept {
  detail::batch_normal_loop(law, n, overlap, overlap_rate, effective_mass,
                            static_cast<Scalar*>(nullptr), force);
}

/// Hysteretic Hookean-DMT: N = clamp(k'_n(δ − δ_0), k_n δ − N_c, k_n δ) + m_eff γ_n δ̇, with δ_0
/// (`unloading_offset`, in and out) moved as by the scalar kernel; δ ≤ 0 gives 0 and δ_0 = 0.
template <class Scalar>
void batch_force(const dmt_hooke_hysteretic<Scalar>& law, std::size_t n, const Scalar* overlap,
                 const Scalar* overlap_rate, const Scalar* effective_mass, Scalar* unloading_offset,
                 Scalar* force) noexcept {
  detail::batch_normal_loop(law, n, overlap, overlap_rate, effective_mass, unloading_offset, force);
}

// ---- whole contacts ------------------------------------------------------------------------

/// n contact geometries as arrays (contact_geometry's fields; a vector is one array per
/// component). Only the fields a normal + tangential contact reads.
template <class Scalar, int Dim>
struct batch_geometry {
  const Scalar* normal[Dim];               ///< n, unit, from j to i
  const Scalar* overlap;                   ///< δ
  const Scalar* overlap_rate;              ///< δ̇
  const Scalar* tangential_velocity[Dim];  ///< v_t
  const Scalar* arm_i;                     ///< a_i
  const Scalar* arm_j;                     ///< a_j
  const Scalar* effective_mass;            ///< m_eff
};

/// The histories of n contacts as arrays, read and written: δ_0 for the hysteretic law (unused,
/// may be nullptr, for the stateless laws) and the tangential spring ξ per component. All zero
/// is n fresh contacts.
template <class Scalar, int Dim>
struct batch_contact_history {
  Scalar* unloading_offset;  ///< δ_0 (dmt_hooke_hysteretic only)
  Scalar* spring[Dim];       ///< ξ
};

/// Where the results of n contacts go: force on i, torques on i and j (3 components in 3D, 1 in
/// 2D), and N (positive repulsive).
template <class Scalar, int Dim>
struct batch_contact_result {
  static constexpr int angular_components = Dim == 3 ? 3 : 1;
  Scalar* force[Dim];
  Scalar* torque_i[angular_components];
  Scalar* torque_j[angular_components];
  Scalar* normal_force;
};

namespace detail {

/// F_n,crit of coulomb.hpp on packets.
template <class Scalar, class Packet = typename packet_info<Scalar>::packet>
inline Packet packet_critical_normal_force(coulomb_limit rule, const Packet& elastic,
                                           const Packet& adhesion) noexcept {
  using namespace Eigen::internal;
  const Packet zero = pset1<Packet>(Scalar(0));
  switch (rule) {
    case coulomb_limit::repulsive: return lane_max(padd(elastic, adhesion), zero);
    case coulomb_limit::net: return lane_max(elastic, zero);
    case coulomb_limit::thornton: break;
  }
  return pabs(padd(elastic, pmul(pset1<Packet>(Scalar(2)), adhesion)));
}

/// contact::evaluate of one contact whose histories live in the arrays `h` at index i (read,
/// then written back): the scalar path of the batch loops.
template <class Normal, int Dim>
contact_result<typename Normal::scalar_type, Dim> evaluate_with_array_history(
    const contact<Normal, cundall_strack<typename Normal::scalar_type, Dim>>& c,
    const contact_geometry<typename Normal::scalar_type, Dim>& g, typename Normal::scalar_type dt,
    const batch_contact_history<typename Normal::scalar_type, Dim>& h, std::size_t i) noexcept {
  using S = typename Normal::scalar_type;
  using C = contact<Normal, cundall_strack<S, Dim>>;
  using H = typename C::history_type;
  H hist{};
  typename cundall_strack<S, Dim>::history_type spring_scratch{};
  auto& spring = hist.H::tangential_slot::ref(spring_scratch);
  for (int k = 0; k < Dim; ++k) spring.spring[k] = h.spring[k][i];
  typename Normal::history_type normal_scratch{};
  auto& hn = hist.H::normal_slot::ref(normal_scratch);
  if constexpr (!std::is_empty<typename Normal::history_type>::value)
    hn.unloading_offset = h.unloading_offset[i];
  const contact_result<S, Dim> r = c.evaluate(g, dt, hist);
  for (int k = 0; k < Dim; ++k) h.spring[k][i] = spring.spring[k];
  if constexpr (!std::is_empty<typename Normal::history_type>::value)
    h.unloading_offset[i] = hn.unloading_offset;
  return r;
}

/// A contact_result into arrays at index i: force[k][i], torque_i[k][i], torque_j[k][i] (k over
/// Dim and over the angular components). `Vectors` indexes as Scalar* [k] or Scalar [k][n].
template <class Scalar, int Dim, class Vectors, class Angulars>
void store_result(const contact_result<Scalar, Dim>& r, Vectors& force, Angulars& torque_i,
                  Angulars& torque_j, std::size_t i) noexcept {
  for (int k = 0; k < Dim; ++k) force[k][i] = r.force[k];
  if constexpr (Dim == 3) {
    for (int k = 0; k < 3; ++k) {
      torque_i[k][i] = r.torque_i[k];
      torque_j[k][i] = r.torque_j[k];
    }
  } else {
    torque_i[0][i] = r.torque_i;
    torque_j[0][i] = r.torque_j;
  }
}

/// The scalar contact i of a batch, through contact::evaluate (the tail of the loop).
template <class Normal, int Dim>
void batch_contact_one(const contact<Normal, cundall_strack<typename Normal::scalar_type, Dim>>& c,
                       std::size_t i, const batch_geometry<typename Normal::scalar_type, Dim>& g,
                       typename Normal::scalar_type dt,
                       const batch_contact_history<typename Normal::scalar_type, Dim>& h,
                       const batch_contact_result<typename Normal::scalar_type, Dim>& out) noexcept {
  using S = typename Normal::scalar_type;
  contact_geometry<S, Dim> one{};
  for (int k = 0; k < Dim; ++k) {
    one.normal[k] = g.normal[k][i];
    one.tangential_velocity[k] = g.tangential_velocity[k][i];
  }
  one.overlap = g.overlap[i];
  one.overlap_rate = g.overlap_rate[i];
  one.arm_i = g.arm_i[i];
  one.arm_j = g.arm_j[i];
  one.effective_mass = g.effective_mass[i];
  one.effective_radius = S(0);  // not read by a normal + tangential contact
  one.relative_rotation = zero_angular<S, Dim>();
  const contact_result<S, Dim> r = evaluate_with_array_history(c, one, dt, h, i);
  store_result(r, out.force, out.torque_i, out.torque_j, i);
  out.normal_force[i] = r.normal_force;
}

/// One packet of contacts through contact<Normal, cundall_strack>::evaluate (contact.hpp steps
/// 1–2; tangential.hpp steps 1–4), branch-free; the body of batch_evaluate and of
/// batch_evaluate_pairs. In: the geometry's fields as packets; in and out: δ_0 (hysteretic law)
/// and ξ; out: force on i, torques on i and j, N. Lanes with δ ≤ 0 (or NaN) give zeros and fresh
/// histories, whatever their other fields hold.
template <class Normal, int Dim>
struct packet_contact {
  using S = typename Normal::scalar_type;
  using P = typename packet_info<S>::packet;
  static constexpr int A = Dim == 3 ? 3 : 1;
  static constexpr bool has_history = packet_normal<Normal>::has_history;
  packet_normal<Normal> normal;
  coulomb_limit limit;
  P zero, one, kt, gt, mu, nc, step;

  packet_contact(const contact<Normal, cundall_strack<S, Dim>>& c, S dt) noexcept
      : normal(c.normal()),
        limit(c.tangential().parameters().limit),
        zero(Eigen::internal::pset1<P>(S(0))),
        one(Eigen::internal::pset1<P>(S(1))),
        kt(Eigen::internal::pset1<P>(c.tangential().parameters().stiffness)),
        gt(Eigen::internal::pset1<P>(c.tangential().parameters().damping)),
        mu(Eigen::internal::pset1<P>(c.tangential().parameters().friction)),
        nc(Eigen::internal::pset1<P>(c.normal().adhesion())),
        step(Eigen::internal::pset1<P>(dt)) {}

  COHESIVE_INLINE void operator()(const P (&nv)[Dim], const P& d, const P& rate, const P (&vt)[Dim], const P& ai,
                  const P& aj, const P& m, P& d0, P (&xi)[Dim], P (&force)[Dim], P (&ti)[A],
                  P (&tj)[A], P& normal_force) const noexcept {
    using namespace Eigen::internal;
    const P contact = pcmp_lt(zero, d);
    // 1. normal (contact.hpp step 1)
    P elastic, damping;
    normal.parts(d, rate, m, d0, elastic, damping);
    const P total = padd(elastic, damping);
    // 2. tangential (tangential.hpp steps 1–4)
    P xn = zero, old2 = zero;
    for (int k = 0; k < Dim; ++k) {
      xn = padd(xn, pmul(xi[k], nv[k]));
      old2 = padd(old2, pmul(xi[k], xi[k]));
    }
    P new2 = zero;
    for (int k = 0; k < Dim; ++k) {
      xi[k] = psub(xi[k], pmul(xn, nv[k]));
      new2 = padd(new2, pmul(xi[k], xi[k]));
    }
    // step 1: rescaled to the old length; ξ = 0 where the projection vanished
    const P rescale = pand(pcmp_lt(zero, new2), exact_sqrt(pdiv(old2, new2)));
    const P mg = pmul(m, gt);
    P f[Dim];
    P f2 = zero;
    for (int k = 0; k < Dim; ++k) {
      xi[k] = padd(pmul(xi[k], rescale), pmul(vt[k], step));         // step 2
      f[k] = psub(pnegate(pmul(kt, xi[k])), pmul(mg, vt[k]));        // step 3
      f2 = padd(f2, pmul(f[k], f[k]));
    }
    const P f_max = pmul(mu, packet_critical_normal_force<S>(limit, elastic, nc));
    const P slip = pcmp_lt(pmul(f_max, f_max), f2);                  // step 4
    const P f_scale = pselect(slip, pdiv(f_max, exact_sqrt(f2)), one);
    P xi2 = zero;
    for (int k = 0; k < Dim; ++k) {
      f[k] = pmul(f[k], f_scale);
      xi2 = padd(xi2, pmul(xi[k], xi[k]));
    }
    const P spring_force = pmul(kt, exact_sqrt(xi2));
    const P shorten = pand(slip, pcmp_lt(f_max, spring_force));
    const P xi_scale = pselect(shorten, pdiv(f_max, spring_force), one);
    for (int k = 0; k < Dim; ++k) {
      xi[k] = pand(contact, pmul(xi[k], xi_scale));
      f[k] = pand(contact, f[k]);
      force[k] = padd(pand(contact, pmul(total, nv[k])), f[k]);
    }
    // torques −a_i n × F_t and −a_j n × F_t (contact.hpp step 2); masked, so that the unread
    // fields of a lane out of contact (even NaN) leave zeros
    if constexpr (Dim == 3) {
      const P nxf[3] = {psub(pmul(nv[1], f[2]), pmul(nv[2], f[1])),
                        psub(pmul(nv[2], f[0]), pmul(nv[0], f[2])),
                        psub(pmul(nv[0], f[1]), pmul(nv[1], f[0]))};
      for (int k = 0; k < 3; ++k) {
        ti[k] = pand(contact, pnegate(pmul(ai, nxf[k])));
        tj[k] = pand(contact, pnegate(pmul(aj, nxf[k])));
      }
    } else {
      const P nxf = psub(pmul(nv[0], f[1]), pmul(nv[1], f[0]));
      ti[0] = pand(contact, pnegate(pmul(ai, nxf)));
      tj[0] = pand(contact, pnegate(pmul(aj, nxf)));
    }
    normal_force = pand(contact, total);
    if constexpr (has_history) d0 = pand(contact, d0);
  }
};

}  // namespace detail

/// contact<Normal, cundall_strack>::evaluate over n contacts stored as arrays: the same steps
/// (contact.hpp 1–2; tangential.hpp 1–4), lane by lane, branch-free:
///   N = N_el + N_damp;  ξ ← ξ − (ξ·n) n rescaled to |ξ| (0 if ξ ∥ n);  ξ ← ξ + v_t dt;
///   F_t = −k_t ξ − m_eff γ_t v_t;  on |F_t| > μ F_n,crit: F_t ← μ F_n,crit F_t/|F_t| and
///   ξ ← ξ min(1, μ F_n,crit/(k_t |ξ|));  force on i N n + F_t, torques −a_i n × F_t, −a_j n × F_t.
/// δ ≤ 0 (or NaN) gives zeros and fresh histories. The arrays may not overlap one another.
template <class Normal, int Dim>
void batch_evaluate(const contact<Normal, cundall_strack<typename Normal::scalar_type, Dim>>& c,
                    std::size_t n, const batch_geometry<typename Normal::scalar_type, Dim>& g,
                    typename Normal::scalar_type dt,
                    const batch_contact_history<typename Normal::scalar_type, Dim>& h,
                    const batch_contact_result<typename Normal::scalar_type, Dim>& out) noexcept {
  static_assert(Dim == 2 || Dim == 3, "contacts are 2D or 3D");
  using S = typename Normal::scalar_type;
  using info = detail::packet_info<S>;
  std::size_t i = 0;
  if constexpr (info::vectorised) {
    using namespace Eigen::internal;
    using P = typename info::packet;
    using kernel_type = detail::packet_contact<Normal, Dim>;
    constexpr int A = kernel_type::A;
    const kernel_type kernel(c, dt);
    for (; i + info::width <= n; i += info::width) {
      P nv[Dim], vt[Dim], xi[Dim], force[Dim], ti[A], tj[A], normal_force;
      for (int k = 0; k < Dim; ++k) {
        nv[k] = ploadu<P>(g.normal[k] + i);
        vt[k] = ploadu<P>(g.tangential_velocity[k] + i);
        xi[k] = ploadu<P>(h.spring[k] + i);
      }
      P d0 = kernel.zero;
      if constexpr (kernel_type::has_history) d0 = ploadu<P>(h.unloading_offset + i);
      kernel(nv, ploadu<P>(g.overlap + i), ploadu<P>(g.overlap_rate + i), vt,
             ploadu<P>(g.arm_i + i), ploadu<P>(g.arm_j + i), ploadu<P>(g.effective_mass + i), d0,
             xi, force, ti, tj, normal_force);
      for (int k = 0; k < Dim; ++k) {
        pstoreu(h.spring[k] + i, xi[k]);
        pstoreu(out.force[k] + i, force[k]);
      }
      for (int k = 0; k < A; ++k) {
        pstoreu(out.torque_i[k] + i, ti[k]);
        pstoreu(out.torque_j[k] + i, tj[k]);
      }
      pstoreu(out.normal_force + i, normal_force);
      if constexpr (kernel_type::has_history) pstoreu(h.unloading_offset + i, d0);
    }
  }
  for (; i < n; ++i) detail::batch_contact_one(c, i, g, dt, h, out);
}

// ---- whole contacts from a host's pair list ------------------------------------------------

/// A host's atom arrays, atom after atom (LAMMPS's x[i][k], v, omega, f, torque): Dim scalars
/// per atom for the position, the velocity and the force, 3 in 3D and 1 in 2D for the angular
/// velocity and the torque; one scalar per atom for the radius and the mass. `force` and
/// `torque` are accumulated into, not overwritten.
template <class Scalar, int Dim>
struct batch_atoms {
  static constexpr int angular_components = Dim == 3 ? 3 : 1;
  const Scalar* position;
  const Scalar* velocity;
  const Scalar* angular_velocity;
  const Scalar* radius;
  const Scalar* mass;
  Scalar* force;
  Scalar* torque;
};

namespace detail {

/// One block of pairs gathered into lanes: the differences d = x_i − x_j and Δv = v_i − v_j,
/// both spins, radii and masses in; the forces and torques out. Small enough for L1 (a 3D
/// double block is 12.8 kB), aligned for packet loads.
template <class Scalar, int Dim>
struct pair_block {
  static constexpr std::size_t size = 64;
  static constexpr int A = Dim == 3 ? 3 : 1;
  alignas(64) Scalar d[Dim][size];
  alignas(64) Scalar dv[Dim][size];
  alignas(64) Scalar wi[A][size];
  alignas(64) Scalar wj[A][size];
  alignas(64) Scalar ri[size];
  alignas(64) Scalar rj[size];
  alignas(64) Scalar mi[size];
  alignas(64) Scalar mj[size];
  alignas(64) Scalar force[Dim][size];
  alignas(64) Scalar ti[A][size];
  alignas(64) Scalar tj[A][size];
};

/// Pairs base … base + m − 1 of the list gathered into the block's lanes: the differences
/// x_i − x_j and v_i − v_j (make_geometry's first operations), both spins, radii and masses.
template <class Scalar, int Dim, class Index>
void gather_block(pair_block<Scalar, Dim>& b, const Index* first, const Index* second,
                  const batch_atoms<Scalar, Dim>& atoms, std::size_t base, std::size_t m) noexcept {
  constexpr std::size_t A = static_cast<std::size_t>(pair_block<Scalar, Dim>::A), D = Dim;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = static_cast<std::size_t>(first[base + k]);
    const std::size_t j = static_cast<std::size_t>(second[base + k]);
    for (std::size_t q = 0; q < D; ++q) {
      b.d[q][k] = atoms.position[D * i + q] - atoms.position[D * j + q];
      b.dv[q][k] = atoms.velocity[D * i + q] - atoms.velocity[D * j + q];
    }
    for (std::size_t q = 0; q < A; ++q) {
      b.wi[q][k] = atoms.angular_velocity[A * i + q];
      b.wj[q][k] = atoms.angular_velocity[A * j + q];
    }
    b.ri[k] = atoms.radius[i];
    b.rj[k] = atoms.radius[j];
    b.mi[k] = atoms.mass[i];
    b.mj[k] = atoms.mass[j];
  }
}

/// The packet kernel batch_evaluate_pairs builds once per call; nothing for a scalar type
/// without packets (long double), which takes the scalar path throughout.
struct no_packet_kernel {
  template <class Contact, class Scalar>
  no_packet_kernel(const Contact&, Scalar) noexcept {}
};
template <class Normal, int Dim>
using pair_kernel = std::conditional_t<packet_info<typename Normal::scalar_type>::vectorised,
                                       packet_contact<Normal, Dim>, no_packet_kernel>;

/// Contact c of a block through the scalar make_geometry (geometry_from_differences) and
/// contact::evaluate: the tail of a block, and a packet with a lane out of the common range.
template <class Normal, int Dim>
void pair_one(const contact<Normal, cundall_strack<typename Normal::scalar_type, Dim>>& c,
              pair_block<typename Normal::scalar_type, Dim>& b, std::size_t k,
              typename Normal::scalar_type dt,
              const batch_contact_history<typename Normal::scalar_type, Dim>& h,
              std::size_t pair) noexcept {
  using S = typename Normal::scalar_type;
  vector_t<S, Dim> d, dv;
  for (int q = 0; q < Dim; ++q) {
    d[q] = b.d[q][k];
    dv[q] = b.dv[q][k];
  }
  angular_t<S, Dim> wi, wj;
  if constexpr (Dim == 3) {
    for (int q = 0; q < 3; ++q) {
      wi[q] = b.wi[q][k];
      wj[q] = b.wj[q][k];
    }
  } else {
    wi = b.wi[0][k];
    wj = b.wj[0][k];
  }
  const contact_geometry<S, Dim> g =
      geometry_from_differences<S, Dim>(d, dv, wi, wj, b.ri[k], b.rj[k], b.mi[k], b.mj[k]);
  store_result(evaluate_with_array_history(c, g, dt, h, pair), b.force, b.ti, b.tj, k);
}

/// Packet k..k+width of a block: make_geometry (geometry_from_differences) in lanes, then the
/// contact. Returns false, computing nothing, if a lane leaves make_geometry's common path
/// (|d|² outside square_range, a NaN, or an infinite mass), which the caller then takes lane by
/// lane through pair_one.
template <class Normal, int Dim>
COHESIVE_INLINE bool pair_packet(const packet_contact<Normal, Dim>& kernel,
                 pair_block<typename Normal::scalar_type, Dim>& b, std::size_t k,
                 const batch_contact_history<typename Normal::scalar_type, Dim>& h,
                 std::size_t pair) noexcept {
  using namespace Eigen::internal;
  using S = typename Normal::scalar_type;
  using P = typename packet_info<S>::packet;
  constexpr int A = Dim == 3 ? 3 : 1;
  const P zero = kernel.zero;
  P d[Dim], sum = zero;
  for (int q = 0; q < Dim; ++q) {
    d[q] = pload<P>(b.d[q] + k);
    sum = padd(sum, pmul(d[q], d[q]));
  }
  const P mi = pload<P>(b.mi + k), mj = pload<P>(b.mj + k);
  // make_geometry's common path: tiny < |d|² < huge (stable_norm's sqrt of the sum, 1/r for n)
  // and finite or non-positive masses (harmonic's formula, not its infinite-mass limit)
  const P in_range = pand(pcmp_lt(pset1<P>(square_range<S>::tiny()), sum),
                          pcmp_lt(sum, pset1<P>(square_range<S>::huge())));
  const P infinite_i = pandnot(pcmp_lt(zero, mi), pcmp_eq(psub(mi, mi), zero));
  const P infinite_j = pandnot(pcmp_lt(zero, mj), pcmp_eq(psub(mj, mj), zero));
  if (lane_any(por(pandnot(ptrue(sum), in_range), por(infinite_i, infinite_j)))) return false;
  const P r = exact_sqrt(sum);
  const P inverse = pdiv(kernel.one, r);
  P nv[Dim];
  for (int q = 0; q < Dim; ++q) nv[q] = pmul(d[q], inverse);
  const P ri = pload<P>(b.ri + k), rj = pload<P>(b.rj + k);
  const P overlap = psub(padd(ri, rj), r);
  const P half_overlap = pmul(overlap, pset1<P>(S(0.5)));  // δ/2, exact as the scalar δ/2
  const P ai = psub(ri, half_overlap), aj = psub(rj, half_overlap);
  // v_c = Δv − (a_i ω_i + a_j ω_j) × n; δ̇ = −v_c·n; v_t = v_c − (v_c·n) n
  P vc[Dim];
  if constexpr (Dim == 3) {
    P w[3];
    for (int q = 0; q < 3; ++q)
      w[q] = padd(pmul(ai, pload<P>(b.wi[q] + k)), pmul(aj, pload<P>(b.wj[q] + k)));
    const P wxn[3] = {psub(pmul(w[1], nv[2]), pmul(w[2], nv[1])),
                      psub(pmul(w[2], nv[0]), pmul(w[0], nv[2])),
                      psub(pmul(w[0], nv[1]), pmul(w[1], nv[0]))};
    for (int q = 0; q < 3; ++q) vc[q] = psub(pload<P>(b.dv[q] + k), wxn[q]);
  } else {
    const P w = padd(pmul(ai, pload<P>(b.wi[0] + k)), pmul(aj, pload<P>(b.wj[0] + k)));
    vc[0] = psub(pload<P>(b.dv[0] + k), pnegate(pmul(w, nv[1])));
    vc[1] = psub(pload<P>(b.dv[1] + k), pmul(w, nv[0]));
  }
  P vn = pmul(vc[0], nv[0]);
  for (int q = 1; q < Dim; ++q) vn = padd(vn, pmul(vc[q], nv[q]));
  P vt[Dim];
  for (int q = 0; q < Dim; ++q) vt[q] = psub(vc[q], pmul(vn, nv[q]));
  // m_eff = lo (hi/(lo + hi)), lo the smaller (detail::harmonic)
  const P i_smaller = pcmp_lt(mi, mj);
  const P lo = pselect(i_smaller, mi, mj), hi = pselect(i_smaller, mj, mi);
  const P m = pmul(lo, pdiv(hi, padd(lo, hi)));

  P xi[Dim], force[Dim], ti[A], tj[A], normal_force;
  for (int q = 0; q < Dim; ++q) xi[q] = ploadu<P>(h.spring[q] + pair);
  P d0 = zero;
  if constexpr (packet_contact<Normal, Dim>::has_history) d0 = ploadu<P>(h.unloading_offset + pair);
  kernel(nv, overlap, pnegate(vn), vt, ai, aj, m, d0, xi, force, ti, tj, normal_force);
  for (int q = 0; q < Dim; ++q) {
    pstoreu(h.spring[q] + pair, xi[q]);
    pstore(b.force[q] + k, force[q]);
  }
  for (int q = 0; q < A; ++q) {
    pstore(b.ti[q] + k, ti[q]);
    pstore(b.tj[q] + k, tj[q]);
  }
  if constexpr (packet_contact<Normal, Dim>::has_history) pstoreu(h.unloading_offset + pair, d0);
  return true;
}

}  // namespace detail

/// A host's pair loop in SIMD lanes: for each pair p, the contact between atoms first[p] and
/// second[p] as make_geometry + contact<Normal, cundall_strack>::evaluate compute it, with the
/// pair's history in the arrays h at index p, and the results added to the atoms' arrays:
///   force[first] += F, force[second] −= F, torque[first] += τ_i, torque[second] += τ_j.
/// Pairs are taken in blocks of 64: their atoms' fields are gathered into lanes (loads by index;
/// d = x_i − x_j and Δv = v_i − v_j taken on the way), the geometry and the contact computed in
/// packets, and the results added to the atoms pair after pair, in the order of the list, so
/// pairs may share atoms in any order and each atom's sum adds the same per-pair values in the
/// same order as the scalar loop. Those values agree with the scalar loop's to rounding (FMA
/// contraction); pairs out of contact give nothing and fresh histories. The index type is the
/// host's (int for LAMMPS). No array may overlap another, except that the atom arrays are read
/// and added to in place.
template <class Normal, int Dim, class Index>
void batch_evaluate_pairs(
    const contact<Normal, cundall_strack<typename Normal::scalar_type, Dim>>& c, std::size_t n,
    const Index* first, const Index* second,
    const batch_atoms<typename Normal::scalar_type, Dim>& atoms, typename Normal::scalar_type dt,
    const batch_contact_history<typename Normal::scalar_type, Dim>& h) noexcept {
  static_assert(Dim == 2 || Dim == 3, "contacts are 2D or 3D");
  using S = typename Normal::scalar_type;
  using info = detail::packet_info<S>;
  using block_type = detail::pair_block<S, Dim>;
  constexpr std::size_t A = static_cast<std::size_t>(block_type::A), D = Dim;
  static_assert(block_type::size % info::width == 0, "a block holds whole packets");
  block_type b;
  // The first atom's force and torque are summed in registers while consecutive pairs share it
  // (a half neighbour list, LAMMPS's, is grouped by its first atom), in the same order as the
  // scalar loop's additions to memory.
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::size_t run = none;
  S run_force[D] = {}, run_torque[A] = {};
  const auto run_flush = [&]() noexcept {
    if (run == none) return;
    for (std::size_t p = 0; p < D; ++p) atoms.force[D * run + p] = run_force[p];
    for (std::size_t p = 0; p < A; ++p) atoms.torque[A * run + p] = run_torque[p];
  };
  const detail::pair_kernel<Normal, Dim> kernel(c, dt);
  (void)kernel;  // (unused without packets)
  for (std::size_t base = 0; base < n; base += block_type::size) {
    const std::size_t m = n - base < block_type::size ? n - base : block_type::size;
    detail::gather_block(b, first, second, atoms, base, m);
    std::size_t k = 0;
    if constexpr (info::vectorised) {
      for (; k + info::width <= m; k += info::width)
        if (!detail::pair_packet(kernel, b, k, h, base + k))
          for (std::size_t lane = k; lane < k + info::width; ++lane)
            detail::pair_one(c, b, lane, dt, h, base + lane);
    }
    for (; k < m; ++k) detail::pair_one(c, b, k, dt, h, base + k);
    for (std::size_t q = 0; q < m; ++q) {  // scatter, in the order of the list
      const std::size_t i = static_cast<std::size_t>(first[base + q]);
      const std::size_t j = static_cast<std::size_t>(second[base + q]);
      if (i != run) {  // a new run of pairs of one first atom: its sums go to registers
        run_flush();
        run = i;
        for (std::size_t p = 0; p < D; ++p) run_force[p] = atoms.force[D * i + p];
        for (std::size_t p = 0; p < A; ++p) run_torque[p] = atoms.torque[A * i + p];
      }
      for (std::size_t p = 0; p < D; ++p) run_force[p] += b.force[p][q];
      for (std::size_t p = 0; p < A; ++p) run_torque[p] += b.ti[p][q];
      if (j == run) {  // (a pair of an atom with itself: the sums pass through memory)
        run_flush();
        run = none;
      }
      for (std::size_t p = 0; p < D; ++p) atoms.force[D * j + p] -= b.force[p][q];
      for (std::size_t p = 0; p < A; ++p) atoms.torque[A * j + p] += b.tj[p][q];
    }
  }
  run_flush();
}

}  // namespace cohesive
