# Piecewise::IOOpenEXR's C++ tests: the writer and reader round trip (float,
# half, metadata, errors) and render-window capture.
vtk_add_test_cxx(PiecewiseIOOpenEXRCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestOpenEXRReaderWriter.cxx)
vtk_test_cxx_executable(PiecewiseIOOpenEXRCxxTests tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
target_link_libraries(PiecewiseIOOpenEXRCxxTests PRIVATE PiecewiseTestSupport)
