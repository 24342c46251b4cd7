// cohesive/pairs.hpp: a host's whole pair loop (`batch_evaluate_pairs`): the atoms' arrays and a
// pair list in, forces and torques added to the atoms.
//
// For each pair p, the contact between atoms first[p] and second[p] as make_geometry +
// contact::evaluate compute it, with the pair's history at index p, and the results added to
// the atoms: force[first] += F, force[second] −= F, torque[first] += τ_i, torque[second] += τ_j.
// Pairs are taken in blocks of 64: their atoms' fields are gathered by index (d = x_i − x_j and
// Δv = v_i − v_j taken on the way), the geometry and the contact computed in lanes where the
// composition has lane kernels (batch.hpp), and the results added pair after pair in the order
// of the list, so pairs may share atoms in any order and each atom's sum adds the same per-pair
// values in the same order as the scalar loop. A lane off the common path (coincident centres,
// |d|² out of the squares' range, a NaN) goes through the scalar code; an infinite mass (a frozen
// grain) stays in lanes, with m_eff the other mass, as in the scalar code.
// (docs/embedding.md, "Many contacts at once".)
#pragma once

#include <cstddef>

#include "batch.hpp"
#include "geometry.hpp"

namespace cohesive {

/// A host's atom arrays, atom after atom (LAMMPS's x[i][k], v, omega, f, torque): Dim scalars
/// per atom for the position, the velocity and the force, 3 in 3D and 1 in 2D for the angular
/// velocity and the torque; one scalar per atom for the radius and the mass. `force` and
/// `torque` are accumulated into, not overwritten.
template <class Scalar, int Dim>
struct batch_atoms {
  static constexpr int angular_components = detail::angular_components<Dim>;
  const Scalar* position;
  const Scalar* velocity;
  const Scalar* angular_velocity;
  const Scalar* radius;
  const Scalar* mass;
  Scalar* force;
  Scalar* torque;
};

/// The contacts of a size distribution: each pair's normal law from its own R* (pair_law.hpp:
/// Normal::material and Normal::at_radius), the tangential part shared. batch_evaluate_pairs
/// builds the law of every pair, in lanes where the law offers `law_at_radius` on lanes
/// (dmt_hertz), so that a host with one material and many sizes need not sort its pairs.
template <class Normal, class Tangential>
struct per_radius_contact {
  using scalar_type = typename Normal::scalar_type;
  using normal_type = Normal;
  using tangential_type = Tangential;
  using contact_type = contact<Normal, Tangential>;
  using history_type = typename contact_type::history_type;
  typename Normal::material material;  ///< validated by the caller (pair_law's constructor)
  Tangential tangential;
  /// The contact of a pair of effective radius R* (noexcept, unchecked).
  COHESIVE_HD contact_type at(scalar_type effective_radius) const noexcept {
    return contact_type(Normal::at_radius(material, effective_radius), tangential);
  }
};

namespace detail {

/// What the pair loop needs of its contacts: one contact for every pair (`shared`), or each
/// pair's from its R* (per_radius_contact).
template <class Source>
struct contact_source {
  using contact_type = Source;
  static constexpr bool per_radius = false;
  static const Source& scalar_at(const Source& c, typename Source::scalar_type) noexcept {
    return c;
  }
};
template <class Normal, class Tangential>
struct contact_source<per_radius_contact<Normal, Tangential>> {
  using contact_type = contact<Normal, Tangential>;
  static constexpr bool per_radius = true;
  static contact_type scalar_at(const per_radius_contact<Normal, Tangential>& c,
                                typename Normal::scalar_type effective_radius) noexcept {
    return c.at(effective_radius);
  }
};

/// A contact whose normal law is held by value (a law with parameters in lanes, for the lanes
/// of lane_spring_contact) and whose tangential part is shared.
template <class NormalLanes, class Tangential>
struct lane_contact_view {
  using scalar_type = typename Tangential::scalar_type;
  using normal_type = NormalLanes;
  using tangential_type = Tangential;
  NormalLanes law;
  const Tangential* shared_tangential;
  COHESIVE_INLINE const NormalLanes& normal() const noexcept { return law; }
  COHESIVE_INLINE const Tangential& tangential() const noexcept { return *shared_tangential; }
};

/// Whether Normal builds its law on lanes of R* (law_at_radius).
template <class Normal, class = void>
struct has_lane_law_at_radius : std::false_type {};
template <class Normal>
struct has_lane_law_at_radius<
    Normal, std::void_t<decltype(Normal::law_at_radius(
                std::declval<const typename Normal::material&>(),
                std::declval<const lanes<typename Normal::scalar_type>&>()))>> : std::true_type {};

/// Whether the pair loop runs Source's contacts in lanes.
template <class Source>
constexpr bool lane_source = [] {
  if constexpr (contact_source<Source>::per_radius) {
    return lane_contact<typename contact_source<Source>::contact_type> &&
           has_lane_law_at_radius<typename Source::normal_type>::value;
  } else {
    return lane_contact<Source>;
  }
}();

/// One block of pairs gathered into lanes: the differences d = x_i − x_j and Δv = v_i − v_j,
/// both spins, radii and masses in; the forces and torques out. Small enough for L1 (a 3D
/// double block is 12.8 kB), aligned for packet loads.
template <class Scalar, int Dim>
struct pair_block {
  static constexpr std::size_t size = 64;
  static constexpr int A = angular_components<Dim>;
  alignas(64) Scalar d[Dim][size];
  alignas(64) Scalar dv[Dim][size];
  alignas(64) Scalar wi[A][size];
  alignas(64) Scalar wj[A][size];
  alignas(64) Scalar ri[size];
  alignas(64) Scalar rj[size];
  alignas(64) Scalar mi[size];
  alignas(64) Scalar mj[size];
  alignas(64) Scalar force[Dim][size];
  alignas(64) Scalar ti[A][size];
  alignas(64) Scalar tj[A][size];
};

/// Pairs base … base + m − 1 of the list gathered into the block.
template <class Scalar, int Dim, class Index>
void gather_block(pair_block<Scalar, Dim>& b, const Index* first, const Index* second,
                  const batch_atoms<Scalar, Dim>& atoms, std::size_t base, std::size_t m) noexcept {
  constexpr std::size_t A = static_cast<std::size_t>(pair_block<Scalar, Dim>::A), D = Dim;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = static_cast<std::size_t>(first[base + k]);
    const std::size_t j = static_cast<std::size_t>(second[base + k]);
    for (std::size_t q = 0; q < D; ++q) {
      b.d[q][k] = atoms.position[D * i + q] - atoms.position[D * j + q];
      b.dv[q][k] = atoms.velocity[D * i + q] - atoms.velocity[D * j + q];
    }
    for (std::size_t q = 0; q < A; ++q) {
      b.wi[q][k] = atoms.angular_velocity[A * i + q];
      b.wj[q][k] = atoms.angular_velocity[A * j + q];
    }
    b.ri[k] = atoms.radius[i];
    b.rj[k] = atoms.radius[j];
    b.mi[k] = atoms.mass[i];
    b.mj[k] = atoms.mass[j];
  }
}

/// Pair k of a block through the scalar make_geometry and contact::evaluate.
template <class Contact, int Dim, class Histories>
void pair_one(const Contact& c, pair_block<typename Contact::scalar_type, Dim>& b, std::size_t k,
              typename Contact::scalar_type dt, const Histories& h, std::size_t pair) noexcept {
  using S = typename Contact::scalar_type;
  vector_t<S, Dim> d, dv;
  for (int q = 0; q < Dim; ++q) {
    d[q] = b.d[q][k];
    dv[q] = b.dv[q][k];
  }
  angular_t<S, Dim> wi, wj;
  if constexpr (Dim == 3) {
    for (int q = 0; q < 3; ++q) {
      wi[q] = b.wi[q][k];
      wj[q] = b.wj[q][k];
    }
  } else {
    wi = b.wi[0][k];
    wj = b.wj[0][k];
  }
  const contact_geometry<S, Dim> g =
      geometry_from_differences<S, Dim>(d, dv, wi, wj, b.ri[k], b.rj[k], b.mi[k], b.mj[k]);
  store_result(evaluate_with_array_history(contact_source<Contact>::scalar_at(c, g.effective_radius),
                                           g, dt, h, pair),
               b.force, b.ti, b.tj, k);
}

/// Pairs k … k + width − 1 of a block in lanes: geometry_kernel, then the contact. False,
/// writing nothing, if a lane is off the common path.
template <class Contact, int Dim>
COHESIVE_INLINE bool pair_lanes(const Contact& c, const lanes<typename Contact::scalar_type>& dt,
                                pair_block<typename Contact::scalar_type, Dim>& b, std::size_t k,
                                const batch_contact_history<typename Contact::scalar_type, Dim>& h,
                                std::size_t pair) noexcept {
  using S = typename Contact::scalar_type;
  using V = lanes<S>;
  using Normal = typename Contact::normal_type;
  constexpr int A = angular_components<Dim>;
  using angular = std::conditional_t<Dim == 3, lane_vector<V, 3>, V>;
  lane_vector<V, Dim> d, dv;
  angular wi, wj;
  for (int q = 0; q < Dim; ++q) {
    d[q] = V::load(b.d[q] + k);
    dv[q] = V::load(b.dv[q] + k);
  }
  if constexpr (Dim == 3) {
    for (int q = 0; q < 3; ++q) {
      wi[q] = V::load(b.wi[q] + k);
      wj[q] = V::load(b.wj[q] + k);
    }
  } else {
    wi = V::load(b.wi[0] + k);
    wj = V::load(b.wj[0] + k);
  }
  lane_geometry<S, Dim> g;
  if (any(geometry_kernel(d, dv, wi, wj, V::load(b.ri + k), V::load(b.rj + k), V::load(b.mi + k),
                          V::load(b.mj + k), g)))
    return false;
  V xi[Dim], force[Dim], ti[A], tj[A], normal_force;
  for (int q = 0; q < Dim; ++q) xi[q] = V::load(h.spring[q] + pair);
  V radius = load_stored_radius<Contact>(h, pair);
  S* const fields[1] = {h.normal_history};
  auto hn = load_history<Normal>(fields, pair);
  mask_of<V> rare;
  if constexpr (contact_source<Contact>::per_radius) {  // each lane's law from its own R*
    using law_lanes = decltype(Normal::law_at_radius(c.material, g.effective_radius));
    const lane_contact_view<law_lanes, typename Contact::tangential_type> view{
        Normal::law_at_radius(c.material, g.effective_radius), &c.tangential};
    rare = lane_spring_contact(view, dt, g, hn, xi, radius, force, ti, tj, normal_force);
  } else {
    rare = lane_spring_contact(c, dt, g, hn, xi, radius, force, ti, tj, normal_force);
  }
  if (any(rare)) return false;
  store_lanes<Dim>(xi, force, ti, tj, h.spring, b.force, b.ti, b.tj, pair, k);
  store_stored_radius<Contact>(h, pair, radius);
  store_history<Normal>(fields, pair, hn);
  return true;
}

/// The pair loop behind both forms of batch_evaluate_pairs.
template <class Contact, int Dim, class Index, class Histories>
void pair_loop(const Contact& shared, std::size_t n, const Index* first, const Index* second,
               const batch_atoms<typename Contact::scalar_type, Dim>& atoms,
               typename Contact::scalar_type dt, const Histories& h) noexcept {
  static_assert(Dim == 2 || Dim == 3, "contacts are 2D or 3D");
  using S = typename Contact::scalar_type;
  using block_type = pair_block<S, Dim>;
  constexpr std::size_t A = static_cast<std::size_t>(block_type::A), D = Dim;
  constexpr bool in_lanes =
      lane_source<Contact> && std::is_same<Histories, batch_contact_history<S, Dim>>::value;
  const Contact c = shared;  // (a local copy: its parameters stay in registers, see batch_force)
  block_type b;
  // The first atom's force and torque are summed in registers while consecutive pairs share it
  // (a half neighbour list, LAMMPS's, is grouped by its first atom), in the same order as the
  // scalar loop's additions to memory.
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::size_t run = none;
  S run_force[D] = {}, run_torque[A] = {};
  const auto run_flush = [&]() noexcept {
    if (run == none) return;
    for (std::size_t p = 0; p < D; ++p) atoms.force[D * run + p] = run_force[p];
    for (std::size_t p = 0; p < A; ++p) atoms.torque[A * run + p] = run_torque[p];
  };
  for (std::size_t base = 0; base < n; base += block_type::size) {
    const std::size_t m = n - base < block_type::size ? n - base : block_type::size;
    gather_block(b, first, second, atoms, base, m);
    std::size_t k = 0;
    if constexpr (in_lanes) {
      constexpr std::size_t W = lanes<S>::width;
      static_assert(block_type::size % W == 0, "a block holds whole packets");
      const lanes<S> step(dt);
      for (; k + W <= m; k += W)
        if (!pair_lanes(c, step, b, k, h, base + k))
          for (std::size_t lane = k; lane < k + W; ++lane) pair_one(c, b, lane, dt, h, base + lane);
    }
    for (; k < m; ++k) pair_one(c, b, k, dt, h, base + k);
    for (std::size_t q = 0; q < m; ++q) {  // scatter, in the order of the list
      const std::size_t i = static_cast<std::size_t>(first[base + q]);
      const std::size_t j = static_cast<std::size_t>(second[base + q]);
      if (i != run) {  // a new run of pairs of one first atom: its sums go to registers
        run_flush();
        run = i;
        for (std::size_t p = 0; p < D; ++p) run_force[p] = atoms.force[D * i + p];
        for (std::size_t p = 0; p < A; ++p) run_torque[p] = atoms.torque[A * i + p];
      }
      for (std::size_t p = 0; p < D; ++p) run_force[p] += b.force[p][q];
      for (std::size_t p = 0; p < A; ++p) run_torque[p] += b.ti[p][q];
      if (j == run) {  // (a pair of an atom with itself: the sums pass through memory)
        run_flush();
        run = none;
      }
      for (std::size_t p = 0; p < D; ++p) atoms.force[D * j + p] -= b.force[p][q];
      for (std::size_t p = 0; p < A; ++p) atoms.torque[A * j + p] += b.tj[p][q];
    }
  }
  run_flush();
}

}  // namespace detail

/// A host's pair loop for contact<Normal, cundall_strack or mindlin> with the histories as
/// arrays by pair (batch_contact_history): in lanes where the normal law (and mindlin's radius
/// source) has lane kernels. The index type is the host's (int for LAMMPS). No array may
/// overlap another, except that the atom arrays are read and added to in place.
template <class Normal, class Tangential, int Dim, class Index,
          std::enable_if_t<detail::is_spring_tangential<Tangential>::value, int> = 0>
void batch_evaluate_pairs(
    const contact<Normal, Tangential>& c, std::size_t n,
    const Index* first, const Index* second,
    const batch_atoms<typename Normal::scalar_type, Dim>& atoms, typename Normal::scalar_type dt,
    const batch_contact_history<typename Normal::scalar_type, Dim>& h) noexcept {
  detail::pair_loop(c, n, first, second, atoms, dt, h);
}

/// The same for the contacts of a size distribution (per_radius_contact): each pair's normal
/// law from its own R*, in lanes where the law builds itself on lanes of R* (dmt_hertz).
template <class Normal, class Tangential, int Dim, class Index,
          std::enable_if_t<detail::is_spring_tangential<Tangential>::value, int> = 0>
void batch_evaluate_pairs(
    const per_radius_contact<Normal, Tangential>& c, std::size_t n, const Index* first,
    const Index* second, const batch_atoms<typename Normal::scalar_type, Dim>& atoms,
    typename Normal::scalar_type dt,
    const batch_contact_history<typename Normal::scalar_type, Dim>& h) noexcept {
  detail::pair_loop(c, n, first, second, atoms, dt, h);
}

/// The same for any composition, with one history object per pair. (Scalar, pair after pair.)
template <class Contact, int Dim, class Index>
void batch_evaluate_pairs(const Contact& c, std::size_t n, const Index* first,
                          const Index* second,
                          const batch_atoms<typename Contact::scalar_type, Dim>& atoms,
                          typename Contact::scalar_type dt,
                          typename Contact::history_type* h) noexcept {
  detail::pair_loop(c, n, first, second, atoms, dt, h);
}

}  // namespace cohesive
