// docs/plots/luding_loop.cpp: the force-overlap data of docs/img/luding_loop.png, computed by the
// kernel of cohesive::luding (Luding, Granular Matter 10 (2008) 235, Eq. 2-3) along quasi-static
// paths. Writes CSV to stdout: path, δ/δ*, N/(k_1 δ*), δ_max/δ*. Build and plot from the
// repository root:
//   g++ -std=c++17 -O2 -Iinclude docs/plots/luding_loop.cpp -o /tmp/luding_loop
//   /tmp/luding_loop > /tmp/luding_loop.csv
//   python3 docs/plots/luding_loop.py /tmp/luding_loop.csv docs/img/luding_loop.png
#include <cohesive/luding.hpp>

#include <cstdio>
#include <initializer_list>

namespace {

// k_1 = 1, k̂_2 = 5, k_c = 1/2, δ* = 1 (φ_f 2R* = 0.8): every quantity in units of k_1 and δ*.
const cohesive::luding<double> law(1.0, 5.0, 0.5, 0.4, 1.0);

void walk(const char* name, std::initializer_list<double> waypoints) {
  cohesive::luding<double>::history_type h{};
  double at = 0;
  for (const double to : waypoints) {
    const int n = 400;
    for (int i = 0; i <= n; ++i) {
      const double d = at + (to - at) * i / n;
      const double f = law.force(d, 0.0, 0.0, h);
      std::printf("%s,%.9g,%.9g,%.9g\n", name, d, f, h.max_overlap);
    }
    at = to;
  }
}

}  // namespace

int main() {
  std::printf("path,overlap,force,max_overlap\n");
  // the three lines and the envelope beyond δ*
  walk("envelope", {1.6});
  // loops: load to δ_max, unload to separation (δ → 0+)
  walk("loop_0.3", {0.3, 1e-9});
  walk("loop_0.6", {0.6, 1e-9});
  walk("loop_1.4", {1.4, 1e-9});
  // load to 0.8, unload onto the adhesive line, follow it, reload past the old δ_max
  walk("cycle", {0.8, 0.12, 1.0});
  return 0;
}
