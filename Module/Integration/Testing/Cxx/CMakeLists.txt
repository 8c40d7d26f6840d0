# Piecewise::Integration's C++ tests: integrators, kernels, transfer functions,
# ray casting (the float filter, the ray-cast function in VTK's mapper), ZSweep.

vtk_add_test_cxx(PiecewiseIntegrationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPiecewiseLinearKernel.cxx
  TestPiecewiseTransferFunction.cxx
  TestPiecewiseCompositing.cxx
  TestPiecewiseIntegratorAccuracy.cxx
  TestPiecewiseIntegratorConcurrency.cxx
  TestPiecewisePreIntegrator.cxx
  TestPiecewiseRayCastImageFilter.cxx
  TestPiecewiseRayTraversal.cxx
  TestPiecewiseStabilityAtlas.cxx)
vtk_add_test_cxx(PiecewiseIntegrationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT DISABLE_FLOATING_POINT_EXCEPTIONS
  TestPiecewiseZSweepMapper.cxx)
# Real datasets: skipped with a message when PIECEWISE_DATA_DIR has none.
set(TestPiecewiseRealScenes_ARGS --data-dir "${PIECEWISE_DATA_DIR}")
set(TestPiecewiseColorMaps_ARGS --data-dir "${PIECEWISE_DATA_DIR}")
set(TestPiecewiseAdaptiveIntegrator_ARGS --data-dir "${PIECEWISE_DATA_DIR}")
vtk_add_test_cxx(PiecewiseIntegrationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPiecewiseRealScenes.cxx
  TestPiecewiseColorMaps.cxx
  TestPiecewiseAdaptiveIntegrator.cxx)
# One baseline per integrator, same source file.
piecewise_add_integrator_tests(PiecewiseIntegrationCxxTests tests TestPiecewiseRayCastMapper
  INTEGRATORS Homogeneous Linear PartialPre Pre Quadrature Reference
  OPTIONS NO_DATA DISABLE_FLOATING_POINT_EXCEPTIONS)
# The watertight ray-cast function through VTK's mapper (one baseline image).
vtk_add_test_cxx(PiecewiseIntegrationCxxTests tests
  NO_DATA DISABLE_FLOATING_POINT_EXCEPTIONS
  TestPiecewiseRayCastFunction.cxx)
vtk_test_cxx_executable(PiecewiseIntegrationCxxTests tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
# The shared test helpers (Testing/Support) and scene files (Module/Tools).
target_link_libraries(PiecewiseIntegrationCxxTests PRIVATE PiecewiseTestSupport)
# The stability atlas sweep (Module/Tools/PiecewiseAtlas.h).
target_link_libraries(PiecewiseIntegrationCxxTests PRIVATE PiecewiseToolsAtlas)
