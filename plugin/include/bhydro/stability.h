// Large-angle static stability of a floating hull, intact and damaged: the righting-lever curve
// GZ(heel) free to sink and trim, the damaged equilibrium, GM, the downflooding angle and the
// general criteria of IMO's Intact Stability Code 2008 (Part A, 2.2). docs/theory-stability.md
// has the equations and their sources.
//
// The hull is held at a heel angle phi about the heel axis; its sinkage and trim are solved so
// that the buoyancy balances the total weight and the trim moment vanishes (exact clipped-hull
// volume integrals, WettedSurfaceIntegrator::calmWaterIntegrals). Damaged compartments are
// either open to the sea (lost buoyancy: the compartment's volume below the outside waterplane,
// times its permeability, is taken from the buoyancy at every heel and trim) or hold their
// water (added weight: the water keeps a horizontal free surface inside the compartment, its
// weight acts at the water's centroid, which moves as the hull heels: the free-surface effect).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "bhydro/flooding.h"
#include "bhydro/mesh.h"

namespace bhydro {

enum class HeelAxis {
  Roll,  // about the hull's x axis
  Auto,  // about the waterplane's principal axis of least initial stability (smaller GM)
};

enum class FloodingMethod {
  LostBuoyancy,  // flooded compartments open to the sea: their volume below z = 0 loses its buoyancy
  AddedWeight,   // flooded compartments hold a fixed volume of water with a horizontal free surface
};

struct StabilityDef {
  // Closed hull, outward normals. Its coordinates are the reference position: calm water is z = 0
  // of them (a scene's body placed at its `position` and `orientation_deg`).
  TriangleMesh hull;
  double mass = 0.0;                          // kg, the body without any compartment water
  Vec3 cg = Vec3::Zero();                     // m, centre of gravity of `mass`, hull coordinates
  double density = kDefaultDensity;           // kg/m^3
  double gravity = kDefaultGravity;           // m/s^2
  // Every compartment of the body (hull coordinates). Those not in `flooded` hold their
  // water_volume as a slack tank (added weight with its free surface) in every condition.
  std::vector<CompartmentDef> compartments;
  // Openings of the body. Those to "sea" from a compartment that is not flooded and that lie above
  // the water at the equilibrium become downflooding points.
  std::vector<OpeningDef> openings;
  std::vector<std::string> flooded;           // names of the damaged compartments (empty: intact)
  // How the damaged compartments are treated. AddedWeight: a flooded compartment's water is its
  // water_volume when > 0, otherwise the volume it holds at the lost-buoyancy equilibrium (the
  // water up to the sea's level: the classical added-weight condition).
  FloodingMethod method = FloodingMethod::LostBuoyancy;
  HeelAxis axis = HeelAxis::Roll;
  Vec3 reference_point = Vec3::Zero();        // m, hull coordinates: the sinkage is its downward motion
};

// One point of the GZ curve: the hull free to sink and trim at a held heel.
struct HeeledFloatation {
  double heel = 0.0;      // rad, about the heel axis
  double gz = 0.0;        // m, righting lever: righting moment / (g total mass); positive restores
  double sinkage = 0.0;   // m, downward displacement of the reference point from the reference position
  double trim = 0.0;      // rad, about the transverse axis (pitch, bow down positive as roll-pitch-yaw)
  double righting_moment = 0.0;  // N m
};

struct StabilityCriterion {
  std::string name;       // e.g. "area 0-30 deg"
  std::string unit;       // "m rad", "m", "deg"
  double value = std::numeric_limits<double>::quiet_NaN();  // NaN: the heel range does not reach it
  double required = 0.0;
  bool pass = false;
  std::string source;     // the paragraph of the IS Code 2008
};

struct StabilityResult {
  std::vector<HeeledFloatation> curve;   // one per requested heel
  HeeledFloatation equilibrium;          // free heel: gz = 0
  // GM at the equilibrium: the slope dGZ/dphi of the curve (free sinkage and trim) there. It
  // contains the free-surface effect of every slack compartment: the "GM corrected for free
  // surfaces" (GM_f) of the IS Code, not the solid GM.
  double gm = 0.0;                       // m
  double axis_angle = 0.0;               // rad, heel axis direction from the hull's x axis
  double total_mass = 0.0;               // kg, body + retained water (lost buoyancy: body only)
  double downflooding_angle = std::numeric_limits<double>::infinity();  // rad (inf: none)
  std::string downflooding_opening;      // the opening that immerses first
  std::vector<double> water_volume;      // m^3 per compartment at the equilibrium (flooded or held)
  std::vector<StabilityCriterion> criteria;
};

// The stability calculator of one hull and loading condition.
class StabilityAnalysis {
 public:
  // Throws bhydro::Error for a mass that is not positive, an unknown flooded compartment, a
  // permeability outside [0, 1], water that does not fit its compartment, or a body that sinks
  // (saying how much buoyancy is missing).
  explicit StabilityAnalysis(StabilityDef def);
  ~StabilityAnalysis();
  StabilityAnalysis(const StabilityAnalysis&) = delete;
  StabilityAnalysis& operator=(const StabilityAnalysis&) = delete;

  // The hull at `heel` (rad), free to sink and trim. Throws when no floating position is found.
  HeeledFloatation atHeel(double heel);
  // The free-floating equilibrium (heel, sinkage and trim all free).
  HeeledFloatation equilibrium();
  // GZ curve, equilibrium, GM, downflooding angle and IS Code criteria for `heels` (rad,
  // increasing). The criteria need heels from 0 to 40 deg; those the range misses have NaN values.
  StabilityResult run(const std::vector<double>& heels);

  double axisAngle() const;   // rad
  double totalMass() const;   // kg

 private:
  struct Impl;
  Impl* impl_;
};

// Area under the curve y(x) from a to b (inside [x.front(), x.back()]), on the piecewise-cubic
// Hermite interpolant with finite-difference slopes, integrated exactly (3-point Gauss-Legendre).
double areaUnderCurve(const std::vector<double>& x, const std::vector<double>& y, double a, double b);

// The IS Code 2008 Part A 2.2 general criteria on a GZ curve (heel in rad, gz in m), with the
// initial GM (m) and the downflooding angle (rad, inf when none): areas 0-30, 0-min(40, f),
// 30-min(40, f); GZ at >= 30 deg; angle of maximum GZ; GM.
std::vector<StabilityCriterion> intactStabilityCriteria(const std::vector<double>& heel, const std::vector<double>& gz,
                                                        double gm, double downflooding_angle);

}  // namespace bhydro
