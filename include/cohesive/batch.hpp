// cohesive/batch.hpp: structure-of-arrays evaluation over n contacts, of the normal laws alone
// and of whole contacts (normal law + Cundall–Strack friction, 2D and 3D).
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

/// The scalar contact i of a batch, through contact::evaluate (the tail of the loop).
template <class Normal, int Dim>
void batch_contact_one(const contact<Normal, cundall_strack<typename Normal::scalar_type, Dim>>& c,
                       std::size_t i, const batch_geometry<typename Normal::scalar_type, Dim>& g,
                       typename Normal::scalar_type dt,
                       const batch_contact_history<typename Normal::scalar_type, Dim>& h,
                       const batch_contact_result<typename Normal::scalar_type, Dim>& out) noexcept {
  using S = typename Normal::scalar_type;
  using C = contact<Normal, cundall_strack<S, Dim>>;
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
  using H = typename C::history_type;
  H hist{};
  typename cundall_strack<S, Dim>::history_type spring_scratch{};
  auto& spring = hist.H::tangential_slot::ref(spring_scratch);
  for (int k = 0; k < Dim; ++k) spring.spring[k] = h.spring[k][i];
  typename Normal::history_type normal_scratch{};
  auto& hn = hist.H::normal_slot::ref(normal_scratch);
  if constexpr (!std::is_empty<typename Normal::history_type>::value)
    hn.unloading_offset = h.unloading_offset[i];
  const contact_result<S, Dim> r = c.evaluate(one, dt, hist);
  for (int k = 0; k < Dim; ++k) {
    out.force[k][i] = r.force[k];
    h.spring[k][i] = spring.spring[k];
  }
  if constexpr (Dim == 3) {
    for (int k = 0; k < 3; ++k) {
      out.torque_i[k][i] = r.torque_i[k];
      out.torque_j[k][i] = r.torque_j[k];
    }
  } else {
    out.torque_i[0][i] = r.torque_i;
    out.torque_j[0][i] = r.torque_j;
  }
  out.normal_force[i] = r.normal_force;
  if constexpr (!std::is_empty<typename Normal::history_type>::value)
    h.unloading_offset[i] = hn.unloading_offset;
}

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
    const detail::packet_normal<Normal> normal(c.normal());
    const typename cundall_strack<S, Dim>::params& t = c.tangential().parameters();
    const P zero = pset1<P>(S(0)), one = pset1<P>(S(1));
    const P kt = pset1<P>(t.stiffness), gt = pset1<P>(t.damping), mu = pset1<P>(t.friction);
    const P nc = pset1<P>(c.normal().adhesion()), step = pset1<P>(dt);
    for (; i + info::width <= n; i += info::width) {
      const P d = ploadu<P>(g.overlap + i);
      const P contact = pcmp_lt(zero, d);
      const P m = ploadu<P>(g.effective_mass + i);
      // 1. normal (contact.hpp step 1)
      P d0 = zero, elastic, damping;
      if constexpr (detail::packet_normal<Normal>::has_history)
        d0 = ploadu<P>(h.unloading_offset + i);
      normal.parts(d, ploadu<P>(g.overlap_rate + i), m, d0, elastic, damping);
      const P total = padd(elastic, damping);
      // 2. tangential (tangential.hpp steps 1–4)
      P nv[Dim], xi[Dim], vt[Dim];
      P xn = zero, old2 = zero;
      for (int k = 0; k < Dim; ++k) {
        nv[k] = ploadu<P>(g.normal[k] + i);
        xi[k] = ploadu<P>(h.spring[k] + i);
        vt[k] = ploadu<P>(g.tangential_velocity[k] + i);
        xn = padd(xn, pmul(xi[k], nv[k]));
        old2 = padd(old2, pmul(xi[k], xi[k]));
      }
      P new2 = zero;
      for (int k = 0; k < Dim; ++k) {
        xi[k] = psub(xi[k], pmul(xn, nv[k]));
        new2 = padd(new2, pmul(xi[k], xi[k]));
      }
      // step 1: rescaled to the old length; ξ = 0 where the projection vanished
      const P rescale = pand(pcmp_lt(zero, new2), detail::exact_sqrt(pdiv(old2, new2)));
      const P mg = pmul(m, gt);
      P f[Dim];
      P f2 = zero;
      for (int k = 0; k < Dim; ++k) {
        xi[k] = padd(pmul(xi[k], rescale), pmul(vt[k], step));         // step 2
        f[k] = psub(pnegate(pmul(kt, xi[k])), pmul(mg, vt[k]));        // step 3
        f2 = padd(f2, pmul(f[k], f[k]));
      }
      const P f_max = pmul(mu, detail::packet_critical_normal_force<S>(t.limit, elastic, nc));
      const P slip = pcmp_lt(pmul(f_max, f_max), f2);                  // step 4
      const P f_scale = pselect(slip, pdiv(f_max, detail::exact_sqrt(f2)), one);
      P xi2 = zero;
      for (int k = 0; k < Dim; ++k) {
        f[k] = pmul(f[k], f_scale);
        xi2 = padd(xi2, pmul(xi[k], xi[k]));
      }
      const P spring_force = pmul(kt, detail::exact_sqrt(xi2));
      const P shorten = pand(slip, pcmp_lt(f_max, spring_force));
      const P xi_scale = pselect(shorten, pdiv(f_max, spring_force), one);
      P force[Dim];
      for (int k = 0; k < Dim; ++k) {
        pstoreu(h.spring[k] + i, pand(contact, pmul(xi[k], xi_scale)));
        force[k] = pand(contact, f[k]);
        pstoreu(out.force[k] + i, padd(pand(contact, pmul(total, nv[k])), force[k]));
      }
      // torques −a_i n × F_t and −a_j n × F_t (contact.hpp step 2); masked, so that the
      // unread fields of a lane out of contact (even NaN) leave zeros
      const P ai = ploadu<P>(g.arm_i + i), aj = ploadu<P>(g.arm_j + i);
      if constexpr (Dim == 3) {
        const P nxf[3] = {psub(pmul(nv[1], force[2]), pmul(nv[2], force[1])),
                          psub(pmul(nv[2], force[0]), pmul(nv[0], force[2])),
                          psub(pmul(nv[0], force[1]), pmul(nv[1], force[0]))};
        for (int k = 0; k < 3; ++k) {
          pstoreu(out.torque_i[k] + i, pand(contact, pnegate(pmul(ai, nxf[k]))));
          pstoreu(out.torque_j[k] + i, pand(contact, pnegate(pmul(aj, nxf[k]))));
        }
      } else {
        const P nxf = psub(pmul(nv[0], force[1]), pmul(nv[1], force[0]));
        pstoreu(out.torque_i[0] + i, pand(contact, pnegate(pmul(ai, nxf))));
        pstoreu(out.torque_j[0] + i, pand(contact, pnegate(pmul(aj, nxf))));
      }
      pstoreu(out.normal_force + i, pand(contact, total));
      if constexpr (detail::packet_normal<Normal>::has_history)
        pstoreu(h.unloading_offset + i, pand(contact, d0));
    }
  }
  for (; i < n; ++i) detail::batch_contact_one(c, i, g, dt, h, out);
}

}  // namespace cohesive
