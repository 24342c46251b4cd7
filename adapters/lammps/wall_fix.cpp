// adapters/lammps/wall_fix.cpp: see wall_fix.hpp.
#include "wall_fix.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <tuple>
#include <type_traits>

#include "cohesive/contact.hpp"
#include "cohesive/errors.hpp"
#include "cohesive/geometry.hpp"
#include "cohesive/tangential.hpp"
#include "domain.h"
#include "grain_masses.hpp"
#include "laws.hpp"

namespace cohesive_lammps {

namespace {

std::size_t as_size(int n) { return static_cast<std::size_t>(n); }

/// Law::name without its "cohesive/" prefix: the LAW of `fix cohesive/wall LAW`.
std::string short_name(const char* style) {
  const std::string name(style);
  const std::string prefix = "cohesive/";
  return name.compare(0, prefix.size(), prefix) == 0 ? name.substr(prefix.size()) : name;
}

}  // namespace

// ---- wall_fix_base --------------------------------------------------------------------------

wall_fix_base::wall_fix_base(LAMMPS_NS::LAMMPS* host, int narg, char** arg, int normal_count,
                             int width, const std::string& usage)
    : LAMMPS_NS::Fix(host, narg, arg), law_name_(arg[3]), width_(width) {
  const std::string where = std::string("fix ") + wall_fix_style_name + " " + law_name_;
  int k = 4 + normal_count;
  if (narg < k + 4 || std::strcmp(arg[k], "tangential") != 0)
    fail("Illegal " + where + ": expected " + std::to_string(normal_count) +
         " normal parameters, then 'tangential kt gamma_t mu': " + usage);
  tangential_.stiffness = number(arg[k + 1]);
  tangential_.damping = number(arg[k + 2]);
  tangential_.friction = number(arg[k + 3]);
  k += 4;
  if (k < narg && std::strcmp(arg[k], "limit") == 0) {
    if (k + 1 >= narg) fail(where + ": 'limit' needs thornton, repulsive or net: " + usage);
    const std::string rule = arg[k + 1];
    if (rule == "thornton") tangential_.limit = cohesive::coulomb_limit::thornton;
    else if (rule == "repulsive") tangential_.limit = cohesive::coulomb_limit::repulsive;
    else if (rule == "net") tangential_.limit = cohesive::coulomb_limit::net;
    else fail(where + ": unknown limit '" + rule + "' (thornton, repulsive or net)");
    k += 2;
  }
  // The wall: xplane|yplane|zplane lo hi (NULL: no wall on that side), as fix wall/gran.
  if (k + 3 > narg) fail(where + ": expected xplane, yplane or zplane lo hi: " + usage);
  const std::string plane = arg[k];
  if (plane == "xplane") axis_ = 0;
  else if (plane == "yplane") axis_ = 1;
  else if (plane == "zplane") axis_ = 2;
  else fail(where + ": unknown wall '" + plane + "' (xplane, yplane or zplane): " + usage);
  for (int w = 0; w < wall_count; ++w) {
    const char* text = arg[k + 1 + w];
    const auto uw = static_cast<std::size_t>(w);
    present_[uw] = std::strcmp(text, "NULL") != 0;
    if (present_[uw]) position_[uw] = number(text);
  }
  if (!present_[0] && !present_[1]) fail(where + ": lo and hi are both NULL (no wall)");
  if (present_[0] && present_[1] && !(position_[0] < position_[1]))
    fail(where + ": lo = " + arg[k + 1] + " must be below hi = " + arg[k + 2]);
  if (domain->periodicity[axis_])
    fail(where + ": " + plane + " lies across a periodic dimension (boundary p)");
  k += 3;
  // Motion (optional): wiggle dim A T | translate vx vy vz.
  if (k < narg) {
    const std::string kind = arg[k];
    if (kind == "wiggle") {
      if (k + 4 != narg) fail(where + ": 'wiggle dim amplitude period' ends the command: " + usage);
      const std::string dim = arg[k + 1];
      if (dim == "x") wiggle_dim_ = 0;
      else if (dim == "y") wiggle_dim_ = 1;
      else if (dim == "z") wiggle_dim_ = 2;
      else fail(where + ": wiggle dim must be x, y or z, not '" + dim + "'");
      amplitude_ = number(arg[k + 2]);
      const double period = number(arg[k + 3]);
      if (!std::isfinite(amplitude_)) fail(where + ": wiggle amplitude must be finite");
      if (!(period > 0.0) || !std::isfinite(period))
        fail(where + ": wiggle period must be > 0 and finite, got " + arg[k + 3]);
      constexpr double pi = 3.14159265358979323846;
      angular_frequency_ = 2.0 * pi / period;  // ω = 2π/T, as fix wall/gran
      motion_ = motion::wiggle;
    } else if (kind == "translate") {
      if (k + 4 != narg) fail(where + ": 'translate vx vy vz' ends the command: " + usage);
      for (std::size_t d = 0; d < 3; ++d) {
        translate_[d] = number(arg[k + 1 + static_cast<int>(d)]);
        if (!std::isfinite(translate_[d])) fail(where + ": translate velocities must be finite");
      }
      motion_ = motion::translate;
    } else {
      fail(where + ": unknown keyword '" + kind + "' (wiggle or translate): " + usage);
    }
  }

  scalar_flag = 1;
  extscalar = 1;
  vector_flag = 1;
  size_vector = 4;
  extvector = 1;
  global_freq = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  dynamic_group_allow = 1;
  maxexchange = row();
  time_origin_ = update->ntimestep;
}

wall_fix_base::~wall_fix_base() {
  if (!registered_) return;  // the constructor stopped before (an error in the command)
  atom->delete_callback(id, LAMMPS_NS::Atom::GROW);
  atom->delete_callback(id, LAMMPS_NS::Atom::RESTART);
}

void wall_fix_base::register_with_atoms() {
  grow_arrays(atom->nmax);
  atom->add_callback(LAMMPS_NS::Atom::GROW);
  atom->add_callback(LAMMPS_NS::Atom::RESTART);
  registered_ = true;
}

void wall_fix_base::fail(const std::string& message) { error->all(FLERR, message); }

double wall_fix_base::number(const char* text) {
  return LAMMPS_NS::utils::numeric(FLERR, text, false, lmp);
}

int wall_fix_base::setmask() { return LAMMPS_NS::FixConst::POST_FORCE; }

void wall_fix_base::init() {
  const std::string where = std::string("fix ") + wall_fix_style_name + " " + law_name_;
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    fail(where + " needs atom_style sphere");
  if (LAMMPS_NS::utils::strmatch(update->integrate_style, "^respa"))
    fail(where + " does not support run_style respa");
  // A grain of a `fix freeze` group is left alone; a grain of a rigid body has the body's mass
  // (grain_masses.hpp).
  frozen_groupbit_ = frozen_groupbit(modify);
  rigid_ = rigid_bodies(modify);
}

std::array<wall_fix_base::wall_state, wall_fix_base::wall_count> wall_fix_base::walls_now() const {
  const double t = static_cast<double>(update->ntimestep - time_origin_) * update->dt;
  std::array<double, 3> velocity{};
  double shift = 0.0;  // of the walls along their axis since the time origin
  if (motion_ == motion::wiggle) {
    // fix wall/gran (fix_wall_gran.cpp, post_force): lo + A − A cos(ωt), v = A ω sin(ωt).
    const double phase = angular_frequency_ * t;
    velocity[as_size(wiggle_dim_)] = amplitude_ * angular_frequency_ * std::sin(phase);
    if (wiggle_dim_ == axis_) shift = amplitude_ - amplitude_ * std::cos(phase);
  } else if (motion_ == motion::translate) {
    velocity = translate_;
    shift = translate_[as_size(axis_)] * t;
  }
  std::array<wall_state, wall_count> walls;
  for (std::size_t w = 0; w < as_size(wall_count); ++w) {
    walls[w].present = present_[w];
    walls[w].point[as_size(axis_)] = position_[w] + shift;
    walls[w].normal[as_size(axis_)] = w == 0 ? 1.0 : -1.0;  // lo faces +axis, hi faces −axis
    walls[w].velocity = velocity;
  }
  return walls;
}

void wall_fix_base::zero_slot(int i, int k) noexcept {
  double* s = slot(i, k);
  std::fill(s, s + width_, 0.0);
}

void wall_fix_base::reduce() {
  if (reduced_) return;
  const double mine[5] = {local_.contacts, local_.energy, local_.force[0], local_.force[1],
                          local_.force[2]};
  double all[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  MPI_Allreduce(mine, all, 5, MPI_DOUBLE, MPI_SUM, world);
  global_.contacts = all[0];
  global_.energy = all[1];
  global_.force = {all[2], all[3], all[4]};
  reduced_ = true;
}

double wall_fix_base::compute_scalar() {
  reduce();
  return global_.contacts;
}

double wall_fix_base::compute_vector(int n) {
  reduce();
  if (n == 0) return global_.energy;
  if (n >= 1 && n <= 3) return global_.force[as_size(n - 1)];
  return 0.0;
}

// Global restart record: the time origin of the wall's motion and the history width.
void wall_fix_base::write_restart(FILE* fp) {
  if (comm->me != 0) return;
  const double list[2] = {static_cast<double>(time_origin_), static_cast<double>(width_)};
  const int size = static_cast<int>(sizeof(list));
  std::fwrite(&size, sizeof(int), 1, fp);
  std::fwrite(list, sizeof(double), 2, fp);
}

void wall_fix_base::restart(char* buf) {
  double list[2];
  std::memcpy(list, buf, sizeof(list));
  time_origin_ = static_cast<LAMMPS_NS::bigint>(list[0]);
}

void wall_fix_base::grow_arrays(int nmax) {
  history_.resize(as_size(nmax) * as_size(row()), 0.0);
}

void wall_fix_base::copy_arrays(int i, int j, int /*delflag*/) {
  std::copy(slot(i, 0), slot(i, 0) + row(), slot(j, 0));
}

void wall_fix_base::set_arrays(int i) { std::fill(slot(i, 0), slot(i, 0) + row(), 0.0); }

int wall_fix_base::pack_exchange(int i, double* buf) {
  std::copy(slot(i, 0), slot(i, 0) + row(), buf);
  return row();
}

int wall_fix_base::unpack_exchange(int nlocal, double* buf) {
  std::copy(buf, buf + row(), slot(nlocal, 0));
  return row();
}

// Restart record of one atom: its length (LAMMPS's convention for atom->extra), the width W of
// one contact's history, then the 2W values.
int wall_fix_base::pack_restart(int i, double* buf) {
  const int n = 2 + row();
  buf[0] = n;
  buf[1] = width_;
  std::copy(slot(i, 0), slot(i, 0) + row(), buf + 2);
  return n;
}

void wall_fix_base::unpack_restart(int nlocal, int nth) {
  const double* record = atom->extra[nlocal];
  std::size_t m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<std::size_t>(record[m]);
  if (static_cast<int>(record[m + 1]) == width_) {
    std::copy(record + m + 2, record + m + 2 + row(), slot(nlocal, 0));
  } else {
    set_arrays(nlocal);  // written by another law's wall: fresh contacts
  }
}

int wall_fix_base::size_restart(int /*nlocal*/) { return 2 + row(); }

int wall_fix_base::maxsize_restart() { return 2 + row(); }

double wall_fix_base::memory_usage() {
  return static_cast<double>(history_.capacity() * sizeof(double));
}

// ---- wall_fix<Law> ----------------------------------------------------------------------------

namespace {

template <class Law>
class wall_fix final : public wall_fix_base {
 public:
  using normal_type = typename contact_of<Law>::normal_type;
  using tangential_type = typename contact_of<Law>::tangential_type;
  using contact_type = typename contact_of<Law>::contact_type;
  using history_type = typename contact_of<Law>::history_type;
  static constexpr int history_width = contact_of<Law>::history_width;

  static std::string usage() {
    return std::string("fix ID group ") + wall_fix_style_name + " " + short_name(Law::name) +
           " " + Law::usage +
           " tangential kt gamma_t mu [limit thornton|repulsive|net] xplane|yplane|zplane lo hi "
           "[wiggle dim amplitude period | translate vx vy vz]";
  }

  wall_fix(LAMMPS_NS::LAMMPS* host, int narg, char** arg)
      : wall_fix_base(host, narg, arg, Law::normal_count, history_width, usage()) {
    std::array<double, Law::normal_count> c{};
    for (std::size_t k = 0; k < c.size(); ++k) c[k] = number(arg[4 + static_cast<int>(k)]);
    // Validated once, here: the errors name the field (cohesive::invalid_parameter).
    try {
      // The wall is of the grain's material: the self pair's coefficients (wall_fix.hpp).
      material_ = Law::make_material(Law::normalise(c));
      tangential_model_ = tangential_type(tangential_.stiffness, tangential_.damping,
                                          tangential_.friction, tangential_.limit);
    } catch (const cohesive::invalid_parameter& e) {
      fail(std::string("fix ") + wall_fix_style_name + " " + law_name_ + ": " + e.what());
    }
    register_with_atoms();
  }

  void post_force(int /*vflag*/) override {
    // At set-up the force comes from the stored history, not advanced (dt = 0) and not stored.
    const bool advance = update->setupflag == 0;
    const double dt = advance ? update->dt : 0.0;
    const std::array<wall_state, wall_count> walls = walls_now();
    double** x = atom->x;
    double** v = atom->v;
    double** f = atom->f;
    double** omega = atom->omega;
    double** torque = atom->torque;
    const double* radius = atom->radius;
    const int* mask = atom->mask;
    const int* body = nullptr;
    const double* body_mass = nullptr;
    if (rigid_ != nullptr) {
      int dim = 0;
      body = static_cast<const int*>(rigid_->extract("body", dim));
      body_mass = static_cast<const double*>(rigid_->extract("masstotal", dim));
      if (body_mass == nullptr) body = nullptr;
    }
    tally t;
    for (int i = 0; i < atom->nlocal; ++i) {
      const bool acted_on = (mask[i] & groupbit) != 0 && (mask[i] & frozen_groupbit_) == 0;
      for (int k = 0; k < wall_count; ++k) {
        const wall_state& w = walls[static_cast<std::size_t>(k)];
        if (!acted_on || !w.present) {
          zero_slot(i, k);
          continue;
        }
        evaluate(w, x[i], v[i], omega[i], radius[i], mass_of(i, body, body_mass), dt, advance,
                 slot(i, k), f[i],
                 torque[i], t);
      }
    }
    store(t);
  }

 private:
  /// One grain against one wall: force and torque added to f, tq; the history in `slot`
  /// advanced (and stored when `advance`); t tallied.
  void evaluate(const wall_state& w, const double* x, const double* v, const double* omega,
                double radius, double mass, double dt, bool advance, double* slot, double* f,
                double* tq, tally& t) const noexcept {
    using vec = cohesive::vector_t<double, 3>;
    const vec xi(x[0], x[1], x[2]);
    const vec point(w.point[0], w.point[1], w.point[2]);
    const vec normal(w.normal[0], w.normal[1], w.normal[2]);
    // R_eff = R_i (the R_j → ∞ limit): this grain's law, from the wall's material. A law that
    // needs both radii (the sjkr lens) gets R_j = 2^100 R_i: finite, so that its ratios of
    // sums (R_i + R_j − δ/2)/(R_i + R_j − δ) round to exactly 1, the limit of a plane, and R_eff
    // rounds to R_i.
    const contact_type law(law_between<Law>(*material_, radius, std::ldexp(radius, 100), radius),
                           *tangential_model_);
    const double reach = radius + cohesive::interaction_range(law.normal());
    if ((xi - point).dot(normal) >= reach) {  // out of reach: a fresh contact next time
      std::fill(slot, slot + history_width, 0.0);
      return;
    }
    const cohesive::contact_geometry<double, 3> g = cohesive::make_wall_geometry<double, 3>(
        xi, vec(v[0], v[1], v[2]), vec(omega[0], omega[1], omega[2]), radius, mass, point, normal,
        vec(w.velocity[0], w.velocity[1], w.velocity[2]));
    history_type h;
    std::memcpy(static_cast<void*>(&h), slot, sizeof(history_type));  // trivially copyable
    const bool acting = cohesive::engaged(law.normal(), g.overlap, h.normal());
    const cohesive::contact_result<double, 3> r = law.evaluate(g, dt, h);
    if (advance) std::memcpy(slot, &h, sizeof(history_type));
    for (int d = 0; d < 3; ++d) {
      f[d] += r.force[d];
      tq[d] += r.torque_i[d];
      t.force[static_cast<std::size_t>(d)] += r.force[d];
    }
    if (acting) {
      t.contacts += 1.0;
      // −(work to separate from δ to 0) + ½ k_t |ξ|², as pair_cohesive.hpp's pair energy.
      t.energy += -law.normal().separation_work(g.overlap, h.normal()) +
                  law.tangential().stored_energy(h.tangential());
    }
  }

  // Both set (validated) by the constructor.
  std::optional<typename Law::material> material_;
  std::optional<tangential_type> tangential_model_;
};

template <class Law, class = void>
struct has_retired_syntax : std::false_type {};
template <class Law>
struct has_retired_syntax<Law, std::void_t<decltype(Law::retired_normal_count)>> : std::true_type {};

/// The law of all_laws named `law` (Law::name without "cohesive/"), constructed; nullptr if none.
/// A law that took over a former law's name (laws.hpp: retired_normal_count numbers before
/// `tangential`) stops at the former syntax with the law's own explanation.
template <std::size_t I = 0>
LAMMPS_NS::Fix* create_for_law(const std::string& law, LAMMPS_NS::LAMMPS* host, int narg, char** arg) {
  if constexpr (I == std::tuple_size<all_laws>::value) {
    (void)law, (void)host, (void)narg, (void)arg;
    return nullptr;
  } else {
    using Law = std::tuple_element_t<I, all_laws>;
    if (law != short_name(Law::name)) return create_for_law<I + 1>(law, host, narg, arg);
    if constexpr (has_retired_syntax<Law>::value) {
      const int at = 4 + Law::retired_normal_count;  // after ID group style LAW and the numbers
      if (narg > at && std::strcmp(arg[at], "tangential") == 0)
        host->error->all(FLERR, std::string("fix ") + wall_fix_style_name + " " + law + ": " +
                                    Law::retired_message);
    }
    return new wall_fix<Law>(host, narg, arg);
  }
}

template <std::size_t I = 0>
void append_names(std::string& names) {
  if constexpr (I < std::tuple_size<all_laws>::value) {
    names += std::string(names.empty() ? "" : ", ") +
             short_name(std::tuple_element_t<I, all_laws>::name);
    append_names<I + 1>(names);
  }
}

}  // namespace

LAMMPS_NS::Fix* create_wall_fix(LAMMPS_NS::LAMMPS* host, int narg, char** arg) {
  std::string names;
  append_names(names);
  if (narg < 4)
    host->error->all(FLERR, std::string("Illegal fix ") + wall_fix_style_name +
                                " command: fix ID group " + wall_fix_style_name + " LAW ... (LAW: " +
                                names + ")");
  LAMMPS_NS::Fix* fix = create_for_law(arg[3], host, narg, arg);
  if (fix == nullptr)
    host->error->all(FLERR, std::string("fix ") + wall_fix_style_name + ": unknown law '" +
                                arg[3] + "' (known: " + names + ")");
  return fix;
}

}  // namespace cohesive_lammps
