#include "vtkPiecewiseLinearIntegrator.h"

#include "vtkObjectFactory.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseRayIntegratorImpl.h"

vtkStandardNewMacro(vtkPiecewiseLinearIntegrator);

//------------------------------------------------------------------------------
vtkPiecewiseLinearIntegrator::vtkPiecewiseLinearIntegrator() = default;

//------------------------------------------------------------------------------
vtkPiecewiseLinearIntegrator::~vtkPiecewiseLinearIntegrator() = default;

//------------------------------------------------------------------------------
void vtkPiecewiseLinearIntegrator::Integrate(vtkDoubleArray* lengths, vtkDataArray* nearScalars,
  vtkDataArray* farScalars, float color[4])
{
  this->IntegratePieces(vtkPiecewiseKernels::Linear(), lengths, nearScalars, farScalars, color);
}

//------------------------------------------------------------------------------
void vtkPiecewiseLinearIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
