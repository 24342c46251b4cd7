// adapters/lammps/pair_cohesive.hpp: the library's contact laws as LAMMPS pair styles.
//
// pair_cohesive<Law> is one LAMMPS pair style for the composition
// cohesive::contact<Normal, cohesive::cundall_strack<double, 3>, Rolling, Twisting>
// (contact.hpp), Rolling and Twisting the parts pair_coeff's `rolling` and `twisting` keywords
// name (no_part, rolling_sds, twisting_sds, twisting_marshall; one choice for every type pair of
// the style, which fixes the width of the contact histories; compute() dispatches once per
// call, with_parts, to the loop compiled for it): make_geometry
// (geometry.hpp) from LAMMPS's x, v, omega, radius and rmass, then the library's evaluate; the
// force on i is the result's force, on j its opposite, the torques are torque_i and torque_j.
// `Law` supplies the style name, the normal-law parameters read by pair_coeff, their mixing, the
// material of a type pair and the normal law of one contact from its own R_eff (laws.hpp): one
// atom type may hold a whole size distribution. The user-facing page is docs/lammps.md.
//
// Conventions kept from LAMMPS pair granular: while LAMMPS computes the set-up forces of a run
// (update->setupflag) the force comes from the stored history, which is neither advanced (the
// library's parts are evaluated with dt = 0) nor stored, so that a run of N steps advances it N
// times and a run split in two, or continued from a restart file, starts from the same spring;
// `compute pair` reads the contact count (pvector[0]); the pair energy is the elastic energy,
// −(separation work of the normal law, from δ to 0) + ½ k_t |ξ|² (not tallied by LAMMPS's
// granular styles, which report 0); a grain of a `fix freeze` group has an infinite mass (m_eff
// is the moving partner's), a grain of a rigid body the body's mass; the coefficients go into
// restart files.
// Restrictions (checked): atom_style sphere, `comm_modify vel yes`, atom IDs; `newton on` and
// `off` both work (the history across ranks: contact_history_fix.hpp); a sub-style of
// pair_style hybrid too.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "cohesive/contact.hpp"
#include "cohesive/errors.hpp"
#include "cohesive/tangential.hpp"
#include "contact_history_fix.hpp"
#include "grain_masses.hpp"
#include "lammps_headers.hpp"
#include "laws.hpp"
#include "pair_kernels.hpp"

/// Inlines everything a function calls into it (GCC, Clang): the scalar loop, so that the
/// contact's evaluation is one straight body per pair, as the library's kernels expect.
#if defined(__GNUC__) || defined(__clang__)
#  define COHESIVE_LAMMPS_FLATTEN __attribute__((flatten))
#else
#  define COHESIVE_LAMMPS_FLATTEN
#endif

namespace cohesive_lammps {

/// Tangential parameters of one type pair, as `tangential kt gamma_t mu` in pair_coeff.
struct tangential_coefficients {
  double stiffness = 0.0;  ///< k_t [force/length]
  double damping = 0.0;    ///< γ_t [1/time]: dashpot m_eff γ_t v_t (gran/hooke/history's gamma_t)
  double friction = 0.0;   ///< μ
  cohesive::coulomb_limit limit = cohesive::coulomb_limit::thornton;
};

/// Rolling parameters of one type pair, as `rolling sds k_r gamma_r mu_r` in pair_coeff
/// (rolling.hpp: k_r force/length, γ_r force·time/length, μ_r dimensionless).
struct rolling_coefficients {
  rolling_model model = rolling_model::none;
  double stiffness = 0.0, damping = 0.0, friction = 0.0;
};

/// Twisting parameters of one type pair, as `twisting sds k_tw gamma_tw mu_tw` (twisting.hpp:
/// torque/rad, torque·time, length) or `twisting marshall` (from the tangential ones).
struct twisting_coefficients {
  twisting_model model = twisting_model::none;
  double stiffness = 0.0, damping = 0.0, friction = 0.0;
};

/// The rolling and twisting models every type pair of a pair style names (one set per style:
/// they fix the width of the contact histories).
struct part_models {
  rolling_model rolling = rolling_model::none;
  twisting_model twisting = twisting_model::none;
  bool operator==(const part_models& o) const noexcept {
    return rolling == o.rolling && twisting == o.twisting;
  }
  bool operator!=(const part_models& o) const noexcept { return !(*this == o); }
  bool plain() const noexcept { return *this == part_models{}; }
};

/// A type as a value, for the generic lambdas of pair_cohesive::with_parts.
template <class T>
struct type_tag {
  using type = T;
};

/// Geometric mean, LAMMPS's default mixing of granular coefficients (pair_granular mix_geom).
inline double geometric_mean(double a, double b) { return std::sqrt(a * b); }

template <class Law>
class pair_cohesive : public LAMMPS_NS::Pair {
 public:
  using normal_type = typename contact_of<Law>::normal_type;
  using tangential_type = typename contact_of<Law>::tangential_type;
  using contact_type = typename contact_of<Law>::contact_type;
  using history_type = typename contact_of<Law>::history_type;
  static constexpr int history_width = contact_of<Law>::history_width;

  /// The widest history a contact of this law can have (rolling and twisting both named).
  static constexpr int widest_history =
      contact_of<Law, cohesive::rolling_sds<double, 3>, cohesive::twisting_sds<double>>::history_width;

  struct coefficients {
    std::array<double, Law::normal_count> normal{};
    tangential_coefficients tangential{};
    rolling_coefficients rolling{};
    twisting_coefficients twisting{};
    part_models parts() const noexcept { return {rolling.model, twisting.model}; }
  };

  /// What a type pair's coefficients make, validated once at init_one: the material of the
  /// normal law (each contact's law follows from it and the contact's R_eff), the tangential
  /// part and the rolling and twisting parts pair_coeff names.
  struct pair_model {
    typename Law::material normal;
    tangential_type tangential;
    std::optional<cohesive::rolling_sds<double, 3>> rolling;
    std::optional<cohesive::twisting_sds<double>> twisting_sds;
    std::optional<cohesive::twisting_marshall<double>> twisting_marshall;

    /// The contact of two grains of radii R_i, R_j and effective radius R_eff, with the parts
    /// Rolling and Twisting (noexcept, unchecked: each part was validated with the model).
    template <class Rolling = cohesive::no_part, class Twisting = cohesive::no_part>
    typename contact_of<Law, Rolling, Twisting>::contact_type at(
        double radius_i, double radius_j, double effective_radius) const noexcept {
      return typename contact_of<Law, Rolling, Twisting>::contact_type(
          law_between<Law>(normal, radius_i, radius_j, effective_radius), tangential,
          part<Rolling>(), part<Twisting>());
    }

   private:
    template <class Part>
    Part part() const noexcept {
      if constexpr (std::is_same<Part, cohesive::rolling_sds<double, 3>>::value) return *rolling;
      else if constexpr (std::is_same<Part, cohesive::twisting_sds<double>>::value) return *twisting_sds;
      else if constexpr (std::is_same<Part, cohesive::twisting_marshall<double>>::value)
        return *twisting_marshall;
      else return Part{};
    }
  };

  static LAMMPS_NS::Pair* creator(LAMMPS_NS::LAMMPS* host) { return new pair_cohesive(host); }

  explicit pair_cohesive(LAMMPS_NS::LAMMPS* host) : LAMMPS_NS::Pair(host) {
    single_enable = 0;
    restartinfo = 1;  // the coefficients travel in restart files (write_restart below)
    no_virial_fdotr_compute = 1;
    nextra = 1;
    comm_forward = 1;  // the rigid-body masses of ghosts (fix rigid)
    pvector = new double[1];
    pvector[0] = 0.0;
  }

  ~pair_cohesive() override {
    release_prepared();
    delete[] pvector;
    if (modify->find_fix(history_fix_id) >= 0) modify->delete_fix(history_fix_id);
    if (allocated) {
      memory->destroy(setflag);
      memory->destroy(cutsq);
    }
  }

  void settings(int narg, char** /*arg*/) override {
    if (narg != 0) fail(std::string("Illegal pair_style ") + Law::name + ": it takes no arguments");
    // The history fix is created here, with the pair style, so that it comes before the fixes
    // that insert atoms in pre_exchange (fix pour, fix deposit; contact_history_fix.hpp).
    create_history();
  }

  /// pair_coeff I J <normal parameters> tangential kt gamma_t mu [limit thornton|repulsive|net]
  void coeff(int narg, char** arg) override {
    if (!allocated) allocate();
    int ilo = 0, ihi = 0, jlo = 0, jhi = 0;
    LAMMPS_NS::utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
    LAMMPS_NS::utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
    const coefficients c = parse_coefficients(narg - 2, arg + 2);
    int count = 0;
    for (int i = ilo; i <= ihi; ++i)
      for (int j = std::max(jlo, i); j <= jhi; ++j) {
        coefficients_[index(i, j)] = c;
        coefficients_[index(j, i)] = c;
        setflag[i][j] = 1;
        ++count;
      }
    if (count == 0) fail(std::string("Incorrect args for pair coefficients"));
  }

  void init_style() override {
    if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
      fail(std::string("pair ") + Law::name + " needs atom_style sphere");
    if (!comm->ghost_velocity)
      fail(std::string("pair ") + Law::name + " needs ghost velocities: comm_modify vel yes");
    neighbor->request(this, instance_me);
    measure_radii();
    parts_ = common_parts();
    attach_history();
    prepare_batch();
    // Frozen grains are infinitely heavy, a rigid body's grains have its mass (grain_masses.hpp).
    frozen_groupbit_ = frozen_groupbit(modify);
    rigid_ = rigid_bodies(modify);
    masses_stale_ = true;
  }

  double init_one(int i, int j) override {
    if (!setflag[i][j]) {
      if (!setflag[i][i] || !setflag[j][j])
        fail(std::string("pair ") + Law::name + ": coefficients of types " + std::to_string(i) +
             " and " + std::to_string(j) + " can be mixed only when both self pairs are set");
      coefficients_[index(i, j)] = mix(coefficients_[index(i, i)], coefficients_[index(j, j)]);
      coefficients_[index(j, i)] = coefficients_[index(i, j)];
    }
    const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
    try {
      const pair_model m = make_model(coefficients_[index(i, j)]);
      models_[index(i, j)] = m;
      models_[index(j, i)] = m;
    } catch (const cohesive::invalid_parameter& e) {
      fail(std::string("pair ") + Law::name + ": " + e.what());
    }
    // The largest radii of the two types, and how far beyond contact the law acts (at the
    // R_eff of the largest radii).
    const double r_eff = cohesive::effective_radius(radius_max_[ui], radius_max_[uj]);
    range_[index(i, j)] = range_[index(j, i)] =
        r_eff > 0.0 ? cohesive::interaction_range(
                         models_[index(i, j)]->at(radius_max_[ui], radius_max_[uj], r_eff).normal()) : 0.0;
    prepare_kernel(i, j);
    return radius_max_[ui] + radius_max_[uj] + range_[index(i, j)];
  }

  void compute(int eflag, int vflag) override {
    ev_init(eflag, vflag);
    if (history_->aligned_with() != neighbor->lastcall)
      fail(std::string("pair ") + Law::name + ": the neighbour list was rebuilt without fix " +
           "cohesive/history's post_neighbor (minimize is not supported)");
    const bool advance_history = update->setupflag == 0;
    const double dt = advance_history ? update->dt : 0.0;
    measure_masses();
    // The batch kernels take the steps that advance the histories and tally nothing (the
    // energy, the virial and the contact count come from the scalar loop on the steps that ask
    // for them: `compute pair` reads the count on those steps only).
    if (batch_ready() && advance_history && evflag == 0) {
      compute_batch(dt);
      return;
    }
    with_parts([&](auto rolling, auto twisting) {
      pvector[0] = scalar_loop<typename decltype(rolling)::type, typename decltype(twisting)::type>(
          dt, advance_history);
    });
  }

  /// The coefficients of every type pair set by pair_coeff, as given (mixed pairs are mixed
  /// again at init_one), into a restart file: `read_restart` then needs no pair_style or
  /// pair_coeff. The bytes of `coefficients` (doubles and an enum): a restart file is read by
  /// the build that wrote it.
  void write_restart(FILE* fp) override {
    for (int i = 1; i <= atom->ntypes; ++i)
      for (int j = i; j <= atom->ntypes; ++j) {
        std::fwrite(&setflag[i][j], sizeof(int), 1, fp);
        if (setflag[i][j]) std::fwrite(&coefficients_[index(i, j)], sizeof(coefficients), 1, fp);
      }
  }
  void read_restart(FILE* fp) override {
    allocate();
    const bool reader = comm->me == 0;
    for (int i = 1; i <= atom->ntypes; ++i)
      for (int j = i; j <= atom->ntypes; ++j) {
        if (reader) LAMMPS_NS::utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
        MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
        if (!setflag[i][j]) continue;
        coefficients& c = coefficients_[index(i, j)];
        if (reader) LAMMPS_NS::utils::sfread(FLERR, &c, sizeof(coefficients), 1, fp, nullptr, error);
        MPI_Bcast(&c, static_cast<int>(sizeof(coefficients)), MPI_BYTE, 0, world);
        coefficients_[index(j, i)] = c;
      }
  }

  double memory_usage() override {
    return LAMMPS_NS::Pair::memory_usage() +
           static_cast<double>(models_.size() * sizeof(std::optional<pair_model>) +
                               range_.size() * sizeof(double) +
                               coefficients_.size() * sizeof(coefficients));
  }

 private:
  static constexpr const char* history_fix_id = "COHESIVE_CONTACT_HISTORY";

  [[noreturn]] void fail(const std::string& message) { error->all(FLERR, message); }

  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(atom->ntypes + 1) +
           static_cast<std::size_t>(j);
  }

  void allocate() {
    allocated = 1;
    const int n = atom->ntypes;
    memory->create(setflag, n + 1, n + 1, "pair:setflag");
    memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) setflag[i][j] = 0;
    const auto slots = static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(n + 1);
    coefficients_.assign(slots, coefficients{});
    models_.assign(slots, std::nullopt);
    range_.assign(slots, 0.0);
  }

  double number(const char* text) { return LAMMPS_NS::utils::numeric(FLERR, text, false, lmp); }

  /// <normal parameters> tangential kt gamma_t mu, then, in any order and each at most once,
  /// rolling sds kr gamma_r mu_r | twisting sds ktw gamma_tw mu_tw | twisting marshall |
  /// damping <the law's model> | limit thornton|repulsive|net (pair_style granular's keywords).
  coefficients parse_coefficients(int narg, char** arg) {
    const std::string style = std::string("pair ") + Law::name;
    const std::string usage =
        std::string("pair_coeff I J ") + Law::usage +
        " tangential kt gamma_t mu [rolling sds kr gamma_r mu_r] [twisting sds ktw gamma_tw "
        "mu_tw | twisting marshall] [damping " + damping_model<Law> +
        "] [limit thornton|repulsive|net]";
    if (narg < Law::normal_count + 4) fail("Incorrect args for " + style + ": " + usage);
    coefficients c;
    for (int k = 0; k < Law::normal_count; ++k) c.normal[static_cast<std::size_t>(k)] = number(arg[k]);
    int k = Law::normal_count;
    if (std::strcmp(arg[k], "tangential") != 0) fail(style + ": expected 'tangential': " + usage);
    c.tangential.stiffness = number(arg[k + 1]);
    c.tangential.damping = number(arg[k + 2]);
    c.tangential.friction = number(arg[k + 3]);
    k += 4;
    std::vector<std::string> seen;
    const auto values = [&](int n) {  // n numbers after the keyword at k (and its model)
      if (k + n >= narg) fail(style + ": '" + arg[k] + "' needs more values: " + usage);
    };
    while (k < narg) {
      const std::string key = arg[k];
      if (std::find(seen.begin(), seen.end(), key) != seen.end())
        fail(style + ": '" + key + "' is given twice");
      seen.push_back(key);
      if (key == "limit") {
        values(1);
        const std::string rule = arg[k + 1];
        if (rule == "thornton") c.tangential.limit = cohesive::coulomb_limit::thornton;
        else if (rule == "repulsive") c.tangential.limit = cohesive::coulomb_limit::repulsive;
        else if (rule == "net") c.tangential.limit = cohesive::coulomb_limit::net;
        else fail(style + ": unknown limit '" + rule + "'");
        k += 2;
      } else if (key == "damping") {
        values(1);
        if (std::strcmp(arg[k + 1], damping_model<Law>) != 0)
          fail(style + ": damping '" + arg[k + 1] + "' is not offered: this law's dashpot is " +
               damping_model<Law> + ", one of its own parameters (docs/lammps.md)");
        k += 2;
      } else if (key == "rolling") {
        values(1);
        if (std::strcmp(arg[k + 1], "sds") != 0)
          fail(style + ": unknown rolling model '" + arg[k + 1] + "' (sds)");
        values(4);
        c.rolling = {rolling_model::sds, number(arg[k + 2]), number(arg[k + 3]), number(arg[k + 4])};
        k += 5;
      } else if (key == "twisting") {
        values(1);
        const std::string model = arg[k + 1];
        if (model == "marshall") {
          c.twisting = {twisting_model::marshall, 0.0, 0.0, 0.0};
          k += 2;
        } else if (model == "sds") {
          values(4);
          c.twisting = {twisting_model::sds, number(arg[k + 2]), number(arg[k + 3]), number(arg[k + 4])};
          k += 5;
        } else {
          fail(style + ": unknown twisting model '" + model + "' (sds, marshall)");
        }
      } else {
        fail(style + ": unknown keyword '" + key + "': " + usage);
      }
    }
    try {  // validate now, so that a bad pair_coeff line is reported where it is
      c.normal = Law::normalise(c.normal);
      (void)make_model(c);
    } catch (const cohesive::invalid_parameter& e) {
      fail(style + ": " + e.what());
    }
    return c;
  }

  coefficients mix(const coefficients& a, const coefficients& b) {
    if (a.tangential.limit != b.tangential.limit)
      fail("pair " + std::string(Law::name) + ": types with different Coulomb limits cannot be mixed");
    if (a.parts() != b.parts())
      fail("pair " + std::string(Law::name) + ": types with different rolling or twisting models cannot be mixed");
    coefficients c;
    c.normal = Law::mix(a.normal, b.normal);
    c.tangential.stiffness = geometric_mean(a.tangential.stiffness, b.tangential.stiffness);
    c.tangential.damping = geometric_mean(a.tangential.damping, b.tangential.damping);
    c.tangential.friction = geometric_mean(a.tangential.friction, b.tangential.friction);
    c.tangential.limit = a.tangential.limit;
    c.rolling = {a.rolling.model, geometric_mean(a.rolling.stiffness, b.rolling.stiffness),
                 geometric_mean(a.rolling.damping, b.rolling.damping),
                 geometric_mean(a.rolling.friction, b.rolling.friction)};
    c.twisting = {a.twisting.model, geometric_mean(a.twisting.stiffness, b.twisting.stiffness),
                  geometric_mean(a.twisting.damping, b.twisting.damping),
                  geometric_mean(a.twisting.friction, b.twisting.friction)};
    return c;
  }

  static tangential_type make_tangential(const tangential_coefficients& t) {
    return tangential_type(t.stiffness, t.damping, t.friction, t.limit);
  }

  /// Validates (throws cohesive::invalid_parameter naming the field).
  /// The rolling and twisting parts share the tangential part's Coulomb limit rule.
  static pair_model make_model(const coefficients& c) {
    pair_model m{Law::make_material(c.normal), make_tangential(c.tangential), {}, {}, {}};
    const cohesive::coulomb_limit limit = c.tangential.limit;
    if (c.rolling.model == rolling_model::sds)
      m.rolling.emplace(c.rolling.stiffness, c.rolling.damping, c.rolling.friction, limit);
    if (c.twisting.model == twisting_model::sds)
      m.twisting_sds.emplace(c.twisting.stiffness, c.twisting.damping, c.twisting.friction, limit);
    if (c.twisting.model == twisting_model::marshall) m.twisting_marshall.emplace(m.tangential);
    return m;
  }

  /// The rolling and twisting models of the type pairs given by pair_coeff, which must all be
  /// the same: they fix the contacts' history width (pair_style granular sizes its history by
  /// the widest pair; here one composition runs the whole list).
  part_models common_parts() {
    std::optional<part_models> common;
    for (int i = 1; i <= atom->ntypes; ++i)
      for (int j = i; j <= atom->ntypes; ++j) {
        if (!setflag[i][j]) continue;
        const part_models p = coefficients_[index(i, j)].parts();
        if (!common) common = p;
        else if (*common != p)
          fail("pair " + std::string(Law::name) + ": every pair_coeff must name the same rolling " +
               "and twisting models (types " + std::to_string(i) + " " + std::to_string(j) +
               " differ from the first pair given)");
      }
    return common.value_or(part_models{});
  }

  /// f(type_tag<Rolling>, type_tag<Twisting>) for the parts the style's pair_coeff named.
  template <class F>
  decltype(auto) with_parts(F&& f) const {
    const auto twisting = [&](auto rolling) -> decltype(auto) {
      switch (parts_.twisting) {
        case twisting_model::sds: return f(rolling, type_tag<cohesive::twisting_sds<double>>{});
        case twisting_model::marshall:
          return f(rolling, type_tag<cohesive::twisting_marshall<double>>{});
        case twisting_model::none: break;
      }
      return f(rolling, type_tag<cohesive::no_part>{});
    };
    if (parts_.rolling == rolling_model::sds)
      return twisting(type_tag<cohesive::rolling_sds<double, 3>>{});
    return twisting(type_tag<cohesive::no_part>{});
  }

  /// −(work to separate from δ to 0) + ½ k_t |ξ|² + the rolling and twisting springs' energy
  /// (½ k_r |ψ|², ½ k_tw φ²; twisting marshall reports none, twisting.hpp).
  template <class Contact>
  static double elastic_energy(const Contact& law, double overlap,
                               const typename Contact::history_type& h) {
    double energy = -law.normal().separation_work(overlap, h.normal()) +
                    law.tangential().stored_energy(h.tangential());
    if constexpr (!std::is_same<typename Contact::rolling_type, cohesive::no_part>::value)
      energy += law.rolling().stored_energy(h.rolling());
    if constexpr (!std::is_same<typename Contact::twisting_type, cohesive::no_part>::value)
      energy += law.twisting().stored_energy(h.twisting());
    return energy;
  }

  /// The largest radius of each type, over all ranks (for the cutoff): of the atoms present, and
  /// of those a `fix pour` or `fix deposit` can insert during the run, which each reports per
  /// type through extract("radius", type) (LAMMPS's PairGranular::init_style does the same:
  /// "include future FixPour and FixDeposit particles as dynamic").
  void measure_radii() {
    const int n = atom->ntypes;
    std::vector<double> largest(static_cast<std::size_t>(n + 1), 0.0);
    for (int i = 0; i < atom->nlocal; ++i) {
      const auto t = static_cast<std::size_t>(atom->type[i]);
      largest[t] = std::max(largest[t], atom->radius[i]);
    }
    for (int k = 0; k < modify->nfix; ++k) {
      LAMMPS_NS::Fix* inserting = modify->fix[k];
      if (!LAMMPS_NS::utils::strmatch(inserting->style, "^pour") &&
          !LAMMPS_NS::utils::strmatch(inserting->style, "^deposit"))
        continue;
      for (int t = 1; t <= n; ++t) {
        int dim = t;  // in: the type; out: the dimension of the data (0, a scalar)
        const auto* radius = static_cast<const double*>(inserting->extract("radius", dim));
        double& most = largest[static_cast<std::size_t>(t)];
        if (radius != nullptr && *radius > 0.0) most = std::max(most, *radius);
      }
    }
    radius_max_.assign(largest.size(), 0.0);
    MPI_Allreduce(largest.data(), radius_max_.data(), n + 1, MPI_DOUBLE, MPI_MAX, world);
  }

  /// Creates the fix that carries the contact histories, if there is none (with the width of
  /// the contact without rolling and twisting: init_style sets the width pair_coeff's parts
  /// need).
  void create_history() {
    if (modify->find_fix(history_fix_id) < 0)
      modify->add_fix(std::string(history_fix_id) + " all " + contact_history_fix::style_name +
                      " " + std::to_string(history_width));
  }

  /// Attaches the fix that carries the contact histories (created by settings, or by a restart
  /// file's pair style, which calls no settings), with the width of the parts named.
  void attach_history() {
    create_history();
    const int ifix = modify->find_fix(history_fix_id);
    history_ = dynamic_cast<contact_history_fix*>(modify->fix[ifix]);
    if (history_ == nullptr)
      fail(std::string("fix ") + history_fix_id + " is not this pair style's history");
    history_->attach(this, with_parts([](auto rolling, auto twisting) {
      return reversal_signs<typename decltype(rolling)::type, typename decltype(twisting)::type>();
    }));
  }

  /// −1 for the doubles of the tangential spring (ξ of (j, i) is −ξ of (i, j)), +1 otherwise:
  /// the rolling displacement ψ (R_eff (ω_i − ω_j) × n, rolling.hpp) and the twist angle φ
  /// ((ω_i − ω_j)·n) are the same for (j, i), both factors changing sign.
  template <class Rolling, class Twisting>
  static std::vector<double> reversal_signs() {
    using parts = contact_of<Law, Rolling, Twisting>;
    typename parts::history_type h{};
    std::vector<double> signs(static_cast<std::size_t>(parts::history_width), 1.0);
    const auto* base = reinterpret_cast<const unsigned char*>(&h);
    const auto* spring = reinterpret_cast<const unsigned char*>(&h.tangential().spring[0]);
    const auto first = static_cast<std::size_t>(spring - base) / sizeof(double);
    for (std::size_t k = 0; k < 3; ++k) signs[first + k] = -1.0;
    return signs;
  }

  /// Whether atoms i and j are beyond the law's reach (the radii plus its range beyond
  /// contact): a fresh contact next time. Within it, the law says whether it acts
  /// (normal_law.hpp).
  static bool out_of_reach(const double* x, const double* radius, double range, int i,
                           int j) noexcept {
    const std::size_t a = 3 * static_cast<std::size_t>(i), b = 3 * static_cast<std::size_t>(j);
    const double dx = x[a] - x[b], dy = x[a + 1] - x[b + 1], dz = x[a + 2] - x[b + 2];
    const double reach = radius[i] + radius[j] + range;
    return dx * dx + dy * dy + dz * dz >= reach * reach;
  }

  /// The scalar loop: every pair of the list, slot by slot (the history fix's flat copy of the
  /// list), with the parts Rolling and Twisting; returns the number of pairs on which the law
  /// acts.
  template <class Rolling, class Twisting>
  COHESIVE_LAMMPS_FLATTEN double scalar_loop(double dt, bool advance) {
    const double* x = atom->x[0];
    const double* radius = atom->radius;
    const int* type = atom->type;
    double contacts = 0.0;
    const int* first = history_->first();
    const int* second = history_->second();
    for (std::size_t slot = 0; slot < history_->slots(); ++slot) {
      const int i = first[slot], j = second[slot];
      if (out_of_reach(x, radius, range_[index(type[i], type[j])], i, j)) {
        history_->store<contact_of<Law, Rolling, Twisting>::history_width>(slot, fresh_.data());
        continue;
      }
      contacts += evaluate_pair<Rolling, Twisting>(i, j, slot, dt, advance);
    }
    return contacts;
  }

  /// One contact through the scalar make_geometry and contact::evaluate, its forces and
  /// torques added (to a ghost j with newton on, whose owner gets them by LAMMPS's reverse
  /// communication), tallied when LAMMPS asks; 1 if the law acts (½ for a ghost j with newton
  /// off, which both ranks count), 0 otherwise. At set-up (dt = 0, advance = false) the force
  /// comes from the stored history, neither advanced nor stored, as LAMMPS granular does
  /// (historyupdate).
  template <class Rolling = cohesive::no_part, class Twisting = cohesive::no_part>
  double evaluate_pair(int i, int j, std::size_t slot, double dt, bool advance) {
    using parts = contact_of<Law, Rolling, Twisting>;
    double** x = atom->x;
    double** f = atom->f;
    double** torque = atom->torque;
    const int nlocal = atom->nlocal;
    const bool newton = force->newton_pair != 0;
    const cohesive::contact_geometry<double, 3> g = cohesive::make_geometry<3>(
        x[i], x[j], atom->v[i], atom->v[j], atom->omega[i], atom->omega[j], atom->radius[i],
        atom->radius[j], mass_of(i), mass_of(j));
    // This pair's law, from its own R_eff (a size distribution within one type).
    const typename parts::contact_type law =
        models_[index(atom->type[i], atom->type[j])]->template at<Rolling, Twisting>(
            atom->radius[i], atom->radius[j], g.effective_radius);
    std::array<double, parts::history_width> values;
    history_->load<parts::history_width>(slot, values.data());
    typename parts::history_type h;
    std::memcpy(static_cast<void*>(&h), values.data(), sizeof(h));  // trivially copyable
    const bool acting = cohesive::engaged(law.normal(), g.overlap, h.normal());
    const cohesive::contact_result<double, 3> r = law.evaluate(g, dt, h);
    if (advance) {
      std::memcpy(values.data(), &h, sizeof(h));
      history_->store<parts::history_width>(slot, values.data());
    }
    for (int k = 0; k < 3; ++k) {
      f[i][k] += r.force[k];
      torque[i][k] += r.torque_i[k];
    }
    if (newton || j < nlocal) {
      for (int k = 0; k < 3; ++k) {
        f[j][k] -= r.force[k];
        torque[j][k] += r.torque_j[k];
      }
    }
    if (evflag) {
      const double energy = eflag_either ? elastic_energy(law, g.overlap, h) : 0.0;
      ev_tally_xyz(i, j, nlocal, force->newton_pair, energy, 0.0, r.force[0], r.force[1],
                   r.force[2], x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]);
    }
    return acting ? (newton || j < nlocal ? 1.0 : 0.5) : 0.0;
  }

  /// A grain of a `fix freeze` group does not move: against it, m_eff is the moving partner's
  /// mass (as LAMMPS's granular styles take it), i.e. the frozen grain's mass is infinite.
  double mass_of(int k) const noexcept {
    if ((atom->mask[k] & frozen_groupbit_) != 0) return HUGE_VAL;
    if (rigid_ != nullptr && rigid_mass_[static_cast<std::size_t>(k)] > 0.0)
      return rigid_mass_[static_cast<std::size_t>(k)];
    return atom->rmass[k];
  }

  /// Where some grains' masses are not their own (frozen grains, rigid bodies): each atom's
  /// mass in m_eff, owned and ghost, for the kernel. At every re-neighbouring (what it depends
  /// on changes only then) and at the first step after init (a run may start without one);
  /// both are the same on every rank, as the forward communication of rigid masses needs.
  void measure_masses() {
    const auto nall = static_cast<std::size_t>(atom->nlocal + atom->nghost);
    if (frozen_groupbit_ == 0 && rigid_ == nullptr) {
      masses_.clear();
      return;
    }
    if (neighbor->ago != 0 && !masses_stale_) return;
    masses_stale_ = false;
    if (rigid_ != nullptr) measure_rigid_masses();
    masses_.resize(nall);
    for (std::size_t k = 0; k < nall; ++k) masses_[k] = mass_of(static_cast<int>(k));
  }

  /// The mass of the rigid body of each owned atom (0 for an atom in none), sent to the ghosts,
  /// as LAMMPS's granular styles do (bodies do not change between re-neighbourings).
  void measure_rigid_masses() {
    int dim = 0;
    const auto* body = static_cast<const int*>(rigid_->extract("body", dim));
    const auto* body_mass = static_cast<const double*>(rigid_->extract("masstotal", dim));
    if (body == nullptr || body_mass == nullptr)
      fail(std::string("pair ") + Law::name + ": fix " + rigid_->style +
           " does not give its bodies' masses (extract body, masstotal)");
    rigid_mass_.assign(static_cast<std::size_t>(atom->nmax), 0.0);
    for (int k = 0; k < atom->nlocal; ++k)
      rigid_mass_[static_cast<std::size_t>(k)] = body[k] >= 0 ? body_mass[body[k]] : 0.0;
    comm->forward_comm_pair(this);
  }

 public:
  int pack_forward_comm(int n, int* atoms, double* buf, int /*pbc_flag*/, int* /*pbc*/) override {
    for (int k = 0; k < n; ++k) buf[k] = rigid_mass_[static_cast<std::size_t>(atoms[k])];
    return n;
  }
  void unpack_forward_comm(int n, int first, double* buf) override {
    for (int k = 0; k < n; ++k) rigid_mass_[static_cast<std::size_t>(first + k)] = buf[k];
  }

 private:

  /// compute() through the batch kernel. Where every atom (owned and ghost) is of one and the
  /// same type and has its radius (any radius, for a law that is the same at every radius), and
  /// most pairs of the list are within reach, the kernel takes the whole list, slot by slot, with the history fix's arrays in place: a pair
  /// beyond reach gets zero force and a fresh history from the law itself (it is not engaged).
  /// Otherwise the contacts of grains that have their type's radius (any, likewise) are gathered
  /// per type pair, with their histories, and every other contact goes through evaluate_pair.
  void compute_batch(double dt) {
    const double* x = atom->x[0];
    const double* radius = atom->radius;
    const int* type = atom->type;
    const int nall = atom->nlocal + atom->nghost;
    bool uniform = nall > 0;
    for (int k = 0; k < nall && uniform; ++k)
      uniform = type[k] == type[0] &&
                (radius_free || radius[k] == batch_radius_[static_cast<std::size_t>(type[k])]);
    if (uniform && prepared_at(type[0], type[0]) != nullptr && mostly_within_reach(x, radius)) {
      run_kernel(type[0], type[0], history_->slots(), history_->first(), history_->second(),
                 [&](int k) { return history_->field(k); }, dt);
      return;
    }
    for (batch_bucket& b : buckets_) b.clear();
    const int* first = history_->first();
    const int* second = history_->second();
    const auto takes = [&](int k) {
      return radius_free || radius[k] == batch_radius_[static_cast<std::size_t>(type[k])];
    };
    for (std::size_t slot = 0; slot < history_->slots(); ++slot) {
      const int i = first[slot], j = second[slot];
      const std::size_t pair_types = index(type[i], type[j]);
      if (out_of_reach(x, radius, range_[pair_types], i, j)) {
        history_->store<history_width>(slot, fresh_.data());
        continue;
      }
      if (prepared_at(type[i], type[j]) != nullptr && takes(i) && takes(j))
        buckets_[pair_types].add(i, j, slot, *history_);
      else
        (void)evaluate_pair(i, j, slot, dt, true);
    }
    for (int ti = 1; ti <= atom->ntypes; ++ti)
      for (int tj = 1; tj <= atom->ntypes; ++tj) {
        batch_bucket& b = buckets_[index(ti, tj)];
        const std::size_t n = b.first.size();
        if (n == 0) continue;
        run_kernel(ti, tj, n, b.first.data(), b.second.data(),
                   [&](int k) { return b.fields[static_cast<std::size_t>(k)].data(); }, dt);
        std::array<double, history_width> values;
        for (std::size_t p = 0; p < n; ++p) {
          for (std::size_t k = 0; k < history_width; ++k) values[k] = b.fields[k][p];
          history_->store<history_width>(b.slot[p], values.data());
        }
      }
  }

  /// Whether most pairs of the list (more than half) are within the law's reach, counted at the
  /// first step after each re-neighbouring: then the kernel takes the whole list, and the pairs
  /// beyond reach cost it less than sorting them out; otherwise (a loose packing, a gas, a
  /// large skin) the contacts are gathered first.
  bool mostly_within_reach(const double* x, const double* radius) {
    if (reach_counted_at_ != neighbor->lastcall) {
      reach_counted_at_ = neighbor->lastcall;
      const int* first = history_->first();
      const int* second = history_->second();
      const int* type = atom->type;
      std::size_t within = 0;
      for (std::size_t p = 0; p < history_->slots(); ++p)
        within += out_of_reach(x, radius, range_[index(type[first[p]], type[second[p]])],
                               first[p], second[p])
                      ? 0
                      : 1;
      mostly_within_reach_ = 2 * within > history_->slots();
    }
    return mostly_within_reach_;
  }

  /// The contacts of one type pair gathered for the batch kernel, with their history slots
  /// and their histories field by field.
  struct batch_bucket {
    std::vector<int> first, second;
    std::vector<std::size_t> slot;
    std::vector<double> fields[history_width];
    void clear() noexcept {
      first.clear();
      second.clear();
      slot.clear();
      for (std::vector<double>& field : fields) field.clear();
    }
    void add(int i, int j, std::size_t s, const contact_history_fix& history) {
      first.push_back(i);
      second.push_back(j);
      slot.push_back(s);
      std::array<double, history_width> values;
      history.load<history_width>(s, values.data());
      for (std::size_t k = 0; k < history_width; ++k) fields[k].push_back(values[k]);
    }
  };

  /// The batch kernel on n contacts of types (ti, tj): atoms first[p] and second[p], value k of
  /// the history of contact p at field(k)[p].
  template <class Fields>
  void run_kernel(int ti, int tj, std::size_t n, const int* first, const int* second,
                  const Fields& field, double dt) {
    // frozen grains: infinite; a rigid body's: the body's (measure_masses)
    const double* mass = masses_.empty() ? atom->rmass : masses_.data();
    cohesive_lammps_kernels::pair_batch batch{};
    batch.count = n;
    batch.first = first;
    batch.second = second;
    batch.position = atom->x[0];
    batch.velocity = atom->v[0];
    batch.angular_velocity = atom->omega[0];
    batch.radius = atom->radius;
    batch.mass = mass;
    batch.force = atom->f[0];
    batch.torque = atom->torque[0];
    batch.dt = dt;
    for (int k = 0; k < history_width; ++k) batch.history[k] = field(k);
    kernel_.run(prepared_at(ti, tj), batch);
  }

  /// The kernel of this CPU, and the radius of each type whose grains all have one (NaN for a
  /// type with a size distribution: for a law that depends on R* and is not built per contact,
  /// its contacts take the scalar loop). The type pairs' contacts are prepared at init_one.
  void prepare_batch() {
    release_prepared();
    const int n = atom->ntypes;
    const auto slots = static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(n + 1);
    buckets_.assign(slots, {});
    prepared_.assign(slots, nullptr);
    batch_radius_.assign(static_cast<std::size_t>(n + 1), std::nan(""));
    kernel_ = {};
    if (law_index >= std::tuple_size<all_laws>::value) return;
    const char* isa = nullptr;
    kernel_ = cohesive_lammps_kernels::batch_kernel(&isa);
    kernel_name_ = isa;
    std::vector<double> smallest(static_cast<std::size_t>(n + 1), HUGE_VAL), largest(smallest.size(), 0.0);
    for (int i = 0; i < atom->nlocal; ++i) {
      const auto t = static_cast<std::size_t>(atom->type[i]);
      smallest[t] = std::min(smallest[t], atom->radius[i]);
      largest[t] = std::max(largest[t], atom->radius[i]);
    }
    std::vector<double> low(smallest.size()), high(smallest.size());
    MPI_Allreduce(smallest.data(), low.data(), n + 1, MPI_DOUBLE, MPI_MIN, world);
    MPI_Allreduce(largest.data(), high.data(), n + 1, MPI_DOUBLE, MPI_MAX, world);
    for (std::size_t t = 1; t < low.size(); ++t)
      if (low[t] == high[t] && low[t] > 0.0) batch_radius_[t] = low[t];
  }

  /// The kernel's contact of type pair (i, j), from its (mixed) coefficients: once per run, at
  /// init_one, never in compute(); none where the law has no lane path or the pair's grains
  /// have no one radius it needs.
  void prepare_kernel(int i, int j) {
    const std::size_t at = index(std::min(i, j), std::max(i, j));
    if (prepared_.size() <= at || kernel_.prepare == nullptr) return;
    if (prepared_[at] != nullptr) kernel_.release(prepared_[at]);
    prepared_[at] = nullptr;
    const double ri = batch_radius_[static_cast<std::size_t>(i)];
    const double rj = batch_radius_[static_cast<std::size_t>(j)];
    if (!radius_free && !(ri > 0.0 && rj > 0.0)) return;
    if (!parts_.plain()) return;  // the kernels run the contact without rolling and twisting
    const coefficients& c = coefficients_[index(i, j)];
    cohesive_lammps_kernels::law_spec spec{};
    spec.law = law_index;
    spec.normal = c.normal.data();
    spec.tangential[0] = c.tangential.stiffness;
    spec.tangential[1] = c.tangential.damping;
    spec.tangential[2] = c.tangential.friction;
    spec.limit = static_cast<int>(c.tangential.limit);
    // (a law that is the same at every radius, or built per contact, takes any: its grains
    // may have a size distribution, and batch_radius_ then holds NaN)
    spec.radius_i = radius_free ? 1.0 : ri;
    spec.radius_j = radius_free ? 1.0 : rj;
    spec.per_radius = per_radius ? 1 : 0;
    prepared_[at] = kernel_.prepare(spec);
  }

  /// The kernel's contact of types (ti, tj), or nullptr.
  const void* prepared_at(int ti, int tj) const noexcept {
    return prepared_[index(std::min(ti, tj), std::max(ti, tj))];
  }

  /// Whether any type pair runs in the kernel (and, once, which kernel, on rank 0).
  bool batch_ready() {
    const bool ready = std::any_of(prepared_.begin(), prepared_.end(),
                                   [](const void* p) { return p != nullptr; });
    if (ready && comm->me == 0 && !reported_kernel_) {
      error->message(FLERR, std::string("pair ") + Law::name + ": batch kernel " + kernel_name_);
      reported_kernel_ = true;
    }
    return ready;
  }

  void release_prepared() noexcept {
    for (void*& p : prepared_)
      if (p != nullptr) {
        kernel_.release(p);
        p = nullptr;
      }
  }

  /// The position of Law in all_laws (its size if absent: no batch kernel).
  template <std::size_t I = 0>
  static constexpr std::size_t find_law() {
    if constexpr (I == std::tuple_size<all_laws>::value) {
      return I;
    } else if constexpr (std::is_same<std::tuple_element_t<I, all_laws>, Law>::value) {
      return I;
    } else {
      return find_law<I + 1>();
    }
  }
  static constexpr std::size_t law_index = find_law();
  /// Whether the batch kernel takes the contacts of every size: the law is the same at every
  /// radius (the Hookean laws), or the kernel builds it in lanes from each contact's R*
  /// (dmt_hertz: per_radius_lanes).
  static constexpr bool per_radius = per_radius_lanes<Law>;
  static constexpr bool radius_free = same_at_every_radius<Law>::value || per_radius;

  cohesive_lammps_kernels::kernel kernel_{};
  std::vector<void*> prepared_;  // per type pair (i <= j): the kernel's contact, or nullptr
  const char* kernel_name_ = "none";
  bool reported_kernel_ = false;
  std::vector<batch_bucket> buckets_;
  LAMMPS_NS::bigint reach_counted_at_ = -1;  // the list on which mostly_within_reach counted
  bool mostly_within_reach_ = false;
  std::vector<double> batch_radius_;
  std::vector<double> masses_;  // per atom: its mass in m_eff, where some are not their own
  bool masses_stale_ = true;    // (set at init_style)
  std::array<double, widest_history> fresh_{};  // a fresh contact's history: zeros
  part_models parts_{};  // the rolling and twisting models of every type pair (init_style)

  std::vector<coefficients> coefficients_;
  std::vector<std::optional<pair_model>> models_;
  std::vector<double> range_;  // per type pair: the law's range beyond contact
  std::vector<double> radius_max_;
  int frozen_groupbit_ = 0;  // the group of `fix freeze`, if any
  LAMMPS_NS::Fix* rigid_ = nullptr;  // the fix of the rigid bodies, if any
  std::vector<double> rigid_mass_;   // per atom (owned and ghost): its body's mass, or 0
  contact_history_fix* history_ = nullptr;
};

}  // namespace cohesive_lammps
