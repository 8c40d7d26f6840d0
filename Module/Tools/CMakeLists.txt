# Executables built on the Piecewise modules; installed with the package.

# The colour-map presets (ParaView 5.11's, see README.md), embedded in the
# tools so that an installed piecewise-bench needs no data file.
set(piecewise_presets "${CMAKE_CURRENT_SOURCE_DIR}/ColorMapPresets.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${piecewise_presets}")
file(READ "${piecewise_presets}" piecewise_presets_text)
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/PiecewiseColorMapPresets.cxx"
  CONTENT "// Generated from ColorMapPresets.json by Module/Tools/CMakeLists.txt.\n\
extern const char* const PiecewiseColorMapPresetsJSON;\n\
const char* const PiecewiseColorMapPresetsJSON = R\"json(@piecewise_presets_text@)json\";\n"
  @ONLY)

# Scene files, default views and colour maps, shared by the tools and the tests.
add_library(PiecewiseToolsScene STATIC PiecewiseScene.cxx PiecewiseColorMaps.cxx
  PiecewiseConstantScene.cxx
  "${CMAKE_CURRENT_BINARY_DIR}/PiecewiseColorMapPresets.cxx")
target_include_directories(PiecewiseToolsScene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PiecewiseToolsScene PUBLIC
  Piecewise::Integration VTK::CommonCore VTK::CommonDataModel VTK::IOExodus VTK::IOLegacy
  VTK::IOXML VTK::RenderingCore PRIVATE VTK::jsoncpp)
set_target_properties(PiecewiseToolsScene PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Micro-benchmark (Google Benchmark, Debian's libbenchmark-dev).
find_package(benchmark QUIET)
if (benchmark_FOUND)
  add_executable(piecewise-bench-integrators piecewiseBenchIntegrators.cxx)
  target_link_libraries(piecewise-bench-integrators PRIVATE
    Piecewise::Integration PiecewiseToolsBench PiecewiseToolsScene benchmark::benchmark
    VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeneral VTK::IOExodus VTK::IOLegacy
    VTK::RenderingCore
    VTK::InteractionStyle VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
  vtk_module_autoinit(TARGETS piecewise-bench-integrators MODULES
    VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
  set_target_properties(piecewise-bench-integrators PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  install(TARGETS piecewise-bench-integrators RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
else ()
  message(STATUS "Google Benchmark not found: piecewise-bench-integrators is not built")
endif ()

# piecewise-bench's steps, by job (piecewiseBench.cxx lists them): the command
# line, the integrators, the runs, the CSV/EXR/stdout outputs and the chart.
# It renders (the filter, the replays' ray-cast mapper, the chart), so it
# initialises the OpenGL overrides itself.
add_library(PiecewiseToolsBench STATIC
  PiecewiseBenchChart.cxx PiecewiseBenchEntries.cxx PiecewiseBenchOptions.cxx
  PiecewiseBenchOutputs.cxx PiecewiseBenchRuns.cxx PiecewiseChartFile.cxx PiecewiseRecorder.cxx)
target_include_directories(PiecewiseToolsBench PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PiecewiseToolsBench PUBLIC
  PiecewiseToolsScene VTK::CommonCore VTK::RenderingVolume PRIVATE
  Piecewise::Integration Piecewise::IOOpenEXR
  VTK::ChartsCore VTK::CommonDataModel VTK::IOImage VTK::InteractionStyle
  VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2 VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS PiecewiseToolsBench MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingContextOpenGL2
  VTK::InteractionStyle)
set_target_properties(PiecewiseToolsBench PROPERTIES POSITION_INDEPENDENT_CODE ON)

# piecewise-bench: speed against accuracy, CSV + chart + EXR images.
add_executable(piecewise-bench piecewiseBench.cxx)
target_link_libraries(piecewise-bench PRIVATE
  PiecewiseToolsBench PiecewiseToolsScene VTK::CommonCore VTK::RenderingCore)
set_target_properties(piecewise-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS piecewise-bench RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The stability atlas sweep (PiecewiseAtlas.h), shared by piecewise-atlas and
# TestPiecewiseStabilityAtlas. It renders through VTK's mappers, so it
# initialises the OpenGL overrides (the ray-cast mapper's display helper) itself.
add_library(PiecewiseToolsAtlas STATIC
  PiecewiseAtlasBodies.cxx PiecewiseAtlasChecks.cxx PiecewiseAtlasIntegrators.cxx
  PiecewiseAtlasMeshChecks.cxx PiecewiseAtlasMeshRegimes.cxx PiecewiseAtlasRun.cxx
  PiecewiseAtlasSandbox.cxx PiecewiseAtlasSegmentRegimes.cxx)
target_include_directories(PiecewiseToolsAtlas PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PiecewiseToolsAtlas PUBLIC VTK::CommonCore PRIVATE
  PiecewiseToolsScene Piecewise::Integration VTK::CommonDataModel VTK::CommonExecutionModel VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS PiecewiseToolsAtlas MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
set_target_properties(PiecewiseToolsAtlas PROPERTIES POSITION_INDEPENDENT_CODE ON)

# piecewise-atlas: the stability atlas (Documentation/stability.md + chart).
add_executable(piecewise-atlas piecewiseAtlas.cxx PiecewiseChartFile.cxx)
target_link_libraries(piecewise-atlas PRIVATE
  Piecewise::Integration PiecewiseToolsAtlas
  VTK::ChartsCore VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOImage
  VTK::InteractionStyle VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS piecewise-atlas MODULES
  VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle
  VTK::RenderingVolumeOpenGL2)
set_target_properties(piecewise-atlas PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS piecewise-atlas RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
