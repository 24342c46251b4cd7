// tests/support/robustness_checks.hpp: the invariants of the scalar normal laws, as checks that
// the fuzz harnesses (fuzz/) and the unit tests (tests/unit/test_robustness*.cpp) share.
//
// Every check takes a `verdict` and records the first violated invariant in words, with the
// values involved (long double, 21 digits), so that a fuzzer can print it and trap and a unit
// test can CHECK(v.ok()) with INFO(v.message()).
//
// What "to rounding" means here. Each kernel is compared with the same formula evaluated in long
// double on the same (exactly converted) inputs and parameters. The tolerance is a small multiple
// of the type's epsilon times the *scale* of the computation, the sum of the magnitudes of the
// terms the kernel adds or subtracts, plus a few subnormal quanta (denorm_min) for results or
// intermediates that fall below the normal range:
//   Hookean-JKR      N_el = k δ − sqrt(4 N_c k δ)        scale k δ + sqrt(4 N_c k δ)
//   Hertzian-DMT     N_el = k δ^{3/2} − N_c              scale k δ^{3/2} + N_c
//   hysteretic       N_el = clamp(k'(δ − δ_0), ...)      scale k'(δ + δ_0) + N_c
//   damping          m_eff γ_n δ̇ (× sqrt(δ) for Hertz)   its own magnitude
// Finiteness is demanded only where the scale is comfortably representable (< max/16), so that a
// true result beyond the type's range (legitimately ±inf) is not reported. NaN is never accepted
// for finite inputs inside that range.
//
// No exceptions, no allocation on the success path: the fuzzers call these millions of times.
#pragma once

#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace robustness {

using ld = long double;

template <class T>
inline ld L(T x) noexcept {
  return static_cast<ld>(x);
}

/// Numerical constants of a scalar type, in long double.
template <class T>
struct num {
  static ld eps() noexcept { return L(std::numeric_limits<T>::epsilon()); }
  static ld max() noexcept { return L(std::numeric_limits<T>::max()); }
  /// Below this a true value is "comfortably representable": finiteness is demanded.
  static ld comfortable() noexcept { return max() / 16; }
  static ld denorm() noexcept { return L(std::numeric_limits<T>::denorm_min()); }
  static ld tiny() noexcept { return L(std::numeric_limits<T>::min()); }
};

/// Bitwise-or-both-NaN equality (+0 and −0 count as equal).
template <class T>
inline bool same(T a, T b) noexcept {
  return a == b || (std::isnan(a) && std::isnan(b));
}

/// The first violated invariant, in words.
class verdict {
 public:
  bool ok() const noexcept { return first_.empty(); }
  const std::string& message() const noexcept { return first_; }
  std::size_t checks() const noexcept { return checks_; }

  /// Records `what` as violated unless `condition` holds (values of any arithmetic type are
  /// shown in long double).
  template <class A = ld, class B = ld, class C = ld>
  bool require(bool condition, const char* what, A got = 0, B expected = 0, C tolerance = 0) {
    return require_l(condition, what, static_cast<ld>(got), static_cast<ld>(expected),
                     static_cast<ld>(tolerance));
  }
  bool require_l(bool condition, const char* what, ld got, ld expected, ld tolerance) {
    ++checks_;
    if (condition) return true;
    if (first_.empty()) {
      char text[512];
      std::snprintf(text, sizeof text, "%s%s: got %.21Lg, expected %.21Lg, tolerance %.6Lg",
                    context_.c_str(), what, got, expected, tolerance);
      first_ = text;
    }
    return false;
  }
  /// |got − expected| <= tolerance (NaN fails).
  template <class A, class B, class C>
  bool near(A got_, B expected_, C tolerance_, const char* what) {
    const ld got = static_cast<ld>(got_), expected = static_cast<ld>(expected_);
    const ld tolerance = static_cast<ld>(tolerance_);
    return require_l(std::fabs(got - expected) <= tolerance, what, got, expected, tolerance);
  }
  /// Appends `text` to the recorded failure (to add the inputs of the check that failed).
  void annotate(const std::string& text) {
    if (!first_.empty()) first_ += text;
  }
  /// Prefix for the following messages (law, type, step).
  void set_context(std::string c) { context_ = std::move(c); }
  const std::string& context() const noexcept { return context_; }

 private:
  std::string first_;
  std::string context_;
  std::size_t checks_ = 0;
};

/// got ≈ expected to `tolerance`, where got is a value of type T: ±inf is accepted when the
/// expected value (± tolerance) lies beyond T's range with the same sign (an honest overflow).
template <class T>
bool close(verdict& v, T got, ld expected, ld tolerance, const char* what) {
  if (std::isinf(got) && (got > 0) == (expected > 0) &&
      std::fabs(expected) + tolerance >= num<T>::max())
    return v.require(true, what);
  return v.near(L(got), expected, tolerance, what);
}

// ---- known limits -------------------------------------------------------------------------------
// Findings of the fuzzers that are header limits, reported (docs/robustness.md, "Findings") and
// pinned by tests/unit/test_robustness_findings.cpp. Outside them every invariant is demanded;
// inside them only what still holds. Define ROBUSTNESS_STRICT to demand everything everywhere
// (what a fixed header must pass).

// (F1, the Hookean-JKR root sqrt(4 N_c k_n) overflowing for N_c k_n > max²/4, is fixed in
// jkr_hooke.hpp and no longer gated.)

// ---- law descriptions ---------------------------------------------------------------------------

template <class Law>
struct law_traits;

template <class T>
struct law_traits<cohesive::jkr_hooke<T>> {
  static constexpr const char* name = "jkr_hooke";
  static constexpr bool stateful = false;
};
template <class T>
struct law_traits<cohesive::dmt_hertz<T>> {
  static constexpr const char* name = "dmt_hertz";
  static constexpr bool stateful = false;
};
template <class T>
struct law_traits<cohesive::dmt_hooke_hysteretic<T>> {
  static constexpr const char* name = "dmt_hooke_hysteretic";
  static constexpr bool stateful = true;
};

/// "jkr_hooke<float>{k = …, N_c = …, γ = …}: " (17 digits), the prefix of a failure message.
template <class T>
std::string describe(const cohesive::jkr_hooke<T>& l) {
  char text[200];
  std::snprintf(text, sizeof text, "jkr_hooke<%s>{k = %.17Lg, N_c = %.17Lg, γ = %.17Lg}: ",
                sizeof(T) == 4 ? "float" : "double", L(l.stiffness()), L(l.adhesion()),
                L(l.damping()));
  return text;
}
template <class T>
std::string describe(const cohesive::dmt_hertz<T>& l) {
  char text[200];
  std::snprintf(text, sizeof text, "dmt_hertz<%s>{k = %.17Lg, N_c = %.17Lg, γ = %.17Lg}: ",
                sizeof(T) == 4 ? "float" : "double", L(l.stiffness()), L(l.adhesion()),
                L(l.damping()));
  return text;
}
template <class T>
std::string describe(const cohesive::dmt_hooke_hysteretic<T>& l) {
  char text[240];
  std::snprintf(text, sizeof text,
                "dmt_hooke_hysteretic<%s>{k = %.17Lg, k' = %.17Lg, N_c = %.17Lg, γ = %.17Lg}: ",
                sizeof(T) == 4 ? "float" : "double", L(l.loading_stiffness()),
                L(l.unloading_stiffness()), L(l.adhesion()), L(l.damping()));
  return text;
}

/// The law's natural overlap scale: δ_eq (JKR, Hertz) or N_c/k_n (hysteretic); when N_c = 0, the
/// overlap at which the elastic force equals 1 in the caller's units (k δ = 1 or k δ^{3/2} = 1).
template <class T>
ld overlap_scale(const cohesive::jkr_hooke<T>& l) {
  const ld k = L(l.stiffness()), nc = L(l.adhesion());
  return nc > 0 ? 4 * nc / k : 1 / k;
}
template <class T>
ld overlap_scale(const cohesive::dmt_hertz<T>& l) {
  const ld k = L(l.stiffness()), nc = L(l.adhesion());
  return std::pow(nc > 0 ? nc / k : 1 / k, 2.0L / 3.0L);
}
template <class T>
ld overlap_scale(const cohesive::dmt_hooke_hysteretic<T>& l) {
  const ld k = L(l.loading_stiffness()), nc = L(l.adhesion());
  return nc > 0 ? nc / k : 1 / k;
}

/// The long double reference of a law's elastic force and the scale of its terms.
struct reference {
  ld elastic = 0;        ///< N_el, exact formula in long double
  ld elastic_scale = 0;  ///< sum of the magnitudes of the terms of N_el
  ld damping = 0;        ///< the viscous part
  ld damping_scale = 0;  ///< its magnitude
  /// The largest partial product of the viscous term in any evaluation order, Π max(1, |factor|):
  /// finiteness is demanded only where this is representable (a kernel may multiply in any order).
  ld damping_intermediate = 0;
  ld granularity = 0;    ///< absolute slack of N_el for subnormal intermediates
  ld damping_granularity = 0;  ///< the same for the viscous part
};

inline ld partial_products(std::initializer_list<ld> factors) {
  ld p = 1;
  for (const ld f : factors) p *= std::fabs(f) > 1 ? std::fabs(f) : 1;
  return p;
}

template <class T>
reference reference_of(const cohesive::jkr_hooke<T>& l, T overlap, T rate, T mass) {
  const ld k = L(l.stiffness()), nc = L(l.adhesion()), g = L(l.damping());
  const ld d = L(overlap), s = std::sqrt(d);
  const ld root = 2 * std::sqrt(nc) * std::sqrt(k) * s;
  reference r;
  r.elastic = k * d - root;
  r.elastic_scale = k * d + root;
  r.damping = L(mass) * g * L(rate);
  r.damping_scale = std::fabs(r.damping);
  r.damping_intermediate = partial_products({L(mass), g, L(rate)});
  r.granularity = 8 * num<T>::denorm() * (1 + s);
  r.damping_granularity = 8 * num<T>::denorm() * r.damping_intermediate;
  return r;
}

template <class T>
reference reference_of(const cohesive::dmt_hertz<T>& l, T overlap, T rate, T mass) {
  const ld k = L(l.stiffness()), nc = L(l.adhesion()), g = L(l.damping());
  const ld d = L(overlap), s = std::sqrt(d);
  reference r;
  r.elastic = k * d * s - nc;
  r.elastic_scale = k * d * s + nc;
  r.damping = s * L(mass) * g * L(rate);
  r.damping_scale = std::fabs(r.damping);
  r.damping_intermediate = partial_products({s, L(mass), g, L(rate)});
  r.granularity = 8 * num<T>::denorm() * (1 + s);
  r.damping_granularity = 8 * num<T>::denorm() * r.damping_intermediate;
  return r;
}

template <class T>
ld clampl(ld x, ld lo, ld hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

template <class T>
reference reference_of(const cohesive::dmt_hooke_hysteretic<T>& l, T overlap, T rate, T mass,
                       T offset) {
  const ld k = L(l.loading_stiffness()), kp = L(l.unloading_stiffness());
  const ld nc = L(l.adhesion()), g = L(l.damping());
  const ld d = L(overlap), d0 = L(offset);
  reference r;
  r.elastic = clampl<T>(kp * (d - d0), k * d - nc, k * d);
  r.elastic_scale = kp * (d + std::fabs(d0)) + nc;
  r.damping = L(mass) * g * L(rate);
  r.damping_scale = std::fabs(r.damping);
  r.damping_intermediate = partial_products({L(mass), g, L(rate)});
  r.granularity = 8 * num<T>::denorm() * (1 + kp);
  r.damping_granularity = 8 * num<T>::denorm() * r.damping_intermediate;
  return r;
}

// ---- one step of a scalar law -------------------------------------------------------------------

/// Relative tolerance, in epsilons, of one kernel evaluation against the long double formula.
constexpr int kernel_ulps = 8;

/// Checks that do not depend on the law: `total` is what force() returned, `parts` the split.
template <class T>
void check_total(verdict& v, const reference& r, T overlap, T rate, T mass, T total,
                 const cohesive::normal_force_parts<T>& parts) {
  using N = num<T>;
  const bool finite_in = std::isfinite(overlap) && std::isfinite(rate) && std::isfinite(mass);
  const ld slack = r.granularity + r.damping_granularity;
  const ld scale = r.elastic_scale + r.damping_scale;
  if (!finite_in) return;
  if (r.elastic_scale + r.damping_intermediate < N::comfortable()) {
    v.require(same(parts.total, total) ||
                  std::fabs(L(parts.total) - L(total)) <= kernel_ulps * N::eps() * scale + slack,
              "force_parts().total differs from force()", L(parts.total), L(total));
    v.require(std::isfinite(total), "force() not finite although every term is representable",
              L(total), r.elastic + r.damping, scale);
    close(v, total, r.elastic + r.damping, kernel_ulps * N::eps() * scale + slack,
           "force() differs from the long double formula");
    close(v, parts.damping, r.damping,
           kernel_ulps * N::eps() * r.damping_scale + r.damping_granularity,
           "force_parts().damping differs from m_eff γ_n δ̇");
  }
}

template <class T>
void check_nonpositive(verdict& v, T total, const cohesive::normal_force_parts<T>& parts, T elastic) {
  v.require(total == T(0), "δ ≤ 0 or NaN: force() must be 0", L(total), 0);
  v.require(parts.total == T(0) && parts.elastic == T(0) && parts.damping == T(0),
            "δ ≤ 0 or NaN: force_parts() must be all 0", L(parts.total), 0);
  v.require(elastic == T(0), "δ ≤ 0 or NaN: elastic_force() must be 0", L(elastic), 0);
}

/// One evaluation of the Hookean-JKR law at (δ, δ̇, m_eff) with every invariant.
template <class T>
void check_step(verdict& v, const cohesive::jkr_hooke<T>& law, T overlap, T rate, T mass) {
  using N = num<T>;
  typename cohesive::jkr_hooke<T>::history_type h{};
  const T n1 = law.force(overlap, rate, mass);
  const T n2 = law.force(overlap, rate, mass, h);
  const cohesive::normal_force_parts<T> parts = law.force_parts(overlap, rate, mass, h);
  const T el = law.elastic_force(overlap);
  v.require(same(n1, n2), "force(δ, δ̇, m) differs from force(δ, δ̇, m, h)", L(n1), L(n2));
  v.require(same(parts.elastic, el), "force_parts().elastic differs from elastic_force()",
            L(parts.elastic), L(el));
  if (!(overlap > T(0))) {
    check_nonpositive(v, n1, parts, el);
    return;
  }
  if (!std::isfinite(overlap)) return;  // δ = +inf: a non-finite input
  const reference r = reference_of(law, overlap, rate, mass);
  v.require(!std::isnan(el), "elastic_force() is NaN for a finite δ > 0", L(el));
  if (r.elastic_scale < N::comfortable()) {
    v.require(std::isfinite(el), "elastic_force() not finite although representable", L(el),
              r.elastic, r.elastic_scale);
    close(v, el, r.elastic, kernel_ulps * N::eps() * r.elastic_scale + r.granularity,
           "elastic_force() differs from k δ − sqrt(4 N_c k δ)");
  }
  // Branch bounds: −N_c ≤ N_el ≤ k δ (the minimum −N_c is reached at δ = N_c/k).
  const ld nc = L(law.adhesion());
  v.require(L(el) >= -nc * (1 + kernel_ulps * N::eps()) - r.granularity,
              "JKR: N_el below −N_c", L(el), -nc);
  const ld upper = L(law.stiffness()) * L(overlap);
  v.require(L(el) <= upper * (1 + kernel_ulps * N::eps()) + r.granularity ||
                (upper >= N::max() && std::isinf(el)),
            "JKR: N_el above k δ", L(el), upper);
  check_total(v, r, overlap, rate, mass, n1, parts);
}

/// One evaluation of the Hertzian-DMT law.
template <class T>
void check_step(verdict& v, const cohesive::dmt_hertz<T>& law, T overlap, T rate, T mass) {
  using N = num<T>;
  typename cohesive::dmt_hertz<T>::history_type h{};
  const T n1 = law.force(overlap, rate, mass);
  const T n2 = law.force(overlap, rate, mass, h);
  const cohesive::normal_force_parts<T> parts = law.force_parts(overlap, rate, mass, h);
  const T el = law.elastic_force(overlap);
  v.require(same(n1, n2), "force(δ, δ̇, m) differs from force(δ, δ̇, m, h)", L(n1), L(n2));
  v.require(same(parts.elastic, el), "force_parts().elastic differs from elastic_force()",
            L(parts.elastic), L(el));
  if (!(overlap > T(0))) {
    check_nonpositive(v, n1, parts, el);
    return;
  }
  if (!std::isfinite(overlap)) return;
  const reference r = reference_of(law, overlap, rate, mass);
  v.require(!std::isnan(el), "elastic_force() is NaN for a finite δ > 0", L(el));
  if (r.elastic_scale < N::comfortable()) {
    v.require(std::isfinite(el), "elastic_force() not finite although representable", L(el),
              r.elastic, r.elastic_scale);
    close(v, el, r.elastic, kernel_ulps * N::eps() * r.elastic_scale + r.granularity,
           "elastic_force() differs from k δ^{3/2} − N_c");
  }
  // DMT: N_el = (something >= 0) − N_c, so N_el >= −N_c holds exactly in T.
  v.require(el >= -law.adhesion(), "DMT: N_el below −N_c", L(el), -L(law.adhesion()));
  check_total(v, r, overlap, rate, mass, n1, parts);
}

/// One evaluation of the hysteretic law with history `h` (updated as the kernel updates it).
template <class T>
void check_step(verdict& v, const cohesive::dmt_hooke_hysteretic<T>& law, T overlap, T rate,
                T mass, typename cohesive::dmt_hooke_hysteretic<T>::history_type& h) {
  using N = num<T>;
  using H = typename cohesive::dmt_hooke_hysteretic<T>::history_type;
  const H before = h;
  H h1 = before, h2 = before;
  const T n1 = law.force(overlap, rate, mass, h1);
  const cohesive::normal_force_parts<T> parts = law.force_parts(overlap, rate, mass, h2);
  const T el = law.elastic_force(overlap, before);
  v.require(same(h1.unloading_offset, h2.unloading_offset),
            "force() and force_parts() leave different histories", L(h1.unloading_offset),
            L(h2.unloading_offset));
  v.require(same(parts.elastic, el),
            "force_parts().elastic differs from elastic_force(δ, h before)", L(parts.elastic),
            L(el));
  const T power = law.hysteresis_power(overlap, rate, before);
  v.require(!(power < T(0)), "hysteresis_power() negative", L(power));
  h = h1;
  if (!(overlap > T(0))) {
    check_nonpositive(v, n1, parts, el);
    v.require(h1.unloading_offset == T(0) && !std::signbit(h1.unloading_offset),
              "δ ≤ 0 or NaN: history not reset to {}", L(h1.unloading_offset), 0);
    v.require(power == T(0), "δ ≤ 0: hysteresis_power() not 0", L(power), 0);
    return;
  }
  if (!std::isfinite(overlap)) return;
  const T d0 = before.unloading_offset;
  const reference r = reference_of(law, overlap, rate, mass, d0);
  const ld k = L(law.loading_stiffness()), kp = L(law.unloading_stiffness());
  const ld nc = L(law.adhesion()), d = L(overlap);
  const ld tol = kernel_ulps * N::eps() * r.elastic_scale + r.granularity;
  v.require(!std::isnan(el), "elastic_force() is NaN for a finite δ > 0", L(el));
  // Finite where the bounds are (the clamp rescues an overflowing unloading line).
  if (k * d + nc < N::comfortable()) {
    v.require(std::isfinite(el), "elastic_force() not finite although k δ and N_c are", L(el),
              r.elastic, k * d + nc);
    close(v, el, r.elastic, tol, "elastic_force() differs from clamp(k'(δ−δ0), kδ−N_c, kδ)");
  }
  // Branch bounds hold exactly against the kernel's own k δ and k δ − N_c.
  const T loading = law.loading_stiffness() * overlap;
  const T adhesive = loading - law.adhesion();
  v.require(el <= loading, "hysteretic: N_el above the loading line k δ", L(el), L(loading));
  v.require(el >= adhesive, "hysteretic: N_el below the adhesive line k δ − N_c", L(el),
            L(adhesive));
  // The branch reported is the line the force lies on.
  const cohesive::hysteretic_branch b = law.branch(overlap, before);
  const T unloading = law.unloading_stiffness() * (overlap - d0);
  switch (b) {
    case cohesive::hysteretic_branch::loading:
      v.require(el == loading, "branch() says loading but N_el is not k δ", L(el), L(loading));
      break;
    case cohesive::hysteretic_branch::adhesive:
      v.require(el == adhesive, "branch() says adhesive but N_el is not k δ − N_c", L(el),
                L(adhesive));
      break;
    case cohesive::hysteretic_branch::unloading:
      v.require(el == unloading, "branch() says unloading but N_el is not k'(δ − δ0)", L(el),
                L(unloading));
      v.require(power == T(0), "hysteresis_power() nonzero off the loading line", L(power), 0);
      break;
  }
  // History after the update.
  const T d1 = h1.unloading_offset;
  v.require(!std::isnan(d1), "history δ0 became NaN for a finite δ", L(d1));
  if (d + nc / kp < N::comfortable())
    v.require(std::isfinite(d1), "history δ0 became infinite for a finite δ", L(d1));
  if (!(d0 < T(0))) v.require(d1 >= T(0), "history δ0 became negative", L(d1));
  if (b == cohesive::hysteretic_branch::unloading)
    v.require(same(d1, d0), "history moved on the unloading line", L(d1), L(d0));
  // The new line passes through (δ, N_el) within the band, to rounding (where the band itself,
  // k δ and k δ − N_c, is representable in T).
  if (!(k * d + nc < N::comfortable())) {
    check_total(v, r, overlap, rate, mass, n1, parts);
    return;
  }
  const ld scale_after = kp * (d + std::fabs(L(d1))) + nc;
  const ld tol_after = kernel_ulps * N::eps() * scale_after + r.granularity;
  const ld line_after = kp * (d - L(d1));
  v.require(line_after <= k * d + tol_after && line_after >= k * d - nc - tol_after,
            "history: the new unloading line leaves the band [kδ − N_c, kδ] at δ", line_after,
            L(el), tol_after);
  const T el_after = law.elastic_force(overlap, h1);
  close(v, el_after, L(el), tol_after,
         "history inconsistent: elastic_force(δ, h after) differs from the force returned");
  // Idempotence: a second evaluation at the same δ gives the same force and, where the band
  // [kδ − N_c, kδ] is wider than the rounding of the line, leaves δ0 exactly where it is (when
  // N_c is below the rounding, δ0 may hop between the two bounds, which are then one line).
  H h3 = h1;
  const T el_again = law.force_parts(overlap, T(0), T(0), h3).elastic;
  close(v, el_again, L(el), tol_after, "second evaluation at the same δ moved the force");
  if (nc > 64 * N::eps() * scale_after + r.granularity)
    v.require(same(h3.unloading_offset, d1), "history not idempotent at a fixed δ",
              L(h3.unloading_offset), L(d1));
  check_total(v, r, overlap, rate, mass, n1, parts);
}

/// The same interface for every law: the stateless ones ignore `h`.
template <class T>
void check_step(verdict& v, const cohesive::jkr_hooke<T>& law, T overlap, T rate, T mass,
                typename cohesive::jkr_hooke<T>::history_type&) {
  check_step(v, law, overlap, rate, mass);
}
template <class T>
void check_step(verdict& v, const cohesive::dmt_hertz<T>& law, T overlap, T rate, T mass,
                typename cohesive::dmt_hertz<T>::history_type&) {
  check_step(v, law, overlap, rate, mass);
}

// ---- closed cycles of the hysteretic law --------------------------------------------------------

/// Drives the hysteretic law along `path` (every δ > 0, path.front() == path.back()) from history
/// `h` and checks that the work done on the contact, the trapezoid sum of ∮ N_el dδ, is not
/// negative beyond its error bound: per step the trapezoid is exact on a straight line and off by
/// at most |ΔS| Δ²/8 at each kink (slope change ΔS ≤ k'), at most two kinks per step; plus the
/// rounding of each force (kernel_ulps eps times the scale). Returns the work (long double).
template <class T>
ld check_cycle(verdict& v, const cohesive::dmt_hooke_hysteretic<T>& law, const std::vector<T>& path,
               typename cohesive::dmt_hooke_hysteretic<T>::history_type& h) {
  using N = num<T>;
  if (path.size() < 2) return 0;
  const ld kp = L(law.unloading_stiffness()), nc = L(law.adhesion());
  ld work = 0, bound = 0;
  T d_prev = path.front();
  ld n_prev = L(law.force_parts(d_prev, T(0), T(0), h).elastic);
  ld s_prev = kp * (L(d_prev) + std::fabs(L(h.unloading_offset))) + nc;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const T d = path[i];
    const ld n = L(law.force_parts(d, T(0), T(0), h).elastic);
    const ld s = kp * (L(d) + std::fabs(L(h.unloading_offset))) + nc;
    const ld step = L(d) - L(d_prev);
    if (!std::isfinite(n) || !std::isfinite(n_prev)) return work;  // beyond T's range: no claim
    if (step != 0) {  // (a zero step adds nothing, even where a scale saturated to +inf)
      work += 0.5L * (n + n_prev) * step;
      bound += kp * step * step / 4 +
               (kernel_ulps * N::eps() * (s + s_prev) + 16 * N::denorm() * (1 + kp)) *
                   std::fabs(step);
    }
    d_prev = d;
    n_prev = n;
    s_prev = s;
  }
  // The sum itself is formed in long double: its rounding is negligible against `bound`.
  v.require(work >= -bound, "hysteretic: energy gained over a closed cycle (∮ N_el dδ < 0)", work,
            0, bound);
  return work;
}

}  // namespace robustness
