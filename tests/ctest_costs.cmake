# Expected durations of the suite's longest tests, as ctest's COST (tests/CMakeLists.txt includes
# this file into build*/tests/CTestTestfile.cmake after the gtest_discover_tests lists, so the
# names exist when it runs; a name that no longer exists is ignored). In a fresh clone ctest has
# no Testing/Temporary/CTestCostData.txt, starts the tests in their order and, with -j2, a long
# test started last leaves the other core idle at the end; with these costs it starts the longest
# first (once a run has written the cost data, ctest uses its own measurements). The values are
# the wall seconds of the 40 longest tests of the whole suite under ASan + UBSan at -O2, -j2, on
# a loaded machine (sixth session, docs/development.md "Measured, sixth session": libFuzzer's
# coverage off the suite, -fvisibility-inlines-hidden); only the order matters, so the Release
# build uses them too. A renamed test loses its cost (and may start last): refresh the list.
# (Cylinder 1's moving-body test moved to 10 graded rows after this run: about 400 s of CPU
# under the sanitizers, drift-fig6 branch, so it is given 300 to start first.)
set(BHYDRO_TEST_COSTS
  MovingBodyTermsSceneTest.FloatingSeedCylinder2DriftIsTheFarFieldAtTheSameMotions 218
  MovingBodyTermsSceneTest.FloatingSeedCylinder1DriftIsTheFarFieldAtTheSameMotions 300
  CoupledRadiation.TwoBodyPointAbsorberMatchesTheFrequencyDomainWithItsPto 91
  bemNearFieldDrift.GradingTowardsTheBilgeConvergesTheFloatingCylinder 84
  ValidateTest.QuickValidationPassesAndWritesTheReport 69
  WaveKernelsTest.CarriedPhasesMatchTheFreshEvaluationOverManySubsteps 68
  bemMiddleFieldDrift.SeedCylinderMatchesFarField 62
  QuadraticVelocitySceneTest.FixedBodyAddsTheFrequencyDomainQuadraticVelocityMean 54
  bemFastSolver.DatabaseWithinOneTenthPercent 50
  SimulationAutoDatabaseTest.FiniteDepthSceneSolvesInThatDepth 45
  DampingModelsTest.LinearRollDecayHasTheLogarithmicDecrementOfItsDampingRatio 45
  IkedaRollDampingTest.BargeRollDecayLosesTheEnergyTheEstimatePredicts 38
  SimulationCoupledDatabase.TheFileBhydroBemWritesOfTheSceneMovesAsTheSystemCoupledInCpp 36
  SimulationAutoDatabaseTest.SolvesOnceCachesAndReuses 33
  MovingBodyTermsSceneTest.FloatingHemisphereDriftIsTheFarFieldAtTheSameMotions 32
  DampingModelsTest.QuadraticRollDecayLosesTheEnergyOfItsDampingPerCycle 32
  RaoAnalysisTest.FirstHarmonicsIndependentOfHeightAndSecondQuadratic 31
  RenderCli.RendersADemoAndASceneFile 29
  bemSolver.SymmetricSolveEqualsTheFullSolve 28
  HydroWorldTest.AddedMassLargerThanTheBodyIsStableAndSetsThePeriod 27
  bemFastSolver.AgreesWithDenseSolver 27
  bemNearFieldDrift.FixedCylinderLimits 26
  WettedSurfaceTest.HermiteCrossingStartAgreesWithTheSecantStartToTheTolerance 25
  bemSolverFiniteDepth.BottomMountedCylinderMatchesMacCamyFuchs 24
  bemMiddleFieldDrift.IndependentOfTheControlSurface 23
  SimulationCoupledDatabase.BodiesNamingOneFileMoveAsTheSystemCoupledInCpp 22
  bemGreenFunctionFiniteDepth.MatchesDirectQuadratureOverTheRange 21
  bemMiddleFieldDrift.YawMomentOfAnAsymmetricBody 20
  BemMultiBody.ReciprocityErrorFallsWithThePanelSize 20
  RadiationSceneTest.LightBuoyIsStableAndDecaysAtTheFrequencyDomainNaturalFrequency 20
  bemMiddleFieldDrift.FiniteDepthSeedCylinderMatchesFarField 20
  bemFrequencyParallel.OneFrequencyDatabaseWithMiddleFieldIsTheSameOnOneTwoAndFourThreads 19
  BemMultiBody.BodiesNearFieldDriftsSumToTheGroupsFarField 19
  RaoAnalysisTest.LongWavesAreFollowed 18
  SimulationCoupledDatabase.BodiesAtTheirOwnPositionsReadAFileInWorldCoordinates 17
  SimulationCoupledDatabase.GroupsTheFileCannotDescribeAreRefused 17
  SimulationCoupledDatabase.DroppingTheInteractionBlocksChangesTheMotion 15
  RadiationKernelPanelTest.CoefficientsRebuiltFromTheKernelMatchThePanelSolver 15
  bemNearFieldDrift.CylinderMatchesFarField 14
  RadiationKernel.TruncationFollowsTheDecay 13
)
list(LENGTH BHYDRO_TEST_COSTS bhydro_cost_entries)
math(EXPR bhydro_cost_last "${bhydro_cost_entries} - 1")
foreach(i RANGE 0 ${bhydro_cost_last} 2)
  math(EXPR j "${i} + 1")
  list(GET BHYDRO_TEST_COSTS ${i} bhydro_cost_test)
  list(GET BHYDRO_TEST_COSTS ${j} bhydro_cost_seconds)
  set_tests_properties(${bhydro_cost_test} PROPERTIES COST ${bhydro_cost_seconds})
endforeach()
