# Piecewise::IOOpenEXR's C++ tests: round trips of the writer's images
# (float, half, channels, attributes, a render window) and the reader and
# writer on files and input they must refuse or read independently.
vtk_add_test_cxx(PiecewiseIOOpenEXRCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestOpenEXRReaderWriter.cxx
  TestOpenEXRFiles.cxx)
vtk_test_cxx_executable(PiecewiseIOOpenEXRCxxTests tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS
  OpenEXRTestHelpers.cxx)
target_link_libraries(PiecewiseIOOpenEXRCxxTests PRIVATE PiecewiseTestSupport)
