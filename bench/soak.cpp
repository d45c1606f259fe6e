// Soak run (issue 15, item 5): 50 bodies in a 100-component steep sea by a pier, for a long
// simulated time (default 3 h), reporting what must never happen in a long run: non-finite states
// (must be none), bodies lost (through the sea bed or into the pier) and the energy balance.
// Not a timed test and not a Google Benchmark: one run, one report (docs/performance.md).
//
//   bhydro_soak [DURATION_S=10800] [--dt S] [--report-every S] [--drag Q] [--no-contacts] [--coarse]
//
// --drag Q: a quadratic drag of Q N s^2/m^2 in surge, sway and heave on every body (the scene's
// "drag" force, relative to the water at rest), for the question whether the kinetic energy's
// growth is the missing viscous and radiation damping (docs/development.md, "Soak").
// --no-contacts: the bodies far apart (20 m instead of 4-8 m), so that contacts between them
// play no part.
// --coarse: the coarsest hulls the generators make (box 1 x 1 x 1 cells: 12 triangles; cylinder
// 8 sides, one ring of each kind), so that the 3 h run fits in about half an hour of CPU
// (docs/performance.md, "Soak").
//
// Energy balance, summed over the bodies: the mechanical energy
//   E = sum_b ( 1/2 m |v|^2 + 1/2 w^T I_world w + m g z_cg )
// changes by the work of the hydrodynamic forces, W_hydro = int sum_b (F . v + M . w) dt
// (FloatingBody::lastWrenches, world axes about the CG, over each substep), plus the work of
// Bullet's own damping, contacts and integration error: residual = (E - E0) - W_hydro. The
// residual must stay non-positive up to integration error (damping and contacts only take
// energy out); E bounded over the run shows that nothing pumps energy in.
#include <btBulletDynamicsCommon.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "bhydro/error.h"
#include "bhydro/scene.h"

namespace {

using nlohmann::json;

constexpr double kDepth = 20.0;                                   // m, sea bed at z = -20
constexpr double kPierX = 25.0, kPierHalfX = 4.0, kPierHalfY = 30.0;  // m, pier: x in [21, 29]

json vec3(double x, double y, double z) { return json::array({x, y, z}); }

// 50 boxes and cylinders over a 40 m x 40 m area west of the pier, in a steep JONSWAP sea
// (Hs 3 m, Tp 6 s: Hs / lambda_p = 1/19) heading towards the pier.
json soakScene(double dt, double drag_quadratic, bool spread, bool coarse) {
  json s;
  s["water"] = {{"density", 1025.0}, {"depth", kDepth}};
  s["waves"] = {{"type", "irregular"}, {"spectrum", "jonswap"}, {"hs", 3.0},   {"tp", 6.0}, {"gamma", 3.3},
                {"components", 100},   {"seed", 15},            {"spreading", 6.0}, {"heading_deg", 0.0},
                {"ramp_s", 20.0}};
  s["dt"] = dt;
  s["duration"] = 1.0;
  json bodies = json::array();
  for (int i = 0; i < 50; ++i) {
    const double spacing = spread ? 5.0 : 1.0;
    const double x = spacing * (-20.0 + 4.0 * (i % 10) + 0.5 * std::sin(1.3 * i)) - (spread ? 160.0 : 0.0);
    const double y = spacing * (-18.0 + 8.0 * (i / 10) + 0.5 * std::cos(2.1 * i));
    json b = {{"name", "body" + std::to_string(i)},
              {"position", vec3(x, y, 0.0)},
              {"orientation_deg", vec3(0.0, 0.0, std::fmod(29.0 * i, 180.0))},
              {"damping", {{"linear", 0.02}, {"angular", 0.1}}},
              {"friction", 0.5},
              {"restitution", 0.05}};
    if (drag_quadratic > 0.0)
      b["forces"] = {{"drag", {{"quadratic", json::array({drag_quadratic, drag_quadratic, drag_quadratic, 0.0, 0.0, 0.0})}}}};
    if (i % 2 == 0) {  // a 3 m x 1.6 m x 1.2 m pontoon at half its depth
      b["mesh"] = {{"generator", "box"}, {"length", 3.0}, {"beam", 1.6}, {"draft", 0.6}, {"freeboard", 0.6},
                   {"nx", coarse ? 1 : 3}, {"ny", coarse ? 1 : 2}, {"nz", coarse ? 1 : 2}};
      b["mass"] = 3.0 * 1.6 * 0.6 * 1025.0;
    } else {  // a buoy: R 0.8 m, draft 0.8 m, freeboard 0.6 m
      b["mesh"] = {{"generator", "cylinder"}, {"radius", 0.8}, {"draft", 0.8}, {"freeboard", 0.6},
                   {"circumferential", coarse ? 8 : 16}, {"side_submerged", coarse ? 1 : 2},
                   {"side_above", coarse ? 1 : 2}, {"bottom_rings", coarse ? 1 : 2}, {"deck_rings", 1}};
      b["mass"] = 3.14159265358979 * 0.64 * 0.8 * 1025.0;
    }
    bodies.push_back(b);
  }
  s["bodies"] = bodies;
  s["static"] = json::array(
      {{{"name", "seabed"}, {"shape", "plane"}, {"position", vec3(0, 0, -kDepth)}},
       {{"name", "pier"}, {"shape", "box"}, {"size", vec3(2 * kPierHalfX, 2 * kPierHalfY, kDepth + 4.0)},
        {"position", vec3(kPierX, 0.0, -kDepth / 2 + 2.0)}}});
  return s;
}

struct Energy {
  double mechanical = 0.0;  // J, kinetic + potential
  double kinetic = 0.0;     // J
  double hydro_power = 0.0; // W
  double max_speed = 0.0;   // m/s, fastest CG
  double horizontal_kinetic = 0.0;                       // J, 1/2 m (vx^2 + vy^2)
  std::vector<std::pair<std::string, double>> power_by;  // W, per force component (lastWrenches)
  std::size_t fastest = 0;                               // index of the fastest body
};

Energy energyOf(const bhydro::HydroWorld& world, double gravity) {
  Energy e;
  for (const auto& body : world.bodies()) {
    const btRigidBody* rb = body->rigidBody();
    const double m = body->mass();
    const btVector3 v = rb->getLinearVelocity(), w = rb->getAngularVelocity();
    const btMatrix3x3 inv_i = rb->getInvInertiaTensorWorld();
    const btVector3 iw = inv_i.inverse() * w;
    const double kinetic = 0.5 * m * v.length2() + 0.5 * w.dot(iw);
    e.kinetic += kinetic;
    e.mechanical += kinetic + m * gravity * rb->getCenterOfMassPosition().z();
    e.horizontal_kinetic += 0.5 * m * (v.x() * v.x() + v.y() * v.y());
    if (v.length() > e.max_speed) {
      e.max_speed = v.length();
      e.fastest = std::size_t(&body - &world.bodies()[0]);
    }
    for (const auto& [name, wrench] : body->lastWrenches()) {
      const double power = wrench.force.x() * v.x() + wrench.force.y() * v.y() + wrench.force.z() * v.z() +
                           wrench.moment.x() * w.x() + wrench.moment.y() * w.y() + wrench.moment.z() * w.z();
      e.hydro_power += power;
      bool found = false;
      for (auto& [n, p] : e.power_by)
        if (n == name) {
          p += power;
          found = true;
        }
      if (!found) e.power_by.emplace_back(name, power);
    }
  }
  return e;
}

bool finiteState(const btRigidBody* rb) {
  const btVector3 p = rb->getCenterOfMassPosition(), v = rb->getLinearVelocity(), w = rb->getAngularVelocity();
  const btQuaternion q = rb->getOrientation();
  for (double c : {p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z(), q.x(), q.y(), q.z(), q.w()})
    if (!std::isfinite(c)) return false;
  return true;
}

// Lost: the CG below the sea bed or inside the pier.
bool lost(const btRigidBody* rb) {
  const btVector3 p = rb->getCenterOfMassPosition();
  const bool under_seabed = p.z() < -kDepth;
  const bool in_pier = std::abs(p.x() - kPierX) < kPierHalfX && std::abs(p.y()) < kPierHalfY && p.z() < 2.0;
  return under_seabed || in_pier;
}

}  // namespace

int main(int argc, char** argv) {
  double duration = 3.0 * 3600.0, dt = 0.01, report_every = 600.0, drag = 0.0;
  bool spread = false, coarse = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--dt" && a + 1 < argc) {
      dt = std::atof(argv[++a]);
    } else if (arg == "--report-every" && a + 1 < argc) {
      report_every = std::atof(argv[++a]);
    } else if (arg == "--drag" && a + 1 < argc) {
      drag = std::atof(argv[++a]);
    } else if (arg == "--no-contacts") {
      spread = true;
    } else if (arg == "--coarse") {
      coarse = true;
    } else if (!arg.empty() && arg[0] != '-') {
      duration = std::atof(arg.c_str());
    } else {
      std::fprintf(stderr, "usage: bhydro_soak [DURATION_S=10800] [--dt S] [--report-every S] [--drag Q] [--no-contacts] [--coarse]\n");
      return 2;
    }
  }
  if (!(duration > 0) || !(dt > 0) || !(report_every > 0)) {
    std::fprintf(stderr, "bhydro_soak: duration, --dt and --report-every must be positive\n");
    return 2;
  }
  try {
    bhydro::SceneDef def = bhydro::parseScene(soakScene(dt, drag, spread, coarse).dump(), "soak (bench/soak.cpp)");
    bhydro::Simulation sim(def);
    const double g = -def.gravity.z();
    const auto wall0 = std::chrono::steady_clock::now();
    const Energy e0 = energyOf(sim.hydro(), g);
    double e_min = e0.mechanical, e_max = e0.mechanical, hydro_work = 0.0, residual_max = 0.0;
    std::vector<std::pair<std::string, double>> work_by;  // J, per force component
    long non_finite = 0;
    double fastest_speed = 0.0, fastest_time = 0.0;  // m/s, s: the fastest CG of the whole run
    std::string fastest_name;
    std::vector<bool> was_lost(sim.hydro().bodies().size(), false);
    int lost_count = 0;
    const long steps = std::lround(duration / dt), report_steps = std::max(1L, std::lround(report_every / dt));
    std::size_t triangles = 0;
    for (const auto& body : sim.hydro().bodies()) triangles += body->hull().triangles.size();
    std::printf("soak: %zu bodies (%zu hull triangles in all), %d wave components, dt %.4g s, %.0f s simulated (%ld steps)\n",
                sim.hydro().bodies().size(), triangles, def.waves.irregular.components, dt, duration, steps);
    std::printf("%10s %14s %14s %14s %14s %10s %6s %10s\n", "t (s)", "E - E0 (J)", "kinetic (J)", "W_hydro (J)",
                "residual (J)", "v_max m/s", "lost", "wall (s)");
    for (long n = 1; n <= steps; ++n) {
      sim.step();
      const Energy e = energyOf(sim.hydro(), g);
      hydro_work += e.hydro_power * dt;
      for (const auto& [name, power] : e.power_by) {
        bool found = false;
        for (auto& [n, w] : work_by)
          if (n == name) {
            w += power * dt;
            found = true;
          }
        if (!found) work_by.emplace_back(name, power * dt);
      }
      if (e.max_speed > fastest_speed) {
        fastest_speed = e.max_speed;
        fastest_time = sim.time();
        fastest_name = sim.hydro().bodies()[e.fastest]->name();
      }
      e_min = std::min(e_min, e.mechanical);
      e_max = std::max(e_max, e.mechanical);
      residual_max = std::max(residual_max, e.mechanical - e0.mechanical - hydro_work);
      const auto& bodies = sim.hydro().bodies();
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        if (!finiteState(bodies[b]->rigidBody())) ++non_finite;
        if (!was_lost[b] && lost(bodies[b]->rigidBody())) {
          was_lost[b] = true;
          ++lost_count;
          std::printf("  lost %s at t = %.2f s\n", bodies[b]->name().c_str(), sim.time());
        }
      }
      if (n % report_steps == 0 || n == steps) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        std::printf("%10.1f %14.5g %14.5g %14.5g %14.5g %10.3g %6d %10.1f\n", sim.time(), e.mechanical - e0.mechanical,
                    e.kinetic, hydro_work, e.mechanical - e0.mechanical - hydro_work, e.max_speed, lost_count, wall);
        const btRigidBody* fast = bodies[e.fastest]->rigidBody();
        const btVector3 p = fast->getCenterOfMassPosition(), v = fast->getLinearVelocity();
        std::printf("%10s horizontal kinetic %.4g J; fastest %s at (%.1f, %.1f, %.2f) m, v (%.2f, %.2f, %.2f) m/s; work by",
                    "", e.horizontal_kinetic, bodies[e.fastest]->name().c_str(), p.x(), p.y(), p.z(), v.x(), v.y(),
                    v.z());
        for (const auto& [name, w] : work_by) std::printf(" %s %.4g J", name.c_str(), w);
        std::printf("\n");
        std::fflush(stdout);
      }
    }
    std::printf("soak work by force over the run:");
    for (const auto& [name, w] : work_by) std::printf(" %s %.4g J", name.c_str(), w);
    std::printf("; fastest body of the run: %s at %.3g m/s (t = %.1f s)\n", fastest_name.c_str(), fastest_speed,
                fastest_time);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::printf("soak result: %.0f s simulated in %.1f s wall (%.2f x real time); non-finite body states %ld; "
                "bodies lost %d; E - E0 in [%.4g, %.4g] J; W_hydro %.4g J; residual at the end %.4g J, largest %.4g J\n",
                duration, wall, duration / wall, non_finite, lost_count, e_min - e0.mechanical, e_max - e0.mechanical,
                hydro_work, sim.hydro().bodies().empty() ? 0.0 : energyOf(sim.hydro(), g).mechanical - e0.mechanical - hydro_work,
                residual_max);
    return (non_finite == 0 && lost_count == 0) ? 0 : 1;
  } catch (const bhydro::Error& e) {
    std::fprintf(stderr, "bhydro_soak: %s\n", e.what());
    return 1;
  }
}
