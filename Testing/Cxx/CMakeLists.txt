# One test per name in INTEGRATORS from the source file <test>.cxx: test
# <test><integrator>, run with --integrator <integrator> and vtk_add_test_cxx's
# OPTIONS (NO_DATA, ...). Appends to the list `tests_var` like vtk_add_test_cxx.
function (piecewise_add_integrator_tests exe tests_var test)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "INTEGRATORS;OPTIONS")
  foreach (integrator IN LISTS arg_INTEGRATORS)
    set(${test}${integrator}_ARGS --integrator ${integrator})
    vtk_add_test_cxx(${exe} ${tests_var} ${arg_OPTIONS} ${test}${integrator},${test}.cxx)
  endforeach ()
  set(${tests_var} "${${tests_var}}" PARENT_SCOPE)
endfunction ()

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
  TestOpenEXRReaderWriter.cxx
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
# Scene files and default views (Module/Tools/PiecewiseScene.h).
target_link_libraries(PiecewiseIntegrationCxxTests PRIVATE PiecewiseToolsScene)
# The stability atlas sweep (Module/Tools/PiecewiseAtlas.h).
target_link_libraries(PiecewiseIntegrationCxxTests PRIVATE PiecewiseToolsAtlas)
# vtkPiecewiseProjectedTetrahedraMapper (Piecewise::RenderingOpenGL), in its own
# test executable: one baseline per GPU kernel on the generated scene, post.vtk
# with its own assertions (skipped without the data), and the float-image
# comparison with vtkPiecewiseRayCastImageFilter and VTK's projected tetrahedra.
# --benchmark (run by hand, Documentation/projected-tetrahedra.md): ms per frame.
piecewise_add_integrator_tests(PiecewiseRenderingOpenGLCxxTests pt_tests
  TestPiecewiseProjectedTetrahedraMapper
  INTEGRATORS Homogeneous Linear PartialPre Pre
  OPTIONS NO_DATA DISABLE_FLOATING_POINT_EXCEPTIONS)
set(TestPiecewiseProjectedTetrahedraMapperPost_ARGS
  --integrator Linear --scene post.vtk --array Pressure --data-dir "${PIECEWISE_DATA_DIR}")
vtk_add_test_cxx(PiecewiseRenderingOpenGLCxxTests pt_tests
  NO_DATA NO_VALID DISABLE_FLOATING_POINT_EXCEPTIONS
  TestPiecewiseProjectedTetrahedraMapperPost,TestPiecewiseProjectedTetrahedraMapper.cxx)
vtk_add_test_cxx(PiecewiseRenderingOpenGLCxxTests pt_tests
  NO_DATA NO_VALID NO_OUTPUT DISABLE_FLOATING_POINT_EXCEPTIONS
  TestPiecewiseProjectedTetrahedraFilterMatch.cxx)
# The colour maps people use, on the real meshes, against the float filter.
set(TestPiecewiseProjectedTetrahedraColorMaps_ARGS --data-dir "${PIECEWISE_DATA_DIR}")
vtk_add_test_cxx(PiecewiseRenderingOpenGLCxxTests pt_tests
  NO_DATA NO_VALID NO_OUTPUT DISABLE_FLOATING_POINT_EXCEPTIONS
  TestPiecewiseProjectedTetrahedraColorMaps.cxx)
# The mapper's CPU slab geometry (vtkPiecewiseSlabGeometry), without OpenGL.
vtk_add_test_cxx(PiecewiseRenderingOpenGLCxxTests pt_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPiecewiseSlabGeometry.cxx)
vtk_test_cxx_executable(PiecewiseRenderingOpenGLCxxTests pt_tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
target_link_libraries(PiecewiseRenderingOpenGLCxxTests PRIVATE PiecewiseToolsScene)
