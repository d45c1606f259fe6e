// HydroDatabase checks and re-expression about another point (plugin/src/core/hydro_database.cpp).
#include <gtest/gtest.h>

#include "bhydro/error.h"
#include "bhydro/hydro_database.h"
#include "test_support.h"

namespace bhydro {
namespace {

using test::errorOf;

HydroDatabase small() {
  HydroDatabase db;
  db.source = "small";
  db.omega = {0.5, 1.0};
  db.heading = {0.0};
  for (int i = 0; i < 2; ++i) {
    Mat6 a = Mat6::Random();
    db.added_mass.push_back(a * a.transpose());
    db.damping.push_back(Mat6::Identity() * (i + 1));
  }
  db.excitation = {{CVec6::Random(), CVec6::Random()}};
  db.reference_point = Vec3(0.2, -0.1, -0.5);
  return db;
}

TEST(HydroDatabaseTest, MovingTheReferencePointPreservesPowerAndRoundTrips) {
  HydroDatabase db = small();
  const HydroDatabase original = db;
  const Vec3 q(1.0, 0.5, 0.3);
  moveReferencePoint(db, q);
  // The same rigid motion seen from both points: V_old = T V_new; the power F . V is invariant.
  const Vec6 v_new = Vec6::Random();
  const Vec3 r = original.reference_point - q;
  Vec6 v_old = v_new;
  v_old.head<3>() += v_new.tail<3>().cross(r);
  const double p_old = v_old.dot(original.damping[1] * v_old);
  const double p_new = v_new.dot(db.damping[1] * v_new);
  EXPECT_NEAR(p_old, p_new, 1e-9 * std::abs(p_old));
  // Moment about the new point of the excitation: M + r x F.
  const Eigen::Matrix<Complex, 3, 1> F = original.excitation[0][0].head<3>();
  const Eigen::Matrix<Complex, 3, 1> M = original.excitation[0][0].tail<3>();
  // (Eigen's cross() conjugates complex results: write r x F out.)
  const Eigen::Matrix<Complex, 3, 1> expected =
      M + Eigen::Matrix<Complex, 3, 1>(r.y() * F.z() - r.z() * F.y(), r.z() * F.x() - r.x() * F.z(),
                                       r.x() * F.y() - r.y() * F.x());
  EXPECT_LT((db.excitation[0][0].tail<3>() - expected).norm(), 1e-12);
  moveReferencePoint(db, original.reference_point);
  EXPECT_LT((db.added_mass[0] - original.added_mass[0]).norm(), 1e-9);
  EXPECT_LT((db.excitation[0][1] - original.excitation[0][1]).norm(), 1e-12);
}

TEST(HydroDatabaseTest, ValidateNamesTheBadField) {
  HydroDatabase db = small();
  db.omega = {1.0, 0.5};
  try {
    db.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("omega"), std::string::npos);
  }
  db = small();
  db.excitation[0].pop_back();
  EXPECT_THROW(db.validate(), Error);
}

MultiBodyDatabase twoBodies() {
  MultiBodyDatabase db;
  db.source = "two";
  db.omega = {0.5, 1.0};
  db.heading = {0.0, 1.0};
  for (int b = 0; b < 2; ++b) {
    MultiBodyDatabase::Body body;
    body.name = b ? "spar" : "float";
    body.reference_point = Vec3(0, 0, -0.5 * b);
    body.hydrostatic_stiffness(2, 2) = 1000.0 * (b + 1);
    db.bodies.push_back(body);
  }
  for (int w = 0; w < 2; ++w) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Random(12, 12);
    db.added_mass.push_back(a * a.transpose());
    db.damping.push_back(Eigen::MatrixXd::Identity(12, 12) * (w + 1));
  }
  for (int h = 0; h < 2; ++h) db.excitation.push_back({Eigen::VectorXcd::Random(12), Eigen::VectorXcd::Random(12)});
  return db;
}

TEST(MultiBodyDatabaseTest, BodyTakesItsOwnDiagonalBlocks) {
  const MultiBodyDatabase db = twoBodies();
  EXPECT_NO_THROW(db.validate());
  const HydroDatabase spar = db.body(1);
  EXPECT_NO_THROW(spar.validate());
  EXPECT_EQ(spar.added_mass[1], Mat6(db.added_mass[1].block<6, 6>(6, 6)));
  EXPECT_EQ(spar.excitation[1][0], CVec6(db.excitation[1][0].segment<6>(6)));
  EXPECT_EQ(spar.reference_point, Vec3(0, 0, -0.5));
  EXPECT_EQ(spar.hydrostatic_stiffness(2, 2), 2000.0);
  EXPECT_NE(spar.source.find("spar"), std::string::npos);
}

TEST(MultiBodyDatabaseTest, FromSingleRoundTrips) {
  const HydroDatabase one = small();
  const MultiBodyDatabase m = MultiBodyDatabase::fromSingle(one);
  EXPECT_EQ(m.bodyCount(), 1u);
  EXPECT_NO_THROW(m.validate());
  const HydroDatabase back = selectBody(m);
  EXPECT_EQ(back.added_mass[1], one.added_mass[1]);
  EXPECT_EQ(back.excitation[0][1], one.excitation[0][1]);
  EXPECT_EQ(back.reference_point, one.reference_point);
}

TEST(MultiBodyDatabaseTest, OneBodyOfSeveralMustBeNamed) {
  const MultiBodyDatabase db = twoBodies();
  try {
    selectBody(db);
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("2 bodies"), std::string::npos) << m;
    EXPECT_NE(m.find("'spar'"), std::string::npos) << m;
  }
  EXPECT_EQ(selectBody(db, 2).hydrostatic_stiffness(2, 2), 2000.0);
  EXPECT_THROW(selectBody(db, 3), Error);
  MultiBodyDatabase bad = db;
  bad.added_mass[0] = Eigen::MatrixXd::Zero(6, 6);
  try {
    bad.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected 12 x 12"), std::string::npos) << e.what();
  }
}

// Each body's point moved: the diagonal blocks and each body's forces as the one-body move of
// that body alone; the interaction blocks keep A_ab = A_ba^T and the power of any rigid motion
// of the two bodies, V_old^T B V_old = V_new^T B' V_new; moving back restores the file.
TEST(MultiBodyDatabaseTest, MovingEveryReferencePointMatchesTheOneBodyMoveAndKeepsTheSymmetry) {
  MultiBodyDatabase db = twoBodies();
  for (auto& d : db.damping) {
    const Eigen::MatrixXd r = Eigen::MatrixXd::Random(12, 12);
    d = r * r.transpose();
  }
  const MultiBodyDatabase original = db;
  const std::vector<Vec3> to = {Vec3(1.0, 0.5, 0.3), Vec3(-2.0, 0.1, -3.0)};
  moveReferencePoints(db, to);
  for (std::size_t b = 0; b < 2; ++b) {
    HydroDatabase one = original.body(b);
    moveReferencePoint(one, to[b]);
    const HydroDatabase moved = db.body(b);
    EXPECT_LT((moved.added_mass[1] - one.added_mass[1]).norm(), 1e-12 * one.added_mass[1].norm());
    EXPECT_LT((moved.excitation[1][0] - one.excitation[1][0]).norm(), 1e-12 * one.excitation[1][0].norm());
    EXPECT_EQ(moved.reference_point, to[b]);
  }
  EXPECT_LT((db.added_mass[0] - db.added_mass[0].transpose()).norm(), 1e-12 * db.added_mass[0].norm());
  Eigen::VectorXd v_new = Eigen::VectorXd::Random(12), v_old = v_new;
  for (int b = 0; b < 2; ++b) {
    const Vec3 r = original.bodies[b].reference_point - to[b];
    v_old.segment<3>(6 * b) += Vec3(v_new.segment<3>(6 * b + 3)).cross(r);
  }
  const double p_old = v_old.dot(original.damping[1] * v_old), p_new = v_new.dot(db.damping[1] * v_new);
  EXPECT_NEAR(p_old, p_new, 1e-9 * std::abs(p_old));
  moveReferencePoints(db, {original.bodies[0].reference_point, original.bodies[1].reference_point});
  EXPECT_LT((db.damping[1] - original.damping[1]).norm(), 1e-9);
  EXPECT_LT((db.excitation[0][1] - original.excitation[0][1]).norm(), 1e-12);
}

TEST(MultiBodyDatabaseTest, SelectingBodiesKeepsTheirBlocksInTheGivenOrder) {
  const MultiBodyDatabase db = twoBodies();
  const MultiBodyDatabase swapped = selectBodies(db, {1, 0});
  EXPECT_NO_THROW(swapped.validate());
  EXPECT_EQ(swapped.bodies[0].name, "spar");
  EXPECT_EQ(Mat6(swapped.added_mass[1].block<6, 6>(0, 6)), Mat6(db.added_mass[1].block<6, 6>(6, 0)));
  EXPECT_EQ(CVec6(swapped.excitation[1][0].segment<6>(6)), CVec6(db.excitation[1][0].segment<6>(0)));
  EXPECT_EQ(selectBodies(db, {1}).dofCount(), 6u);
  EXPECT_NE(std::string(errorOf([&] { selectBodies(db, {0, 0}); })).find("requested twice"), std::string::npos);
  EXPECT_NE(std::string(errorOf([&] { selectBodies(db, {2}); })).find("body 3 requested"), std::string::npos);
}

}  // namespace
}  // namespace bhydro
