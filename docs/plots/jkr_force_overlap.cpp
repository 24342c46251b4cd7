// docs/plots/jkr_force_overlap.cpp: the force-overlap data of docs/img/jkr_force_overlap.png,
// computed by the kernel of cohesive::jkr (Johnson, Kendall & Roberts, Proc. R. Soc. Lond. A 324
// (1971) 301) along a quasi-static approach to 5δ_c and a retraction until the contact breaks,
// for both detachment rules. Writes CSV to stdout: path, δ/δ_c, N_el/F_c, a/a_c. Build and plot
// from the repository root:
//   g++ -std=c++17 -O2 -Iinclude docs/plots/jkr_force_overlap.cpp -o /tmp/jkr_force_overlap
//   /tmp/jkr_force_overlap > /tmp/jkr_force_overlap.csv
//   /usr/bin/python3 docs/plots/jkr_force_overlap.py /tmp/jkr_force_overlap.csv docs/img/jkr_force_overlap.png
#include <cohesive/jkr.hpp>

#include <cstdio>

namespace {

// E* = 1, R* = 1, γ chosen so that every quantity reads in units of δ_c and F_c.
cohesive::jkr<double> make(cohesive::jkr_detachment rule) {
  return cohesive::jkr<double>({1e6, 1e-3, 0.1, 0, rule});
}

void walk(const char* name, cohesive::jkr_detachment rule) {
  const auto law = make(rule);
  const double dc = law.critical_overlap(), fc = law.pull_off_force(),
               ac = law.critical_contact_radius();
  cohesive::jkr<double>::history_type h{};
  const int n = 2000;
  const auto emit = [&](const char* leg, double x) {
    const double f = law.force(x * dc, 0, 0, h);
    const bool on = h.formed > 0;
    std::printf("%s_%s,%.9g,%.9g,%.9g\n", name, leg, x, f / fc, on ? law.contact_radius(x * dc) / ac : 0.0);
  };
  for (int i = 0; i <= n; ++i) emit("approach", -2.5 + 7.5 * i / n);   // −2.5 δ_c … 5 δ_c
  for (int i = 0; i <= n; ++i) emit("retraction", 5.0 - 7.5 * i / n);  // back to −2.5 δ_c
}

}  // namespace

int main() {
  std::printf("path,overlap,force,radius\n");
  walk("force_minimum", cohesive::jkr_detachment::force_minimum);
  walk("displacement_limit", cohesive::jkr_detachment::displacement_limit);
  return 0;
}
