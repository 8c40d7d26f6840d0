#include "vtkPiecewiseRayCastImageFilter.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseCameraRays.h"
#include "vtkPiecewiseImageCaster.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseRayTraversal.h"
#include "vtkPiecewiseTetraMesh.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridVolumeMapper.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <vector>

namespace
{
// Integrators may look at the volume's mapper for its mesh (VTK's
// vtkUnstructuredGridPreIntegration crashes without one; Piecewise's
// pre-integrator sizes its length axis from it). This one renders nothing and
// needs no OpenGL.
class MeshOnlyMapper : public vtkUnstructuredGridVolumeMapper
{
public:
  static MeshOnlyMapper* New();
  vtkTypeMacro(MeshOnlyMapper, vtkUnstructuredGridVolumeMapper);
  void Render(vtkRenderer*, vtkVolume*) override {}
};
vtkStandardNewMacro(MeshOnlyMapper);
} // namespace

//------------------------------------------------------------------------------
class vtkPiecewiseRayCastImageFilter::vtkInternals
{
public:
  // The input's tetrahedra and their neighbours, cached on its MTime.
  vtkPiecewiseTetraMesh Tetrahedra;

  // The last image's array, reused for the next image of the same size when
  // nothing else holds it any more (the pipeline has released it from the
  // output), as vtkImageData::AllocateScalars() reuses its scalars: a frame
  // then neither allocates nor faults in and clears 16 bytes a pixel.
  vtkSmartPointer<vtkFloatArray> Image;

  // The caster's bins, rebuilt for each image in the same memory.
  vtkPiecewiseRayTraversal::Bins Bins;

  // What the integrator's Initialize() sees: the volume, with the property
  // and a mapper whose input is the input itself when it is an unstructured
  // grid, else the tetrahedra; rebuilt with them.
  vtkNew<vtkVolume> Volume;
  vtkNew<MeshOnlyMapper> Mapper;
  vtkSmartPointer<vtkUnstructuredGrid> MapperInput;
  vtkIdType MapperInputBuild = -1; // Tetrahedra's tetrahedralisation it was made from

  void UpdateMapperInput(vtkDataSet* input)
  {
    const vtkIdType build = this->Tetrahedra.GetNumberOfTetrahedralizations();
    if (this->MapperInputBuild == build && this->MapperInput)
    {
      return;
    }
    this->MapperInputBuild = build;
    this->MapperInput = vtkUnstructuredGrid::SafeDownCast(input);
    if (!this->MapperInput)
    {
      this->MapperInput = vtkSmartPointer<vtkUnstructuredGrid>::New();
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      const vtkIdType np = this->Tetrahedra.GetNumberOfPoints();
      points->SetNumberOfPoints(np);
      for (vtkIdType i = 0; i < np; ++i)
      {
        points->SetPoint(i, this->Tetrahedra.GetPoints() + 3 * i);
      }
      this->MapperInput->SetPoints(points);
      const vtkIdType nt = this->Tetrahedra.GetNumberOfTetrahedra();
      this->MapperInput->Allocate(nt);
      for (vtkIdType t = 0; t < nt; ++t)
      {
        this->MapperInput->InsertNextCell(VTK_TETRA, 4, this->Tetrahedra.GetTetra() + 4 * t);
      }
    }
    this->Mapper->SetInputData(this->MapperInput);
    this->Volume->SetMapper(this->Mapper);
  }

  // The tetrahedra the integrator adds nothing for.
  vtkPiecewiseRayTraversal::ClearCellCache Clear;
};

vtkStandardNewMacro(vtkPiecewiseRayCastImageFilter);
vtkCxxSetObjectMacro(vtkPiecewiseRayCastImageFilter, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkPiecewiseRayCastImageFilter, VolumeProperty, vtkVolumeProperty);
vtkCxxSetObjectMacro(
  vtkPiecewiseRayCastImageFilter, RayIntegrator, vtkUnstructuredGridVolumeRayIntegrator);

//------------------------------------------------------------------------------
vtkPiecewiseRayCastImageFilter::vtkPiecewiseRayCastImageFilter()
  : Camera(nullptr)
  , ImageSize{ 256, 256 }
  , VolumeProperty(nullptr)
  , RayIntegrator(nullptr)
  , NumberOfSegments(0)
  , NumberOfTetrahedra(0)
  , Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkPiecewiseRayCastImageFilter::~vtkPiecewiseRayCastImageFilter()
{
  this->SetCamera(nullptr);
  this->SetVolumeProperty(nullptr);
  this->SetRayIntegrator(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkPiecewiseRayCastImageFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  if (this->VolumeProperty)
  {
    t = std::max(t, this->VolumeProperty->GetMTime());
  }
  if (this->RayIntegrator)
  {
    t = std::max(t, this->RayIntegrator->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkPiecewiseRayCastImageFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  // Optional so that a missing input reaches RequestData and yields the
  // documented error and zero image.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPiecewiseRayCastImageFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int w = std::max(1, this->ImageSize[0]), h = std::max(1, this->ImageSize[1]);
  const int extent[6] = { 0, w - 1, 0, h - 1, 0, 0 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 4);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPiecewiseRayCastImageFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every ray may cross every cell: always ask for the whole input.
  if (inputVector[0]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    // Structured inputs: the whole extent, not the image's.
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkPiecewiseRayCastImageFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const int W = std::max(1, this->ImageSize[0]), H = std::max(1, this->ImageSize[1]);
  output->SetExtent(0, W - 1, 0, H - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  vtkInternals& in = *this->Internals;
  const vtkIdType pixels = static_cast<vtkIdType>(W) * H;
  output->GetPointData()->Initialize(); // the last image's array, if it is still there
  if (!in.Image || in.Image->GetReferenceCount() > 1 || in.Image->GetNumberOfComponents() != 4 ||
    in.Image->GetNumberOfTuples() != pixels)
  {
    in.Image = vtkSmartPointer<vtkFloatArray>::New();
    in.Image->SetNumberOfComponents(4);
    in.Image->SetNumberOfTuples(pixels);
  }
  vtkFloatArray* rgba = in.Image;
  rgba->SetName("RGBA");
  rgba->Modified();
  output->GetPointData()->SetScalars(rgba);
  this->NumberOfSegments = 0;
  this->NumberOfTetrahedra = 0;
  // Each return before the cast (which writes every pixel) leaves the image
  // transparent.
  auto empty = [rgba]() {
    rgba->FillValue(0.0f);
    return 1;
  };

  vtkDataSet* input = inputVector[0]->GetNumberOfInformationObjects() > 0
    ? vtkDataSet::GetData(inputVector[0], 0)
    : nullptr;
  if (!input)
  {
    vtkErrorMacro("No input: the image is left empty.");
    return empty();
  }
  if (!this->Camera)
  {
    vtkErrorMacro("No camera: the image is left empty.");
    return empty();
  }
  if (!this->VolumeProperty)
  {
    vtkErrorMacro("No volume property: the image is left empty.");
    return empty();
  }
  if (input->GetNumberOfCells() == 0 || input->GetNumberOfPoints() == 0)
  {
    return empty(); // nothing to see
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, input, association);
  const bool cellScalars = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (!scalars ||
    scalars->GetNumberOfTuples() !=
      (cellScalars ? input->GetNumberOfCells() : input->GetNumberOfPoints()) ||
    (association != vtkDataObject::FIELD_ASSOCIATION_POINTS && !cellScalars))
  {
    vtkErrorMacro("No point or cell scalars to render: the image is left empty.");
    return empty();
  }

  in.Tetrahedra.Update(input);
  const vtkPiecewiseTetraMesh& mesh = in.Tetrahedra;
  const vtkIdType nt = mesh.GetNumberOfTetrahedra();
  this->NumberOfTetrahedra = nt;
  if (nt == 0)
  {
    return empty();
  }

  if (!this->RayIntegrator)
  {
    // Created on demand without Modified(): it is what "none" means.
    this->RayIntegrator = vtkPiecewiseLinearIntegrator::New();
    this->RayIntegrator->Register(this);
    this->RayIntegrator->Delete();
  }
  vtkUnstructuredGridVolumeRayIntegrator* integrator = this->RayIntegrator;
  in.Volume->SetProperty(this->VolumeProperty);
  in.UpdateMapperInput(input);
  integrator->Initialize(in.Volume, scalars);

  // The view: pixel centres, aspect W / H.
  vtkPiecewiseCameraRays view;
  if (!view.Set(this->Camera, W, H, static_cast<double>(W) / H))
  {
    vtkErrorMacro(
      "Degenerate camera (zero view angle or parallel scale): the image is left empty.");
    return empty();
  }

  // Scalars as doubles: per point or per cell.
  std::vector<double> values;
  vtkPiecewiseRayTraversal::ToDoubles(scalars, values);
  const int scalarType = scalars->GetDataType();
  vtkPiecewiseRayTraversal::Scalars source;
  source.Values = values.data();
  source.NComp = scalars->GetNumberOfComponents();
  source.Cells = cellScalars;
  source.Round = scalarType != VTK_FLOAT && scalarType != VTK_DOUBLE;

  // The cells the integrator would add nothing for: walked through, not
  // integrated. Kept while the mesh, the scalars and the model stay.
  const unsigned char* skip = nullptr;
  if (vtkPiecewiseRayIntegrator* piecewise = vtkPiecewiseRayIntegrator::SafeDownCast(integrator))
  {
    skip = in.Clear.Get(mesh, source, scalars, *piecewise);
  }
  this->NumberOfSegments = vtkPiecewiseImageCaster::Cast(
    mesh, view, source, scalarType, integrator, skip, rgba->GetPointer(0), in.Bins);
  return 1;
}

//------------------------------------------------------------------------------
void vtkPiecewiseRayCastImageFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "VolumeProperty: " << this->VolumeProperty << "\n";
  os << indent << "RayIntegrator: " << this->RayIntegrator << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "NumberOfTetrahedra: " << this->NumberOfTetrahedra << "\n";
}
