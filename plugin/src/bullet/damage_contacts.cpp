#include "bhydro/damage_contacts.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "bhydro/error.h"
#include "bhydro/hydro_world.h"

namespace bhydro {

void DamageContacts::watch(std::size_t body_index, const DamageDef& damage, double hole_spacing) {
  auto& bodies = world_.bodies();
  if (body_index >= bodies.size()) throw Error("damage: no body " + std::to_string(body_index));
  FloatingBody& body = *bodies[body_index];
  auto* flooding = body.findForceModel<FloodingModel>();
  if (!flooding)
    throw Error("body '" + body.name() + "': \"damage\" needs compartments for its holes to open into");
  if (!(damage.hole_area > 0.0))
    throw Error("body '" + body.name() + "': damage.hole_area must be positive");
  Watched w;
  w.body = body_index;
  w.flooding = flooding;
  w.damage = damage;
  w.spacing = hole_spacing >= 0.0 ? hole_spacing : std::max(1.0, 4.0 * std::sqrt(damage.hole_area / kPi));
  watched_.push_back(std::move(w));
}

void DamageContacts::contact(Watched& w, const Vec3& point_world, double impulse, double time) {
  // Contact point in mesh coordinates: the inverse of the mesh frame's pose in the world.
  const Pose mesh_pose = world_.bodies()[w.body]->meshPose();
  const Vec3 p = mesh_pose.orientation.conjugate() * (point_world - mesh_pose.position);
  for (const Vec3& q : w.tried)
    if ((q - p).norm() < w.spacing) return;
  w.tried.push_back(p);
  // openHole takes the compartment containing p or, p being on the hull just outside every
  // compartment, the nearest one within 1 % of its size (FloodingModel::openHole); none: no hole.
  const int opening = w.flooding->openHole(p, w.damage.hole_area, time, w.damage.discharge_coefficient);
  if (opening < 0) return;
  DamageHole h;
  h.body = w.body;
  h.opening = opening;
  h.point_mesh = p;
  h.area = w.damage.hole_area;
  h.time = time;
  h.impulse = impulse;
  holes_.push_back(h);
}

void DamageContacts::afterSubstep(double time) {
  if (watched_.empty()) return;
  btDispatcher* dispatcher = world_.dynamicsWorld()->getDispatcher();
  const auto& bodies = world_.bodies();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getNumContacts() == 0) continue;
    // The collision's impulse is that of the whole manifold (one pair of bodies) over the
    // substep: the sum of its points' normal impulses, so that the threshold does not depend on
    // how many points Bullet keeps; the hole opens at the point that took the largest share.
    double total = 0.0;
    int strongest = 0;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const double j = manifold->getContactPoint(c).getAppliedImpulse();
      total += j;
      if (j > manifold->getContactPoint(strongest).getAppliedImpulse()) strongest = c;
    }
    const btManifoldPoint& point = manifold->getContactPoint(strongest);
    for (Watched& w : watched_) {
      if (!(total > w.damage.impulse_threshold)) continue;
      const btRigidBody* rigid = bodies[w.body]->rigidBody();
      if (manifold->getBody0() == rigid) {
        const btVector3 p = point.getPositionWorldOnA();
        contact(w, Vec3(p.x(), p.y(), p.z()), total, time);
      } else if (manifold->getBody1() == rigid) {
        const btVector3 p = point.getPositionWorldOnB();
        contact(w, Vec3(p.x(), p.y(), p.z()), total, time);
      }
    }
  }
}

}  // namespace bhydro
