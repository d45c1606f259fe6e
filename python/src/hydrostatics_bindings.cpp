// bhydro.hydrostatics: the dict of `bhydro hydrostatics --json` (apps/bhydro/cmd_hydrostatics.cpp),
// computed the same way (closed hull required, equilibrium first when a mass is given).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>

#include "bhydro/error.h"
#include "bhydro/hydrostatics.h"
#include "bindings.h"

namespace bhydro::python {

void bindHydrostatics(py::module_& m) {
  m.def(
      "hydrostatics",
      [](const py::object& mesh_or_path, std::optional<double> mass, const Vec3& cg, double density, double gravity) {
        MeshValidationOptions closed;
        closed.require_closed = true;  // hydrostatics of an open hull would be silently wrong
        MeshReport report;
        TriangleMesh mesh = meshArgument(mesh_or_path, closed, report);
        warn(report);
        py::dict out;
        Vec3 cg_now = cg;
        if (mass) {
          if (!(*mass > 0.0)) throw Error("hydrostatics: mass must be positive, got " + std::to_string(*mass));
          const Equilibrium eq = solveEquilibrium(mesh, cg, *mass, density, gravity);
          mesh = meshAtEquilibrium(mesh, cg, eq);
          py::dict e;
          e["heave"] = eq.heave;
          e["roll_deg"] = eq.roll * 180.0 / kPi;
          e["pitch_deg"] = eq.pitch * 180.0 / kPi;
          e["iterations"] = eq.iterations;
          e["relative_force_residual"] = eq.force_residual;
          out["equilibrium"] = e;
          cg_now = cg + Vec3(0, 0, eq.heave);
        }
        const Hydrostatics h = computeHydrostatics(mesh, cg_now, density, gravity);
        out["mesh"] = mesh.name;
        out["density"] = density;
        out["gravity"] = gravity;
        out["volume"] = h.volume;
        out["displacement_mass"] = density * h.volume;
        out["waterplane_area"] = h.waterplane_area;
        out["center_of_buoyancy"] = h.center_of_buoyancy;
        out["center_of_flotation"] = Eigen::Vector2d(h.center_of_flotation);
        out["cg"] = cg_now;
        out["bm_transverse"] = h.bm_transverse;
        out["bm_longitudinal"] = h.bm_longitudinal;
        out["gm_transverse"] = h.gm_transverse;
        out["gm_longitudinal"] = h.gm_longitudinal;
        out["stiffness"] = h.stiffness;
        return out;
      },
      py::arg("mesh"), py::arg("mass") = py::none(), py::arg("cg") = Vec3::Zero(), py::arg("density") = kDefaultDensity,
      py::arg("gravity") = kDefaultGravity, R"doc(
hydrostatics(mesh, mass=None, cg=(0, 0, 0), density=1025.0, gravity=9.81) -> dict

Hydrostatics of a closed hull (a Mesh or a mesh file) with calm water at z = 0 of its
coordinates, about the CG (mesh coordinates, m), as `bhydro hydrostatics --json`. With a mass
(kg), the free-floating equilibrium (heave, heel, trim) is solved first and everything is at
equilibrium. Keys: mesh, density, gravity, volume (m^3), displacement_mass (kg),
waterplane_area (m^2), center_of_buoyancy [3], center_of_flotation [2], cg [3] (at
equilibrium), bm_transverse, bm_longitudinal, gm_transverse, gm_longitudinal (m), stiffness
(6x6 array, N/m, N, N m/rad), and with a mass `equilibrium` {heave (m), roll_deg, pitch_deg,
iterations, relative_force_residual}. Raises bhydro.Error for an open mesh, a hull entirely
above water, a non-positive mass or a mass that sinks it.

    h = bhydro.hydrostatics("meshes/seed_cylinder_1.obj", mass=3199.5, cg=(0, 0, -0.515))
    h["stiffness"][2, 2]   # rho g A_wp, N/m)doc");
}

}  // namespace bhydro::python
