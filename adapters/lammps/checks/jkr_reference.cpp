// The library's full JKR law (jkr.hpp) on the quantities of a LAMMPS run, for the checks of
// docs/lammps.md ("Full JKR against LAMMPS's own style").
//
//   jkr_reference path FILE E nu gamma eta_n0 R rho
//       FILE holds "step time dx fx1 vx2" rows of jkr_path.in (atom 1 at rest, atom 2 driven by
//       fix move); prints the number of rows, the largest |N_LAMMPS − N_library| / F_c over the
//       rows (N = −fx1, positive repulsive; the history is carried along the rows), the number
//       of rows where one of the two is engaged and the other is not, and F_c.
//   jkr_reference vc E nu gamma eta_n0 R rho
//       prints the library's critical sticking velocity (relative impact speed) of two equal
//       spheres of radius R and density rho, and its error estimate.
// Both use LAMMPS's conventions: E* = E/(2(1 − ν²)) (two equal materials), R* = R/2, γ the
// energy of ONE surface, the viscous force η_n0 m_eff a δ̇ with m_eff = m/2.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "cohesive/collision.hpp"
#include "cohesive/jkr.hpp"

namespace {

cohesive::jkr<double> law_of(char** a) {
  const double E = std::atof(a[0]), nu = std::atof(a[1]), gamma = std::atof(a[2]),
               eta = std::atof(a[3]), R = std::atof(a[4]);
  cohesive::jkr<double>::params p;
  p.effective_modulus = 1.0 / ((1 - nu * nu) / E + (1 - nu * nu) / E);
  p.effective_radius = R * R / (R + R);
  p.surface_energy = gamma;
  p.damping = eta;
  return cohesive::jkr<double>(p);
}

double sphere_mass(double R, double rho) { return 4.0 * cohesive::detail::pi<double>() / 3.0 * R * R * R * rho; }

int path(const char* file, char** a) {
  const auto law = law_of(a);
  const double R = std::atof(a[4]), m_eff = 0.5 * sphere_mass(R, std::atof(a[5]));
  std::ifstream in(file);
  std::string line;
  cohesive::jkr<double>::history_type h{};
  double worst = 0;
  long rows = 0, mismatches = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double step, time, dx, fx1, vx2;
    if (!(s >> step >> time >> dx >> fx1 >> vx2)) continue;
    const double overlap = 2 * R - dx, rate = -vx2;
    const double ours = law.force(overlap, rate, m_eff, h);
    const double theirs = -fx1;
    if ((ours != 0) != (theirs != 0)) ++mismatches;
    worst = std::fmax(worst, std::fabs(theirs - ours) / law.pull_off_force());
    ++rows;
  }
  std::printf("%ld %.3e %ld %.6e\n", rows, worst, mismatches, law.pull_off_force());
  return rows > 0 ? 0 : 1;
}

int critical(char** a) {
  const auto law = law_of(a);
  const double m = sphere_mass(std::atof(a[4]), std::atof(a[5]));
  cohesive::critical_velocity_options o;
  o.relative_tolerance = 1e-9;
  const auto r = cohesive::critical_velocity(law, m, o);
  std::printf("%.12e %.3e\n", r.value, r.error_estimate);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "path" && argc == 9) return path(argv[2], argv + 3);
  if (mode == "vc" && argc == 8) return critical(argv + 2);
  std::fprintf(stderr, "usage: jkr_reference path FILE E nu gamma eta_n0 R rho\n"
                       "       jkr_reference vc E nu gamma eta_n0 R rho\n");
  return 2;
}
