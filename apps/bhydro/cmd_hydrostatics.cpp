// bhydro hydrostatics MESH [--mass KG] [--cg X,Y,Z] [--json]
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bhydro/error.h"
#include "bhydro/hydrostatics.h"
#include "cli_util.h"
#include "command_registry.h"

namespace bhydro::cli {
namespace {

struct Options {
  std::string mesh;
  double mass = 0.0;
  std::string cg;
  bool json = false;
  double density = kDefaultDensity;
  double gravity = kDefaultGravity;
  MeshTransformOptions transform;
};

nlohmann::json matrixJson(const Mat6& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

int run(const Options& o) {
  checkWaterOptions(o.density, o.gravity);
  MeshReport report;
  MeshValidationOptions closed;
  closed.require_closed = true;  // hydrostatics of an open hull would be silently wrong
  TriangleMesh mesh = loadMesh(o.mesh, &report, closed);
  for (const auto& w : report.warnings) std::cerr << "bhydro: warning: " << w << "\n";
  o.transform.apply(mesh);
  // With --mass the equilibrium is solved below, so only the placement is checked here.
  warnAboutWaterplane(mesh, 0.0, o.density, "mesh '" + o.mesh + "'");
  const Vec3 cg = o.cg.empty() ? Vec3::Zero() : parseVec3(o.cg, "--cg");
  nlohmann::json out;
  if (o.mass != 0.0) {
    if (!(o.mass > 0.0)) throw Error("--mass must be positive");
    const Equilibrium eq = solveEquilibrium(mesh, cg, o.mass, o.density, o.gravity);
    mesh = meshAtEquilibrium(mesh, cg, eq);
    out["equilibrium"] = {{"heave", eq.heave},
                          {"roll_deg", eq.roll * 180.0 / kPi},
                          {"pitch_deg", eq.pitch * 180.0 / kPi},
                          {"iterations", eq.iterations},
                          {"relative_force_residual", eq.force_residual}};
  }
  const Vec3 cg_now = o.mass != 0.0 ? Vec3(cg + Vec3(0, 0, out["equilibrium"]["heave"].get<double>())) : cg;
  const Hydrostatics h = computeHydrostatics(mesh, cg_now, o.density, o.gravity);
  out["mesh"] = o.mesh;
  out["density"] = o.density;
  out["gravity"] = o.gravity;
  out["volume"] = h.volume;
  out["displacement_mass"] = o.density * h.volume;
  out["waterplane_area"] = h.waterplane_area;
  out["center_of_buoyancy"] = {h.center_of_buoyancy.x(), h.center_of_buoyancy.y(), h.center_of_buoyancy.z()};
  out["center_of_flotation"] = {h.center_of_flotation.x(), h.center_of_flotation.y()};
  out["cg"] = {cg_now.x(), cg_now.y(), cg_now.z()};
  out["bm_transverse"] = h.bm_transverse;
  out["bm_longitudinal"] = h.bm_longitudinal;
  out["gm_transverse"] = h.gm_transverse;
  out["gm_longitudinal"] = h.gm_longitudinal;
  out["stiffness"] = matrixJson(h.stiffness);
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << std::setprecision(6);
  std::cout << "mesh                 " << o.mesh << " (" << mesh.triangleCount() << " triangles"
            << (report.closed ? ", closed" : ", OPEN") << ")\n";
  if (out.contains("equilibrium")) {
    const auto& e = out["equilibrium"];
    std::cout << "equilibrium          heave " << e["heave"].get<double>() << " m, roll "
              << e["roll_deg"].get<double>() << " deg, trim " << e["pitch_deg"].get<double>() << " deg\n";
  }
  std::cout << "volume               " << h.volume << " m^3 (" << o.density * h.volume << " kg)\n"
            << "waterplane area      " << h.waterplane_area << " m^2\n"
            << "centre of buoyancy   " << h.center_of_buoyancy.transpose() << " m\n"
            << "centre of flotation  " << h.center_of_flotation.transpose() << " m\n"
            << "CG                   " << cg_now.transpose() << " m\n"
            << "BM transverse        " << h.bm_transverse << " m,  GM transverse   " << h.gm_transverse << " m\n"
            << "BM longitudinal      " << h.bm_longitudinal << " m,  GM longitudinal " << h.gm_longitudinal << " m\n"
            << "stiffness about CG (N/m, N, N m/rad):\n";
  for (int i = 0; i < 6; ++i) {
    std::cout << "  ";
    for (int j = 0; j < 6; ++j) std::cout << std::setw(13) << h.stiffness(i, j);
    std::cout << "\n";
  }
  return 0;
}

const bool registered = registerCommand({"hydrostatics", "Hydrostatics and equilibrium of a hull in calm water",
                                         [](CLI::App& app) -> CommandRunner {
                                           auto o = std::make_shared<Options>();
                                           app.add_option("mesh", o->mesh, "Mesh file (calm water at z = 0)")
                                               ->required();
                                           app.add_option("--mass", o->mass, "Body mass, kg: solve equilibrium first");
                                           app.add_option("--cg", o->cg, "CG in mesh coordinates, X,Y,Z (m)");
                                           app.add_option("--density", o->density, "Water density, kg/m^3");
                                           app.add_option("--gravity", o->gravity, "Gravity, m/s^2");
                                           app.add_flag("--json", o->json, "Print JSON");
                                           o->transform.addTo(app);
                                           return [o] { return run(*o); };
                                         }});

}  // namespace
}  // namespace bhydro::cli
