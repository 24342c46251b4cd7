// adapters/lammps/wall_fix.hpp: flat walls with the library's contact laws, `fix cohesive/wall`.
//
//   fix ID group cohesive/wall LAW <normal parameters> tangential kt gamma_t mu [limit rule] &
//       xplane|yplane|zplane lo hi [wiggle dim amplitude period | translate vx vy vz]
//
// LAW is the name of one law of `all_laws` (laws.hpp) without its "cohesive/" prefix (dmt_hertz,
// jkr_hooke, ...), and its normal parameters are those of `pair_coeff` of `pair_style cohesive/LAW`, in
// the same order; the tangential part is the same `cundall_strack` (pair_cohesive.hpp). lo, hi
// are the positions of the wall facing +axis (grains above lo) and of the wall facing −axis
// (grains below hi); NULL for no wall there. The user-facing page is docs/lammps.md.
//
// Per grain and wall, each step (post_force, and setup):
//   geometry  cohesive::make_wall_geometry (geometry.hpp), the R_j, m_j → ∞ limit of the
//             sphere–sphere geometry: n = the wall's normal, δ = R_i − (x_i − x_wall)·n, lever
//             arm a_i = R_i − δ/2, R_eff = R_i, m_eff = m_i, the wall's velocity in v_c;
//   contact   cohesive::contact<Law::normal_type, cohesive::cundall_strack<double, 3>>, built as
//             in pair_cohesive.hpp from Law::make_material (validated once, at construction) and
//             Law::at_radius(material, R_eff = R_i); evaluate(g, dt, h) with the grain–wall
//             history h; the force on the grain is the result's force, its torque torque_i (the
//             wall takes the opposite force and no torque).
//
// The wall's coefficients. The wall is made of the grain's own material: the normal parameters
// are those of a self pair of `pair_coeff` (Law::normalise, the same numbers a pair_coeff I I
// line gives), used with R_eff = R_i and m_eff = m_i. For the DMT law this is E_eff =
// E/(2(1 − ν²)) = effective_modulus(E, ν, E, ν) (Johnson, Contact Mechanics 1985, Eq. 4.22 with
// two equal materials; mixing.hpp), i.e. k_n = (4/3) E_eff sqrt(R_i), N_c = 4πγR_i,
// γ_n = η_n0 sqrt(R_i) (dmt_hertz::from_material), the convention of LAMMPS's `fix wall/gran
// granular` since its 2023 rewrite of the granular models (GranSubMod::mix_stiffnessE_wall
// returns E/(2(1 − ν²)), the E_eff of pair granular's self pair: a wall of the particle's own
// material). NOT a rigid wall (E_eff = E/(1 − ν²), a factor 2 stiffer). LAMMPS before that rewrite, Debian 12's
// 29 Sep 2021 update 2 included, writes the wall modulus of its `hertz/material`, `dmt` and
// `jkr` wall models as Emod/(2*(1-poiss))*FOURTHIRDS (FixWallGran's constructor,
// fix_wall_gran.cpp; measured with Debian's lmp: its static wall force at a given δ is
// (4/3) E/(2(1 − ν)) sqrt(R) δ^{3/2} to 13 digits), a factor 1 + ν softer than its own pair
// style's self pair: to give that LAMMPS the wall of this fix, pass it E/(1 + ν) (docs/lammps.md,
// check (W1)). Its N_c = 4πγR_i (γ per surface) and its dashpot η_n0 m_i sqrt(R_i δ) δ̇ are the
// ones above (measured the same way).
//
// Conventions kept from pair_cohesive.hpp and fix wall/gran: at set-up (update->setupflag) the
// force comes from the stored history, evaluated with dt = 0 and not stored; a grain of a
// `fix freeze` group is skipped (the wall neither pushes it nor keeps a history for it); a grain
// out of the law's reach (distance to the wall ≥ R_i + the law's interaction range) has a fresh
// (zero) history. A moving wall: `wiggle dim A T` moves it as fix wall/gran does
// (fix_wall_gran.cpp, post_force: position lo + A − A cos(ωt) when dim is the wall's axis,
// velocity A ω sin(ωt) along dim, ω = 2π/T, t = (step − step at the fix's creation) dt);
// `translate vx vy vz` moves it at a constant velocity (its position along its axis moves by
// v_axis t; the other components slide it in its plane). The time origin is written to restart
// files, so a continued run keeps the wall's phase.
//
// Differences from fix wall/gran: both walls of one fix act on a grain that touches both (wall/gran
// takes the nearer one only), each with its own history; a grain that has passed through a wall
// is pushed back (its δ > R_i), not further out; the contact-point velocity uses the lever arm
// R_i − δ/2 (pair_cohesive.hpp's convention; LAMMPS uses R_i there and R_i − δ/2 for the torque).
//
// History: per grain, two slots (the lo wall and the hi wall) of W doubles each, W =
// sizeof(history_type)/sizeof(double) of the contact type, stored per atom and carried with the
// atom: grow_arrays, copy_arrays (sorting, deletion), set_arrays (atoms created by fix pour or
// deposit start fresh), pack_exchange/unpack_exchange (migration), pack_restart/unpack_restart
// (restart files; a record written for another law's width is read as fresh contacts). No
// ghost atoms are involved (a wall acts on owned atoms only), so any `newton` setting and any
// number of ranks give the same histories.
//
// Output: global scalar = the number of grain–wall contacts where the law acts (summed over
// ranks); global vector of 4 = the elastic energy stored in the wall contacts
// (−separation work of the normal law from δ to 0 + ½ k_t |ξ|², as pair_cohesive.hpp's pair
// energy), and the x, y, z components of the total force the walls exert on the grains.
// `fix_modify energy yes` is not offered: LAMMPS 2021–2022 adds a fix's energy to the potential
// energy through compute_scalar(), which is the contact count here; f_ID[1] holds the energy.
// Restrictions (checked): atom_style sphere; not in a periodic dimension; run_style verlet (no
// rRESPA levels).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "cohesive/coulomb.hpp"
#include "lammps_headers.hpp"

namespace cohesive_lammps {

/// The style name, and the creator LAMMPS calls for `fix ID group cohesive/wall LAW ...`: it
/// finds LAW among the laws of all_laws and constructs that law's wall_fix.
inline constexpr const char* wall_fix_style_name = "cohesive/wall";
LAMMPS_NS::Fix* create_wall_fix(LAMMPS_NS::LAMMPS* host, int narg, char** arg);

/// What every law's wall fix shares: the wall's geometry and motion, the per-atom histories and
/// their travel, the output. The law's part is wall_fix<Law> (wall_fix.cpp).
class wall_fix_base : public LAMMPS_NS::Fix {
 public:
  /// Doubles of per-atom history: two walls × `width` doubles per contact.
  static constexpr int wall_count = 2;

  int setmask() override;
  void init() override;
  void setup(int vflag) override { post_force(vflag); }
  double compute_scalar() override;
  double compute_vector(int n) override;

  void write_restart(FILE* fp) override;
  void restart(char* buf) override;
  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int delflag) override;
  void set_arrays(int i) override;
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  int pack_restart(int i, double* buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int nlocal) override;
  int maxsize_restart() override;
  double memory_usage() override;

 protected:
  /// One wall at the current step: a point on it, its unit normal (towards the grains it acts
  /// on) and its velocity.
  struct wall_state {
    bool present = false;
    std::array<double, 3> point{};
    std::array<double, 3> normal{};
    std::array<double, 3> velocity{};
  };

  /// What one rank's grains give in one evaluation (reduced over ranks on demand).
  struct tally {
    double contacts = 0.0;
    double energy = 0.0;
    std::array<double, 3> force{};
  };

  /// Parses everything but the law's `normal_count` parameters (arg[4] ... ), which the law's
  /// fix reads; `width` is the doubles of one contact's history.
  wall_fix_base(LAMMPS_NS::LAMMPS* host, int narg, char** arg, int normal_count, int width,
                const std::string& usage);
  ~wall_fix_base() override;

  /// Sizes the per-atom histories and registers the fix's per-atom callbacks (grow, restart):
  /// the last step of a successful construction.
  void register_with_atoms();
  [[noreturn]] void fail(const std::string& message);
  double number(const char* text);

  /// The walls at the current step (their motion, fix wall/gran's formulas for wiggle).
  std::array<wall_state, wall_count> walls_now() const;
  /// The W-double history of local atom i against wall k (0: lo, 1: hi).
  double* slot(int i, int k) noexcept {
    return history_.data() + (static_cast<std::size_t>(i) * wall_count + static_cast<std::size_t>(k)) *
                                 static_cast<std::size_t>(width_);
  }
  void zero_slot(int i, int k) noexcept;
  /// Stores one evaluation's tally (the reductions of compute_scalar/vector are then redone).
  void store(const tally& t) noexcept {
    local_ = t;
    reduced_ = false;
  }

  /// `tangential kt gamma_t mu [limit rule]`, as pair_coeff of the cohesive/* pair styles.
  struct tangential_coefficients {
    double stiffness = 0.0;  ///< k_t [force/length]
    double damping = 0.0;    ///< γ_t [1/time]: dashpot m_i γ_t v_t
    double friction = 0.0;   ///< μ
    cohesive::coulomb_limit limit = cohesive::coulomb_limit::thornton;
  };
  tangential_coefficients tangential_;
  std::string law_name_;       // as given (arg[3])
  int frozen_groupbit_ = 0;    // the group of `fix freeze`, if any
  LAMMPS_NS::Fix* rigid_ = nullptr;  // the fix of the rigid bodies, if any
  /// The mass of local atom i in m_eff: its rigid body's (fix rigid's masstotal, as fix
  /// wall/gran takes it) or its own.
  double mass_of(int i, const int* body, const double* body_mass) const noexcept {
    return body != nullptr && body[i] >= 0 ? body_mass[body[i]] : atom->rmass[i];
  }

 private:
  enum class motion { none, wiggle, translate };
  int row() const noexcept { return wall_count * width_; }
  void reduce();

  int width_ = 0;
  int axis_ = 2;
  std::array<bool, wall_count> present_{};
  std::array<double, wall_count> position_{};  // at the time origin
  motion motion_ = motion::none;
  int wiggle_dim_ = 0;
  double amplitude_ = 0.0;
  double angular_frequency_ = 0.0;
  std::array<double, 3> translate_{};
  LAMMPS_NS::bigint time_origin_ = 0;
  std::vector<double> history_;  // per atom: wall_count × width doubles
  tally local_;
  tally global_;
  bool reduced_ = false;
  bool registered_ = false;  // register_with_atoms() done (the destructor undoes it)
};

}  // namespace cohesive_lammps
