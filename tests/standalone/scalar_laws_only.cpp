// The scalar normal laws on their own: compiled with the library's include directory alone,
// neither Eigen nor GSL on the include path (a scalar law header needs nothing but the standard
// library; README.md). Every member of each law is instantiated for float, double and
// long double (explicit instantiation), and a tiny sanity check runs for each. Returns 0 or 1.
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

// The premise of this test: Eigen is not reachable, and the headers did not pull it in.
#if defined(__has_include)
#  if __has_include(<Eigen/Core>)
#    error "Eigen is on the include path of the standalone test; it must not be"
#  endif
#endif
#if defined(EIGEN_WORLD_VERSION) || defined(__GSL_ODEIV2_H__) || defined(__GSL_ERRNO_H__)
#  error "a scalar law header included Eigen or GSL"
#endif

// Every non-template member, for every scalar type.
template class cohesive::jkr_hooke<float>;
template class cohesive::jkr_hooke<double>;
template class cohesive::jkr_hooke<long double>;
template class cohesive::dmt_hertz<float>;
template class cohesive::dmt_hertz<double>;
template class cohesive::dmt_hertz<long double>;
template class cohesive::dmt_hooke_hysteretic<float>;
template class cohesive::dmt_hooke_hysteretic<double>;
template class cohesive::dmt_hooke_hysteretic<long double>;

namespace {

int failures = 0;

void expect(bool ok, const char* what, const char* type) {
  if (ok) return;
  ++failures;
  std::fprintf(stderr, "FAIL <%s>: %s\n", type, what);
}

template <class S>
bool close(S a, S b, S scale) {
  return std::fabs(a - b) <= S(64) * std::numeric_limits<S>::epsilon() * scale;
}

template <class S>
void sanity(const char* type) {
  const S k = S(1000), nc = S(2), meff = S(0.5);

  const cohesive::jkr_hooke<S> jkr(k, nc, S(0.1));
  expect(close(jkr.elastic_force(jkr.equilibrium_overlap()), S(0), k * jkr.equilibrium_overlap()),
         "jkr_hooke: N_el(δ_eq) = 0", type);
  expect(jkr.force(S(0), S(1), meff) == S(0), "jkr_hooke: N(0) = 0", type);
  expect(std::isfinite(jkr.force(S(1e-3), S(-1), meff)), "jkr_hooke: finite force", type);

  const cohesive::dmt_hertz<S> dmt(k, nc, S(0.1));
  expect(close(dmt.elastic_force(dmt.equilibrium_overlap()), S(0), nc), "dmt_hertz: N_el(δ_eq) = 0",
         type);
  expect(dmt.force(S(-1), S(1), meff) == S(0), "dmt_hertz: N(δ < 0) = 0", type);

  const cohesive::dmt_hooke_hysteretic<S> hys(k, S(2) * k, nc, S(0.1));
  typename cohesive::dmt_hooke_hysteretic<S>::history_type h{};
  const S d = S(0.002);  // below point C: unloading stays off the adhesive line
  expect(close(hys.force(d, S(0), meff, h), k * d, k * d), "hysteretic: loading line k_n δ", type);
  // Back down to half the overlap: on the unloading line k'_n (δ − (1 − k_n/k'_n) δ_max),
  // which crosses zero there for k'_n = 2 k_n.
  expect(close(hys.force(d / S(2), S(0), meff, h), S(0), k * d), "hysteretic: unloading line",
         type);
  expect(hys.force(S(0), S(0), meff, h) == S(0), "hysteretic: N(0) = 0", type);
  expect(close(hys.force(d, S(0), meff, h), k * d, k * d), "hysteretic: history reset at δ = 0",
         type);
}

}  // namespace

int main() {
  sanity<float>("float");
  sanity<double>("double");
  sanity<long double>("long double");
  std::printf("scalar laws without Eigen: %s\n", failures == 0 ? "ok" : "FAILED");
  return failures == 0 ? 0 : 1;
}
