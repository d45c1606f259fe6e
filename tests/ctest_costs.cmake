# Expected durations of the suite's longest tests, as ctest's COST (tests/CMakeLists.txt includes
# this file into build*/tests/CTestTestfile.cmake after the gtest_discover_tests lists, so the
# names exist when it runs; a name that no longer exists is ignored). In a fresh clone ctest has
# no Testing/Temporary/CTestCostData.txt, starts the tests in their order and, with -j2, a long
# test started last leaves the other core idle at the end; with these costs it starts the longest
# first (once a run has written the cost data, ctest uses its own measurements). The values are
# seconds of the sanitizer build (docs/development.md, "Measured, fifth session"); only the order
# matters, so the Release build uses them too.
set(BHYDRO_TEST_COSTS
  QuadraticVelocitySceneTest.FixedBodyAddsTheFrequencyDomainQuadraticVelocityMean 365
  SimulationAutoDatabaseTest.FiniteDepthSceneSolvesInThatDepth 236
  bemGreenFunctionFiniteDepth.MatchesDirectQuadratureOverTheRange 221
  SimulationAutoDatabaseTest.SolvesOnceCachesAndReuses 165
  MovingBodyTermsSceneTest.FloatingSeedCylinder2DriftIsTheFarFieldAtTheSameMotions 160
  CoupledRadiation.TwoBodyPointAbsorberMatchesTheFrequencyDomainWithItsPto 151
  MovingBodyTermsSceneTest.FloatingSeedCylinder1DriftIsTheNearFieldAtTheSameMotions 137
  bemSolverFiniteDepth.BottomMountedCylinderMatchesMacCamyFuchs 103
  bemMiddleFieldDrift.SeedCylinderMatchesFarField 101
  bemNearFieldDrift.GradingTowardsTheBilgeConvergesTheFloatingCylinder 97
  bemFastSolver.DatabaseWithinOneTenthPercent 93
  MovingBodyTermsSceneTest.FloatingSeedCylinder1DriftWithTheCompleteTerms 67
  bemFastSolver.NoDenseMatrixOnTheFastPath 59
  bemSolver.SymmetricSolveEqualsTheFullSolve 58
  bemMiddleFieldDrift.FiniteDepthSeedCylinderMatchesFarField 56
  bemFastSolver.AgreesWithDenseSolver 50
  RadiationKernelPanelTest.CoefficientsRebuiltFromTheKernelMatchThePanelSolver 50
  bemNearFieldDrift.FixedCylinderLimits 47
  bemNearFieldDrift.CylinderMatchesFarField 46
  bemGreenFunction.MatchesDirectQuadratureOverTheRange 46
  ValidateTest.QuickValidationPassesAndWritesTheReport 42
  MovingBodyTermsSceneTest.FloatingHemisphereDriftIsTheFarFieldAtTheSameMotions 40
  bemCli.RejectsBadInput 38
  bemCli.SolvesTheFloatingBodiesOfASceneTogether 37
  bemSolverFiniteDepth.NearFieldMatchesFarFieldDriftInFiniteDepth 35
  bemSolver.HemisphereSurgeMatchesHulme 34
  bemMiddleFieldDrift.YawMomentOfAnAsymmetricBody 34
  MovingBodyTermsSceneTest.FloatingHemisphereDriftWithTheCompleteTerms 34
  bemMiddleFieldDrift.IndependentOfTheControlSurface 33
  PythonModule 33
  bemSolver.HemisphereHeaveMatchesHulmeMultipoles 32
  BemMpi.RanksWriteTheSingleProcessDatabase 32
  bemSolver.LidRemovesIrregularFrequencies 31
  bemFrequencyParallel.OneFrequencyDatabaseWithMiddleFieldIsTheSameOnOneTwoAndFourThreads 31
  SimulationCoupledDatabase.TheFileBhydroBemWritesOfTheSceneMovesAsTheSystemCoupledInCpp 30
  bemSolver.KramersKronigRebuildsAddedMass 28
  bemGreenFunctionFiniteDepth.LargeDepthReproducesInfiniteDepth 28
  bemSolverFiniteDepth.SymmetryAndNearFieldDriftInFiniteDepth 26
  bemFrequencyParallel.FastPathEqualsReferencePath 24
  bemCli.SolvesAndWritesJsonAndHdf5 24
)
list(LENGTH BHYDRO_TEST_COSTS bhydro_cost_entries)
math(EXPR bhydro_cost_last "${bhydro_cost_entries} - 1")
foreach(i RANGE 0 ${bhydro_cost_last} 2)
  math(EXPR j "${i} + 1")
  list(GET BHYDRO_TEST_COSTS ${i} bhydro_cost_test)
  list(GET BHYDRO_TEST_COSTS ${j} bhydro_cost_seconds)
  set_tests_properties(${bhydro_cost_test} PROPERTIES COST ${bhydro_cost_seconds})
endforeach()
