// The fast panel solver (hierarchical matrices by adaptive cross approximation, GMRES;
// plugin/src/core/bem/fast_solver.cpp) against the dense LU on the same panels: added mass,
// damping and excitation within 0.1 % (of the largest entry of each, the coupling terms being
// near zero), on a hemisphere, the seed paper's cylinder R = 1, T = 1 and a Wigley hull, with
// irregular-frequency removal; GMRES iteration counts reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>

#include "bhydro/bem_solver.h"
#include "bhydro/error.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/wetted_surface.h"

using namespace bhydro;
using namespace bhydro::bem;

namespace {

BemSolver solverFor(const TriangleMesh& hull, const Vec3& cg, BemLinearSolver kind) {
  std::vector<WaterlineSegment> waterline;
  const TriangleMesh wet = immersedMesh(hull, &waterline);
  BemOptions o;
  o.solver = kind;
  o.use_symmetry = false;
  o.reference_point = cg;
  BemSolver s(PanelMesh::fromTriangles(wet), o);
  std::vector<double> sizes = s.panels().size;
  std::sort(sizes.begin(), sizes.end());
  s.setLidPoints(lidPoints(waterline, 1.5 * sizes[sizes.size() / 2]));
  return s;
}

template <class M>
double maxAbs(const M& m) {
  return m.cwiseAbs().maxCoeff();
}

struct Case {
  const char* name;
  TriangleMesh hull;
  Vec3 cg;
  std::vector<double> omega;
};

}  // namespace

TEST(bemFastSolver, AgreesWithDenseSolver) {
  CylinderSpec seed;  // the seed paper's cylinder R = 1, T = 1, finer
  seed.circumferential = 32;
  seed.side_submerged = 6;
  seed.bottom_rings = 5;
  const std::vector<Case> cases = {
      {"hemisphere", makeSphere(1.0, 14, 36), Vec3(0.0, 0.0, -0.3), {1.8, 3.3}},
      {"seed cylinder", makeVerticalCylinder(seed), Vec3(0.0, 0.0, -0.5), {2.8}},
      {"wigley", makeWigleyHull(4.0, 0.6, 0.3, 0.2, 40, 8), Vec3(0.0, 0.0, -0.1), {3.0}},
  };
  for (const Case& c : cases) {
    const BemSolver dense = solverFor(c.hull, c.cg, BemLinearSolver::dense);
    const BemSolver fast = solverFor(c.hull, c.cg, BemLinearSolver::fast);
    EXPECT_FALSE(dense.usesFastSolver());
    ASSERT_TRUE(fast.usesFastSolver());
    for (double w : c.omega) {
      const FrequencyResult d = dense.solveFrequency(w, {0.0, 0.8});
      const FrequencyResult f = fast.solveFrequency(w, {0.0, 0.8});
      std::cout << c.name << ": " << fast.panels().count() << " panels, w = " << w << ": GMRES " << f.iterations
                << " iterations, compression " << f.compression << ", added mass error "
                << maxAbs(f.added_mass - d.added_mass) / maxAbs(d.added_mass) << ", damping error "
                << maxAbs(f.damping - d.damping) / maxAbs(d.damping) << "\n";
      EXPECT_EQ(d.iterations, 0);
      EXPECT_GT(f.iterations, 0) << c.name;
      EXPECT_LT(f.iterations, 200) << c.name;
      EXPECT_GT(f.compression, 0.0);
      // Compact small meshes have no admissible block (468 panels: all dense); the long hull has.
      EXPECT_LE(f.compression, 1.0) << c.name;
      if (std::string(c.name) == "wigley") EXPECT_LT(f.compression, 0.6);
      EXPECT_LE(maxAbs(f.added_mass - d.added_mass), 1e-3 * maxAbs(d.added_mass)) << c.name << ", w = " << w;
      EXPECT_LE(maxAbs(f.damping - d.damping), 1e-3 * maxAbs(d.damping)) << c.name << ", w = " << w;
      for (std::size_t h = 0; h < 2; ++h) {
        EXPECT_LE(maxAbs(f.diffraction[h] - d.diffraction[h]), 1e-3 * maxAbs(d.diffraction[h])) << c.name;
        EXPECT_LE(maxAbs(f.diffraction_potential.col(Eigen::Index(h)) - d.diffraction_potential.col(Eigen::Index(h))),
                  1e-3 * maxAbs(d.diffraction_potential.col(Eigen::Index(h))))
            << c.name;
      }
    }
  }
}

// A(inf) (no wave part: G = 1/r - 1/r1) by the fast solver against the dense one.
TEST(bemFastSolver, InfiniteFrequencyAddedMass) {
  const TriangleMesh hull = makeSphere(1.0, 14, 36);
  const Mat6 d = solverFor(hull, Vec3::Zero(), BemLinearSolver::dense).addedMassInfinite();
  const Mat6 f = solverFor(hull, Vec3::Zero(), BemLinearSolver::fast).addedMassInfinite();
  EXPECT_LE(maxAbs(f - d), 1e-3 * maxAbs(d));
}

// automatic chooses the dense LU below kFastSolverPanels unknowns per symmetry class, and bad
// tolerances are refused naming the value.
TEST(bemFastSolver, SelectionAndBadSettings) {
  const TriangleMesh wet = immersedMesh(makeSphere(1.0, 12, 24));
  BemOptions o;
  EXPECT_FALSE(BemSolver(PanelMesh::fromTriangles(wet), o).usesFastSolver());
  o.solver = BemLinearSolver::fast;
  o.fast_block_tolerance = 0.0;
  try {
    BemSolver s(PanelMesh::fromTriangles(wet), o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("block 0"), std::string::npos) << e.what();
  }
}
