// The Bullet adapter: forces inside substeps, determinism, free decay (plugin/src/bullet/hydro_world.cpp).
#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <LinearMath/btConvexHullComputer.h>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>

#include "bhydro/error.h"
#include "bhydro/bullet_world.h"
#include "bhydro/froude_krylov_model.h"
#include "bhydro/hydro_world.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/mesh_generators.h"
#include "fleet_hulls.h"

namespace bhydro {
namespace {

// The seed paper's first cylinder: R = 1, T = 1, CG 0.485 m above the keel, k_yy = 0.742 m,
// mass = the displacement of its panel mesh (so that it floats at its design draft).
FloatingBodyDef seedCylinder(double heave_offset) {
  FloatingBodyDef def;
  def.name = "cylinder";
  def.mesh = makeSeedCylinder1();
  def.cg = Vec3(0, 0, -1.0 + 0.485);
  const Hydrostatics h = computeHydrostatics(def.mesh, def.cg);
  def.mass = kDefaultDensity * h.volume;
  def.inertia = Vec3(def.mass * 0.742 * 0.742, def.mass * 0.742 * 0.742, def.mass * 0.5).asDiagonal();
  def.mesh_pose.position = Vec3(0, 0, heave_offset);
  return def;
}

TEST(HydroWorldTest, FreeHeaveDecayHasTheHydrostaticPeriod) {
  BulletWorld bw;
  HydroWorld hydro(&bw.world, WaveField());
  const FloatingBodyDef def = seedCylinder(0.01);
  FloatingBody& body = hydro.addBody(def);
  const double c33 = computeHydrostatics(def.mesh, def.cg).stiffness(2, 2);
  const double expected = 2.0 * kPi * std::sqrt(def.mass / c33);
  const double dt = 1e-3;
  std::vector<double> crossings;
  double prev = body.state().pose.position.z() - def.cg.z();
  for (int i = 0; i < 8000; ++i) {
    hydro.step(dt);
    const double z = body.state().pose.position.z() - def.cg.z();
    if (prev < 0.0 && z >= 0.0) crossings.push_back(hydro.time() - dt * z / (z - prev));
    prev = z;
  }
  ASSERT_GE(crossings.size(), 4u);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(period, expected, 0.005 * expected) << "expected " << expected;
}

std::vector<Vec3> trajectory(int substeps, int frames, double h) {
  BulletWorld bw;
  WaveFieldSettings s;
  HydroWorld hydro(&bw.world, WaveField::regular(s, 0.08, 3.0, 0.4));
  FloatingBodyDef def = seedCylinder(0.05);
  def.mesh_pose.orientation = quaternionFromRollPitchYaw(0.05, 0.02, 0.0);
  FloatingBody& body = hydro.addBody(def);
  std::vector<Vec3> out;
  for (int i = 0; i < frames; ++i) {
    // stepSimulation(substeps * h, substeps, h): Bullet's own substepping.
    bw.world.stepSimulation(substeps * h, substeps, h);
    const BodyState st = body.state();
    out.push_back(st.pose.position);
    out.push_back(rollPitchYawFromQuaternion(st.pose.orientation));
  }
  EXPECT_NEAR(hydro.time(), frames * substeps * h, 1e-12);
  return out;
}

TEST(HydroWorldTest, SameMotionForOneTwoAndFourSubsteps) {
  const double h = 1.0 / 512.0;
  const auto one = trajectory(1, 2048, h);
  const auto two = trajectory(2, 1024, h);
  const auto four = trajectory(4, 512, h);
  for (std::size_t i = 0; i < four.size() / 2; ++i) {
    // Frame i of the 4-substep run is frame 4i+3 of the 1-substep run.
    for (int k = 0; k < 2; ++k) {
      EXPECT_LT((four[2 * i + k] - one[2 * (4 * i + 3) + k]).norm(), 1e-9) << i;
      EXPECT_LT((two[2 * (2 * i + 1) + k] - one[2 * (4 * i + 3) + k]).norm(), 1e-9) << i;
    }
  }
  // And the motion is not trivial: the wave moves the body by centimetres.
  double zmin = 1e9, zmax = -1e9;
  for (std::size_t i = 0; i < one.size(); i += 2) {
    zmin = std::min(zmin, one[i].z());
    zmax = std::max(zmax, one[i].z());
  }
  EXPECT_GT(zmax - zmin, 0.05);
}

TEST(HydroWorldTest, RerunIsBitwiseIdentical) {
  const auto a = trajectory(2, 500, 1.0 / 400.0);
  const auto b = trajectory(2, 500, 1.0 / 400.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i] == b[i]) << i;
}

TEST(HydroWorldTest, FloatingBodiesNeverSleep) {
  BulletWorld bw;
  HydroWorld hydro(&bw.world, WaveField());
  FloatingBody& body = hydro.addBody(seedCylinder(0.0));
  for (int i = 0; i < 3000; ++i) hydro.step(0.01);
  EXPECT_TRUE(body.rigidBody()->isActive());
  EXPECT_EQ(body.rigidBody()->getActivationState(), DISABLE_DEACTIVATION);
}

TEST(HydroWorldTest, RecordsEachForceComponent) {
  BulletWorld bw;
  HydroWorld hydro(&bw.world, WaveField());
  const FloatingBodyDef def = seedCylinder(0.0);
  FloatingBody& body = hydro.addBody(def);
  hydro.step(0.01);
  ASSERT_EQ(body.lastWrenches().size(), 1u);
  EXPECT_EQ(body.lastWrenches()[0].first, "froude_krylov");
  // At its design draft the buoyancy carries the weight.
  EXPECT_NEAR(body.lastWrenches()[0].second.force.z(), def.mass * kDefaultGravity, 1e-6 * def.mass);
}

TEST(HydroWorldTest, NonFiniteStateIsAClearError) {
  BulletWorld bw;
  HydroWorld hydro(&bw.world, WaveField());
  FloatingBody& body = hydro.addBody(seedCylinder(0.0));
  btTransform t = body.rigidBody()->getWorldTransform();
  t.setOrigin(btVector3(0, 0, std::nan("")));
  body.rigidBody()->setWorldTransform(t);
  body.rigidBody()->setCenterOfMassTransform(t);
  try {
    hydro.step(0.01);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cylinder"), std::string::npos) << e.what();
  }
  EXPECT_THROW(hydro.step(0.0), Error);
  EXPECT_THROW(hydro.step(-0.01), Error);
}

TEST(HydroWorldTest, NonDiagonalInertiaUsesPrincipalAxes) {
  BulletWorld bw;
  HydroWorld hydro(&bw.world, WaveField());
  FloatingBodyDef def = seedCylinder(0.0);
  Mat3 I;
  I << 3000, 200, 0, 200, 2500, 0, 0, 0, 1500;
  def.inertia = I;
  FloatingBody& body = hydro.addBody(def);
  // The mesh pose is unchanged by the choice of body axes.
  const Pose mp = body.meshPose();
  EXPECT_LT(mp.position.norm(), 1e-12);
  EXPECT_LT(mp.orientation.angularDistance(Quat::Identity()), 1e-12);
  const btVector3 d = body.rigidBody()->getLocalInertia();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
  EXPECT_NEAR(d.x() + d.y() + d.z(), eig.eigenvalues().sum(), 1e-9);
}

}  // namespace
}  // namespace bhydro

namespace bhydro {
namespace {

// Added mass enters implicitly: heave and pitch periods 2 pi sqrt((m + A33) / C33) and
// 2 pi sqrt((I55 + A55) / C55), stable even when A exceeds the dry mass five times.
double periodOf(const std::function<double()>& signal, HydroWorld& hydro, double dt, int steps) {
  std::vector<double> crossings;
  double prev = signal();
  for (int i = 0; i < steps; ++i) {
    hydro.step(dt);
    const double v = signal();
    if (prev < 0.0 && v >= 0.0) crossings.push_back(hydro.time() - dt * v / (v - prev));
    prev = v;
  }
  if (crossings.size() < 3) return 0.0;
  return (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

TEST(HydroWorldTest, AddedMassLargerThanTheBodyIsStableAndSetsThePeriod) {
  for (double ratio : {0.5, 5.0}) {
    BulletWorld bw;
    HydroWorld hydro(&bw.world, WaveField());
    FloatingBodyDef def = seedCylinder(0.01);
    def.mesh_pose.orientation = quaternionFromRollPitchYaw(0.0, 0.01, 0.0);
    const double I55 = def.inertia(1, 1);
    def.added_mass(0, 0) = def.added_mass(1, 1) = 0.8 * ratio * def.mass;
    def.added_mass(2, 2) = ratio * def.mass;
    def.added_mass(3, 3) = def.added_mass(4, 4) = ratio * I55;
    // A surge-pitch coupling, as a real A(inf) has.
    def.added_mass(0, 4) = def.added_mass(4, 0) = 0.1 * ratio * def.mass;
    FloatingBody& body = hydro.addBody(def);
    const Hydrostatics h = computeHydrostatics(def.mesh, def.cg);
    const double expected = 2 * kPi * std::sqrt((def.mass + def.added_mass(2, 2)) / h.stiffness(2, 2));
    const double period =
        periodOf([&] { return body.state().pose.position.z() - def.cg.z(); }, hydro, 2e-3, 15000);
    EXPECT_NEAR(period, expected, 0.005 * expected) << "ratio " << ratio;
    EXPECT_LT(std::abs(body.state().pose.position.z() - def.cg.z()), 0.0101) << "grew: unstable";
    ASSERT_EQ(body.lastWrenches().back().first, "added_mass");
  }
}

}  // namespace
}  // namespace bhydro

#include <sstream>
#include <string>

#include "bhydro/csv_recorder.h"
#include "bhydro/scene.h"

namespace bhydro {
namespace {

// Twelve crates and barrels dropped close together into a 40-component directional sea over a
// sea bed, so that they splash, collide and stack: the time series as CSV text, with the force
// models of pass 1 on `threads` threads, and every body's final state to the last bit (the CSV
// has 10 digits).
struct CrowdRun {
  std::string csv;
  std::vector<double> final_state;
};
// `lattice`: every body's Froude-Krylov on the lattice wave path (forces.wave_sampling), whose
// scratch is per thread and reused by whichever bodies a thread takes.
CrowdRun crowdRun(int threads, bool lattice = false) {
  std::ostringstream scene;
  scene << R"({"water": {"depth": 8}, "dt": 0.0041666666666666666, "duration": 2.0, "threads": )" << threads << R"(,
    "waves": {"type": "irregular", "hs": 1.0, "tp": 4.5, "components": 40, "spreading": 4, "seed": 7},
    "static": [{"name": "bed", "shape": "plane", "position": [0, 0, -8]}],
    "bodies": [)";
  for (int i = 0; i < 12; ++i) {
    const double x = 1.1 * (i % 4), y = 1.1 * (i / 4), z = 0.3 + 0.25 * (i % 3);
    if (i > 0) scene << ",";
    scene << R"({"name": "b)" << i << R"(", "position": [)" << x << ", " << y << ", " << z << "], ";
    if (lattice) scene << R"("forces": {"wave_sampling": "lattice"}, )";
    if (i % 2 == 0)
      scene << R"("mass": 120, "mesh": {"generator": "box", "length": 0.9, "beam": 0.7, "draft": 0.25, "freeboard": 0.25, "nx": 4, "ny": 3, "nz": 2}})";
    else
      scene << R"("mass": 110, "orientation_deg": [90, 0, 30], "mesh": {"generator": "cylinder", "radius": 0.3, "draft": 0.45, "freeboard": 0.45, "circumferential": 16, "side_submerged": 3, "side_above": 3, "bottom_rings": 2, "deck_rings": 2}})";
  }
  scene << "]}";
  Simulation sim(parseScene(scene.str(), "crowd.json"));
  EXPECT_EQ(sim.hydro().threads(), threads);
  std::ostringstream csv;
  CsvRecorder recorder(sim.hydro());
  recorder.writeHeader(csv);
  for (int i = 0; i < 480; ++i) {
    sim.step();
    recorder.writeRow(csv);
  }
  CrowdRun run{csv.str(), {}};
  for (const auto& b : sim.hydro().bodies()) {
    const BodyState s = b->state();
    for (const double v : {s.pose.position.x(), s.pose.position.y(), s.pose.position.z(), s.pose.orientation.w(),
                           s.pose.orientation.x(), s.pose.orientation.y(), s.pose.orientation.z(),
                           s.linear_velocity.x(), s.linear_velocity.y(), s.linear_velocity.z(),
                           s.angular_velocity.x(), s.angular_velocity.y(), s.angular_velocity.z()})
      run.final_state.push_back(v);
  }
  return run;
}

// The run on 2 and 4 threads against `one`, byte for byte and to the last bit.
void expectTheSameOnTwoAndFourThreads(const CrowdRun& one, bool lattice) {
  EXPECT_GT(one.csv.size(), 100000u);
  for (const int threads : {2, 4}) {
    const CrowdRun many = crowdRun(threads, lattice);
    EXPECT_TRUE(many.csv == one.csv) << threads << " threads: the CSV differs";
    EXPECT_TRUE(many.final_state == one.final_state) << threads << " threads: a final state differs in its last bits";
  }
}

// Issue 13: the bodies' force models run in parallel, and the run is the same byte for byte on
// 1, 2 and 4 threads (contacts included: Bullet's step stays on one thread).
TEST(HydroWorldTest, ParallelForcesGiveTheSameCsvBytesOnOneTwoAndFourThreads) {
  expectTheSameOnTwoAndFourThreads(crowdRun(1), false);
}

// The same on the lattice wave path (issue 13, fourth session: its node sums in blocks): the
// lattices and their scratch are rebuilt per body and substep on whichever thread takes the
// body, so that nothing of one body's lattice may leak into another's.
TEST(HydroWorldTest, ParallelLatticeForcesGiveTheSameCsvBytesOnOneTwoAndFourThreads) {
  const CrowdRun one = crowdRun(1, true);
  EXPECT_FALSE(one.csv == crowdRun(1, false).csv) << "the scene's lattice setting did not reach the bodies";
  expectTheSameOnTwoAndFourThreads(one, true);
}

// Volume of the convex hull of `points` (Bullet's btConvexHullComputer), by the divergence
// theorem over its faces fanned from their first vertex.
double convexHullVolume(const std::vector<Vec3>& points) {
  btConvexHullComputer computer;
  computer.compute(points.data()->data(), static_cast<int>(sizeof(Vec3)), static_cast<int>(points.size()), 0.0, 0.0);
  double volume = 0.0;
  for (int f = 0; f < computer.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    const btVector3& a = computer.vertices[first->getSourceVertex()];
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace(); e->getTargetVertex() != first->getSourceVertex();
         e = e->getNextEdgeOfFace()) {
      const btVector3& b = computer.vertices[e->getSourceVertex()];
      const btVector3& c = computer.vertices[e->getTargetVertex()];
      volume += a.dot(b.cross(c)) / 6.0;
    }
  }
  return volume;
}

// The collision shape (contacts only) is the convex hull of the hull's corners, reduced by
// btShapeHull when it has more than 64; the force models keep the full hull. The fleet's meshes:
// a box (8 corners, exact), a barrel (40 rim points, exact) and a small Wigley hull (190 corners
// reduced to 53). The shape stays inside the mesh's bounding box, keeps 98 % of its extent along
// each axis and 95 % of its volume (the Wigley hull's: 98.9 %, the same extent), and never
// exceeds the convex hull of the mesh; the Froude-Krylov force is that of the full mesh, bitwise.
TEST(HydroWorldTest, CollisionShapeIsAReducedHullCloseToTheHydrodynamicHull) {
  for (const test::FleetHull& hull : test::fleetHullMeshes()) {
    const char* name = hull.name;
    const TriangleMesh& mesh = hull.mesh;
    BulletWorld bw;
    const WaveField waves = WaveField::regular(WaveFieldSettings{}, 0.2, 2.0, 0.3);
    HydroWorld hydro(&bw.world, waves);
    FloatingBodyDef def;
    def.name = name;
    def.mesh = mesh;
    def.mass = 400.0;
    def.inertia = Vec3(100.0, 120.0, 140.0).asDiagonal();
    FloatingBody& body = hydro.addBody(def);
    const auto* shape = dynamic_cast<const btConvexHullShape*>(body.rigidBody()->getCollisionShape());
    ASSERT_NE(shape, nullptr) << name;
    EXPECT_LE(shape->getNumPoints(), 64) << name;
    std::vector<Vec3> points;
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (int i = 0; i < shape->getNumPoints(); ++i) {
      const btVector3& p = shape->getUnscaledPoints()[i];
      points.emplace_back(p.x(), p.y(), p.z());
      lo = lo.cwiseMin(points.back());
      hi = hi.cwiseMax(points.back());
    }
    Vec3 mesh_lo, mesh_hi;
    mesh.boundingBox(mesh_lo, mesh_hi);
    const Vec3 extent = mesh_hi - mesh_lo;
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(lo[a], mesh_lo[a] - 1e-9) << name;  // never outside the hull
      EXPECT_LE(hi[a], mesh_hi[a] + 1e-9) << name;
      EXPECT_GE(hi[a] - lo[a], 0.98 * extent[a]) << name << " axis " << a;
    }
    const double mesh_volume = mesh.signedVolume(), hull_volume = convexHullVolume(points);
    EXPECT_LE(hull_volume, convexHullVolume(mesh.vertices) * (1.0 + 1e-9)) << name;
    EXPECT_GE(hull_volume, 0.95 * mesh_volume) << name;
    std::cout << name << ": " << shape->getNumPoints() << " collision points, volume " << hull_volume
              << " m^3 against the mesh's " << mesh_volume << ", extent " << (hi - lo).transpose() << " against "
              << extent.transpose() << "\n";
    // The hydrodynamic hull is the whole mesh: the body's Froude-Krylov force is the full mesh's.
    EXPECT_EQ(body.hull().triangles.size(), mesh.triangles.size()) << name;
    auto* fk = body.findForceModel<FroudeKrylovModel>();
    ASSERT_NE(fk, nullptr);
    Pose pose;
    pose.position = Vec3(0.1, -0.2, 0.05);
    WettedSurfaceIntegrator full(mesh);
    const Wrench expected = full.integrate(pose, waves, 1.3, fk->options());
    const Wrench got = fk->integrator().integrate(pose, waves, 1.3, fk->options());
    EXPECT_EQ(got.force, expected.force) << name;
    EXPECT_EQ(got.moment, expected.moment) << name;
  }
}

}  // namespace
}  // namespace bhydro
