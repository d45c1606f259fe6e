#include "bhydro_render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "bhydro/error.h"
#include "bhydro_render/scene_renderer.h"

// stb_easy_font is a header of static functions; its casts trip -Wextra, not our concern.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace bhydro::render {

void fillRect(Image& image, int x0, int y0, int x1, int y1, Rgb color, float a) {
  x0 = std::max(0, x0);
  y0 = std::max(0, y0);
  x1 = std::min(image.width, x1);
  y1 = std::min(image.height, y1);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) image.blend(x, y, color, a);
}

void drawText(Image& image, int x, int y, const std::string& text, Rgb color, int scale) {
  static thread_local std::vector<char> buffer(64 * 1024);
  std::vector<char> copy(text.begin(), text.end());
  copy.push_back('\0');
  unsigned char rgba[4] = {255, 255, 255, 255};
  const int quads = stb_easy_font_print(0, 0, copy.data(), rgba, buffer.data(), int(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    // Four vertices of 16 bytes (x, y, z float, colour) per axis-aligned quad.
    float lo[2] = {1e9f, 1e9f}, hi[2] = {-1e9f, -1e9f};
    for (int k = 0; k < 4; ++k) {
      float v[2];
      std::memcpy(v, &buffer[(q * 4 + k) * 16], sizeof v);
      for (int d = 0; d < 2; ++d) {
        lo[d] = std::min(lo[d], v[d]);
        hi[d] = std::max(hi[d], v[d]);
      }
    }
    fillRect(image, x + int(lo[0] * scale), y + int(lo[1] * scale), x + int(hi[0] * scale), y + int(hi[1] * scale),
             color, 1.0f);
  }
}

void drawLine(Image& image, double x0, double y0, double x1, double y1, Rgb color, float a, int thickness) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, int(std::ceil(len)));
  const int r0 = -(thickness - 1) / 2, r1 = thickness / 2;
  int last_x = std::numeric_limits<int>::min(), last_y = last_x;
  for (int i = 0; i <= n; ++i) {
    const int x = int(std::lround(x0 + (x1 - x0) * i / n)), y = int(std::lround(y0 + (y1 - y0) * i / n));
    if (x == last_x && y == last_y) continue;
    last_x = x;
    last_y = y;
    for (int dy = r0; dy <= r1; ++dy)
      for (int dx = r0; dx <= r1; ++dx) image.blend(x + dx, y + dy, color, a);
  }
}

void drawPressureLegend(Image& image, double scale_pa) {
  const int scale = image.height >= 480 ? 2 : 1;
  const int bw = 14 * scale, bh = image.height / 3;
  const int x0 = image.width - bw - 40 * scale, y0 = 20 * scale;
  for (int y = 0; y < bh; ++y) {
    const Rgb c = pressureColor(1.0 - double(y) / (bh - 1));
    fillRect(image, x0, y0 + y, x0 + bw, y0 + y + 1, c, 1.0f);
  }
  char top[64];
  std::snprintf(top, sizeof top, "%.1f kPa", scale_pa / 1000.0);
  drawText(image, x0 - 10 * scale, y0 - 10 * scale, top, {255, 255, 255}, scale);
  drawText(image, x0 + bw + 4 * scale, y0 + bh - 8 * scale, "0", {255, 255, 255}, scale);
  drawText(image, x0 - 18 * scale, y0 + bh + 4 * scale, "pressure", {255, 255, 255}, scale);
}

void drawTitleAndTime(Image& image, const std::string& title, bool show_time, double time_s) {
  std::string text = title;
  if (show_time) {
    char clock[48];
    std::snprintf(clock, sizeof clock, "t = %.1f s", time_s);
    text += (text.empty() ? "" : "    ") + std::string(clock);
  }
  if (text.empty()) return;
  const int scale = image.height >= 480 ? 2 : 1;
  const int pad = 6 * scale;
  // A dark band under the text (stb_easy_font advances about 6 units a character), top-left:
  // the pressure legend has the top-right corner and the traces the bottom.
  fillRect(image, 0, 0, std::min(image.width, int(text.size()) * 6 * scale + 2 * pad), 7 * scale + 2 * pad,
           {10, 20, 30}, 0.45f);
  drawText(image, pad, pad, text, {255, 255, 255}, scale);
}

double traceValue(const Frame& frame, std::size_t body, const std::string& q) {
  const Pose& pose = frame.bodies[body].pose;
  if (q == "surge") return pose.position.x();
  if (q == "sway") return pose.position.y();
  if (q == "heave") return pose.position.z();
  const Vec3 rpy = rollPitchYawFromQuaternion(frame.meshPose(body).orientation) * (180.0 / kPi);
  if (q == "roll") return rpy.x();
  if (q == "pitch") return rpy.y();
  if (q == "yaw") return rpy.z();
  throw Error("trace quantity '" + q + "' is not surge, sway, heave, roll, pitch or yaw");
}

TraceOverlay::TraceOverlay(const std::vector<TraceDef>& traces, const SceneLook& look, double window_s)
    : window_s_(window_s) {
  static const char* known[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (const auto& d : traces) {
    Trace tr;
    tr.def = d;
    tr.body = look.bodyIndex(d.body);
    if (tr.body < 0) throw Error("trace: the scene has no body '" + d.body + "'");
    if (std::find(std::begin(known), std::end(known), d.quantity) == std::end(known))
      throw Error("trace quantity '" + d.quantity + "' is not surge, sway, heave, roll, pitch or yaw");
    traces_.push_back(tr);
  }
}

void TraceOverlay::record(const Frame& frame) {
  for (auto& tr : traces_) {
    tr.t.push_back(frame.time);
    tr.v.push_back(traceValue(frame, tr.body, tr.def.quantity));
  }
}

void TraceOverlay::draw(Image& image) const {
  if (traces_.empty()) return;
  const int scale = image.height >= 480 ? 2 : 1;
  const int margin = 10 * scale;
  const int w = std::max(120, image.width * 2 / 5);
  const int h = std::max(40, std::min(image.height / 6, (image.height - margin) / int(traces_.size()) - margin));
  const Rgb colors[] = {{255, 215, 60}, {120, 230, 255}, {255, 120, 200}, {160, 255, 140}};
  for (std::size_t i = 0; i < traces_.size(); ++i) {
    const Trace& tr = traces_[i];
    const int x0 = margin;
    const int y0 = image.height - int(traces_.size() - i) * (h + margin);
    fillRect(image, x0, y0, x0 + w, y0 + h, {10, 20, 30}, 0.55f);
    const bool angle = tr.def.quantity == "roll" || tr.def.quantity == "pitch" || tr.def.quantity == "yaw";
    // Axis: time from the window's start (or 0) to now; values symmetric about their mean.
    const double now = tr.t.empty() ? 0.0 : tr.t.back();
    const double start = window_s_ > 0.0 ? std::max(0.0, now - window_s_) : 0.0;
    const double span = std::max(window_s_ > 0.0 ? window_s_ : now, 1e-6);
    double lo = 1e300, hi = -1e300;
    for (std::size_t k = 0; k < tr.t.size(); ++k)
      if (tr.t[k] >= start) {
        lo = std::min(lo, tr.v[k]);
        hi = std::max(hi, tr.v[k]);
      }
    if (lo > hi) lo = hi = 0.0;
    const double mid = 0.5 * (lo + hi);
    const double half = std::max(0.5 * (hi - lo) * 1.15, angle ? 0.5 : 0.02);
    const int top = y0 + 14 * scale, bottom = y0 + h - 4 * scale;
    auto px = [&](double t) { return x0 + 4 * scale + (t - start) / span * (w - 8 * scale); };
    auto py = [&](double v) { return 0.5 * (top + bottom) - (v - mid) / half * 0.5 * (bottom - top); };
    drawLine(image, x0 + 4 * scale, py(mid), x0 + w - 4 * scale, py(mid), {200, 200, 200}, 0.35f, 1);
    bool have = false;
    double lx = 0, ly = 0;
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
      if (tr.t[k] < start) continue;
      const double x = px(tr.t[k]), y = py(tr.v[k]);
      if (have) drawLine(image, lx, ly, x, y, colors[i % 4], 1.0f, scale);
      lx = x;
      ly = y;
      have = true;
    }
    char label[160];
    std::snprintf(label, sizeof label, "%s %s  %+.3f %s   (t = %.1f s)", tr.def.body.c_str(), tr.def.quantity.c_str(),
                  tr.v.empty() ? 0.0 : tr.v.back(), angle ? "deg" : "m", now);
    drawText(image, x0 + 4 * scale, y0 + 3 * scale, label, colors[i % 4], scale);
  }
}

}  // namespace bhydro::render
