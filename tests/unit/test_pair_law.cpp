// pair_law.hpp: laws whose parameters depend on the pair's effective radius R*, validated once
// and built per contact without checks. Each law of a pair equals the validated form for the
// same R* bit for bit, over a wide random range of material constants and radii (fixed seeds);
// invalid material constants are rejected once, naming the field; the per-pair call is noexcept.
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/pair_law.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <utility>

namespace {

template <class S>
S log_uniform(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return static_cast<S>(std::pow(10.0, u(rng)));
}

template <class Law>
void require_same(const Law& a, const Law& b) {
  using S = typename Law::scalar_type;
  for (const S d : {S(1e-6), S(1e-3), S(0.02), S(0.5)})
    CHECK(a.force(d, S(0.1), S(1)) == b.force(d, S(0.1), S(1)));
  CHECK(a.pull_off_force() == b.pull_off_force());
  CHECK(a.equilibrium_overlap() == b.equilibrium_overlap());
}

}  // namespace

TEMPLATE_TEST_CASE("the law of a pair equals the validated law for its R*", "[pair_law]", float,
                   double) {
  using S = TestType;
  std::mt19937 rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    const S modulus = log_uniform<S>(rng, 3, 11), gamma = log_uniform<S>(rng, -4, 1);
    const S eta = log_uniform<S>(rng, -2, 4), k = log_uniform<S>(rng, 0, 8);
    const S radius = log_uniform<S>(rng, -7, 1);  // µm powders to decimetre grains
    const auto energy = cohesive::surface_energy<S>::per_surface(gamma);

    const cohesive::pair_law<cohesive::dmt_hertz<S>> hertz({modulus, energy, eta});
    const auto h = hertz(radius);
    const auto hv = cohesive::dmt_hertz<S>::from_material(modulus, radius, energy, eta);
    CHECK(h.stiffness() == hv.stiffness());
    CHECK(h.adhesion() == hv.adhesion());
    CHECK(h.damping() == hv.damping());
    // the formulas (LAMMPS granular dmt, damping viscoelastic): k = 4/3 E* sqrt(R*), 4πγR*
    CHECK(static_cast<double>(h.stiffness()) ==
          Approx(4.0 / 3.0 * double(modulus) * std::sqrt(double(radius))).epsilon(1e-6));
    CHECK(static_cast<double>(h.adhesion()) ==
          Approx(4 * cohesive::detail::pi<double>() * double(gamma) * double(radius)).epsilon(1e-6));
    require_same(h, hv);

    const cohesive::pair_law<cohesive::jkr_hooke<S>> jkr({k, energy, eta});
    const auto j = jkr(radius);
    const auto jv = cohesive::jkr_hooke<S>::from_surface_energy(k, radius, energy, eta);
    CHECK(j.adhesion() == jv.adhesion());
    CHECK(static_cast<double>(j.adhesion()) ==
          Approx(3 * cohesive::detail::pi<double>() * double(gamma) * double(radius)).epsilon(1e-6));
    require_same(j, jv);

    const cohesive::pair_law<cohesive::dmt_hooke_hysteretic<S>> hyst({k, S(2) * k, energy, eta});
    const auto y = hyst(radius);
    const auto yv =
        cohesive::dmt_hooke_hysteretic<S>::from_surface_energy(k, S(2) * k, radius, energy, eta);
    CHECK(y.adhesion() == yv.adhesion());
    typename cohesive::dmt_hooke_hysteretic<S>::history_type a{}, b{};
    for (const S d : {S(1e-4), S(1e-3), S(5e-4), S(1e-5)})
      CHECK(y.force(d, S(0), S(1), a) == yv.force(d, S(0), S(1), b));
  }
}

TEST_CASE("pair_law validates the material once, naming the field", "[pair_law]") {
  const auto energy = cohesive::surface_energy<>::per_surface(0.1);
  auto field_of = [](auto make) -> std::string {
    try {
      make();
    } catch (const cohesive::invalid_parameter& e) {
      return e.field();
    }
    return "";
  };
  CHECK(field_of([&] { cohesive::pair_law<cohesive::dmt_hertz<>> l({-1.0, energy, 0.0}); }) ==
        "effective_modulus");
  CHECK(field_of([&] { cohesive::pair_law<cohesive::dmt_hertz<>> l({1e9, energy, -2.0}); }) ==
        "viscoelastic_coefficient");
  CHECK(field_of([&] { cohesive::pair_law<cohesive::jkr_hooke<>> l({0.0, energy, 0.0}); }) ==
        "stiffness");
  CHECK(field_of([&] {
          cohesive::pair_law<cohesive::dmt_hooke_hysteretic<>> l({2.0, 1.0, energy, 0.0});
        }) == "unloading_stiffness");
  CHECK(field_of([&] { cohesive::pair_law<cohesive::dmt_hertz<>> l({1e9, energy, 1.0}); }) == "");
}

TEST_CASE("the per-pair call neither throws nor validates", "[pair_law]") {
  using hertz = cohesive::pair_law<cohesive::dmt_hertz<>>;
  STATIC_REQUIRE(noexcept(std::declval<const hertz&>()(1.0)));
  STATIC_REQUIRE(noexcept(cohesive::jkr_hooke<>::at_radius(
      std::declval<const cohesive::jkr_hooke<>::material&>(), 1.0)));
  // A unit test of "unchecked": a radius the validated form rejects still builds (and its
  // kernels stay total).
  const hertz m({1e9, cohesive::surface_energy<>::per_surface(0.1), 0.0});
  const auto law = m(0.0);
  CHECK(law.force(1e-3, 0.0, 1.0) == 0.0);
  CHECK_THROWS_AS(cohesive::dmt_hertz<>::from_material(1e9, 0.0,
                                                       cohesive::surface_energy<>::per_surface(0.1)),
                  cohesive::invalid_parameter);
}
