// Live clips and replays (render_capture/src/clip_sources.cpp, run_recording.cpp,
// frame_capture.cpp): a replay of the CSV of `bhydro run` draws the live clip frame for frame,
// bit for bit, at the same settings; a sparser CSV is interpolated; a recording that ends
// early, lacks a body's columns or holds garbage is an Error naming the file; the frame
// description holds what the scene says (mooring lines, open holes).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "bhydro_render_capture/clip_sources.h"
#include "test_support.h"

namespace bhydro::render {
namespace {

// Two bodies in irregular waves with a follow camera (its lag carries state from frame to frame)
// and a trace; the sphere is moored to the sea bed by a point-to-point spring.
const char* kSceneText = R"({
  "waves": {"type": "irregular", "hs": 0.6, "tp": 4, "components": 8, "seed": 3},
  "dt": 0.02,
  "duration": 1.2,
  "bodies": [
    {"name": "box", "mesh": {"generator": "box", "length": 2, "beam": 1, "draft": 0.3, "freeboard": 0.3},
     "mass": 600, "color": [0.9, 0.2, 0.1], "orientation_deg": [0, 0, 30]},
    {"name": "ball", "mesh": {"generator": "sphere", "radius": 0.5}, "mass": 250, "position": [3, 1, 0],
     "springs": [{"anchor": [3, 1, -8], "attach": [0, 0, -0.5], "stiffness": 500}]}],
  "static": [{"shape": "cylinder", "radius": 0.3, "height": 6, "position": [1.5, -2, -1]}],
  "render": {"camera": {"mode": "follow", "body": "box", "offset": [-7, -3, 3], "smoothing_s": 0.4},
             "traces": [{"body": "ball", "quantity": "heave"}], "title": "replay test"}
})";

std::string sceneFile(const std::string& dir, const std::string& extra_top = "") {
  std::string text = kSceneText;
  if (!extra_top.empty()) text.insert(text.find("\"dt\""), extra_top + ", ");
  return test::writeFile(dir + "/scene.json", text);
}

ClipOptions smallClip(const std::string& out, std::vector<Image>& frames) {
  ClipOptions o;
  o.out = out;
  o.width = 96;
  o.height = 64;
  o.fps = 10;
  o.samples = 0;
  o.progress = false;
  o.on_frame = [&frames](const Image& im, int) { frames.push_back(im); };
  return o;
}

TEST(RenderClipSources, ReplayOfTheRunCsvEqualsTheLiveClipBitForBit) {
  const std::string dir = test::scratchDir("render_replay_bitwise");
  const std::string scene = sceneFile(dir);
  // The run's CSV, written by the CLI at every step.
  const auto run = test::runCli("run " + scene + " --out " + dir + "/run.csv");
  ASSERT_EQ(run.exit_code, 0) << run.output;

  std::vector<Image> live, replayed;
  {
    Simulation sim(loadScene(scene));
    const ClipReport r = renderClip(sim, smallClip(dir + "/live.gif", live));
    EXPECT_EQ(r.frames, 12);
    EXPECT_GT(r.steps, 0);
  }
  {
    Simulation initial(loadScene(scene));
    const RunRecording recording = readRunCsv(dir + "/run.csv", *captureLook(initial));
    EXPECT_TRUE(recording.exact_orientation);
    EXPECT_EQ(recording.time.size(), 60u);  // 1.2 s of 0.02 s steps
    const ClipReport r = renderReplay(initial, recording, smallClip(dir + "/replay.gif", replayed));
    EXPECT_EQ(r.steps, 0);  // nothing simulated
    EXPECT_EQ(initial.time(), 0.0);
  }
  ASSERT_EQ(live.size(), 12u);
  ASSERT_EQ(replayed.size(), live.size());
  for (std::size_t k = 0; k < live.size(); ++k) {
    ASSERT_EQ(replayed[k].rgb.size(), live[k].rgb.size());
    EXPECT_TRUE(replayed[k].rgb == live[k].rgb) << "frame " << k << " differs";
  }
  // And the frames are pictures that change: the bodies and the sea move.
  EXPECT_FALSE(live.front().rgb == live.back().rgb);
}

TEST(RenderClipSources, CliReplayWritesTheClip) {
  const std::string dir = test::scratchDir("render_replay_cli");
  const std::string scene = sceneFile(dir);
  ASSERT_EQ(test::runCli("run " + scene + " --out " + dir + "/run.csv").exit_code, 0);
  const auto r = test::runCli("render --replay " + dir + "/run.csv --scene " + scene + " --out " + dir +
                              "/clip.gif --width 64 --height 48 --fps 5 --samples 0 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(test::contains(r.output, "in 0 steps")) << r.output;
  EXPECT_GT(test::readFile(dir + "/clip.gif").size(), 100u);
  // Past the recording's end, --pressure, a missing file: errors naming the cause.
  const auto late = test::runCli("render --replay " + dir + "/run.csv --scene " + scene + " --out " + dir +
                                 "/late.gif --width 64 --height 48 --duration 5 --quiet");
  EXPECT_NE(late.exit_code, 0);
  EXPECT_TRUE(test::contains(late.output, "run.csv")) << late.output;
  EXPECT_TRUE(test::contains(late.output, "ends at")) << late.output;
  const auto pressure = test::runCli("render --replay " + dir + "/run.csv --scene " + scene + " --out " + dir +
                                     "/p.gif --pressure --quiet");
  EXPECT_NE(pressure.exit_code, 0);
  EXPECT_TRUE(test::contains(pressure.output, "pressure")) << pressure.output;
  EXPECT_NE(test::runCli("render --replay " + dir + "/nope.csv --scene " + scene + " --out " + dir + "/x.gif").exit_code, 0);
}

TEST(RenderClipSources, BadRecordingsAreErrorsNamingFileAndColumn) {
  const std::string dir = test::scratchDir("render_replay_bad_csv");
  Simulation sim(loadScene(sceneFile(dir)));
  const auto look = captureLook(sim);
  const std::string good = "time,box.x,box.y,box.z,box.vx,box.vy,box.vz,box.wx,box.wy,box.wz,box.qw,box.qx,box.qy,box.qz";
  std::string header_only_box = test::writeFile(dir + "/one_body.csv", good + "\n0.1,0,0,0,0,0,0,0,0,0,1,0,0,0\n");
  EXPECT_TRUE(test::contains(test::errorOf([&] { readRunCsv(header_only_box, *look); }), "ball.x"));
  EXPECT_TRUE(test::contains(test::errorOf([&] { readRunCsv(header_only_box, *look); }), "one_body.csv"));
  // A row with a word where a number belongs, a short row, times that go back.
  std::string cols = good;
  for (const char* c : {"x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "qw", "qx", "qy", "qz"})
    cols += std::string(",ball.") + c;
  const std::string row = "0,0,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0,1,0,0,0";
  const std::string word = test::writeFile(dir + "/word.csv", cols + "\n0.1,abc," + row.substr(2) + "\n");
  EXPECT_TRUE(test::contains(test::errorOf([&] { readRunCsv(word, *look); }), "box.x")) << test::errorOf([&] { readRunCsv(word, *look); });
  const std::string short_row = test::writeFile(dir + "/short.csv", cols + "\n0.1,1,2\n");
  EXPECT_TRUE(test::contains(test::errorOf([&] { readRunCsv(short_row, *look); }), "line 2"));
  const std::string back = test::writeFile(dir + "/back.csv", cols + "\n0.2," + row + "\n0.1," + row + "\n");
  EXPECT_TRUE(test::contains(test::errorOf([&] { readRunCsv(back, *look); }), "does not increase"));
  EXPECT_TRUE(test::contains(test::errorOf([&] { readRunCsv(dir + "/missing.csv", *look); }), "missing.csv"));
}

TEST(RenderClipSources, SparseRecordingsAreInterpolated) {
  // Between two samples (CSV rows sparser than the frames, or physics steps) the state is
  // linear in position and velocity, spherical in orientation; samples within the tolerance of a
  // frame time are taken as they are.
  BodyState a, b;
  a.pose.position = Vec3(0, 0, 0);
  b.pose.position = Vec3(2, -4, 6);
  b.pose.orientation = Quat(Eigen::AngleAxisd(0.8, Vec3::UnitZ()));
  b.linear_velocity = Vec3(1, 0, 0);
  const BodyState m = interpolateState(a, b, 0.25);
  EXPECT_NEAR((m.pose.position - Vec3(0.5, -1, 1.5)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.pose.orientation.angularDistance(Quat::Identity()), 0.2, 1e-12);
  EXPECT_NEAR(m.linear_velocity.x(), 0.25, 1e-15);
  EXPECT_EQ(interpolateState(a, b, 1.0).pose.orientation.coeffs(), b.pose.orientation.coeffs());
  EXPECT_EQ(interpolateState(a, b, 0.0).pose.position, a.pose.position);

  StateTrack track;
  track.push(0.0, {a});
  track.push(1.0, {b});
  EXPECT_TRUE(track.reaches(1.0 - 1e-12));
  EXPECT_FALSE(track.reaches(1.1));
  EXPECT_NEAR(track.at(0.5)[0].pose.position.z(), 3.0, 1e-15);
  EXPECT_EQ(track.at(1.0)[0].pose.position, b.pose.position);
  EXPECT_EQ(track.frameTime(1.0 + 1e-12), 1.0);
}

TEST(RenderClipSources, FramesHoldMooringsAndOpenHoles) {
  const std::string dir = test::scratchDir("render_frame_capture");
  Simulation sim(loadScene(sceneFile(dir)));
  const auto look = captureLook(sim);
  ASSERT_EQ(look->bodies.size(), 2u);
  EXPECT_EQ(look->title, "replay test");
  EXPECT_EQ(look->statics.size(), 1u);
  EXPECT_EQ(look->bodyIndex("ball"), 1);
  const Frame f = captureFrame(sim, look);
  ASSERT_EQ(f.moorings.size(), 1u);
  EXPECT_EQ(f.moorings[0].anchor, Vec3(3, 1, -8));
  // The attachment is the ball's mesh point (0, 0, -0.5) in the world.
  EXPECT_NEAR((f.moorings[0].attach - sim.hydro().bodies()[1]->meshPose().toWorld(Vec3(0, 0, -0.5))).norm(), 0.0, 1e-12);
  EXPECT_TRUE(f.holes.empty());
  EXPECT_FALSE(f.has_pressure);
  // Mesh pose of the frame = the body's mesh pose.
  const Pose mp = f.meshPose(0), want = sim.hydro().bodies()[0]->meshPose();
  EXPECT_NEAR((mp.position - want.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR(mp.orientation.angularDistance(want.orientation), 0.0, 1e-12);
}

TEST(RenderClipSources, ReplayDrawsTheRecordedCompartmentWater) {
  // A box whose aft compartment floods through a hole from t = 0: the replayed frame's water is
  // the live frame's (its free surface at the same height, 1e-9 m) at the same time.
  const std::string dir = test::scratchDir("render_replay_flooding");
  const std::string scene = test::writeFile(dir + "/flood.json", R"({
    "waves": {"type": "calm"}, "dt": 0.01, "duration": 0.5,
    "bodies": [{"name": "box", "mesh": {"generator": "box", "length": 4, "beam": 2, "draft": 1.0, "freeboard": 1.0},
                "mass": 8200, "dofs": [],
                "compartments": [{"name": "aft", "box": {"min": [-1.9, -0.9, -0.9], "max": [-0.1, 0.9, 0.9]}}],
                "openings": [{"name": "hole", "from": "aft", "to": "sea", "position": [-1.0, -0.9, -0.5], "area": 0.05}]}]
  })");
  ASSERT_EQ(test::runCli("run " + scene + " --out " + dir + "/run.csv").exit_code, 0);
  auto top = [](const TriangleMesh& m) {
    double z = -1e300;
    for (const auto& v : m.vertices) z = std::max(z, v.z());
    return z;
  };
  Simulation live(loadScene(scene));
  LiveFrameSource live_source(live);
  const Frame lf = live_source.frameAt(0.4);
  ASSERT_FALSE(lf.compartment_water.triangles.empty());

  Simulation initial(loadScene(scene));
  ASSERT_EQ(replayChannels(initial), std::vector<std::string>{"box.aft.volume"});
  const RunRecording run = readRunCsv(dir + "/run.csv", *captureLook(initial), replayChannels(initial));
  ReplayFrameSource replay(initial, run);
  EXPECT_TRUE(replay.frameAt(0.0).compartment_water.triangles.empty());  // dry at the start
  const Frame rf = replay.frameAt(0.4);
  ASSERT_FALSE(rf.compartment_water.triangles.empty());
  EXPECT_NEAR(top(rf.compartment_water), top(lf.compartment_water), 1e-9);
  ASSERT_EQ(rf.holes.size(), 1u);  // the declared opening, open all along
  EXPECT_NEAR((rf.holes[0].position - lf.holes[0].position).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace bhydro::render
