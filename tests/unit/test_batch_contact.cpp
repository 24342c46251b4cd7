// batch_evaluate (batch.hpp): contact<Normal, cundall_strack> over n contacts stored as arrays,
// against the scalar contact::evaluate of each contact, float and double, 2D and 3D, each normal
// law and each Coulomb rule, over many steps (the spring and the hysteretic history carried by
// both). Random contacts (fixed seeds): sticking and slipping, in and out of contact, springs
// that must be rotated into the new tangent plane. Tolerance: 64 eps of the contact's force
// scale (N and μ F_n,crit and k_t |ξ|): the two evaluations round the same operations, up to
// FMA contraction and summation order, and a spring carries its rounding from step to step.
#include <cohesive/batch.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

namespace {

/// n contacts as arrays, in and out: the layout batch_evaluate reads and writes.
template <class S, int Dim>
struct soa {
  static constexpr int A = Dim == 3 ? 3 : 1;
  std::vector<S> normal[Dim], tangential_velocity[Dim], spring[Dim], force[Dim];
  std::vector<S> torque_i[A], torque_j[A];
  std::vector<S> overlap, overlap_rate, arm_i, arm_j, mass, unloading_offset, normal_force;

  explicit soa(std::size_t n) {
    for (auto* v : {&overlap, &overlap_rate, &arm_i, &arm_j, &mass, &unloading_offset, &normal_force})
      v->assign(n, S(0));
    for (int k = 0; k < Dim; ++k)
      for (auto* a : {&normal, &tangential_velocity, &spring, &force}) (*a)[k].assign(n, S(0));
    for (int k = 0; k < A; ++k) {
      torque_i[k].assign(n, S(0));
      torque_j[k].assign(n, S(0));
    }
  }
  cohesive::batch_geometry<S, Dim> geometry() const {
    cohesive::batch_geometry<S, Dim> g{};
    for (int k = 0; k < Dim; ++k) {
      g.normal[k] = normal[k].data();
      g.tangential_velocity[k] = tangential_velocity[k].data();
    }
    g.overlap = overlap.data();
    g.overlap_rate = overlap_rate.data();
    g.arm_i = arm_i.data();
    g.arm_j = arm_j.data();
    g.effective_mass = mass.data();
    return g;
  }
  cohesive::batch_contact_history<S, Dim> history() {
    cohesive::batch_contact_history<S, Dim> h{};
    h.normal_history = unloading_offset.data();
    for (int k = 0; k < Dim; ++k) h.spring[k] = spring[k].data();
    return h;
  }
  cohesive::batch_contact_result<S, Dim> result() {
    cohesive::batch_contact_result<S, Dim> r{};
    for (int k = 0; k < Dim; ++k) r.force[k] = force[k].data();
    for (int k = 0; k < A; ++k) {
      r.torque_i[k] = torque_i[k].data();
      r.torque_j[k] = torque_j[k].data();
    }
    r.normal_force = normal_force.data();
    return r;
  }
};

template <class S, int Dim>
cohesive::vector_t<S, Dim> random_unit(std::mt19937& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  cohesive::vector_t<S, Dim> v;
  do {
    for (int k = 0; k < Dim; ++k) v[k] = static_cast<S>(gauss(rng));
  } while (!(v.norm() > S(0.1)));
  return v / v.norm();
}

/// Fill the geometry of contact i for one step: overlaps in (−0.2, 1.8) reach (a tenth out of
/// contact), rates ±rate, a normal turned a little from the last one (so that springs must be
/// rotated), v_t in the tangent plane with speeds log-uniform over four decades below `slide`
/// (sticking and slipping).
template <class S, int Dim>
void random_step(soa<S, Dim>& c, std::size_t i, double reach, double rate, double slide,
                 std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  using V = cohesive::vector_t<S, Dim>;
  V n;
  for (int k = 0; k < Dim; ++k) n[k] = c.normal[k][i];
  if (!(n.norm() > S(0.5))) n = random_unit<S, Dim>(rng);
  n = (n + S(0.2) * random_unit<S, Dim>(rng)).normalized();
  V vt = random_unit<S, Dim>(rng);
  vt = (vt - vt.dot(n) * n) * static_cast<S>(slide * std::pow(10.0, -4.0 * u(rng)));
  for (int k = 0; k < Dim; ++k) {
    c.normal[k][i] = n[k];
    c.tangential_velocity[k][i] = vt[k];
  }
  c.overlap[i] = static_cast<S>(reach * (2.0 * u(rng) - 0.2));
  c.overlap_rate[i] = static_cast<S>(rate * (2.0 * u(rng) - 1.0));
  c.arm_i[i] = static_cast<S>(0.5 + 0.5 * u(rng));
  c.arm_j[i] = static_cast<S>(0.5 + 0.5 * u(rng));
  c.mass[i] = static_cast<S>(0.25 + 0.25 * u(rng));
}

template <class S, int Dim, class Normal>
void check_against_scalar(const Normal& law, double reach, cohesive::coulomb_limit rule,
                          std::uint32_t seed) {
  using tangential = cohesive::cundall_strack<S, Dim>;
  using contact_type = cohesive::contact<Normal, tangential>;
  using H = typename contact_type::history_type;
  const tangential t(S(2) / S(7) * S(2e5), S(3), S(0.5), rule);
  const contact_type c(law, t);
  const S dt = S(1e-4);
  const std::size_t n = 67;  // every packet width, and a scalar tail
  std::mt19937 rng(seed);
  soa<S, Dim> batch(n);
  std::vector<H> histories(n);
  // Sliding speeds up to 2 N_c/(m γ_t) reach the slider; rates up to reach/dt/100.
  const double slide = 2.0 * double(law.adhesion()) / (0.25 * 3.0);
  const double rate = reach / double(dt) / 100.0;
  const S eps = std::numeric_limits<S>::epsilon();
  int slipped = 0, stuck = 0, separated = 0;
  for (int step = 0; step < 40; ++step) {
    for (std::size_t i = 0; i < n; ++i) random_step(batch, i, reach, rate, slide, rng);
    auto out = batch.result();
    cohesive::batch_evaluate(c, n, batch.geometry(), dt, batch.history(), out);
    for (std::size_t i = 0; i < n; ++i) {
      cohesive::contact_geometry<S, Dim> g{};
      for (int k = 0; k < Dim; ++k) {
        g.normal[k] = batch.normal[k][i];
        g.tangential_velocity[k] = batch.tangential_velocity[k][i];
      }
      g.overlap = batch.overlap[i];
      g.overlap_rate = batch.overlap_rate[i];
      g.arm_i = batch.arm_i[i];
      g.arm_j = batch.arm_j[i];
      g.effective_mass = batch.mass[i];
      g.effective_radius = S(0.25);
      g.relative_rotation = cohesive::detail::zero_angular<S, Dim>();
      H& h = histories[i];
      const auto spring_before = h.tangential();
      const auto r = c.evaluate(g, dt, h);
      const auto spring_after = h.tangential();
      S spring_before_len2 = S(0), trial2 = S(0);
      for (int k = 0; k < Dim; ++k) {
        spring_before_len2 += spring_before.spring[k] * spring_before.spring[k];
        trial2 += spring_after.spring[k] * spring_after.spring[k];
      }
      const S scale = std::fabs(r.normal_force) + law.adhesion() +
                      t.parameters().stiffness * (std::sqrt(spring_before_len2) +
                                                  std::sqrt(trial2) +
                                                  std::fabs(g.tangential_velocity.norm() * dt)) +
                      std::fabs(g.effective_mass) * t.parameters().damping *
                          g.tangential_velocity.norm();
      const S tol = S(64) * eps * scale;
      INFO("step " << step << ", contact " << i << ", δ = " << g.overlap);
      CHECK(std::fabs(batch.normal_force[i] - r.normal_force) <= tol);
      for (int k = 0; k < Dim; ++k) {
        CHECK(std::fabs(batch.force[k][i] - r.force[k]) <= tol);
        CHECK(std::fabs(batch.spring[k][i] - spring_after.spring[k]) <=
              tol / t.parameters().stiffness);
      }
      if constexpr (Dim == 3) {
        for (int k = 0; k < 3; ++k) {
          CHECK(std::fabs(batch.torque_i[k][i] - r.torque_i[k]) <= tol);
          CHECK(std::fabs(batch.torque_j[k][i] - r.torque_j[k]) <= tol);
        }
      } else {
        CHECK(std::fabs(batch.torque_i[0][i] - r.torque_i) <= tol);
        CHECK(std::fabs(batch.torque_j[0][i] - r.torque_j) <= tol);
      }
      if constexpr (!std::is_empty<typename Normal::history_type>::value)
        CHECK(std::fabs(batch.unloading_offset[i] - h.normal().unloading_offset) <=
              S(64) * eps * (std::fabs(g.overlap) + law.adhesion() / law.loading_stiffness()));
      if (!(g.overlap > S(0))) {
        ++separated;
        CHECK(batch.normal_force[i] == S(0));
        for (int k = 0; k < Dim; ++k) {
          CHECK(batch.force[k][i] == S(0));
          CHECK(batch.spring[k][i] == S(0));
        }
      } else {
        const S ft2 = (r.force - r.normal_force * g.normal).squaredNorm();
        const S limit = t.parameters().friction *
                        cohesive::detail::critical_normal_force(rule, law.elastic_force(g.overlap, h.normal()), law.adhesion());
        if (ft2 >= limit * limit * (S(1) - S(1e-3))) ++slipped; else ++stuck;
      }
      // Carry the scalar history into the batch arrays, so that each step compares one step.
      for (int k = 0; k < Dim; ++k) batch.spring[k][i] = spring_after.spring[k];
      if constexpr (!std::is_empty<typename Normal::history_type>::value)
        batch.unloading_offset[i] = h.normal().unloading_offset;
    }
  }
  // The random contacts visited every regime.
  CHECK(slipped > 50);
  CHECK(stuck > 50);
  CHECK(separated > 50);
}

template <class S>
cohesive::jkr_hooke<S> jkr() { return cohesive::jkr_hooke<S>(S(2e5), S(100), S(3)); }
template <class S>
cohesive::dmt_hertz<S> hertz() { return cohesive::dmt_hertz<S>(S(1e6), S(50), S(3)); }
template <class S>
cohesive::dmt_hooke_hysteretic<S> hyst() {
  return cohesive::dmt_hooke_hysteretic<S>(S(2e5), S(4e5), S(100), S(3));
}

}  // namespace

TEMPLATE_TEST_CASE("batch_evaluate equals contact::evaluate, Hookean-JKR, 3D and 2D", "[batch]",
                   float, double) {
  using S = TestType;
  const double reach = double(jkr<S>().equilibrium_overlap());
  check_against_scalar<S, 3>(jkr<S>(), reach, cohesive::coulomb_limit::thornton, 1u);
  check_against_scalar<S, 2>(jkr<S>(), reach, cohesive::coulomb_limit::thornton, 2u);
  check_against_scalar<S, 3>(jkr<S>(), reach, cohesive::coulomb_limit::net, 3u);
}

TEMPLATE_TEST_CASE("batch_evaluate equals contact::evaluate, Hertzian-DMT, 3D and 2D", "[batch]",
                   float, double) {
  using S = TestType;
  const double reach = double(hertz<S>().equilibrium_overlap());
  check_against_scalar<S, 3>(hertz<S>(), reach, cohesive::coulomb_limit::thornton, 4u);
  check_against_scalar<S, 2>(hertz<S>(), reach, cohesive::coulomb_limit::repulsive, 5u);
}

TEMPLATE_TEST_CASE("batch_evaluate equals contact::evaluate, hysteretic Hookean-DMT, 3D and 2D",
                   "[batch]", float, double) {
  using S = TestType;
  const double reach = 4.0 * double(hyst<S>().adhesion() / hyst<S>().loading_stiffness());
  check_against_scalar<S, 3>(hyst<S>(), reach, cohesive::coulomb_limit::thornton, 6u);
  check_against_scalar<S, 2>(hyst<S>(), reach, cohesive::coulomb_limit::repulsive, 7u);
}

TEMPLATE_TEST_CASE("batch_evaluate: lanes out of contact give zeros even with NaN fields",
                   "[batch]", float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  using tangential = cohesive::cundall_strack<S, 3>;
  const cohesive::contact<cohesive::dmt_hooke_hysteretic<S>, tangential> c(
      hyst<S>(), tangential(S(1), S(1), S(0.5)));
  const std::size_t n = 19;
  soa<S, 3> b(n);
  for (std::size_t i = 0; i < n; ++i) {
    b.overlap[i] = i % 2 ? nan : -S(1);
    for (auto* v : {&b.overlap_rate, &b.arm_i, &b.arm_j, &b.mass}) (*v)[i] = nan;
    for (int k = 0; k < 3; ++k) {
      b.normal[k][i] = nan;
      b.tangential_velocity[k][i] = nan;
      b.spring[k][i] = S(1);
    }
    b.unloading_offset[i] = S(1);
  }
  auto out = b.result();
  cohesive::batch_evaluate(c, n, b.geometry(), S(1e-3), b.history(), out);
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(b.normal_force[i] == S(0));
    CHECK(b.unloading_offset[i] == S(0));
    for (int k = 0; k < 3; ++k) {
      CHECK(b.force[k][i] == S(0));
      CHECK(b.spring[k][i] == S(0));
      CHECK(b.torque_i[k][i] == S(0));
      CHECK(b.torque_j[k][i] == S(0));
    }
  }
}
