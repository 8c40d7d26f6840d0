# libFuzzer target over transfer-function setup + Integrate(), built with
# clang separately from the main build (./run harden):
#   cmake -S Testing/Fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
# It compiles the Integration sources itself so libFuzzer sees their coverage.
cmake_minimum_required(VERSION 3.12)
project(PiecewiseFuzz C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel
  CommonMath RenderingCore RenderingVolume)

set(src "${CMAKE_CURRENT_SOURCE_DIR}/../../Module/Integration")
# The module's export header, for a build without vtk_module_build.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/PiecewiseIntegrationModule.h"
  "#pragma once\n#define PIECEWISEINTEGRATION_EXPORT\n")
# Every source of the module, so a new class can never be left out of this link.
file(GLOB integration_sources CONFIGURE_DEPENDS "${src}/vtkPiecewise*.cxx")
add_executable(piecewise-fuzz-integrators
  FuzzPiecewiseIntegrators.cxx ${integration_sources})
target_include_directories(piecewise-fuzz-integrators PRIVATE "${CMAKE_CURRENT_BINARY_DIR}" "${src}")
target_compile_options(piecewise-fuzz-integrators PRIVATE
  -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(piecewise-fuzz-integrators PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(piecewise-fuzz-integrators PRIVATE ${VTK_LIBRARIES})
