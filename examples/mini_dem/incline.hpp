// examples/mini_dem/incline.hpp: a cohesive granular layer flowing down a rough incline
// (main text; SI 7 for the 2D version with the hysteretic Hookean-DMT law), and its profiles.
//
// Frame: x down the slope (periodic), z normal to the base (open), y across (3D, periodic);
// gravity g = (sin θ, [0,] −cos θ) with d = m = g = 1. The base is a row (2D) or a square grid
// (3D) of fixed grains, one diameter apart, at random heights in [0, d/2]: a rough base.
// Profiles (SI 3, SI Eq. 3, coarse_graining.hpp) in slabs of height d spanning the box.
#pragma once

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <cohesive/coarse_graining.hpp>

#include "mini_dem.hpp"

namespace mini_dem {

/// The scene's parameters, in units d = m = g = 1.
struct incline_scene {
  double slope_degrees = 22;   ///< θ (SI 7)
  std::size_t grains = 1000;   ///< flowing grains
  double length = 50;          ///< periodic length down the slope [d]
  double width = 10;           ///< periodic width across (3D) [d]
  double polydispersity = 0.2; ///< diameters uniform in [1 − p, 1 + p] d
  unsigned seed = 1;
};

inline double radians(double degrees) { return degrees * 3.14159265358979323846 / 180; }

/// The smallest grain's mass, m = d³ (density 6/π: m = 1 at d = 1), for the time step.
inline double lightest_mass(const incline_scene& s) { return std::pow(1 - s.polydispersity, 3); }

template <int Dim>
settings<Dim> incline_settings(const incline_scene& s, double time_step) {
  settings<Dim> c;
  c.domain.length[0] = s.length;
  c.domain.periodic[0] = true;
  if constexpr (Dim == 3) {
    c.domain.length[1] = s.width;
    c.domain.periodic[1] = true;
  }
  const double theta = radians(s.slope_degrees);
  c.gravity = vector<Dim>::Zero();
  c.gravity[0] = std::sin(theta);
  c.gravity[Dim - 1] = -std::cos(theta);
  c.time_step = time_step;
  return c;
}

/// Places the rough base and the flowing grains (on a loose lattice above the base, with small
/// random velocities); returns the height of the base's top.
template <class Contact, int Dim>
double build_incline(simulation<Contact, Dim>& sim, const incline_scene& s) {
  std::mt19937 rng(s.seed);
  std::uniform_real_distribution<double> unit(0, 1);
  // base: one fixed grain of diameter d per d² (per d in 2D), at a random height in [0, d/2]
  const auto along = static_cast<std::size_t>(std::floor(s.length));
  const std::size_t across = Dim == 3 ? static_cast<std::size_t>(std::floor(s.width)) : 1;
  for (std::size_t a = 0; a < along; ++a)
    for (std::size_t b = 0; b < across; ++b) {
      vector<Dim> x = vector<Dim>::Zero();
      x[0] = (double(a) + 0.5) * s.length / double(along);
      if constexpr (Dim == 3) x[1] = (double(b) + 0.5) * s.width / double(across);
      x[Dim - 1] = 0.5 * unit(rng);
      sim.add_grain(x, 0.5, 1.0, true);
    }
  const double base_top = 1.0;
  // flowing grains on a lattice of spacing 1.05 (1 + p) d above the base
  const double spacing = 1.05 * (1 + s.polydispersity);
  const auto per_row = static_cast<std::size_t>(std::floor(s.length / spacing));
  const std::size_t per_col = Dim == 3 ? static_cast<std::size_t>(std::floor(s.width / spacing)) : 1;
  for (std::size_t n = 0; n < s.grains; ++n) {
    const std::size_t layer = n / (per_row * per_col), in_layer = n % (per_row * per_col);
    vector<Dim> x = vector<Dim>::Zero();
    x[0] = (double(in_layer % per_row) + 0.5) * s.length / double(per_row);
    if constexpr (Dim == 3) x[1] = (double(in_layer / per_row) + 0.5) * s.width / double(per_col);
    x[Dim - 1] = base_top + spacing * (double(layer) + 0.5);
    const double diameter = 1 + s.polydispersity * (2 * unit(rng) - 1);
    const std::size_t i = sim.add_grain(x, diameter / 2, diameter * diameter * diameter);
    for (int k = 0; k < Dim; ++k) sim.velocity(i)[k] = 0.1 * (2 * unit(rng) - 1);
  }
  sim.start();
  return base_top;
}

/// Time-averaged profiles in slabs of height d along z (SI 3).
template <int Dim>
class incline_profiles {
 public:
  using stress = cohesive::coarse_grained_stress<double, Dim>;

  incline_profiles(const incline_scene& s, double lower, int slabs)
      : scene_(s), cg_(make_grid(s, lower, slabs)), lower_(lower),
        mass_(static_cast<std::size_t>(slabs), 0.0), mass_below_centre_(mass_.size(), 0.0) {}

  /// Adds one snapshot of the simulation.
  template <class Contact>
  void sample(const simulation<Contact, Dim>& sim) {
    for (std::size_t i = 0; i < sim.size(); ++i) {
      if (sim.is_fixed(i)) continue;
      const vector<Dim> x = sim.in_box(sim.position(i));
      cg_.add_particle(sim.mass(i), sim.radius(i), x, sim.velocity(i));
      const long b = cg_.bin_of(x);
      if (b < 0) continue;
      // the slab's planes below the centre: the part of the slab that has this grain above it
      const auto k = static_cast<std::size_t>(b);
      const double below = (x[Dim - 1] - lower_) / height_ - double(k);
      mass_[k] += sim.mass(i);
      mass_below_centre_[k] += sim.mass(i) * below;
    }
    for (const auto& c : sim.pairs()) {
      if (!c.touching()) continue;
      const vector<Dim> x_i = sim.in_box(sim.position(first_of(c.key))), x_j = x_i - c.branch;
      cg_.add_contact(c.force, x_i, x_j);
      // a branch across the periodic boundary: also from j's side (coarse_graining.hpp)
      const vector<Dim> j_side = sim.in_box(sim.position(second_of(c.key)));
      if ((sim.in_box(x_j) - x_j).squaredNorm() > 0)
        cg_.add_contact(vector<Dim>(-c.force), j_side, vector<Dim>(j_side + c.branch));
    }
    cg_.end_frame();
  }

  /// One row of the profile.
  struct row {
    double z, solid_fraction, velocity, velocity_rms, sigma_zz, sigma_xz, sigma_xx;
    double weight_above;  ///< cos θ × (mass above, averaged over the slab's planes) / area
    double friction;      ///< μ = −σ_xz / σ_zz (σ compression-positive, SI Eq. 3)
    double shear_rate;    ///< dv_x/dz, centred differences
    double inertial;      ///< I = γ̇ d / sqrt(σ_zz/ρ), ρ = 6/π (3D) or the areal density (2D)
  };

  std::vector<row> rows() const {
    const std::size_t n = cg_.size();
    std::vector<row> out(n);
    const double frames = double(cg_.frames() > 0 ? cg_.frames() : 1);
    const double area = Dim == 3 ? scene_.length * scene_.width : scene_.length;
    const double cos_theta = std::cos(radians(scene_.slope_degrees));
    double above = 0;
    for (std::size_t k = n; k-- > 0;) {
      const auto r = cg_.result(k);
      const double m = mass_[k] / frames, partial = mass_below_centre_[k] / frames;
      row& o = out[k];
      o.z = r.centre[Dim - 1];
      o.solid_fraction = r.solid_fraction;
      o.velocity = r.mean_velocity[0];
      o.velocity_rms = r.velocity_rms;
      const auto s = r.stress();
      o.sigma_zz = s(Dim - 1, Dim - 1);
      o.sigma_xz = 0.5 * (s(0, Dim - 1) + s(Dim - 1, 0));
      o.sigma_xx = s(0, 0);
      // σ_zz of the slab is the mean over its planes of the momentum flux through them (the
      // contact term is split by branch length, the kinetic one counted by centre), which in
      // equilibrium balances the weight of the grains whose centres lie above each plane
      o.weight_above = cos_theta * (above + partial) / area;
      above += m;
      o.friction = o.sigma_zz > 0 ? -o.sigma_xz / o.sigma_zz : 0;
    }
    // density of the grain material: m = d³ = ρ π d³/6 (3D), ρ_2D = mean m / area of a disc
    const double rho = Dim == 3 ? 6 / 3.14159265358979323846 : 4 / 3.14159265358979323846;
    const double dz = cg_.layout().cell_size[Dim - 1];
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t lo = k > 0 ? k - 1 : k, hi = k + 1 < n ? k + 1 : k;
      out[k].shear_rate = (out[hi].velocity - out[lo].velocity) / (double(hi - lo) * dz);
      out[k].inertial = out[k].sigma_zz > 0
                            ? std::fabs(out[k].shear_rate) / std::sqrt(out[k].sigma_zz / rho) : 0;
    }
    return out;
  }

  long frames() const noexcept { return cg_.frames(); }

 private:
  static typename stress::grid make_grid(const incline_scene& s, double lower, int slabs) {
    vector<Dim> origin = vector<Dim>::Zero(), size = vector<Dim>::Zero();
    size[0] = s.length;
    if constexpr (Dim == 3) size[1] = s.width;
    return stress::slabs(Dim - 1, lower, 1.0, slabs, origin, size);  // height d (SI 3)
  }

  incline_scene scene_;
  stress cg_;
  double lower_, height_ = 1.0;
  std::vector<double> mass_, mass_below_centre_;
};

}  // namespace mini_dem
