#include "vtkPiecewiseVolumeRepresentation.h"

#include "vtkAlgorithm.h"
#include "vtkInformation.h"
#include "vtkInformationStringVectorKey.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseProjectedTetrahedraMapper.h"
#include "vtkPiecewiseRayCastFunction.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"

#include <algorithm>

namespace
{
// The names the representation registers its mappers under (not ParaView's
// stock names, which SelectMapper could otherwise pick).
const char* const ProjectedTetrahedraMode = "Projected tetrahedra";
const char* const RayCastMode = "Ray cast";
}

vtkStandardNewMacro(vtkPiecewiseVolumeRepresentation);

//------------------------------------------------------------------------------
vtkPiecewiseVolumeRepresentation::vtkPiecewiseVolumeRepresentation()
  : PiecewiseTolerance(1.0 / 1024.0)
{
  this->ProjectedTetrahedra = vtkSmartPointer<vtkPiecewiseProjectedTetrahedraMapper>::New();
  this->RayCast = vtkSmartPointer<vtkUnstructuredGridVolumeRayCastMapper>::New();
  this->RayCastFunction = vtkSmartPointer<vtkPiecewiseRayCastFunction>::New();
  this->RayCast->SetRayCastFunction(this->RayCastFunction);
  // One ray per pixel, whatever the last frame cost (VTK's default adapts the
  // sampling to a frame rate, which would make images differ run to run).
  this->RayCast->AutoAdjustSampleDistancesOff();
  this->RayCast->SetImageSampleDistance(1.0f);
  // Ray casting reads no depth buffer: under ordered compositing the other
  // ranks' pieces are not in it, and opaque geometry is ParaView's to blend.
  this->RayCast->IntermixIntersectingGeometryOff();
  this->AddVolumeMapper(ProjectedTetrahedraMode, this->ProjectedTetrahedra);
  this->AddVolumeMapper(RayCastMode, this->RayCast);
  this->SetPiecewiseMode(ProjectedTetrahedraMode);
  this->SetPiecewiseIntegrator("Adaptive");
}

//------------------------------------------------------------------------------
vtkPiecewiseVolumeRepresentation::~vtkPiecewiseVolumeRepresentation() = default;

//------------------------------------------------------------------------------
int vtkPiecewiseVolumeRepresentation::FillInputPortInformation(int port, vtkInformation* info)
{
  if (!this->Superclass::FillInputPortInformation(port, info))
  {
    return 0;
  }
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  return 1;
}

//------------------------------------------------------------------------------
void vtkPiecewiseVolumeRepresentation::SetPiecewiseMode(const char* mode)
{
  const std::string m = mode ? mode : "";
  if (m != ProjectedTetrahedraMode && m != RayCastMode)
  {
    vtkErrorMacro("PiecewiseMode \"" << m << "\" is not \"" << ProjectedTetrahedraMode
                                      << "\" or \"" << RayCastMode << "\"; left \""
                                      << this->PiecewiseMode << "\".");
    return;
  }
  if (m != this->PiecewiseMode)
  {
    this->PiecewiseMode = m;
    this->Superclass::SetActiveVolumeMapper(m.c_str());
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseVolumeRepresentation::SetPiecewiseIntegrator(const char* name)
{
  if (name && this->PiecewiseIntegrator == name)
  {
    return;
  }
  // Two instances, not one shared: each mapper initializes its integrator
  // for its own input and property.
  vtkSmartPointer<vtkPiecewiseRayIntegrator> pt;
  pt.TakeReference(vtkPiecewiseRayIntegrator::NewByName(name));
  vtkSmartPointer<vtkPiecewiseRayIntegrator> rc;
  rc.TakeReference(vtkPiecewiseRayIntegrator::NewByName(name));
  if (!pt || !rc)
  {
    std::string known;
    for (int i = 0; i < vtkPiecewiseRayIntegrator::GetNumberOfIntegratorNames(); ++i)
    {
      known += std::string(i ? ", \"" : "\"") + vtkPiecewiseRayIntegrator::GetIntegratorLabel(i) +
        "\"";
    }
    vtkErrorMacro("PiecewiseIntegrator \"" << (name ? name : "") << "\" is unknown (known: "
                                            << known << "); left \"" << this->PiecewiseIntegrator
                                            << "\".");
    return;
  }
  this->PiecewiseIntegrator = name;
  this->ProjectedTetrahedraIntegrator = pt;
  this->RayCastIntegrator = rc;
  this->ProjectedTetrahedra->SetRayIntegrator(pt);
  this->RayCast->SetRayIntegrator(rc);
  this->ApplyTolerance();
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkPiecewiseVolumeRepresentation::SetPiecewiseTolerance(double tolerance)
{
  tolerance = std::min(std::max(tolerance, 1e-9), 1.0);
  if (tolerance != this->PiecewiseTolerance)
  {
    this->PiecewiseTolerance = tolerance;
    this->ApplyTolerance();
    this->MarkModified();
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseVolumeRepresentation::ApplyTolerance()
{
  for (vtkPiecewiseRayIntegrator* integrator :
    { this->ProjectedTetrahedraIntegrator.Get(), this->RayCastIntegrator.Get() })
  {
    if (integrator)
    {
      integrator->SetPixelTolerance(this->PiecewiseTolerance); // ignored where fixed
    }
  }
  this->ProjectedTetrahedra->SetSlabTolerance(this->PiecewiseTolerance / 2.0);
}

//------------------------------------------------------------------------------
vtkPiecewiseProjectedTetrahedraMapper* vtkPiecewiseVolumeRepresentation::GetProjectedTetrahedraMapper()
{
  return this->ProjectedTetrahedra;
}

vtkUnstructuredGridVolumeRayCastMapper* vtkPiecewiseVolumeRepresentation::GetRayCastMapper()
{
  return this->RayCast;
}

vtkPiecewiseRayIntegrator* vtkPiecewiseVolumeRepresentation::GetRayIntegrator()
{
  return this->PiecewiseMode == RayCastMode ? this->RayCastIntegrator
                                            : this->ProjectedTetrahedraIntegrator;
}

//------------------------------------------------------------------------------
void vtkPiecewiseVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PiecewiseMode: " << this->PiecewiseMode << "\n";
  os << indent << "PiecewiseIntegrator: " << this->PiecewiseIntegrator << "\n";
  os << indent << "PiecewiseTolerance: " << this->PiecewiseTolerance << "\n";
}
