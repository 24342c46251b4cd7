// cohesive/batch.hpp: many contacts at once, stored as arrays: the normal laws alone
// (`batch_force`) and whole contacts (`batch_evaluate`). A host's pair list is pairs.hpp.
//
// Every law and part is written once, on a value type that is the scalar or a SIMD lane
// (detail/lanes.hpp). These drivers instantiate the kernels on lanes where the law or the part
// has lane kernels, and otherwise call the scalar kernels contact by contact, so that any law
// and any composition that models the concepts (docs/concepts.md) is accepted:
//   - lanes: a normal law with `history_of<V>` and `force`/`force_parts` templates on V (every
//     normal law, adhesion part and with_adhesion sum of this library), alone or in
//     contact<Normal, cundall_strack> or contact<Normal, mindlin> (a radius source with lane
//     kernels: the Hertz radius, or a law's contact_radius such as JKR's);
//   - scalar: every other law and composition (viscous_coulomb, rolling, twisting, a law
//     defined by the user without lane kernels).
// Why lanes rather than a plain loop: GCC and Clang do not vectorise std::sqrt without
// -fno-math-errno, which a header-only library cannot impose on its users.
//
// Normal laws (`batch_force`): overlap δ, overlap rate δ̇, effective mass m_eff in, each n long;
// a law with a history reads and writes it, as an array of the law's history_type, or (for a
// history of one scalar, such as the hysteretic law's δ_0) as an array of that scalar.
// Out: N (> 0 repulsive).
//
// Whole contacts (`batch_evaluate`): the fields of contact_geometry as arrays (`batch_geometry`,
// a vector as one array per component), the histories as arrays (`batch_contact_history`: the
// normal law's one-scalar history and the spring ξ per component; or one history_type object
// per contact for any composition), and out the force on i, the torques on i and j and N
// (`batch_contact_result`), as contact::evaluate computes them.
//
// Results agree with the scalar kernels to rounding: the same operations in the same order,
// up to the compiler's FMA contraction of the scalar code. Where the law is not engaged the
// results are zeros and the histories fresh. The spring–slider's lanes compare squared norms:
// they agree with the scalar code wherever those squares are representable (float: lengths
// between 1.1e-19 and 1.8e19; detail/spring_slider.hpp, docs/robustness.md).
#pragma once

#include <cstddef>
#include <cstring>
#include <type_traits>

#include "contact.hpp"
#include "detail/lanes.hpp"
#include "dmt_hertz.hpp"
#include "dmt_hooke_hysteretic.hpp"
#include "geometry.hpp"
#include "jkr_hooke.hpp"
#include "mindlin.hpp"
#include "normal_law.hpp"
#include "tangential.hpp"

namespace cohesive {

namespace detail {

/// The number of scalars in a history (0 for an empty one).
template <class History, class Scalar>
constexpr std::size_t history_fields =
    std::is_empty<History>::value ? 0 : sizeof(History) / sizeof(Scalar);

template <class Law, class = void>
struct has_lane_kernel : std::false_type {};
template <class Law>
struct has_lane_kernel<
    Law, std::void_t<typename Law::template history_of<lanes<typename Law::scalar_type>>,
                     decltype(std::declval<const Law&>().force_parts(
                         std::declval<const lanes<typename Law::scalar_type>&>(),
                         std::declval<const lanes<typename Law::scalar_type>&>(),
                         std::declval<const lanes<typename Law::scalar_type>&>(),
                         std::declval<typename Law::template history_of<
                             lanes<typename Law::scalar_type>>&>()))>>
    : std::bool_constant<packet_info<typename Law::scalar_type>::vectorised> {};

/// Whether Law's normal kernels run in lanes: lane kernels, and a history that is empty or
/// made of scalars only (so that lanes can hold it field by field).
template <class Law>
constexpr bool lane_law = [] {
  if constexpr (has_lane_kernel<Law>::value) {
    using S = typename Law::scalar_type;
    using H = typename Law::history_type;
    using L = typename Law::template history_of<lanes<S>>;
    return std::is_trivially_copyable<H>::value &&
           (std::is_empty<H>::value ||
            (sizeof(H) % sizeof(S) == 0 && sizeof(L) == history_fields<H, S> * sizeof(lanes<S>)));
  } else {
    return false;
  }
}();

/// The law's history of width lanes, from contacts i … i + width − 1 of an array of histories
/// (`History*`, one object per contact) or of the scalar arrays of its fields (`Scalar* const*`).
template <class Law, class Source>
COHESIVE_INLINE auto load_history(const Source& from, std::size_t i) noexcept {
  using S = typename Law::scalar_type;
  using H = typename Law::history_type;
  using L = typename Law::template history_of<lanes<S>>;
  constexpr std::size_t K = history_fields<H, S>, W = lanes<S>::width;
  L out{};
  if constexpr (K > 0) {
    lanes<S> fields[K];
    if constexpr (std::is_same<Source, H*>::value) {
      S column[K][W];
      for (std::size_t k = 0; k < W; ++k) {
        S row[K];
        std::memcpy(row, &from[i + k], sizeof(H));
        for (std::size_t f = 0; f < K; ++f) column[f][k] = row[f];
      }
      for (std::size_t f = 0; f < K; ++f) fields[f] = lanes<S>::load(column[f]);
    } else {
      for (std::size_t f = 0; f < K; ++f) fields[f] = lanes<S>::load(from[f] + i);
    }
    std::memcpy(&out, fields, sizeof(L));
  }
  return out;
}

/// The inverse of load_history.
template <class Law, class Source>
COHESIVE_INLINE void store_history(
    const Source& to, std::size_t i,
    const typename Law::template history_of<lanes<typename Law::scalar_type>>& h) noexcept {
  using S = typename Law::scalar_type;
  using H = typename Law::history_type;
  constexpr std::size_t K = history_fields<H, S>, W = lanes<S>::width;
  if constexpr (K > 0) {
    lanes<S> fields[K];
    std::memcpy(fields, &h, sizeof(fields));
    if constexpr (std::is_same<Source, H*>::value) {
      S column[K][W];
      for (std::size_t f = 0; f < K; ++f) fields[f].store(column[f]);
      for (std::size_t k = 0; k < W; ++k) {
        S row[K];
        for (std::size_t f = 0; f < K; ++f) row[f] = column[f][k];
        std::memcpy(&to[i + k], row, sizeof(H));
      }
    } else {
      for (std::size_t f = 0; f < K; ++f) fields[f].store(to[f] + i);
    }
  }
}

/// One scalar history from the same sources.
template <class Law, class Source>
typename Law::history_type read_history(const Source& from, std::size_t i) noexcept {
  using S = typename Law::scalar_type;
  using H = typename Law::history_type;
  H h{};
  if constexpr (std::is_same<Source, H*>::value) {
    h = from[i];
  } else if constexpr (history_fields<H, S> > 0) {
    S row[history_fields<H, S>];
    for (std::size_t f = 0; f < history_fields<H, S>; ++f) row[f] = from[f][i];
    std::memcpy(&h, row, sizeof(H));
  }
  return h;
}
template <class Law, class Source>
void write_history(const Source& to, std::size_t i, const typename Law::history_type& h) noexcept {
  using S = typename Law::scalar_type;
  using H = typename Law::history_type;
  if constexpr (std::is_same<Source, H*>::value) {
    to[i] = h;
  } else if constexpr (history_fields<H, S> > 0) {
    S row[history_fields<H, S>];
    std::memcpy(row, &h, sizeof(H));
    for (std::size_t f = 0; f < history_fields<H, S>; ++f) to[f][i] = row[f];
  }
}

/// The normal-law loop behind every `batch_force`: lanes where the law has them, then the
/// scalar kernel for the tail (and for everything, without lanes).
template <class Law, class Source>
void batch_normal_loop(const Law& shared_law, std::size_t n, const typename Law::scalar_type* overlap,
                       const typename Law::scalar_type* overlap_rate,
                       const typename Law::scalar_type* effective_mass, const Source& history,
                       typename Law::scalar_type* force) noexcept {
  using S = typename Law::scalar_type;
  // A local copy: the stores through `force` cannot alias it, so that its parameters stay in
  // registers (broadcast once into lanes) instead of being reloaded for every contact.
  const Law law = shared_law;
  std::size_t i = 0;
  if constexpr (lane_law<Law>) {
    using V = lanes<S>;
    for (; i + V::width <= n; i += V::width) {
      auto h = load_history<Law>(history, i);
      law.force(V::load(overlap + i), V::load(overlap_rate + i), V::load(effective_mass + i), h)
          .store(force + i);
      store_history<Law>(history, i, h);
    }
  }
  for (; i < n; ++i) {
    auto h = read_history<Law>(history, i);
    force[i] = law.force(overlap[i], overlap_rate[i], effective_mass[i], h);
    write_history<Law>(history, i, h);
  }
}

/// No history source (a stateless law).
struct no_history {};

}  // namespace detail

/// N = law.force(δ, δ̇, m_eff) for n contacts of a stateless law (an empty history_type).
template <class Law>
void batch_force(const Law& law, std::size_t n, const typename Law::scalar_type* overlap,
                 const typename Law::scalar_type* overlap_rate,
                 const typename Law::scalar_type* effective_mass,
                 typename Law::scalar_type* force) noexcept {
  static_assert(std::is_empty<typename Law::history_type>::value,
                "a law with a history takes its histories as an array");
  detail::batch_normal_loop(law, n, overlap, overlap_rate, effective_mass, detail::no_history{},
                            force);
}

/// The same for any law, with one history object per contact (read and written).
template <class Law>
void batch_force(const Law& law, std::size_t n, const typename Law::scalar_type* overlap,
                 const typename Law::scalar_type* overlap_rate,
                 const typename Law::scalar_type* effective_mass,
                 typename Law::history_type* history, typename Law::scalar_type* force) noexcept {
  detail::batch_normal_loop(law, n, overlap, overlap_rate, effective_mass, history, force);
}

/// The same for a law whose history is one scalar (the hysteretic law's δ_0, `unloading_offset`),
/// kept as an array of that scalar: N = clamp(k'_n(δ − δ_0), k_n δ − N_c, k_n δ) + m_eff γ_n δ̇
/// with δ_0 moved as by the scalar kernel, for instance; δ ≤ 0 gives 0 and a fresh history.
template <class Law>
void batch_force(const Law& law, std::size_t n, const typename Law::scalar_type* overlap,
                 const typename Law::scalar_type* overlap_rate,
                 const typename Law::scalar_type* effective_mass,
                 typename Law::scalar_type* history, typename Law::scalar_type* force) noexcept {
  using S = typename Law::scalar_type;
  static_assert(detail::history_fields<typename Law::history_type, S> == 1,
                "this form takes a history of one scalar; pass history_type objects otherwise");
  S* const fields[1] = {history};
  detail::batch_normal_loop(law, n, overlap, overlap_rate, effective_mass, fields, force);
}

// ---- whole contacts ------------------------------------------------------------------------

/// n contact geometries as arrays (contact_geometry's fields; a vector is one array per
/// component). A normal + tangential contact reads the first seven; rolling and twisting
/// parts also read the relative rotation and R_eff (nullptr where no part reads them).
template <class Scalar, int Dim>
struct batch_geometry {
  static constexpr int angular_components = detail::angular_components<Dim>;
  const Scalar* normal[Dim];               ///< n, unit, from j to i
  const Scalar* overlap;                   ///< δ
  const Scalar* overlap_rate;              ///< δ̇
  const Scalar* tangential_velocity[Dim];  ///< v_t
  const Scalar* arm_i;                     ///< a_i
  const Scalar* arm_j;                     ///< a_j
  const Scalar* effective_mass;            ///< m_eff
  const Scalar* relative_rotation[angular_components];  ///< ω_i − ω_j (rolling, twisting)
  const Scalar* effective_radius;                       ///< R_eff (rolling, twisting)
};

/// The histories of n contacts of contact<Normal, cundall_strack> or contact<Normal, mindlin>
/// as arrays, read and written: the normal law's history when it is one scalar (δ_0 of the
/// hysteretic law; nullptr for a stateless law), the tangential spring ξ per component, and for
/// mindlin the contact radius that stored ξ. All zero is n fresh contacts.
template <class Scalar, int Dim>
struct batch_contact_history {
  Scalar* normal_history;  ///< the normal law's one-scalar history (δ_0 of dmt_hooke_hysteretic)
  Scalar* spring[Dim];     ///< ξ
  Scalar* contact_radius = nullptr;  ///< mindlin: the radius a of the step that stored ξ
};

/// Where the results of n contacts go: force on i, torques on i and j (3 components in 3D, 1 in
/// 2D), and N (positive repulsive).
template <class Scalar, int Dim>
struct batch_contact_result {
  static constexpr int angular_components = detail::angular_components<Dim>;
  Scalar* force[Dim];
  Scalar* torque_i[angular_components];
  Scalar* torque_j[angular_components];
  Scalar* normal_force;
};

namespace detail {

/// The tangential parts of batch_contact_history: a spring–slider, with (mindlin) or without
/// (cundall_strack) a stored contact radius.
template <class Tangential>
struct is_spring_tangential : std::false_type {};
template <class S, int Dim>
struct is_spring_tangential<cundall_strack<S, Dim>> : std::true_type {};
template <class S, int Dim, class Radius>
struct is_spring_tangential<mindlin<S, Dim, Radius>> : std::true_type {};

template <class Tangential>
struct is_mindlin : std::false_type {};
template <class S, int Dim, class Radius>
struct is_mindlin<mindlin<S, Dim, Radius>> : std::true_type {};

/// Whether a tangential part's step runs in lanes (mindlin: its radius source takes lanes).
template <class Tangential, class = void>
struct has_lane_step : std::false_type {};
template <class S, int Dim>
struct has_lane_step<cundall_strack<S, Dim>> : std::true_type {};
template <class S, int Dim, class Radius>
struct has_lane_step<mindlin<S, Dim, Radius>,
                     std::void_t<decltype(std::declval<const Radius&>().contact_radius(
                         std::declval<const lanes<S>&>(), std::declval<const lanes<S>&>()))>>
    : std::true_type {};

template <class Contact>
struct is_spring_contact : std::false_type {};
template <class Normal, class Tangential>
struct is_spring_contact<contact<Normal, Tangential>> : is_spring_tangential<Tangential> {};

/// Whether a contact runs in lanes: contact<Normal, cundall_strack or mindlin> with lane
/// kernels for the normal law and the tangential step.
template <class Contact>
constexpr bool lane_contact = [] {
  if constexpr (is_spring_contact<Contact>::value) {
    return lane_law<typename Contact::normal_type> &&
           has_lane_step<typename Contact::tangential_type>::value;
  } else {
    return false;
  }
}();

/// The tangential step of a spring contact on lanes (tangential.hpp, mindlin.hpp); `radius`,
/// the stored contact radius, is read and written by mindlin only.
template <class S, int Dim, class V, class Geometry, class Spring, class Force>
COHESIVE_INLINE mask_of<V> lane_tangential_step(const cundall_strack<S, Dim>& t, const Geometry& g,
                                                const V& dt, const V& limit, Spring& spring,
                                                V& /*radius*/, Force& ft) noexcept {
  return t.step(g.normal, g.tangential_velocity, g.effective_mass, dt, limit, spring, ft);
}
template <class S, int Dim, class R, class V, class Geometry, class Spring, class Force>
COHESIVE_INLINE mask_of<V> lane_tangential_step(const mindlin<S, Dim, R>& t, const Geometry& g,
                                                const V& dt, const V& limit, Spring& spring,
                                                V& radius, Force& ft) noexcept {
  const V a = t.contact_radius(g.overlap, g.effective_radius);
  return t.step(g.normal, g.tangential_velocity, g.effective_mass, dt, limit, a, spring, radius,
                ft);
}

/// contact<Normal, cundall_strack or mindlin>::evaluate on lanes (contact.hpp, steps 1–2):
/// the geometry's fields in; the histories in and out; the force on i, the torques and N out. Where the law is
/// not engaged: zeros and fresh histories, whatever the other fields hold; where it is engaged
/// but the grains do not touch (`touching`: a bridge across a gap), the normal force alone and
/// a fresh spring. Returns the lanes off the common path (detail/spring_slider.hpp), for which
/// nothing is valid.
template <class Contact, int Dim>
COHESIVE_INLINE mask_of<lanes<typename Contact::scalar_type>> lane_spring_contact(
    const Contact& c, const lanes<typename Contact::scalar_type>& dt,
    const lane_geometry<typename Contact::scalar_type, Dim>& g,
    typename Contact::normal_type::template history_of<lanes<typename Contact::scalar_type>>& hn,
    lanes<typename Contact::scalar_type> (&xi)[Dim],
    lanes<typename Contact::scalar_type>& stored_radius,
    lanes<typename Contact::scalar_type> (&force)[Dim],
    lanes<typename Contact::scalar_type> (&torque_i)[angular_components<Dim>],
    lanes<typename Contact::scalar_type> (&torque_j)[angular_components<Dim>],
    lanes<typename Contact::scalar_type>& normal_force) noexcept {
  using V = lanes<typename Contact::scalar_type>;
  const auto on = engaged(c.normal(), g.overlap, hn);
  const auto friction = on && touching(c.normal(), g.overlap, hn);  // (the history before)
  const normal_force_parts<V> n =
      c.normal().force_parts(g.overlap, g.overlap_rate, g.effective_mass, hn);
  const V limit = c.tangential().slider_limit(n.elastic, V(c.normal().adhesion()));
  lane_vector<V, Dim> spring, ft;
  for (int q = 0; q < Dim; ++q) spring[q] = xi[q];
  const auto rare = lane_tangential_step(c.tangential(), g, dt, limit, spring, stored_radius, ft);
  stored_radius = keep(friction, stored_radius);
  for (int q = 0; q < Dim; ++q) {
    ft[q] = keep(friction, ft[q]);
    xi[q] = keep(friction, spring[q]);
    force[q] = keep(on, n.total * g.normal[q]) + ft[q];
  }
  // −a_i n × F_t and −a_j n × F_t (masked: the lanes out of reach may hold NaN arms)
  std::conditional_t<Dim == 3, lane_vector<V, 3>, V> ti{}, tj{};
  if constexpr (Dim == 3) {
    for (int q = 0; q < 3; ++q) ti[q] = tj[q] = V(0);
  } else {
    ti = tj = V(0);
  }
  add_lever_torques(g.normal, ft, g.arm_i, g.arm_j, ti, tj);
  if constexpr (Dim == 3) {
    for (int q = 0; q < 3; ++q) {
      torque_i[q] = keep(friction, ti[q]);
      torque_j[q] = keep(friction, tj[q]);
    }
  } else {
    torque_i[0] = keep(friction, ti);
    torque_j[0] = keep(friction, tj);
  }
  normal_force = keep(on, n.total);
  return rare && friction;
}

/// The lanes' results into arrays at index `at`: the spring ξ (the history arrays), the force
/// on i and the torques (`Forces`, `Torques` index as Scalar* [k] or Scalar [k][n]).
template <int Dim, class V, class Forces, class Torques>
COHESIVE_INLINE void store_lanes(const V (&xi)[Dim], const V (&force)[Dim],
                                 const V (&torque_i)[angular_components<Dim>],
                                 const V (&torque_j)[angular_components<Dim>],
                                 typename V::scalar_type* const (&spring)[Dim], Forces& forces,
                                 Torques& torques_i, Torques& torques_j, std::size_t history_at,
                                 std::size_t at) noexcept {
  for (int k = 0; k < Dim; ++k) {
    xi[k].store(spring[k] + history_at);
    force[k].store(forces[k] + at);
  }
  for (int k = 0; k < angular_components<Dim>; ++k) {
    torque_i[k].store(torques_i[k] + at);
    torque_j[k].store(torques_j[k] + at);
  }
}

/// A contact_result into arrays at index i. `Vectors` indexes as Scalar* [k] or Scalar [k][n].
template <class Scalar, int Dim, class Vectors, class Angulars>
void store_result(const contact_result<Scalar, Dim>& r, Vectors& force, Angulars& torque_i,
                  Angulars& torque_j, std::size_t i) noexcept {
  for (int k = 0; k < Dim; ++k) force[k][i] = r.force[k];
  if constexpr (Dim == 3) {
    for (int k = 0; k < 3; ++k) {
      torque_i[k][i] = r.torque_i[k];
      torque_j[k][i] = r.torque_j[k];
    }
  } else {
    torque_i[0][i] = r.torque_i;
    torque_j[0][i] = r.torque_j;
  }
}

/// Mindlin's stored contact radius of contacts i … i + width − 1 (0 without the array, or for
/// cundall_strack), and its store.
template <class Contact, class Scalar, int Dim>
COHESIVE_INLINE lanes<Scalar> load_stored_radius(const batch_contact_history<Scalar, Dim>& h,
                                                 std::size_t i) noexcept {
  if constexpr (is_mindlin<typename Contact::tangential_type>::value) {
    if (h.contact_radius) return lanes<Scalar>::load(h.contact_radius + i);
  }
  (void)h;
  (void)i;
  return lanes<Scalar>(Scalar(0));
}
template <class Contact, class Scalar, int Dim>
COHESIVE_INLINE void store_stored_radius(const batch_contact_history<Scalar, Dim>& h,
                                         std::size_t i, const lanes<Scalar>& radius) noexcept {
  if constexpr (is_mindlin<typename Contact::tangential_type>::value) {
    if (h.contact_radius) radius.store(h.contact_radius + i);
  }
  (void)h;
  (void)i;
  (void)radius;
}

/// The contact's history i from the arrays `h` (one object per contact, or batch_contact_history).
template <class Contact, class Histories>
typename Contact::history_type read_contact_history(const Histories& h, std::size_t i) noexcept {
  using H = typename Contact::history_type;
  if constexpr (std::is_same<Histories, H*>::value) {
    return h[i];
  } else {
    using Normal = typename Contact::normal_type;
    using S = typename Contact::scalar_type;
    H hist{};
    typename Contact::tangential_type::history_type spring_scratch{};
    auto& spring = hist.H::tangential_slot::ref(spring_scratch);
    for (int k = 0; k < Contact::tangential_type::dimension; ++k) spring.spring[k] = h.spring[k][i];
    if constexpr (is_mindlin<typename Contact::tangential_type>::value)
      spring.radius = h.contact_radius ? h.contact_radius[i] : S(0);
    typename Normal::history_type normal_scratch{};
    auto& hn = hist.H::normal_slot::ref(normal_scratch);
    S* const fields[1] = {h.normal_history};
    if constexpr (history_fields<typename Normal::history_type, S> > 0)
      hn = read_history<Normal>(fields, i);
    return hist;
  }
}
template <class Contact, class Histories>
void write_contact_history(const Histories& h, std::size_t i,
                           typename Contact::history_type& hist) noexcept {
  using H = typename Contact::history_type;
  if constexpr (std::is_same<Histories, H*>::value) {
    h[i] = hist;
  } else {
    using Normal = typename Contact::normal_type;
    using S = typename Contact::scalar_type;
    typename Contact::tangential_type::history_type spring_scratch{};
    const auto& spring = hist.H::tangential_slot::ref(spring_scratch);
    for (int k = 0; k < Contact::tangential_type::dimension; ++k) h.spring[k][i] = spring.spring[k];
    if constexpr (is_mindlin<typename Contact::tangential_type>::value)
      if (h.contact_radius) h.contact_radius[i] = spring.radius;
    typename Normal::history_type normal_scratch{};
    const auto& hn = hist.H::normal_slot::ref(normal_scratch);
    S* const fields[1] = {h.normal_history};
    if constexpr (history_fields<typename Normal::history_type, S> > 0)
      write_history<Normal>(fields, i, hn);
  }
}

/// contact::evaluate of one contact whose history lives in the arrays `h` at index i.
template <class Contact, int Dim, class Histories>
contact_result<typename Contact::scalar_type, Dim> evaluate_with_array_history(
    const Contact& c, const contact_geometry<typename Contact::scalar_type, Dim>& g,
    typename Contact::scalar_type dt, const Histories& h, std::size_t i) noexcept {
  typename Contact::history_type hist = read_contact_history<Contact>(h, i);
  const auto r = c.evaluate(g, dt, hist);
  write_contact_history<Contact>(h, i, hist);
  return r;
}

/// The scalar contact i of a batch.
template <class Contact, int Dim, class Histories>
void batch_contact_one(const Contact& c, std::size_t i,
                       const batch_geometry<typename Contact::scalar_type, Dim>& g,
                       typename Contact::scalar_type dt, const Histories& h,
                       const batch_contact_result<typename Contact::scalar_type, Dim>& out) noexcept {
  using S = typename Contact::scalar_type;
  contact_geometry<S, Dim> one{};
  for (int k = 0; k < Dim; ++k) {
    one.normal[k] = g.normal[k][i];
    one.tangential_velocity[k] = g.tangential_velocity[k][i];
  }
  one.overlap = g.overlap[i];
  one.overlap_rate = g.overlap_rate[i];
  one.arm_i = g.arm_i[i];
  one.arm_j = g.arm_j[i];
  one.effective_mass = g.effective_mass[i];
  one.effective_radius = g.effective_radius ? g.effective_radius[i] : S(0);
  one.relative_rotation = zero_angular<S, Dim>();
  if (g.relative_rotation[0]) {
    if constexpr (Dim == 3) {
      for (int k = 0; k < 3; ++k) one.relative_rotation[k] = g.relative_rotation[k][i];
    } else {
      one.relative_rotation = g.relative_rotation[0][i];
    }
  }
  const contact_result<S, Dim> r = evaluate_with_array_history(c, one, dt, h, i);
  store_result(r, out.force, out.torque_i, out.torque_j, i);
  out.normal_force[i] = r.normal_force;
}

/// Contacts i … i + width − 1 in lanes; false (nothing written) if a lane is off the common path.
template <class Contact, int Dim>
COHESIVE_INLINE bool batch_contact_lanes(
    const Contact& c, std::size_t i, const batch_geometry<typename Contact::scalar_type, Dim>& g,
    const lanes<typename Contact::scalar_type>& dt,
    const batch_contact_history<typename Contact::scalar_type, Dim>& h,
    const batch_contact_result<typename Contact::scalar_type, Dim>& out) noexcept {
  using S = typename Contact::scalar_type;
  using V = lanes<S>;
  using Normal = typename Contact::normal_type;
  constexpr int A = angular_components<Dim>;
  lane_geometry<S, Dim> ga;
  V xi[Dim], force[Dim], ti[A], tj[A], normal_force;
  for (int k = 0; k < Dim; ++k) {
    ga.normal[k] = V::load(g.normal[k] + i);
    ga.tangential_velocity[k] = V::load(g.tangential_velocity[k] + i);
    xi[k] = V::load(h.spring[k] + i);
  }
  ga.overlap = V::load(g.overlap + i);
  ga.overlap_rate = V::load(g.overlap_rate + i);
  ga.arm_i = V::load(g.arm_i + i);
  ga.arm_j = V::load(g.arm_j + i);
  ga.effective_mass = V::load(g.effective_mass + i);
  ga.effective_radius = g.effective_radius ? V::load(g.effective_radius + i) : V(0);
  V radius = load_stored_radius<Contact>(h, i);
  S* const fields[1] = {h.normal_history};
  auto hn = load_history<Normal>(fields, i);
  if (any(lane_spring_contact(c, dt, ga, hn, xi, radius, force, ti, tj, normal_force)))
    return false;
  store_lanes<Dim>(xi, force, ti, tj, h.spring, out.force, out.torque_i, out.torque_j, i, i);
  normal_force.store(out.normal_force + i);
  store_stored_radius<Contact>(h, i, radius);
  store_history<Normal>(fields, i, hn);
  return true;
}

}  // namespace detail

/// contact::evaluate over n contacts stored as arrays, for any composition `c`, with one
/// history object per contact. (Scalar, contact after contact.)
template <class Contact, int Dim>
void batch_evaluate(const Contact& c, std::size_t n,
                    const batch_geometry<typename Contact::scalar_type, Dim>& g,
                    typename Contact::scalar_type dt, typename Contact::history_type* h,
                    const batch_contact_result<typename Contact::scalar_type, Dim>& out) noexcept {
  static_assert(Dim == 2 || Dim == 3, "contacts are 2D or 3D");
  const Contact local = c;  // (a local copy: its parameters stay in registers, see batch_force)
  for (std::size_t i = 0; i < n; ++i) detail::batch_contact_one(local, i, g, dt, h, out);
}

/// contact<Normal, cundall_strack> or contact<Normal, mindlin> ::evaluate over n contacts
/// stored as arrays, with the histories as arrays too (batch_contact_history): the same steps
/// (contact.hpp 1–2; tangential.hpp 1–4), in lanes where the normal law (and mindlin's radius
/// source) has lane kernels:
///   N = N_el + N_damp;  ξ ← ξ − (ξ·n) n rescaled to |ξ| (0 if ξ ∥ n);  ξ ← ξ + v_t dt;
///   F_t = −k_t ξ − c_t v_t;  on |F_t| > μ F_n,crit: F_t ← μ F_n,crit F_t/|F_t| and
///   ξ ← ξ min(1, μ F_n,crit/(k_t |ξ|));  force on i N n + F_t, torques −a_i n × F_t, −a_j n × F_t,
/// with k_t, c_t = m_eff γ_t (cundall_strack) or 8G*a, m_eff(γ_t + η_t a) (mindlin, a from
/// this step's overlap; the Hertz radius reads g.effective_radius). Where the law is not
/// engaged: zeros and fresh histories; where it acts across a gap (`touching` false): the
/// normal force alone and a fresh spring. The arrays may not overlap.
template <class Normal, class Tangential, int Dim,
          std::enable_if_t<detail::is_spring_tangential<Tangential>::value, int> = 0>
void batch_evaluate(const contact<Normal, Tangential>& c, std::size_t n,
                    const batch_geometry<typename Normal::scalar_type, Dim>& g,
                    typename Normal::scalar_type dt,
                    const batch_contact_history<typename Normal::scalar_type, Dim>& h,
                    const batch_contact_result<typename Normal::scalar_type, Dim>& out) noexcept {
  static_assert(Dim == 2 || Dim == 3, "contacts are 2D or 3D");
  static_assert(Tangential::dimension == Dim, "the tangential part was built for another dimension");
  using Contact = contact<Normal, Tangential>;
  static_assert(detail::history_fields<typename Normal::history_type,
                                       typename Normal::scalar_type> <= 1,
                "batch_contact_history holds a normal history of one scalar at most; pass "
                "history_type objects otherwise");
  const Contact local = c;  // (a local copy: its parameters stay in registers, see batch_force)
  std::size_t i = 0;
  if constexpr (detail::lane_contact<Contact>) {
    using V = detail::lanes<typename Normal::scalar_type>;
    const V step(dt);
    for (; i + V::width <= n; i += V::width)
      if (!detail::batch_contact_lanes(local, i, g, step, h, out))
        for (std::size_t k = i; k < i + V::width; ++k)
          detail::batch_contact_one(local, k, g, dt, h, out);
  }
  for (; i < n; ++i) detail::batch_contact_one(local, i, g, dt, h, out);
}

}  // namespace cohesive
