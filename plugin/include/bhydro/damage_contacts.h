// Damage from collisions in game scenes (issue 10, item 4): after every substep the Bullet
// contact manifolds of each body whose scene gives it "damage" are walked; a contact whose
// normal impulse over the substep exceeds damage.impulse_threshold opens a hole of
// damage.hole_area to the sea (FloodingModel::openHole) at the contact point, into the
// compartment that contains it. docs/scene-format.md, "Damage at run time".
#pragma once

#include <string>
#include <vector>

#include "bhydro/flooding.h"
#include "bhydro/types.h"

namespace bhydro {

class FloatingBody;
class HydroWorld;

// A hole opened by a collision.
struct DamageHole {
  std::size_t body = 0;          // index in HydroWorld::bodies()
  int opening = -1;              // index of the hole in the body's FloodingModel (openingName, openingFlow)
  Vec3 point_mesh = Vec3::Zero();  // m, contact point, mesh coordinates of the body
  double area = 0.0;             // m^2
  double time = 0.0;             // s, when it opened
  double impulse = 0.0;          // N s, normal impulse of the contact that opened it
};

class DamageContacts {
 public:
  explicit DamageContacts(HydroWorld& world) : world_(world) {}

  // Watches body `body_index` of the world, which carries a FloodingModel (required).
  // `hole_spacing` (m): a contact closer than this to a hole already opened (or to a contact
  // point already found in no compartment) opens nothing, so that a collision held over several
  // substeps, or a body resting on the bed, opens one hole, not a storm of them. Default (< 0):
  // max(1 m, 4 hole radii), the hole radius sqrt(hole_area / pi).
  void watch(std::size_t body_index, const DamageDef& damage, double hole_spacing = -1.0);
  bool empty() const { return watched_.empty(); }

  // After a substep ending at `time`: walks the dispatcher's manifolds and opens the holes.
  void afterSubstep(double time);

  const std::vector<DamageHole>& holes() const { return holes_; }

 private:
  struct Watched {
    std::size_t body = 0;
    FloodingModel* flooding = nullptr;
    DamageDef damage;
    double spacing = 1.0;
    std::vector<Vec3> tried;  // mesh coordinates of contacts already handled (holes or none)
  };
  void contact(Watched& w, const Vec3& point_world, double impulse, double time);

  HydroWorld& world_;
  std::vector<Watched> watched_;
  std::vector<DamageHole> holes_;
};

}  // namespace bhydro
