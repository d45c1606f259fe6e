# Expected durations of the suite's longest tests, as ctest's COST (tests/CMakeLists.txt includes
# this file into build*/tests/CTestTestfile.cmake after the gtest_discover_tests lists, so the
# names exist when it runs; a name that no longer exists is ignored). In a fresh clone ctest has
# no Testing/Temporary/CTestCostData.txt, starts the tests in their order and, with -j2, a long
# test started last leaves the other core idle at the end; with these costs it starts the longest
# first (once a run has written the cost data, ctest uses its own measurements). The values are
# the wall seconds of the 40 longest tests of the whole suite under ASan + UBSan at -O2, -j2, on
# a loaded machine (fifth session, docs/development.md); only the order matters, so the Release
# build uses them too.
set(BHYDRO_TEST_COSTS
  MovingBodyTermsSceneTest.FloatingSeedCylinder2DriftIsTheFarFieldAtTheSameMotions 521
  MovingBodyTermsSceneTest.FloatingSeedCylinder1DriftIsTheNearFieldAtTheSameMotions 435
  CoupledRadiation.TwoBodyPointAbsorberMatchesTheFrequencyDomainWithItsPto 250
  QuadraticVelocitySceneTest.FixedBodyAddsTheFrequencyDomainQuadraticVelocityMean 220
  bemNearFieldDrift.GradingTowardsTheBilgeConvergesTheFloatingCylinder 220
  bemMiddleFieldDrift.SeedCylinderMatchesFarField 186
  ValidateTest.QuickValidationPassesAndWritesTheReport 165
  bemFastSolver.DatabaseWithinOneTenthPercent 128
  SimulationAutoDatabaseTest.FiniteDepthSceneSolvesInThatDepth 108
  DampingModelsTest.LinearRollDecayHasTheLogarithmicDecrementOfItsDampingRatio 106
  WaveKernelsTest.CarriedPhasesMatchTheFreshEvaluationOverManySubsteps 96
  SimulationAutoDatabaseTest.SolvesOnceCachesAndReuses 92
  MovingBodyTermsSceneTest.FloatingHemisphereDriftIsTheFarFieldAtTheSameMotions 77
  IkedaRollDampingTest.BargeRollDecayLosesTheEnergyTheEstimatePredicts 75
  HydroWorldTest.AddedMassLargerThanTheBodyIsStableAndSetsThePeriod 71
  SimulationCoupledDatabase.TheFileBhydroBemWritesOfTheSceneMovesAsTheSystemCoupledInCpp 65
  bemFastSolver.AgreesWithDenseSolver 58
  bemSolverFiniteDepth.BottomMountedCylinderMatchesMacCamyFuchs 57
  bemMiddleFieldDrift.IndependentOfTheControlSurface 54
  RaoAnalysisTest.LongWavesAreFollowed 51
  RaoAnalysisTest.FirstHarmonicsIndependentOfHeightAndSecondQuadratic 50
  bemSolver.SymmetricSolveEqualsTheFullSolve 47
  DampingModelsTest.QuadraticRollDecayLosesTheEnergyOfItsDampingPerCycle 46
  BemMultiBody.ReciprocityErrorFallsWithThePanelSize 42
  RadiationSceneTest.LightBuoyIsStableAndDecaysAtTheFrequencyDomainNaturalFrequency 40
  WettedSurfaceTest.HermiteCrossingStartAgreesWithTheSecantStartToTheTolerance 39
  bemFrequencyParallel.OneFrequencyDatabaseWithMiddleFieldIsTheSameOnOneTwoAndFourThreads 38
  bemMiddleFieldDrift.YawMomentOfAnAsymmetricBody 36
  RadiationKernel.TruncationFollowsTheDecay 36
  bemNearFieldDrift.FixedCylinderLimits 35
  bemMiddleFieldDrift.FiniteDepthSeedCylinderMatchesFarField 32
  bemGreenFunctionFiniteDepth.MatchesDirectQuadratureOverTheRange 31
  BemMultiBody.BodiesNearFieldDriftsSumToTheGroupsFarField 30
  SecondOrderModelTest.QtfSlowDriftSpectrumMatchesTheFrequencyDomainWithinTenPercent 28
  SimulationCoupledDatabase.DroppingTheInteractionBlocksChangesTheMotion 27
  bemNearFieldDrift.CylinderMatchesFarField 25
  RadiationKernelPanelTest.CoefficientsRebuiltFromTheKernelMatchThePanelSolver 24
  bemSolver.HemisphereSurgeMatchesHulme 23
  RaoAnalysisTest.ResultsAreTheSameOnOneTwoAndFourThreads 23
)
list(LENGTH BHYDRO_TEST_COSTS bhydro_cost_entries)
math(EXPR bhydro_cost_last "${bhydro_cost_entries} - 1")
foreach(i RANGE 0 ${bhydro_cost_last} 2)
  math(EXPR j "${i} + 1")
  list(GET BHYDRO_TEST_COSTS ${i} bhydro_cost_test)
  list(GET BHYDRO_TEST_COSTS ${j} bhydro_cost_seconds)
  set_tests_properties(${bhydro_cost_test} PROPERTIES COST ${bhydro_cost_seconds})
endforeach()
