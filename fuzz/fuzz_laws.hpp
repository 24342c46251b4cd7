// fuzz/fuzz_laws.hpp: bytes → a valid normal law (or a parameter set that must be rejected, and
// is checked to be rejected the same way by check() and by both constructors).
#pragma once

#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/errors.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <cstring>
#include <optional>
#include <string>

#include "fuzz_support.hpp"

namespace fuzz {

template <class Law>
struct tag {};

/// The verdict that `make()` (which must construct or throw invalid_parameter) agrees with
/// `check` (the noexcept validation): same acceptance, same field, same message.
template <class Law, class Make>
std::optional<Law> construct(const cohesive::parameter_check& check, const Make& make) {
  robustness::verdict v;
  try {
    Law law = make();
    v.require(check.ok(), "a constructor accepted parameters that check() rejects");
    require(v);
    return law;
  } catch (const cohesive::invalid_parameter& e) {
    v.require(!check.ok(), "a constructor threw for parameters that check() accepts");
    require(v);
    v.require(e.field() != nullptr && check.field != nullptr &&
                  std::strcmp(e.field(), check.field) == 0,
              "constructor and check() name different fields");
    v.require(std::string(e.what()) == check.message(),
              "constructor message differs from check().message()");
    require(v);
    return std::nullopt;
  } catch (...) {
    v.require(false, "a constructor threw something other than invalid_parameter");
    fail(v);
  }
}

/// Damping rate γ_n: 0, a rate from a quality factor Q in [0.05, 1e4] for a particle mass in
/// [1e-6, 1e6] (γ = sqrt(k/m)/Q), or any valid value.
template <class T>
T damping_rate(byte_source& in, T k) {
  switch (in.below(4)) {
    case 0: return T(0);
    case 1: return nonnegative<T>(in, -12, 12);
    default: {
      const ld q = in.log_uniform(std::log10(0.05L), 4), m = in.log_uniform(-6, 6);
      return to<T>(std::sqrt(L(k) / m) / q);
    }
  }
}

template <class T>
std::optional<cohesive::jkr_hooke<T>> make_law(byte_source& in, tag<cohesive::jkr_hooke<T>>) {
  using Law = cohesive::jkr_hooke<T>;
  typename Law::params p{};
  p.stiffness = positive<T>(in, -6, 9);
  p.adhesion = nonnegative<T>(in, -6, 4);
  p.damping = damping_rate<T>(in, p.stiffness);
  const cohesive::parameter_check c = Law::check(p);
  if (in.flag()) return construct<Law>(c, [&] { return Law(p); });
  return construct<Law>(c, [&] { return Law(p.stiffness, p.adhesion, p.damping); });
}

template <class T>
std::optional<cohesive::dmt_hertz<T>> make_law(byte_source& in, tag<cohesive::dmt_hertz<T>>) {
  using Law = cohesive::dmt_hertz<T>;
  typename Law::params p{};
  p.stiffness = positive<T>(in, -6, 9);
  p.adhesion = nonnegative<T>(in, -6, 4);
  p.damping = damping_rate<T>(in, p.stiffness);
  const cohesive::parameter_check c = Law::check(p);
  if (in.flag()) return construct<Law>(c, [&] { return Law(p); });
  return construct<Law>(c, [&] { return Law(p.stiffness, p.adhesion, p.damping); });
}

template <class T>
std::optional<cohesive::dmt_hooke_hysteretic<T>> make_law(byte_source& in,
                                                          tag<cohesive::dmt_hooke_hysteretic<T>>) {
  using Law = cohesive::dmt_hooke_hysteretic<T>;
  typename Law::params p{};
  p.loading_stiffness = positive<T>(in, -6, 9);
  // k'_n/k_n from 1 + 1e-9 (rounds to k_n in float: must be rejected) to 1e3, or anything above.
  const ld ratio = in.below(8) == 0 ? L(positive<T>(in, 0, 12)) : 1 + in.log_uniform(-9, 3);
  p.unloading_stiffness = to<T>(L(p.loading_stiffness) * ratio);
  p.adhesion = nonnegative<T>(in, -6, 4);
  p.damping = damping_rate<T>(in, p.loading_stiffness);
  const cohesive::parameter_check c = Law::check(p);
  if (in.flag()) return construct<Law>(c, [&] { return Law(p); });
  return construct<Law>(
      c, [&] { return Law(p.loading_stiffness, p.unloading_stiffness, p.adhesion, p.damping); });
}

}  // namespace fuzz
