// Conversions between Bullet's and Eigen's vectors and quaternions, for the Bullet adapter only
// (Bullet built in double precision, BT_USE_DOUBLE_PRECISION: no precision is lost).
#pragma once

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

#include "bhydro/types.h"

namespace bhydro {

inline Vec3 toEigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
inline btVector3 toBullet(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Quat toEigen(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }
inline btQuaternion toBullet(const Quat& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }

}  // namespace bhydro
