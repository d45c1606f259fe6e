#include "shadow_map.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "bhydro/error.h"
#include "shaders.h"

namespace bhydro::render {

ShadowMap::ShadowMap(int size) : size_(size) {
  if (size < 64 || size > 8192) throw Error("shadow map size must be between 64 and 8192 texels");
  program_ = gl::buildProgram("shadow depth", shaders::kDepthVertex, shaders::kDepthFragment);
  model_location_ = glGetUniformLocation(program_, "uModel");
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
  // Linear filtering with comparison: each lookup is a bilinear blend of four depth tests.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float lit[4] = {1.0f, 1.0f, 1.0f, 1.0f};  // outside the map: lit
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, lit);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("OpenGL: the shadow-map framebuffer is incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::check("ShadowMap setup");
}

ShadowMap::~ShadowMap() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &texture_);
  glDeleteProgram(program_);
}

Eigen::Matrix4f ShadowMap::sunViewProjection(const Eigen::Vector3f& sun_dir, const Vec3& centre, double radius) {
  const Eigen::Vector3d d = sun_dir.cast<double>().normalized();
  const Eigen::Vector3d up = std::abs(d.z()) > 0.99 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d right = up.cross(d).normalized(), top = d.cross(right);
  // View: the eye 2 radii up the sun's direction from the centre, looking down -d.
  const Eigen::Vector3d eye = centre + 2.0 * radius * d;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = top.transpose();
  view.block<1, 3>(2, 0) = d.transpose();
  view(0, 3) = -right.dot(eye);
  view(1, 3) = -top.dot(eye);
  view(2, 3) = -d.dot(eye);
  // Orthographic box: x, y in [-r, r], depth from 0.5 r to 3.5 r in front of the eye.
  const double r = radius, n = 0.5 * radius, f = 3.5 * radius;
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 1.0 / r;
  ortho(1, 1) = 1.0 / r;
  ortho(2, 2) = -2.0 / (f - n);
  ortho(2, 3) = -(f + n) / (f - n);
  return (ortho * view).cast<float>();
}

void ShadowMap::begin(const Eigen::Matrix4f& light_view_proj) {
  light_view_proj_ = light_view_proj;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, size_, size_);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // Depth bias against self-shadowing ("acne"), growing with the slope seen from the sun.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 2.0f);
  glDisable(GL_CULL_FACE);
  glUseProgram(program_);
  glUniformMatrix4fv(glGetUniformLocation(program_, "uViewProj"), 1, GL_FALSE, light_view_proj.data());
}

void ShadowMap::setModel(const Eigen::Matrix4f& model) const {
  glUniformMatrix4fv(model_location_, 1, GL_FALSE, model.data());
}

void ShadowMap::end() { glDisable(GL_POLYGON_OFFSET_FILL); }

}  // namespace bhydro::render
