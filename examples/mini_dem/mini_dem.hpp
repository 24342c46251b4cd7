// examples/mini_dem/mini_dem.hpp: a small DEM host built on cohesive's contacts (docs/embedding.md).
//
// What a host has to do around the library, and nothing more:
//   - particles in plain arrays (position, velocity, angular velocity, force, torque), some of
//     them fixed (the grains glued to a rough base: infinite mass, never moved);
//   - a neighbour list (Verlet list) of the pairs closer than R_i + R_j + range + skin, where
//     range is how far beyond contact the normal law acts (normal_law.hpp), built with a cell
//     list, periodic along the axes that ask for it, and rebuilt when a grain has moved more
//     than skin/2 (positions are wrapped into the box only then, so each pair keeps its image);
//   - one history per listed pair, in a flat array sorted by the pair key (i, j), i < j. The
//     kernel resets it to `{}` when the law stops acting (δ ≤ 0 for the paper's laws); a pair
//     leaving the list loses it; a rebuild carries the histories of the pairs that stay over;
//   - velocity Verlet with rotation (Allen & Tildesley, Computer Simulation of Liquids, §3.2):
//     half kick, drift, forces at the half-step velocities, half kick;
//   - optionally the energy ledger: kinetic + stored + dissipated (the contact's power breakdown)
//     + potential of gravity, constant up to the time-discretisation error.
// Units are the caller's (the scenes use d = m = g = 1). 2D: positions (x, z), ω a scalar.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <cohesive/contact.hpp>
#include <cohesive/geometry.hpp>

namespace mini_dem {

template <int Dim>
using vector = cohesive::vector_t<double, Dim>;
template <int Dim>
using angular = cohesive::angular_t<double, Dim>;

/// The box: a length along each axis, periodic or open. Open axes have no walls; the grains
/// stay in by gravity and the fixed base (or there is nothing to leave).
template <int Dim>
struct box {
  std::array<double, Dim> length{};
  std::array<bool, Dim> periodic{};
};

/// Settings of one simulation.
template <int Dim>
struct settings {
  box<Dim> domain;
  vector<Dim> gravity = vector<Dim>::Zero();  ///< acceleration g (per unit mass)
  double time_step = 0;                       ///< dt (the law's recommended_time_step)
  double skin = 0.2;  ///< pairs closer than R_i + R_j + the law's range + skin are listed
  bool energy_ledger = false;                 ///< call evaluate with the power breakdown
};

/// One entry of the neighbour list: the pair, its history and what the last step found.
template <class Contact, int Dim>
struct contact_entry {
  std::uint64_t key;                        ///< (i << 32) | j, i < j: the list's sort order
  vector<Dim> shift;                        ///< j's image for i is x_j + shift (periodic axes)
  typename Contact::history_type history;   ///< {} = a fresh contact (or not touching)
  double overlap;                           ///< δ of the last evaluation
  bool acting;                              ///< whether the law acted in the last evaluation
  vector<Dim> force;                        ///< force on i (on j: −force); 0 when not acting
  vector<Dim> branch;                       ///< x_i − x_j (j's image)
  /// Whether the pair interacted in the last step: the normal law was engaged (normal_law.hpp;
  /// for the paper's laws, δ > 0; a law acting beyond contact acts at δ < 0 too).
  bool touching() const noexcept { return acting; }
};

inline std::uint64_t pair_key(std::size_t i, std::size_t j) noexcept {
  return (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint64_t>(j);
}
inline std::size_t first_of(std::uint64_t key) noexcept { return static_cast<std::size_t>(key >> 32); }
inline std::size_t second_of(std::uint64_t key) noexcept {
  return static_cast<std::size_t>(key & 0xffffffffu);
}

/// Energy still stored in a contact: the work to separate it along its present branches,
/// −separation_work(δ, h) (the normal law's potential; for the hysteretic law the recoverable
/// part), plus the springs' ½ k |ξ|² (contact.hpp, power breakdown).
template <class Contact>
double stored_energy(const Contact& c, double overlap, const typename Contact::history_type& h) {
  double e = -c.normal().separation_work(overlap, h.normal());
  if constexpr (!std::is_same<typename Contact::tangential_type, cohesive::none>::value)
    e += c.tangential().stored_energy(h.tangential());
  if constexpr (!std::is_same<typename Contact::rolling_type, cohesive::none>::value)
    e += c.rolling().stored_energy(h.rolling());
  return e;
}

template <class Contact, int Dim>
class simulation {
 public:
  static_assert(Dim == 2 || Dim == 3, "mini_dem is 2D or 3D");
  using vec = vector<Dim>;
  using ang = angular<Dim>;
  using entry = contact_entry<Contact, Dim>;

  simulation(const Contact& contact, const settings<Dim>& s) : contact_(contact), s_(s) {
    if (!(s.time_step > 0)) throw std::invalid_argument("mini_dem: time_step must be positive");
  }

  /// Adds a grain (a sphere; in 2D a sphere whose centre stays in the plane) of radius r and
  /// mass m. A fixed grain never moves and has infinite mass for its contacts.
  std::size_t add_grain(const vec& x, double radius, double mass, bool fixed = false) {
    position_.push_back(x);
    travel_.push_back(vec::Zero());
    velocity_.push_back(vec::Zero());
    spin_.push_back(zero_angular());
    force_.push_back(vec::Zero());
    torque_.push_back(zero_angular());
    radius_.push_back(radius);
    mass_.push_back(fixed ? std::numeric_limits<double>::infinity() : mass);
    // solid sphere, I = (2/5) m R² (also in 2D: the grains are spheres confined to the plane)
    inverse_mass_.push_back(fixed ? 0.0 : 1.0 / mass);
    inverse_inertia_.push_back(fixed ? 0.0 : 1.0 / (0.4 * mass * radius * radius));
    max_radius_ = std::max(max_radius_, radius);
    return position_.size() - 1;
  }

  /// Builds the neighbour list and computes the forces of the present state (call once after
  /// the grains are placed).
  void start() {
    rebuild_neighbours();
    compute_forces();
  }

  /// One velocity-Verlet step with rotation.
  void step() {
    const double dt = s_.time_step;
    kick(dt / 2);
    for (std::size_t i = 0; i < size(); ++i)
      if (!is_fixed(i)) position_[i] += dt * velocity_[i];
    if (moved_beyond_skin()) rebuild_neighbours();
    compute_forces();  // with the half-step velocities (docs/contact.md)
    kick(dt / 2);
    time_ += dt;
  }

  // ---- state --------------------------------------------------------------------------------
  std::size_t size() const noexcept { return position_.size(); }
  double time() const noexcept { return time_; }
  const settings<Dim>& config() const noexcept { return s_; }
  const Contact& contact() const noexcept { return contact_; }
  bool is_fixed(std::size_t i) const noexcept { return !(inverse_mass_[i] > 0); }
  /// Position; along a periodic axis up to skin/2 outside [0, L) between two rebuilds.
  const vec& position(std::size_t i) const noexcept { return position_[i]; }
  /// x brought into the box along the periodic axes.
  vec in_box(const vec& x) const noexcept {
    vec unused = vec::Zero();
    return wrap(x, unused);
  }
  const vec& velocity(std::size_t i) const noexcept { return velocity_[i]; }
  vec& velocity(std::size_t i) noexcept { return velocity_[i]; }
  ang& spin(std::size_t i) noexcept { return spin_[i]; }
  const ang& spin(std::size_t i) const noexcept { return spin_[i]; }
  double radius(std::size_t i) const noexcept { return radius_[i]; }
  double mass(std::size_t i) const noexcept { return mass_[i]; }
  /// The neighbour list with the last step's contacts (`touching()`), sorted by key.
  const std::vector<entry>& pairs() const noexcept { return pairs_; }
  std::size_t contact_count() const noexcept { return touching_; }
  long rebuilds() const noexcept { return rebuilds_; }

  // ---- energy ledger (settings::energy_ledger) ----------------------------------------------
  double kinetic_energy() const noexcept {
    double e = 0;
    for (std::size_t i = 0; i < size(); ++i) {
      if (is_fixed(i)) continue;
      e += 0.5 * mass_[i] * velocity_[i].squaredNorm();
      e += 0.5 * spin_squared(spin_[i]) / inverse_inertia_[i];
    }
    return e;
  }
  /// −Σ m g·x with the unwrapped positions (gravity along a periodic axis does work as the
  /// grains travel; `travel_` keeps the shifts).
  double gravity_energy() const noexcept {
    double e = 0;
    for (std::size_t i = 0; i < size(); ++i)
      if (!is_fixed(i)) e -= mass_[i] * s_.gravity.dot(vec(position_[i] + travel_[i]));
    return e;
  }
  double stored_energy() const {
    double e = 0;
    for (const entry& c : pairs_)
      if (c.touching()) e += mini_dem::stored_energy(contact_, c.overlap, c.history);
    return e;
  }
  double dissipated_energy() const noexcept { return dissipated_; }
  vec momentum() const noexcept {
    vec p = vec::Zero();
    for (std::size_t i = 0; i < size(); ++i)
      if (!is_fixed(i)) p += mass_[i] * velocity_[i];
    return p;
  }

  /// The period shift s (whole box lengths along the periodic axes) that makes x_j + s the
  /// image of x_j nearest to x_i.
  vec image_shift(const vec& x_i, const vec& x_j) const noexcept {
    vec shift = vec::Zero();
    for (int k = 0; k < Dim; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (s_.domain.periodic[kk])
        shift[k] = s_.domain.length[kk] * std::round((x_i[k] - x_j[k]) / s_.domain.length[kk]);
    }
    return shift;
  }
  vec nearest_image(const vec& x_i, const vec& x_j) const noexcept {
    return x_j + image_shift(x_i, x_j);
  }

 private:
  static ang zero_angular() noexcept { return cohesive::zero_angular<double, Dim>(); }
  /// How far beyond contact the normal law acts (normal_law.hpp): pairs are listed that close.
  double range() const noexcept { return cohesive::interaction_range(contact_.normal()); }
  static double spin_squared(const ang& w) noexcept {
    if constexpr (Dim == 3) return w.squaredNorm();
    else return w * w;
  }

  /// Brings x into the box along the periodic axes; adds the shift to `travelled`.
  vec wrap(vec x, vec& travelled) const noexcept {
    for (int k = 0; k < Dim; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (!s_.domain.periodic[kk]) continue;
      const double l = s_.domain.length[kk];
      double shift = l * std::floor(x[k] / l);
      if (x[k] - shift >= l) shift += l;  // rounding at the upper face
      x[k] -= shift;
      travelled[k] += shift;
    }
    return x;
  }

  void kick(double half_dt) {
    for (std::size_t i = 0; i < size(); ++i) {
      if (is_fixed(i)) continue;
      velocity_[i] += half_dt * inverse_mass_[i] * force_[i];
      spin_[i] += half_dt * inverse_inertia_[i] * torque_[i];
    }
  }

  // ---- the cell list: cells at least 2 R_max + skin wide -------------------------------------
  void build_cells() {
    const double reach = 2 * max_radius_ + range() + s_.skin;
    lower_ = vec::Zero();
    vec upper = vec::Zero();
    for (int k = 0; k < Dim; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (s_.domain.periodic[kk]) {
        upper[k] = s_.domain.length[kk];
      } else {  // open axis: the extent of the grains now
        lower_[k] = std::numeric_limits<double>::infinity();
        upper[k] = -lower_[k];
        for (const vec& x : position_) {
          lower_[k] = std::min(lower_[k], x[k]);
          upper[k] = std::max(upper[k], x[k]);
        }
      }
      cells_[kk] = std::max(1, static_cast<int>(std::floor((upper[k] - lower_[k]) / reach)));
      if (!s_.domain.periodic[kk]) cells_[kk] += 1;
      else if (cells_[kk] < 3)
        throw std::invalid_argument("mini_dem: a periodic length must exceed three cell widths");
      cell_width_[k] = s_.domain.periodic[kk] ? (upper[k] - lower_[k]) / cells_[kk] : reach;
    }
    std::size_t total = 1;
    for (int n : cells_) total *= static_cast<std::size_t>(n);
    cell_start_.assign(total + 1, 0);
    cell_of_.resize(size());
    for (std::size_t i = 0; i < size(); ++i) {
      cell_of_[i] = cell_index(position_[i]);
      ++cell_start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 0; c < total; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_members_.resize(size());
    cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < size(); ++i) cell_members_[cell_fill_[cell_of_[i]]++] = i;
  }

  std::array<int, Dim> cell_coords(const vec& x) const noexcept {
    std::array<int, Dim> c{};
    for (int k = 0; k < Dim; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const int n = static_cast<int>(std::floor((x[k] - lower_[k]) / cell_width_[k]));
      c[kk] = std::min(std::max(n, 0), cells_[kk] - 1);
    }
    return c;
  }
  std::size_t flat_cell(const std::array<int, Dim>& c) const noexcept {
    std::size_t f = 0;
    for (int k = Dim - 1; k >= 0; --k) {
      const auto kk = static_cast<std::size_t>(k);
      f = f * static_cast<std::size_t>(cells_[kk]) + static_cast<std::size_t>(c[kk]);
    }
    return f;
  }
  std::size_t cell_index(const vec& x) const noexcept { return flat_cell(cell_coords(x)); }

  /// Calls visit(j) for every grain j > i in the cells around i's (3^Dim cells, wrapped along
  /// the periodic axes; at least three cells there, so no cell is visited twice).
  template <class Visit>
  void for_each_neighbour(std::size_t i, Visit visit) const {
    const std::array<int, Dim> c = cell_coords(position_[i]);
    std::array<int, Dim> offset{};
    offset.fill(-1);
    while (true) {
      std::array<int, Dim> n{};
      bool inside = true;
      for (int k = 0; k < Dim; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        n[kk] = c[kk] + offset[kk];
        if (s_.domain.periodic[kk]) n[kk] = (n[kk] + cells_[kk]) % cells_[kk];
        else if (n[kk] < 0 || n[kk] >= cells_[kk]) inside = false;
      }
      if (inside) {
        const std::size_t cell = flat_cell(n);
        for (std::size_t m = cell_start_[cell]; m < cell_start_[cell + 1]; ++m)
          if (cell_members_[m] > i) visit(cell_members_[m]);
      }
      int k = 0;  // next offset in {-1, 0, 1}^Dim
      while (k < Dim && offset[static_cast<std::size_t>(k)] == 1) offset[static_cast<std::size_t>(k++)] = -1;
      if (k == Dim) break;
      ++offset[static_cast<std::size_t>(k)];
    }
  }

  // ---- the neighbour list --------------------------------------------------------------------
  bool moved_beyond_skin() const noexcept {
    const double limit = s_.skin / 2;
    for (std::size_t i = 0; i < size(); ++i)
      if ((position_[i] - built_at_[i]).squaredNorm() > limit * limit) return true;
    return false;
  }

  /// Wraps the positions, rebuilds the cells and the list, and carries the histories of the
  /// pairs that stay listed over (both lists are sorted by key: one merge).
  void rebuild_neighbours() {
    for (std::size_t i = 0; i < size(); ++i) position_[i] = wrap(position_[i], travel_[i]);
    built_at_ = position_;
    build_cells();
    previous_.swap(pairs_);
    pairs_.clear();
    std::size_t cursor = 0;  // walks previous_ in key order alongside the new pairs
    for (std::size_t i = 0; i < size(); ++i) {
      near_.clear();
      for_each_neighbour(i, [&](std::size_t j) {
        if (is_fixed(i) && is_fixed(j)) return;
        const vec xj = nearest_image(position_[i], position_[j]);
        const double reach = radius_[i] + radius_[j] + range() + s_.skin;
        if ((position_[i] - xj).squaredNorm() < reach * reach) near_.push_back(j);
      });
      std::sort(near_.begin(), near_.end());
      for (std::size_t j : near_) {
        entry e{pair_key(i, j), image_shift(position_[i], position_[j]), {}, 0, false,
                vec::Zero(), vec::Zero()};
        while (cursor < previous_.size() && previous_[cursor].key < e.key) ++cursor;
        if (cursor < previous_.size() && previous_[cursor].key == e.key)
          e.history = previous_[cursor].history;  // the pair stays listed: keep its history
        pairs_.push_back(e);
      }
    }
    ++rebuilds_;
  }

  // ---- forces ----------------------------------------------------------------------------------
  void compute_forces() {
    for (std::size_t i = 0; i < size(); ++i) {
      force_[i] = is_fixed(i) ? vec::Zero() : vec(mass_[i] * s_.gravity);
      torque_[i] = zero_angular();
    }
    touching_ = 0;
    for (entry& e : pairs_) interact(e);
  }

  /// Evaluates one listed pair with its history (the kernel resets it where the law is not
  /// engaged).
  void interact(entry& e) {
    const std::size_t i = first_of(e.key), j = second_of(e.key);
    const vec xj = position_[j] + e.shift;
    const auto g = cohesive::make_geometry<double, Dim>(position_[i], xj, velocity_[i], velocity_[j],
                                                        spin_[i], spin_[j], radius_[i], radius_[j],
                                                        mass_[i], mass_[j]);
    e.acting = cohesive::engaged(contact_.normal(), g.overlap, e.history.normal());
    cohesive::contact_result<double, Dim> r;
    if (s_.energy_ledger) {
      cohesive::power_breakdown<double> power;
      r = contact_.evaluate(g, s_.time_step, e.history, power);
      dissipated_ += power.total() * s_.time_step;
    } else {
      r = contact_.evaluate(g, s_.time_step, e.history);
    }
    e.overlap = g.overlap;
    e.force = r.force;
    e.branch = position_[i] - xj;
    if (!e.acting) return;
    ++touching_;
    force_[i] += r.force;
    force_[j] -= r.force;
    torque_[i] += r.torque_i;
    torque_[j] += r.torque_j;
  }

  Contact contact_;
  settings<Dim> s_;
  std::vector<vec> position_, velocity_, force_, travel_;
  std::vector<ang> spin_, torque_;
  std::vector<double> radius_, mass_, inverse_mass_, inverse_inertia_;
  double max_radius_ = 0;
  double time_ = 0;
  double dissipated_ = 0;
  std::vector<entry> pairs_, previous_;
  std::vector<vec> built_at_;  // positions at the last rebuild
  std::size_t touching_ = 0;
  long rebuilds_ = 0;
  // cell list
  vec lower_ = vec::Zero();
  vec cell_width_ = vec::Ones();
  std::array<int, Dim> cells_{};
  std::vector<std::size_t> cell_start_, cell_members_, cell_of_, cell_fill_, near_;
};

}  // namespace mini_dem
