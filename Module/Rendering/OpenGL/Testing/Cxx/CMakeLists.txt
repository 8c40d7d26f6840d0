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
# The mapper's cell order (vtkPiecewiseVisibilitySort): MPVO on a grid, and
# its two face-matching paths (packed keys, three ids past 2^21) alike.
vtk_add_test_cxx(PiecewiseRenderingOpenGLCxxTests pt_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPiecewiseVisibilitySort.cxx)
vtk_test_cxx_executable(PiecewiseRenderingOpenGLCxxTests pt_tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
target_link_libraries(PiecewiseRenderingOpenGLCxxTests PRIVATE PiecewiseTestSupport)
