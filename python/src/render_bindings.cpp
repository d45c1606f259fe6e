// Simulation.render_frame (a numpy RGB image of the current state) and Simulation.render_clip
// (bhydro render), through the OSMesa renderer (render/).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "bhydro/error.h"
#include "bindings.h"
#include "simulation_handle.h"
#if defined(BHYDRO_HAVE_RENDER)
#include "bhydro_render/camera.h"
#include "bhydro_render/scene_renderer.h"
#include "bhydro_render_capture/clip_sources.h"
#include "bhydro_render_capture/frame_capture.h"
#endif

namespace bhydro::python {

#if defined(BHYDRO_HAVE_RENDER)
namespace {

// The renderer kept between frames: an OSMesa context and its buffers are costly to make.
struct FrameRenderer {
  render::RenderSettings settings;
  std::unique_ptr<render::SceneRenderer> renderer;
  std::unique_ptr<render::CameraRig> rig;
  std::shared_ptr<const render::SceneLook> look;
  double last_time = 0.0;
};

py::array_t<std::uint8_t> renderFrame(SimulationHandle& h, int width, int height, int samples, bool pressure,
                                      std::optional<Vec3> eye, std::optional<Vec3> target, double fov_deg) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw Error("render_frame: width and height must be in [16, 8192], got " + std::to_string(width) + "x" +
                std::to_string(height));
  if (samples < 0 || samples > 16) throw Error("render_frame: samples must be in [0, 16]");
  if (eye.has_value() != target.has_value()) throw Error("render_frame: give both eye and target, or neither");
  Simulation& sim = *h.sim;
  auto cache = std::static_pointer_cast<FrameRenderer>(h.renderer);
  const SceneDef& scene = sim.scene();
  if (!cache || cache->settings.width != width || cache->settings.height != height ||
      cache->settings.samples != samples || cache->settings.pressure_view != pressure) {
    if (pressure) render::enablePressureRecording(sim);
    cache = std::make_shared<FrameRenderer>();
    cache->settings.width = width;
    cache->settings.height = height;
    cache->settings.samples = samples;
    cache->settings.pressure_view = pressure;
    cache->settings.sun_elevation_deg = scene.render.sun_elevation_deg;
    cache->settings.sun_azimuth_deg = scene.render.sun_azimuth_deg;
    h.renderer.reset();  // one context at a time
    cache->look = render::captureLook(sim);
    cache->renderer = std::make_unique<render::SceneRenderer>(cache->look, cache->settings);
    cache->rig = std::make_unique<render::CameraRig>(scene.render.camera, *cache->look);
    cache->last_time = sim.time();
    h.renderer = cache;
  }
  const render::Frame frame = render::captureFrame(sim, cache->look);
  render::Camera camera = cache->rig->update(frame, sim.time() - cache->last_time);
  cache->last_time = sim.time();
  if (eye) {
    camera.eye = *eye;
    camera.target = *target;
    camera.fov_y_deg = fov_deg;
  }
  const render::Image image = cache->renderer->render(frame, camera);
  py::array_t<std::uint8_t> out({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(3)});
  std::copy(image.rgb.begin(), image.rgb.end(), out.mutable_data());
  return out;
}

py::dict renderClip(SimulationHandle& h, const py::object& out, int width, int height, double fps, double duration,
                    double start, int samples, std::optional<bool> pressure, const std::string& camera, bool progress) {
  render::ClipOptions o;
  o.out = pathArgument(out);
  o.width = width;
  o.height = height;
  o.fps = fps;
  o.duration = duration;
  o.start = start;
  o.samples = samples;
  o.pressure_view = pressure;
  o.camera_mode = camera;
  o.progress = progress;
  h.renderer.reset();  // one context at a time
  render::ClipReport r;
  {
    py::gil_scoped_release release;
    r = render::renderClip(*h.sim, o);
  }
  py::dict d;
  d["out"] = o.out;
  d["frames"] = r.frames;
  d["steps"] = r.steps;
  d["simulated_s"] = r.simulated_s;
  d["wall_s"] = r.wall_s;
  d["physics_s"] = r.physics_s;
  d["render_s"] = r.render_s;
  d["encode_s"] = r.encode_s;
  d["context"] = r.context;
  return d;
}

}  // namespace
#endif

void bindRender(py::module_& m) {
#if defined(BHYDRO_HAVE_RENDER)
  m.attr("has_render") = true;
  m.def("_render_frame", &renderFrame, py::arg("sim"), py::arg("width"), py::arg("height"), py::arg("samples"),
        py::arg("pressure"), py::arg("eye"), py::arg("target"), py::arg("fov_deg"));
  m.def("_render_clip", &renderClip, py::arg("sim"), py::arg("out"), py::arg("width"), py::arg("height"),
        py::arg("fps"), py::arg("duration"), py::arg("start"), py::arg("samples"), py::arg("pressure"),
        py::arg("camera"), py::arg("progress"));
#else
  m.attr("has_render") = false;
#endif
}

}  // namespace bhydro::python
