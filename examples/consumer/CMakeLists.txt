# A small application consuming an installed Piecewise:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<piecewise prefix>
cmake_minimum_required(VERSION 3.12)
project(PiecewiseConsumer C CXX)

find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingVolume)
# find_package(Piecewise) re-finds VTK; the config keeps VTK_LIBRARIES intact.
find_package(Piecewise REQUIRED)

add_executable(piecewise-consumer main.cxx)
target_link_libraries(piecewise-consumer PRIVATE Piecewise::Integration ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS piecewise-consumer MODULES Piecewise::Integration ${VTK_LIBRARIES})
