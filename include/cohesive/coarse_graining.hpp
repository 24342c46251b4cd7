// cohesive/coarse_graining.hpp: coarse-grained stress, solid fraction and velocity profiles in
// bins (SI 3, SI Eq. 3).
//
//   σ = (1/V) Σ_contacts F_ij ⊗ x_ij + (1/V) Σ_particles m_p (c_p − v)(c_p − v)       (SI Eq. 3)
// with F_ij the force on i from j, x_ij = x_i − x_j the branch vector, c_p the particle velocity,
// v the bin's mean (mass-weighted) velocity. With repulsive contacts σ is positive in
// compression (the granular sign convention of SI Eq. 3).
// Binning rules (docs/analysis.md):
//   - bins are the cells of a regular grid (origin, cell size, counts per axis); slab bins along
//     one axis are a grid with one cell across the other axes (`slabs`), the paper's bins being
//     20 × 20 in cross-section and 1 in height (in d);
//   - a particle belongs to the bin of its centre (mass, momentum, volume);
//   - a contact's term is split among the bins its branch segment [x_j, x_i] crosses, in
//     proportion to the length inside each (a 3D DDA walk; parts outside the grid are dropped);
//   - time averaging: `end_frame()` after each snapshot; results are averages over the frames
//     since the last `reset()`; the kinetic part uses the window's mean velocity per bin.
// Storage is allocated once, at construction; add_particle, add_contact and end_frame never
// allocate. Periodic boundaries: with b the minimum-image branch x_i − x_j, a contact whose
// branch crosses the period is added from both sides, add_contact(F, x_i, x_i − b) and
// add_contact(−F, x_j, x_j + b) (the same term F ⊗ b, each half counted where it lies), because
// the part of a segment outside the grid is dropped (docs/analysis.md; a test checks both).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "errors.hpp"
#include "math.hpp"

namespace cohesive {

template <class Scalar = double, int Dim = 3>
class coarse_grained_stress {
 public:
  static_assert(Dim == 2 || Dim == 3, "coarse graining is 2D or 3D");
  using vector = Eigen::Matrix<Scalar, Dim, 1>;
  using matrix = Eigen::Matrix<Scalar, Dim, Dim>;
  using index = std::array<int, Dim>;

  /// A regular grid of bins.
  struct grid {
    vector origin;     ///< lower corner
    vector cell_size;  ///< extent of one bin along each axis
    index counts;      ///< number of bins along each axis
  };

  /// Slab bins along `axis`: `n` bins of height `height` from `lower`, each spanning the box
  /// [cross_origin, cross_origin + cross_size) across the other axes.
  static grid slabs(int axis, Scalar lower, Scalar height, int n, const vector& cross_origin,
                    const vector& cross_size) {
    if (!(axis >= 0 && axis < Dim))
      throw invalid_parameter(detail::require(false, "coarse_grained_stress", "axis", axis,
                                              "must be 0, 1 (or 2 in 3D)"));
    grid g{cross_origin, cross_size, index{}};
    for (int k = 0; k < Dim; ++k) g.counts[static_cast<std::size_t>(k)] = 1;
    g.origin[axis] = lower;
    g.cell_size[axis] = height;
    g.counts[static_cast<std::size_t>(axis)] = n;
    return g;
  }

  /// What one bin holds, averaged over the frames of the window.
  struct bin_result {
    matrix contact_stress;    ///< (1/V) Σ F_ij ⊗ x_ij, length-weighted
    matrix kinetic_stress;    ///< (1/V) Σ m (c − v)(c − v)
    matrix stress() const { return contact_stress + kinetic_stress; }
    Scalar solid_fraction;    ///< Σ particle volumes (area in 2D) / V
    vector mean_velocity;     ///< v, mass-weighted
    Scalar velocity_rms;      ///< sqrt(<|c − v|²> / Dim), mass-weighted, per component
    Scalar particles;         ///< mean number of particle centres in the bin
    vector centre;            ///< the bin's centre
  };

  explicit coarse_grained_stress(const grid& g) : g_(g) {
    std::size_t n = 1;
    for (int k = 0; k < Dim; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      detail::throw_if_invalid(detail::first_violation(
          {detail::require_positive_finite("coarse_grained_stress", "cell_size", g.cell_size[k]),
           detail::require(g.counts[kk] > 0, "coarse_grained_stress", "counts", g.counts[kk],
                           "must be positive"),
           detail::require(std::isfinite(g.origin[k]), "coarse_grained_stress", "origin",
                           g.origin[k], "must be finite")}));
      n *= static_cast<std::size_t>(g.counts[kk]);
    }
    volume_ = g.cell_size.prod();
    bins_.assign(n, accumulator{});
  }

  std::size_t size() const noexcept { return bins_.size(); }
  const grid& layout() const noexcept { return g_; }

  /// Flat index of the bin holding point x, or -1 outside the grid.
  long bin_of(const vector& x) const noexcept {
    index c;
    for (int k = 0; k < Dim; ++k) {
      const Scalar s = std::floor((x[k] - g_.origin[k]) / g_.cell_size[k]);
      if (!(s >= Scalar(0) && s < Scalar(g_.counts[static_cast<std::size_t>(k)]))) return -1;
      c[static_cast<std::size_t>(k)] = static_cast<int>(s);
    }
    return flat(c);
  }

  /// A particle of mass m and radius r at x moving at c (ignored outside the grid).
  void add_particle(Scalar mass, Scalar radius, const vector& x, const vector& velocity) noexcept {
    const long b = bin_of(x);
    if (b < 0) return;
    accumulator& a = bins_[static_cast<std::size_t>(b)];
    a.mass += mass;
    a.momentum += mass * velocity;
    a.second_moment += mass * velocity * velocity.transpose();
    a.solid += particle_volume(radius);
    a.count += Scalar(1);
  }

  /// A contact: `force_on_i` acting on i (at x_i) from j (at x_j); its F ⊗ (x_i − x_j) is shared
  /// among the bins crossed by the segment [x_j, x_i] in proportion to the length in each.
  void add_contact(const vector& force_on_i, const vector& x_i, const vector& x_j) noexcept {
    const vector branch = x_i - x_j;
    const matrix term = force_on_i * branch.transpose();
    walk_segment(x_j, branch, [&](std::size_t b, Scalar fraction) {
      bins_[b].contact += fraction * term;
    });
  }

  /// Closes one snapshot of the window.
  void end_frame() noexcept { ++frames_; }
  long frames() const noexcept { return frames_; }

  /// Clears the window.
  void reset() noexcept {
    for (accumulator& a : bins_) a = accumulator{};
    frames_ = 0;
  }

  /// Averages of bin `b` over the frames of the window (before the first `end_frame()` the sums
  /// so far count as one frame).
  bin_result result(std::size_t b) const {
    const accumulator& a = bins_[b];
    bin_result r;
    r.centre = centre_of(b);
    const Scalar frames = frames_ > 0 ? Scalar(frames_) : Scalar(1);
    const Scalar norm = Scalar(1) / (volume_ * frames);
    r.contact_stress = a.contact * norm;
    r.solid_fraction = a.solid * norm;
    r.particles = a.count / frames;
    if (a.mass > Scalar(0)) {
      r.mean_velocity = a.momentum / a.mass;
      const matrix fluct = a.second_moment - a.mass * r.mean_velocity * r.mean_velocity.transpose();
      r.kinetic_stress = fluct * norm;
      r.velocity_rms = detail::sqrt_nonneg(fluct.trace() / (a.mass * Scalar(Dim)));
    } else {
      r.mean_velocity = vector::Zero();
      r.kinetic_stress = matrix::Zero();
      r.velocity_rms = Scalar(0);
    }
    return r;
  }

 private:
  struct accumulator {
    matrix contact = matrix::Zero();
    Scalar mass = Scalar(0);
    vector momentum = vector::Zero();
    matrix second_moment = matrix::Zero();
    Scalar solid = Scalar(0);
    Scalar count = Scalar(0);
  };

  static Scalar particle_volume(Scalar r) noexcept {
    if constexpr (Dim == 3) return Scalar(4) / Scalar(3) * detail::pi<Scalar>() * r * r * r;
    else return detail::pi<Scalar>() * r * r;
  }

  long flat(const index& c) const noexcept {
    long f = 0;
    for (int k = Dim - 1; k >= 0; --k) {
      const auto kk = static_cast<std::size_t>(k);
      f = f * g_.counts[kk] + c[kk];
    }
    return f;
  }

  vector centre_of(std::size_t b) const {
    vector x;
    auto rest = static_cast<long>(b);
    for (int k = 0; k < Dim; ++k) {
      const long n = g_.counts[static_cast<std::size_t>(k)];
      x[k] = g_.origin[k] + (Scalar(rest % n) + Scalar(0.5)) * g_.cell_size[k];
      rest /= n;
    }
    return x;
  }

  /// Walk of p(t) = start + t d, t in [0, 1], clipped to the grid box, through the cells it
  /// crosses (Amanatides & Woo 1987): calls visit(bin, fraction of the segment in that bin). The
  /// bin of each piece is that of its midpoint, which is robust to rounding at the planes.
  template <class Visit>
  void walk_segment(const vector& start, const vector& d, Visit visit) const noexcept {
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    Scalar t0 = Scalar(0), t1 = Scalar(1);
    for (int k = 0; k < Dim; ++k) {  // Liang–Barsky clipping to the grid box
      const Scalar lo = g_.origin[k];
      const Scalar hi = lo + g_.cell_size[k] * Scalar(g_.counts[static_cast<std::size_t>(k)]);
      if (d[k] == Scalar(0)) {
        if (!(start[k] >= lo && start[k] < hi)) return;
        continue;
      }
      Scalar ta = (lo - start[k]) / d[k], tb = (hi - start[k]) / d[k];
      if (ta > tb) { const Scalar tmp = ta; ta = tb; tb = tmp; }
      t0 = detail::max(t0, ta);
      t1 = detail::min(t1, tb);
    }
    if (!(t1 > t0)) return;
    std::array<Scalar, Dim> t_max, t_delta;
    for (int k = 0; k < Dim; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (d[k] == Scalar(0)) {
        t_max[kk] = inf;
        t_delta[kk] = inf;
        continue;
      }
      const Scalar u = (start[k] + t0 * d[k] - g_.origin[k]) / g_.cell_size[k];
      const Scalar plane = d[k] > Scalar(0) ? std::floor(u) + Scalar(1) : std::ceil(u) - Scalar(1);
      t_max[kk] = (g_.origin[k] + plane * g_.cell_size[k] - start[k]) / d[k];
      t_delta[kk] = g_.cell_size[k] / std::fabs(d[k]);
    }
    Scalar t = t0;
    long guard = 2 + Dim;  // one piece per plane crossed inside the box, plus the first
    for (int k = 0; k < Dim; ++k) guard += g_.counts[static_cast<std::size_t>(k)];
    while (t < t1 && guard-- > 0) {
      int axis = 0;
      for (int k = 1; k < Dim; ++k)
        if (t_max[static_cast<std::size_t>(k)] < t_max[static_cast<std::size_t>(axis)]) axis = k;
      const auto ax = static_cast<std::size_t>(axis);
      const Scalar t_next = detail::min(t_max[ax], t1);
      if (t_next > t) {
        const long b = bin_of(vector(start + (t + t_next) / Scalar(2) * d));
        if (b >= 0) visit(static_cast<std::size_t>(b), t_next - t);
        t = t_next;
      }
      t_max[ax] += t_delta[ax];
    }
  }

  grid g_;
  Scalar volume_;
  std::vector<accumulator> bins_;
  long frames_ = 0;
};

}  // namespace cohesive
