# What the C++ tests of every module share (PiecewiseTestSupport.h): one
# assertion style, the baseline view, the data directory, every integrator.
add_library(PiecewiseTestSupport STATIC PiecewiseTestSupport.cxx)
target_include_directories(PiecewiseTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PiecewiseTestSupport
  PUBLIC PiecewiseToolsScene Piecewise::Integration VTK::CommonCore
  PRIVATE VTK::CommonDataModel VTK::RenderingCore)
