// benchmarks/lammps/yardstick_driver.cpp: the library's contact kernels on the contact set of the
// LAMMPS yardstick (yardstick.in; docs/lammps.md "Speed").
//
// Reads the LAMMPS dump the deck writes (id type x y z vx vy vz omegax omegay omegaz radius mass,
// periodic box), builds the list of touching pairs (minimum image; a periodic partner becomes a
// ghost copy, as in LAMMPS), and evaluates each model of the deck the way a pair style does: per
// contact make_geometry from the atom arrays, contact<...>::evaluate, and the force and torques
// added to both atoms' arrays. One pass over all contacts is one step; the history of every
// contact persists across passes. Each model runs `repeats` times `steps` passes; printed are the
// medians, per contact per step, of the thread CPU time and of the wall time.
//
// Models (the LAMMPS model of yardstick.in each one matches):
//   hooke          contact<jkr_hooke (N_c = 0), viscous_coulomb>     granular hooke + linear_nohistory
//   hooke_history  contact<jkr_hooke (N_c = 0), cundall_strack>      granular hooke + linear_history
//   dmt            contact<dmt_hertz, viscous_coulomb>               granular dmt + linear_nohistory
//   dmt_history    contact<dmt_hertz, cundall_strack>                granular dmt + linear_history
//   dmt_batch      batch_force(dmt_hertz) on precomputed δ, δ̇, m_eff (normal force only)
//   dmt_history/soa  dmt_history through batch.hpp's batch_evaluate: per step make_geometry
//                  into arrays, batch_evaluate, forces and torques scattered to the atoms
//   dmt_history/soa_kernel  batch_evaluate alone, on geometry computed once
//   hooke_history/pairs, dmt_history/pairs  the model through batch_evaluate_pairs: geometry
//                  and contact in SIMD lanes from the pair list and the atom arrays, results
//                  added to the atoms (what a pair style would call)
//   dmt_history/pairs_gather, dmt_history/pairs_contact  batch_evaluate_pairs's loop cut short
//                  (a diagnostic of where its time goes): the gather into lanes alone; the
//                  gather, geometry and contact without adding the results to the atoms
//   hooke/plain    the hooke model written out in plain doubles (a diagnostic: the same
//                  arithmetic without the library, docs/lammps.md)
//   dmt_history/1div  dmt_history with one_division_geometry instead of make_geometry (a
//                  diagnostic of geometry.hpp's cost, docs/lammps.md)
// Usage: yardstick_driver DUMP [steps repeats]; parameters as in yardstick.in (key=value
// arguments after those override: kn gn E eta nu gam kt xgt mu dt); only=MODEL runs one model;
// slip=STEPS prints how the slip state of the contacts evolves over STEPS steps (a diagnostic).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cohesive/pairs.hpp"
#include "cohesive/contact.hpp"
#include "cohesive/dmt_hertz.hpp"
#include "cohesive/jkr_hooke.hpp"
#include "cohesive/material.hpp"
#include "cohesive/tangential.hpp"

namespace {

/// Atoms of the dump plus the ghost copies that periodic contacts need, as LAMMPS arrays (3
/// doubles per atom for x, v, ω, f, torque).
struct atoms {
  std::vector<double> x, v, omega, radius, mass, force, torque;
  std::size_t count() const { return radius.size(); }
  void add(const double* xi, const double* vi, const double* wi, double r, double m) {
    x.insert(x.end(), xi, xi + 3);
    v.insert(v.end(), vi, vi + 3);
    omega.insert(omega.end(), wi, wi + 3);
    radius.push_back(r);
    mass.push_back(m);
  }
};

struct contact_pair {
  std::size_t i, j;
};

struct scene {
  atoms a;
  std::size_t owned = 0;  ///< atoms of the dump; the rest are ghosts
  std::vector<contact_pair> pairs;
};

scene read_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::size_t n = 0;
  std::array<double, 3> lo{}, hi{};
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      in >> n;
    } else if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      for (std::size_t k = 0; k < 3; ++k) in >> lo[k] >> hi[k];
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      break;
    }
  }
  scene s;
  std::vector<std::array<double, 11>> rows(n);  // by id - 1: x v ω radius mass
  for (std::size_t k = 0; k < n; ++k) {
    long id = 0;
    int type = 0;
    in >> id >> type;
    std::array<double, 11> row{};
    for (double& value : row) in >> value;
    rows.at(static_cast<std::size_t>(id - 1)) = row;
  }
  if (!in) throw std::runtime_error("truncated dump " + path);
  for (const auto& r : rows) s.a.add(&r[0], &r[3], &r[6], r[9], r[10]);
  s.owned = n;

  // Touching pairs by minimum image; a partner across the box becomes a ghost (one per image).
  std::array<double, 3> length{};
  for (std::size_t k = 0; k < 3; ++k) length[k] = hi[k] - lo[k];
  std::map<std::array<long, 4>, std::size_t> ghosts;  // (atom, image shift) -> index
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      std::array<double, 3> shift{};
      std::array<long, 3> image{};
      double d2 = 0.0;
      for (std::size_t k = 0; k < 3; ++k) {
        double d = s.a.x[3 * j + k] - s.a.x[3 * i + k];
        if (d > 0.5 * length[k]) { d -= length[k]; image[k] = -1; }
        else if (d < -0.5 * length[k]) { d += length[k]; image[k] = 1; }
        shift[k] = static_cast<double>(image[k]) * length[k];
        d2 += d * d;
      }
      const double reach = s.a.radius[i] + s.a.radius[j];
      if (!(d2 < reach * reach)) continue;
      std::size_t partner = j;
      if (image != std::array<long, 3>{0, 0, 0}) {
        const std::array<long, 4> key{static_cast<long>(j), image[0], image[1], image[2]};
        auto found = ghosts.find(key);
        if (found == ghosts.end()) {
          std::array<double, 3> xg{};
          for (std::size_t k = 0; k < 3; ++k) xg[k] = s.a.x[3 * j + k] + shift[k];
          const std::array<double, 3> vj{s.a.v[3 * j], s.a.v[3 * j + 1], s.a.v[3 * j + 2]};
          const std::array<double, 3> wj{s.a.omega[3 * j], s.a.omega[3 * j + 1], s.a.omega[3 * j + 2]};
          s.a.add(xg.data(), vj.data(), wj.data(), s.a.radius[j], s.a.mass[j]);
          found = ghosts.emplace(key, s.a.count() - 1).first;
        }
        partner = found->second;
      }
      s.pairs.push_back({i, partner});
    }
  }
  s.a.force.assign(3 * s.a.count(), 0.0);
  s.a.torque.assign(3 * s.a.count(), 0.0);
  return s;
}

double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct timing {
  double cpu_ns, wall_ns;  // per contact per step, medians over the repeats
};

/// The atoms' arrays as batch.hpp takes them.
cohesive::batch_atoms<double, 3> atom_view(atoms& a) {
  return {a.x.data(),    a.v.data(),     a.omega.data(), a.radius.data(),
          a.mass.data(), a.force.data(), a.torque.data()};
}

/// Zero forces and torques, as a host does before each step.
void clear_forces(atoms& a) {
  std::fill(a.force.begin(), a.force.end(), 0.0);
  std::fill(a.torque.begin(), a.torque.end(), 0.0);
}

/// `repeats` timings of `steps` calls of step(k), k = 0 … steps − 1, with done() after each
/// timing: the medians, per contact per step, of the thread's CPU time and of the wall time.
template <class Step, class Done>
timing time_steps(int steps, int repeats, std::size_t contacts, Step&& step, Done&& done) {
  std::vector<double> cpu, wall;
  for (int r = 0; r < repeats; ++r) {
    const double c0 = thread_seconds(), w0 = wall_seconds();
    for (int k = 0; k < steps; ++k) step(k);
    cpu.push_back(thread_seconds() - c0);
    wall.push_back(wall_seconds() - w0);
    done();
  }
  const double per = 1e9 / (static_cast<double>(steps) * static_cast<double>(contacts));
  return {median(cpu) * per, median(wall) * per};
}

/// Diagnostic only (docs/lammps.md): make_geometry's result with one division for n, R_eff and
/// m_eff each (LAMMPS's R_i R_j/(R_i + R_j) and 1/r) instead of geometry.hpp's wall-exact
/// 1/(1/a + 1/b) (three divisions each) and d/r (three divisions). Spheres only (no wall).
cohesive::contact_geometry<double, 3> one_division_geometry(const double* xi, const double* xj,
                                                            const double* vi, const double* vj,
                                                            const double* wi, const double* wj,
                                                            double ri, double rj, double mi,
                                                            double mj) {
  using vec = cohesive::vector_t<double, 3>;
  using map = Eigen::Map<const vec>;
  cohesive::contact_geometry<double, 3> g;
  const vec d = map(xi) - map(xj);
  const double r = d.norm();
  const double inverse = 1.0 / r;
  g.normal = d * inverse;
  g.overlap = ri + rj - r;
  g.arm_i = ri - 0.5 * g.overlap;
  g.arm_j = rj - 0.5 * g.overlap;
  const vec w_arm = g.arm_i * map(wi) + g.arm_j * map(wj);
  const vec vc = map(vi) - map(vj) - cohesive::detail::cross(w_arm, g.normal);
  const double vn = vc.dot(g.normal);
  g.overlap_rate = -vn;
  g.tangential_velocity = vc - vn * g.normal;
  g.relative_rotation = map(wi) - map(wj);
  g.effective_radius = ri * rj / (ri + rj);
  g.effective_mass = mi * mj / (mi + mj);
  return g;
}

enum class geometry_kind { library, one_division };

/// The pair-style loop: `steps` passes over the contacts with `law`, histories kept.
template <class Contact>
timing time_contact(scene& s, const Contact& law, double dt, int steps, int repeats,
                    double& checksum, geometry_kind kind = geometry_kind::library) {
  std::vector<typename Contact::history_type> history(s.pairs.size());
  atoms& a = s.a;
  return time_steps(
      steps, repeats, s.pairs.size(),
      [&](int) {
        clear_forces(a);
        for (std::size_t c = 0; c < s.pairs.size(); ++c) {
          const std::size_t i = 3 * s.pairs[c].i, j = 3 * s.pairs[c].j;
          const auto g =
              kind == geometry_kind::library
                  ? cohesive::make_geometry<3>(&a.x[i], &a.x[j], &a.v[i], &a.v[j], &a.omega[i],
                                               &a.omega[j], a.radius[i / 3], a.radius[j / 3],
                                               a.mass[i / 3], a.mass[j / 3])
                  : one_division_geometry(&a.x[i], &a.x[j], &a.v[i], &a.v[j], &a.omega[i],
                                          &a.omega[j], a.radius[i / 3], a.radius[j / 3],
                                          a.mass[i / 3], a.mass[j / 3]);
          const auto res = law.evaluate(g, dt, history[c]);
          for (std::size_t k = 0; k < 3; ++k) {
            a.force[i + k] += res.force[static_cast<Eigen::Index>(k)];
            a.force[j + k] -= res.force[static_cast<Eigen::Index>(k)];
            a.torque[i + k] += res.torque_i[static_cast<Eigen::Index>(k)];
            a.torque[j + k] += res.torque_j[static_cast<Eigen::Index>(k)];
          }
        }
      },
      [&] { checksum += a.force[0] + a.torque[1]; });
}

/// Diagnostic only: the hooke model (linear spring-dashpot, viscous Coulomb slider) written out
/// in plain doubles the way LAMMPS's pair granular writes it, on the same contacts: the cost of
/// the same arithmetic without the library's abstractions, measured in the same run.
timing time_plain_hooke(scene& s, double kn, double gn, double gt, double mu, int steps,
                        int repeats, double& checksum) {
  atoms& a = s.a;
  return time_steps(
      steps, repeats, s.pairs.size(),
      [&](int) {
        clear_forces(a);
        for (const contact_pair& p : s.pairs) {
          const double* xi = &a.x[3 * p.i];
          const double* xj = &a.x[3 * p.j];
          const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
          const double rr = std::sqrt(dx * dx + dy * dy + dz * dz);
          const double ri = a.radius[p.i], rj = a.radius[p.j];
          const double inv = 1.0 / rr;
          const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
          const double delta = ri + rj - rr;
          const double* vi = &a.v[3 * p.i];
          const double* vj = &a.v[3 * p.j];
          const double* wi = &a.omega[3 * p.i];
          const double* wj = &a.omega[3 * p.j];
          const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;
          const double wx = ai * wi[0] + aj * wj[0], wy = ai * wi[1] + aj * wj[1],
                       wz = ai * wi[2] + aj * wj[2];
          const double cx = vi[0] - vj[0] - (wy * nz - wz * ny);
          const double cy = vi[1] - vj[1] - (wz * nx - wx * nz);
          const double cz = vi[2] - vj[2] - (wx * ny - wy * nx);
          const double vn = cx * nx + cy * ny + cz * nz;
          const double tx = cx - vn * nx, ty = cy - vn * ny, tz = cz - vn * nz;
          const double mi = a.mass[p.i], mj = a.mass[p.j];
          const double meff = mi * mj / (mi + mj);
          const double elastic = kn * delta;
          const double fn = elastic - meff * gn * vn;
          double fx = -meff * gt * tx, fy = -meff * gt * ty, fz = -meff * gt * tz;
          const double fmax = mu * std::fabs(elastic);
          const double f2 = fx * fx + fy * fy + fz * fz;
          if (f2 > fmax * fmax) {
            const double scale = fmax / std::sqrt(f2);
            fx *= scale; fy *= scale; fz *= scale;
          }
          fx += fn * nx; fy += fn * ny; fz += fn * nz;
          const double tqx = ny * (fz - fn * nz) - nz * (fy - fn * ny);
          const double tqy = nz * (fx - fn * nx) - nx * (fz - fn * nz);
          const double tqz = nx * (fy - fn * ny) - ny * (fx - fn * nx);
          double* fi = &a.force[3 * p.i];
          double* fj = &a.force[3 * p.j];
          double* ti = &a.torque[3 * p.i];
          double* tj = &a.torque[3 * p.j];
          fi[0] += fx; fi[1] += fy; fi[2] += fz;
          fj[0] -= fx; fj[1] -= fy; fj[2] -= fz;
          ti[0] -= ai * tqx; ti[1] -= ai * tqy; ti[2] -= ai * tqz;
          tj[0] -= aj * tqx; tj[1] -= aj * tqy; tj[2] -= aj * tqz;
        }
      },
      [&] { checksum += a.force[0] + a.torque[1]; });
}

/// dmt_history in structure-of-arrays form (batch.hpp's batch_evaluate): per step make_geometry
/// per contact into arrays, batch_evaluate over all contacts, then the forces and torques added
/// to both atoms. `kernel_only` times batch_evaluate alone (geometry computed once).
template <class Normal>
timing time_soa(scene& s,
                const cohesive::contact<Normal, cohesive::cundall_strack<double, 3>>& law,
                double dt, int steps, int repeats, bool kernel_only, double& checksum) {
  const std::size_t n = s.pairs.size();
  atoms& a = s.a;
  std::vector<double> field(11 * n), spring(3 * n, 0.0), offset(n, 0.0), out(10 * n);
  auto column = [&](std::vector<double>& v, std::size_t k) { return v.data() + k * n; };
  cohesive::batch_geometry<double, 3> g{};
  for (std::size_t k = 0; k < 3; ++k) {
    g.normal[k] = column(field, k);
    g.tangential_velocity[k] = column(field, 3 + k);
  }
  g.overlap = column(field, 6);
  g.overlap_rate = column(field, 7);
  g.arm_i = column(field, 8);
  g.arm_j = column(field, 9);
  g.effective_mass = column(field, 10);
  cohesive::batch_contact_history<double, 3> h{offset.data(), {column(spring, 0), column(spring, 1), column(spring, 2)}};
  cohesive::batch_contact_result<double, 3> res{};
  for (std::size_t k = 0; k < 3; ++k) {
    res.force[k] = column(out, k);
    res.torque_i[k] = column(out, 3 + k);
    res.torque_j[k] = column(out, 6 + k);
  }
  res.normal_force = column(out, 9);
  const auto gather = [&]() {
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t i = 3 * s.pairs[c].i, j = 3 * s.pairs[c].j;
      const auto geo = cohesive::make_geometry<3>(&a.x[i], &a.x[j], &a.v[i], &a.v[j], &a.omega[i],
                                                  &a.omega[j], a.radius[i / 3], a.radius[j / 3],
                                                  a.mass[i / 3], a.mass[j / 3]);
      for (std::size_t k = 0; k < 3; ++k) {
        field[k * n + c] = geo.normal[static_cast<Eigen::Index>(k)];
        field[(3 + k) * n + c] = geo.tangential_velocity[static_cast<Eigen::Index>(k)];
      }
      field[6 * n + c] = geo.overlap;
      field[7 * n + c] = geo.overlap_rate;
      field[8 * n + c] = geo.arm_i;
      field[9 * n + c] = geo.arm_j;
      field[10 * n + c] = geo.effective_mass;
    }
  };
  const auto scatter = [&]() {
    clear_forces(a);
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t i = 3 * s.pairs[c].i, j = 3 * s.pairs[c].j;
      for (std::size_t k = 0; k < 3; ++k) {
        a.force[i + k] += out[k * n + c];
        a.force[j + k] -= out[k * n + c];
        a.torque[i + k] += out[(3 + k) * n + c];
        a.torque[j + k] += out[(6 + k) * n + c];
      }
    }
  };
  if (kernel_only) gather();
  return time_steps(
      steps, repeats, n,
      [&](int) {
        if (!kernel_only) gather();
        cohesive::batch_evaluate(law, n, g, dt, h, res);
        if (!kernel_only) scatter();
      },
      [&] { checksum += out[0] + (kernel_only ? 0.0 : a.force[0]); });
}

/// What batch_evaluate_pairs reads besides the atoms: the pair list as two index arrays
/// (LAMMPS's i and j) and the pairs' histories as arrays by pair (all zero: fresh contacts).
struct pair_arrays {
  std::vector<int> first, second;
  std::vector<double> spring, offset;
  explicit pair_arrays(const scene& s)
      : first(s.pairs.size()), second(s.pairs.size()), spring(3 * s.pairs.size(), 0.0),
        offset(s.pairs.size(), 0.0) {
    for (std::size_t c = 0; c < s.pairs.size(); ++c) {
      first[c] = static_cast<int>(s.pairs[c].i);
      second[c] = static_cast<int>(s.pairs[c].j);
    }
  }
  cohesive::batch_contact_history<double, 3> history() {
    const std::size_t n = offset.size();
    return {offset.data(), {spring.data(), spring.data() + n, spring.data() + 2 * n}};
  }
};

/// A whole model through batch.hpp's batch_evaluate_pairs: the pair list as two index arrays
/// (LAMMPS's i and j), the atoms' own arrays, the histories as arrays by pair: geometry and
/// contact in SIMD lanes, forces and torques added to the atoms.
template <class Normal>
timing time_pairs(scene& s,
                  const cohesive::contact<Normal, cohesive::cundall_strack<double, 3>>& law,
                  double dt, int steps, int repeats, double& checksum) {
  const std::size_t n = s.pairs.size();
  atoms& a = s.a;
  pair_arrays pairs(s);
  const auto h = pairs.history();
  const auto view = atom_view(a);
  return time_steps(
      steps, repeats, n,
      [&](int) {
        clear_forces(a);
        cohesive::batch_evaluate_pairs(law, n, pairs.first.data(), pairs.second.data(), view, dt,
                                       h);
      },
      [&] { checksum += a.force[0] + a.torque[1]; });
}

/// Diagnostic only: batch_evaluate_pairs's block loop cut short after its first phases, to split
/// its cost: `phases` = 1 gathers each block (the atoms' fields by pair index into lanes), 2 also
/// computes the geometry and the contact in lanes (detail::pair_lanes), without adding the
/// results to the atoms. (A copy of the loop in pairs.hpp, on its detail:: pieces; the full
/// function is time_pairs.)
template <class Normal>
timing time_pair_phases(scene& s,
                        const cohesive::contact<Normal, cohesive::cundall_strack<double, 3>>& law,
                        double dt, int steps, int repeats, int phases, double& checksum) {
  using block_type = cohesive::detail::pair_block<double, 3>;
  constexpr std::size_t width = cohesive::detail::packet_info<double>::width;
  const std::size_t n = s.pairs.size();
  pair_arrays pairs(s);
  const auto h = pairs.history();
  const auto view = atom_view(s.a);
  block_type b{};
  return time_steps(
      steps, repeats, n,
      [&](int) {
        for (std::size_t base = 0; base < n; base += block_type::size) {
          const std::size_t m = std::min(block_type::size, n - base);
          cohesive::detail::gather_block(b, pairs.first.data(), pairs.second.data(), view, base,
                                         m);
          if constexpr (cohesive::detail::packet_info<double>::vectorised) {
            const cohesive::detail::lanes<double> step(dt);
            if (phases >= 2)
              for (std::size_t k = 0; k + width <= m; k += width)
                (void)cohesive::detail::pair_lanes(law, step, b, k, h, base + k);
          }
          checksum += b.d[0][0] + b.force[0][0];  // keeps every phase's stores alive
        }
      },
      [&] {});
}

/// Diagnostic only: how the contacts' slip state evolves under the scalar loop from fresh
/// histories. At each of `steps` steps, a contact slips when its tangential force is at the
/// Coulomb limit, |F_t| ≥ (1 − 10⁻⁹) μ F_n,crit (coulomb.hpp); printed at a few steps: the
/// fraction slipping and the fraction that changed state since the step before (the slider's
/// slip test is a branch: the changes are what a branch predictor cannot learn).
template <class Normal>
void print_slip(scene& s,
                const cohesive::contact<Normal, cohesive::cundall_strack<double, 3>>& law,
                double dt, int steps) {
  using C = cohesive::contact<Normal, cohesive::cundall_strack<double, 3>>;
  std::vector<typename C::history_type> history(s.pairs.size());
  std::vector<char> was(s.pairs.size(), 0);
  const auto& t = law.tangential().parameters();
  atoms& a = s.a;
  for (int step = 1; step <= steps; ++step) {
    std::size_t slipping = 0, changed = 0;
    for (std::size_t c = 0; c < s.pairs.size(); ++c) {
      const std::size_t i = 3 * s.pairs[c].i, j = 3 * s.pairs[c].j;
      const auto g = cohesive::make_geometry<3>(&a.x[i], &a.x[j], &a.v[i], &a.v[j], &a.omega[i],
                                                &a.omega[j], a.radius[i / 3], a.radius[j / 3],
                                                a.mass[i / 3], a.mass[j / 3]);
      const auto before = history[c].normal();
      const auto res = law.evaluate(g, dt, history[c]);
      const double limit = t.friction * cohesive::detail::critical_normal_force(
                                            t.limit, law.normal().elastic_force(g.overlap, before),
                                            law.normal().adhesion());
      const bool slip = (res.force - res.normal_force * g.normal).norm() >= (1 - 1e-9) * limit;
      slipping += slip;
      changed += slip != (was[c] != 0);
      was[c] = slip;
    }
    if (step == 1 || step == 10 || step == 20 || step % 200 == 0)
      std::printf("# slip at step %4d: %.3f of the contacts slipping, %.3f changed state\n", step,
                  double(slipping) / double(s.pairs.size()),
                  double(changed) / double(s.pairs.size()));
  }
}

/// The largest difference, over all atoms and components, between the forces and torques of
/// `steps` steps of the scalar pair loop and of batch_evaluate_pairs from fresh histories,
/// relative to the largest force (torque: the largest torque): a check that the two timed
/// loops compute the same thing.
template <class Contact>
double pairs_difference(scene& s, const Contact& law, double dt, int steps) {
  atoms& a = s.a;
  double unused = 0.0;
  time_contact(s, law, dt, steps, 1, unused);
  const std::vector<double> f_scalar = a.force, t_scalar = a.torque;
  time_pairs(s, law, dt, steps, 1, unused);
  double f_max = 0.0, t_max = 0.0, f_diff = 0.0, t_diff = 0.0;
  for (std::size_t k = 0; k < a.force.size(); ++k) {
    f_max = std::max(f_max, std::fabs(f_scalar[k]));
    t_max = std::max(t_max, std::fabs(t_scalar[k]));
    f_diff = std::max(f_diff, std::fabs(a.force[k] - f_scalar[k]));
    t_diff = std::max(t_diff, std::fabs(a.torque[k] - t_scalar[k]));
  }
  return std::max(f_diff / f_max, t_max > 0.0 ? t_diff / t_max : 0.0);
}

/// The normal force alone through batch.hpp, on δ, δ̇, m_eff precomputed once.
timing time_batch(const scene& s, const cohesive::dmt_hertz<double>& law, int steps, int repeats,
                  double& checksum) {
  const std::size_t n = s.pairs.size();
  std::vector<double> overlap(n), rate(n), mass(n), force(n);
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t i = 3 * s.pairs[c].i, j = 3 * s.pairs[c].j;
    const auto g = cohesive::make_geometry<3>(&s.a.x[i], &s.a.x[j], &s.a.v[i], &s.a.v[j],
                                              &s.a.omega[i], &s.a.omega[j], s.a.radius[i / 3],
                                              s.a.radius[j / 3], s.a.mass[i / 3], s.a.mass[j / 3]);
    overlap[c] = g.overlap;
    rate[c] = g.overlap_rate;
    mass[c] = g.effective_mass;
  }
  return time_steps(
      steps, repeats, n,
      [&](int step) {
        cohesive::batch_force(law, n, overlap.data(), rate.data(), mass.data(), force.data());
        checksum += force[static_cast<std::size_t>(step) % n];
      },
      [&] {});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: yardstick_driver DUMP [steps repeats] [key=value ...]\n";
    return 2;
  }
  int steps = 200, repeats = 5;
  // The parameters of yardstick.in.
  std::map<std::string, double> p{{"kn", 1.0e5}, {"gn", 20.0}, {"E", 1.0e5}, {"eta", 50.0},
                                  {"nu", 0.3},   {"gam", 1.0}, {"kt", 2.0 / 7.0 * 1.0e5},
                                  {"xgt", 0.5},  {"mu", 0.5},  {"dt", 1.0e-4}};
  int positional = 0;
  std::string only;
  int slip_steps = 0;
  for (int k = 2; k < argc; ++k) {
    const std::string arg = argv[k];
    const std::size_t eq = arg.find('=');
    if (arg.rfind("only=", 0) == 0) {
      only = arg.substr(5);
    } else if (arg.rfind("slip=", 0) == 0) {
      slip_steps = std::stoi(arg.substr(5));
    } else if (eq == std::string::npos) {
      (positional++ == 0 ? steps : repeats) = std::stoi(arg);
    } else {
      if (!p.count(arg.substr(0, eq))) {
        std::cerr << "unknown parameter " << arg << "\n";
        return 2;
      }
      p[arg.substr(0, eq)] = std::stod(arg.substr(eq + 1));
    }
  }
  try {
    scene s = read_dump(argv[1]);
    if (s.pairs.empty()) throw std::runtime_error("no touching pairs in the dump");
    const double radius = s.a.radius[0];
    for (double r : s.a.radius)
      if (r != radius) throw std::runtime_error("the yardstick is monodisperse");
    const double r_eff = cohesive::effective_radius(radius, radius);
    using cohesive::coulomb_limit;
    // LAMMPS's tangential dashpot is x_gamma_t times the normal damping coefficient: for the
    // Hookean law the rate x_gamma_t gamma_n (exact); for the viscoelastic DMT law it grows with
    // the contact radius, which the library's constant-rate dashpot approximates at this overlap.
    const cohesive::jkr_hooke<double> hooke(p["kn"], 0.0, p["gn"]);
    const auto dmt = cohesive::dmt_hertz<double>::from_material(
        cohesive::effective_modulus(p["E"], p["nu"], p["E"], p["nu"]), r_eff,
        cohesive::surface_energy<double>::per_surface(p["gam"]), p["eta"]);
    const double overlap = 2.0 * radius - 0.99;  // the lattice's overlap (yardstick.in)
    const double dmt_rate = p["xgt"] * dmt.damping() * std::sqrt(overlap);
    const double hooke_rate = p["xgt"] * p["gn"];
    const cohesive::cundall_strack<double, 3> spring_hooke(p["kt"], hooke_rate, p["mu"], coulomb_limit::thornton);
    const cohesive::cundall_strack<double, 3> spring_dmt(p["kt"], dmt_rate, p["mu"], coulomb_limit::thornton);
    const cohesive::viscous_coulomb<double, 3> slider_hooke(hooke_rate, p["mu"], coulomb_limit::thornton);
    const cohesive::viscous_coulomb<double, 3> slider_dmt(dmt_rate, p["mu"], coulomb_limit::thornton);
    const double dt = p["dt"];

    double checksum = 0.0;
    std::printf("# contacts %zu, atoms %zu (+ %zu ghosts), %d steps x %d repeats\n", s.pairs.size(),
                s.owned, s.a.count() - s.owned, steps, repeats);
    std::printf("# model          cpu_ns_per_contact  wall_ns_per_contact\n");
    // `only=NAME` runs that model alone (for a profiler): the others are skipped.
    const auto report = [&](const char* name, auto&& time_it) {
      if (!only.empty() && only != name) return;
      const timing t = time_it();
      std::printf("%-26s %10.2f %10.2f\n", name, t.cpu_ns, t.wall_ns);
    };
    using cohesive::contact;
    using cohesive::cundall_strack;
    using cohesive::viscous_coulomb;
    const contact<cohesive::jkr_hooke<double>, viscous_coulomb<double, 3>> hooke_plain_slider(
        hooke, slider_hooke);
    const contact<cohesive::jkr_hooke<double>, cundall_strack<double, 3>> hooke_history(
        hooke, spring_hooke);
    const contact<cohesive::dmt_hertz<double>, viscous_coulomb<double, 3>> dmt_plain_slider(
        dmt, slider_dmt);
    const contact<cohesive::dmt_hertz<double>, cundall_strack<double, 3>> dmt_history(dmt,
                                                                                    spring_dmt);
    const int n = steps, r = repeats;
    double& sum = checksum;
    report("hooke", [&] { return time_contact(s, hooke_plain_slider, dt, n, r, sum); });
    report("hooke_history", [&] { return time_contact(s, hooke_history, dt, n, r, sum); });
    report("dmt", [&] { return time_contact(s, dmt_plain_slider, dt, n, r, sum); });
    report("dmt_history", [&] { return time_contact(s, dmt_history, dt, n, r, sum); });
    report("dmt_batch", [&] { return time_batch(s, dmt, n, r, sum); });
    report("dmt_history/soa", [&] { return time_soa(s, dmt_history, dt, n, r, false, sum); });
    report("dmt_history/soa_kernel", [&] { return time_soa(s, dmt_history, dt, n, r, true, sum); });
    report("hooke_history/pairs", [&] { return time_pairs(s, hooke_history, dt, n, r, sum); });
    report("dmt_history/pairs", [&] { return time_pairs(s, dmt_history, dt, n, r, sum); });
    report("dmt_history/pairs_gather",
           [&] { return time_pair_phases(s, dmt_history, dt, n, r, 1, sum); });
    report("dmt_history/pairs_contact",
           [&] { return time_pair_phases(s, dmt_history, dt, n, r, 2, sum); });
    report("hooke/plain",
           [&] { return time_plain_hooke(s, p["kn"], p["gn"], hooke_rate, p["mu"], n, r, sum); });
    report("dmt_history/1div", [&] {
      return time_contact(s, dmt_history, dt, n, r, sum, geometry_kind::one_division);
    });
    if (slip_steps > 0) {
      std::printf("# hooke_history\n");
      print_slip(s, hooke_history, dt, slip_steps);
      std::printf("# dmt_history\n");
      print_slip(s, dmt_history, dt, slip_steps);
    }
    if (only.empty())
      std::printf("# pairs vs scalar loop, 10 steps, max |difference|/max |value|: "
                  "hooke_history %.1e, dmt_history %.1e\n",
                  pairs_difference(s, hooke_history, dt, 10),
                  pairs_difference(s, dmt_history, dt, 10));
    std::printf("# checksum %.6e\n", checksum);
  } catch (const std::exception& e) {
    std::cerr << "yardstick_driver: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
