#include "bhydro_render/camera.h"

#include <cmath>

#include "bhydro/error.h"

namespace bhydro::render {

Eigen::Matrix4f Camera::view() const {
  const Vec3 f = (target - eye).normalized();
  Vec3 s = f.cross(up);
  if (s.norm() < 1e-9) s = f.cross(Vec3::UnitY());  // looking straight down or up
  s.normalize();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m.cast<float>();
}

Eigen::Matrix4f Camera::projection(double aspect) const {
  const double t = 1.0 / std::tan(0.5 * fov_y_deg * kPi / 180.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = -(far_m + near_m) / (far_m - near_m);
  p(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

bool Camera::project(const Vec3& world, int width, int height, Eigen::Vector2d& pixel) const {
  const Eigen::Vector4d clip = projection(double(width) / height).cast<double>() * view().cast<double>() *
                               Eigen::Vector4d(world.x(), world.y(), world.z(), 1.0);
  if (clip.w() <= 0.0) return false;
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  pixel = Eigen::Vector2d((x + 1.0) * 0.5 * width, (1.0 - y) * 0.5 * height);
  return true;
}

CameraRig::CameraRig(const CameraDef& def, const SceneLook& look) : def_(def) {
  if (!def_.body.empty()) {
    body_ = look.bodyIndex(def_.body);
    if (body_ < 0) throw Error("camera: the scene has no body '" + def_.body + "'");
  }
}

Vec3 CameraRig::bodyPoint(const Frame& frame, double* yaw) const {
  if (yaw) {
    // Heading of the body's mesh x axis, so that "behind" means behind the bow.
    const Vec3 x = frame.meshPose(body_).orientation * Vec3::UnitX();
    *yaw = std::atan2(x.y(), x.x());
  }
  return frame.bodies[body_].pose.position;
}

Camera CameraRig::update(const Frame& frame, double dt) {
  Camera cam;
  cam.fov_y_deg = def_.fov_deg;
  const double t = frame.time;
  if (def_.mode == "fixed") {
    cam.eye = def_.position;
    cam.target = body_ >= 0 ? bodyPoint(frame, nullptr) : def_.target;
  } else if (def_.mode == "orbit") {
    const Vec3 centre = body_ >= 0 ? bodyPoint(frame, nullptr) : def_.target;
    const double a = (def_.start_deg + (def_.period_s > 0 ? 360.0 * t / def_.period_s : 0.0)) * kPi / 180.0;
    cam.target = centre;
    cam.eye = centre + Vec3(def_.radius * std::cos(a), def_.radius * std::sin(a), def_.height);
  } else {  // follow
    double yaw = 0.0;
    const Vec3 p = bodyPoint(frame, &yaw);
    const Vec3 eye = p + Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * def_.offset;
    // First-order lag on eye and target, so that the picture does not shake with the roll.
    const double k = (!started_ || def_.smoothing_s <= 0.0) ? 1.0 : 1.0 - std::exp(-dt / def_.smoothing_s);
    eye_ = started_ ? Vec3(eye_ + k * (eye - eye_)) : eye;
    target_ = started_ ? Vec3(target_ + k * (p - target_)) : p;
    cam.eye = eye_;
    cam.target = target_;
  }
  started_ = true;
  // Never below the water by accident: the renderer draws the sea from above.
  if (cam.eye.z() < 0.5) cam.eye.z() = 0.5;
  return cam;
}

}  // namespace bhydro::render
