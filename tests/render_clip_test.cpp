// Clips: the requested frame count and size (ffprobe), H.264 yuv420p; GIF; a PNG still; the
// progress bar's line; bad output names rejected; `bhydro render` end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "bhydro_render/clip_renderer.h"
#include "bhydro_render_capture/clip_sources.h"
#include "bhydro_render/overlay.h"
#include "bhydro_render/progress_bar.h"
#include "bhydro_render/video_writer.h"
#include "test_support.h"

namespace bhydro::render {
namespace {

SceneDef smallScene() {
  return parseScene(R"({
    "waves": {"type": "regular", "amplitude": 0.2, "period": 3.0},
    "dt": 0.02,
    "duration": 1.0,
    "bodies": [{"name": "ball", "mesh": {"generator": "sphere", "radius": 0.5}, "mass": 250}],
    "render": {"camera": {"mode": "follow", "body": "ball", "offset": [-6, -2, 2]},
               "traces": [{"body": "ball", "quantity": "heave"}]}
  })",
                    "clip", ".");
}

std::string probe(const std::string& file, const std::string& entries) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=" + entries +
                          " -of default=noprint_wrappers=1 '" + file + "'";
  test::CommandResult r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512];
  std::string out;
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  if (p) pclose(p);
  return out;
}

TEST(RenderClip, Mp4HasTheRequestedFramesAndSize) {
  const std::string dir = test::scratchDir("render_clip_mp4");
  Simulation sim(smallScene());
  ClipOptions o;
  o.out = dir + "/clip.mp4";
  o.width = 160;
  o.height = 120;
  o.fps = 12;
  o.duration = 1.5;
  o.progress = false;
  int seen = 0;
  o.on_frame = [&](const Image& im, int k) {
    EXPECT_EQ(k, seen);
    EXPECT_EQ(im.width, 160);
    ++seen;
  };
  const ClipReport r = renderClip(sim, o);
  EXPECT_EQ(r.frames, 18);
  EXPECT_EQ(seen, 18);
  // Frames sample the simulation every 1/fps: the last one is at (18 - 1) / 12 s.
  EXPECT_NEAR(r.simulated_s, 17.0 / 12.0, 0.02 + 1e-9);
  const std::string info = probe(o.out, "codec_name,width,height,pix_fmt,nb_read_frames");
  EXPECT_NE(info.find("codec_name=h264"), std::string::npos) << info;
  EXPECT_NE(info.find("width=160"), std::string::npos) << info;
  EXPECT_NE(info.find("height=120"), std::string::npos) << info;
  EXPECT_NE(info.find("pix_fmt=yuv420p"), std::string::npos) << info;
  EXPECT_NE(info.find("nb_read_frames=18"), std::string::npos) << info;
}

TEST(RenderClip, GifHasTheRequestedFrames) {
  const std::string dir = test::scratchDir("render_clip_gif");
  Simulation sim(smallScene());
  ClipOptions o;
  o.out = dir + "/clip.gif";
  o.width = 96;
  o.height = 64;
  o.fps = 10;
  o.duration = 0.8;
  o.progress = false;
  EXPECT_EQ(renderClip(sim, o).frames, 8);
  const std::string info = probe(o.out, "codec_name,width,height,nb_read_frames");
  EXPECT_NE(info.find("codec_name=gif"), std::string::npos) << info;
  EXPECT_NE(info.find("width=96"), std::string::npos) << info;
  EXPECT_NE(info.find("nb_read_frames=8"), std::string::npos) << info;
}

TEST(RenderClip, PngStillShowsTheEndOfTheDuration) {
  const std::string dir = test::scratchDir("render_clip_png");
  Simulation sim(smallScene());
  ClipOptions o;
  o.out = dir + "/still.png";
  o.width = 80;
  o.height = 60;
  o.duration = 0.5;
  o.progress = false;
  const ClipReport r = renderClip(sim, o);
  EXPECT_EQ(r.frames, 1);
  EXPECT_NEAR(r.simulated_s, 0.5, 1e-9);
  std::ifstream png(o.out, std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  const std::string info = probe(o.out, "width,height");
  EXPECT_NE(info.find("width=80"), std::string::npos) << info;
}

TEST(RenderClip, BadOutputsAreErrors) {
  Simulation sim(smallScene());
  ClipOptions o;
  o.out = "clip.avi";
  o.progress = false;
  EXPECT_THROW(renderClip(sim, o), Error);
  EXPECT_THROW(VideoWriter("odd.mp4", 161, 120, 30), Error);
  o.out = "x.png";
  o.fps = 0;
  EXPECT_THROW(renderClip(sim, o), Error);
}

// render.quality chooses the look (and with it the default multisampling: none at low);
// ClipOptions::quality (bhydro render --quality) overrides it; a bad name is an error naming the key.
TEST(RenderClip, SceneQualityIsUsedUnlessOverridden) {
  SceneDef scene = smallScene();
  EXPECT_EQ(scene.render.quality, "high");  // the default
  scene = parseScene(R"({"bodies": [{"name": "ball", "mesh": {"generator": "sphere", "radius": 0.5}, "mass": 250}],
                         "dt": 0.02, "duration": 0.2, "render": {"quality": "low"}})",
                     "q", ".");
  EXPECT_EQ(scene.render.quality, "low");
  const std::string dir = test::scratchDir("render_clip_quality");
  auto film = [&](const std::string& quality) {
    Simulation sim(scene);
    ClipOptions o;
    o.out = dir + "/q.png";
    o.width = 64;
    o.height = 48;
    o.progress = false;
    o.quality = quality;
    return renderClip(sim, o);
  };
  const ClipReport from_scene = film("");
  EXPECT_EQ(from_scene.quality, "low");
  EXPECT_EQ(from_scene.samples, 0);
  const ClipReport overridden = film("medium");
  EXPECT_EQ(overridden.quality, "medium");
  EXPECT_EQ(overridden.samples, 4);
  try {
    parseScene(R"({"bodies": [], "render": {"quality": "ultra"}})", "q", ".");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("render.quality"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'ultra'"), std::string::npos) << e.what();
  }
}

TEST(RenderOverlay, TracesAreDrawnBottomLeft) {
  Simulation sim(smallScene());
  const auto look = captureLook(sim);
  TraceOverlay traces(sim.scene().render.traces, *look, 0.0);
  for (int i = 0; i < 50; ++i) {
    sim.step();
    traces.record(captureFrame(sim, look));
  }
  ASSERT_EQ(traces.traces().size(), 1u);
  EXPECT_EQ(traces.traces()[0].v.size(), 50u);
  EXPECT_DOUBLE_EQ(traces.traces()[0].v.back(), sim.hydro().bodies()[0]->state().pose.position.z());
  Image im(320, 240);  // black
  traces.draw(im);
  auto lit = [&](int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += im.at(x, y).r + im.at(x, y).g > 200;
    return n;
  };
  EXPECT_GT(lit(0, 120, 160, 240), 50);  // the trace and its label, bottom-left
  EXPECT_EQ(lit(0, 0, 320, 100), 0);     // nothing in the upper part
  EXPECT_EQ(lit(200, 0, 320, 240), 0);   // nor on the right
  // An unknown quantity or body is an error.
  EXPECT_THROW(TraceOverlay({{"ball", "speed"}}, *look, 0.0), Error);
  EXPECT_THROW(TraceOverlay({{"nobody", "heave"}}, *look, 0.0), Error);
}

TEST(RenderOverlay, TitleAndTimeAreDrawnTopLeft) {
  auto lit = [](const Image& im, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += im.at(x, y).r > 200 && im.at(x, y).g > 200 && im.at(x, y).b > 200;
    return n;
  };
  Image a(320, 240), b(320, 240), none(320, 240);
  drawTitleAndTime(a, "harbour", true, 1.0);
  drawTitleAndTime(b, "harbour", true, 2.0);
  drawTitleAndTime(none, "", false, 1.0);
  EXPECT_GT(lit(a, 0, 0, 200, 20), 40);   // white text in the top-left band
  EXPECT_EQ(lit(a, 0, 20, 320, 240), 0);  // nothing below it
  EXPECT_EQ(lit(a, 220, 0, 320, 240), 0); // nor at the right (the pressure legend's place)
  EXPECT_FALSE(a.rgb == b.rgb);           // the time is drawn
  EXPECT_EQ(lit(none, 0, 0, 320, 240), 0);
  EXPECT_TRUE(std::all_of(none.rgb.begin(), none.rgb.end(), [](std::uint8_t v) { return v == 0; }));
}

TEST(RenderClip, ProgressLineShowsRateAndTimeLeft) {
  std::ostringstream sink;
  ProgressBar bar("clip", 100, sink);
  const std::string line = bar.line(25, 5.0);
  EXPECT_NE(line.find("25%"), std::string::npos) << line;
  EXPECT_NE(line.find("25/100 frames"), std::string::npos) << line;
  EXPECT_NE(line.find("5.0 fps"), std::string::npos) << line;
  EXPECT_NE(line.find("15 s left"), std::string::npos) << line;
}

TEST(RenderCli, RendersADemoAndASceneFile) {
  const std::string dir = test::scratchDir("render_cli");
  auto r = test::runCli("render --demo harbour --out " + dir + "/h.png --width 96 --height 64 --duration 0.3 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/h.png"));
  r = test::runCli("render " + test::sourcePath("demos/scenes/seed_cylinder.json") + " --out " + dir +
                   "/s.mp4 --width 96 --height 64 --fps 10 --duration 0.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frames/s"), std::string::npos) << r.output;  // progress bar and summary
  EXPECT_NE(probe(dir + "/s.mp4", "nb_read_frames").find("nb_read_frames=5"), std::string::npos);
  r = test::runCli("render --demo nosuch --out " + dir + "/x.png");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("no demo 'nosuch'"), std::string::npos) << r.output;
  r = test::runCli("demos");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* name : {"harbour", "debris", "moored_buoys", "seed_cylinder", "steep_wave"}) {
    EXPECT_NE(r.output.find(name), std::string::npos) << name;
    // Every demo renders (its camera, traces and statics work), in the pressure view too.
    const std::string png = dir + "/" + name + ".png";
    const auto d = test::runCli(std::string("render --demo ") + name + " --out " + png +
                                " --width 64 --height 48 --duration 0.2 --pressure --quiet");
    EXPECT_EQ(d.exit_code, 0) << name << ": " << d.output;
    EXPECT_TRUE(std::filesystem::exists(png)) << png;
  }
}

}  // namespace
}  // namespace bhydro::render
