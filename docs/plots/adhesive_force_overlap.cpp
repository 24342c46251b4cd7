// Data of docs/img/adhesive_force_overlap.png (docs/plots/adhesive_force_overlap.py builds and
// runs this): force against overlap of a Hookean spring with the constant pull and its tail,
// reversible and irreversible, and of a Hertzian law with the overlap-area cohesion (lens and
// linear area). Dimensionless: k_n = 1, f_0 = 0.2, k_a = 1; Hertz k_n = 1, R_i = R_j = 1.
// CSV on stdout: curve,overlap,force.
#include <cohesive/adhesive.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <cstdio>

int main() {
  using namespace cohesive;
  const jkr_hooke<double> hooke(1.0, 0.0);  // N_c = 0: the pure spring k_n δ
  const auto rev = add_adhesion(hooke, reversible_adhesion<double>(0.2, 1.0));
  const auto irr = add_adhesion(hooke, irreversible_adhesion<double>(0.2, 1.0));
  std::printf("curve,overlap,force\n");
  const int n = 600;
  // reversible: one curve both ways
  for (int i = 0; i <= n; ++i) {
    const double d = -0.4 + 0.9 * i / n;
    std::printf("reversible,%.9g,%.9g\n", d, rev.force(d, 0.0, 1.0));
  }
  // irreversible: in from −0.4 to 0.5, then out to −0.4, the history carried along
  decltype(irr)::history_type h{};
  for (int i = 0; i <= n; ++i) {
    const double d = -0.4 + 0.9 * i / n;
    std::printf("irreversible_in,%.9g,%.9g\n", d, irr.force(d, 0.0, 1.0, h));
  }
  for (int i = 0; i <= n; ++i) {
    const double d = 0.5 - 0.9 * i / n;
    std::printf("irreversible_out,%.9g,%.9g\n", d, irr.force(d, 0.0, 1.0, h));
  }
  // Hertz + overlap-area cohesion: c = 2πR* k_coh = 0.05 for the lens (R* = 1/2)
  const dmt_hertz<double> hertz(1.0, 0.0);
  const double kcoh = 0.05 / 3.141592653589793;
  const auto lens = add_adhesion(hertz, sjkr_cohesion<double>({kcoh, 1.0, 1.0, sjkr_area::lens}));
  const auto lin = add_adhesion(hertz, sjkr_cohesion<double>({kcoh, 1.0, 1.0, sjkr_area::linear}));
  for (int i = 0; i <= n; ++i) {
    const double d = 0.012 * i / n;
    std::printf("hertz_lens,%.9g,%.9g\n", d, lens.force(d, 0.0, 1.0));
    std::printf("hertz_linear,%.9g,%.9g\n", d, lin.force(d, 0.0, 1.0));
  }
  std::fprintf(stderr, "pull-off: lens %.6g, linear %.6g\n", lens.adhesion(), lin.adhesion());
  return 0;
}
