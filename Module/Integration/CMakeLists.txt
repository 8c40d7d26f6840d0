set(classes
  vtkPiecewiseHomogeneousIntegrator
  vtkPiecewiseLinearIntegrator
  vtkPiecewisePartialPreIntegrator
  vtkPiecewisePreIntegrator
  vtkPiecewiseQuadratureIntegrator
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
  vtkPiecewiseKernels.h
  vtkPiecewiseLinearKernel.h)
set(private_headers
  vtkPiecewiseRayIntegratorImpl.h)

vtk_module_add_module(Piecewise::Integration
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  SOURCES ${nowrap_sources}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_HEADERS ${private_headers})
