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
  vtkPiecewiseLinearKernel.cxx
  vtkPiecewiseLinearKernelFits.cxx)
set(nowrap_headers
  vtkPiecewiseCompositing.h
  vtkPiecewiseInline.h
  vtkPiecewiseIntegratorDescription.h
  vtkPiecewiseKernels.h
  vtkPiecewiseLinearKernel.h
  vtkPiecewiseLinearKernelFits.h)
set(private_headers
  vtkPiecewiseCameraRays.h
  vtkPiecewiseExactPredicates.h
  vtkPiecewiseGaussLegendre.h
  vtkPiecewiseImageCaster.h
  vtkPiecewiseRayIntegratorImpl.h
  vtkPiecewiseRayTraversal.h
  vtkPiecewiseTetraMesh.h
  vtkPiecewiseTransferFunctionSource.h)
# Not installed: the ray casting behind the filter and the ray-cast function,
# and second files of vtkPiecewisePreIntegrator and vtkPiecewiseTransferFunction.
set(private_sources
  vtkPiecewiseCameraRays.cxx
  vtkPiecewiseExactPredicates.cxx
  # The quadrature and reference integrators' Gauss-Legendre rules.
  vtkPiecewiseGaussLegendre.cxx
  vtkPiecewiseImageCaster.cxx
  # vtkPiecewisePreIntegrator's table choice under a TableTolerance.
  vtkPiecewisePreIntegratorChooser.cxx
  vtkPiecewiseRayTraversal.cxx
  vtkPiecewiseTetraMesh.cxx
  # vtkPiecewiseTransferFunction's readers of VTK's functions.
  vtkPiecewiseTransferFunctionSource.cxx)

vtk_module_add_module(Piecewise::Integration
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  SOURCES ${nowrap_sources} ${private_sources}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_HEADERS ${private_headers})
