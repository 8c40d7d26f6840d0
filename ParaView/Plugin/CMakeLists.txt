# The plugin is the two Piecewise modules, unchanged (the same sources as
# the main build), plus the representation that puts them in ParaView.
set(piecewise_module "${CMAKE_CURRENT_SOURCE_DIR}/../../Module")
paraview_add_plugin(PiecewiseVolume
  VERSION "${PROJECT_VERSION}"
  # Help generation needs Qt's tools, which paraview-dev does not bring.
  XML_DOCUMENTATION OFF
  MODULES
    Piecewise::Integration
    Piecewise::RenderingOpenGL
    Piecewise::ParaViewRepresentation
  MODULE_FILES
    "${piecewise_module}/Integration/vtk.module"
    "${piecewise_module}/Rendering/OpenGL/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  # Built against ParaView's VTK 9.2, so named apart from the main build's
  # libraries (VTK 9.1), as ParaView names its own. The modules' own tests
  # (Module/*/Testing) are the main build's; the plugin's are ParaView/Testing.
  MODULE_ARGS LIBRARY_NAME_SUFFIX "pv5.11" TEST_DIRECTORY_NAME NONE
  SERVER_MANAGER_XML PiecewiseVolume.xml)
