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
