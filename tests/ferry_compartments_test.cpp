// The ferry's standard compartment layout (plugin/src/core/mesh/ferry_compartments.cpp): every
// compartment closed, inside the hull, none overlapping, their volumes those of their boxes.
#include <gtest/gtest.h>

#include "bhydro/ferry_compartments.h"
#include "bhydro/hydrostatics.h"

namespace bhydro {
namespace {

TEST(FerryCompartmentsTest, BoxesLieInsideTheHullAndDoNotOverlap) {
  const FerrySpec s;
  const auto boxes = ferryCompartmentBoxes(s);
  ASSERT_EQ(boxes.size(), 6u);
  for (const auto& b : boxes) {
    // Inside the hull: within its height and, at both ends of the box, within the half-breadth.
    EXPECT_GT(b.min.z(), -s.draft) << b.name;
    EXPECT_LT(b.max.z(), s.depth - s.draft + s.car_deck_height) << b.name;
    for (double x : {b.min.x(), b.max.x()}) EXPECT_LT(b.max.y(), ferryHalfBreadth(s, x)) << b.name;
    EXPECT_NEAR(b.min.y(), -b.max.y(), 1e-12) << b.name;
  }
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const bool apart = (boxes[i].max.array() < boxes[j].min.array()).any() ||
                         (boxes[j].max.array() < boxes[i].min.array()).any();
      EXPECT_TRUE(apart) << boxes[i].name << " and " << boxes[j].name;
    }
  // The holds and the engine room below the car deck, the car deck above it.
  EXPECT_NEAR(boxes.back().min.z(), s.depth - s.draft + 0.05, 1e-12);
}

TEST(FerryCompartmentsTest, MeshesAreClosedWithTheBoxVolumes) {
  const FerrySpec s;
  const FloodingDef def = ferryCompartments(s);
  const auto boxes = ferryCompartmentBoxes(s);
  ASSERT_EQ(def.compartments.size(), boxes.size());
  double total = 0.0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    TriangleMesh m = def.compartments[i].mesh;
    MeshValidationOptions strict;
    strict.require_closed = true;
    EXPECT_TRUE(validateMesh(m, strict).closed);
    const Vec3 size = boxes[i].max - boxes[i].min;
    EXPECT_NEAR(m.signedVolume(), size.prod(), 1e-9 * size.prod()) << boxes[i].name;
    Vec3 lo, hi;
    m.boundingBox(lo, hi);
    EXPECT_LT((lo - boxes[i].min).norm() + (hi - boxes[i].max).norm(), 1e-12) << boxes[i].name;
    EXPECT_EQ(def.compartments[i].name, boxes[i].name);
    total += size.prod();
  }
  // Together they fill the middle body (70 m x 20 m, keel to upper deck) but for 0.05 m insets:
  // a double bottom 0.15 x 9 m = 1.35 m high, four 17.5 m spaces to the car deck 7.65 m above it,
  // the 5 m high car deck.
  const double inner = 0.1;
  const double expected = (20.0 - inner) * ((70.0 - inner) * (1.35 - inner) + 4.0 * (17.5 - inner) * (7.65 - inner) +
                                            (70.0 - inner) * (5.0 - inner));
  EXPECT_NEAR(total, expected, 1e-9 * expected);
}

TEST(FerryCompartmentsTest, SpecFromSceneParameters) {
  const FerrySpec s = ferrySpecFromParams({{"length", 60.0}, {"nx", 20.4}, {"transom_fraction", 0.5}});
  EXPECT_DOUBLE_EQ(s.length, 60.0);
  EXPECT_EQ(s.nx, 20);
  EXPECT_DOUBLE_EQ(s.transom_fraction, 0.5);
  EXPECT_DOUBLE_EQ(s.beam, FerrySpec{}.beam);
}

}  // namespace
}  // namespace bhydro
