# OpenEXR 3 (Debian's libopenexr-dev) through its CMake config.
vtk_module_find_package(PACKAGE OpenEXR VERSION 3 CONFIG_MODE)

set(classes
  vtkOpenEXRReader
  vtkOpenEXRWriter)

vtk_module_add_module(Piecewise::IOOpenEXR
  CLASSES ${classes}
  SOURCES vtkOpenEXRInternals.cxx
  PRIVATE_HEADERS vtkOpenEXRInternals.h)
vtk_module_link(Piecewise::IOOpenEXR PRIVATE OpenEXR::OpenEXR)
