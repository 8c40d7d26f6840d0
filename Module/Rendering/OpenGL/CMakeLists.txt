set(classes
  vtkPiecewiseProjectedTetrahedraMapper)

# The mapper's phases, private to this module (not installed): the CPU slab
# geometry, the MPVO visibility order, the OpenGL resources and draw, and
# the GLSL sources.
set(private_headers
  vtkPiecewiseProjectedTetrahedraGPU.h
  vtkPiecewiseProjectedTetrahedraShaders.h
  vtkPiecewiseSlabGeometry.h
  vtkPiecewiseVisibilitySort.h)
set(private_sources
  vtkPiecewiseProjectedTetrahedraGPU.cxx
  vtkPiecewiseSlabGeometry.cxx
  vtkPiecewiseSlabGeometryIndices.cxx
  vtkPiecewiseVisibilitySort.cxx)

vtk_module_add_module(Piecewise::RenderingOpenGL
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
