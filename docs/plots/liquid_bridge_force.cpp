// Data of docs/img/liquid_bridge_force.png (docs/plots/liquid_bridge_force.py builds and runs
// this): the capillary force of Willett et al. (2000) and Rabinovich et al. (2005) against the
// separation up to the rupture distance of Lian et al. (1993), for three bridge volumes, and
// the force of a Hookean spring with a Willett bridge over a loading cycle.
// Two equal spheres R = 1 (so the formula's R = 2R* = 1), γ_l = 1, θ = 0.2 rad.
// CSV on stdout: curve,x,y with x = s/sqrt(V/R) (or δ) and y = F/(2πRγ_l cos θ) (or N).
#include <cohesive/adhesive.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/liquid_bridge.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace cohesive;
  std::printf("curve,x,y\n");
  const double R = 1.0, gl = 1.0, th = 0.2;
  for (const double vr : {1e-4, 1e-3, 1e-2}) {
    const double V = vr * R * R * R;
    for (const auto model : {capillary_model::willett, capillary_model::rabinovich}) {
      const auto b = liquid_bridge<double>::from_radii(R, R, V, gl, th, model);
      const double ell = std::sqrt(V / R), sc = b.rupture_distance();
      const char* name = model == capillary_model::willett ? "willett" : "rabinovich";
      for (int i = 0; i <= 400; ++i) {
        const double s = sc * i / 400.0;
        std::printf("%s_%g,%.9g,%.9g\n", name, vr, s / ell,
                    b.capillary_force(s) / b.reference_force());
      }
    }
  }
  // Hooke (k_n = 200) + Willett bridge (V/R³ = 1e-3): in from s = 0.2 to δ = 0.15, out to 0.2
  const auto bridge = liquid_bridge<double>::from_radii(R, R, 1e-3, gl, th);
  const auto law = add_adhesion(jkr_hooke<double>(200.0, 0.0), bridge);
  decltype(law)::history_type h{};
  for (int i = 0; i <= 700; ++i) {
    const double d = -0.2 + 0.35 * i / 700.0;
    std::printf("cycle_in,%.9g,%.9g\n", d, law.force(d, 0.0, 1.0, h));
  }
  for (int i = 0; i <= 700; ++i) {
    const double d = 0.15 - 0.35 * i / 700.0;
    std::printf("cycle_out,%.9g,%.9g\n", d, law.force(d, 0.0, 1.0, h));
  }
  std::fprintf(stderr, "rupture distance %.6g, F(0) %.6g\n", bridge.rupture_distance(),
               bridge.adhesion());
  return 0;
}
