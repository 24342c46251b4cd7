// examples/oblique_collision.cpp: two frictional, cohesive spheres colliding at an angle.
//
//   oblique_collision [output_directory] [--rolling] [--speed V] [--angle DEG] [--spin W]
//
// For impact angles from 0 (head-on) to 89 degrees (grazing) prints how the pair rebounds: the
// rebound velocity along the line of centres and across it, the spins, the normal and tangential
// restitution, the kinetic energy kept, or that the pair stuck. Writes, to the output directory
// (default "."):
//   oblique_collision_rebound.csv      the table printed
//   oblique_collision_trajectory.csv   the whole trajectory of the collision at --angle (default 45)
//
// Units: d = 1 (particle diameter), m = 1 (mass of ONE particle), g = 1: forces in mg, lengths in
// d, times in sqrt(d/g), velocities in sqrt(gd), spins in sqrt(g/d).
//
// The contact (docs/models.md, "Hookean-JKR"; docs/contact.md, "Tangential friction"):
// Hookean-JKR with k_n = 2e5 mg/d, N_c = 100 mg, Q = 10;
// Cundall–Strack friction from cundall_strack::matching (k_t = (2/7) k_n, γ_t = γ_n), μ = 0.5,
// Thornton's Coulomb limit μ|N_el + 2 N_c| (the default); with --rolling also rolling resistance
// (rolling_sds: k_r = k_t/4, γ_r = 0, μ_r = 0.1). Two identical spheres, I = (2/5) m R², meet with
// relative speed V (default 2 sqrt(gd), about three times the head-on sticking velocity), i moving
// at angle θ to the line of centres at first touch, in the centre-of-mass frame; --spin gives
// sphere i an initial spin W about the axis normal to the plane of motion (default 0).
// Without it the two identical spheres always spin alike (ω_i = ω_j: the contact applies the same
// torque to both), so rolling resistance, which acts on ω_i − ω_j, has nothing to resist; with a
// spin it does.
//
// Integration: velocity Verlet with rotation (half kick, drift, forces from contact::evaluate at
// the new positions with the half-step velocities, half kick), at the law's
// recommended_time_step. A pair still in contact after 200 elastic half periods has stuck.
#include <cohesive/contact.hpp>
#include <cohesive/jkr_hooke.hpp>
#include <cohesive/rolling.hpp>
#include <cohesive/tangential.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using vec = cohesive::vector_t<double, 3>;
using law_type = cohesive::jkr_hooke<double>;
using friction_type = cohesive::cundall_strack<double, 3>;
using rolling_type = cohesive::rolling_sds<double, 3>;

constexpr double pi = 3.14159265358979323846;
constexpr double mass = 1.0;          // one particle
constexpr double radius = 0.5;        // d = 1
constexpr double inertia = 0.4 * mass * radius * radius;

struct sphere {
  vec x, v, w;
};

struct outcome {
  double angle = 0;
  bool stuck = false;
  double normal_rebound = 0;      // relative velocity along n at separation (> 0 receding)
  double tangential_rebound = 0;  // relative velocity of the centres across n, along the impact's t
  double slip_rebound = 0;        // relative velocity of the contact points along t
  double spin_i = 0, spin_j = 0;  // ω_z
  double normal_restitution = 0;  // normal_rebound / (V cos θ)
  double tangential_restitution = 0;  // −slip_rebound / slip at impact
  double energy_kept = 0;         // kinetic energy after / before
  double contact_time = 0;
};

double kinetic_energy(const sphere& a, const sphere& b) {
  return 0.5 * mass * (a.v.squaredNorm() + b.v.squaredNorm()) +
         0.5 * inertia * (a.w.squaredNorm() + b.w.squaredNorm());
}

/// One collision; writes the trajectory to `csv` when it is open.
template <class Contact>
outcome collide(const Contact& contact, const law_type& law, double speed, double angle_deg,
                double spin, double dt, std::FILE* csv) {
  const double a = angle_deg * pi / 180;
  // relative velocity u = v_i − v_j at angle θ to the line of centres n = e_x (i on the +x side)
  const vec u(-speed * std::cos(a), -speed * std::sin(a), 0);
  sphere si{vec(2 * radius, 0, 0), 0.5 * u, vec(0, 0, spin)};
  sphere sj{vec::Zero(), -0.5 * u, vec::Zero()};
  const double back = 4 * dt;  // start four steps before touching
  si.x -= back * si.v;
  sj.x -= back * sj.v;
  const double energy0 = kinetic_energy(si, sj);
  typename Contact::history_type history{};
  vec force = vec::Zero(), torque_i = vec::Zero(), torque_j = vec::Zero();
  const double t_el = pi * std::sqrt(0.5 * mass / law.stiffness());
  const long max_steps = static_cast<long>(200 * t_el / dt);
  bool touched = false;
  double t = 0, t_touch = 0;
  outcome out;
  out.angle = angle_deg;
  out.stuck = true;
  if (csv)
    std::fprintf(csv, "t,x_i,y_i,x_j,y_j,vx_i,vy_i,vx_j,vy_j,spin_i,spin_j,overlap,normal_force,"
                      "tangential_force,coulomb_limit,sliding,kinetic_energy\n");
  for (long k = 0; k < max_steps; ++k) {
    // velocity Verlet: half kick, drift, forces at the new positions, half kick
    si.v += 0.5 * dt / mass * force;
    sj.v -= 0.5 * dt / mass * force;
    si.w += 0.5 * dt / inertia * torque_i;
    sj.w += 0.5 * dt / inertia * torque_j;
    si.x += dt * si.v;
    sj.x += dt * sj.v;
    t += dt;
    const auto g = cohesive::make_geometry<double, 3>(si.x, sj.x, si.v, sj.v, si.w, sj.w, radius,
                                                      radius, mass, mass);
    const auto r = contact.evaluate(g, dt, history);
    force = r.force;
    torque_i = r.torque_i;
    torque_j = r.torque_j;
    si.v += 0.5 * dt / mass * force;
    sj.v -= 0.5 * dt / mass * force;
    si.w += 0.5 * dt / inertia * torque_i;
    sj.w += 0.5 * dt / inertia * torque_j;
    if (g.in_contact() && !touched) {
      touched = true;
      t_touch = t;
    }
    if (csv) {
      const vec ft = r.force - r.normal_force * g.normal;
      // the signed tangential force along the impact's tangent e_y, and the Coulomb limit
      const double limit = 0.5 * std::fabs(law.elastic_force(g.overlap) + 2 * law.adhesion());
      std::fprintf(csv, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.9g\n",
                   t, si.x.x(), si.x.y(), sj.x.x(), sj.x.y(), si.v.x(), si.v.y(), sj.v.x(), sj.v.y(),
                   si.w.z(), sj.w.z(), g.overlap, r.normal_force, ft.y(), g.in_contact() ? limit : 0.0,
                   g.in_contact() && ft.norm() >= limit * (1 - 1e-9) ? 1 : 0,
                   kinetic_energy(si, sj));
    }
    if (touched && !g.in_contact() && g.overlap_rate < 0) {
      // apart: the rebound, in the frame of the normal at separation
      const vec n = g.normal;
      const vec rel = si.v - sj.v;
      const vec tangent = vec(0, 1, 0) - n.y() * n;  // the impact's tangent, kept in the plane
      const vec t_hat = tangent / tangent.norm();
      out.stuck = false;
      out.normal_rebound = rel.dot(n);
      out.tangential_rebound = rel.dot(t_hat);
      out.slip_rebound = g.tangential_velocity.dot(t_hat);
      out.contact_time = t - t_touch;
      break;
    }
  }
  const double vn = speed * std::cos(a);
  // the contact points' slip along t at impact: u·e_y − R (ω_i + ω_j)_z (n = e_x)
  const double slip0 = u.y() - radius * spin;
  out.spin_i = si.w.z();
  out.spin_j = sj.w.z();
  out.energy_kept = kinetic_energy(si, sj) / energy0;
  if (!out.stuck) {
    out.normal_restitution = out.normal_rebound / vn;
    // restitution of the contact-point slip: +1 reversed fully, 0 rolling, −1 unchanged
    out.tangential_restitution = std::fabs(slip0) > 1e-12 ? -out.slip_rebound / slip0 : 0.0;
  }
  return out;
}

template <class Contact>
int run(const Contact& contact, const law_type& law, const fs::path& dir, double speed,
        double trajectory_angle, double spin) {
  const double dt = law.recommended_time_step(mass);
  std::printf("Hookean-JKR k_n = %g, N_c = %g, gamma_n = %.4g (Q = %.3g); cundall_strack k_t = %.5g, "
              "gamma_t = %.4g, mu = %g, Thornton limit\n",
              law.stiffness(), law.adhesion(), law.damping(), law.quality_factor(mass),
              contact.tangential().parameters().stiffness, contact.tangential().parameters().damping,
              contact.tangential().parameters().friction);
  std::printf("impact speed V = %g sqrt(gd), initial spin of i %g sqrt(g/d), dt = %.4g sqrt(d/g) "
              "(recommended_time_step)\n\n",
              speed, spin, dt);
  const fs::path table_path = dir / "oblique_collision_rebound.csv";
  std::FILE* table = std::fopen(table_path.string().c_str(), "w");
  if (!table) {
    std::fprintf(stderr, "oblique_collision: cannot write %s\n", table_path.string().c_str());
    return 1;
  }
  std::fprintf(table, "angle_deg,stuck,normal_rebound,tangential_rebound,slip_rebound,spin_i,spin_j,"
                      "normal_restitution,tangential_restitution,energy_kept,contact_time\n");
  std::printf("%6s %7s %10s %10s %10s %9s %9s %7s %7s %7s\n", "angle", "outcome", "v_n'", "v_t'",
              "slip'", "spin_i", "spin_j", "e_n", "e_t", "E'/E");
  const std::vector<double> angles = {0, 10, 20, 30, 40, 45, 50, 60, 70, 75, 80, 85, 89};
  for (double angle : angles) {
    const outcome o = collide(contact, law, speed, angle, spin, dt, nullptr);
    std::fprintf(table, "%g,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", o.angle, o.stuck ? 1 : 0,
                 o.normal_rebound, o.tangential_rebound, o.slip_rebound, o.spin_i, o.spin_j,
                 o.normal_restitution, o.tangential_restitution, o.energy_kept, o.contact_time);
    if (o.stuck)
      std::printf("%6g %7s %10s %10s %10s %9.4f %9.4f %7s %7s %7.4f\n", o.angle, "stuck", "-", "-", "-",
                  o.spin_i, o.spin_j, "-", "-", o.energy_kept);
    else
      std::printf("%6g %7s %10.5f %10.5f %10.5f %9.4f %9.4f %7.4f %7.4f %7.4f\n", o.angle, "rebound",
                  o.normal_rebound, o.tangential_rebound, o.slip_rebound, o.spin_i, o.spin_j,
                  o.normal_restitution, o.tangential_restitution, o.energy_kept);
  }
  std::fclose(table);
  const fs::path traj_path = dir / "oblique_collision_trajectory.csv";
  std::FILE* traj = std::fopen(traj_path.string().c_str(), "w");
  if (!traj) {
    std::fprintf(stderr, "oblique_collision: cannot write %s\n", traj_path.string().c_str());
    return 1;
  }
  const outcome o = collide(contact, law, speed, trajectory_angle, spin, dt, traj);
  std::fclose(traj);
  std::printf("\nv_n', v_t': relative velocity of the centres along and across the line of centres at\n"
              "separation; slip': of the contact points across it (spin included); e_n = v_n'/(V cos a);\n"
              "e_t = -slip'/slip at impact (1: the slip reverses fully, 0: rolling at separation,\n"
              "< 0: still sliding forwards); E'/E: kinetic energy kept, rotation included.\n");
  std::printf("\nwrote %s\nwrote %s (angle %g deg: %s)\n", table_path.string().c_str(),
              traj_path.string().c_str(), trajectory_angle, o.stuck ? "stuck" : "rebound");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    fs::path dir = ".";
    bool rolling = false;
    double speed = 2.0, angle = 45.0, spin = 0.0;
    for (int k = 1; k < argc; ++k) {
      const std::string arg = argv[k];
      if (arg == "--rolling") {
        rolling = true;
      } else if ((arg == "--speed" || arg == "--angle" || arg == "--spin") && k + 1 < argc) {
        (arg == "--speed" ? speed : arg == "--angle" ? angle : spin) = std::atof(argv[++k]);
      } else if (arg == "-h" || arg == "--help") {
        std::printf("usage: oblique_collision [output_directory] [--rolling] [--speed V] [--angle DEG] "
                    "[--spin W]\n");
        return 0;
      } else if (!arg.empty() && arg[0] == '-') {
        std::fprintf(stderr, "oblique_collision: unknown option %s (try --help)\n", arg.c_str());
        return 2;
      } else {
        dir = arg;
      }
    }
    if (!(speed > 0) || !(angle >= 0 && angle < 90) || !std::isfinite(spin)) {
      std::fprintf(stderr, "oblique_collision: need --speed > 0, 0 <= --angle < 90, a finite --spin\n");
      return 2;
    }
    fs::create_directories(dir);
    const law_type law = law_type::from_quality_factor(2e5, 100, 10, mass);
    const friction_type friction = friction_type::matching(law, 0.5);
    if (rolling) {
      const rolling_type roll(friction.parameters().stiffness / 4, 0, 0.1);
      std::printf("with rolling resistance: rolling_sds k_r = %.5g, gamma_r = 0, mu_r = 0.1\n",
                  roll.parameters().stiffness);
      return run(cohesive::contact<law_type, friction_type, rolling_type>(law, friction, roll), law, dir,
                 speed, angle, spin);
    }
    return run(cohesive::contact<law_type, friction_type>(law, friction), law, dir, speed, angle, spin);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "oblique_collision: %s\n", e.what());
    return 1;
  }
}
