// fuzz/fuzz_support.hpp: turning libFuzzer's bytes into parameters and inputs.
//
// `byte_source` reads the input front to back; once it runs dry every read returns 0, so that
// every byte string is a valid (deterministic) test. Parameters are drawn so that they are valid
// for the law (log-uniform over wide ranges, with the edges 0, denorm_min, min and max mixed in);
// kernel inputs are drawn from anything at all: raw bit patterns (NaN, ±inf, subnormals), huge
// values, zero and negative overlaps, sign flips, small random walks that reuse one history, the
// law's own branch-switch points and their neighbours one ulp away.
//
// On a violated invariant `fuzz_fail` prints the verdict and calls __builtin_trap(), which
// libFuzzer reports as a crash and saves as crash-<sha1>.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include "robustness_checks.hpp"

namespace fuzz {

using robustness::ld;
using robustness::L;

class byte_source {
 public:
  byte_source(const std::uint8_t* data, std::size_t size) noexcept : p_(data), n_(size) {}

  bool empty() const noexcept { return n_ == 0; }
  std::size_t remaining() const noexcept { return n_; }

  std::uint8_t u8() noexcept {
    if (n_ == 0) return 0;
    --n_;
    return *p_++;
  }
  std::uint32_t u32() noexcept {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | u8();
    return v;
  }
  std::uint64_t u64() noexcept {
    return (static_cast<std::uint64_t>(u32()) << 32) | static_cast<std::uint64_t>(u32());
  }
  /// An integer in [0, n), n > 0.
  unsigned below(unsigned n) noexcept { return static_cast<unsigned>(u32() % n); }
  bool flag() noexcept { return (u8() & 1u) != 0; }
  /// Uniform on [0, 1) from 32 bits.
  ld unit() noexcept { return static_cast<ld>(u32()) * 0x1p-32L; }
  /// 10^x with x uniform on [lo, hi].
  ld log_uniform(ld lo, ld hi) noexcept { return std::pow(10.0L, lo + (hi - lo) * unit()); }
  /// A random bit pattern of T: any value, NaN and infinities included.
  template <class T>
  T raw() noexcept {
    static_assert(sizeof(T) == 4 || sizeof(T) == 8, "float or double");
    T x;
    if constexpr (sizeof(T) == 4) {
      const std::uint32_t b = u32();
      std::memcpy(&x, &b, sizeof x);
    } else {
      const std::uint64_t b = u64();
      std::memcpy(&x, &b, sizeof x);
    }
    return x;
  }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
};

/// x as T, saturated at ±max (never relies on an out-of-range conversion) and at ±0.
template <class T>
T to(ld x) noexcept {
  const ld m = L(std::numeric_limits<T>::max());
  if (std::isnan(x)) return std::numeric_limits<T>::quiet_NaN();
  if (x > m) return std::numeric_limits<T>::max();
  if (x < -m) return -std::numeric_limits<T>::max();
  return static_cast<T>(x);
}

/// Decimal exponent range of the positive finite normals of T.
template <class T>
ld min_exp10() noexcept {
  return std::log10(L(std::numeric_limits<T>::min()));
}
template <class T>
ld max_exp10() noexcept {
  return std::log10(L(std::numeric_limits<T>::max()));
}

/// A valid positive finite parameter: usually log-uniform on [10^lo, 10^hi]; sometimes an edge of
/// T's range (denorm_min, min, max) or log-uniform over the whole normal range.
template <class T>
T positive(byte_source& in, ld lo, ld hi) noexcept {
  switch (in.below(16)) {
    case 0: return std::numeric_limits<T>::denorm_min();
    case 1: return std::numeric_limits<T>::min();
    case 2: return std::numeric_limits<T>::max();
    case 3: return to<T>(in.log_uniform(min_exp10<T>(), max_exp10<T>()));
    default: {
      const T x = to<T>(in.log_uniform(lo, hi));
      return x > T(0) ? x : std::numeric_limits<T>::denorm_min();
    }
  }
}

/// A valid nonnegative parameter: `positive`, or exactly 0 one time in eight.
template <class T>
T nonnegative(byte_source& in, ld lo, ld hi) noexcept {
  if (in.below(8) == 0) return T(0);
  return positive<T>(in, lo, hi);
}

/// Any value at all, weighted towards the interesting ones, around the scale `scale` (> 0).
template <class T>
T anything(byte_source& in, ld scale) noexcept {
  using lim = std::numeric_limits<T>;
  const ld sign = in.flag() ? -1.0L : 1.0L;
  switch (in.below(12)) {
    case 0: return in.raw<T>();
    case 1: return in.flag() ? T(0) : -T(0);
    case 2: return static_cast<T>(sign) * lim::denorm_min();
    case 3: return to<T>(sign * L(lim::max()) * in.unit());
    case 4: return in.flag() ? lim::quiet_NaN() : static_cast<T>(sign) * lim::infinity();
    case 5: return to<T>(sign * in.log_uniform(min_exp10<T>() - 8, max_exp10<T>()));
    default: return to<T>(sign * scale * in.log_uniform(-12, 6));
  }
}

/// A heap array of exactly n value-initialised elements (AddressSanitizer reports any access
/// past it; n = 0 is an empty block that must not be touched).
template <class T>
std::unique_ptr<T[]> block(std::size_t n) {
  return std::unique_ptr<T[]>(new T[n]());
}

/// Prints the failure and traps (libFuzzer records the input as a crash).
[[noreturn]] inline void fail(const robustness::verdict& v) {
  std::fprintf(stderr, "\n*** invariant violated: %s\n", v.message().c_str());
  std::fflush(stderr);
  __builtin_trap();
}

inline void require(const robustness::verdict& v) {
  if (!v.ok()) fail(v);
}

}  // namespace fuzz
