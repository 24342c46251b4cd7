// A program outside the library, as a host DEM code would be: it includes the public headers
// only (the installed ones in the find_package consumer), builds each normal law from the
// public names of docs/concepts.md (the `params` aggregate, the field-order constructor,
// `from_quality_factor`), and checks the closed forms against values computed here,
// independently, from the formulas of docs/models.md. Exits 1 with a message per failure.
//
// Shared by the consumer projects find_package/, add_subdirectory/ and fetch_content/.
#include <cohesive/dmt_hertz.hpp>
#include <cohesive/dmt_hooke_hysteretic.hpp>
#include <cohesive/jkr_hooke.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace {

int checks = 0;
int failures = 0;

template <class S> const char* type_name();
template <> const char* type_name<float>() { return "float"; }
template <> const char* type_name<double>() { return "double"; }

void check(bool ok, const char* law, const char* type, const char* what) {
  ++checks;
  if (ok) return;
  ++failures;
  std::fprintf(stderr, "FAIL %s<%s>: %s\n", law, type, what);
}

/// |got − expected| ≤ ulps · ε · scale, with scale the magnitude of the terms that cancel.
template <class S>
void check_close(const char* law, const char* what, S got, S expected, S scale, int ulps) {
  ++checks;
  const S tolerance = static_cast<S>(ulps) * std::numeric_limits<S>::epsilon() * scale;
  if (std::fabs(got - expected) <= tolerance) return;
  ++failures;
  std::fprintf(stderr, "FAIL %s<%s>: %s: got %.17Lg, expected %.17Lg (tolerance %.3Lg)\n", law,
               type_name<S>(), what, static_cast<long double>(got),
               static_cast<long double>(expected), static_cast<long double>(tolerance));
}

/// Building Law from `args...` must throw cohesive::invalid_parameter, a std::invalid_argument
/// whose message names `field`.
template <class Law, class... Args>
void check_rejects(const char* law, const char* field, Args... args) {
  using S = typename Law::scalar_type;
  ++checks;
  try {
    const Law rejected(args...);
    (void)rejected;
    ++failures;
    std::fprintf(stderr, "FAIL %s<%s>: a bad %s was accepted\n", law, type_name<S>(), field);
  } catch (const cohesive::invalid_parameter& e) {
    const std::invalid_argument& base = e;  // the contract: derived from std::invalid_argument
    if (std::strstr(base.what(), field) == nullptr) {
      ++failures;
      std::fprintf(stderr, "FAIL %s<%s>: message \"%s\" does not name %s\n", law, type_name<S>(),
                   base.what(), field);
    }
  } catch (...) {
    ++failures;
    std::fprintf(stderr, "FAIL %s<%s>: a bad %s threw something else\n", law, type_name<S>(),
                 field);
  }
}

template <class Law>
void check_history_type(const char* law) {
  using H = typename Law::history_type;
  check(std::is_trivially_copyable<H>::value, law, type_name<typename Law::scalar_type>(),
        "history_type is trivially copyable");
}

/// One parameter set, in the units of a scene with m = 1 (so m_eff = 1/2).
template <class S>
struct scene {
  S stiffness;   // k_n
  S adhesion;    // N_c
  S quality;     // Q
  S mass;        // m, one particle
};

template <class S>
const scene<S> scenes[] = {
    {S(2e5), S(100), S(0.94), S(1)},      // SI Fig. S6 (k_n/(mg/d), N_c/(mg), Q)
    {S(1e6), S(25), S(9.5), S(1)},        // SI Fig. S5, lower end
    {S(1e-3), S(1e-6), S(22), S(1e-4)},   // small numbers
    {S(1e9), S(1e3), S(3), S(50)},        // large numbers
};

// ---- Hookean-JKR ---------------------------------------------------------------------------
template <class S>
void check_jkr_hooke(const scene<S>& sc) {
  using law_t = cohesive::jkr_hooke<S>;
  const char* name = "jkr_hooke";
  const S k = sc.stiffness, nc = sc.adhesion, m = sc.mass, q = sc.quality, meff = m / S(2);
  const S damping = std::sqrt(k / m) / q;  // Q = sqrt(k_n/m)/γ_n

  const typename law_t::params p{k, nc, damping};
  const law_t from_params(p);
  const law_t from_fields(k, nc, damping);
  const law_t from_q = law_t::from_quality_factor(k, nc, q, m);
  const law_t undamped(k, nc);
  check_history_type<law_t>(name);

  const S d_eq = S(4) * nc / k;
  for (const law_t* law : {&from_params, &from_fields, &from_q, &undamped}) {
    check_close(name, "equilibrium_overlap = 4 N_c/k_n", law->equilibrium_overlap(), d_eq, d_eq, 4);
    check_close(name, "pull_off_force = N_c", law->pull_off_force(), nc, nc, 1);
    check_close(name, "elastic_force(δ_eq) = 0", law->elastic_force(law->equilibrium_overlap()),
                S(0), k * d_eq, 16);
    check_close(name, "elastic_force(N_c/k_n) = -N_c", law->elastic_force(nc / k), -nc, nc, 16);
    // N_c is the largest tension: no overlap pulls harder.
    S least = S(0);
    for (int i = 1; i <= 400; ++i) {
      const S d = d_eq * static_cast<S>(i) / S(200);
      const S n = law->elastic_force(d);
      least = n < least ? n : least;
    }
    check(least >= -nc * (S(1) + S(16) * std::numeric_limits<S>::epsilon()), name,
          type_name<S>(), "no tension beyond N_c");
    check(law->force(S(0), S(1), meff) == S(0) && law->force(-d_eq, S(-1), meff) == S(0) &&
              law->elastic_force(S(0)) == S(0) && law->elastic_force(-d_eq) == S(0),
          name, type_name<S>(), "force(δ <= 0) = 0");
  }
  check_close(name, "quality_factor(m) of the params law", from_params.quality_factor(m), q, q, 8);
  check_close(name, "quality_factor(m) of from_quality_factor", from_q.quality_factor(m), q, q, 8);
  check(std::isinf(undamped.quality_factor(m)), name, type_name<S>(), "Q = inf without damping");

  // The full force, N = k_n δ − sqrt(4 N_c k_n δ) + m_eff γ_n δ̇, at a few states.
  const S v0 = std::sqrt(k / m) * d_eq;
  const S overlaps[] = {S(0.01) * d_eq, S(0.25) * d_eq, d_eq, S(3.5) * d_eq};
  const S rates[] = {S(0), S(0.7) * v0, S(-1.3) * v0};
  for (S d : overlaps) {
    for (S v : rates) {
      const S spring = k * d, attraction = std::sqrt(S(4) * nc * k * d), dashpot = meff * damping * v;
      const S expected = spring - attraction + dashpot;
      const S scale = spring + attraction + std::fabs(dashpot);
      typename law_t::history_type h{};
      check_close(name, "force(δ, δ̇, m_eff)", from_params.force(d, v, meff), expected, scale, 32);
      check_close(name, "force(δ, δ̇, m_eff, h)", from_fields.force(d, v, meff, h), expected, scale,
                  32);
      check_close(name, "from_quality_factor force", from_q.force(d, v, meff), expected, scale, 64);
    }
  }

  check_rejects<law_t>(name, "stiffness", S(-1), nc, damping);
  check_rejects<law_t>(name, "stiffness", S(0), nc, damping);
  check_rejects<law_t>(name, "stiffness", std::numeric_limits<S>::quiet_NaN(), nc, damping);
  check_rejects<law_t>(name, "adhesion", k, -nc, damping);
  check_rejects<law_t>(name, "damping", k, nc, -damping);
  check_rejects<law_t>(name, "adhesion", typename law_t::params{k, std::numeric_limits<S>::infinity(), S(0)});
}

// ---- Hertzian-DMT --------------------------------------------------------------------------
template <class S>
void check_dmt_hertz(const scene<S>& sc) {
  using law_t = cohesive::dmt_hertz<S>;
  const char* name = "dmt_hertz";
  // The scene's k_n read in force/length^{3/2}.
  const S k = sc.stiffness, nc = sc.adhesion, m = sc.mass, q = sc.quality, meff = m / S(2);
  // Q = sqrt(3) k_n^{2/3} / (γ_n m^{1/2} N_c^{1/6})  (SI 1)
  const S damping = std::sqrt(S(3)) * std::pow(k, S(2) / S(3)) /
                    (q * std::sqrt(m) * std::pow(nc, S(1) / S(6)));

  const law_t from_params(typename law_t::params{k, nc, damping});
  const law_t from_fields(k, nc, damping);
  const law_t from_q = law_t::from_quality_factor(k, nc, q, m);
  const law_t undamped(k, nc);
  check_history_type<law_t>(name);

  const S d_eq = std::pow(nc / k, S(2) / S(3));
  for (const law_t* law : {&from_params, &from_fields, &from_q, &undamped}) {
    check_close(name, "equilibrium_overlap = (N_c/k_n)^(2/3)", law->equilibrium_overlap(), d_eq,
                d_eq, 8);
    check_close(name, "pull_off_force = N_c", law->pull_off_force(), nc, nc, 1);
    check_close(name, "elastic_force(δ_eq) = 0", law->elastic_force(law->equilibrium_overlap()),
                S(0), nc, 32);
    const S tiny = d_eq * S(1e-6);
    check_close(name, "elastic_force(0+) -> -N_c", law->elastic_force(tiny),
                k * tiny * std::sqrt(tiny) - nc, nc, 8);
    check(law->elastic_force(tiny) >= -nc, name, type_name<S>(), "no tension beyond N_c");
    check(law->force(S(0), S(1), meff) == S(0) && law->force(-d_eq, S(-1), meff) == S(0) &&
              law->elastic_force(S(0)) == S(0) && law->elastic_force(-d_eq) == S(0),
          name, type_name<S>(), "force(δ <= 0) = 0");
  }
  check_close(name, "quality_factor(m) of the params law", from_params.quality_factor(m), q, q, 16);
  check_close(name, "quality_factor(m) of from_quality_factor", from_q.quality_factor(m), q, q, 16);
  check(std::isinf(undamped.quality_factor(m)), name, type_name<S>(), "Q = inf without damping");

  // N = k_n δ^{3/2} − N_c + m_eff γ_n sqrt(δ) δ̇  (SI Eq. 1)
  const S v0 = std::sqrt(k / m) * std::pow(nc / k, S(1) / S(6)) * d_eq;
  const S overlaps[] = {S(0.01) * d_eq, S(0.5) * d_eq, d_eq, S(4) * d_eq};
  const S rates[] = {S(0), S(0.4) * v0, S(-2) * v0};
  for (S d : overlaps) {
    for (S v : rates) {
      const S spring = k * std::pow(d, S(1.5)), dashpot = meff * damping * std::sqrt(d) * v;
      const S expected = spring - nc + dashpot;
      const S scale = spring + nc + std::fabs(dashpot);
      typename law_t::history_type h{};
      check_close(name, "force(δ, δ̇, m_eff)", from_params.force(d, v, meff), expected, scale, 32);
      check_close(name, "force(δ, δ̇, m_eff, h)", from_fields.force(d, v, meff, h), expected, scale,
                  32);
      check_close(name, "from_quality_factor force", from_q.force(d, v, meff), expected, scale, 64);
    }
  }

  check_rejects<law_t>(name, "stiffness", S(-1), nc, damping);
  check_rejects<law_t>(name, "stiffness", std::numeric_limits<S>::infinity(), nc, damping);
  check_rejects<law_t>(name, "adhesion", k, std::numeric_limits<S>::quiet_NaN(), damping);
  check_rejects<law_t>(name, "damping", k, nc, -damping);
}

// ---- hysteretic Hookean-DMT ----------------------------------------------------------------
template <class S>
void check_dmt_hooke_hysteretic(const scene<S>& sc) {
  using law_t = cohesive::dmt_hooke_hysteretic<S>;
  using history = typename law_t::history_type;
  const char* name = "dmt_hooke_hysteretic";
  const S k = sc.stiffness, kp = S(2) * sc.stiffness, nc = sc.adhesion, m = sc.mass,
          q = sc.quality, meff = m / S(2);
  const S damping = std::sqrt(k / m) / q;  // Q = sqrt(k_n/m)/γ_n, as for the Hookean-JKR law

  const law_t from_params(typename law_t::params{k, kp, nc, damping});
  const law_t from_fields(k, kp, nc, damping);
  const law_t from_q = law_t::from_quality_factor(k, kp, nc, q, m);
  const law_t undamped(k, kp, nc);
  check_history_type<law_t>(name);

  const S corner = nc / (kp - k);  // point C: δ_max beyond which the pull-off force is N_c
  for (const law_t* law : {&from_params, &from_fields, &from_q, &undamped}) {
    check_close(name, "equilibrium_overlap = N_c/k_n", law->equilibrium_overlap(), nc / k, nc / k,
                2);
    check_close(name, "pull_off_force = N_c", law->pull_off_force(), nc, nc, 1);
    for (S ratio : {S(0.1), S(0.5), S(1), S(2), S(30)}) {
      const S d_max = ratio * corner;
      const S expected = std::fmin((kp - k) * d_max, nc);
      check_close(name, "pull_off_force(δ_max) = min((k'_n - k_n) δ_max, N_c)",
                  law->pull_off_force(d_max), expected, nc, 8);
    }
  }
  check_close(name, "quality_factor(m) of the params law", from_params.quality_factor(m), q, q, 8);
  check_close(name, "quality_factor(m) of from_quality_factor", from_q.quality_factor(m), q, q, 8);
  check(std::isinf(undamped.quality_factor(m)), name, type_name<S>(), "Q = inf without damping");

  // Deep loading, then unloading to rest on the adhesive line (SI 2: A B C D E F G).
  {
    const law_t& law = undamped;
    history h{};
    const S d_max = S(3) * nc * kp / (k * (kp - k));  // beyond the depth that reaches G
    const int steps = 64;
    for (int i = 1; i <= steps; ++i) {  // loading line, N = k_n δ
      const S d = d_max * static_cast<S>(i) / static_cast<S>(steps);
      check_close(name, "loading line k_n δ", law.force(d, S(0), meff, h), k * d, k * d, 8);
    }
    const S d0 = (S(1) - k / kp) * d_max;  // where the unloading line crosses N = 0
    const S d_eq = law.equilibrium_overlap();
    history at_rest{};
    for (int i = steps - 1; i >= 1; --i) {  // unloading line, then the adhesive line
      const S d = d_max * static_cast<S>(i) / static_cast<S>(steps);
      const S next = d_max * static_cast<S>(i - 1) / static_cast<S>(steps);
      const S expected = std::fmax(kp * (d - d0), k * d - nc);
      const history before = h;
      const S elastic = law.elastic_force(d, h);
      check(std::memcmp(&before, &h, sizeof h) == 0, name, type_name<S>(),
            "elastic_force leaves the history alone");
      check_close(name, "unloading then adhesive line", law.force(d, S(0), meff, h), expected,
                  k * d_max, 32);
      check_close(name, "elastic_force on the path", elastic, expected, k * d_max, 32);
      if (d >= d_eq && next < d_eq) {  // unload on to δ_eq = N_c/k_n, on the adhesive line
        at_rest = h;
        (void)law.force(d_eq, S(0), meff, at_rest);
      }
    }
    // At δ_eq the pair is at rest.
    check_close(name, "elastic_force(δ_eq, h) = 0 after deep loading",
                law.elastic_force(d_eq, at_rest), S(0), nc, 32);
    // δ <= 0: no force, history erased (the next touch starts on the loading line).
    history lost = h;
    check(law.force(S(0), S(-1), meff, lost) == S(0), name, type_name<S>(), "force(0) = 0");
    const S probe = S(0.5) * nc / k;
    check_close(name, "fresh contact after δ = 0", law.elastic_force(probe, lost), k * probe,
                k * probe, 4);
    lost = h;
    check(law.force(-d_max, S(-1), meff, lost) == S(0), name, type_name<S>(), "force(-δ) = 0");
    check_close(name, "fresh contact after δ < 0", law.elastic_force(probe, lost), k * probe,
                k * probe, 4);
    check(law.elastic_force(S(0), h) == S(0) && law.elastic_force(-d_max, h) == S(0), name,
          type_name<S>(), "elastic_force(δ <= 0) = 0");
  }

  // Shallow loading (below C): the tension on leaving is (k'_n − k_n) δ_max, not N_c.
  {
    const law_t& law = undamped;
    history h{};
    const S d_max = S(0.3) * corner;
    for (int i = 1; i <= 16; ++i)
      (void)law.force(d_max * static_cast<S>(i) / S(16), S(0), meff, h);
    const S last = d_max * S(1e-3);
    S n = S(0);
    for (int i = 15; i >= 0; --i) {
      const S d = i == 0 ? last : d_max * static_cast<S>(i) / S(16);
      n = law.force(d, S(0), meff, h);
    }
    const S expected = kp * (last - (S(1) - k / kp) * d_max);
    check_close(name, "unloading line near δ = 0", n, expected, kp * d_max, 32);
    check_close(name, "tension at δ -> 0+ is pull_off_force(δ_max)", kp * last - n,
                law.pull_off_force(d_max), nc, 32);
  }

  // Damping on top of the elastic part: m_eff γ_n δ̇.
  {
    const S d = S(0.7) * corner, v = S(0.2) * std::sqrt(k / m) * corner;
    history h1{}, h2{};
    const S damped = from_params.force(d, v, meff, h1);
    const S elastic = undamped.force(d, v, meff, h2);
    check_close(name, "viscous part m_eff γ_n δ̇", damped - elastic, meff * damping * v,
                std::fabs(elastic) + meff * damping * std::fabs(v), 16);
    check(std::memcmp(&h1, &h2, sizeof h1) == 0, name, type_name<S>(),
          "damping does not change the branch");
  }

  check_rejects<law_t>(name, "loading_stiffness", S(0), kp, nc, damping);
  check_rejects<law_t>(name, "unloading_stiffness", k, k, nc, damping);         // k'_n = k_n
  check_rejects<law_t>(name, "unloading_stiffness", k, S(0.5) * k, nc, damping);  // k'_n < k_n
  check_rejects<law_t>(name, "adhesion", k, kp, -nc, damping);
  check_rejects<law_t>(name, "damping", k, kp, nc, std::numeric_limits<S>::quiet_NaN());
}

template <class S>
void check_all() {
  for (const scene<S>& sc : scenes<S>) {
    check_jkr_hooke(sc);
    check_dmt_hertz(sc);
    check_dmt_hooke_hysteretic(sc);
  }
}

}  // namespace

int main() {
  check_all<double>();
  check_all<float>();
  std::printf("consumer: %d checks, %d failed (cohesive %s)\n", checks, failures,
              COHESIVE_VERSION_STRING);
  return failures == 0 ? 0 : 1;
}
