set(classes
  vtkPiecewiseProjectedTetrahedraMapper)

# MPVO visibility order and the GLSL sources: private to this module.
set(private_headers
  vtkPiecewiseProjectedTetrahedraShaders.h
  vtkPiecewiseVisibilitySort.h)
set(private_sources
  vtkPiecewiseVisibilitySort.cxx)

vtk_module_add_module(Piecewise::RenderingOpenGL
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
