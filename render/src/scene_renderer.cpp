#include "bhydro_render/scene_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "bhydro/error.h"
#include "gl_api.h"
#include "flooding_overlay.h"
#include "bhydro_render/splash_particles.h"
#include "bhydro_render/wave_foam.h"
#include "ocean_surface.h"
#include "shaders.h"
#include "shadow_map.h"
#include "thread_clock.h"

namespace bhydro::render {
namespace {

// Scene colours are sRGB display values; the shaders light in linear space and the framebuffer
// encodes back to sRGB (shaders.cpp). The sRGB transfer function (IEC 61966-2-1).
float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
Eigen::Vector3f linear(const std::array<float, 3>& c) {
  return Eigen::Vector3f(srgbToLinear(c[0]), srgbToLinear(c[1]), srgbToLinear(c[2]));
}

// Size of a sea-surface grid cell on the screen: small enough for the wave shapes and the
// per-vertex shading, large enough that llvmpipe's per-triangle cost stays low.
constexpr int kOceanCellPixels = 12;
// m below calm water (see the statics in render()).
constexpr double kInvisibleDepth = 5.0;

Eigen::Matrix4f poseMatrix(const Pose& pose) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = pose.orientation.toRotationMatrix();
  m.block<3, 1>(0, 3) = pose.position;
  return m.cast<float>();
}

// A triangle mesh on the GPU with flat shading: three vertices of its own per triangle
// (position, normal, colour; 9 floats each), so that boxes and panels keep sharp edges.
struct GpuMesh {
  GLuint vao = 0, vbo = 0;
  GLsizei count = 0;
  std::vector<float> data;

  void create() {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    for (int a = 0; a < 3; ++a) {
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 9 * sizeof(float),
                            reinterpret_cast<void*>(std::size_t(a) * 3 * sizeof(float)));
    }
    glBindVertexArray(0);
  }
  void destroy() {
    if (vbo) glDeleteBuffers(1, &vbo);
    if (vao) glDeleteVertexArrays(1, &vao);
  }
  // Geometry from `mesh`, colour per triangle from `color_of(triangle, corner)`.
  template <typename ColorOf>
  void fill(const TriangleMesh& mesh, ColorOf color_of) {
    data.resize(mesh.triangles.size() * 27);
    float* out = data.data();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      const Vec3 n = mesh.areaNormal(t).normalized();
      for (int c = 0; c < 3; ++c) {
        const Vec3& p = mesh.vertices[tri[c]];
        const Eigen::Vector3f col = color_of(t, c);
        const float v[9] = {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z()),
                            col.x(),      col.y(),      col.z()};
        std::copy(v, v + 9, out);
        out += 9;
      }
    }
    count = static_cast<GLsizei>(mesh.triangles.size() * 3);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(float), data.data(), GL_DYNAMIC_DRAW);
  }
  void draw() const {
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, count);
  }
};

// Vertex colours worth drawing: present and not all one colour (a mesh file without materials
// comes with the loader's uniform default, which must not hide the scene's colour).
bool hasOwnColors(const TriangleMesh& mesh) {
  if (mesh.vertex_colors.size() != mesh.vertices.size() || mesh.vertex_colors.empty()) return false;
  for (const auto& c : mesh.vertex_colors)
    if (c != mesh.vertex_colors.front()) return true;
  return false;
}

// A straight line as a camera-facing ribbon `pixels` wide (core-profile GL has no wide lines).
void appendRibbon(TriangleMesh& r, const Vec3& a, const Vec3& b, const Camera& camera, double pixel_angle,
                  double pixels) {
  const Vec3 mid = 0.5 * (a + b);
  Vec3 side = (b - a).cross(camera.eye - mid);
  if (side.norm() < 1e-12) return;
  side = side.normalized() * (0.5 * pixels * pixel_angle * (camera.eye - mid).norm());
  const int k = static_cast<int>(r.vertices.size());
  r.vertices.insert(r.vertices.end(), {a - side, a + side, b + side, b - side});
  r.triangles.push_back({k, k + 1, k + 2});
  r.triangles.push_back({k, k + 2, k + 3});
}

// RenderSettings::time_passes: each pass ends with glFinish(), so that its wall and CPU time
// (the whole process's: the main thread and llvmpipe's threads) are its own.
class PassClock {
 public:
  explicit PassClock(bool on) : on_(on) {}
  void start() {
    if (!on_) return;
    passes_.clear();
    glFinish();
    reset();
  }
  void mark(const char* name) {
    if (!on_) return;
    glFinish();
    const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0_).count();
    const double cpu = 1000.0 * double(std::clock() - cpu0_) / CLOCKS_PER_SEC;
    passes_.push_back({name, wall, cpu});
    reset();
  }
  const std::vector<PassTime>& passes() const { return passes_; }

 private:
  void reset() {
    wall0_ = std::chrono::steady_clock::now();
    cpu0_ = std::clock();
  }
  bool on_;
  std::vector<PassTime> passes_;
  std::chrono::steady_clock::time_point wall0_;
  std::clock_t cpu0_ = 0;
};

}  // namespace

RenderQuality parseRenderQuality(const std::string& text, const std::string& what) {
  if (text == "low") return RenderQuality::kLow;
  if (text == "medium") return RenderQuality::kMedium;
  if (text == "high") return RenderQuality::kHigh;
  throw Error(what + " must be low, medium or high, not '" + text + "'");
}

Rgb pressureColor(double f) {
  static const float stops[5][3] = {{0.05f, 0.15f, 0.90f}, {0.0f, 0.80f, 0.90f}, {0.10f, 0.85f, 0.20f},
                                    {0.95f, 0.90f, 0.10f}, {0.90f, 0.10f, 0.05f}};
  f = std::clamp(f, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(f));
  const float s = static_cast<float>(f - i);
  auto mix = [&](int c) { return static_cast<std::uint8_t>(255.0f * (stops[i][c] + (stops[i + 1][c] - stops[i][c]) * s)); };
  return {mix(0), mix(1), mix(2)};
}

struct SceneRenderer::Impl {
  std::shared_ptr<const SceneLook> look;
  std::unique_ptr<RenderContext> context;
  GLuint sky = 0, water = 0, solid = 0, spray = 0, depth_only = 0;
  GLuint spray_vao = 0, spray_vbo = 0;
  std::unique_ptr<ShadowMap> shadow;
  FoamField foam;
  SplashEmitter splashes;
  std::vector<BodyMotion> looks;
  std::vector<float> spray_data;
  double last_time = -1.0;
  bool detail = true, crest_foam = true, scene_depth = true, splash_on = true;
  // The solids, multisampled (textures read sample by sample by the water and the sky), and
  // the picture they compose at one sample a pixel, with its own depth (the water's).
  GLuint solid_fbo = 0, solid_color = 0, solid_depth = 0, picture_fbo = 0, picture_color = 0, picture_depth = 0;
  GLenum solid_target = GL_TEXTURE_2D;
  // The flat sea bed shaded by the water instead of drawn (a level plane under calm water).
  int bed = -1;
  double bed_z = 0.0;
  GLuint empty_vao = 0;
  GLuint ocean_vao = 0, ocean_vbo = 0, ocean_ibo = 0;
  int samples = 0;
  std::unique_ptr<OceanSurface> ocean;
  std::vector<GpuMesh> bodies, statics;
  GpuMesh waterline, moorings;
  GpuMesh flood_water, holes;  // compartment water and hole markers (flooding_overlay.h)
  std::vector<double> static_top;  // highest world z of each static body
  TriangleMesh waterline_mesh;
  double seabed_depth = 1e4;
  double pressure_scale = 0.0;
  PassClock clock;
  // Frames submitted and not yet collected (SceneRenderer::submit): each one's read-back goes
  // into a pixel-buffer object of its own, with a fence after it; `first_pending` is the oldest.
  GLuint readback[kFramesInFlight] = {};
  GLsync readback_done[kFramesInFlight] = {};
  double pending_pressure_scale[kFramesInFlight] = {};
  int first_pending = 0, pending = 0;
  double collected_pressure_scale = 0.0;
  CallerTimes caller;

  Impl(std::shared_ptr<const SceneLook> l, bool time_passes) : look(std::move(l)), clock(time_passes) {}
};

SceneRenderer::SceneRenderer(std::shared_ptr<const SceneLook> scene_look, const RenderSettings& settings)
    : impl_(std::make_unique<Impl>(std::move(scene_look), settings.time_passes)), settings_(settings) {
  if (!impl_->look) throw Error("SceneRenderer: no scene look");
  if (settings_.width < 16 || settings_.height < 16 || settings_.width > 8192 || settings_.height > 8192)
    throw Error("render size must be between 16 and 8192 pixels a side");
  auto& m = *impl_;
  m.context = createOffscreenContext();
  GLint max_samples = 0, max_color_samples = 0, max_depth_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &max_color_samples);
  glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &max_depth_samples);
  m.samples = std::clamp(settings_.samples, 0, std::max(0, int(std::min({max_samples, max_color_samples, max_depth_samples}))));
  const RenderQuality q = settings_.quality;
  m.detail = q != RenderQuality::kLow;
  m.crest_foam = settings_.foam && q != RenderQuality::kLow;
  m.scene_depth = q == RenderQuality::kHigh;
  if (settings_.shadows && q != RenderQuality::kLow)
    m.shadow = std::make_unique<ShadowMap>(q == RenderQuality::kHigh ? 2048 : 1024);
  m.splash_on = settings_.splashes && q != RenderQuality::kLow;

  const int w = settings_.width, h = settings_.height;
  // The solids: sRGB colour (blending and averaging in linear space, one encoding) and depth,
  // m.samples a pixel (a plain texture without multisampling).
  m.solid_target = m.samples > 0 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
  auto solid_texture = [&](GLenum format) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(m.solid_target, tex);
    if (m.samples > 0) {
      glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, m.samples, format, w, h, GL_TRUE);
    } else {
      const bool depth = format == GL_DEPTH_COMPONENT24;
      glTexImage2D(GL_TEXTURE_2D, 0, format, w, h, 0, depth ? GL_DEPTH_COMPONENT : GL_RGBA,
                   depth ? GL_UNSIGNED_INT : GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    return tex;
  };
  m.solid_color = solid_texture(GL_SRGB8_ALPHA8);
  m.solid_depth = solid_texture(GL_DEPTH_COMPONENT24);
  glGenFramebuffers(1, &m.solid_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m.solid_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, m.solid_target, m.solid_color, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, m.solid_target, m.solid_depth, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("OpenGL: the solids' framebuffer is incomplete");
  glGenFramebuffers(1, &m.picture_fbo);
  glGenRenderbuffers(1, &m.picture_color);
  glGenRenderbuffers(1, &m.picture_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, m.picture_color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_SRGB8_ALPHA8, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, m.picture_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, m.picture_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m.picture_color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m.picture_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("OpenGL: the picture framebuffer is incomplete");
  glGenVertexArrays(1, &m.spray_vao);
  glGenBuffers(1, &m.spray_vbo);
  glBindVertexArray(m.spray_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.spray_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);

  glGenBuffers(kFramesInFlight, m.readback);
  for (GLuint pbo : m.readback) {
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo);
    glBufferData(GL_PIXEL_PACK_BUFFER, GLsizeiptr(w) * h * 4, nullptr, GL_STREAM_READ);
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);

  glGenVertexArrays(1, &m.empty_vao);
  // About one grid cell per kOceanCellPixels squared.
  const int columns = std::clamp(settings_.width / kOceanCellPixels, 16, settings_.ocean_resolution);
  const int rows = std::clamp(int(columns * 0.75 * settings_.height / settings_.width) + 8, 16, settings_.ocean_resolution);
  m.ocean = std::make_unique<OceanSurface>(columns, rows, 4000.0);
  glGenVertexArrays(1, &m.ocean_vao);
  glGenBuffers(1, &m.ocean_vbo);
  glGenBuffers(1, &m.ocean_ibo);
  glBindVertexArray(m.ocean_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.ocean_vbo);
  glBufferData(GL_ARRAY_BUFFER, m.ocean->vertices().size() * sizeof(float), nullptr, GL_STREAM_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ocean_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, m.ocean->indices().size() * sizeof(unsigned), m.ocean->indices().data(),
               GL_STATIC_DRAW);
  constexpr GLsizei stride = OceanSurface::kFloatsPerVertex * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  glBindVertexArray(0);

  const SceneLook& look = *m.look;
  for (const BodyLook& body : look.bodies) {
    GpuMesh g;
    g.create();
    if (!body.hull) throw Error("SceneRenderer: body '" + body.name + "' has no hull mesh");
    const TriangleMesh& hull = *body.hull;
    const Eigen::Vector3f base = linear(body.color);
    const bool vc = hasOwnColors(hull);
    g.fill(hull, [&](std::size_t t, int c) { return vc ? linear(hull.vertex_colors[hull.triangles[t][c]]) : base; });
    m.bodies.push_back(g);
  }
  for (const StaticLook& s : look.statics) {
    GpuMesh g;
    g.create();
    if (!s.mesh) throw Error("SceneRenderer: static body '" + s.name + "' has no mesh");
    const TriangleMesh& mesh = *s.mesh;
    const Eigen::Vector3f base = linear(s.color);
    const bool vc = hasOwnColors(mesh);
    g.fill(mesh, [&](std::size_t t, int c) { return vc ? linear(mesh.vertex_colors[mesh.triangles[t][c]]) : base; });
    m.statics.push_back(g);
    double top = -1e300;
    for (const auto& v : mesh.vertices) top = std::max(top, s.pose.toWorld(v).z());
    m.static_top.push_back(top);
    if (s.plane && s.pose.position.z() < 0.0) m.seabed_depth = std::min(m.seabed_depth, -s.pose.position.z());
    // A level plane under calm water, not too deep to be seen: the sea bed, which the water
    // shades where its view ray meets it (half the screen not drawn as a solid).
    const bool level = (s.pose.orientation * Vec3::UnitZ()).z() > 1.0 - 1e-9;
    if (s.plane && level && top < 0.0 && top >= -kInvisibleDepth && (m.bed < 0 || top > m.bed_z)) {
      m.bed = int(m.statics.size()) - 1;
      m.bed_z = top;
    }
  }
  const double depth = look.water_depth;
  if (std::isfinite(depth)) m.seabed_depth = std::min(m.seabed_depth, depth);
  m.waterline.create();
  m.moorings.create();
  m.flood_water.create();
  m.holes.create();

  shaders::ProgramOptions o;
  o.samples = m.samples;
  o.shadows = m.shadow != nullptr;
  o.detail = m.detail;
  o.scene_depth = m.scene_depth;
  o.bed = m.bed >= 0;
  o.two_colour_reads = settings_.two_colour_reads;
  o.foam_streaks = q != RenderQuality::kLow || settings_.low_foam_streaks;
  m.sky = gl::buildProgram("sky", shaders::kSkyVertex, shaders::withHeader(shaders::kSkyFragment, o));
  m.water = gl::buildProgram("water", shaders::withHeader(shaders::kWaterVertex, o),
                             shaders::withHeader(shaders::kWaterFragment, o));
  m.solid = gl::buildProgram("solid", shaders::kSolidVertex, shaders::withHeader(shaders::kSolidFragment, o));
  m.spray = gl::buildProgram("spray", shaders::kSprayVertex, shaders::withHeader(shaders::kSprayFragment, o));
  m.depth_only = gl::buildProgram("solid depth", shaders::kDepthVertex, shaders::kDepthFragment);
  gl::check("SceneRenderer setup");
}

SceneRenderer::~SceneRenderer() {
  auto& m = *impl_;
  m.context->makeCurrent();
  for (auto& g : m.bodies) g.destroy();
  for (auto& g : m.statics) g.destroy();
  m.waterline.destroy();
  m.moorings.destroy();
  m.flood_water.destroy();
  m.holes.destroy();
  glDeleteBuffers(1, &m.ocean_vbo);
  glDeleteBuffers(1, &m.ocean_ibo);
  glDeleteVertexArrays(1, &m.ocean_vao);
  glDeleteVertexArrays(1, &m.empty_vao);
  glDeleteBuffers(1, &m.spray_vbo);
  glDeleteVertexArrays(1, &m.spray_vao);
  for (GLsync fence : m.readback_done)
    if (fence) glDeleteSync(fence);
  glDeleteBuffers(kFramesInFlight, m.readback);
  m.shadow.reset();
  for (GLuint program : {m.sky, m.water, m.solid, m.spray, m.depth_only}) glDeleteProgram(program);
  const GLuint framebuffers[] = {m.solid_fbo, m.picture_fbo}, textures[] = {m.solid_color, m.solid_depth},
               renderbuffers[] = {m.picture_color, m.picture_depth};
  glDeleteFramebuffers(2, framebuffers);
  glDeleteTextures(2, textures);
  glDeleteRenderbuffers(2, renderbuffers);
}

std::string SceneRenderer::contextDescription() const { return impl_->context->description(); }
int SceneRenderer::samples() const { return impl_->samples; }
double SceneRenderer::lastPressureScale() const { return impl_->collected_pressure_scale; }
int SceneRenderer::framesInFlight() const { return impl_->pending; }
const SceneRenderer::CallerTimes& SceneRenderer::callerTimes() const { return impl_->caller; }
std::size_t SceneRenderer::splashParticleCount() const { return impl_->splashes.particles().size(); }
const std::vector<PassTime>& SceneRenderer::passTimes() const { return impl_->clock.passes(); }

namespace {

void setCommon(GLuint program, const Eigen::Vector3f& sun, const Camera& camera) {
  glUseProgram(program);
  glUniform3fv(glGetUniformLocation(program, "uSunDir"), 1, sun.data());
  const Eigen::Vector3f eye = camera.eye.cast<float>();
  glUniform3fv(glGetUniformLocation(program, "uEye"), 1, eye.data());
  glUniform1f(glGetUniformLocation(program, "uFogDensity"), 1.0f / 3600.0f);
  glUniform1i(glGetUniformLocation(program, "uShadowMap"), 1);  // texture unit 1 (unit 2: scene depth)
}

// The shadow map's uniforms of a program in use, when there is one.
void setShadow(GLuint program, const ShadowMap* shadow) {
  if (!shadow) return;
  glUniformMatrix4fv(glGetUniformLocation(program, "uLightViewProj"), 1, GL_FALSE,
                     shadow->lightViewProjection().data());
  glUniform1f(glGetUniformLocation(program, "uShadowTexel"), 1.0f / float(shadow->size()));
}

void setMatrix(GLuint program, const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, m.data());
}

// The solids' samples for a program in use that composes over them (SOLIDS in shaders.cpp).
void setSolids(GLuint program) {
  glUniform1i(glGetUniformLocation(program, "uSolidDepth"), 2);
  glUniform1i(glGetUniformLocation(program, "uSolidColor"), 3);
}

}  // namespace

// The sun's shadow map: statics (not the deep ones) and bodies seen from the sun, over a sphere
// round what the camera looks at, as large as the view's near field.
void SceneRenderer::drawShadowMap(Impl& m, const Frame& frame, const Eigen::Vector3f& sun, const Camera& camera) {
  const double radius = std::clamp(0.8 * (camera.eye - camera.target).norm() + 8.0, 12.0, 80.0);
  m.shadow->begin(ShadowMap::sunViewProjection(sun, camera.target, radius));
  const auto& statics = m.look->statics;
  for (std::size_t i = 0; i < statics.size(); ++i) {
    // A plane (the sea bed) shades nothing above it, and would fill the whole map.
    if (m.static_top[i] < -kInvisibleDepth || statics[i].plane) continue;
    m.shadow->setModel(poseMatrix(statics[i].pose));
    m.statics[i].draw();
  }
  for (std::size_t i = 0; i < frame.bodies.size(); ++i) {
    m.shadow->setModel(poseMatrix(frame.bodies[i].pose));
    m.bodies[i].draw();
  }
  m.shadow->end();
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, m.shadow->texture());
  glActiveTexture(GL_TEXTURE0);
}

// The solids' depth into the picture's (which holds the water's), one sample a pixel, for
// what is drawn over the picture with depth testing: the spray, the pressure view's waterline.
void SceneRenderer::drawSolidsDepth(Impl& m, const Frame& frame, const Eigen::Matrix4f& view_proj) {
  glUseProgram(m.depth_only);
  setMatrix(m.depth_only, "uViewProj", view_proj);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_CULL_FACE);
  const auto& statics = m.look->statics;
  for (std::size_t i = 0; i < statics.size(); ++i) {
    if (m.static_top[i] < -kInvisibleDepth || statics[i].plane) continue;
    setMatrix(m.depth_only, "uModel", poseMatrix(statics[i].pose));
    m.statics[i].draw();
  }
  for (std::size_t i = 0; i < frame.bodies.size(); ++i) {
    setMatrix(m.depth_only, "uModel", poseMatrix(frame.bodies[i].pose));
    m.bodies[i].draw();
  }
  glDisable(GL_CULL_FACE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

// Splash droplets as point sprites after the sky (they do not write depth), blended.
void SceneRenderer::drawSpray(Impl& m, const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& sun, const Camera& camera,
                        int image_height) {
  const auto& particles = m.splashes.particles();
  if (particles.empty()) return;
  m.spray_data.clear();
  for (const auto& p : particles) {
    const float fade = float(std::clamp(1.0 - p.age / p.life, 0.0, 1.0));
    m.spray_data.insert(m.spray_data.end(), {float(p.position.x()), float(p.position.y()), float(p.position.z()),
                                             float(p.size), 0.85f * fade});
  }
  glBindBuffer(GL_ARRAY_BUFFER, m.spray_vbo);
  glBufferData(GL_ARRAY_BUFFER, m.spray_data.size() * sizeof(float), m.spray_data.data(), GL_STREAM_DRAW);
  setCommon(m.spray, sun, camera);
  setMatrix(m.spray, "uViewProj", view_proj);
  glUniform1f(glGetUniformLocation(m.spray, "uFocalPixels"),
              float(0.5 * image_height / std::tan(0.5 * camera.fov_y_deg * kPi / 180.0)));
  glEnable(GL_PROGRAM_POINT_SIZE);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(m.spray_vao);
  glDrawArrays(GL_POINTS, 0, GLsizei(particles.size()));
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDisable(GL_PROGRAM_POINT_SIZE);
}

// Holes open to the sea: dark discs facing the eye, lifted off the hull, with the solids (so the
// sea drawn after them tints those under water). The solid program is in use.
void SceneRenderer::drawHoles(Impl& m, const Frame& frame, const Camera& camera, int image_height) {
  const TriangleMesh discs = holeDiscs(frame.holes, camera, image_height);
  if (discs.triangles.empty()) return;
  m.holes.fill(discs, [](std::size_t, int) { return Eigen::Vector3f(0.01f, 0.01f, 0.012f); });
  glDisable(GL_CULL_FACE);
  glUniform1i(glGetUniformLocation(m.solid, "uUnlit"), 1);
  setMatrix(m.solid, "uModel", Eigen::Matrix4f::Identity());
  m.holes.draw();
  glUniform1i(glGetUniformLocation(m.solid, "uUnlit"), 0);
  glEnable(GL_CULL_FACE);
}

// The water in the compartments, after the sea and the sky: translucent and without the depth
// test, so that it shows through its own hull (a cut-away view), front faces only (each pixel
// blended once per surface); its top face, the free surface, catches the light.
void SceneRenderer::drawCompartmentWater(Impl& m, const Frame& frame) {
  const TriangleMesh& water = frame.compartment_water;
  if (water.triangles.empty()) return;
  m.flood_water.fill(water, [](std::size_t, int) { return linear({0.10f, 0.55f, 0.95f}); });
  glUseProgram(m.solid);
  glUniform1i(glGetUniformLocation(m.solid, "uUnlit"), 0);
  glUniform1f(glGetUniformLocation(m.solid, "uWetTop"), -1000.0f);
  glUniform1f(glGetUniformLocation(m.solid, "uTransparency"), 0.45f);
  setMatrix(m.solid, "uModel", Eigen::Matrix4f::Identity());
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  m.flood_water.draw();
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glUniform1f(glGetUniformLocation(m.solid, "uTransparency"), 0.0f);
}

Image SceneRenderer::render(const Frame& frame, const Camera& camera) {
  if (impl_->pending > 0)
    throw Error("SceneRenderer::render: a submitted frame has not been collected (collect() it first)");
  submit(frame, camera);
  return collect();
}

void SceneRenderer::submit(const Frame& frame, const Camera& camera) {
  auto& m = *impl_;
  const SceneLook& look = *m.look;
  if (frame.bodies.size() != look.bodies.size())
    throw Error("SceneRenderer: the frame at t = " + std::to_string(frame.time) + " s has " +
                std::to_string(frame.bodies.size()) + " bodies, the scene " + std::to_string(look.bodies.size()));
  if (m.pending >= kFramesInFlight)
    throw Error("SceneRenderer::submit: " + std::to_string(kFramesInFlight) +
                " frames are in flight already (collect() one first)");
  ThreadStopwatch stopwatch;
  m.context->makeCurrent();
  m.clock.start();
  const int w = settings_.width, h = settings_.height;
  const double el = settings_.sun_elevation_deg * kPi / 180.0, az = settings_.sun_azimuth_deg * kPi / 180.0;
  const Eigen::Vector3f sun(float(std::cos(el) * std::cos(az)), float(std::cos(el) * std::sin(az)), float(std::sin(el)));
  const Eigen::Matrix4f view_proj = camera.projection(double(w) / h) * camera.view();
  const double t = frame.time;
  const std::size_t body_count = look.bodies.size();
  const bool pressure = settings_.pressure_view && frame.has_pressure && frame.pressure.size() == body_count;
  static const WaveField kCalm;
  const WaveField& waves = look.waves ? *look.waves : kCalm;

  // The look effects' inputs: hulls and states; the time since the last frame.
  m.looks.resize(body_count);
  for (std::size_t i = 0; i < body_count; ++i) m.looks[i] = BodyMotion{look.bodies[i].hull.get(), frame.bodies[i]};
  const double frame_dt = m.last_time >= 0.0 && t > m.last_time && t - m.last_time < 0.5 ? t - m.last_time : 0.0;
  m.last_time = t;
  m.foam.update(m.looks, t);
  if (m.splash_on && frame_dt > 0.0) m.splashes.update(m.looks, waves, t, frame_dt);
  m.clock.mark("foam and splashes (CPU)");
  if (m.shadow) drawShadowMap(m, frame, sun, camera);
  m.clock.mark("shadow map");

  // The solids, multisampled. Their colour is read only where their depth says a solid was
  // drawn: only the depth is cleared.
  glBindFramebuffer(GL_FRAMEBUFFER, m.solid_fbo);
  glViewport(0, 0, w, h);
  glEnable(GL_FRAMEBUFFER_SRGB);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_CULL_FACE);
  m.clock.mark("clear");

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);

  // Solids.
  setCommon(m.solid, sun, camera);
  setMatrix(m.solid, "uViewProj", view_proj);
  setShadow(m.solid, m.shadow.get());
  glUniform1i(glGetUniformLocation(m.solid, "uUnlit"), 0);
  glUniform1f(glGetUniformLocation(m.solid, "uTransparency"), 0.0f);
  // Wet band: the splash zone up to about 0.6 of the significant crest height, 4 sqrt(m0) / 2
  // with m0 = sum A^2 / 2 (ramped), above a 5 cm film.
  double m0 = 0.0;
  for (const auto& c : waves.components()) m0 += 0.5 * c.amplitude * c.amplitude;
  const float wet_top = float(std::min(1.0, 0.05 + 0.6 * 2.0 * std::sqrt(m0) * waves.ramp(t)));
  glUniform1f(glGetUniformLocation(m.solid, "uWetTop"), wet_top);
  // Hulls and statics are closed and outward-oriented (validated meshes): their back faces
  // are never seen, and skipping them halves the rasteriser's work on solids.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  const auto& statics = look.statics;
  for (std::size_t i = 0; i < statics.size(); ++i) {
    // Deeper than kInvisibleDepth the water's tint and opacity leave under 2% of a solid's own
    // colour: a deep sea bed is shown by the water's depth colour instead, and not drawn.
    if (m.static_top[i] < -kInvisibleDepth) continue;
    // The sea bed is shaded by the water, and any plane under it is hidden.
    if (m.bed >= 0 && statics[i].plane && m.static_top[i] <= m.bed_z) continue;
    setMatrix(m.solid, "uModel", poseMatrix(statics[i].pose));
    m.statics[i].draw();
  }
  if (pressure) {
    // Mean pressure per hull triangle on one scale for all bodies; dry triangles grey.
    double pmax = 1000.0;
    for (const PressureLook& b : frame.pressure)
      for (double p : b.triangle_pressure) pmax = std::max(pmax, p);
    m.pressure_scale = pmax;
    for (std::size_t i = 0; i < body_count; ++i) {
      const std::vector<double>* tp = &frame.pressure[i].triangle_pressure;
      const TriangleMesh& hull = *look.bodies[i].hull;
      const bool have = tp->size() == hull.triangles.size();
      m.bodies[i].fill(hull, [&](std::size_t tri, int) {
        if (!have || (*tp)[tri] == 0.0) return linear({0.62f, 0.62f, 0.60f});
        const Rgb c = pressureColor((*tp)[tri] / pmax);
        return linear({c.r / 255.0f, c.g / 255.0f, c.b / 255.0f});
      });
    }
  }
  for (std::size_t i = 0; i < body_count; ++i) {
    setMatrix(m.solid, "uModel", poseMatrix(frame.bodies[i].pose));
    m.bodies[i].draw();
  }

  drawHoles(m, frame, camera, h);

  glDisable(GL_CULL_FACE);  // ribbons and the sea are seen from both sides
  // Mooring lines (point-to-point springs of the scene): taut lines orange, slack ones grey.
  {
    TriangleMesh lines;
    std::vector<Eigen::Vector3f> colors;
    const double pixel = 2.0 * std::tan(0.5 * camera.fov_y_deg * kPi / 180.0) / h;
    for (const MooringLine& line : frame.moorings) {
      const std::size_t before = lines.triangles.size();
      appendRibbon(lines, line.anchor, line.attach, camera, pixel, 2.5);
      for (std::size_t t = before; t < lines.triangles.size(); ++t)
        colors.push_back(line.taut ? linear({0.95f, 0.55f, 0.10f}) : linear({0.35f, 0.35f, 0.35f}));
    }
    if (!lines.triangles.empty()) {
      m.moorings.fill(lines, [&](std::size_t t, int) { return colors[t]; });
      glUniform1i(glGetUniformLocation(m.solid, "uUnlit"), 1);
      setMatrix(m.solid, "uModel", Eigen::Matrix4f::Identity());
      m.moorings.draw();
      glUniform1i(glGetUniformLocation(m.solid, "uUnlit"), 0);
    }
  }

  m.clock.mark("solids");

  // The picture, one sample a pixel: the water and then the sky compose each pixel from the
  // solids' samples (textures 2 and 3), so that only the solids are multisampled.
  glBindFramebuffer(GL_FRAMEBUFFER, m.picture_fbo);
  glClear(GL_DEPTH_BUFFER_BIT);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(m.solid_target, m.solid_depth);
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(m.solid_target, m.solid_color);
  glActiveTexture(GL_TEXTURE0);
  m.clock.mark("picture clear");

  // The sea over what lies beneath it: colour + beneath * transmittance, composed in the shader.
  // The pressure view keeps the hulls in sight: no foam.
  m.ocean->update(waves, t, camera.eye, view_proj.cast<double>().inverse(), pressure ? nullptr : &m.foam,
                  m.crest_foam);
  glBindBuffer(GL_ARRAY_BUFFER, m.ocean_vbo);
  glBufferSubData(GL_ARRAY_BUFFER, 0, m.ocean->usedVertexFloats() * sizeof(float), m.ocean->vertices().data());
  m.clock.mark("sea grid (CPU)");
  setCommon(m.water, sun, camera);
  setShadow(m.water, m.shadow.get());
  setMatrix(m.water, "uViewProj", view_proj);
  glUniform2f(glGetUniformLocation(m.water, "uInvDepth"), float(1.0 / camera.near_m),
              float(1.0 / camera.near_m - 1.0 / camera.far_m));
  glUniform1f(glGetUniformLocation(m.water, "uSeabedDepth"), float(m.seabed_depth));
  // The pressure view shows the hulls through a much clearer sea.
  glUniform1f(glGetUniformLocation(m.water, "uClarity"), pressure ? 0.12f : 1.0f);
  glUniform1f(glGetUniformLocation(m.water, "uTime"), float(t));
  {
    // Detail waves travel with the largest simulated component.
    Eigen::Vector2f wind(1.0f, 0.0f);
    double largest = 0.0;
    for (const auto& c : waves.components())
      if (c.amplitude > largest) {
        largest = c.amplitude;
        wind = Eigen::Vector2f(float(std::cos(c.heading)), float(std::sin(c.heading)));
      }
    if (m.detail) {
      const auto detail = shaders::detailWaves(wind.x(), wind.y(), t);
      float wave[4 * shaders::kDetailWaveCount], slope[2 * shaders::kDetailWaveCount];
      for (int i = 0; i < shaders::kDetailWaveCount; ++i) {
        const shaders::DetailWave& d = detail[std::size_t(i)];
        const float w4[4] = {d.k_dir[0], d.k_dir[1], d.phase, d.fade_length};
        std::copy(w4, w4 + 4, wave + 4 * i);
        std::copy(d.slope, d.slope + 2, slope + 2 * i);
      }
      glUniform4fv(glGetUniformLocation(m.water, "uDetailWave"), shaders::kDetailWaveCount, wave);
      glUniform2fv(glGetUniformLocation(m.water, "uDetailSlope"), shaders::kDetailWaveCount, slope);
    }
  }
  glUniform1f(glGetUniformLocation(m.water, "uPixelAngle"),
              float(2.0 * std::tan(0.5 * camera.fov_y_deg * kPi / 180.0) / h));
  glUniform1f(glGetUniformLocation(m.water, "uWetTop"), wet_top);
  glUniform1f(glGetUniformLocation(m.water, "uBedZ"), float(m.bed_z));
  if (m.bed >= 0) {
    const Eigen::Vector3f bed = linear(look.statics[std::size_t(m.bed)].color);
    glUniform3fv(glGetUniformLocation(m.water, "uBedColor"), 1, bed.data());
  }
  setSolids(m.water);
  glBindVertexArray(m.ocean_vao);
  glDrawElements(GL_TRIANGLES, GLsizei(m.ocean->usedIndexCount()), GL_UNSIGNED_INT, nullptr);
  m.clock.mark("sea");

  // Sky last, on the far plane, where nothing else was drawn: each pixel is shaded once.
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  setCommon(m.sky, sun, camera);
  setMatrix(m.sky, "uInvViewProj", view_proj.inverse());
  setSolids(m.sky);
  glBindVertexArray(m.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  m.clock.mark("sky");

  // What is drawn over the picture with depth testing needs the solids' depth in it too.
  if (!m.splashes.particles().empty() || pressure) drawSolidsDepth(m, frame, view_proj);
  drawSpray(m, view_proj, sun, camera, h);
  drawCompartmentWater(m, frame);

  if (pressure) {
    // The clipped waterline as camera-facing ribbons a few pixels wide, slightly lifted.
    TriangleMesh& r = m.waterline_mesh;
    r.vertices.clear();
    r.triangles.clear();
    const double pixel = 2.0 * std::tan(0.5 * camera.fov_y_deg * kPi / 180.0) / h;
    for (const PressureLook& b : frame.pressure)
      for (const auto& s : b.waterline)
        appendRibbon(r, s.a + Vec3(0, 0, 0.01), s.b + Vec3(0, 0, 0.01), camera, pixel, 3.6);
    if (!r.triangles.empty()) {
      m.waterline.fill(r, [](std::size_t, int) { return Eigen::Vector3f(1.0f, 0.08f, 0.85f); });
      glDepthFunc(GL_LEQUAL);
      glUseProgram(m.solid);
      glUniform1i(glGetUniformLocation(m.solid, "uUnlit"), 1);
      setMatrix(m.solid, "uModel", Eigen::Matrix4f::Identity());
      m.waterline.draw();
      glDepthFunc(GL_LESS);
    }
  }

  m.clock.mark("spray, compartments, waterline");

  // Read back into this frame's pixel-buffer object, bottom row first in GL. The copy is queued
  // behind the draws (llvmpipe does it with a shader of its own), the fence marks its end, and
  // the flush hands the frame to the rasteriser threads: nothing here waits for them.
  const int slot = (m.first_pending + m.pending) % kFramesInFlight;
  glDisable(GL_FRAMEBUFFER_SRGB);  // read the stored sRGB bytes as they are
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.picture_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, m.readback[slot]);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  if (m.readback_done[slot]) glDeleteSync(m.readback_done[slot]);
  m.readback_done[slot] = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  glFlush();
  gl::check("SceneRenderer::submit");
  m.pending_pressure_scale[slot] = m.pressure_scale;
  ++m.pending;
  m.clock.mark("read-back");
  stopwatch.lap(m.caller.draw_wall_s, m.caller.draw_cpu_s);
}

Image SceneRenderer::collect() {
  auto& m = *impl_;
  if (m.pending == 0) throw Error("SceneRenderer::collect: no frame has been submitted");
  ThreadStopwatch stopwatch;
  m.context->makeCurrent();
  const int slot = m.first_pending;
  const int w = settings_.width, h = settings_.height;
  // Wait for this frame's fence only (a later frame may still be drawn). The map then waits for
  // nothing: llvmpipe waits only for scenes that still reference the buffer, and the scene that
  // wrote it has finished.
  const GLenum waited = glClientWaitSync(m.readback_done[slot], GL_SYNC_FLUSH_COMMANDS_BIT, GLuint64(-1));
  if (waited == GL_WAIT_FAILED) throw Error("SceneRenderer::collect: waiting for the frame's read-back failed");
  glBindBuffer(GL_PIXEL_PACK_BUFFER, m.readback[slot]);
  const auto* rgba = static_cast<const std::uint8_t*>(glMapBufferRange(
      GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(w) * h * 4, GL_MAP_READ_BIT));
  if (!rgba) {
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    throw Error("SceneRenderer::collect: cannot map the frame's read-back buffer");
  }
  stopwatch.lap(m.caller.wait_wall_s, m.caller.wait_cpu_s);
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = &rgba[std::size_t(h - 1 - y) * w * 4];
    std::uint8_t* dst = &image.rgb[std::size_t(y) * w * 3];
    for (int x = 0; x < w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  gl::check("SceneRenderer::collect");
  m.collected_pressure_scale = m.pending_pressure_scale[slot];
  m.first_pending = (slot + 1) % kFramesInFlight;
  --m.pending;
  m.clock.mark("RGB conversion");
  stopwatch.lap(m.caller.convert_wall_s, m.caller.convert_cpu_s);
  return image;
}

}  // namespace bhydro::render
