// fuzz/fuzz_peer_laws.cpp: the normal laws of the peer codes, float and double: the full JKR law
// (jkr.hpp), Luding's law (luding.hpp, both updates), and the adhesion compositions
// (adhesive.hpp): Hooke + reversible or irreversible linear adhesion, Hertz + simplified-JKR
// cohesion (lens or linear area), Hooke + a liquid bridge (Willett or Rabinovich, with and
// without lubrication).
//
// Input bytes → one law (valid parameters over wide log-uniform ranges, or a set that check()
// rejects and both constructors must reject identically) → a long sequence of kernel calls on ONE
// history: arbitrary overlaps (NaN, ±inf, subnormals, huge, negative, the law's landmarks and
// their ulp neighbours, small walks across the detachment overlap), rates and masses. Every call
// is checked against the contract every law shares (check_contract: force() and force_parts()
// agree and leave the same history, elastic_force(δ, h before) is the elastic part, a law that is
// not engaged returns zeros and resets its history to {}, no NaN from finite inputs within 10⁶
// of the law's length scale, nor from a dashpot whose factors are representable) and against
// the law's own closed forms in long double (check_law): for a composition, that its force is
// exactly the sum of its two parts evaluated alone, each on its own history. And the lane
// kernels (detail/lanes.hpp, which the batch drivers take): the same call in every lane gives
// the scalar kernel's force parts, engagement and history bit for bit.
#include <cohesive/adhesion_parts.hpp>
#include <cohesive/adhesive.hpp>
#include <cohesive/batch.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/liquid_bridge.hpp>
#include <cohesive/luding.hpp>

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
  if constexpr (std::is_empty<H>::value) {
    return true;  // its one byte is padding
  } else {
    return std::memcmp(&a, &b, sizeof(H)) == 0;
  }
}

/// The contract of every normal law, for one call at (δ, δ̇, m) from history h (updated).
/// Whether the dashpot's factors multiply without overflow in every order (then it must not be
/// NaN): the full JKR law guards its product (always), the others form it plainly.
template <class T>
bool dashpot_representable(const cohesive::jkr<T>&, T, T, T) {
  return true;
}
template <class T>
bool dashpot_representable(const cohesive::luding<T>& l, T, T rate, T m) {
  return robustness::partial_products({L(m), L(l.damping()), L(rate)}) < num<T>::comfortable();
}
template <class Rep, class Adh>
bool dashpot_representable(const cohesive::with_adhesion<Rep, Adh>& l,
                           typename Rep::scalar_type d, typename Rep::scalar_type rate,
                           typename Rep::scalar_type m) {
  using T = typename Rep::scalar_type;
  ld extra = 1;
  if constexpr (std::is_same<Adh, cohesive::liquid_bridge<T>>::value) {
    const auto& p = l.adhesion_part().parameters();
    if (p.viscosity > T(0))
      extra = robustness::partial_products({6 * 3.2L * L(p.viscosity), L(p.effective_radius),
                                            L(p.effective_radius), 1 / L(p.minimum_gap)});
  }
  return robustness::partial_products({L(m), L(l.repulsive().damping()), L(rate),
                                       std::sqrt(std::fabs(L(d))), extra, L(rate)}) <
         num<T>::comfortable();
}

/// Whether the elastic force at a finite δ must not be NaN: always for one law; for a sum of two
/// parts, where neither part's force overflows (inf − inf is no claim).
template <class Law>
bool elastic_claim(const Law&, typename Law::scalar_type, const typename Law::history_type&) {
  return true;
}
template <class T>
bool elastic_claim(const cohesive::luding<T>& l, T d, const typename cohesive::luding<T>::history_type& h) {
  const ld scale = L(l.unloading_stiffness()) * (std::fabs(L(d)) + L(l.plastic_limit()) +
                                                 std::fabs(L(h.max_overlap))) +
                   L(l.adhesive_stiffness()) * std::fabs(L(d));
  return scale < num<T>::comfortable();  // (beyond, the lines themselves overflow)
}
template <class Rep, class Adh>
bool elastic_claim(const cohesive::with_adhesion<Rep, Adh>& l, typename Rep::scalar_type d,
                   const typename cohesive::with_adhesion<Rep, Adh>::history_type& h) {
  return std::isfinite(l.repulsive().elastic_force(d, h.repulsive())) &&
         std::isfinite(l.adhesion_part().elastic_force(d, h.adhesion()));
}

/// Equal with the same sign (±0 told apart), or both NaN.
template <class T>
bool same_value(T a, T b) noexcept {
  return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b));
}

/// The lane kernels at (δ, δ̇, m) from history `before` in every lane against the scalar call's
/// force parts and history h1 (bit for bit, NaN for NaN).
template <class Law>
void check_lanes(robustness::verdict& v, const Law& law, typename Law::scalar_type d,
                 typename Law::scalar_type rate, typename Law::scalar_type m,
                 const typename Law::history_type& before,
                 const cohesive::normal_force_parts<typename Law::scalar_type>& parts,
                 const typename Law::history_type& h1) {
  if constexpr (cohesive::detail::lane_law<Law>) {
    using T = typename Law::scalar_type;
    using H = typename Law::history_type;
    using V = cohesive::detail::lanes<T>;
    using LH = typename Law::template history_of<V>;
    constexpr std::size_t K = cohesive::detail::history_fields<H, T>, W = V::width;
    LH lh{};
    T fields[K > 0 ? K : 1] = {};
    if constexpr (K > 0) {
      std::memcpy(fields, &before, sizeof(H));
      V lf[K];
      for (std::size_t q = 0; q < K; ++q) lf[q] = V(fields[q]);
      std::memcpy(&lh, lf, sizeof(LH));
    }
    const bool on = cohesive::engaged(law, d, before);
    const auto lane_on = cohesive::engaged(law, V(d), lh);
    v.require(on ? all(lane_on) : !any(lane_on), "lanes: engaged differs from the scalar's");
    const cohesive::normal_force_parts<V> lp = law.force_parts(V(d), V(rate), V(m), lh);
    T total[W], elastic[W], damping[W];
    lp.total.store(total);
    lp.elastic.store(elastic);
    lp.damping.store(damping);
    for (std::size_t k = 0; k < W; ++k) {
      v.require(same_value(total[k], parts.total),
                "lanes: the force differs from the scalar kernel's", L(total[k]), L(parts.total));
      v.require(same_value(elastic[k], parts.elastic),
                "lanes: the elastic part differs from the scalar kernel's", L(elastic[k]),
                L(parts.elastic));
      v.require(same_value(damping[k], parts.damping),
                "lanes: the damping part differs from the scalar kernel's", L(damping[k]),
                L(parts.damping));
    }
    if constexpr (K > 0) {
      V lf[K];
      std::memcpy(lf, &lh, sizeof(LH));
      T after[K];
      std::memcpy(after, &h1, sizeof(H));
      for (std::size_t q = 0; q < K; ++q) {
        T lane[W];
        lf[q].store(lane);
        for (std::size_t k = 0; k < W; ++k)
          v.require(same(lane[k], after[q]), "lanes: the history differs from the scalar kernel's",
                    L(lane[k]), L(after[q]));
      }
    }
  } else {
    (void)v, (void)law, (void)d, (void)rate, (void)m, (void)before, (void)parts, (void)h1;
  }
}

template <class Law>
void check_contract(robustness::verdict& v, const Law& law, typename Law::scalar_type d,
                    typename Law::scalar_type rate, typename Law::scalar_type m,
                    typename Law::history_type& h, ld scale) {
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
  check_lanes(v, law, d, rate, m, before, parts, h1);
  if (!cohesive::engaged(law, d, before)) {
    v.require(parts.total == T(0) && parts.elastic == T(0) && parts.damping == T(0),
              "not engaged: the force must be 0", L(parts.total), 0);
    v.require(same_bytes(h1, H{}), "not engaged: the history must reset to {}");
  } else if (std::isfinite(d) && std::fabs(L(d)) <= 1e6L * scale) {
    if (elastic_claim(law, d, before))
      v.require(!std::isnan(parts.elastic), "elastic force NaN for a finite δ", L(parts.elastic));
    if (std::isfinite(rate) && std::isfinite(m) && dashpot_representable(law, d, rate, m))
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

// ---- Luding's law --------------------------------------------------------------------------------

template <class T>
std::optional<cohesive::luding<T>> make_law(byte_source& in, fuzz::tag<cohesive::luding<T>>) {
  using Law = cohesive::luding<T>;
  typename Law::params p{};
  p.loading_stiffness = fuzz::positive<T>(in, -6, 12);
  const ld ratio = in.below(8) == 0 ? L(fuzz::positive<T>(in, 0, 12)) : 1 + in.log_uniform(-9, 3);
  p.unloading_stiffness = to<T>(L(p.loading_stiffness) * ratio);
  p.adhesive_stiffness = to<T>(L(p.loading_stiffness) * (in.below(8) == 0 ? 0 : in.log_uniform(-4, 2)));
  p.plastic_depth = fuzz::positive<T>(in, -6, 0);
  p.effective_radius = fuzz::positive<T>(in, -9, 3);
  p.damping = fuzz::nonnegative<T>(in, -6, 8);
  p.update = in.flag() ? cohesive::luding_update::first_order : cohesive::luding_update::exact;
  const cohesive::parameter_check c = Law::check(p);
  return fuzz::construct<Law>(c, [&] { return Law(p); });
}

template <class T>
std::string describe(const cohesive::luding<T>& l) {
  const auto& p = l.parameters();
  char text[320];
  std::snprintf(text, sizeof text,
                "luding<%s>{k1 = %.17Lg, k2^ = %.17Lg, kc = %.17Lg, phi = %.17Lg, R* = %.17Lg, "
                "γ = %.17Lg, update %d}: ",
                sizeof(T) == 4 ? "float" : "double", L(p.loading_stiffness),
                L(p.unloading_stiffness), L(p.adhesive_stiffness), L(p.plastic_depth),
                L(p.effective_radius), L(p.damping), static_cast<int>(p.update));
  return text;
}

template <class T>
ld overlap_scale(const cohesive::luding<T>& l) {
  return L(l.plastic_limit());
}

template <class T>
ld special_overlap(const cohesive::luding<T>& l, unsigned which) {
  switch (which % 4) {
    case 0: return L(l.plastic_limit());
    case 1: return L(l.pull_off_overlap());
    case 2: return L(l.equilibrium_overlap());
    default: return 0;
  }
}

/// Luding's bounds (long double, against the kernel's own lines to rounding): the elastic force
/// lies between the adhesive line −k_c δ and the loading envelope (k_1 δ up to δ*, k̂_2 δ − (k̂_2
/// − k_1) δ* beyond), the new δ_max is neither NaN nor negative and stays ≥ the old one off the
/// adhesive line, and a second evaluation at the same δ gives the same force.
template <class T>
void check_law(robustness::verdict& v, const cohesive::luding<T>& law, T d, T rate, T m,
               const typename cohesive::luding<T>::history_type& before) {
  using N = num<T>;
  if (!(d > T(0)) || !std::isfinite(d)) return;
  typename cohesive::luding<T>::history_type h = before;
  const T el = law.force_parts(d, rate, m, h).elastic;
  const ld k1 = L(law.loading_stiffness()), k2 = L(law.unloading_stiffness());
  const ld kc = L(law.adhesive_stiffness()), ds = L(law.plastic_limit()), x = L(d);
  const ld envelope = x <= ds ? k1 * x : k2 * x - (k2 - k1) * ds;
  const ld scale = k2 * (x + ds + L(before.max_overlap)) + kc * x;
  if (!(scale < N::comfortable()) || !std::isfinite(L(before.max_overlap))) return;
  // (k̂_2 − k_1 or k_c near the subnormal range carry no relative precision: no claim there.)
  if (!(k2 - k1 > N::tiny() / N::eps()) || (kc > 0 && !(kc > N::tiny() / N::eps()))) return;
  const ld tol = 64 * N::eps() * scale + 64 * N::denorm() * (1 + k2 + kc);
  v.require(L(el) <= envelope + tol, "luding: N_el above the loading envelope", L(el), envelope, tol);
  v.require(L(el) >= -kc * x - tol, "luding: N_el below the adhesive line −k_c δ", L(el), -kc * x,
            tol);
  v.require(!std::isnan(h.max_overlap) && !(h.max_overlap < T(0)),
            "luding: δ_max NaN or negative after a finite δ > 0", L(h.max_overlap));
  typename cohesive::luding<T>::history_type again = h;
  const T el2 = law.force_parts(d, T(0), T(0), again).elastic;
  if (law.update_rule() == cohesive::luding_update::exact)
    v.near(L(el2), L(el), tol, "luding (exact update): a second evaluation at δ moved the force");
}

// ---- adhesion compositions --------------------------------------------------------------------------

template <class T>
using hooke_reversible = cohesive::with_adhesion<cohesive::jkr_hooke<T>, cohesive::reversible_adhesion<T>>;
template <class T>
using hooke_irreversible =
    cohesive::with_adhesion<cohesive::jkr_hooke<T>, cohesive::irreversible_adhesion<T>>;
template <class T>
using hertz_sjkr = cohesive::with_adhesion<cohesive::dmt_hertz<T>, cohesive::sjkr_cohesion<T>>;
template <class T>
using hooke_bridge = cohesive::with_adhesion<cohesive::jkr_hooke<T>, cohesive::liquid_bridge<T>>;

template <class T>
std::optional<cohesive::jkr_hooke<T>> spring(byte_source& in) {
  using Law = cohesive::jkr_hooke<T>;
  typename Law::params p{};
  p.stiffness = fuzz::positive<T>(in, -6, 9);
  p.adhesion = T(0);
  p.damping = fuzz::damping_rate<T>(in, p.stiffness);
  return fuzz::construct<Law>(Law::check(p), [&] { return Law(p); });
}

template <class Rep, class Adh>
std::optional<cohesive::with_adhesion<Rep, Adh>> compose(const std::optional<Rep>& r,
                                                         const std::optional<Adh>& a) {
  if (!r || !a) return std::nullopt;
  return cohesive::add_adhesion(*r, *a);
}

template <class T, class Part>
std::optional<Part> pull_with_tail(byte_source& in) {
  typename Part::params p{};
  p.adhesion = fuzz::positive<T>(in, -6, 4);
  p.stiffness = fuzz::positive<T>(in, -6, 9);
  return fuzz::construct<Part>(Part::check(p), [&] { return Part(p); });
}

template <class T>
std::optional<hooke_reversible<T>> make_law(byte_source& in, fuzz::tag<hooke_reversible<T>>) {
  const auto r = spring<T>(in);
  return compose(r, pull_with_tail<T, cohesive::reversible_adhesion<T>>(in));
}
template <class T>
std::optional<hooke_irreversible<T>> make_law(byte_source& in, fuzz::tag<hooke_irreversible<T>>) {
  const auto r = spring<T>(in);
  return compose(r, pull_with_tail<T, cohesive::irreversible_adhesion<T>>(in));
}
template <class T>
std::optional<hertz_sjkr<T>> make_law(byte_source& in, fuzz::tag<hertz_sjkr<T>>) {
  using Hertz = cohesive::dmt_hertz<T>;
  typename Hertz::params hp{};
  hp.stiffness = fuzz::positive<T>(in, -6, 9);
  hp.adhesion = T(0);
  hp.damping = fuzz::damping_rate<T>(in, hp.stiffness);
  const auto r = fuzz::construct<Hertz>(Hertz::check(hp), [&] { return Hertz(hp); });
  using Part = cohesive::sjkr_cohesion<T>;
  typename Part::params p{};
  p.cohesion_energy_density = fuzz::positive<T>(in, -3, 9);
  p.radius_i = fuzz::positive<T>(in, -7, 1);
  p.radius_j = in.flag() ? p.radius_i : fuzz::positive<T>(in, -7, 1);
  p.area = in.flag() ? cohesive::sjkr_area::lens : cohesive::sjkr_area::linear;
  const auto a = fuzz::construct<Part>(Part::check(p), [&] { return Part(p); });
  return compose(r, a);
}
template <class T>
std::optional<hooke_bridge<T>> make_law(byte_source& in, fuzz::tag<hooke_bridge<T>>) {
  const auto r = spring<T>(in);
  using Part = cohesive::liquid_bridge<T>;
  typename Part::params p{};
  p.radius = fuzz::positive<T>(in, -7, 1);
  p.volume = to<T>(L(p.radius) * L(p.radius) * L(p.radius) * in.log_uniform(-6, -1));
  if (in.below(16) == 0) p.volume = fuzz::positive<T>(in, -20, 0);
  p.surface_tension = fuzz::positive<T>(in, -4, 1);
  p.contact_angle = to<T>(in.unit() * 1.5707963L);
  p.model = in.flag() ? cohesive::capillary_model::willett : cohesive::capillary_model::rabinovich;
  if (in.flag()) {
    p.viscosity = fuzz::positive<T>(in, -5, 1);
    p.effective_radius = to<T>(L(p.radius) / 2);
    p.minimum_gap = to<T>(L(p.radius) * in.log_uniform(-6, -2));
  }
  const auto a = fuzz::construct<Part>(Part::check(p), [&] { return Part(p); });
  return compose(r, a);
}

template <class T>
std::string describe_part(const cohesive::reversible_adhesion<T>& a) {
  return "reversible{f0 = " + std::to_string(L(a.parameters().adhesion)) + ", ka = " +
         std::to_string(L(a.parameters().stiffness)) + "}";
}
template <class T>
std::string describe_part(const cohesive::irreversible_adhesion<T>& a) {
  return "irreversible{f0 = " + std::to_string(L(a.parameters().adhesion)) + ", ka = " +
         std::to_string(L(a.parameters().stiffness)) + "}";
}
template <class T>
std::string describe_part(const cohesive::sjkr_cohesion<T>& a) {
  char text[200];
  const auto& p = a.parameters();
  std::snprintf(text, sizeof text, "sjkr{k_coh = %.17Lg, R_i = %.17Lg, R_j = %.17Lg, area %d}",
                L(p.cohesion_energy_density), L(p.radius_i), L(p.radius_j),
                static_cast<int>(p.area));
  return text;
}
template <class T>
std::string describe_part(const cohesive::liquid_bridge<T>& a) {
  char text[300];
  const auto& p = a.parameters();
  std::snprintf(text, sizeof text,
                "bridge{V = %.17Lg, γ_l = %.17Lg, θ = %.17Lg, R = %.17Lg, model %d, η = %.17Lg, "
                "R* = %.17Lg, h_min = %.17Lg}",
                L(p.volume), L(p.surface_tension), L(p.contact_angle), L(p.radius),
                static_cast<int>(p.model), L(p.viscosity), L(p.effective_radius),
                L(p.minimum_gap));
  return text;
}

template <class Rep, class Adh>
std::string describe(const cohesive::with_adhesion<Rep, Adh>& l) {
  char text[200];
  std::snprintf(text, sizeof text, "with_adhesion<%s>{k = %.17Lg, γ = %.17Lg, N_c = %.17Lg, range %.17Lg} + ",
                sizeof(typename Rep::scalar_type) == 4 ? "float" : "double",
                L(l.repulsive().stiffness()), L(l.repulsive().damping()), L(l.adhesion()),
                L(cohesive::interaction_range(l)));
  return text + describe_part(l.adhesion_part()) + ": ";
}

template <class Rep, class Adh>
ld overlap_scale(const cohesive::with_adhesion<Rep, Adh>& l) {
  const ld range = L(cohesive::interaction_range(l));
  return range > 0 ? range : L(l.adhesion() > 0 ? l.adhesion() : 1) / L(l.repulsive().stiffness());
}

template <class Rep, class Adh>
ld special_overlap(const cohesive::with_adhesion<Rep, Adh>& l, unsigned which) {
  switch (which % 3) {
    case 0: return 0;
    case 1: return -L(cohesive::interaction_range(l));
    default: return L(l.adhesion()) / L(l.repulsive().stiffness());
  }
}

/// The composition is exactly the sum of its parts evaluated alone, each on its own history,
/// which it must carry the same way.
template <class Rep, class Adh>
void check_law(robustness::verdict& v, const cohesive::with_adhesion<Rep, Adh>& law,
               typename Rep::scalar_type d, typename Rep::scalar_type rate,
               typename Rep::scalar_type m,
               const typename cohesive::with_adhesion<Rep, Adh>::history_type& before) {
  using T = typename Rep::scalar_type;
  typename cohesive::with_adhesion<Rep, Adh>::history_type h = before;
  const cohesive::normal_force_parts<T> sum = law.force_parts(d, rate, m, h);
  typename Rep::history_type hr = before.repulsive();
  typename Adh::history_type ha = before.adhesion();
  const cohesive::normal_force_parts<T> r = law.repulsive().force_parts(d, rate, m, hr);
  const cohesive::normal_force_parts<T> a = law.adhesion_part().force_parts(d, rate, m, ha);
  v.require(same(sum.elastic, T(r.elastic + a.elastic)),
            "with_adhesion: elastic force is not the sum of the parts'", L(sum.elastic),
            L(r.elastic) + L(a.elastic));
  v.require(same(sum.damping, T(r.damping + a.damping)),
            "with_adhesion: damping is not the sum of the parts'", L(sum.damping),
            L(r.damping) + L(a.damping));
  v.require(same_bytes(h.repulsive(), hr) && same_bytes(h.adhesion(), ha),
            "with_adhesion: a part's history differs from the part evaluated alone");
  // An adhesion part never pushes.
  v.require(!(a.elastic > T(0)), "with_adhesion: the adhesion part pushes", L(a.elastic));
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
    check_contract(v, law, d, rate, m, h, scale);
    check_law(v, law, d, rate, m, before);
    if (!v.ok()) {
      char text[160];
      std::snprintf(text, sizeof text, " (at δ = %.17Lg, δ̇ = %.17Lg, m = %.17Lg, step %u)", L(d),
                    L(rate), L(m), i);
      v.annotate(text);
    }
    fuzz::require(v);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  byte_source in(data, size);
  switch (in.below(12)) {
    case 0: run<cohesive::jkr<float>>(in); break;
    case 1: run<cohesive::jkr<double>>(in); break;
    case 2: run<cohesive::luding<float>>(in); break;
    case 3: run<cohesive::luding<double>>(in); break;
    case 4: run<hooke_reversible<float>>(in); break;
    case 5: run<hooke_reversible<double>>(in); break;
    case 6: run<hooke_irreversible<float>>(in); break;
    case 7: run<hooke_irreversible<double>>(in); break;
    case 8: run<hertz_sjkr<float>>(in); break;
    case 9: run<hertz_sjkr<double>>(in); break;
    case 10: run<hooke_bridge<float>>(in); break;
    default: run<hooke_bridge<double>>(in); break;
  }
  return 0;
}
