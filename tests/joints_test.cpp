// Joints and power take-off in scenes (plugin/src/bullet/joints.cpp): a hinge keeps its bodies'
// anchor points together, a slider keeps its axis, a power take-off absorbs 1/2 c w^2 |x_rel|^2
// on average in a regular wave and the energy it absorbs equals the work it takes from the bodies.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "bhydro/csv_recorder.h"
#include "bhydro/error.h"
#include "bhydro/rao_analysis.h"
#include "bhydro/scene.h"
#include "bhydro/spectral_analysis.h"
#include "test_support.h"

namespace bhydro {
namespace {

// Two 4 m x 4 m boxes (draft 1 m, floating freely at their design draft) 1 m apart on the x
// axis, joined at (0, 0, 0.5), in a regular head wave of 0.5 m amplitude.
std::string twoBoxes(const std::string& joint, double duration, double dt = 0.02) {
  const std::string box = R"({"generator": "box", "length": 4, "beam": 4, "draft": 1, "freeboard": 1,
                              "nx": 4, "ny": 4, "nz": 2})";
  return R"({"waves": {"type": "regular", "amplitude": 0.5, "omega": 1.2, "heading_deg": 30, "ramp_s": 8},
    "bodies": [
      {"name": "a", "mesh": )" + box + R"(, "mass": 16400, "cg": [0, 0, -0.2], "position": [-2.5, 0, 0]},
      {"name": "b", "mesh": )" + box + R"(, "mass": 16400, "cg": [0, 0, -0.2], "position": [2.5, 0, 0]}],
    "joints": [)" + joint + R"(],
    "dt": )" + std::to_string(dt) + R"(, "duration": )" + std::to_string(duration) + "}";
}

Vec3 toBody(const BodyState& s, const Vec3& world) { return s.pose.orientation.conjugate() * (world - s.pose.position); }

// The rotation of b relative to a, as a rotation vector (rad).
Vec3 relativeRotation(const BodyState& a, const BodyState& b, const Quat& rest) {
  Quat q = a.pose.orientation.conjugate() * b.pose.orientation * rest.conjugate();
  if (q.w() < 0) q.coeffs() *= -1.0;
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis();
}

TEST(Joints, HingeKeepsAnchorPointsTogetherOverA100sWaveRun) {
  const Vec3 anchor(0, 0, 0.5), axis(0, 1, 0);
  Simulation sim(parseScene(
      twoBoxes(R"({"name": "h", "type": "hinge", "bodies": ["a", "b"], "anchor": [0, 0, 0.5], "axis": [0, 1, 0]})", 100.0),
      "hinge"));
  const auto& bodies = sim.hydro().bodies();
  const BodyState a0 = bodies[0]->state(), b0 = bodies[1]->state();
  const Vec3 in_a = toBody(a0, anchor), in_b = toBody(b0, anchor);
  const Vec3 axis_a = a0.pose.orientation.conjugate() * axis, axis_b = b0.pose.orientation.conjugate() * axis;
  const Quat rest = a0.pose.orientation.conjugate() * b0.pose.orientation;
  double gap = 0.0, misalignment = 0.0, hinge_angle = 0.0;
  const int steps = static_cast<int>(std::lround(100.0 / sim.scene().dt));
  for (int i = 0; i < steps; ++i) {
    sim.step();
    const BodyState a = bodies[0]->state(), b = bodies[1]->state();
    gap = std::max(gap, (a.pose.toWorld(in_a) - b.pose.toWorld(in_b)).norm());
    misalignment = std::max(misalignment, (a.pose.orientation * axis_a).cross(b.pose.orientation * axis_b).norm());
    hinge_angle = std::max(hinge_angle, std::abs(relativeRotation(a, b, rest).dot(axis_a)));
  }
  std::cout << "hinge over 100 s: anchor gap " << gap << " m, axis misalignment " << misalignment
            << " rad, largest hinge angle " << hinge_angle << " rad\n";
  EXPECT_LT(gap, 1e-6);
  EXPECT_LT(misalignment, 1e-6);
  // The hinge is free about its axis: the wave folds the pair (not a test that passes locked).
  EXPECT_GT(hinge_angle, 1e-3);
  EXPECT_GT(bodies[0]->state().pose.position.norm(), 1.0);  // the pair moved
}

TEST(Joints, SliderKeepsItsAxis) {
  const Vec3 anchor(0, 0, 0), axis(0, 0, 1);
  Simulation sim(parseScene(
      twoBoxes(R"({"name": "s", "type": "slider", "bodies": ["a", "b"], "anchor": [0, 0, 0], "axis": [0, 0, 1]})", 60.0),
      "slider"));
  const auto& bodies = sim.hydro().bodies();
  const BodyState a0 = bodies[0]->state(), b0 = bodies[1]->state();
  const Vec3 in_a = toBody(a0, anchor), in_b = toBody(b0, anchor), axis_b = b0.pose.orientation.conjugate() * axis;
  const Quat rest = a0.pose.orientation.conjugate() * b0.pose.orientation;
  double offset = 0.0, rotation = 0.0, slide = 0.0;
  const int steps = static_cast<int>(std::lround(60.0 / sim.scene().dt));
  for (int i = 0; i < steps; ++i) {
    sim.step();
    const BodyState a = bodies[0]->state(), b = bodies[1]->state();
    const Vec3 d = a.pose.toWorld(in_a) - b.pose.toWorld(in_b);
    const Vec3 n = b.pose.orientation * axis_b;
    offset = std::max(offset, (d - d.dot(n) * n).norm());
    slide = std::max(slide, std::abs(d.dot(n)));
    rotation = std::max(rotation, relativeRotation(a, b, rest).norm());
  }
  std::cout << "slider over 60 s: offset across the axis " << offset << " m, relative rotation " << rotation
            << " rad, largest slide " << slide << " m\n";
  EXPECT_LT(offset, 1e-6);
  EXPECT_LT(rotation, 1e-6);
  EXPECT_GT(slide, 1e-3);  // free along the axis
}

// A heave-only vertical cylinder (radius 1 m, draft 2 m) on a slider to the world with a linear
// PTO (k = 5 kN/m, c = 20 kN s/m) in a regular wave: x_rel is the heave.
std::string ptoScene(double omega, double duration) {
  return R"({"waves": {"type": "regular", "amplitude": 0.4, "omega": )" + std::to_string(omega) + R"(, "ramp_s": 10},
    "bodies": [{"name": "buoy", "mesh": {"generator": "cylinder", "radius": 1, "draft": 2, "freeboard": 1,
                "circumferential": 16, "side_submerged": 3, "side_above": 1, "bottom_rings": 2, "deck_rings": 1},
                "mass": 6440, "cg": [0, 0, -0.8], "dofs": ["heave"]}],
    "joints": [{"name": "pto", "type": "slider", "bodies": ["buoy", "world"], "anchor": [0, 0, 0], "axis": [0, 0, 1],
                "pto": {"stiffness": 5000, "damping": 20000}}],
    "dt": 0.01, "duration": )" + std::to_string(duration) + "}";
}

TEST(Joints, MeanPtoPowerIsHalfCOmegaSquaredXRelSquared) {
  const double omega = 1.6, T = 2 * kPi / omega, c = 20000.0;
  SceneDef scene = parseScene(ptoScene(omega, 100), "pto");
  scene.dt = T / 200.0;  // whole periods of samples
  Simulation sim(scene);
  const BodyCoupling& pto = *sim.hydro().findCoupling("pto");
  for (int i = 0; i < 200 * 20; ++i) sim.step();  // ramp and settle
  std::vector<double> x;
  double power = 0.0, energy0 = pto.channel("energy"), work0 = pto.channel("work");
  const int n = 200 * 8;
  for (int i = 0; i < n; ++i) {
    sim.step();
    power += pto.channel("power") / n;
    x.push_back(pto.channel("x_rel"));
  }
  const double amplitude = std::abs(analyseHarmonicsAt(x, 8).first);
  ASSERT_GT(amplitude, 0.05);
  std::cout << "mean PTO power " << power << " W, 1/2 c w^2 |x|^2 = " << 0.5 * c * omega * omega * amplitude * amplitude
            << " W; energy " << pto.channel("energy") - energy0 << " J, work " << pto.channel("work") - work0 << " J\n";
  EXPECT_NEAR(power, 0.5 * c * omega * omega * amplitude * amplitude, 0.03 * power);
  // Energy absorbed (sum of P dt) = the damper's work on the body, over whole periods.
  const double energy = pto.channel("energy") - energy0, work = pto.channel("work") - work0;
  EXPECT_NEAR(energy, power * n * scene.dt, 1e-9 * energy);
  EXPECT_NEAR(work, energy, 2e-3 * energy);
}

TEST(Joints, RaoAnalysisReportsTheMeanPtoPower) {
  RaoSettings settings;
  settings.omega = {1.2, 2.0};
  settings.amplitude = 0.3;
  settings.periods = 6;
  settings.settle_periods = 12;
  settings.threads = 1;
  const RaoResult r = runRaoAnalysis(parseScene(ptoScene(1.0, 10), "pto-rao"), settings);
  ASSERT_EQ(r.joints.size(), 1u);
  EXPECT_EQ(r.joints[0].name, "pto");
  for (std::size_t i = 0; i < settings.omega.size(); ++i) {
    const double w = settings.omega[i], x = r.joints[0].x_rel_amplitude[i];
    EXPECT_GT(x, 0.05);
    // x_rel is the heave here: the body's own first harmonic.
    EXPECT_NEAR(x, r.bodies[0].motion.first_amplitude[i][2], 0.01 * x);
    EXPECT_NEAR(r.joints[0].mean_power[i], 0.5 * 20000.0 * w * w * x * x, 0.03 * r.joints[0].mean_power[i]);
  }
}

TEST(Joints, PtoForcesAreEqualAndOppositeAndInTheCsv) {
  Simulation sim(parseScene(twoBoxes(R"({"name": "flap", "type": "hinge", "bodies": ["a", "b"], "anchor": [0, 0, 0.5],
      "axis": [0, 1, 0], "pto": {"stiffness": 1e5, "damping": 2e5}})", 5.0), "pto-csv"));
  CsvRecorder csv(sim.hydro());
  bool has_power = false;
  for (const auto& c : csv.columns()) has_power |= c == "flap.power";
  EXPECT_TRUE(has_power);
  for (int i = 0; i < 200; ++i) sim.step();
  const auto& bodies = sim.hydro().bodies();
  Wrench on_a, on_b;
  for (const auto& [name, w] : bodies[0]->lastWrenches())
    if (name == "flap") on_a = w;
  for (const auto& [name, w] : bodies[1]->lastWrenches())
    if (name == "flap") on_b = w;
  EXPECT_GT(on_a.moment.norm(), 1.0);
  EXPECT_LT((on_a.moment + on_b.moment).norm(), 1e-9 * on_a.moment.norm());
  EXPECT_GT(sim.hydro().findCoupling("flap")->channel("power"), 0.0);
}

// The point absorber of docs/wec-point-absorber.md loads and runs (its PTO absorbs power).
TEST(Joints, TheWecExampleSceneRuns) {
  Simulation sim(loadScene(test::sourcePath("docs/examples/wec_point_absorber.json")));
  for (int i = 0; i < 400; ++i) sim.step();
  const BodyCoupling* pto = sim.hydro().findCoupling("pto");
  ASSERT_NE(pto, nullptr);
  EXPECT_GT(pto->channel("energy"), 0.0);
}

TEST(Joints, BadJointsAreClearErrors) {
  auto message = [](const std::string& joint) {
    try {
      parseScene(twoBoxes(joint, 1.0), "bad.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({"type": "hinge", "bodies": ["a", "c"], "anchor": [0, 0, 0], "axis": [0, 1, 0]})")
                .find("joints[0].bodies[1] names no body of the scene ('c')"),
            std::string::npos);
  EXPECT_NE(message(R"({"type": "ball", "bodies": ["a", "b"], "anchor": [0, 0, 0], "pto": {"damping": 1}})")
                .find("joints[0].pto needs a \"hinge\" or a \"slider\""),
            std::string::npos);
  EXPECT_NE(message(R"({"type": "weld", "bodies": ["a", "b"], "anchor": [0, 0, 0]})").find("joints[0].type must be"),
            std::string::npos);
  EXPECT_NE(message(R"({"type": "slider", "bodies": ["a", "b"], "anchor": [0, 0, 0]})").find("needs \"axis\""),
            std::string::npos);
  EXPECT_NE(message(R"({"type": "hinge", "bodies": ["a", "b"], "anchor": [0, 0, 0], "axis": [0, 1, 0],
                        "pto": {"damping": -1}})").find("joints[0].pto.damping must be >= 0"),
            std::string::npos);
}

}  // namespace
}  // namespace bhydro
