#include "bhydro/hydrostatics.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "bhydro/error.h"
#include "bhydro/wetted_surface.h"

namespace bhydro {
namespace {

TriangleMesh relativeTo(const TriangleMesh& mesh, const Vec3& origin) {
  TriangleMesh m = mesh;
  m.translate(-origin);
  return m;
}

}  // namespace

Hydrostatics computeHydrostatics(const TriangleMesh& mesh, const Vec3& cg, double rho, double g) {
  WettedSurfaceIntegrator integrator(relativeTo(mesh, cg));
  Pose pose;
  pose.position = cg;
  const auto I = integrator.calmWaterIntegrals(pose);
  if (!(I.volume > 0.0)) throw Error("mesh '" + mesh.name + "' has no part below the calm waterline z = 0");
  Hydrostatics h;
  h.cg = cg;
  h.volume = I.volume;
  h.center_of_buoyancy = I.volume_moment / I.volume;
  h.waterplane_area = I.waterplane_area;
  if (h.waterplane_area > 0.0) h.center_of_flotation = I.waterplane_first / h.waterplane_area;
  // Waterplane second moments about the centre of flotation.
  const Eigen::Vector2d f = h.center_of_flotation;
  h.waterplane_ixx = I.waterplane_second(1, 1) - h.waterplane_area * f.y() * f.y();
  h.waterplane_iyy = I.waterplane_second(0, 0) - h.waterplane_area * f.x() * f.x();
  h.bm_transverse = h.waterplane_ixx / h.volume;
  h.bm_longitudinal = h.waterplane_iyy / h.volume;
  const double zb_minus_zg = h.center_of_buoyancy.z() - cg.z();
  h.gm_transverse = h.bm_transverse + zb_minus_zg;
  h.gm_longitudinal = h.bm_longitudinal + zb_minus_zg;

  // Waterplane moments about the CG's vertical.
  const double A = h.waterplane_area;
  const double Sx = I.waterplane_first.x() - A * cg.x();
  const double Sy = I.waterplane_first.y() - A * cg.y();
  const double Ixx = I.waterplane_second(0, 0) - 2.0 * cg.x() * I.waterplane_first.x() + A * cg.x() * cg.x();
  const double Iyy = I.waterplane_second(1, 1) - 2.0 * cg.y() * I.waterplane_first.y() + A * cg.y() * cg.y();
  const double Ixy = I.waterplane_second(0, 1) - cg.x() * I.waterplane_first.y() - cg.y() * I.waterplane_first.x() +
                     A * cg.x() * cg.y();
  const double V = h.volume;
  const Vec3 b = h.center_of_buoyancy - cg;
  Mat6& C = h.stiffness;
  const double rg = rho * g;
  C(2, 2) = rg * A;
  C(2, 3) = C(3, 2) = rg * Sy;
  C(2, 4) = C(4, 2) = -rg * Sx;
  C(3, 3) = rg * (Iyy + V * b.z());
  C(3, 4) = C(4, 3) = -rg * Ixy;
  C(3, 5) = -rg * V * b.x();
  C(4, 4) = rg * (Ixx + V * b.z());
  C(4, 5) = -rg * V * b.y();
  return h;
}

Pose Equilibrium::pose() const {
  Pose p;
  p.position = Vec3(0, 0, heave);
  p.orientation = quaternionFromRollPitchYaw(roll, pitch, 0.0);
  return p;
}

Equilibrium solveEquilibrium(const TriangleMesh& mesh, const Vec3& cg, double mass, double rho, double g) {
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    std::ostringstream s;
    s << "mass must be positive, got " << mass << " kg";
    throw Error(s.str());
  }
  const double total_volume = mesh.signedVolume();
  if (rho * total_volume <= mass) {
    std::ostringstream s;
    s << "mesh '" << mesh.name << "': a mass of " << mass << " kg sinks (the whole hull displaces only "
      << rho * total_volume << " kg)";
    throw Error(s.str());
  }
  Vec3 lo, hi;
  mesh.boundingBox(lo, hi);
  const double L = (hi - lo).norm();
  WettedSurfaceIntegrator integrator(relativeTo(mesh, cg));
  WettedSurfaceOptions options;
  options.terms.dynamic = false;
  options.terms.quadratic = false;
  const WaveField calm;
  const double W = mass * g;
  auto residual = [&](const Eigen::Vector3d& q) {
    Pose pose;
    pose.position = cg + Vec3(0, 0, q[0]);
    pose.orientation = quaternionFromRollPitchYaw(q[1], q[2], 0.0);
    const Wrench w = integrator.integrate(pose, calm, 0.0, options);
    return Eigen::Vector3d((w.force.z() - W) / W, w.moment.x() / (W * L), w.moment.y() / (W * L));
  };
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  Equilibrium eq;
  Eigen::Vector3d r = residual(q);
  for (int it = 0; it < 100; ++it) {
    eq.iterations = it;
    if (r.norm() < 1e-12) break;
    Eigen::Matrix3d J;
    const double hstep[3] = {1e-6 * L, 1e-6, 1e-6};
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d qp = q, qm = q;
      qp[j] += hstep[j];
      qm[j] -= hstep[j];
      J.col(j) = (residual(qp) - residual(qm)) / (2.0 * hstep[j]);
    }
    Eigen::Vector3d dq = J.colPivHouseholderQr().solve(-r);
    if (!dq.allFinite()) dq = Eigen::Vector3d(-r[0] * 0.1 * L, 0, 0);
    // Limit the step: a tenth of the hull size in heave, 0.1 rad in angle; then halve until
    // the residual decreases.
    const double scale = std::max({1.0, std::abs(dq[0]) / (0.1 * L), std::abs(dq[1]) / 0.1, std::abs(dq[2]) / 0.1});
    dq /= scale;
    double lambda = 1.0;
    Eigen::Vector3d rn = residual(q + dq);
    while (rn.norm() > r.norm() && lambda > 1e-4) {
      lambda *= 0.5;
      rn = residual(q + lambda * dq);
    }
    q += lambda * dq;
    r = rn;
  }
  if (!(r.norm() < 1e-8)) {
    std::ostringstream s;
    s << "mesh '" << mesh.name << "': no hydrostatic equilibrium found for mass " << mass << " kg (residual "
      << r.norm() << ")";
    // Say why when the start explains it: a hull wholly under water that is lighter than the
    // water it displaces rises (no waterplane to find a floating position from), one wholly
    // above the water falls.
    Pose start;
    start.position = cg;
    const double displaced = rho * integrator.calmWaterIntegrals(start).volume;
    if (displaced >= rho * total_volume * (1.0 - 1e-9))
      s << ": the hull is wholly under water here and lighter than the water it displaces (its buoyancy when "
           "fully submerged exceeds its weight by "
        << (displaced - mass) * g << " N, " << displaced - mass
        << " kg): it would rise to the surface; give the mesh with the calm waterline z = 0 crossing it";
    else if (displaced <= 0.0)
      s << ": the hull is wholly above the water here; give the mesh with the calm waterline z = 0 crossing it";
    throw Error(s.str());
  }
  eq.heave = q[0];
  eq.roll = q[1];
  eq.pitch = q[2];
  eq.force_residual = std::abs(r[0]);
  return eq;
}

TriangleMesh meshAtEquilibrium(const TriangleMesh& mesh, const Vec3& cg, const Equilibrium& eq) {
  TriangleMesh m = mesh;
  const Pose p = eq.pose();
  for (auto& v : m.vertices) v = cg + p.position + p.orientation * (v - cg);
  return m;
}

}  // namespace bhydro
