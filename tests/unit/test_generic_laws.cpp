// Laws written outside the library get every host path with no change to include/ (the two toy
// laws of tests/support/toy_laws.hpp): scalar and batch normal forces, whole contacts one by one
// and in batches, a host's pair loop, and the mini DEM host, which must list and keep a pair
// while a law acts beyond contact. Also: the kernels written once on a value type give the
// same forces and histories in their scalar and lane instantiations, exactly, including the
// hysteretic law, whose scalar code branches where its lanes select.
#include <cohesive/batch.hpp>
#include <cohesive/pairs.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include "../../examples/mini_dem/mini_dem.hpp"
#include "toy_laws.hpp"

namespace {

template <class S>
using linear_law = toy::toy_linear_adhesion<S>;
template <class S>
using pull_law = toy::toy_pull_in_range<S>;

template <class S>
linear_law<S> make_linear() {
  return linear_law<S>({S(1e4), S(20), S(3)});
}
template <class S>
pull_law<S> make_pull() {
  return pull_law<S>({S(1e4), S(20), S(0.05), S(3)});
}

/// Overlaps in (−2s, 2 f_0/k): out of reach, held beyond contact, and in contact.
template <class S>
std::vector<S> overlaps(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 0.004);
  std::vector<S> d(n);
  for (auto& x : d) x = static_cast<S>(u(rng));
  return d;
}

template <class S>
bool close(S a, S b, S scale) {
  return std::fabs(a - b) <= S(64) * std::numeric_limits<S>::epsilon() * scale;
}

}  // namespace

TEMPLATE_TEST_CASE("a law without lane kernels is batched through its scalar kernel", "[generic]",
                   float, double) {
  using S = TestType;
  const auto law = make_linear<S>();
  STATIC_REQUIRE_FALSE(cohesive::detail::lane_law<linear_law<S>>);
  const std::size_t n = 37;
  const auto d = overlaps<S>(n, 1);
  std::vector<S> v(n, S(0.3)), m(n, S(0.5)), f(n);
  cohesive::batch_force(law, n, d.data(), v.data(), m.data(), f.data());
  for (std::size_t i = 0; i < n; ++i) CHECK(f[i] == law.force(d[i], v[i], m[i]));
}

TEMPLATE_TEST_CASE("a law acting beyond contact: scalar and lanes, history held to its range",
                   "[generic]", float, double) {
  using S = TestType;
  const auto law = make_pull<S>();
  STATIC_REQUIRE(cohesive::detail::lane_law<pull_law<S>> ==
                 cohesive::detail::packet_info<S>::vectorised);
  CHECK(cohesive::interaction_range(law) == S(0.05));
  CHECK(cohesive::interaction_range(cohesive::jkr_hooke<S>(S(1), S(1))) == S(0));

  typename pull_law<S>::history_type h{};
  // not formed: nothing below contact
  CHECK(law.force(S(-0.01), S(0), S(1), h) == S(0));
  CHECK(h.formed == S(0));
  // forms at touch, then holds down to −s with the constant pull
  CHECK(law.force(S(0.001), S(0), S(1), h) == S(1e4) * S(0.001) - S(20));
  CHECK(h.formed == S(1));
  CHECK(law.force(S(-0.04), S(0), S(1), h) == -S(20));
  CHECK(h.formed == S(1));
  // breaks beyond −s, and does not form again until contact
  CHECK(law.force(S(-0.06), S(0), S(1), h) == S(0));
  CHECK(h.formed == S(0));
  CHECK(law.force(S(-0.04), S(0), S(1), h) == S(0));

  // batch_force (array of histories and the one-scalar form) equals the scalar kernel step by step
  const std::size_t n = 53;
  std::vector<typename pull_law<S>::history_type> objects(n), scalar(n);
  std::vector<S> formed(n, S(0)), v(n, S(-0.2)), m(n, S(0.5)), f1(n), f2(n);
  for (unsigned step = 0; step < 20; ++step) {
    const auto d = overlaps<S>(n, 10 + step);
    cohesive::batch_force(law, n, d.data(), v.data(), m.data(), objects.data(), f1.data());
    cohesive::batch_force(law, n, d.data(), v.data(), m.data(), formed.data(), f2.data());
    for (std::size_t i = 0; i < n; ++i) {
      const S expected = law.force(d[i], v[i], m[i], scalar[i]);
      CHECK(f1[i] == expected);
      CHECK(f2[i] == expected);
      CHECK(objects[i].formed == scalar[i].formed);
      CHECK(formed[i] == scalar[i].formed);
    }
  }
}

TEMPLATE_TEST_CASE("scalar and lane instantiations of the paper's laws agree exactly", "[generic]",
                   float, double) {
  using S = TestType;
  using V = cohesive::detail::lanes<S>;
  constexpr std::size_t W = V::width;
  // the paper's laws run in lanes wherever the type has packets (a silent fall back to the
  // scalar path would be a loss of speed, not of results)
  constexpr bool packets = cohesive::detail::packet_info<S>::vectorised;
  STATIC_REQUIRE(cohesive::detail::lane_law<cohesive::jkr_hooke<S>> == packets);
  STATIC_REQUIRE(cohesive::detail::lane_law<cohesive::dmt_hertz<S>> == packets);
  STATIC_REQUIRE(cohesive::detail::lane_law<cohesive::dmt_hooke_hysteretic<S>> == packets);
  const cohesive::jkr_hooke<S> jkr(S(2e5), S(100), S(10));
  const cohesive::dmt_hertz<S> hertz(S(2e5), S(100), S(10));
  const cohesive::dmt_hooke_hysteretic<S> hyst(S(2e5), S(4e5), S(100), S(10));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 1.0), rate(-1, 1);
  std::vector<cohesive::hysteretic_history<S>> scalar_h(W);
  cohesive::hysteretic_history<V> lane_h{};
  for (int step = 0; step < 4000; ++step) {
    S d[W], v[W], m[W], out[W];
    for (std::size_t k = 0; k < W; ++k) {
      d[k] = static_cast<S>(u(rng) * 4 * 100 / 2e5);  // around the hysteretic law's band
      v[k] = static_cast<S>(rate(rng));
      m[k] = S(0.5);
    }
    // an exact tie between the lines now and then: δ_0 placed on the loading line's offset
    if (step % 7 == 0) scalar_h[0].unloading_offset = (S(1) - S(2e5) / S(4e5)) * d[0];
    S offsets[W];
    for (std::size_t k = 0; k < W; ++k) offsets[k] = scalar_h[k].unloading_offset;
    lane_h.unloading_offset = V::load(offsets);
    const V dv = V::load(d), vv = V::load(v), mv = V::load(m);
    const auto parts = hyst.force_parts(dv, vv, mv, lane_h);
    parts.total.store(out);
    S lane_offsets[W];
    lane_h.unloading_offset.store(lane_offsets);
    for (std::size_t k = 0; k < W; ++k) {
      const S f = hyst.force(d[k], v[k], m[k], scalar_h[k]);
      CHECK(out[k] == f);
      CHECK(lane_offsets[k] == scalar_h[k].unloading_offset);
    }
    typename cohesive::jkr_hooke<S>::history_type none{};
    jkr.force(dv, vv, mv, none).store(out);
    for (std::size_t k = 0; k < W; ++k) CHECK(out[k] == jkr.force(d[k], v[k], m[k]));
    typename cohesive::dmt_hertz<S>::history_type nothing{};
    hertz.force(dv, vv, mv, nothing).store(out);
    for (std::size_t k = 0; k < W; ++k) CHECK(out[k] == hertz.force(d[k], v[k], m[k]));
  }
}

TEMPLATE_TEST_CASE("whole contacts of both toy laws: batch_evaluate equals contact::evaluate",
                   "[generic]", float, double) {
  using S = TestType;
  constexpr int Dim = 3;
  const cohesive::cundall_strack<S, Dim> friction(S(3e3), S(1), S(0.5));
  const cohesive::contact<pull_law<S>, cohesive::cundall_strack<S, Dim>> pull(make_pull<S>(), friction);
  const cohesive::contact<linear_law<S>, cohesive::cundall_strack<S, Dim>> linear(make_linear<S>(),
                                                                                  friction);
  const std::size_t n = 41;
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss(0, 1);
  std::vector<S> normal[Dim], vt[Dim], spring[Dim], force[Dim], ti[Dim], tj[Dim];
  std::vector<S> d(n), rate(n), ai(n, S(0.5)), aj(n, S(0.5)), m(n, S(0.5)), formed(n, S(0)), nf(n);
  for (int k = 0; k < Dim; ++k)
    for (auto* a : {&normal[k], &vt[k], &spring[k], &force[k], &ti[k], &tj[k]}) a->assign(n, S(0));
  cohesive::batch_geometry<S, Dim> g{};
  cohesive::batch_contact_result<S, Dim> out{};
  for (int k = 0; k < Dim; ++k) {
    g.normal[k] = normal[k].data();
    g.tangential_velocity[k] = vt[k].data();
    out.force[k] = force[k].data();
    out.torque_i[k] = ti[k].data();
    out.torque_j[k] = tj[k].data();
  }
  g.overlap = d.data();
  g.overlap_rate = rate.data();
  g.arm_i = ai.data();
  g.arm_j = aj.data();
  g.effective_mass = m.data();
  out.normal_force = nf.data();
  cohesive::batch_contact_history<S, Dim> h{formed.data(),
                                           {spring[0].data(), spring[1].data(), spring[2].data()}};
  using pull_contact = std::decay_t<decltype(pull)>;
  std::vector<typename pull_contact::history_type> scalar(n);
  using linear_contact = std::decay_t<decltype(linear)>;
  std::vector<typename linear_contact::history_type> linear_objects(n), linear_scalar(n);
  const S dt = S(1e-3);
  // contact i of the arrays, for the scalar contact::evaluate
  const auto contact_i = [&](std::size_t i) {
    cohesive::contact_geometry<S, Dim> one{};
    for (int k = 0; k < Dim; ++k) {
      one.normal[k] = normal[k][i];
      one.tangential_velocity[k] = vt[k][i];
    }
    one.overlap = d[i];
    one.overlap_rate = rate[i];
    one.arm_i = ai[i];
    one.arm_j = aj[i];
    one.effective_mass = m[i];
    one.relative_rotation = cohesive::zero_angular<S, Dim>();
    return one;
  };
  for (unsigned step = 0; step < 30; ++step) {
    const auto dd = overlaps<S>(n, 100 + step);
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = dd[i];
      rate[i] = static_cast<S>(gauss(rng));
      cohesive::vector_t<S, Dim> nv;
      for (int k = 0; k < Dim; ++k) nv[k] = static_cast<S>(gauss(rng));
      nv.normalize();
      cohesive::vector_t<S, Dim> w;
      for (int k = 0; k < Dim; ++k) w[k] = static_cast<S>(gauss(rng));
      const cohesive::vector_t<S, Dim> t = w - w.dot(nv) * nv;
      for (int k = 0; k < Dim; ++k) {
        normal[k][i] = nv[k];
        vt[k][i] = t[k];
      }
    }
    cohesive::batch_evaluate(pull, n, g, dt, h, out);
    for (std::size_t i = 0; i < n; ++i) {
      const cohesive::contact_geometry<S, Dim> one = contact_i(i);
      const auto r = pull.evaluate(one, dt, scalar[i]);
      const S scale = S(20) + S(1e4) * std::fabs(d[i]) + S(3e3) * S(0.1);
      CHECK(close(nf[i], r.normal_force, scale));
      for (int k = 0; k < Dim; ++k) {
        CHECK(close(force[k][i], r.force[k], scale));
        CHECK(close(ti[k][i], r.torque_i[k], scale));
        CHECK(close(spring[k][i], scalar[i].tangential().spring[k], S(0.1)));
      }
      CHECK(formed[i] == scalar[i].normal().formed);
      // the law acts beyond contact, and so does the contact (with its friction)
      if (d[i] < S(0) && scalar[i].normal().formed > S(0))
        CHECK(close(r.normal_force, -S(20) + m[i] * S(3) * rate[i], scale));
    }
    // the law without lane kernels, with one history object per contact
    cohesive::batch_evaluate(linear, n, g, dt, linear_objects.data(), out);
    for (std::size_t i = 0; i < n; ++i) {
      const cohesive::contact_geometry<S, Dim> one = contact_i(i);
      const auto r = linear.evaluate(one, dt, linear_scalar[i]);
      CHECK(nf[i] == r.normal_force);
      for (int k = 0; k < Dim; ++k) CHECK(force[k][i] == r.force[k]);
    }
  }
}

TEST_CASE("a host's pair loop with a law acting beyond contact", "[generic][pairs]") {
  using S = double;
  constexpr int Dim = 3;
  const cohesive::cundall_strack<S, Dim> friction(3e3, 1, 0.5);
  const cohesive::contact<pull_law<S>, cohesive::cundall_strack<S, Dim>> c(make_pull<S>(), friction);
  // a chain of atoms 0.97 … 1.04 apart (radius 0.5): some overlap, some are held, some apart
  const std::size_t atoms_n = 40;
  std::vector<S> x(3 * atoms_n, 0.0), v(3 * atoms_n, 0.0), w(3 * atoms_n, 0.0),
      r(atoms_n, 0.5), mass(atoms_n, 1.0), f1(3 * atoms_n, 0.0), t1(3 * atoms_n, 0.0),
      f2(3 * atoms_n, 0.0), t2(3 * atoms_n, 0.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> gap(0.97, 1.04), sym(-1, 1);
  for (std::size_t a = 1; a < atoms_n; ++a) x[3 * a] = x[3 * (a - 1)] + gap(rng);
  for (auto& q : v) q = 0.1 * sym(rng);
  for (auto& q : w) q = sym(rng);
  std::vector<int> first, second;
  for (std::size_t a = 0; a + 1 < atoms_n; ++a) {
    first.push_back(static_cast<int>(a));
    second.push_back(static_cast<int>(a + 1));
  }
  const std::size_t n = first.size();
  // every pair formed beforehand (it touched once): those within the range still act
  std::vector<S> formed(n, 1.0), spring[Dim];
  for (auto& s : spring) s.assign(n, 0.0);
  using C = std::decay_t<decltype(c)>;
  std::vector<typename C::history_type> objects(n);
  for (auto& o : objects)  // the same state through the history objects' normal slot
    static_cast<typename C::history_type::normal_slot&>(o).value = typename pull_law<S>::history_type{1.0};
  cohesive::batch_atoms<S, Dim> atoms1{x.data(), v.data(), w.data(), r.data(), mass.data(),
                                       f1.data(), t1.data()};
  cohesive::batch_atoms<S, Dim> atoms2{x.data(), v.data(), w.data(), r.data(), mass.data(),
                                       f2.data(), t2.data()};
  cohesive::batch_contact_history<S, Dim> h{formed.data(),
                                           {spring[0].data(), spring[1].data(), spring[2].data()}};
  cohesive::batch_evaluate_pairs(c, n, first.data(), second.data(), atoms1, 1e-3, h);
  cohesive::batch_evaluate_pairs(c, n, first.data(), second.data(), atoms2, 1e-3, objects.data());
  std::size_t held = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const double sep = x[3 * (p + 1)] - x[3 * p] - 1.0;
    CHECK(formed[p] == objects[p].normal().formed);
    CHECK(formed[p] == (sep < 0.05 ? 1.0 : 0.0));
    if (sep > 0 && sep < 0.05) ++held;
  }
  CHECK(held > 3);
  for (std::size_t k = 0; k < f1.size(); ++k) {
    CHECK(std::fabs(f1[k] - f2[k]) <= 1e-12 * 50);
    CHECK(std::fabs(t1[k] - t2[k]) <= 1e-12 * 50);
  }
}

TEST_CASE("mini_dem honours a law's range: the pull acts until the pair is s apart",
          "[generic][mini_dem]") {
  // Two grains, no gravity, head on at speed u; the toy law undamped and without friction
  // parts: the pair leaves contact at speed u (the contact force is conservative and U(0) = 0),
  // then the constant pull f_0 slows it over the range s: ½ m_eff u_f² = ½ m_eff u² − f_0 s.
  using law_t = pull_law<double>;
  using contact_t = cohesive::contact<law_t>;
  const double k = 1e4, f0 = 20, s = 0.3, u = 6.0;
  const contact_t c(law_t({k, f0, s, 0.0}));
  mini_dem::settings<3> settings;
  for (int a = 0; a < 3; ++a) {
    settings.domain.length[static_cast<std::size_t>(a)] = 20;
    settings.domain.periodic[static_cast<std::size_t>(a)] = false;
  }
  settings.time_step = 1e-5;
  settings.skin = 0.02;  // much less than the range: the list must reach R_i + R_j + s itself
  mini_dem::simulation<contact_t, 3> sim(c, settings);
  const std::size_t a = sim.add_grain(mini_dem::vector<3>(9.0, 10, 10), 0.5, 1.0);
  const std::size_t b = sim.add_grain(mini_dem::vector<3>(10.05, 10, 10), 0.5, 1.0);
  sim.velocity(a)[0] = u / 2;
  sim.velocity(b)[0] = -u / 2;
  sim.start();
  const double m_eff = 0.5;
  bool held_beyond_contact = false;
  for (int n = 0; n < 200000; ++n) {
    sim.step();
    const double gap = sim.position(b)[0] - sim.position(a)[0] - 1.0;
    if (gap > 0.1 && gap < 0.29 && sim.contact_count() == 1) held_beyond_contact = true;
    if (gap > 0.5) break;
  }
  CHECK(held_beyond_contact);
  const double relative = sim.velocity(b)[0] - sim.velocity(a)[0];
  const double expected = std::sqrt(u * u - 2 * f0 * s / m_eff);
  CHECK(relative == Approx(expected).epsilon(1e-3));
}
