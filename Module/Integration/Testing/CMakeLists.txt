# Entered by vtk_module_build when the module's tests are enabled.
add_subdirectory(Cxx)
