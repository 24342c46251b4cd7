// Compile-only CUDA check of whole contacts (no GPU needed): every composition in 2D and 3D,
// float and double, called from __global__ functions. Eigen 3.4 under nvcc 13 needs
// -diag-suppress 20012,20013,20015 (its defaulted __host__ __device__ members); see docs/contact.md.
#include <cohesive/contact.hpp>
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/liquid_bridge.hpp>
#include <cohesive/adhesive.hpp>
#include <cohesive/mindlin.hpp>
#include <cohesive/rolling.hpp>
#include <cohesive/tangential.hpp>
#include <cohesive/twisting.hpp>

#include <type_traits>

using namespace cohesive;

template <class Contact, int Dim, class S>
__device__ S evaluate_one(const Contact& c, const S* p, typename Contact::history_type& h) {
  constexpr int w = Dim == 3 ? 3 : 1;
  const S* x = p;
  const S* v = p + 2 * Dim;
  const S* om = p + 4 * Dim;
  auto g = make_geometry<Dim>(x, x + Dim, v, v + Dim, om, om + w, S(1), S(1), S(1), S(1));
  power_breakdown<S> power;
  auto r = c.evaluate(g, S(1e-3), h);
  auto r2 = c.evaluate(g, S(1e-3), h, power);
  return r.force[0] + r2.normal_force + power.total();
}

template <class Contact, int Dim, class S>
__global__ void kernel(const Contact c, const S* data, typename Contact::history_type* h, S* out,
                       int n) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i >= n) return;
  out[i] = evaluate_one<Contact, Dim>(c, data + 16 * i, h[i]);
}

template <class Contact, int Dim, class S>
void instantiate(const Contact& c) {
  kernel<Contact, Dim, S><<<1, 1>>>(c, nullptr, nullptr, nullptr, 0);
}

template <class S>
void all() {
  const jkr_hooke<S> jkr(S(1e5), S(1), S(1));
  const dmt_hertz<S> dmt(S(1e6), S(1), S(1));
  const dmt_hooke_hysteretic<S> hys(S(1e5), S(2e5), S(1), S(1));
  instantiate<contact<jkr_hooke<S>>, 3, S>(contact<jkr_hooke<S>>(jkr));
  instantiate<contact<dmt_hertz<S>>, 2, S>(contact<dmt_hertz<S>>(dmt));
  using T3 = cundall_strack<S, 3>;
  using T2 = cundall_strack<S, 2>;
  instantiate<contact<dmt_hooke_hysteretic<S>, T3>, 3, S>(
      contact<dmt_hooke_hysteretic<S>, T3>(hys, T3(S(1e4), S(0), S(0.5))));
  instantiate<contact<jkr_hooke<S>, T2, rolling_sds<S, 2>>, 2, S>(
      contact<jkr_hooke<S>, T2, rolling_sds<S, 2>>(jkr, T2(S(1e4), S(0), S(0.5)),
                                                   rolling_sds<S, 2>(S(1e3), S(0), S(0.1))));
  instantiate<contact<dmt_hertz<S>, viscous_coulomb<S, 3>>, 3, S>(
      contact<dmt_hertz<S>, viscous_coulomb<S, 3>>(dmt, viscous_coulomb<S, 3>(S(1), S(0.5))));
  using Full = contact<jkr_hooke<S>, T3, rolling_sds<S, 3>, twisting_sds<S>>;
  instantiate<Full, 3, S>(Full(jkr, T3(S(1e4), S(0), S(0.5)), rolling_sds<S, 3>(S(1e3), S(0), S(0.1)),
                               twisting_sds<S>(S(1), S(0), S(0.01))));
  using Marshall = contact<dmt_hooke_hysteretic<S>, T3, none, twisting_marshall<S>>;
  const T3 t(S(1e4), S(1), S(0.5));
  instantiate<Marshall, 3, S>(Marshall(hys, t, none{}, twisting_marshall<S>(t)));
  // Hertz–Mindlin: the Hertz radius, and the full JKR law's own radius (in tension too).
  using M3 = mindlin<S, 3>;
  typename M3::params mp{S(1e6)};
  instantiate<contact<dmt_hertz<S>, M3>, 3, S>(contact<dmt_hertz<S>, M3>(dmt, M3(mp)));
  const cohesive::jkr<S> full(typename cohesive::jkr<S>::params{S(1e6), S(1e-3), S(0.05)});
  const auto mj = mindlin_for<2>(full, typename mindlin<S, 2>::params{S(1e6)});
  using JM = contact<cohesive::jkr<S>, std::decay_t<decltype(mj)>>;
  instantiate<JM, 2, S>(JM(full, mj));
  // A liquid bridge across a gap: friction only where the grains touch.
  using Bridge = with_adhesion<jkr_hooke<S>, liquid_bridge<S>>;
  const Bridge b = add_adhesion(jkr_hooke<S>(S(1e5), S(0), S(1)),
                                liquid_bridge<S>(typename liquid_bridge<S>::params{
                                    S(1e-9), S(0.07), S(0.1), S(1e-3)}));
  instantiate<contact<Bridge, T3>, 3, S>(contact<Bridge, T3>(b, T3(S(1e4), S(0), S(0.5))));
}

template void all<float>();
template void all<double>();
