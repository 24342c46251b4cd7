// The lane kernels of the adhesion parts, the liquid bridge and their sums with a repulsive law
// (adhesion_parts.hpp, liquid_bridge.hpp, adhesive.hpp): on detail::lanes they must give the
// scalar kernels' bits, force parts and histories included, and the batch drivers (which take
// the lanes) the scalar loop's. The oracle here is the scalar kernel, itself tested against
// closed forms in test_adhesive.cpp and test_liquid_bridge.cpp; what these tests can catch is
// a lane kernel that computes a different expression, masks the wrong lanes or loses a history.
//
// The overlaps walk randomly (fixed seeds) across every junction of each law: far beyond the
// range, the tail or the gap, touch, contact, deep overlap, and the special values NaN, ±inf,
// ±0 and the junctions themselves.
#include <catch2/catch.hpp>
#include <cohesive/adhesive.hpp>
#include <cohesive/batch.hpp>
#include <cohesive/contact.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/liquid_bridge.hpp>
#include <cohesive/luding.hpp>
#include <cohesive/tangential.hpp>

#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

using cohesive::capillary_model;
using cohesive::irreversible_adhesion;
using cohesive::liquid_bridge;
using cohesive::reversible_adhesion;
using cohesive::sjkr_area;
using cohesive::sjkr_cohesion;
using cohesive::with_adhesion;

namespace {

template <class S>
bool same_bits(S a, S b) {
  return std::memcmp(&a, &b, sizeof(S)) == 0;
}

template <class S>
using hooke = cohesive::jkr_hooke<S>;

/// The histories' scalars, for a bitwise comparison (an empty history has none).
template <class H, class S>
std::vector<S> fields_of(const H& h) {
  constexpr std::size_t k = cohesive::detail::history_fields<H, S>;
  std::vector<S> out(k);
  if (k > 0) std::memcpy(out.data(), &h, sizeof(H));
  return out;
}

/// One packet of the law's lane kernels against the scalar kernels, over a random walk of
/// `steps` overlaps in units of `scale` on [lo, hi], with special values mixed in.
template <class Law>
void check_lanes_against_scalar(const Law& law, double lo, double hi, double scale,
                                std::uint32_t seed, int steps = 4000) {
  using S = typename Law::scalar_type;
  using V = cohesive::detail::lanes<S>;
  using H = typename Law::history_type;
  using L = typename Law::template history_of<V>;
  constexpr std::size_t W = V::width;
  STATIC_REQUIRE(cohesive::detail::lane_law<Law> == cohesive::detail::packet_info<S>::vectorised);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi), rate(-1, 1), small(-0.03, 0.03);
  std::vector<H> scalar_h(W);
  double d[W];
  for (std::size_t k = 0; k < W; ++k) d[k] = u(rng);
  const S special[] = {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity(),
                       -std::numeric_limits<S>::infinity(), S(0), -S(0),
                       std::numeric_limits<S>::denorm_min(), -cohesive::interaction_range(law)};
  int engaged = 0, idle = 0;
  for (int step = 0; step < steps; ++step) {
    S ov[W], v[W], m[W], out[W], el[W], damp[W];
    for (std::size_t k = 0; k < W; ++k) {
      d[k] = step % 37 == 0 ? u(rng) : d[k] + small(rng) * (hi - lo);
      ov[k] = static_cast<S>(d[k] * scale);
      v[k] = static_cast<S>(rate(rng) * (step % 5 == 0 ? 0 : 1));
      m[k] = S(0.25);
    }
    if (step % 11 == 0) ov[static_cast<std::size_t>(step) % W] = special[(step / 11) % 7];
    // the histories into lanes, field by field
    L lane_h{};
    {
      constexpr std::size_t K = cohesive::detail::history_fields<H, S>;
      if constexpr (K > 0) {
        S cols[K][W];
        for (std::size_t k = 0; k < W; ++k) {
          const std::vector<S> f = fields_of<H, S>(scalar_h[k]);
          for (std::size_t q = 0; q < K; ++q) cols[q][k] = f[q];
        }
        V lanes_of[K];
        for (std::size_t q = 0; q < K; ++q) lanes_of[q] = V::load(cols[q]);
        std::memcpy(&lane_h, lanes_of, sizeof(L));
      }
    }
    const auto mask = cohesive::engaged(law, V::load(ov), lane_h);
    const auto touch = cohesive::touching(law, V::load(ov), lane_h);
    const auto parts = law.force_parts(V::load(ov), V::load(v), V::load(m), lane_h);
    parts.total.store(out);
    parts.elastic.store(el);
    parts.damping.store(damp);
    const V on = select(mask, V(1), V(0)), touching = select(touch, V(1), V(0));
    S on_s[W], touch_s[W];
    on.store(on_s);
    touching.store(touch_s);
    constexpr std::size_t K = cohesive::detail::history_fields<H, S>;
    S lane_fields[K > 0 ? K : 1][W];
    if constexpr (K > 0) {
      V lanes_of[K];
      std::memcpy(lanes_of, &lane_h, sizeof(L));
      for (std::size_t q = 0; q < K; ++q) lanes_of[q].store(lane_fields[q]);
    }
    for (std::size_t k = 0; k < W; ++k) {
      H copy = scalar_h[k];
      const bool was_engaged = cohesive::engaged(law, ov[k], scalar_h[k]);
      const bool was_touching = cohesive::touching(law, ov[k], scalar_h[k]);
      const auto sp = law.force_parts(ov[k], v[k], m[k], scalar_h[k]);
      const S f = law.force(ov[k], v[k], m[k], copy);
      INFO("step " << step << ", lane " << k << ", δ = " << ov[k] << ", δ̇ = " << v[k]);
      CHECK(same_bits(out[k], sp.total));
      CHECK(same_bits(el[k], sp.elastic));
      CHECK(same_bits(damp[k], sp.damping));
      CHECK(same_bits(f, sp.total));
      CHECK((on_s[k] == S(1)) == was_engaged);
      CHECK((touch_s[k] == S(1)) == was_touching);
      const std::vector<S> sf = fields_of<H, S>(scalar_h[k]);
      for (std::size_t q = 0; q < K; ++q) CHECK(same_bits(lane_fields[q][k], sf[q]));
      (was_engaged ? engaged : idle) += 1;
    }
  }
  // the walk visited both sides
  CHECK(engaged > steps / 10);
  CHECK(idle > steps / 10);
}

/// batch_force (lanes and a scalar tail) against the scalar loop, histories as objects.
template <class Law>
void check_batch_force(const Law& law, double lo, double hi, double scale, std::uint32_t seed) {
  using S = typename Law::scalar_type;
  using H = typename Law::history_type;
  const std::size_t n = 53;  // packets of every width, and a tail
  std::vector<S> d(n), v(n), m(n, S(0.25)), f(n), expect(n);
  std::vector<H> objects(n), scalar(n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi), rate(-1, 1);
  for (int step = 0; step < 200; ++step) {
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = static_cast<S>(u(rng) * scale);
      v[i] = static_cast<S>(rate(rng));
      expect[i] = law.force(d[i], v[i], m[i], scalar[i]);
    }
    if constexpr (std::is_empty<H>::value) {
      cohesive::batch_force(law, n, d.data(), v.data(), m.data(), f.data());
    } else {
      cohesive::batch_force(law, n, d.data(), v.data(), m.data(), objects.data(), f.data());
    }
    for (std::size_t i = 0; i < n; ++i) {
      INFO("step " << step << ", contact " << i << ", δ = " << d[i]);
      CHECK(same_bits(f[i], expect[i]));
      const std::vector<S> a = fields_of<H, S>(objects[i]), b = fields_of<H, S>(scalar[i]);
      for (std::size_t q = 0; q < a.size(); ++q) CHECK(same_bits(a[q], b[q]));
    }
  }
}

template <class Law>
void check_both(const Law& law, double lo, double hi, double scale, std::uint32_t seed) {
  check_lanes_against_scalar(law, lo, hi, scale, seed);
  check_batch_force(law, lo, hi, scale, seed + 1000u);
}

}  // namespace

TEMPLATE_TEST_CASE("adhesion parts: lane kernels equal the scalar kernels bit for bit",
                   "[adhesive][generic]", float, double) {
  using S = TestType;
  // range r = f_0/k_a = 0.02
  check_both(reversible_adhesion<S>(S(2), S(100)), -2, 2, 0.02, 1u);
  check_both(irreversible_adhesion<S>(S(2), S(100)), -2, 2, 0.02, 2u);
  // the lens closes at δ = 2 min R = 2e-3
  check_both(sjkr_cohesion<S>({S(3e5), S(1e-3), S(4e-3), sjkr_area::lens}), -0.5, 1.5, 2e-3, 3u);
  check_both(sjkr_cohesion<S>({S(3e5), S(1e-3), S(4e-3), sjkr_area::linear}), -0.5, 1.5, 2e-3,
             4u);
}

TEMPLATE_TEST_CASE("liquid bridge: lane kernels equal the scalar kernels bit for bit",
                   "[liquid_bridge][generic]", float, double) {
  using S = TestType;
  // R = 1e-3, V = 1e-11 (V/R³ = 1e-2), θ = 0.3: s_c = 1.15 V^{1/3} ≈ 2.5e-4
  for (const capillary_model model : {capillary_model::willett, capillary_model::rabinovich}) {
    const liquid_bridge<S> dry({S(1e-11), S(0.072), S(0.3), S(1e-3), model});
    const S sc = dry.rupture_distance();
    check_both(dry, -1.5, 0.5, double(sc), 5u);
    // with lubrication: η = 1e-3 Pa s, R* = 5e-4, h_min = 1e-6
    const liquid_bridge<S> wet(
        {S(1e-11), S(0.072), S(0.3), S(1e-3), model, S(1e-3), S(5e-4), S(1e-6)});
    check_both(wet, -1.5, 0.5, double(sc), 6u);
  }
}

TEMPLATE_TEST_CASE("with_adhesion: the sums run in lanes, bit for bit as the scalar code",
                   "[adhesive][generic]", float, double) {
  using S = TestType;
  const hooke<S> spring(S(1e4), S(0), S(3));
  const cohesive::dmt_hertz<S> hertz(S(1e6), S(0), S(3));
  const liquid_bridge<S> bridge({S(1e-11), S(0.072), S(0.3), S(1e-3),
                                 capillary_model::rabinovich, S(1e-3), S(5e-4), S(1e-6)});
  const double sc = double(bridge.rupture_distance());
  check_both(cohesive::add_adhesion(spring, reversible_adhesion<S>(S(2e-2), S(1))), -2, 2, 0.02,
             7u);
  check_both(cohesive::add_adhesion(spring, irreversible_adhesion<S>(S(2e-2), S(1))), -2, 2,
             0.02, 8u);
  check_both(cohesive::add_adhesion(hertz, sjkr_cohesion<S>({S(3e5), S(1e-3), S(4e-3)})), -0.5,
             1.5, 2e-3, 9u);
  check_both(cohesive::add_adhesion(spring, bridge), -1.5, 1, sc, 10u);
  // repulsive laws with histories of their own: the two histories side by side in lanes
  const cohesive::dmt_hooke_hysteretic<S> hyst(S(1e4), S(3e4), S(0.5), S(3));
  check_both(cohesive::add_adhesion(hyst, irreversible_adhesion<S>(S(2e-2), S(1))), -2, 4,
             double(hyst.adhesion() / hyst.loading_stiffness()), 11u);
  const cohesive::jkr<S> full({S(1e9), S(5e-6), S(0.05), S(3e5)});
  check_both(cohesive::add_adhesion(full, bridge), -1.5, 1, sc, 12u);
  STATIC_REQUIRE(sizeof(typename decltype(cohesive::add_adhesion(
                     full, bridge))::template history_of<cohesive::detail::lanes<S>>) ==
                 2 * sizeof(cohesive::detail::lanes<S>));
}

TEMPLATE_TEST_CASE("with_adhesion in a contact: batch_evaluate in lanes, no friction across the gap",
                   "[adhesive][contact][batch]", float, double) {
  using S = TestType;
  using law_t = with_adhesion<hooke<S>, liquid_bridge<S>>;
  using tangential = cohesive::cundall_strack<S, 3>;
  using contact_t = cohesive::contact<law_t, tangential>;
  STATIC_REQUIRE(cohesive::detail::lane_contact<contact_t> ==
                 cohesive::detail::packet_info<S>::vectorised);
  const law_t law(hooke<S>(S(1e3), S(0), S(2)),
                  liquid_bridge<S>({S(1e-11), S(0.072), S(0.3), S(1e-3)}));
  const contact_t c(law, tangential(S(300), S(1), S(0.5)));
  const S sc = law.adhesion_part().rupture_distance();
  const S dt = S(1e-5);
  const std::size_t n = 45;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1.5, 1.0), w(-1, 1);
  std::vector<S> nx(n, S(1)), ny(n, S(0)), nz(n, S(0)), d(n), dd(n), vx(n), vy(n), vz(n),
      ai(n, S(1e-3)), aj(n, S(1e-3)), me(n, S(1e-6));
  std::vector<S> normal_h(n, S(0)), sx(n, S(0)), sy(n, S(0)), sz(n, S(0));
  std::vector<S> fx(n), fy(n), fz(n), tix(n), tiy(n), tiz(n), tjx(n), tjy(n), tjz(n), fn(n);
  std::vector<typename contact_t::history_type> hist(n);
  int gap = 0, touching = 0;
  for (int step = 0; step < 300; ++step) {
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = static_cast<S>(u(rng)) * sc;
      dd[i] = static_cast<S>(w(rng) * 1e-2);
      vy[i] = static_cast<S>(w(rng) * 1e-2);
      vz[i] = static_cast<S>(w(rng) * 1e-2);
      vx[i] = S(0);
    }
    cohesive::batch_geometry<S, 3> g{};
    g.normal[0] = nx.data(); g.normal[1] = ny.data(); g.normal[2] = nz.data();
    g.overlap = d.data();
    g.overlap_rate = dd.data();
    g.tangential_velocity[0] = vx.data(); g.tangential_velocity[1] = vy.data();
    g.tangential_velocity[2] = vz.data();
    g.arm_i = ai.data();
    g.arm_j = aj.data();
    g.effective_mass = me.data();
    cohesive::batch_contact_history<S, 3> h{normal_h.data(), {sx.data(), sy.data(), sz.data()}};
    cohesive::batch_contact_result<S, 3> out{{fx.data(), fy.data(), fz.data()},
                                            {tix.data(), tiy.data(), tiz.data()},
                                            {tjx.data(), tjy.data(), tjz.data()},
                                            fn.data()};
    cohesive::batch_evaluate(c, n, g, dt, h, out);
    for (std::size_t i = 0; i < n; ++i) {
      cohesive::contact_geometry<S, 3> one{};
      one.normal = cohesive::vector_t<S, 3>(nx[i], ny[i], nz[i]);
      one.tangential_velocity = cohesive::vector_t<S, 3>(vx[i], vy[i], vz[i]);
      one.relative_rotation = cohesive::vector_t<S, 3>::Zero();
      one.overlap = d[i];
      one.overlap_rate = dd[i];
      one.arm_i = ai[i];
      one.arm_j = aj[i];
      one.effective_mass = me[i];
      const auto r = c.evaluate(one, dt, hist[i]);
      INFO("step " << step << ", contact " << i << ", δ/s_c = " << d[i] / sc);
      // the normal law runs bit for bit; the spring–slider to rounding (batch.hpp)
      CHECK(same_bits(fn[i], r.normal_force));
      CHECK(same_bits(normal_h[i], hist[i].normal().adhesion().formed));
      const S tol = S(64) * std::numeric_limits<S>::epsilon() *
                    (std::fabs(r.normal_force) + law.adhesion());
      CHECK(std::fabs(fy[i] - r.force[1]) <= tol);
      CHECK(std::fabs(fz[i] - r.force[2]) <= tol);
      CHECK(std::fabs(sy[i] - hist[i].tangential().spring[1]) <= tol / S(300));
      CHECK(std::fabs(tiy[i] - r.torque_i[1]) <= tol * S(1e-3));
      if (d[i] <= S(0) && hist[i].normal().adhesion().formed > S(0)) {
        ++gap;  // held across the gap: no friction, no spring
        CHECK(fy[i] == S(0));
        CHECK(sy[i] == S(0));
        CHECK(fn[i] < S(0));
      }
      if (d[i] > S(0)) ++touching;
      // one step compared at a time: the scalar histories into the arrays
      normal_h[i] = hist[i].normal().adhesion().formed;
      sx[i] = hist[i].tangential().spring[0];
      sy[i] = hist[i].tangential().spring[1];
      sz[i] = hist[i].tangential().spring[2];
    }
  }
  CHECK(gap > 500);
  CHECK(touching > 500);
}
