vtk_add_test_cxx(PiecewiseIntegrationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPiecewiseLinearKernel.cxx
  TestPiecewiseTransferFunction.cxx
  TestPiecewiseCompositing.cxx
  TestPiecewiseIntegratorAccuracy.cxx
  TestPiecewiseIntegratorConcurrency.cxx
  TestPiecewisePreIntegrator.cxx
  TestPiecewiseRayCastImageFilter.cxx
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
set(piecewise_image_integrators Homogeneous Linear PartialPre Pre Quadrature Reference)
foreach (integrator IN LISTS piecewise_image_integrators)
  set(TestPiecewiseRayCastMapper${integrator}_ARGS --integrator ${integrator})
  vtk_add_test_cxx(PiecewiseIntegrationCxxTests tests
    NO_DATA DISABLE_FLOATING_POINT_EXCEPTIONS
    TestPiecewiseRayCastMapper${integrator},TestPiecewiseRayCastMapper.cxx)
endforeach ()
# The watertight ray-cast function through VTK's mapper (one baseline image).
vtk_add_test_cxx(PiecewiseIntegrationCxxTests tests
  NO_DATA DISABLE_FLOATING_POINT_EXCEPTIONS
  TestPiecewiseRayCastFunction.cxx)
vtk_test_cxx_executable(PiecewiseIntegrationCxxTests tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
# Scene files and default views (Module/Tools/PiecewiseScene.h).
target_link_libraries(PiecewiseIntegrationCxxTests PRIVATE PiecewiseToolsScene)
# vtkPiecewiseProjectedTetrahedraMapper (Piecewise::RenderingOpenGL), in its own
# test executable: one baseline per GPU kernel on the generated scene, post.vtk
# with its own assertions (skipped without the data), and the float-image
# comparison with vtkPiecewiseRayCastImageFilter and VTK's projected tetrahedra.
# --benchmark (run by hand, Documentation/projected-tetrahedra.md): ms per frame.
set(piecewise_pt_integrators Homogeneous Linear PartialPre Pre)
foreach (integrator IN LISTS piecewise_pt_integrators)
  set(TestPiecewiseProjectedTetrahedraMapper${integrator}_ARGS --integrator ${integrator})
  vtk_add_test_cxx(PiecewiseRenderingOpenGLCxxTests pt_tests
    NO_DATA DISABLE_FLOATING_POINT_EXCEPTIONS
    TestPiecewiseProjectedTetrahedraMapper${integrator},TestPiecewiseProjectedTetrahedraMapper.cxx)
endforeach ()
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
vtk_test_cxx_executable(PiecewiseRenderingOpenGLCxxTests pt_tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
target_link_libraries(PiecewiseRenderingOpenGLCxxTests PRIVATE PiecewiseToolsScene)
