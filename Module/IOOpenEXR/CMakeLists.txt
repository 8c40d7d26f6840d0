# OpenEXR 3 (Debian's libopenexr-dev) through its CMake config.
vtk_module_find_package(PACKAGE OpenEXR VERSION 3 CONFIG_MODE)

set(classes
  vtkOpenEXRReader
  vtkOpenEXRWriter)

vtk_module_add_module(Piecewise::IOOpenEXR
  CLASSES ${classes})
vtk_module_link(Piecewise::IOOpenEXR PRIVATE OpenEXR::OpenEXR)
# vtkCamera (writer SetCamera, reader GetCamera). Until VTK::RenderingCore is
# listed in vtk.module, link it here so its headers are found.
