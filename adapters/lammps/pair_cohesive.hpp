// adapters/lammps/pair_cohesive.hpp: the library's contact laws as LAMMPS pair styles.
//
// pair_cohesive<Law> is one LAMMPS pair style for the composition
// cohesive::contact<Normal, cohesive::cundall_strack<double, 3>> (contact.hpp): make_geometry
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
// is the moving partner's); the coefficients go into restart files.
// Restrictions (checked): atom_style sphere, `comm_modify vel yes`, atom IDs; `newton on` and
// `off` both work (the history across ranks: contact_history_fix.hpp); not for pair_style hybrid.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "cohesive/contact.hpp"
#include "cohesive/errors.hpp"
#include "cohesive/tangential.hpp"
#include "contact_history_fix.hpp"
#include "lammps_headers.hpp"

namespace cohesive_lammps {

/// Tangential parameters of one type pair, as `tangential kt gamma_t mu` in pair_coeff.
struct tangential_coefficients {
  double stiffness = 0.0;  ///< k_t [force/length]
  double damping = 0.0;    ///< γ_t [1/time]: dashpot m_eff γ_t v_t (gran/hooke/history's gamma_t)
  double friction = 0.0;   ///< μ
  cohesive::coulomb_limit limit = cohesive::coulomb_limit::thornton;
};

/// Geometric mean, LAMMPS's default mixing of granular coefficients (pair_granular mix_geom).
inline double geometric_mean(double a, double b) { return std::sqrt(a * b); }

template <class Law>
class pair_cohesive : public LAMMPS_NS::Pair {
 public:
  using normal_type = typename Law::normal_type;
  using tangential_type = cohesive::cundall_strack<double, 3>;
  using contact_type = cohesive::contact<normal_type, tangential_type>;
  using history_type = typename contact_type::history_type;
  static constexpr int history_width = static_cast<int>(sizeof(history_type) / sizeof(double));
  static_assert(sizeof(history_type) == history_width * sizeof(double),
                "the history must be a whole number of doubles");
  static_assert(std::is_trivially_copyable<history_type>::value, "history is copied as bytes");

  struct coefficients {
    std::array<double, Law::normal_count> normal{};
    tangential_coefficients tangential{};
  };

  /// What a type pair's coefficients make, validated once at init_one: the material of the
  /// normal law (each contact's law follows from it and the contact's R_eff) and the tangential
  /// part.
  struct pair_model {
    typename Law::material normal;
    tangential_type tangential;
    /// The normal law of a contact of effective radius R_eff (noexcept, unchecked).
    contact_type at(double effective_radius) const noexcept {
      return contact_type(Law::at_radius(normal, effective_radius), tangential);
    }
  };

  static LAMMPS_NS::Pair* creator(LAMMPS_NS::LAMMPS* host) { return new pair_cohesive(host); }

  explicit pair_cohesive(LAMMPS_NS::LAMMPS* host) : LAMMPS_NS::Pair(host) {
    single_enable = 0;
    restartinfo = 1;  // the coefficients travel in restart files (write_restart below)
    no_virial_fdotr_compute = 1;
    nextra = 1;
    pvector = new double[1];
    pvector[0] = 0.0;
  }

  ~pair_cohesive() override {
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
    attach_history();
    // A grain of a `fix freeze` group does not move: against it, m_eff is the moving partner's
    // mass (as LAMMPS's granular styles take it), i.e. the frozen grain's mass is infinite.
    frozen_groupbit_ = 0;
    const int ifreeze = modify->find_fix_by_style("^freeze");
    if (ifreeze >= 0) frozen_groupbit_ = modify->fix[ifreeze]->groupbit;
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
        r_eff > 0.0 ? cohesive::interaction_range(models_[index(i, j)]->at(r_eff).normal()) : 0.0;
    return radius_max_[ui] + radius_max_[uj] + range_[index(i, j)];
  }

  void compute(int eflag, int vflag) override {
    ev_init(eflag, vflag);
    const bool advance_history = update->setupflag == 0;
    double** x = atom->x;
    double** v = atom->v;
    double** f = atom->f;
    double** omega = atom->omega;
    double** torque = atom->torque;
    const double* radius = atom->radius;
    const double* rmass = atom->rmass;
    const int* type = atom->type;
    const int* mask = atom->mask;
    const int nlocal = atom->nlocal;
    const auto mass_of = [&](int k) {
      return (mask[k] & frozen_groupbit_) != 0 ? HUGE_VAL : rmass[k];
    };
    const double dt = update->dt;
    const bool newton = force->newton_pair != 0;
    double contacts = 0.0;
    if (history_->aligned_with() != neighbor->lastcall)
      fail(std::string("pair ") + Law::name + ": the neighbour list was rebuilt without fix " +
           "cohesive/history's post_neighbor (minimize is not supported)");

    for (int ii = 0; ii < list->inum; ++ii) {
      const int i = list->ilist[ii];
      const int* jlist = list->firstneigh[i];
      double* slots = history_->values(i);
      for (int jj = 0; jj < list->numneigh[i]; ++jj) {
        const int j = jlist[jj] & NEIGHMASK;
        double* slot = slots + static_cast<std::size_t>(jj) * history_width;
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const std::size_t pair_types = index(type[i], type[j]);
        // Out of the law's reach (the radii plus its range beyond contact): a fresh contact
        // next time. Within it, the law says whether it acts (normal_law.hpp).
        const double reach = radius[i] + radius[j] + range_[pair_types];
        if (dx * dx + dy * dy + dz * dz >= reach * reach) {
          std::fill(slot, slot + history_width, 0.0);
          continue;
        }
        const cohesive::contact_geometry<double, 3> g = cohesive::make_geometry<3>(
            x[i], x[j], v[i], v[j], omega[i], omega[j], radius[i], radius[j], mass_of(i),
            mass_of(j));
        // This pair's law, from its own R_eff (a size distribution within one type).
        const contact_type law = models_[pair_types]->at(g.effective_radius);
        history_type h;
        std::memcpy(static_cast<void*>(&h), slot, sizeof(history_type));  // trivially copyable
        const bool acting = cohesive::engaged(law.normal(), g.overlap, h.normal());
        // At set-up the force comes from the stored history, not advanced (dt = 0: no spring
        // increment) and not stored, as LAMMPS granular does (historyupdate).
        const cohesive::contact_result<double, 3> r = law.evaluate(g, advance_history ? dt : 0.0, h);
        if (advance_history) std::memcpy(slot, &h, sizeof(history_type));

        for (int k = 0; k < 3; ++k) {
          f[i][k] += r.force[k];
          torque[i][k] += r.torque_i[k];
        }
        if (newton || j < nlocal) {  // newton on: a ghost's force goes back to its owner
          for (int k = 0; k < 3; ++k) {
            f[j][k] -= r.force[k];
            torque[j][k] += r.torque_j[k];
          }
        }
        if (acting) contacts += newton || j < nlocal ? 1.0 : 0.5;  // newton off: twice
        if (evflag) {
          const double energy = eflag_either ? elastic_energy(law, g.overlap, h) : 0.0;
          ev_tally_xyz(i, j, nlocal, force->newton_pair, energy, 0.0, r.force[0], r.force[1], r.force[2], dx, dy, dz);
        }
      }
    }
    pvector[0] = contacts;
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

  coefficients parse_coefficients(int narg, char** arg) {
    const std::string usage = std::string("pair_coeff I J ") + Law::usage +
                              " tangential kt gamma_t mu [limit thornton|repulsive|net]";
    if (narg < Law::normal_count + 4) fail("Incorrect args for pair " + std::string(Law::name) + ": " + usage);
    coefficients c;
    for (int k = 0; k < Law::normal_count; ++k) c.normal[static_cast<std::size_t>(k)] = number(arg[k]);
    int k = Law::normal_count;
    if (std::strcmp(arg[k], "tangential") != 0) fail("pair " + std::string(Law::name) + ": expected 'tangential': " + usage);
    c.tangential.stiffness = number(arg[k + 1]);
    c.tangential.damping = number(arg[k + 2]);
    c.tangential.friction = number(arg[k + 3]);
    k += 4;
    if (k < narg) {
      if (std::strcmp(arg[k], "limit") != 0 || k + 2 != narg) fail("pair " + std::string(Law::name) + ": " + usage);
      const std::string rule = arg[k + 1];
      if (rule == "thornton") c.tangential.limit = cohesive::coulomb_limit::thornton;
      else if (rule == "repulsive") c.tangential.limit = cohesive::coulomb_limit::repulsive;
      else if (rule == "net") c.tangential.limit = cohesive::coulomb_limit::net;
      else fail("pair " + std::string(Law::name) + ": unknown limit '" + rule + "'");
    }
    try {  // validate now, so that a bad pair_coeff line is reported where it is
      c.normal = Law::normalise(c.normal);
      (void)make_model(c);
    } catch (const cohesive::invalid_parameter& e) {
      fail("pair " + std::string(Law::name) + ": " + e.what());
    }
    return c;
  }

  coefficients mix(const coefficients& a, const coefficients& b) {
    if (a.tangential.limit != b.tangential.limit)
      fail("pair " + std::string(Law::name) + ": types with different Coulomb limits cannot be mixed");
    coefficients c;
    c.normal = Law::mix(a.normal, b.normal);
    c.tangential.stiffness = geometric_mean(a.tangential.stiffness, b.tangential.stiffness);
    c.tangential.damping = geometric_mean(a.tangential.damping, b.tangential.damping);
    c.tangential.friction = geometric_mean(a.tangential.friction, b.tangential.friction);
    c.tangential.limit = a.tangential.limit;
    return c;
  }

  static tangential_type make_tangential(const tangential_coefficients& t) {
    return tangential_type(t.stiffness, t.damping, t.friction, t.limit);
  }

  /// Validates (throws cohesive::invalid_parameter naming the field).
  static pair_model make_model(const coefficients& c) {
    return pair_model{Law::make_material(c.normal), make_tangential(c.tangential)};
  }

  /// −(work to separate from δ to 0) + ½ k_t |ξ|².
  static double elastic_energy(const contact_type& law, double overlap, const history_type& h) {
    return -law.normal().separation_work(overlap, h.normal()) +
           law.tangential().stored_energy(h.tangential());
  }

  /// The largest radius of each type, over all ranks (for the cutoff).
  void measure_radii() {
    const int n = atom->ntypes;
    std::vector<double> largest(static_cast<std::size_t>(n + 1), 0.0);
    for (int i = 0; i < atom->nlocal; ++i) {
      const auto t = static_cast<std::size_t>(atom->type[i]);
      largest[t] = std::max(largest[t], atom->radius[i]);
    }
    radius_max_.assign(largest.size(), 0.0);
    MPI_Allreduce(largest.data(), radius_max_.data(), n + 1, MPI_DOUBLE, MPI_MAX, world);
  }

  /// Creates the fix that carries the contact histories, if there is none.
  void create_history() {
    if (modify->find_fix(history_fix_id) < 0)
      modify->add_fix(std::string(history_fix_id) + " all " + contact_history_fix::style_name +
                      " " + std::to_string(history_width));
  }

  /// Attaches the fix that carries the contact histories (created by settings, or by a restart
  /// file's pair style, which calls no settings).
  void attach_history() {
    create_history();
    const int ifix = modify->find_fix(history_fix_id);
    history_ = dynamic_cast<contact_history_fix*>(modify->fix[ifix]);
    if (history_ == nullptr || history_->width() != history_width)
      fail(std::string("fix ") + history_fix_id + " is not this pair style's history");
    history_->attach(this, reversal_signs());
  }

  /// −1 for the doubles of the tangential spring (ξ of (j, i) is −ξ of (i, j)), +1 otherwise.
  static std::vector<double> reversal_signs() {
    history_type h{};
    std::vector<double> signs(static_cast<std::size_t>(history_width), 1.0);
    const auto* base = reinterpret_cast<const unsigned char*>(&h);
    const auto* spring = reinterpret_cast<const unsigned char*>(&h.tangential().spring[0]);
    const auto first = static_cast<std::size_t>(spring - base) / sizeof(double);
    for (std::size_t k = 0; k < 3; ++k) signs[first + k] = -1.0;
    return signs;
  }

  std::vector<coefficients> coefficients_;
  std::vector<std::optional<pair_model>> models_;
  std::vector<double> range_;  // per type pair: the law's range beyond contact
  std::vector<double> radius_max_;
  int frozen_groupbit_ = 0;  // the group of `fix freeze`, if any
  contact_history_fix* history_ = nullptr;
};

}  // namespace cohesive_lammps
