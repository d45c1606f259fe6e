// 2D drawing over a rendered frame, on the CPU: time traces of body motions (the seed-paper
// cylinder's heave and pitch), the pressure view's colour scale, the title and the time, and
// text labels. Reads frames only.
#pragma once

#include <string>
#include <vector>

#include "bhydro/render_def.h"
#include "bhydro_render/frame.h"
#include "bhydro_render/image.h"

namespace bhydro::render {

// Text in stb_easy_font's 7-pixel font magnified `scale` times; (x, y) the top-left corner.
void drawText(Image& image, int x, int y, const std::string& text, Rgb color, int scale = 2);
// A line `thickness` pixels wide, blended with opacity a.
void drawLine(Image& image, double x0, double y0, double x1, double y1, Rgb color, float a = 1.0f,
              int thickness = 2);
void fillRect(Image& image, int x0, int y0, int x1, int y1, Rgb color, float a);

// The colour bar of the pressure view, 0 .. scale_pa, at the right edge.
void drawPressureLegend(Image& image, double scale_pa);

// The title and the time ("t = 12.3 s") at the top-left, white on a dark band; an empty title
// or show_time false leaves that one out.
void drawTitleAndTime(Image& image, const std::string& title, bool show_time, double time_s);

// The value of a trace quantity for body i of the frame: surge, sway, heave in m (CG
// position), roll, pitch, yaw in degrees of the mesh axes (docs/conventions.md). Throws
// bhydro::Error for an unknown quantity.
double traceValue(const Frame& frame, std::size_t body, const std::string& quantity);

// Time traces of body motions, recorded as the clip runs and drawn as small plots at the
// bottom-left of each frame.
class TraceOverlay {
 public:
  // Throws bhydro::Error for a trace of a body `look` does not have.
  TraceOverlay(const std::vector<TraceDef>& traces, const SceneLook& look, double window_s);
  bool empty() const { return traces_.empty(); }
  void record(const Frame& frame);
  void draw(Image& image) const;

  struct Trace {
    TraceDef def;
    int body = -1;
    std::vector<double> t, v;
  };
  const std::vector<Trace>& traces() const { return traces_; }

 private:
  std::vector<Trace> traces_;
  double window_s_;
};

}  // namespace bhydro::render
