// fuzz/fuzz_peer_laws.cpp: the normal laws of the peer codes, float and double: the full JKR law
// (jkr.hpp), with more added as they land.
//
// Input bytes → one law (valid parameters over wide log-uniform ranges, or a set that check()
// rejects and both constructors must reject identically) → a long sequence of kernel calls on ONE
// history: arbitrary overlaps (NaN, ±inf, subnormals, huge, negative, the law's landmarks and
// their ulp neighbours, small walks across the detachment overlap), rates and masses. Every call
// is checked against the contract every law shares (check_contract: force() and force_parts()
// agree and leave the same history, elastic_force(δ, h before) is the elastic part, a law that is
// not engaged returns zeros and resets its history to {}, no NaN from finite inputs) and against
// the law's own closed forms in long double (check_law).
#include <cohesive/jkr.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>

#include "fuzz_laws.hpp"
#include "fuzz_support.hpp"
#include "robustness_checks.hpp"

namespace {

using fuzz::byte_source;
using fuzz::ld;
using fuzz::L;
using fuzz::to;
using robustness::num;
using robustness::same;

template <class H>
bool same_bytes(const H& a, const H& b) noexcept {
  static_assert(std::is_trivially_copyable<H>::value, "histories are trivially copyable");
  return std::memcmp(&a, &b, sizeof(H)) == 0;
}

/// The contract of every normal law, for one call at (δ, δ̇, m) from history h (updated).
template <class Law>
void check_contract(robustness::verdict& v, const Law& law, typename Law::scalar_type d,
                    typename Law::scalar_type rate, typename Law::scalar_type m,
                    typename Law::history_type& h) {
  using T = typename Law::scalar_type;
  using H = typename Law::history_type;
  const H before = h;
  H h1 = before, h2 = before;
  const T n = law.force(d, rate, m, h1);
  const cohesive::normal_force_parts<T> parts = law.force_parts(d, rate, m, h2);
  v.require(same_bytes(h1, h2), "force() and force_parts() leave different histories");
  v.require(same(n, parts.total), "force() differs from force_parts().total", L(n),
            L(parts.total));
  const T el = law.elastic_force(d, before);
  v.require(same(el, parts.elastic), "elastic_force(δ, h before) differs from the elastic part",
            L(el), L(parts.elastic));
  v.require(same(parts.total, parts.elastic + parts.damping),
            "force_parts(): total is not elastic + damping", L(parts.total),
            L(parts.elastic) + L(parts.damping));
  if (!cohesive::engaged(law, d, before)) {
    v.require(parts.total == T(0) && parts.elastic == T(0) && parts.damping == T(0),
              "not engaged: the force must be 0", L(parts.total), 0);
    v.require(same_bytes(h1, H{}), "not engaged: the history must reset to {}");
  } else if (std::isfinite(d)) {
    v.require(!std::isnan(parts.elastic), "elastic force NaN for a finite δ", L(parts.elastic));
    if (std::isfinite(rate) && std::isfinite(m))
      v.require(!std::isnan(parts.damping), "damping NaN for finite δ, δ̇ and m",
                L(parts.damping));
  }
  h = h1;
}

// ---- the full JKR law ---------------------------------------------------------------------------

template <class T>
std::optional<cohesive::jkr<T>> make_law(byte_source& in, fuzz::tag<cohesive::jkr<T>>) {
  using Law = cohesive::jkr<T>;
  typename Law::params p{};
  p.effective_modulus = fuzz::positive<T>(in, -2, 12);
  p.effective_radius = fuzz::positive<T>(in, -9, 3);
  p.surface_energy = fuzz::positive<T>(in, -6, 3);
  p.damping = fuzz::nonnegative<T>(in, -6, 12);
  p.detachment = in.flag() ? cohesive::jkr_detachment::displacement_limit
                           : cohesive::jkr_detachment::force_minimum;
  if (in.below(32) == 0) p.detachment = static_cast<cohesive::jkr_detachment>(2 + in.below(4));
  const cohesive::parameter_check c = Law::check(p);
  return fuzz::construct<Law>(c, [&] { return Law(p); });
}

template <class T>
std::string describe(const cohesive::jkr<T>& l) {
  const auto& p = l.parameters();
  char text[260];
  std::snprintf(text, sizeof text,
                "jkr<%s>{E* = %.17Lg, R* = %.17Lg, γ = %.17Lg, η = %.17Lg, rule %d}: ",
                sizeof(T) == 4 ? "float" : "double", L(p.effective_modulus),
                L(p.effective_radius), L(p.surface_energy), L(p.damping),
                static_cast<int>(p.detachment));
  return text;
}

template <class T>
ld overlap_scale(const cohesive::jkr<T>& l) {
  return L(l.critical_overlap());
}

/// Landmarks: first touch, the force minimum, the detachment overlap, the equilibrium, the end
/// of the stable branch.
template <class T>
ld special_overlap(const cohesive::jkr<T>& l, unsigned which) {
  const ld dc = L(l.critical_overlap());
  switch (which % 5) {
    case 0: return 0;
    case 1: return -dc;
    case 2: return L(l.detachment_overlap());
    case 3: return L(l.equilibrium_overlap());
    default: return -std::cbrt(9.0L) * dc;
  }
}

/// The JKR closed forms in long double, through the law's own contact radius a = a_c y²:
/// backward error of the inversion (3y⁴ − 4y = δ/δ_c), N_el = F_c (y⁶ − 2y³), the bounds
/// N_el ≥ −F_c and y ≥ 3^{−1/3}, and the dashpot η_n0 m a δ̇.
template <class T>
void check_law(robustness::verdict& v, const cohesive::jkr<T>& law, T d, T rate, T m,
               const typename cohesive::jkr<T>::history_type& before) {
  using N = num<T>;
  if (!cohesive::engaged(law, d, before) || !std::isfinite(d)) return;
  typename cohesive::jkr<T>::history_type h = before;
  const cohesive::normal_force_parts<T> parts = law.force_parts(d, rate, m, h);
  const ld ac = L(law.critical_contact_radius()), dc = L(law.critical_overlap());
  const ld fc = L(law.pull_off_force());
  const ld a = L(law.contact_radius(d));
  // y is read back from a = a_c y²: only where a_c and a are far from subnormal (each carries
  // one rounding of relative size eps there; near denorm_min it is no measure of y).
  if (!(ac > N::tiny() / N::eps() && a > N::tiny() / N::eps())) return;
  const ld y = std::sqrt(a / ac);
  const ld y3 = y * y * y;
  const ld tol = 64 * N::eps();
  v.require(y >= (1 - tol) / std::cbrt(3.0L), "JKR: contact radius below the stable branch", y,
            1 / std::cbrt(3.0L));
  const ld delta = L(d) / dc;
  if (!(3 * y3 * y + 4 * y < N::comfortable())) return;
  v.near(3 * y3 * y - 4 * y, delta, tol * (3 * y3 * y + 4 * y + std::fabs(delta)),
         "JKR: a(δ) does not solve 3y⁴ − 4y = δ/δ_c");
  if (!(fc * (y3 * y3 + 2 * y3) < N::comfortable())) return;
  robustness::close(v, parts.elastic, fc * (y3 * y3 - 2 * y3),
                    tol * fc * (y3 * y3 + 2 * y3) + 8 * N::denorm() * (1 + y3 * y3 + 2 * y3),
                    "JKR: N_el differs from F_c (y⁶ − 2y³) at the law's own contact radius");
  v.require(L(parts.elastic) >= -fc * (1 + tol) - 8 * N::denorm() * (1 + y3 * y3 + 2 * y3),
            "JKR: tension beyond F_c",
            L(parts.elastic), -fc);
  const ld damp = L(law.damping()) * L(m) * L(rate) * ac * y * y;
  const ld intermediate = robustness::partial_products({L(law.damping()), L(m), L(rate), ac, y * y});
  if (std::isfinite(rate) && std::isfinite(m) && intermediate < N::comfortable())
    robustness::close(v, parts.damping, damp,
                      tol * std::fabs(damp) + 8 * N::denorm() * intermediate,
                      "JKR: damping differs from η_n0 m_eff a δ̇");
}

template <class Law>
void run(byte_source& in) {
  using T = typename Law::scalar_type;
  using H = typename Law::history_type;
  const std::optional<Law> made = make_law(in, fuzz::tag<Law>{});
  if (!made) return;
  const Law& law = *made;
  robustness::verdict v;
  v.set_context(describe(law));
  const ld scale = overlap_scale(law);
  const T mass = fuzz::positive<T>(in, -9, 3);
  const ld rate_scale = scale * in.log_uniform(-3, 6);
  H h{};
  T d = to<T>(scale * in.log_uniform(-2, 1));
  T rate = T(0);
  const unsigned steps = 1 + in.below(128);
  for (unsigned i = 0; i < steps && !in.empty(); ++i) {
    switch (in.below(10)) {
      case 0: d = in.raw<T>(); break;
      case 1: d = -d; break;
      case 2: d = to<T>(L(d) * (1 + (in.flag() ? -1 : 1) * in.log_uniform(-16, 0))); break;
      case 3: d = to<T>((in.flag() ? -1 : 1) * scale * in.log_uniform(-12, 8)); break;
      case 4: d = fuzz::anything<T>(in, scale); break;
      case 5: {
        d = to<T>(special_overlap(law, in.below(8)));
        const unsigned ulps = in.below(4);
        const bool up = in.flag();
        for (unsigned u = 0; u < ulps; ++u)
          d = std::nextafter(d, up ? std::numeric_limits<T>::infinity()
                                   : -std::numeric_limits<T>::infinity());
        break;
      }
      default: d = to<T>(L(d) + (in.flag() ? -1 : 1) * scale * in.log_uniform(-6, 0.5L)); break;
    }
    switch (in.below(4)) {
      case 0: rate = T(0); break;
      case 1: rate = fuzz::anything<T>(in, rate_scale); break;
      default: rate = to<T>((in.flag() ? -1 : 1) * rate_scale * in.log_uniform(-6, 2)); break;
    }
    const T m = in.below(16) == 0 ? fuzz::anything<T>(in, 1) : mass;
    const H before = h;
    check_contract(v, law, d, rate, m, h);
    check_law(v, law, d, rate, m, before);
    fuzz::require(v);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  byte_source in(data, size);
  switch (in.below(2)) {
    case 0: run<cohesive::jkr<float>>(in); break;
    default: run<cohesive::jkr<double>>(in); break;
  }
  return 0;
}
