// The recommended explicit time step meets the accuracy it claims (docs/models.md, "Time step";
// docs/collision.md §7): a head-on collision integrated by velocity Verlet at
// law.recommended_time_step(m, v) gives the restitution at 2 v_c and the critical velocity within
// 1% of the adaptive solver (collide / critical_velocity at tight tolerance).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <cohesive/collision.hpp>

using namespace cohesive;

namespace {

constexpr double mass = 1.0;  // each particle; m_eff = m/2

struct verlet_result {
  bool separated;
  double restitution;
};

// Kick-drift-kick velocity Verlet on the relative coordinate, the force evaluated with the
// half-step velocity (as LAMMPS fix nve); separated when δ <= 0, stuck when the receding pair
// turns round inside the contact and stays for 20 more contact times.
template <class Law>
verlet_result verlet(const Law& law, double v, double dt) {
  typename Law::history_type h{};
  const double m_eff = mass / 2;
  double x = 0, u = v, a = 0;
  bool receding = false, turned = false;
  double t = 0, t_turn = 0;
  const double window = 20 * law.contact_time(mass, v);
  for (long n = 0; n < 50000000; ++n) {
    const double u_half = u + 0.5 * dt * a;
    x += dt * u_half;
    a = -law.force(x, u_half, m_eff, h) / m_eff;
    u = u_half + 0.5 * dt * a;
    t += dt;
    if (!(x > 0)) return {true, -u / v};
    if (u_half < 0) receding = true;
    if (receding && !turned && u_half >= 0) {
      turned = true;
      t_turn = t;
    }
    if (turned && t - t_turn > (std::isfinite(window) ? window : 1e3 * dt)) return {false, 0};
  }
  return {false, 0};
}

template <class Law>
double verlet_critical_velocity(const Law& law, double lo, double hi, double dt_velocity) {
  const double dt = law.recommended_time_step(mass, dt_velocity);
  for (int it = 0; it < 40; ++it) {
    const double mid = std::sqrt(lo * hi);
    (verlet(law, mid, dt).separated ? hi : lo) = mid;
  }
  return std::sqrt(lo * hi);
}

template <class Law>
void check_law(const Law& law) {
  critical_velocity_options o;
  o.relative_tolerance = 1e-9;
  const double vc = critical_velocity(law, mass, o).value;
  REQUIRE(std::isfinite(vc));
  REQUIRE(vc > 0);
  const double v = 2 * vc;  // the characteristic velocity passed to recommended_time_step
  collision_options tight;
  tight.tolerance = 1e-12;
  const collision_outcome exact = collide(law, mass, v, tight);
  REQUIRE_FALSE(exact.stuck);
  const verlet_result dem = verlet(law, v, law.recommended_time_step(mass, v));
  REQUIRE(dem.separated);
  CHECK(std::fabs(dem.restitution - exact.restitution) <= 0.01 * exact.restitution);
  const double vc_dem = verlet_critical_velocity(law, 0.5 * vc, 1.5 * vc, v);
  CHECK(std::fabs(vc_dem - vc) <= 0.01 * vc);
}

}  // namespace

TEST_CASE("recommended_time_step gives restitution and v_c within 1%", "[collision][timestep]") {
  for (double q : {1.2, 10.0, 100.0}) {
    CAPTURE(q);
    SECTION("Hookean-JKR") { check_law(jkr_hooke<double>::from_quality_factor(1, 0.25, q, mass)); }
    SECTION("Hertzian-DMT") {
      if (q > 1.03) check_law(dmt_hertz<double>::from_quality_factor(1, 1, q, mass));
    }
    SECTION("hysteretic, k'/k = 2") {
      check_law(dmt_hooke_hysteretic<double>::from_quality_factor(1, 2, 1, q, mass));
    }
  }
}

TEST_CASE("the first rule, t_el/50 for every law, misses 1% for the Hertzian law",
          "[collision][timestep]") {
  // Documents why steps_per_half_period is 500 for the Hertzian law (docs/collision.md §7):
  // at t_el/50 its critical velocity is more than 1% off at Q = 100 (measured 8%).
  const auto law = dmt_hertz<double>::from_quality_factor(1, 1, 100, mass);
  const double vc = critical_velocity(law, mass).value;
  const double v = 2 * vc;
  const double dt50 = law.recommended_time_step(mass, v) * law.steps_per_half_period / 50.0;
  double lo = 0.5 * vc, hi = 1.5 * vc;
  for (int it = 0; it < 40; ++it) {
    const double mid = std::sqrt(lo * hi);
    (verlet(law, mid, dt50).separated ? hi : lo) = mid;
  }
  CHECK(std::fabs(std::sqrt(lo * hi) - vc) > 0.01 * vc);
}
