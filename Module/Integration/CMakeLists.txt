set(classes
  vtkPiecewiseAdaptiveIntegrator
  vtkPiecewiseHomogeneousIntegrator
  vtkPiecewiseLinearIntegrator
  vtkPiecewisePartialPreIntegrator
  vtkPiecewisePreIntegrator
  vtkPiecewiseQuadratureIntegrator
  vtkPiecewiseRayCastFunction
  vtkPiecewiseRayCastImageFilter
  vtkPiecewiseRayIntegrator
  vtkPiecewiseReferenceIntegrator
  vtkPiecewiseSceneSource)

# Non-vtkObject core shared with the other Piecewise modules (installed, not wrapped).
set(nowrap_classes
  vtkPiecewiseTransferFunction)
set(nowrap_sources
  vtkPiecewiseLinearKernel.cxx)
set(nowrap_headers
  vtkPiecewiseCompositing.h
  vtkPiecewiseIntegratorDescription.h
  vtkPiecewiseKernels.h
  vtkPiecewiseLinearKernel.h)
set(private_headers
  vtkPiecewiseRayIntegratorImpl.h
  vtkPiecewiseTetraTraversal.h)
# Shared ray-tetrahedron traversal of the ray-cast filter and function (not installed).
set(private_sources
  vtkPiecewiseTetraTraversal.cxx)

vtk_module_add_module(Piecewise::Integration
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  SOURCES ${nowrap_sources} ${private_sources}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_HEADERS ${private_headers})
