// Cameras: a pinhole view (eye, target, field of view) and the rigs that move it over a clip:
// fixed, orbiting a point or a body, and following a body from behind with a lag.
#pragma once

#include <Eigen/Core>

#include "bhydro/render_def.h"
#include "bhydro_render/frame.h"

namespace bhydro::render {

struct Camera {
  Vec3 eye = Vec3(-20, -15, 8);
  Vec3 target = Vec3::Zero();
  Vec3 up = Vec3::UnitZ();
  double fov_y_deg = 45.0;
  double near_m = 0.1;
  double far_m = 5000.0;

  // OpenGL matrices (column-major float, right-handed, clip z in [-1, 1]).
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(double aspect) const;
  // Pixel position (x right, y down, origin at the top-left corner) of a world point and its
  // distance along the view axis; false when the point is behind the camera.
  bool project(const Vec3& world, int width, int height, Eigen::Vector2d& pixel) const;
};

// Moves a camera as the CameraDef says. Deterministic: the same sequence of update() calls
// gives the same cameras. Reads frames only.
class CameraRig {
 public:
  // Throws bhydro::Error when def.body names no body of `look`.
  CameraRig(const CameraDef& def, const SceneLook& look);
  // The camera at the frame's time; dt is the time since the last call (for the follow
  // camera's lag; the first call places it without lag).
  Camera update(const Frame& frame, double dt);

 private:
  Vec3 bodyPoint(const Frame& frame, double* yaw) const;
  CameraDef def_;
  int body_ = -1;
  bool started_ = false;
  Vec3 eye_ = Vec3::Zero();
  Vec3 target_ = Vec3::Zero();
};

}  // namespace bhydro::render
