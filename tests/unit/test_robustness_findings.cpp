// What the fuzzers found (docs/robustness.md, "Findings"), one test each, on the smallest input
// that shows it; each fails on the header as it was when the finding was made and guards the
// fix. The same invariants run in the fuzzers (tests/support/robustness_*.hpp; a limit still
// open is gated by a named predicate there, and -DROBUSTNESS_STRICT removes every gate).
#include <catch2/catch.hpp>
#include <cohesive/adhesion_parts.hpp>
#include <cohesive/batch.hpp>
#include <cohesive/contact.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/geometry.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/luding.hpp>
#include <cohesive/mindlin.hpp>
#include <cohesive/rolling.hpp>
#include <cohesive/tangential.hpp>
#include <cohesive/twisting.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "robustness_checks.hpp"
#include "robustness_contact.hpp"

namespace {
using robustness::L;
using robustness::ld;
}  // namespace

// ---- F1 --------------------------------------------------------------------------------------------
TEST_CASE("F1: Hookean-JKR with N_c k_n > max²/4 stays above −N_c", "[robustness][findings]") {
  // The constructor stored sqrt(4 N_c k_n) as 2 sqrt(N_c) sqrt(k_n), which overflows in float
  // when N_c k_n > 8.5e75: N_el was −inf at every δ > 0 (NaN where k_n sqrt(δ) overflows too)
  // although N_el ≥ −N_c always. Here the true value is k δ − 2 sqrt(N_c k δ) = 3e8 − 6e23.
  const cohesive::jkr_hooke<float> law(3e38f, 3e38f);
  const float d = 1e-30f;
  const float n = law.elastic_force(d);
  CHECK(n >= -law.adhesion());
  CHECK(std::isfinite(n));
  const ld exact = L(3e38f) * L(d) - 2 * std::sqrt(L(3e38f) * L(3e38f) * L(d));
  CHECK(std::fabs(L(n) - exact) <= 4 * L(std::numeric_limits<float>::epsilon()) * std::fabs(exact));
  // The same in double at the top of the range, and the analysis members built on the root.
  const double big = std::numeric_limits<double>::max();
  const cohesive::jkr_hooke<double> wide(big, big);
  const double nd = wide.elastic_force(1e-300);  // true value −2 max 1e-150 = −3.6e158
  CHECK(std::isfinite(nd));
  CHECK(std::fabs(L(nd) - (L(big) * 1e-300L - 2 * L(big) * 1e-150L)) <= 1e-13L * 2 * L(big) * 1e-150L);
  CHECK(wide.elastic_force(big) == std::numeric_limits<double>::infinity());  // k δ beyond the range
  // −U(δ) = δ^{3/2} ((4/3) sqrt(N_c k) − ½ k sqrt δ) = 4e8 at δ = 1e-20 (it was +inf).
  const float w = law.separation_work(1e-20f);
  const ld w_exact = 1e-30L * (4 * L(3e38f) / 3 - L(3e38f) * 1e-10L / 2);
  CHECK(std::fabs(L(w) - w_exact) <= 1e-5L * w_exact);
  // A collision with almost no energy rises to where U = 0 again: sqrt δ = (8/3) sqrt(N_c/k),
  // δ = 64/9 (it was NaN).
  const float dmax = law.max_overlap(1e-20f, 1.f);
  CHECK(std::fabs(dmax - 64.f / 9.f) < 1e-5f);
}

TEMPLATE_TEST_CASE("F1: the Hookean-JKR kernel is bit for bit s (k s − 2 sqrt(N_c) sqrt(k)) where that is representable",
                   "[robustness][findings]", float, double) {
  // The fix evaluates 2 s (½ k s − r), r = sqrt(N_c) sqrt(k); the factors 2 and ½ are exact,
  // so nothing changes where 2 r is finite (batch.hpp forms 2 r itself and must keep agreeing).
  using T = TestType;
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> u(-12, 12);
  long mismatches = 0;
  for (int i = 0; i < 20000; ++i) {
    const T k = T(std::pow(10.0, u(rng))), nc = T(std::pow(10.0, u(rng))), d = T(std::pow(10.0, u(rng)));
    const cohesive::jkr_hooke<T> law(k, nc);
    const T root = T(2) * std::sqrt(nc) * std::sqrt(k);
    const T s = std::sqrt(d);
    const T plain = s * (k * s - root);
    if (std::isnormal(plain) && !robustness::same(law.elastic_force(d), plain)) ++mismatches;
  }
  CHECK(mismatches == 0);
}

// ---- F3 --------------------------------------------------------------------------------------------
TEST_CASE("F3: dmt_hertz::force_parts agrees with force when sqrt(δ) m_eff overflows",
          "[robustness][findings]") {
  // force() forms the viscous part as sqrt(δ) ((m_eff γ_n) δ̇); force_parts() formed it as
  // ((sqrt(δ) m_eff) γ_n) δ̇: with δ̇ = 0 and sqrt(δ) m_eff beyond the range that was
  // inf × 0 = NaN, so composed contacts (which call force_parts) got NaN where force() is finite.
  const cohesive::dmt_hertz<double> law(1e-300, 1.0, 1e-10);
  typename cohesive::dmt_hertz<double>::history_type h{};
  const double d = 6.6e215, rate = 0, m = 1.7e308;
  const double n = law.force(d, rate, m);
  REQUIRE(std::isfinite(n));
  const auto parts = law.force_parts(d, rate, m, h);
  CHECK(parts.total == n);
  CHECK(parts.damping == 0.0);
  CHECK(parts.elastic == law.elastic_force(d));
}

// ---- F6 --------------------------------------------------------------------------------------------
TEST_CASE("F6: batch_force<float> uses a square root accurate to a few ulps, and agrees there",
          "[robustness][findings]") {
  // Pinned: for normal overlaps the float batch of the square-root laws agrees with the scalar
  // kernel to 32 eps of the term scale (Eigen's fast psqrt: an rsqrt estimate plus one Newton
  // step); measured worst case about 8 ulps of the result (docs/robustness.md).
  const cohesive::jkr_hooke<float> jkr(2e5f, 100.f, 3.f);
  const cohesive::dmt_hertz<float> hertz(1e6f, 50.f, 3.f);
  std::vector<float> d, r, m, out(4096);
  for (int i = 0; i < 4096; ++i) {
    d.push_back(std::ldexp(1.0f + float(i % 97) / 97.0f, -30 + i % 40));
    r.push_back(float(i % 7) - 3.0f);
    m.push_back(0.5f);
  }
  const float eps = std::numeric_limits<float>::epsilon();
  cohesive::batch_force(jkr, d.size(), d.data(), r.data(), m.data(), out.data());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const auto ref = robustness::reference_of(jkr, d[i], r[i], m[i]);
    INFO("JKR δ = " << d[i]);
    CHECK(std::fabs(L(out[i]) - L(jkr.force(d[i], r[i], m[i]))) <=
          32 * L(eps) * (ref.elastic_scale + ref.damping_scale));
  }
  cohesive::batch_force(hertz, d.size(), d.data(), r.data(), m.data(), out.data());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const auto ref = robustness::reference_of(hertz, d[i], r[i], m[i]);
    INFO("Hertz δ = " << d[i]);
    CHECK(std::fabs(L(out[i]) - L(hertz.force(d[i], r[i], m[i]))) <=
          32 * L(eps) * (ref.elastic_scale + ref.damping_scale));
  }
}

TEST_CASE("F6: batch_force<float> agrees with the scalar kernel at subnormal and infinite overlaps",
          "[robustness][findings]") {
  // Eigen 3.4's psqrt<Packet4f> (EIGEN_FAST_MATH, the default) flushes a subnormal argument to 0
  // and returns NaN for +inf; batch.hpp must use the exact square root for float packets to
  // agree with the scalar kernels "to rounding", as it says.
  const cohesive::jkr_hooke<float> law(1.f, 1.f);
  const float d[4] = {1e-40f, 1e-39f, std::numeric_limits<float>::infinity(), 2.f};
  const float r[4] = {0, 0, 0, 0}, m[4] = {1, 1, 1, 1};
  float out[4];
  cohesive::batch_force(law, 4, d, r, m, out);
  for (int i = 0; i < 4; ++i) {
    INFO("δ = " << d[i] << ": batch " << out[i] << ", scalar " << law.force(d[i], r[i], m[i]));
    CHECK(robustness::same(out[i], law.force(d[i], r[i], m[i])));
  }
}

// ---- F7 --------------------------------------------------------------------------------------------
namespace {
cohesive::contact_geometry<float, 3> sliding_geometry(float speed) {
  cohesive::contact_geometry<float, 3> g{};
  g.normal = cohesive::vector_t<float, 3>(0, 0, 1);
  g.overlap = 1e-3f;
  g.overlap_rate = 0;
  g.tangential_velocity = cohesive::vector_t<float, 3>(speed, 0, 0);
  g.relative_rotation = cohesive::vector_t<float, 3>(0, 0, 0);
  g.arm_i = g.arm_j = 0.5f;
  g.effective_radius = 0.25f;
  g.effective_mass = 1;
  return g;
}
}  // namespace

TEST_CASE("F7: the Coulomb cap and the spring rotation hold for tiny and huge float vectors",
          "[robustness][findings]") {
  // The sliders compared |F|² with F_max²: below sqrt(min) both squares underflow (the cap was
  // skipped), above sqrt(max) |F|² overflows (the force became 0 instead of F_max; NaN with an
  // infinite component). coulomb.hpp's detail::coulomb_cap compares stable norms.
  using V = cohesive::vector_t<float, 3>;
  V small(1e-23f, 0, 0);
  CHECK(cohesive::detail::coulomb_cap(small, 1e-25f));
  CHECK(std::fabs(small[0] - 1e-25f) <= 1e-31f);
  V huge(1e20f, 0, 0);
  CHECK(cohesive::detail::coulomb_cap(huge, 1.f));
  CHECK(std::fabs(huge[0] - 1.f) < 1e-6f);
  V diagonal(3e30f, -4e30f, 0);
  CHECK(cohesive::detail::coulomb_cap(diagonal, 5.f));
  CHECK(std::fabs(diagonal[0] - 3.f) < 1e-5f);
  CHECK(std::fabs(diagonal[1] + 4.f) < 1e-5f);
  V infinite(-std::numeric_limits<float>::infinity(), 1.f, 0);
  CHECK(cohesive::detail::coulomb_cap(infinite, 2.f));
  CHECK(infinite == V(-2.f, 0, 0));
  V tiny_limit(1e30f, 0, 0);  // f_max/|f| = 1e-70 underflows: scale the unit vector instead
  CHECK(cohesive::detail::coulomb_cap(tiny_limit, 1e-40f));
  CHECK(tiny_limit[0] == 1e-40f);
  V below(3e-20f, 4e-20f, 0);  // |f| = 5e-20 < 6e-20: no slip, even though |f|² underflows
  CHECK_FALSE(cohesive::detail::coulomb_cap(below, 6e-20f));
  CHECK(below == V(3e-20f, 4e-20f, 0));
  // rotate_into_plane keeps the length of a spring whose square overflows or underflows.
  const V n(0, 0, 1);
  const V r1 = cohesive::detail::rotate_into_plane(V(3e25f, 0, 4e25f), n);
  CHECK(std::fabs(r1[0] - 5e25f) <= 5e25f * 1e-6f);
  CHECK(r1[2] == 0.f);
  const V r2 = cohesive::detail::rotate_into_plane(V(3e-25f, 0, 4e-25f), n);
  CHECK(std::fabs(r2[0] - 5e-25f) <= 5e-25f * 1e-6f);
  CHECK(r2[2] == 0.f);
  // stable_norm: the plain norm, bit for bit, in the common case.
  const V plain(0.3f, -1.7f, 2.5f);
  CHECK(cohesive::detail::stable_norm(plain) == plain.norm());
  CHECK(cohesive::detail::stable_norm(V(3e-30f, 4e-30f, 0)) == Approx(5e-30f).epsilon(1e-6));
  CHECK(std::isnan(cohesive::detail::stable_norm(V(std::numeric_limits<float>::quiet_NaN(), 1, 1))));
  // spring_energy: ½ k |v|² finite where it is representable although |v|² is not.
  CHECK(cohesive::detail::spring_energy(2.5f, plain) == 2.5f * plain.squaredNorm() / 2.f);
  const float e = cohesive::detail::spring_energy(1e-30f, V(3e25f, 4e25f, 0));  // ½ 1e-30 2.5e51
  CHECK(std::fabs(e - 1.25e21f) <= 1.25e21f * 1e-6f);
}

TEST_CASE("F7: the sliders of tangential.hpp hold the Coulomb cap for tiny and huge float forces",
          "[robustness][findings]") {
  // The same through viscous_coulomb, which must call detail::coulomb_cap.
  const cohesive::viscous_coulomb<float, 3> slider(1.f, 0.5f, cohesive::coulomb_limit::net);
  typename cohesive::viscous_coulomb<float, 3>::history_type h{};
  // |F_trial| = 1e-23, F_max = 0.5 × 2e-25 = 1e-25: must be capped to 1e-25.
  const auto small = slider.force(sliding_geometry(1e-23f), 1e-3f, 2e-25f, 0.f, h);
  CHECK(std::fabs(small[0]) <= 1.0001e-25f);  // (not norm(): it underflows the same way)
  // |F_trial| = 1e20, F_max = 0.5 × 2 = 1: must be exactly at the limit, not 0.
  const auto huge = slider.force(sliding_geometry(1e20f), 1e-3f, 2.f, 0.f, h);
  CHECK(std::fabs(huge.norm() - 1.f) < 1e-6f);
}

// ---- F9 --------------------------------------------------------------------------------------------
TEST_CASE("F9: make_geometry resolves centres more than sqrt(max) apart, or less than sqrt(min)",
          "[robustness][findings]") {
  // |x_i − x_j| was Eigen's norm(), the square root of the squared norm, which overflows in float
  // beyond 1.8e19: two spheres of radius 3e19 at distance 5e19 overlap by 1e19, not by −inf.
  using V = cohesive::vector_t<float, 3>;
  const V z(0, 0, 0);
  const auto g = cohesive::make_geometry<float, 3>(V(3e19f, 4e19f, 0), z, z, z, z, z, 3e19f, 3e19f,
                                                   1.f, 1.f);
  CHECK(std::fabs(g.overlap - 1e19f) < 1e13f);
  CHECK(std::fabs(g.normal[0] - 0.6f) < 1e-6f);
  CHECK(std::fabs(g.normal[1] - 0.8f) < 1e-6f);
  // Centres 5e-25 apart (|d|² = 2.5e-49 underflows in float): the normal is still d/|d|.
  const auto t = cohesive::make_geometry<float, 3>(V(3e-25f, 4e-25f, 0), z, z, z, z, z, 1e-24f,
                                                   1e-24f, 1.f, 1.f);
  CHECK(std::fabs(t.normal[0] - 0.6f) < 1e-6f);
  CHECK(std::fabs(t.normal[1] - 0.8f) < 1e-6f);
  CHECK(std::fabs(t.overlap - 1.5e-24f) < 1e-30f);
}

TEST_CASE("walls: make_wall_geometry is the large-radius limit of make_geometry", "[robustness][findings]") {
  // (The "an infinite R_j is a wall" gave δ = +inf and a NaN lever arm from make_geometry;
  // geometry.hpp now offers make_wall_geometry, checked here against a sphere of radius 1e9 R_i.)
  using V = cohesive::vector_t<double, 3>;
  const double R = 0.5, big = 1e9 * R, delta = 1e-3;
  const V x_i(0.1, 0.2, 0.3), n(0, 0, 1), v_i(0.3, -0.2, -1), w_i(1, 2, 3), zero(0, 0, 0);
  const V wall_point = x_i - (R - delta) * n;
  const auto gw = cohesive::make_wall_geometry<double, 3>(x_i, v_i, w_i, R, 1.0, wall_point, n, zero);
  const auto gs = cohesive::make_geometry<double, 3>(x_i, wall_point - big * n, v_i, zero, w_i, zero, R,
                                                     big, 1.0, std::numeric_limits<double>::infinity());
  CHECK(std::fabs(gw.overlap - delta) < 1e-15);
  CHECK(std::fabs(gs.overlap - gw.overlap) < 1e-6);  // (R_j = 5e8 costs digits in δ)
  CHECK((gs.normal - gw.normal).norm() < 1e-12);
  CHECK(std::fabs(gs.overlap_rate - gw.overlap_rate) < 1e-6);
  CHECK((gs.tangential_velocity - gw.tangential_velocity).norm() < 1e-6);
  CHECK(std::fabs(gs.effective_radius - gw.effective_radius) < 2e-9 * R);
  CHECK(gw.effective_mass == 1.0);
}

// ---- F10 (fixed) ------------------------------------------------------------------------------
TEST_CASE("F10 (fixed): a sliding twist with a dashpot dissipates (power ≥ 0)", "[robustness][findings]") {
  // The slip rule used to set the angle to −(M + γ ω)/k, so that the spring held the dashpot's
  // torque too: at a first sliding step (φ = 0) with the limit at 0 the spring's energy rose
  // from 0 while M = 0 did no work, and the power reported was −0.01 here. twisting.hpp now keeps
  // at most the trial twist (as tangential.hpp and rolling.hpp).
  const cohesive::twisting_sds<double> twist(2.0, 2.0, 0.0);  // μ_tw = 0: the limit is 0
  cohesive::contact_geometry<double, 3> g{};
  g.normal = cohesive::vector_t<double, 3>(0, 0, 1);
  g.relative_rotation = cohesive::vector_t<double, 3>(0, 0, 1e-3);
  g.overlap = 1e-3;
  g.effective_mass = 1;
  g.effective_radius = 1;
  typename cohesive::twisting_sds<double>::history_type h{};
  double power = 0;
  (void)twist.torque<true>(g, 1e-4, 1.0, 0.0, h, &power);
  CHECK(power >= 0);
  CHECK(h.angle == 0);
}

TEST_CASE("F10 (fixed): a sliding spring with a dashpot never gains energy",
          "[robustness][findings]") {
  // The same first sliding step of the tangential spring (fixed likewise).
  const cohesive::cundall_strack<double, 3> slider(2.0, 2.0, 0.0);
  typename cohesive::cundall_strack<double, 3>::history_type h{};
  cohesive::contact_geometry<double, 3> g{};
  g.normal = cohesive::vector_t<double, 3>(0, 0, 1);
  g.tangential_velocity = cohesive::vector_t<double, 3>(1e-3, 0, 0);
  g.overlap = 1e-3;
  g.effective_mass = 1;
  g.effective_radius = 1;
  double power = 0;
  (void)slider.force<true>(g, 1e-4, 1.0, 0.0, h, &power);
  CHECK(power >= 0);
  CHECK(slider.parameters().stiffness *
            std::sqrt(h.spring[0] * h.spring[0] + h.spring[1] * h.spring[1]) <= 1e-300);
}

TEMPLATE_TEST_CASE("F13 (fixed): a trial stretch beyond the range leaves the spring at F_max/k, not NaN",
                   "[robustness][findings]", float, double) {
  // |v_t| dt overflows: the trial spring ξ + v_t dt is infinite (or k|ξ| is), and the slip's
  // shortening ξ F_max/(k|ξ|) was inf × 0 = NaN, poisoning the history for good. The spring must
  // end along the trial direction with k|ξ| = F_max, and the next ordinary step stay finite.
  using T = TestType;
  using L = std::numeric_limits<T>;
  const T k = T(2), mu = T(0.5), elastic = T(1);
  const cohesive::cundall_strack<T, 3> slider(k, T(0), mu);
  const cohesive::rolling_sds<T, 3> roller(k, T(0), mu);
  cohesive::contact_geometry<T, 3> g{};
  g.normal = cohesive::vector_t<T, 3>(0, 0, 1);
  g.overlap = T(1e-3);
  g.effective_mass = T(1);
  g.effective_radius = T(1);
  for (const T speed : {L::max(), L::max() / T(4), L::max() / T(64)}) {  // finite inputs
    INFO("speed " << speed);
    g.tangential_velocity = cohesive::vector_t<T, 3>(speed, 0, 0);
    g.relative_rotation = cohesive::vector_t<T, 3>(0, speed, 0);  // v_roll = R ω × n along +x
    typename cohesive::cundall_strack<T, 3>::history_type h{};
    const auto f = slider.force(g, T(10), elastic, T(0), h);
    CHECK(std::isfinite(f.norm()));
    CHECK(f.norm() == Approx(mu * elastic).epsilon(4 * L::epsilon()));
    CHECK(h.spring[0] == Approx(mu * elastic / k).epsilon(4 * L::epsilon()));
    CHECK(h.spring[1] == T(0));
    CHECK(h.spring[2] == T(0));
    typename cohesive::rolling_sds<T, 3>::history_type hr{};
    const auto fr = roller.force(g, T(10), elastic, T(0), hr);
    CHECK(std::isfinite(fr.norm()));
    CHECK(std::isfinite(hr.displacement[0]));
    CHECK(k * std::fabs(hr.displacement[0]) == Approx(mu * elastic).epsilon(4 * L::epsilon()));
    // The next step, at an ordinary velocity, is an ordinary slip.
    g.tangential_velocity = cohesive::vector_t<T, 3>(T(1), 0, 0);
    const auto f2 = slider.force(g, T(1e-3), elastic, T(0), h);
    CHECK(std::isfinite(f2.norm()));
    CHECK(std::isfinite(h.spring[0]));
  }
}

// ---- the hysteretic law's history at the range's edge (no defect) --------------------------------
TEST_CASE("hysteretic: a saturated history δ0 = +inf (N_c/k'_n beyond the range) still gives the right force",
          "[robustness][findings]") {
  // Found by fuzz_normal_laws: with k_n = denorm_min and N_c = 8e-3 in float, N_c/k'_n overflows,
  // the adhesive line's δ0 is +inf, and the next call sees k'(δ − inf) = −inf: the clamp then
  // picks the adhesive line, which is the right answer. Pinned so that it stays so.
  const float k = std::numeric_limits<float>::denorm_min();
  const cohesive::dmt_hooke_hysteretic<float> law(k, 2 * k, 0.008f);
  typename cohesive::dmt_hooke_hysteretic<float>::history_type h{std::numeric_limits<float>::infinity()};
  const float d = 1e30f;
  const float n = law.force(d, 0.f, 0.f, h);
  CHECK(n == k * d - 0.008f);
  CHECK(std::isinf(h.unloading_offset));
  CHECK(law.force(d, 0.f, 0.f, h) == n);
  robustness::verdict v;
  robustness::check_step(v, law, d, 0.f, 1.f, h);
  INFO(v.message());
  CHECK(v.ok());
}

// ---- the peer codes' laws (fuzz_peer_laws, fuzz_contact's Mindlin composition) -------------------

TEST_CASE("P1: jkr's N_el = F_c y³(y³ − 2) stays finite where it is representable", "[robustness]") {
  // Tiny F_c (γ subnormal), huge y: y⁶ alone overflows, F_c y⁶ ≈ 3e-8 does not.
  const cohesive::jkr<double> law({2.2250738585072014e-308, 649.38163157621136, 4.9406564584124654e-324});
  const ld y = 1e52L;
  const double d = static_cast<double>(L(law.critical_overlap()) * (3 * y * y * y * y - 4 * y));
  const double el = law.elastic_force(d, {1});
  const ld yk = std::sqrt(L(law.contact_radius(d)) / L(law.critical_contact_radius()));
  const ld expect = L(law.pull_off_force()) * yk * yk * yk * (yk * yk * yk - 2);
  REQUIRE(std::isfinite(el));
  CHECK(std::fabs(L(el) / expect - 1) < 1e-12L);
  // Huge F_c at the equilibrium y³ = 2: F_c y³ alone overflows, the product is 0.
  const cohesive::jkr<double> big({1e6, 1.7e308, 0.1});
  CHECK_FALSE(std::isnan(big.elastic_force(big.equilibrium_overlap(), {1})));
}

TEST_CASE("P2: jkr's dashpot is 0, not NaN, at zero rate with a huge mass", "[robustness]") {
  const cohesive::jkr<double> law({1e9, 1e-3, 0.1, 1e12});
  cohesive::jkr<double>::history_type h{};
  const auto parts = law.force_parts(law.critical_overlap(), 0.0,
                                     std::numeric_limits<double>::max(), h);
  CHECK(parts.damping == 0.0);
  CHECK(parts.total == parts.elastic);
}

TEST_CASE("P4: the sjkr lens area next to a wall-sized partner", "[robustness]") {
  // 2R_j overflowed (inf/inf); the area is ≈ 2πR*δ with R* ≈ R_i.
  const double ri = 1e-3, rj = std::numeric_limits<double>::max(), d = 1e-4;
  const cohesive::sjkr_cohesion<double> part({1.0, ri, rj, cohesive::sjkr_area::lens});
  const double a = part.area(d);
  // a² = δ(2S − δ)(2R_i − δ)(2R_j − δ)/(4r²) → δ(2R_i − δ) as R_j → ∞: A = πδ(2R_i − δ)
  const ld pi = 3.14159265358979323846264338327950288L;
  const ld lens = pi * L(d) * (2 * L(ri) - L(d));
  REQUIRE(std::isfinite(a));
  CHECK(std::fabs(L(a) / lens - 1) < 1e-12L);
}

TEST_CASE("P5, P6: Luding parameters whose derived slope leaves the range are rejected",
          "[robustness]") {
  using P = cohesive::luding<float>::params;
  // k̂_2 − k_1, formed as ((k̂_2 − k_1)/δ*) δ*, rounds above FLT_MAX: k_2 − k_1 was inf at δ*.
  CHECK_THROWS_WITH(cohesive::luding<float>(P{724084326400.f, 3.4028234663852886e+38f,
                                              68589830799360.f, 0.9554864764213562f,
                                              4.9444413185119629f}),
                    Catch::Contains("unloading_stiffness"));
  // The slope (k̂_2 − k_1)/δ* subnormal (φ_f = FLT_MAX): k_2 lost its digits.
  CHECK_THROWS_WITH(cohesive::luding<float>(P{1.3335214134713169e-05f, 1.8789836758514866e-05f,
                                              1.2669437637669034e-05f, 3.4028234663852886e+38f,
                                              0.00022039419854991138f}),
                    Catch::Contains("plastic_depth"));
}

TEST_CASE("P7, P8: Mindlin's k_t and dashpot finite where they are representable", "[robustness]") {
  cohesive::mindlin<double, 3>::params p{};
  p.shear_modulus = 1e308;  // 8 G* overflowed before a multiplied it
  p.damping = 1.0;
  p.damping_per_radius = 1e300;  // γ_t + η_t a overflowed before m_eff multiplied it
  const cohesive::mindlin<double, 3> part(p);
  const double k = part.stiffness(1e-10, 1e-10);  // a = 1e-10
  REQUIRE(std::isfinite(k));
  CHECK(std::fabs(L(k) / (8 * 1e308L * 1e-10L) - 1) < 1e-15L);
  const double c = part.dashpot(1e10, 1e-10);  // m_eff (γ_t + η_t a) = 1e-10 (1 + 1e310)
  REQUIRE(std::isfinite(c));
  CHECK(std::fabs(L(c) / (1e-10L * (1 + 1e300L * 1e10L)) - 1) < 1e-14L);
}

TEST_CASE("F15: the springs' dissipated power finite where the squares of the stretch overflow",
          "[robustness]") {
  // fuzz_contact, composition A: a twist angle of 3e199 over a step of 3e97 (φ² = 1e399
  // overflows, the rate of ½kφ² is 5e301): the power was ∞ − ∞ = NaN.
  const cohesive::twisting_sds<double> part(3.3838551470254341, 0.0, 1.0);
  cohesive::contact_geometry<double, 3> g{};
  g.normal = cohesive::vector_t<double, 3>(0, 0, 1);
  g.relative_rotation = cohesive::vector_t<double, 3>(0, 0, -2.2721954963489439e-102);
  const double dt = 2.975799534478357e97, phi_b = -3.1531079775679723e199;
  cohesive::twisting_sds<double>::history_type h{phi_b};
  double power = 0;
  // a limit above the trial: the spring sticks, φ_a = φ_b + ω dt
  const double m = part.torque<true>(g, dt, 2e200, 0.0, h, &power);
  REQUIRE(std::isfinite(power));
  const ld omega = -2.2721954963489439e-102L, k = 3.3838551470254341L;
  const ld rate = k * (L(h.angle) - L(phi_b)) / L(dt) * (L(h.angle) + L(phi_b)) / 2;
  const ld expect = -L(m) * omega - rate;
  CHECK(std::fabs(L(power) - expect) <= 16 * 2.2e-16L * (std::fabs(L(m) * omega) + std::fabs(rate)));

  // and with the stiffness last in the product, k (Δφ/dt)(φ̄) overflowed for a subnormal k:
  // k = 4.9e-324, ω = −4.3e283, dt = 2.4e-7 (φ_a = −1.06e277), the rate 1.2e237
  const cohesive::twisting_sds<double> soft(4.9406564584124654e-324, 0.26021858941206333, 1.0);
  g.relative_rotation = cohesive::vector_t<double, 3>(0, 0, -4.337551856125431e283);
  cohesive::twisting_sds<double>::history_type z{0.0};
  double soft_power = 0;
  (void)soft.torque<true>(g, 2.4490274817707451e-07, 57.568930169432455, 0.0, z, &soft_power);
  CHECK(std::isfinite(soft_power));
  CHECK(soft_power > 0);

  // the same for the tangential spring: |ξ| = 1e200 (|ξ|² overflows)
  const cohesive::cundall_strack<double, 3> slider(2.0, 0.0, 1.0);
  cohesive::contact_geometry<double, 3> t{};
  t.normal = cohesive::vector_t<double, 3>(0, 0, 1);
  t.tangential_velocity = cohesive::vector_t<double, 3>(1e100, 0, 0);
  t.effective_mass = 1.0;
  cohesive::cundall_strack<double, 3>::history_type s{{1e200, 0.0, 0.0}};
  double tangential_power = 0;
  (void)slider.force<true>(t, 1e90, 1e300, 0.0, s, &tangential_power);  // sticks
  CHECK(std::isfinite(tangential_power));
}

TEST_CASE("F16: twisting_marshall's limit (2/3 mu_t) a F_crit finite where it is representable",
          "[robustness]") {
  // fuzz_contact, composition B (the campaign after the peer codes' laws): μ_t = 2.3e307,
  // a = 1.3e123, F_n,crit = 4e-201: (2/3 μ_t) a overflowed before F_n,crit multiplied it, the
  // limit was +inf and a torque of 3e283 passed a limit of 7.8e228 uncapped.
  const cohesive::twisting_marshall<double> part(
      cohesive::cundall_strack<double, 3>::params{0.0171562, 1.2335e-76, 2.28e307});
  cohesive::contact_geometry<double, 3> g{};
  g.normal = cohesive::vector_t<double, 3>(0, 0, 1);
  g.relative_rotation = cohesive::vector_t<double, 3>(0, 0, 7.5448230408694281e116);
  g.overlap = 1.0312847868794353e121;
  g.effective_radius = 1.595975747100224e125;
  g.effective_mass = 0.00038600463975231944;
  cohesive::twisting_marshall<double>::history_type h{0.0};
  const double el = 5.0952238427584049e-203, nc = 1.984835460543613e-201;
  const double m = part.torque(g, 0.0, el, nc, h);
  const ld limit = 2.0L / 3.0L * 2.28e307L * std::sqrt(L(g.effective_radius) * L(g.overlap)) *
                   (L(el) + 2 * L(nc));
  REQUIRE(std::isfinite(m));
  // the dashpot's 3e283 slides: M = −limit (the sign of the trial), to rounding
  CHECK(std::fabs(L(m) + limit) <= 1e-14L * limit);
}
