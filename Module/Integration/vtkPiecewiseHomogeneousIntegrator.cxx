#include "vtkPiecewiseHomogeneousIntegrator.h"

#include "vtkObjectFactory.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseRayIntegratorImpl.h"

vtkStandardNewMacro(vtkPiecewiseHomogeneousIntegrator);

//------------------------------------------------------------------------------
vtkPiecewiseHomogeneousIntegrator::vtkPiecewiseHomogeneousIntegrator() = default;

//------------------------------------------------------------------------------
vtkPiecewiseHomogeneousIntegrator::~vtkPiecewiseHomogeneousIntegrator() = default;

//------------------------------------------------------------------------------
void vtkPiecewiseHomogeneousIntegrator::Integrate(vtkDoubleArray* lengths, vtkDataArray* nearScalars,
  vtkDataArray* farScalars, float color[4])
{
  this->IntegratePieces(vtkPiecewiseKernels::Homogeneous(), lengths, nearScalars, farScalars, color);
}

//------------------------------------------------------------------------------
void vtkPiecewiseHomogeneousIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
