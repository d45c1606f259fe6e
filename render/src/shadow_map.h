// The sun's shadow map: the solids' depth seen from the sun through an orthographic projection
// that covers a sphere round the part of the scene the camera looks at (Williams, "Casting
// curved shadows on curved surfaces", SIGGRAPH 1978). Sampled with hardware depth comparison
// and bilinear percentage-closer filtering over a few taps (Reeves, Salesin & Cook 1987) in the
// solid and water shaders (shaders.cpp, shadowFactor()).
#pragma once

#include <Eigen/Core>

#include "bhydro/types.h"
#include "gl_api.h"

namespace bhydro::render {

class ShadowMap {
 public:
  explicit ShadowMap(int size);  // texels a side
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  // Orthographic view-projection looking along -sun_dir that holds the sphere (centre, radius).
  static Eigen::Matrix4f sunViewProjection(const Eigen::Vector3f& sun_dir, const Vec3& centre, double radius);

  // Binds the shadow framebuffer and the depth-only program with `light_view_proj`; the caller
  // then sets each mesh's model matrix (setModel) and draws its vertex array (position at
  // attribute 0). end() ends the pass; the caller binds its own framebuffer and viewport again.
  void begin(const Eigen::Matrix4f& light_view_proj);
  void setModel(const Eigen::Matrix4f& model) const;
  void end();

  GLuint texture() const { return texture_; }
  int size() const { return size_; }
  const Eigen::Matrix4f& lightViewProjection() const { return light_view_proj_; }

 private:
  int size_;
  GLuint fbo_ = 0, texture_ = 0, program_ = 0;
  GLint model_location_ = -1;
  Eigen::Matrix4f light_view_proj_ = Eigen::Matrix4f::Identity();
};

}  // namespace bhydro::render
