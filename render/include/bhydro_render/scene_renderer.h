// Draws a Simulation off-screen: sky, the sea surface from the simulation's own WaveField,
// floating bodies from their hull meshes with their colours, static bodies (sea bed, pier),
// and on request the engineer's view (hull triangles coloured by their mean pressure, the
// clipped waterline). Multisampled; reads the frame back as an RGB image. The renderer only
// reads the simulation: drawing never changes the physics.
#pragma once

#include <memory>
#include <string>

#include "bhydro/scene.h"
#include "bhydro_render/camera.h"
#include "bhydro_render/image.h"
#include "bhydro_render/render_context.h"

namespace bhydro::render {

struct RenderSettings {
  int width = 1280;
  int height = 720;
  int samples = 4;                  // multisampling (clamped to what the context offers)
  int ocean_resolution = 240;       // at most this many sea-surface grid vertices a side
  bool pressure_view = false;       // engineer's view; needs enablePressureRecording()
  double sun_elevation_deg = 30.0;
  double sun_azimuth_deg = 200.0;   // from +x towards +y
};

// Asks every body's Froude-Krylov model to record its triangle pressures and waterline, which
// the pressure view draws. Recording is output only: the forces are the same.
void enablePressureRecording(Simulation& sim);

// The pressure view's colour scale: 0 (blue) .. 1 (red) through cyan, green and yellow.
Rgb pressureColor(double fraction);

class SceneRenderer {
 public:
  SceneRenderer(const Simulation& sim, const RenderSettings& settings);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws the simulation's current state seen by `camera` and returns the picture.
  Image render(const Camera& camera);

  const RenderSettings& settings() const { return settings_; }
  std::string contextDescription() const;
  int samples() const;
  // Pressure mapped to the top of the scale in the last pressure-view frame, Pa.
  double lastPressureScale() const;

 private:
  struct Impl;
  static void drawHoles(Impl& m, const Camera& camera, int image_height);
  static void drawCompartmentWater(Impl& m);
  std::unique_ptr<Impl> impl_;
  RenderSettings settings_;
};

}  // namespace bhydro::render
