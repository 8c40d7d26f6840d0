# Executables built on the Piecewise modules; installed with the package.
add_executable(piecewise-demo piecewiseDemo.cxx)
target_link_libraries(piecewise-demo PRIVATE
  Piecewise::Integration
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::RenderingCore
  VTK::InteractionStyle VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS piecewise-demo MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
set_target_properties(piecewise-demo PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS piecewise-demo RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# Micro-benchmark (Google Benchmark, Debian's libbenchmark-dev).
find_package(benchmark QUIET)
if (benchmark_FOUND)
  add_executable(piecewise-bench-integrators piecewiseBenchIntegrators.cxx)
  target_link_libraries(piecewise-bench-integrators PRIVATE
    Piecewise::Integration benchmark::benchmark
    VTK::CommonCore VTK::CommonDataModel VTK::IOLegacy VTK::RenderingCore
    VTK::InteractionStyle VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
  vtk_module_autoinit(TARGETS piecewise-bench-integrators MODULES
    VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
  set_target_properties(piecewise-bench-integrators PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  install(TARGETS piecewise-bench-integrators RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
else ()
  message(STATUS "Google Benchmark not found: piecewise-bench-integrators is not built")
endif ()
