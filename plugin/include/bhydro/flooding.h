// Flooding of damaged bodies: compartments whose water keeps a horizontal free surface in the
// world (the quasi-static model of Spanos 2002 and Papanikolaou & Spanos 2003), openings through
// which water flows by Bernoulli's orifice law, edges over which it spills by the weir formula,
// and holes opened by collisions. docs/theory-flooding.md has the equations and their sources.
//
// Everything here is in the body's *mesh coordinates* unless a comment says world: the
// definitions are what a scene gives, and FloodingModel turns them with the body's pose.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "bhydro/force_model.h"
#include "bhydro/mesh.h"
#include "bhydro/wetted_surface.h"

namespace bhydro {

// A space inside the hull that water can fill.
struct CompartmentDef {
  std::string name;
  TriangleMesh mesh;             // closed, outward normals, mesh coordinates; inside the hull
  double permeability = 1.0;     // 0..1: the part of the volume water can fill
  double water_volume = 0.0;     // m^3 of water at the start (already times permeability)
  // Unvented compartment: its air is trapped and compressed isothermally (Ruponen 2007).
  bool vented = true;
  double air_pressure = 101325.0;  // Pa, absolute, of the trapped air at the start (unvented only)
};

// An orifice (a hole, a pipe, a door) between a compartment and the sea or another compartment.
struct OpeningDef {
  std::string name;
  std::string from;                      // compartment name; positive flow is into `from`
  std::string to = "sea";                // "sea" or a compartment name
  Vec3 position = Vec3::Zero();          // m, centre, mesh coordinates
  double area = 0.0;                     // m^2
  double discharge_coefficient = 0.6;    // C_d
  // > 0: a door or slot of this height (m) about `position`, vertical in the body; the flow is
  // integrated over its height, partly submerged included. 0: a small orifice at `position`.
  double height = 0.0;
  double opens_at = -std::numeric_limits<double>::infinity();   // s
  double closes_at = std::numeric_limits<double>::infinity();   // s
};

// An edge over which water spills (a deck edge, a sill, a bulwark top): weir formula.
struct WeirEdgeDef {
  std::string name;
  std::string from;                      // compartment; positive flow is into `from`
  std::string to = "sea";                // "sea" or a compartment name
  Vec3 a = Vec3::Zero();                 // m, crest end points, mesh coordinates
  Vec3 b = Vec3::Zero();
  double discharge_coefficient = 0.6;
};

// Holes opened by collisions (game scenes).
struct DamageDef {
  bool enabled = false;
  double impulse_threshold = std::numeric_limits<double>::infinity();  // N s, of one contact
  double hole_area = 0.0;                // m^2 of each hole opened
  double discharge_coefficient = 0.6;
};

struct FloodingDef {
  std::vector<CompartmentDef> compartments;
  std::vector<OpeningDef> openings;
  std::vector<WeirEdgeDef> edges;
  DamageDef damage;
  bool empty() const { return compartments.empty(); }
  // Throws bhydro::Error naming `source` and the field: an opening outside its compartment, an
  // open compartment mesh or one sticking out of `hull`, overlapping compartments, permeability
  // outside [0, 1], an unknown compartment, a negative area, negative water or more than fits,
  // a discharge coefficient outside (0, 1], closes_at not after opens_at, bad damage values.
  // `source` prefixes the field names: "scene 'a.json': bodies[0]" gives messages such as
  // "scene 'a.json': bodies[0].openings[1].position is [6, 0, -1], outside compartment 'hold'".
  // `hull` is in mesh coordinates. Tolerances: a point is on a surface within 1e-3 of the
  // compartment's bounding-box diagonal (openings, edges), 1e-4 of the hull's (compartments).
  void validate(const TriangleMesh& hull, const std::string& source) const;
};

// The water of one compartment at an instant (world axes).
struct CompartmentWaterState {
  double volume = 0.0;          // m^3 of water
  double level = 0.0;           // m, world z of its free surface (lowest point of the mesh when empty)
  Vec3 centroid = Vec3::Zero(); // m, world, centroid of the water volume
  double air_pressure = 0.0;    // Pa, gauge, of trapped air (0 when vented)
};

// The body force of all compartments' water and the flows through the openings.
// compute() returns the weight of the water (rho g V at each centroid, world axes, moment about
// the CG); endStep() advances the volumes by the flows over the substep, conserving water
// exactly (the sum of the flows times dt equals the sum of the volume changes).
class FloodingModel : public ForceModel {
 public:
  // `mesh_to_body`: the rigid motion from mesh coordinates to body axes (FloatingBody::meshToBody()).
  FloodingModel(FloodingDef def, const Pose& mesh_to_body, double density, double gravity);
  ~FloodingModel() override;

  std::string name() const override { return "flooding"; }
  Wrench compute(const ForceContext& context) override;
  void endStep(const ForceContext& context_at_end) override;
  // CSV channels: COMPARTMENT.volume (m^3), COMPARTMENT.level (m, world z), OPENING.flow (m^3/s,
  // positive into `from`) for every declared opening and edge, and with damage enabled
  // damage.holes (holes opened so far) and damage.flow (m^3/s, their summed flow into the body).
  std::vector<std::string> channelNames() const override;
  void channelValues(std::vector<double>& out) const override;

  const FloodingDef& definition() const;
  std::size_t compartmentCount() const;
  const CompartmentWaterState& compartment(std::size_t i) const;
  std::size_t openingCount() const;              // orifices then edges, holes appended
  const std::string& openingName(std::size_t i) const;
  double openingFlow(std::size_t i) const;       // m^3/s over the last substep, positive into `from`
  double compartmentCapacity(std::size_t i) const;  // m^3 of water that fits: permeability * volume
  double freeSurfaceArea(std::size_t i) const;   // m^2, of its water at the last solved pose
  double waterVolume() const;                    // m^3, in all compartments
  double seaInflowVolume() const;                // m^3 that came in from the sea since the start (net)
  // Sets compartment i's water (m^3) directly (analysis tools, tests); no flow is recorded.
  void setWaterVolume(std::size_t i, double volume);

  // Opens a hole to the sea at `point` (mesh coordinates) into the compartment that contains it.
  // Returns the new opening's index, or -1 when the point lies in no compartment.
  int openHole(const Vec3& point_mesh, double area, double time, double discharge_coefficient = 0.6);

  // For drawing: the water of compartment i (world axes) as a closed mesh (the compartment mesh
  // clipped below its level; the free surface is its top face).
  TriangleMesh waterMesh(std::size_t i, const Pose& body_pose) const;

 private:
  int addHole(int compartment, const Vec3& point_body, double area, double time, double discharge_coefficient);
  struct Impl;
  Impl* impl_;
};

}  // namespace bhydro
