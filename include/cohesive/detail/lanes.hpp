// cohesive/detail/lanes.hpp: the value type on which every kernel is written once.
//
// A kernel is a template over a value type V that is either the scalar (float, double, long
// double) or `lanes<Scalar>`, a SIMD packet of Scalar with the few operations the kernels need:
// arithmetic, an exact square root, cube roots and sines lane by lane, comparisons that give a
// mask, `select`, `min`, `max`. The scalar API instantiates the kernels on Scalar; the batch
// drivers (batch.hpp, pairs.hpp) instantiate them on lanes<Scalar>. The same expression then
// runs in both, as Eigen's functors hold `operator()` and `packetOp` side by side.
//
// The packets are Eigen's (Eigen/src/Core/GenericPacketMath.h: pmul, pcmp_lt, pselect, ...), which
// map to SSE2, AVX, AVX-512 or NEON as the target allows. These are Eigen internals; this header
// is the one place that touches them.
//
// Square roots are exact (correctly rounded, IEEE 754 §5.4.1). Eigen's psqrt under its default
// EIGEN_FAST_MATH is an rsqrt estimate plus one Newton step for float, and for double under
// AVX-512 (a few ulps; subnormals flushed, NaN at +inf), so sqrt calls sqrtps/sqrtpd
// (_mm*_sqrt_p*) directly, and lane by lane std::sqrt elsewhere.
//
// Kernels call the operations unqualified (`sqrt(x)` after `using std::sqrt;`, `select(m, a,
// b)`, `max(a, b)`): for the scalar, math.hpp's functions; for lanes, the friends below, found by
// argument-dependent lookup.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "../config.hpp"
#include "../math.hpp"
#include "../geometry.hpp"
#include "../normal_law.hpp"

namespace cohesive {
namespace detail {

/// Whether Scalar has SIMD packets on this target, and how many lanes they hold.
template <class Scalar>
struct packet_info {
  using packet = typename Eigen::internal::packet_traits<Scalar>::type;
  static constexpr bool vectorised = Eigen::internal::packet_traits<Scalar>::Vectorizable;
  static constexpr std::size_t width =
      vectorised ? static_cast<std::size_t>(Eigen::internal::unpacket_traits<packet>::size) : 1;
};

/// The lanes of a packet in an array: the generic fallbacks below work lane by lane.
template <class Packet>
struct lane_array {
  using scalar = typename Eigen::internal::unpacket_traits<Packet>::type;
  static constexpr int width = Eigen::internal::unpacket_traits<Packet>::size;
  scalar v[width];
  explicit lane_array(const Packet& p) noexcept { Eigen::internal::pstoreu(v, p); }
};

/// Correctly rounded square root of every lane.
template <class Packet>
inline Packet exact_sqrt(const Packet& x) noexcept {
  lane_array<Packet> a(x);
  for (auto& lane : a.v) lane = std::sqrt(lane);
  return Eigen::internal::ploadu<Packet>(a.v);
}

/// Whether any lane of a mask is set (Eigen's generic predux_any sums the lanes, and its
/// AVX-512 horizontal sum trips a GCC 12 maybe-uninitialized warning, PR 105593).
template <class Packet>
inline bool any_lane(const Packet& mask) noexcept {
  const lane_array<Packet> a(mask);
  bool any = false;
  for (const auto lane : a.v) any = any || lane != lane || lane != decltype(lane)(0);
  return any;
}

// The instruction-set ladder, once: exact square root and any-lane test per packet type.
#define COHESIVE_LANE_OPS(PACKET, SQRT, ANY)                                               \
  inline Eigen::internal::PACKET exact_sqrt(const Eigen::internal::PACKET& x) noexcept { \
    return SQRT;                                                                          \
  }                                                                                       \
  inline bool any_lane(const Eigen::internal::PACKET& x) noexcept { return ANY; }
#if defined(EIGEN_VECTORIZE_SSE2)
COHESIVE_LANE_OPS(Packet4f, _mm_sqrt_ps(x), _mm_movemask_ps(x) != 0)
COHESIVE_LANE_OPS(Packet2d, _mm_sqrt_pd(x), _mm_movemask_pd(x) != 0)
#endif
#if defined(EIGEN_VECTORIZE_AVX)
COHESIVE_LANE_OPS(Packet8f, _mm256_sqrt_ps(x), _mm256_movemask_ps(x) != 0)
COHESIVE_LANE_OPS(Packet4d, _mm256_sqrt_pd(x), _mm256_movemask_pd(x) != 0)
#endif
#if defined(EIGEN_VECTORIZE_AVX512)
// (The zero-masked square roots: GCC 12's _mm512_sqrt_p* pass _mm512_undefined_p*(), which it
// then reports as maybe-uninitialized, PR 105593.)
COHESIVE_LANE_OPS(Packet16f, _mm512_maskz_sqrt_ps(static_cast<__mmask16>(0xFFFF), x),
                  _mm512_test_epi32_mask(_mm512_castps_si512(x), _mm512_castps_si512(x)) != 0)
COHESIVE_LANE_OPS(Packet8d, _mm512_maskz_sqrt_pd(static_cast<__mmask8>(0xFF), x),
                  _mm512_test_epi64_mask(_mm512_castpd_si512(x), _mm512_castpd_si512(x)) != 0)
#endif
#undef COHESIVE_LANE_OPS

template <class Scalar>
struct lanes;

/// The result of comparing lanes: all bits set in a lane where the comparison holds.
template <class Scalar>
struct lane_mask {
  using packet = typename packet_info<Scalar>::packet;
  packet bits;

  // && and || so that a kernel reads the same for a bool and for lanes; on lanes both sides are
  // evaluated (there is nothing to short-circuit lane by lane).
  friend lane_mask operator&&(const lane_mask& a, const lane_mask& b) noexcept {
    return {Eigen::internal::pand(a.bits, b.bits)};
  }
  friend lane_mask operator||(const lane_mask& a, const lane_mask& b) noexcept {
    return {Eigen::internal::por(a.bits, b.bits)};
  }
  friend lane_mask operator!(const lane_mask& a) noexcept {
    return {Eigen::internal::pandnot(Eigen::internal::ptrue(a.bits), a.bits)};
  }
  friend bool any(const lane_mask& m) noexcept { return any_lane(m.bits); }
  friend bool all(const lane_mask& m) noexcept { return !any(!m); }
  friend lanes<Scalar> select(const lane_mask& m, const lanes<Scalar>& a,
                              const lanes<Scalar>& b) noexcept {
    return lanes<Scalar>::wrap(Eigen::internal::pselect(m.bits, a.p, b.p));
  }
};

/// A SIMD packet of Scalar, as a value type: `V(x)` broadcasts a scalar.
template <class Scalar>
struct lanes {
  using scalar_type = Scalar;
  using packet = typename packet_info<Scalar>::packet;
  using mask = lane_mask<Scalar>;
  static constexpr std::size_t width = packet_info<Scalar>::width;
  packet p;

  lanes() = default;
  // Broadcast: implicit, so that kernels may write Scalar(2) * x.
  COHESIVE_INLINE lanes(Scalar x) noexcept : p(Eigen::internal::pset1<packet>(x)) {}  // NOLINT
  static COHESIVE_INLINE lanes wrap(const packet& q) noexcept {
    lanes r;
    r.p = q;
    return r;
  }
  static COHESIVE_INLINE lanes load(const Scalar* from) noexcept {
    return wrap(Eigen::internal::ploadu<packet>(from));
  }
  COHESIVE_INLINE void store(Scalar* to) const noexcept { Eigen::internal::pstoreu(to, p); }

  friend lanes operator+(const lanes& a, const lanes& b) noexcept {
    return wrap(Eigen::internal::padd(a.p, b.p));
  }
  friend lanes operator-(const lanes& a, const lanes& b) noexcept {
    return wrap(Eigen::internal::psub(a.p, b.p));
  }
  friend lanes operator*(const lanes& a, const lanes& b) noexcept {
    return wrap(Eigen::internal::pmul(a.p, b.p));
  }
  friend lanes operator/(const lanes& a, const lanes& b) noexcept {
    return wrap(Eigen::internal::pdiv(a.p, b.p));
  }
  /// −a as the scalar's negation: the sign bit flipped (Eigen's AVX-512 pnegate is 0 − a, which
  /// turns −0 into +0 and +0 into +0).
  friend lanes operator-(const lanes& a) noexcept {
    return wrap(Eigen::internal::pxor(a.p, Eigen::internal::pset1<packet>(-Scalar(0))));
  }
  lanes& operator+=(const lanes& b) noexcept { return *this = *this + b; }
  lanes& operator-=(const lanes& b) noexcept { return *this = *this - b; }
  lanes& operator*=(const lanes& b) noexcept { return *this = *this * b; }

  friend mask operator<(const lanes& a, const lanes& b) noexcept {
    return {Eigen::internal::pcmp_lt(a.p, b.p)};
  }
  friend mask operator<=(const lanes& a, const lanes& b) noexcept {
    return {Eigen::internal::pcmp_le(a.p, b.p)};
  }
  friend mask operator>(const lanes& a, const lanes& b) noexcept { return b < a; }
  friend mask operator>=(const lanes& a, const lanes& b) noexcept { return b <= a; }
  friend mask operator==(const lanes& a, const lanes& b) noexcept {
    return {Eigen::internal::pcmp_eq(a.p, b.p)};
  }

  /// math.hpp's max and min lane by lane: a < b ? b : a, so a NaN first argument is kept.
  friend lanes max(const lanes& a, const lanes& b) noexcept { return select(a < b, b, a); }
  friend lanes min(const lanes& a, const lanes& b) noexcept { return select(b < a, b, a); }
  friend lanes sqrt(const lanes& x) noexcept { return wrap(exact_sqrt(x.p)); }
  /// std::cbrt lane by lane (no packet cube root in Eigen): the same bits as the scalar code.
  friend lanes cbrt(const lanes& x) noexcept {
    Scalar a[width];
    x.store(a);
    for (Scalar& lane : a) lane = std::cbrt(lane);
    return load(a);
  }
  /// std::sin lane by lane (Eigen's psin is a polynomial of a few ulps): the scalar's bits.
  friend lanes sin(const lanes& x) noexcept {
    Scalar a[width];
    x.store(a);
    for (Scalar& lane : a) lane = std::sin(lane);
    return load(a);
  }
  friend lanes fabs(const lanes& x) noexcept { return wrap(Eigen::internal::pabs(x.p)); }
  /// Lanes where the mask is clear become +0 (a cheap select against zero).
  friend lanes choose(const mask& m, const lanes& a, const lanes& b) noexcept {
    return select(m, a, b);
  }
  friend lanes keep(const mask& m, const lanes& x) noexcept {
    return wrap(Eigen::internal::pand(m.bits, x.p));
  }
};


/// A vector of Dim lanes: what the kernels need of a vector (+, −, × by a value, components,
/// dot, cross), as Eigen's fixed-size vectors offer them to the scalar code.
template <class V, int Dim>
struct lane_vector {
  V c[Dim];
  COHESIVE_INLINE V& operator[](int k) noexcept { return c[k]; }
  COHESIVE_INLINE const V& operator[](int k) const noexcept { return c[k]; }
  friend lane_vector operator+(const lane_vector& a, const lane_vector& b) noexcept {
    lane_vector r;
    for (int k = 0; k < Dim; ++k) r.c[k] = a.c[k] + b.c[k];
    return r;
  }
  friend lane_vector operator-(const lane_vector& a, const lane_vector& b) noexcept {
    lane_vector r;
    for (int k = 0; k < Dim; ++k) r.c[k] = a.c[k] - b.c[k];
    return r;
  }
  friend lane_vector operator*(const V& s, const lane_vector& a) noexcept {
    lane_vector r;
    for (int k = 0; k < Dim; ++k) r.c[k] = s * a.c[k];
    return r;
  }
  friend lane_vector operator*(const lane_vector& a, const V& s) noexcept {
    lane_vector r;
    for (int k = 0; k < Dim; ++k) r.c[k] = a.c[k] * s;
    return r;
  }
  lane_vector& operator-=(const lane_vector& b) noexcept { return *this = *this - b; }
  /// Σ a_k b_k in the order k = 0, 1, … (as Eigen's fixed-size dot product).
  V dot(const lane_vector& b) const noexcept {
    V s = c[0] * b.c[0];
    for (int k = 1; k < Dim; ++k) s = s + c[k] * b.c[k];
    return s;
  }
  V squaredNorm() const noexcept { return dot(*this); }
  /// a × b: a vector in 3D, the out-of-plane component in 2D (geometry.hpp's cross).
  friend auto cross(const lane_vector& a, const lane_vector& b) noexcept {
    if constexpr (Dim == 3) {
      return lane_vector{{a.c[1] * b.c[2] - a.c[2] * b.c[1], a.c[2] * b.c[0] - a.c[0] * b.c[2],
                          a.c[0] * b.c[1] - a.c[1] * b.c[0]}};
    } else {
      return a.c[0] * b.c[1] - a.c[1] * b.c[0];
    }
  }
};

/// ω × r in 2D (ω the out-of-plane component): (−ω r_y, ω r_x), as geometry.hpp's cross.
template <class V>
COHESIVE_INLINE lane_vector<V, 2> cross(const V& w, const lane_vector<V, 2>& r) noexcept {
  return lane_vector<V, 2>{{-(w * r.c[1]), w * r.c[0]}};
}

template <class Scalar, int Dim>
struct vector_of<lanes<Scalar>, Dim, true> {
  using type = lane_vector<lanes<Scalar>, Dim>;
};

/// contact_geometry on lanes (geometry.hpp's basic_geometry with lane vectors).
template <class Scalar, int Dim>
using lane_geometry =
    basic_geometry<lanes<Scalar>, lane_vector<lanes<Scalar>, Dim>,
                   std::conditional_t<Dim == 3, lane_vector<lanes<Scalar>, 3>, lanes<Scalar>>>;

}  // namespace detail
}  // namespace cohesive
