// cohesive/math.hpp: the few numerical helpers every kernel shares.
//
// All of them are total, branch-light and usable on a device. `sqrt_nonneg` is the guard
// against a rounding-negative argument (for instance k(δ − δ_0) evaluated a few ulps below
// zero); it never returns NaN for a finite argument.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "config.hpp"

namespace cohesive {

namespace detail {

template <class Scalar>
COHESIVE_HD constexpr Scalar max(Scalar a, Scalar b) noexcept { return a < b ? b : a; }

template <class Scalar>
COHESIVE_HD constexpr Scalar min(Scalar a, Scalar b) noexcept { return b < a ? b : a; }

/// c ? a : b without a jump. GCC 12 compiles a ternary on doubles that the vectoriser does not
/// take to a conditional jump, which a choice that depends on the data mispredicts (the
/// hysteretic law's line: 2.7–8 times slower than a branch-free loop in bench_matrix beyond L1).
/// On the host, float and double select their bit patterns through an integer mask (exact for
/// every value, NaN, ±inf and −0 included); on a device, and for other types, the ternary
/// (nvcc emits a select).
template <class Scalar>
COHESIVE_HD inline Scalar select(bool c, Scalar a, Scalar b) noexcept {
#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__)
  return c ? a : b;
#else
  if constexpr (std::is_same<Scalar, double>::value || std::is_same<Scalar, float>::value) {
    using bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
    static_assert(sizeof(bits) == sizeof(Scalar), "IEEE binary32 or binary64");
    bits x, y;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    const bits mask = static_cast<bits>(bits(0) - static_cast<bits>(c));
    const bits r = static_cast<bits>((x & mask) | (y & static_cast<bits>(~mask)));
    Scalar out;
    std::memcpy(&out, &r, sizeof out);
    return out;
  } else {
    return c ? a : b;
  }
#endif
}

/// c ? a : b, as a ternary (branch-free where the compiler sees a min or max). The lane type
/// of detail/lanes.hpp has its own, a select.
template <class Scalar>
COHESIVE_HD constexpr Scalar choose(bool c, Scalar a, Scalar b) noexcept {
  return c ? a : b;
}

/// x limited to [lo, hi]; the caller guarantees lo <= hi.
template <class Scalar>
COHESIVE_HD constexpr Scalar clamp(Scalar x, Scalar lo, Scalar hi) noexcept {
  return min(max(x, lo), hi);
}

/// sqrt(max(x, 0)): no NaN from a rounding-negative argument.
template <class Scalar>
COHESIVE_HD inline Scalar sqrt_nonneg(Scalar x) noexcept {
  using std::sqrt;
  return sqrt(max(x, Scalar(0)));
}

/// Where a sum of squares of Scalar is safe to take a square root of: above `tiny()` no square
/// that underflowed matters (it is below tiny() × ε), below `huge()` none overflowed. Literal
/// powers of two (usable in device code, unlike std::numeric_limits); a type other than float
/// uses double's bounds, which are conservative for long double.
template <class Scalar>
struct square_range {
  COHESIVE_HD static constexpr Scalar tiny() noexcept { return static_cast<Scalar>(0x1p-960); }
  COHESIVE_HD static constexpr Scalar huge() noexcept { return static_cast<Scalar>(0x1p+1000); }
};
template <>
struct square_range<float> {
  COHESIVE_HD static constexpr float tiny() noexcept { return 0x1p-100f; }
  COHESIVE_HD static constexpr float huge() noexcept { return 0x1p+120f; }
};

/// stable_norm's rare path, kept out of line so that the common path inlines small.
template <class Vector>
COHESIVE_HD inline typename Vector::Scalar stable_norm_scaled(const Vector& v,
                                                             typename Vector::Scalar sum) noexcept {
  using S = typename Vector::Scalar;
  using std::sqrt;
  if (sum != sum) return sum;  // a NaN component
  const S scale = v.cwiseAbs().maxCoeff();
  if (!(scale > S(0)) || scale + scale == scale) return scale;  // 0, or an infinite component
  return scale * sqrt((v / scale).squaredNorm());
}

/// |v| = sqrt(Σ v_k²) without under- or overflow of the squares (Blue 1978, the scaling idea of
/// LAPACK's xNRM2): Eigen's norm() bit for bit when the squared norm lies in square_range
/// (the common case: one comparison more), otherwise s |v/s| with s = max |v_k|. NaN if a
/// component is NaN, +inf if one is infinite. `Vector` is an Eigen vector (the header needs no
/// Eigen include: only the vector layer instantiates this).
template <class Vector>
COHESIVE_HD COHESIVE_INLINE typename Vector::Scalar stable_norm(const Vector& v) noexcept {
  using S = typename Vector::Scalar;
  using std::sqrt;
  const S sum = v.squaredNorm();
  if (sum > square_range<S>::tiny() && sum < square_range<S>::huge()) return sqrt(sum);
  return stable_norm_scaled(v, sum);
}

/// π in the precision of Scalar.
/// a b c multiplied largest by smallest first, then by the middle one: finite (and not flushed
/// to zero) wherever the product is, unless two factors alone leave the range.
template <class Scalar>
COHESIVE_HD inline Scalar product3(Scalar a, Scalar b, Scalar c) noexcept {
  using std::fabs;
  if (fabs(a) < fabs(b)) { const Scalar t = a; a = b; b = t; }  // |a| ≥ |b|
  if (fabs(b) < fabs(c)) { const Scalar t = b; b = c; c = t; }  // |b| ≥ |c|
  if (fabs(a) < fabs(b)) { const Scalar t = a; a = b; b = t; }  // |a| ≥ |b| ≥ |c|
  return (a * c) * b;
}

template <class Scalar>
COHESIVE_HD constexpr Scalar pi() noexcept {
  return static_cast<Scalar>(3.141592653589793238462643383279502884L);
}

/// +∞ in Scalar (host analysis code).
template <class Scalar>
constexpr Scalar infinity() noexcept {
  return std::numeric_limits<Scalar>::infinity();
}

/// Largest product γ_rate · dt allowed by `recommended_time_step`.
constexpr long double max_damping_step = 0.1L;

/// The explicit time-step rule shared by all laws (docs/models.md, "Time step"):
/// dt = min(t_el / N, 0.1 / γ_rate), with t_el = π sqrt(m_eff / k_max) the half period of the
/// stiffest linear spring the law presents, γ_rate the largest velocity-relaxation rate of its
/// dashpot, and N the law's steps per half period (its `steps_per_half_period`, chosen from the
/// velocity-Verlet study of docs/collision.md so that restitution and v_c are within 1%).
template <class Scalar>
inline Scalar explicit_time_step(Scalar k_max, Scalar effective_mass, Scalar damping_rate,
                                 int steps_per_half_period) noexcept {
  using std::sqrt;
  const Scalar t_el = pi<Scalar>() * sqrt(effective_mass / k_max);
  const Scalar dt_el = t_el / Scalar(steps_per_half_period);
  if (!(damping_rate > Scalar(0))) return dt_el;
  return min(dt_el, static_cast<Scalar>(max_damping_step) / damping_rate);
}

/// Damped linear oscillator m_eff x'' + m_eff γ x' + k x = 0 started at x = 0 with x' = v > 0:
/// time until x returns to 0, π / sqrt(k/m_eff − γ²/4); +∞ when critically or over-damped.
/// NaN for a negative or NaN mass (outside the domain m_eff ≥ 0; 0 when m_eff = 0).
template <class Scalar>
inline Scalar linear_contact_time(Scalar k, Scalar effective_mass, Scalar damping) noexcept {
  using std::sqrt;
  if (effective_mass < Scalar(0) || effective_mass != effective_mass)
    return std::numeric_limits<Scalar>::quiet_NaN();
  const Scalar omega_d2 = k / effective_mass - damping * damping / Scalar(4);
  if (!(omega_d2 > Scalar(0))) return infinity<Scalar>();
  return pi<Scalar>() / sqrt(omega_d2);
}

/// Restitution of the same oscillator (separation at x = 0): exp(−π ζ / sqrt(1 − ζ²)) with
/// ζ = γ / (2 sqrt(k/m_eff)); 0 when ζ >= 1 (the pair never separates). NaN for a negative or
/// NaN mass (outside the domain, not a plausible "overdamped" 0); 1 for m_eff = 0.
template <class Scalar>
inline Scalar linear_restitution(Scalar k, Scalar effective_mass, Scalar damping) noexcept {
  using std::exp;
  using std::sqrt;
  if (effective_mass < Scalar(0) || effective_mass != effective_mass)
    return std::numeric_limits<Scalar>::quiet_NaN();
  const Scalar zeta = damping / (Scalar(2) * sqrt(k / effective_mass));
  if (!(zeta < Scalar(1))) return Scalar(0);
  return exp(-pi<Scalar>() * zeta / sqrt((Scalar(1) - zeta) * (Scalar(1) + zeta)));
}

}  // namespace detail
}  // namespace cohesive
