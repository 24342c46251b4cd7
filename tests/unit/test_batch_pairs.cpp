// batch_evaluate_pairs (batch.hpp): a host's pair loop in SIMD lanes, against the scalar loop it
// replaces (per pair make_geometry from the atom arrays, contact::evaluate with the pair's
// history, force and torques added to both atoms in the order of the list), float and double
// (packets) and long double (no packets: the scalar path alone), 2D and 3D, each normal law.
// Scenes: random polydisperse spheres (fixed seeds), every pair closer than 1.1 (R_i + R_j) (so
// some are out of contact), the pair list grouped by first atom as a half neighbour list is, or
// shuffled; atoms moved and spun between steps so that springs stick, slip and rotate. Each step
// starts the batch from the scalar loop's histories, so each comparison is one step.
// Tolerance: 64 eps of the largest |contribution| to an atom's sum times the atom's number of
// pairs (the two loops round the same operations, up to FMA contraction); bit for bit where
// there are no packets (long double), which checks the order of the sums.
#include <cohesive/pair_law.hpp>
#include <cohesive/pairs.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

namespace {

template <class S, int Dim>
struct scene {
  static constexpr std::size_t A = Dim == 3 ? 3 : 1;
  static constexpr std::size_t D = Dim;
  std::vector<S> x, v, w, radius, mass, force, torque;
  std::vector<int> first, second;
  std::size_t atoms() const { return radius.size(); }
  cohesive::batch_atoms<S, Dim> view() {
    return {x.data(), v.data(), w.data(), radius.data(), mass.data(), force.data(), torque.data()};
  }
};

/// `count` spheres of radii in [0.4, 0.6] in a box sized for touching neighbours; pairs closer
/// than 1.1 (R_i + R_j), grouped by first atom (i < j) or shuffled with i and j swapped at random.
template <class S, int Dim>
scene<S, Dim> random_scene(std::size_t count, bool shuffled, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  scene<S, Dim> s;
  const double side = Dim == 3 ? std::cbrt(double(count)) * 0.95 : std::sqrt(double(count)) * 0.9;
  for (std::size_t a = 0; a < count; ++a) {
    for (int k = 0; k < Dim; ++k) s.x.push_back(static_cast<S>(side * u(rng)));
    for (int k = 0; k < Dim; ++k) s.v.push_back(static_cast<S>(0.2 * (2 * u(rng) - 1)));
    for (std::size_t k = 0; k < s.A; ++k) s.w.push_back(static_cast<S>(0.4 * (2 * u(rng) - 1)));
    const double r = 0.4 + 0.2 * u(rng);
    s.radius.push_back(static_cast<S>(r));
    s.mass.push_back(static_cast<S>(r * r * r * (0.5 + u(rng))));
  }
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j) {
      double d2 = 0;
      for (std::size_t k = 0; k < s.D; ++k) {
        const double d = double(s.x[s.D * i + k]) - double(s.x[s.D * j + k]);
        d2 += d * d;
      }
      const double reach = 1.1 * double(s.radius[i] + s.radius[j]);
      if (d2 < reach * reach) {
        const bool swap = shuffled && u(rng) < 0.5;
        s.first.push_back(static_cast<int>(swap ? j : i));
        s.second.push_back(static_cast<int>(swap ? i : j));
      }
    }
  if (shuffled) {
    std::vector<std::size_t> order(s.first.size());
    for (std::size_t p = 0; p < order.size(); ++p) order[p] = p;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<int> f(order.size()), g(order.size());
    for (std::size_t p = 0; p < order.size(); ++p) {
      f[p] = s.first[order[p]];
      g[p] = s.second[order[p]];
    }
    s.first = f;
    s.second = g;
  }
  s.force.assign(s.D * count, S(0));
  s.torque.assign(s.A * count, S(0));
  return s;
}

/// The scalar pair loop that batch_evaluate_pairs replaces.
template <class Contact, class S, int Dim>
void scalar_loop(const Contact& c, scene<S, Dim>& s, S dt,
                 std::vector<typename Contact::history_type>& h) {
  for (std::size_t p = 0; p < s.first.size(); ++p) {
    const std::size_t i = static_cast<std::size_t>(s.first[p]);
    const std::size_t j = static_cast<std::size_t>(s.second[p]);
    const auto g = cohesive::make_geometry<Dim>(&s.x[s.D * i], &s.x[s.D * j], &s.v[s.D * i],
                                                &s.v[s.D * j], &s.w[s.A * i], &s.w[s.A * j],
                                                s.radius[i], s.radius[j], s.mass[i], s.mass[j]);
    const auto r = c.evaluate(g, dt, h[p]);
    for (std::size_t k = 0; k < s.D; ++k) {
      s.force[s.D * i + k] += r.force[static_cast<Eigen::Index>(k)];
      s.force[s.D * j + k] -= r.force[static_cast<Eigen::Index>(k)];
    }
    if constexpr (Dim == 3) {
      for (std::size_t k = 0; k < 3; ++k) {
        s.torque[3 * i + k] += r.torque_i[static_cast<Eigen::Index>(k)];
        s.torque[3 * j + k] += r.torque_j[static_cast<Eigen::Index>(k)];
      }
    } else {
      s.torque[i] += r.torque_i;
      s.torque[j] += r.torque_j;
    }
  }
}

/// Histories by pair as batch_evaluate_pairs reads them.
template <class S, int Dim>
struct history_arrays {
  std::vector<S> offset, spring[Dim];
  explicit history_arrays(std::size_t n) : offset(n, S(0)) {
    for (auto& c : spring) c.assign(n, S(0));
  }
  cohesive::batch_contact_history<S, Dim> view() {
    cohesive::batch_contact_history<S, Dim> h{};
    h.normal_history = offset.data();
    for (int k = 0; k < Dim; ++k) h.spring[k] = spring[k].data();
    return h;
  }
};

/// How far two loops that round the same operations differently (FMA contraction, summation
/// order within an expression) may drift apart in one step. The geometry is computed from
/// positions: δ = R_i + R_j − |x_i − x_j| carries an absolute error of a few eps (|x_i| + |x_j|
/// + R_i + R_j), and δ̇ and v_t one of a few eps (|v_i| + |v_j| + R (|ω_i| + |ω_j|)), which the
/// law can amplify (sqrt(δ) near contact); so each pair's normal-force tolerance is the law's own
/// change of N under those perturbations (evaluated with copies of the history) plus 64 eps of
/// the forces, the friction's follows through μ and γ_t, the spring's through 1/k_t. An atom's
/// tolerance sums its pairs' (its arrays are sums of them). `h` are the histories before the step.
template <class S>
struct tolerance {
  std::vector<S> atom, spring, offset;  // per atom; per pair ξ; per pair δ_0 (64 eps of the positions)
};
template <class Contact, class S, int Dim>
tolerance<S> tolerances(const Contact& c, const scene<S, Dim>& s, S dt,
                        std::vector<typename Contact::history_type> h) {
  const S eps = std::numeric_limits<S>::epsilon();
  const auto& t = c.tangential().parameters();
  tolerance<S> tol{std::vector<S>(s.atoms(), S(0)), std::vector<S>(s.first.size(), S(0)),
                   std::vector<S>(s.first.size(), S(0))};
  const auto largest = [](const std::vector<S>& v, std::size_t at, std::size_t count) {
    S m = S(0);
    for (std::size_t k = 0; k < count; ++k) m = std::max(m, std::fabs(v[at + k]));
    return m;
  };
  for (std::size_t p = 0; p < s.first.size(); ++p) {
    const auto i = static_cast<std::size_t>(s.first[p]), j = static_cast<std::size_t>(s.second[p]);
    const auto g = cohesive::make_geometry<Dim>(&s.x[s.D * i], &s.x[s.D * j], &s.v[s.D * i],
                                                &s.v[s.D * j], &s.w[s.A * i], &s.w[s.A * j],
                                                s.radius[i], s.radius[j], s.mass[i], s.mass[j]);
    const auto before = h[p];
    const auto r = c.evaluate(g, dt, h[p]);
    const S e_overlap = S(8) * eps * (largest(s.x, s.D * i, s.D) + largest(s.x, s.D * j, s.D) +
                                      s.radius[i] + s.radius[j]);
    const S e_rate = S(8) * eps * (largest(s.v, s.D * i, s.D) + largest(s.v, s.D * j, s.D) +
                                   (s.radius[i] + s.radius[j]) *
                                       (largest(s.w, s.A * i, s.A) + largest(s.w, s.A * j, s.A)));
    S e_normal = S(0);
    if (g.overlap > S(0)) {
      auto hn = before.normal();
      const S n0 = c.normal().force(g.overlap, g.overlap_rate, g.effective_mass, hn);
      for (const S dd : {-e_overlap, e_overlap})
        for (const S dr : {-e_rate, e_rate}) {
          auto copy = before.normal();
          const S overlap = std::max(g.overlap + dd, S(0));
          e_normal = std::max(e_normal, std::fabs(c.normal().force(overlap, g.overlap_rate + dr,
                                                                   g.effective_mass, copy) - n0));
        }
    }
    S spring_length = S(0);
    for (int k = 0; k < Dim; ++k)
      spring_length += std::fabs(before.tangential().spring[k]) + std::fabs(h[p].tangential().spring[k]);
    const S e_tangential = t.friction * e_normal +
                           (t.damping * g.effective_mass + t.stiffness * dt) * e_rate +
                           t.stiffness * spring_length * e_overlap / std::max(g.arm_i + g.arm_j, S(0.1));  // n turned
    const S pair = S(64) * eps * (r.force.norm() + std::fabs(r.normal_force)) + e_normal + e_tangential;
    const S lever = S(1) + std::fabs(g.arm_i) + std::fabs(g.arm_j);
    if (pair == pair) {
      tol.atom[i] += pair * lever;
      tol.atom[j] += pair * lever;
    }
    tol.spring[p] = S(64) * eps * spring_length + e_tangential / t.stiffness;
    tol.offset[p] = S(8) * e_overlap;
  }
  return tol;
}

template <class S, int Dim, class Normal>
void check_pairs(const Normal& law, bool shuffled, std::uint32_t seed) {
  using tangential = cohesive::cundall_strack<S, Dim>;
  using contact_type = cohesive::contact<Normal, tangential>;
  using H = typename contact_type::history_type;
  constexpr bool packets = cohesive::detail::packet_info<S>::vectorised;
  const contact_type c(law, tangential(S(2) / S(7) * law.stiffness(), S(3), S(0.5),
                                       cohesive::coulomb_limit::thornton));
  const S dt = S(1e-3);
  scene<S, Dim> s = random_scene<S, Dim>(Dim == 3 ? 300 : 200, shuffled, seed);
  const std::size_t n = s.first.size();
  REQUIRE(n > 200);  // several blocks of 64 and a tail
  std::vector<H> scalar_history(n);
  history_arrays<S, Dim> batch_history(n);
  std::mt19937 rng(seed + 100u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t in_contact = 0, out_of_contact = 0;
  for (int step = 0; step < 12; ++step) {
    // Carry the scalar histories into the arrays: each step compares one step.
    for (std::size_t p = 0; p < n; ++p) {
      for (int k = 0; k < Dim; ++k) batch_history.spring[k][p] = scalar_history[p].tangential().spring[k];
      if constexpr (!std::is_empty<typename Normal::history_type>::value)
        batch_history.offset[p] = scalar_history[p].normal().unloading_offset;
    }
    // Both loops add to the same starting sums (not zero: the arrays are accumulated into).
    std::fill(s.force.begin(), s.force.end(), S(0.25));
    std::fill(s.torque.begin(), s.torque.end(), S(-0.125));
    scene<S, Dim> b = s;
    const tolerance<S> tol = tolerances(c, s, dt, scalar_history);
    for (std::size_t p = 0; p < n; ++p) {
      const auto i = static_cast<std::size_t>(s.first[p]), j = static_cast<std::size_t>(s.second[p]);
      S d2 = S(0);
      for (std::size_t k = 0; k < s.D; ++k) d2 += (s.x[s.D * i + k] - s.x[s.D * j + k]) * (s.x[s.D * i + k] - s.x[s.D * j + k]);
      (d2 < (s.radius[i] + s.radius[j]) * (s.radius[i] + s.radius[j]) ? in_contact : out_of_contact) += 1;
    }
    scalar_loop(c, s, dt, scalar_history);
    cohesive::batch_evaluate_pairs(c, n, b.first.data(), b.second.data(), b.view(), dt,
                                   batch_history.view());
    for (std::size_t a = 0; a < s.atoms(); ++a) {
      const S tol_a = packets ? tol.atom[a] : S(0);
      INFO("step " << step << ", atom " << a);
      for (std::size_t k = 0; k < s.D; ++k) CHECK(std::fabs(b.force[s.D * a + k] - s.force[s.D * a + k]) <= tol_a);
      for (std::size_t k = 0; k < s.A; ++k)
        CHECK(std::fabs(b.torque[s.A * a + k] - s.torque[s.A * a + k]) <= tol_a);
    }
    for (std::size_t p = 0; p < n; ++p) {
      const S tol_p = packets ? tol.spring[p] : S(0);
      for (int k = 0; k < Dim; ++k)
        CHECK(std::fabs(batch_history.spring[k][p] - scalar_history[p].tangential().spring[k]) <= tol_p);
      if constexpr (!std::is_empty<typename Normal::history_type>::value)
        CHECK(std::fabs(batch_history.offset[p] - scalar_history[p].normal().unloading_offset) <=
              (packets ? tol.offset[p] : S(0)));
    }
    // Move and spin the atoms a little (the same for the next step of both loops).
    for (auto& value : s.x) value += static_cast<S>(0.01 * u(rng));
    for (auto& value : s.v) value += static_cast<S>(0.05 * u(rng));
    for (auto& value : s.w) value += static_cast<S>(0.1 * u(rng));
  }
  CHECK(in_contact > 10 * 12);
  CHECK(out_of_contact > 10 * 12);
}

template <class S>
cohesive::jkr_hooke<S> jkr() { return cohesive::jkr_hooke<S>(S(2e4), S(20), S(3)); }
template <class S>
cohesive::dmt_hertz<S> hertz() { return cohesive::dmt_hertz<S>(S(1e5), S(10), S(3)); }
template <class S>
cohesive::dmt_hooke_hysteretic<S> hyst() {
  return cohesive::dmt_hooke_hysteretic<S>(S(2e4), S(4e4), S(20), S(3));
}

}  // namespace

TEMPLATE_TEST_CASE("batch_evaluate_pairs equals the scalar pair loop, 3D", "[batch][pairs]", float,
                   double, long double) {
  using S = TestType;
  check_pairs<S, 3>(jkr<S>(), false, 11u);
  check_pairs<S, 3>(hertz<S>(), true, 12u);
  check_pairs<S, 3>(hyst<S>(), false, 13u);
}

TEMPLATE_TEST_CASE("batch_evaluate_pairs equals the scalar pair loop, 2D", "[batch][pairs]", float,
                   double, long double) {
  using S = TestType;
  check_pairs<S, 2>(jkr<S>(), true, 21u);
  check_pairs<S, 2>(hertz<S>(), false, 22u);
  check_pairs<S, 2>(hyst<S>(), true, 23u);
}

TEMPLATE_TEST_CASE("batch_evaluate_pairs: lanes off make_geometry's common path take the scalar path",
                   "[batch][pairs]", float, double) {
  // Coincident centres (n = e_x), a partner of infinite mass (m_eff = m_i), a NaN position (out of
  // contact) and a self pair (i = j) inside a run of pairs of one atom, among ordinary pairs:
  // every packet that holds one goes lane by lane through make_geometry, and the sums equal the
  // scalar loop's.
  using S = TestType;
  using tangential = cohesive::cundall_strack<S, 3>;
  const cohesive::contact<cohesive::dmt_hertz<S>, tangential> c(
      hertz<S>(), tangential(S(3e4), S(3), S(0.5), cohesive::coulomb_limit::thornton));
  scene<S, 3> s = random_scene<S, 3>(200, false, 31u);
  const std::size_t extra = s.atoms();
  // atom `extra`: on top of atom 0; `extra + 1`: infinite mass next to atom 1; `extra + 2`: NaN
  for (int k = 0; k < 3; ++k) s.x.push_back(s.x[static_cast<std::size_t>(k)]);
  for (int k = 0; k < 3; ++k) s.x.push_back(s.x[3 + static_cast<std::size_t>(k)] + S(0.7) * S(k == 0));
  for (int k = 0; k < 3; ++k) s.x.push_back(std::numeric_limits<S>::quiet_NaN());
  for (std::size_t a = 0; a < 3; ++a) {
    for (int k = 0; k < 3; ++k) {
      s.v.push_back(S(0.1));
      s.w.push_back(S(0.2));
    }
    s.radius.push_back(S(0.5));
    s.mass.push_back(a == 1 ? std::numeric_limits<S>::infinity() : S(0.3));
  }
  s.force.assign(3 * s.atoms(), S(0));
  s.torque.assign(3 * s.atoms(), S(0));
  const std::vector<std::pair<int, int>> odd{{0, int(extra)}, {1, int(extra + 1)},
                                             {2, int(extra + 2)}, {5, 5}};
  std::vector<int> f, g;
  for (std::size_t p = 0; p < s.first.size(); ++p) {
    f.push_back(s.first[p]);
    g.push_back(s.second[p]);
    if (p % 37 == 5 && p / 37 < odd.size()) {  // spread over different packets
      f.push_back(odd[p / 37].first);
      g.push_back(odd[p / 37].second);
    }
  }
  s.first = f;
  s.second = g;
  const std::size_t n = f.size();
  using H = typename decltype(c)::history_type;
  std::vector<H> scalar_history(n);
  history_arrays<S, 3> batch_history(n);
  scene<S, 3> b = s;
  const S dt = S(1e-3);
  const tolerance<S> tol = tolerances(c, s, dt, scalar_history);
  scalar_loop(c, s, dt, scalar_history);
  cohesive::batch_evaluate_pairs(c, n, b.first.data(), b.second.data(), b.view(), dt,
                                 batch_history.view());
  for (std::size_t a = 0; a < s.atoms(); ++a) {
    INFO("atom " << a);
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(std::fabs(b.force[3 * a + k] - s.force[3 * a + k]) <= tol.atom[a]);
      CHECK(std::fabs(b.torque[3 * a + k] - s.torque[3 * a + k]) <= tol.atom[a]);
    }
  }
  // A NaN position makes δ NaN, which is out of contact (contact.hpp): nothing is added.
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(b.force[3 * (extra + 2) + k] == S(0));
    CHECK(b.torque[3 * (extra + 2) + k] == S(0));
  }
  // The coincident pair is the scalar path's: n = e_x, so its force lies along x.
  const auto g0 = cohesive::make_geometry<3>(&s.x[0], &s.x[3 * extra], &s.v[0], &s.v[3 * extra],
                                             &s.w[0], &s.w[3 * extra], s.radius[0],
                                             s.radius[extra], s.mass[0], s.mass[extra]);
  CHECK(g0.normal.x() == S(1));
  CHECK(std::isfinite(b.force[3 * extra]));
}

TEMPLATE_TEST_CASE("batch_evaluate_pairs: a size distribution, each pair's law from its own R*",
                   "[batch][pairs]", float, double) {
  using S = TestType;
  using law = cohesive::dmt_hertz<S>;
  using tangential = cohesive::cundall_strack<S, 3>;
  using source = cohesive::per_radius_contact<law, tangential>;
  // Radii 0.4-0.6 (random_scene), every 29th grain frozen (infinite mass: its pairs stay in
  // lanes with m_eff the other mass; a pair of two frozen grains, m_eff infinite, takes the
  // scalar path): E* = 1e5, γ = 0.8 per surface, η_n0 = 3 (LAMMPS dmt's parameters).
  const typename law::material m{S(1e5), cohesive::surface_energy<S>::per_surface(S(0.8)), S(3)};
  const source c{cohesive::pair_law<law>(m).material(),
                 tangential(S(2e4), S(3), S(0.5), cohesive::coulomb_limit::thornton)};
  STATIC_REQUIRE(cohesive::detail::lane_source<source> ==
                 cohesive::detail::packet_info<S>::vectorised);
  const S dt = S(1e-3);
  scene<S, 3> s = random_scene<S, 3>(300, true, 4711u);
  for (std::size_t a = 0; a < s.atoms(); a += 29) s.mass[a] = std::numeric_limits<S>::infinity();
  const std::size_t n = s.first.size();
  REQUIRE(n > 200);
  using H = typename source::history_type;
  std::vector<H> scalar_history(n);
  history_arrays<S, 3> batch_history(n);
  std::mt19937 rng(99u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t distinct_radii = 0;
  for (int step = 0; step < 8; ++step) {
    for (std::size_t p = 0; p < n; ++p)
      for (int k = 0; k < 3; ++k) batch_history.spring[k][p] = scalar_history[p].tangential().spring[k];
    std::fill(s.force.begin(), s.force.end(), S(0.25));
    std::fill(s.torque.begin(), s.torque.end(), S(-0.125));
    scene<S, 3> b = s;
    // The scalar reference: per pair make_geometry, the law at its R*, evaluate (as a host's
    // scalar loop with pair_law builds it), forces added in list order.
    for (std::size_t p = 0; p < n; ++p) {
      const auto i = static_cast<std::size_t>(s.first[p]), j = static_cast<std::size_t>(s.second[p]);
      const auto g = cohesive::make_geometry<3>(&s.x[3 * i], &s.x[3 * j], &s.v[3 * i], &s.v[3 * j],
                                                &s.w[3 * i], &s.w[3 * j], s.radius[i], s.radius[j],
                                                s.mass[i], s.mass[j]);
      if (p > 0 && s.radius[i] != s.radius[static_cast<std::size_t>(s.first[p - 1])]) ++distinct_radii;
      const auto r = c.at(g.effective_radius).evaluate(g, dt, scalar_history[p]);
      for (std::size_t k = 0; k < 3; ++k) {
        const auto e = static_cast<Eigen::Index>(k);
        s.force[3 * i + k] += r.force[e];
        s.force[3 * j + k] -= r.force[e];
        s.torque[3 * i + k] += r.torque_i[e];
        s.torque[3 * j + k] += r.torque_j[e];
      }
    }
    cohesive::batch_evaluate_pairs(c, n, b.first.data(), b.second.data(), b.view(), dt,
                                   batch_history.view());
    // The lanes evaluate the scalar code's expressions: in double the same bits, unless the
    // compiler fuses multiply-adds in one of the two; float lanes round a few operations of the
    // geometry and the slider differently (as in the tests above): a few ulp of the largest force.
#if defined(__FMA__) || defined(__FP_FAST_FMA)
    const bool exact = false;
#else
    const bool exact = std::is_same<S, double>::value;
#endif
    const S slack = exact ? S(0) : S(64) * std::numeric_limits<S>::epsilon();
    S scale = S(1);
    for (const S f : s.force)
      if (std::isfinite(f)) scale = std::max(scale, std::fabs(f));
    // (two frozen grains in contact: m_eff infinite, a NaN force in both loops)
    const auto same = [&](S a, S b_, S tol) {
      return a == b_ || (std::isnan(a) && std::isnan(b_)) || std::fabs(a - b_) <= tol;
    };
    for (std::size_t a = 0; a < s.atoms(); ++a) {
      INFO("step " << step << ", atom " << a);
      for (std::size_t k = 0; k < 3; ++k) {
        CHECK(same(b.force[3 * a + k], s.force[3 * a + k], slack * scale));
        CHECK(same(b.torque[3 * a + k], s.torque[3 * a + k], slack * scale));
      }
    }
    for (std::size_t p = 0; p < n; ++p)
      for (int k = 0; k < 3; ++k) {
        const S xi = scalar_history[p].tangential().spring[k];
        CHECK(same(batch_history.spring[k][p], xi, slack * (S(1) + std::fabs(xi))));
      }
    for (auto& value : s.x) value += static_cast<S>(0.01 * u(rng));
    for (auto& value : s.v) value += static_cast<S>(0.05 * u(rng));
    for (auto& value : s.w) value += static_cast<S>(0.1 * u(rng));
  }
  CHECK(distinct_radii > n);  // a size distribution, not one law
}
