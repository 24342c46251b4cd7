// Compile-only CUDA check of the normal laws (no GPU needed; ctest: cuda_compile_laws).
// Built by nvcc with `-Werror all-warnings`, so a kernel that calls a host-only function, or any
// other construct nvcc warns about, fails the build. Each law's force() (with the history where
// the law has one) and elastic_force() are called from __global__ functions for float and
// double; the laws are built on the host in this .cu file through every contract constructor
// and travel to the device by value, as kernel arguments.
#include <cohesive/adhesion_parts.hpp>
#include <cohesive/adhesive.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/liquid_bridge.hpp>
#include <cohesive/luding.hpp>
#include <cohesive/pair_law.hpp>

#include <type_traits>

namespace cuda_check {

/// Per-contact arrays in device memory, structure-of-arrays.
template <class Law>
struct contacts {
  using scalar = typename Law::scalar_type;
  const scalar* overlap;
  const scalar* overlap_rate;
  const scalar* effective_mass;
  typename Law::history_type* history;  // one per contact, owned by the caller
  scalar* force;
  scalar* elastic_force;
  int* branch;                          // hysteretic law only
  int count;
};

// A law is copied to the device as a kernel argument: it must be trivially copyable, and so
// must the history a host keeps per contact.
template <class Law>
constexpr bool device_copyable = std::is_trivially_copyable<Law>::value &&
                                 std::is_trivially_copyable<typename Law::history_type>::value;
static_assert(device_copyable<cohesive::jkr_hooke<float>>, "jkr_hooke");
static_assert(device_copyable<cohesive::jkr_hooke<double>>, "jkr_hooke");
static_assert(device_copyable<cohesive::dmt_hertz<float>>, "dmt_hertz");
static_assert(device_copyable<cohesive::dmt_hertz<double>>, "dmt_hertz");
static_assert(device_copyable<cohesive::dmt_hooke_hysteretic<float>>, "dmt_hooke_hysteretic");
static_assert(device_copyable<cohesive::dmt_hooke_hysteretic<double>>, "dmt_hooke_hysteretic");
static_assert(device_copyable<cohesive::jkr<float>>, "jkr");
static_assert(device_copyable<cohesive::jkr<double>>, "jkr");

/// A stateless law: force() without and with its (empty) history, elastic_force() without and
/// with the history argument.
template <class Law>
__global__ void stateless_kernel(Law law, contacts<Law> c) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i >= c.count) return;
  typename Law::history_type h{};
  const auto d = c.overlap[i], rate = c.overlap_rate[i], m = c.effective_mass[i];
  c.force[i] = law.force(d, rate, m) + law.force(d, rate, m, h);
  c.elastic_force[i] = law.elastic_force(d) + law.elastic_force(d, h);
}

/// The hysteretic law: the history is read, updated by force() and written back.
template <class Law>
__global__ void history_kernel(Law law, contacts<Law> c) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i >= c.count) return;
  typename Law::history_type h = c.history[i];
  const auto d = c.overlap[i];
  c.branch[i] = static_cast<int>(law.branch(d, h));
  c.elastic_force[i] = law.elastic_force(d, h);
  c.force[i] = law.force(d, c.overlap_rate[i], c.effective_mass[i], h);
  c.history[i] = h;
}

/// A law that acts beyond contact (full JKR): whether it acts, the force with its history, the
/// contact radius.
template <class Law>
__global__ void beyond_contact_kernel(Law law, contacts<Law> c) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i >= c.count) return;
  typename Law::history_type h = c.history[i];
  const auto d = c.overlap[i];
  c.branch[i] = static_cast<int>(law.engaged(d, h));
  c.elastic_force[i] = law.elastic_force(d, h) + law.contact_radius(d);
  c.force[i] = law.force(d, c.overlap_rate[i], c.effective_mass[i], h);
  c.history[i] = h;
}
template __global__ void beyond_contact_kernel(cohesive::jkr<float>, contacts<cohesive::jkr<float>>);
template __global__ void beyond_contact_kernel(cohesive::jkr<double>,
                                               contacts<cohesive::jkr<double>>);

/// The laws of the peer codes and the adhesion compositions: whether they act (and touch), the
/// elastic force with the history, the force updating it.
template <class Law>
__global__ void peer_kernel(Law law, contacts<Law> c) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i >= c.count) return;
  typename Law::history_type h = c.history[i];
  const auto d = c.overlap[i];
  c.branch[i] = static_cast<int>(cohesive::engaged(law, d, h)) +
                2 * static_cast<int>(cohesive::touching(law, d, h));
  c.elastic_force[i] = law.elastic_force(d, h);
  c.force[i] = law.force(d, c.overlap_rate[i], c.effective_mass[i], h);
  c.history[i] = h;
}

/// A pair's law built on the device from validated material constants (pair_law.hpp).
template <class Law>
__global__ void pair_law_kernel(cohesive::pair_law<Law> per_pair, const typename Law::scalar_type* radius,
                                contacts<Law> c) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i >= c.count) return;
  const Law law = per_pair(radius[i]);
  typename Law::history_type h = c.history[i];
  c.force[i] = law.force(c.overlap[i], c.overlap_rate[i], c.effective_mass[i], h);
  c.history[i] = h;
}

template <class S>
using hooke_reversible = cohesive::with_adhesion<cohesive::jkr_hooke<S>, cohesive::reversible_adhesion<S>>;
template <class S>
using hooke_irreversible =
    cohesive::with_adhesion<cohesive::jkr_hooke<S>, cohesive::irreversible_adhesion<S>>;
template <class S>
using hertz_sjkr = cohesive::with_adhesion<cohesive::dmt_hertz<S>, cohesive::sjkr_cohesion<S>>;
template <class S>
using hooke_bridge = cohesive::with_adhesion<cohesive::jkr_hooke<S>, cohesive::liquid_bridge<S>>;

#define COHESIVE_CUDA_PEER(L)                                                                  \
  static_assert(device_copyable<L<float>>, #L);                                               \
  static_assert(device_copyable<L<double>>, #L);                                              \
  template __global__ void peer_kernel(L<float>, contacts<L<float>>);                          \
  template __global__ void peer_kernel(L<double>, contacts<L<double>>);
COHESIVE_CUDA_PEER(cohesive::luding)
COHESIVE_CUDA_PEER(cohesive::jkr)
COHESIVE_CUDA_PEER(hooke_reversible)
COHESIVE_CUDA_PEER(hooke_irreversible)
COHESIVE_CUDA_PEER(hertz_sjkr)
COHESIVE_CUDA_PEER(hooke_bridge)
#undef COHESIVE_CUDA_PEER
template __global__ void pair_law_kernel(cohesive::pair_law<cohesive::jkr<float>>, const float*,
                                         contacts<cohesive::jkr<float>>);
template __global__ void pair_law_kernel(cohesive::pair_law<cohesive::jkr<double>>, const double*,
                                         contacts<cohesive::jkr<double>>);
template __global__ void pair_law_kernel(cohesive::pair_law<cohesive::luding<float>>, const float*,
                                         contacts<cohesive::luding<float>>);
template __global__ void pair_law_kernel(cohesive::pair_law<cohesive::luding<double>>,
                                         const double*, contacts<cohesive::luding<double>>);

template __global__ void stateless_kernel(cohesive::jkr_hooke<float>,
                                          contacts<cohesive::jkr_hooke<float>>);
template __global__ void stateless_kernel(cohesive::jkr_hooke<double>,
                                          contacts<cohesive::jkr_hooke<double>>);
template __global__ void stateless_kernel(cohesive::dmt_hertz<float>,
                                          contacts<cohesive::dmt_hertz<float>>);
template __global__ void stateless_kernel(cohesive::dmt_hertz<double>,
                                          contacts<cohesive::dmt_hertz<double>>);
template __global__ void history_kernel(cohesive::dmt_hooke_hysteretic<float>,
                                        contacts<cohesive::dmt_hooke_hysteretic<float>>);
template __global__ void history_kernel(cohesive::dmt_hooke_hysteretic<double>,
                                        contacts<cohesive::dmt_hooke_hysteretic<double>>);

/// The host side of a DEM step: launch with the given laws. Compiled, never run.
void launch(const cohesive::jkr_hooke<float>& jkr, const cohesive::dmt_hertz<double>& hertz,
            const cohesive::dmt_hooke_hysteretic<float>& hysteretic,
            const contacts<cohesive::jkr_hooke<float>>& c1,
            const contacts<cohesive::dmt_hertz<double>>& c2,
            const contacts<cohesive::dmt_hooke_hysteretic<float>>& c3) {
  constexpr int threads = 128;
  stateless_kernel<<<(c1.count + threads - 1) / threads, threads>>>(jkr, c1);
  stateless_kernel<<<(c2.count + threads - 1) / threads, threads>>>(hertz, c2);
  history_kernel<<<(c3.count + threads - 1) / threads, threads>>>(hysteretic, c3);
}

/// Host code in a .cu file builds the laws through every contract constructor (their
/// validation is host code that nvcc's front end must also get through: a conditional of two
/// parameter_check prvalues in a braced list once crashed nvcc 13.0's cicc).
template <class S>
void build_all(S k, S nc, S q, S m) {
  using jkr = cohesive::jkr_hooke<S>;
  using hertz = cohesive::dmt_hertz<S>;
  using hys = cohesive::dmt_hooke_hysteretic<S>;
  const jkr a(typename jkr::params{k, nc, S(0)});
  const jkr b(k, nc);
  const jkr c = jkr::from_quality_factor(k, nc, q, m);
  const hertz d(typename hertz::params{k, nc, S(0)});
  const hertz e(k, nc);
  const hertz f = hertz::from_quality_factor(k, nc, q, m);
  const hys g(typename hys::params{k, S(2) * k, nc, S(0)});
  const hys h(k, S(2) * k, nc);
  const hys i = hys::from_quality_factor(k, S(2) * k, nc, q, m);
  stateless_kernel<<<1, 1>>>(a, contacts<jkr>{});
  stateless_kernel<<<1, 1>>>(b, contacts<jkr>{});
  stateless_kernel<<<1, 1>>>(c, contacts<jkr>{});
  stateless_kernel<<<1, 1>>>(d, contacts<hertz>{});
  stateless_kernel<<<1, 1>>>(e, contacts<hertz>{});
  stateless_kernel<<<1, 1>>>(f, contacts<hertz>{});
  history_kernel<<<1, 1>>>(g, contacts<hys>{});
  history_kernel<<<1, 1>>>(h, contacts<hys>{});
  history_kernel<<<1, 1>>>(i, contacts<hys>{});
}
template void build_all<float>(float, float, float, float);
template void build_all<double>(double, double, double, double);

}  // namespace cuda_check
