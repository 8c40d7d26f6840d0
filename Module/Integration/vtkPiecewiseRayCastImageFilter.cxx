#include "vtkPiecewiseRayCastImageFilter.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseTetraTraversal.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridVolumeMapper.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace
{
// Segments per Integrate() call, as in VTK's unstructured-grid mappers.
constexpr int BatchSize = 32;
// Pixels per side of a binning tile.
constexpr int TileSize = 8;

using Traversal = vtkPiecewiseTetraTraversal;
} // namespace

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
  // The tetrahedralisation of the input and the ray traversal (shared with
  // vtkPiecewiseRayCastFunction).
  Traversal Mesh3D;

  vtkNew<vtkVolume> Volume;
  vtkNew<MeshOnlyMapper> Mapper;
  // The mesh given to Mapper: the input itself when it is an unstructured
  // grid, else the tetrahedralisation.
  vtkSmartPointer<vtkUnstructuredGrid> Mesh;
  vtkDataSet* MeshOf = nullptr;
  vtkMTimeType MeshTime = 0;

  void UpdateMesh(vtkDataSet* input)
  {
    if (this->MeshOf == input && this->MeshTime == input->GetMTime() && this->Mesh)
    {
      return;
    }
    this->MeshOf = input;
    this->MeshTime = input->GetMTime();
    this->Mesh = vtkUnstructuredGrid::SafeDownCast(input);
    if (!this->Mesh)
    {
      this->Mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      const vtkIdType np = this->Mesh3D.GetNumberOfPoints();
      points->SetNumberOfPoints(np);
      for (vtkIdType i = 0; i < np; ++i)
      {
        points->SetPoint(i, this->Mesh3D.GetPoints() + 3 * i);
      }
      this->Mesh->SetPoints(points);
      const vtkIdType nt = this->Mesh3D.GetNumberOfTetrahedra();
      this->Mesh->Allocate(nt);
      for (vtkIdType t = 0; t < nt; ++t)
      {
        this->Mesh->InsertNextCell(VTK_TETRA, 4, this->Mesh3D.GetTetra() + 4 * t);
      }
    }
    this->Mapper->SetInputData(this->Mesh);
    this->Volume->SetMapper(this->Mapper);
  }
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
//------------------------------------------------------------------------------
void vtkPiecewiseRayCastImageFilter::UpdateTetrahedra(vtkDataSet* input)
{
  this->Internals->Mesh3D.Update(input);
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
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(W) * H);
  rgba->FillValue(0.0f);
  output->GetPointData()->SetScalars(rgba);
  this->NumberOfSegments = 0;
  this->NumberOfTetrahedra = 0;

  vtkDataSet* input = inputVector[0]->GetNumberOfInformationObjects() > 0
    ? vtkDataSet::GetData(inputVector[0], 0)
    : nullptr;
  if (!input)
  {
    vtkErrorMacro("No input: the image is left empty.");
    return 1;
  }
  if (!this->Camera)
  {
    vtkErrorMacro("No camera: the image is left empty.");
    return 1;
  }
  if (!this->VolumeProperty)
  {
    vtkErrorMacro("No volume property: the image is left empty.");
    return 1;
  }
  if (input->GetNumberOfCells() == 0 || input->GetNumberOfPoints() == 0)
  {
    return 1; // nothing to see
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
    return 1;
  }

  this->UpdateTetrahedra(input);
  vtkInternals& in = *this->Internals;
  const Traversal& mesh = in.Mesh3D;
  const vtkIdType nt = mesh.GetNumberOfTetrahedra();
  this->NumberOfTetrahedra = nt;
  if (nt == 0)
  {
    return 1;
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
  in.UpdateMesh(input);
  integrator->Initialize(in.Volume, scalars);

  // The view: pixel centres, aspect W / H.
  Traversal::View view;
  if (!view.Set(this->Camera, W, H, static_cast<double>(W) / H))
  {
    vtkErrorMacro(
      "Degenerate camera (zero view angle or parallel scale): the image is left empty.");
    return 1;
  }

  // Scalars as doubles: per point or per cell.
  const int ncomp = scalars->GetNumberOfComponents();
  std::vector<double> values;
  Traversal::ToDoubles(scalars, values);
  const int scalarType = scalars->GetDataType();
  Traversal::Scalars source;
  source.Values = values.data();
  source.NComp = ncomp;
  source.Cells = cellScalars;
  source.Round = scalarType != VTK_FLOAT && scalarType != VTK_DOUBLE;

  // Rays start at t = 0, on the camera-space plane z = 0 (the eye, or the
  // plane through a parallel camera's position). With the whole mesh in front
  // of it, each ray enters through boundary faces and walks from neighbour to
  // neighbour: only the cells on the ray are intersected, front to back, and
  // the walk stops at alpha 1. A mesh that reaches the plane (the eye inside
  // or beside it) is cast by intersecting each ray with every tetrahedron
  // binned in its tile, then sorting. Both give the same segments.
  const bool walk = mesh.InFrontOf(view, 0.0);
  Traversal::Bins bins;
  bins.Build(mesh, view, TileSize, walk, 0.0);
  const int tilesX = bins.TilesX, tilesY = bins.TilesY;

  constexpr int TilePixels = TileSize * TileSize;
  struct Scratch
  {
    Traversal::RaySegments Rays[TilePixels];
    Traversal::RayFrame Frames[TilePixels];
    Traversal::Walk Walk;
    vtkSmartPointer<vtkDoubleArray> Lengths;
    vtkSmartPointer<vtkDataArray> Near;
    vtkSmartPointer<vtkDataArray> Far;
    vtkIdType Count = 0;
  };
  vtkSMPThreadLocal<Scratch> scratch;
  float* image = rgba->GetPointer(0);
  constexpr double tMax = std::numeric_limits<double>::infinity();

  vtkSMPTools::For(
    0, static_cast<vtkIdType>(tilesX) * tilesY, 1, [&](vtkIdType tileBegin, vtkIdType tileEnd) {
      Scratch& s = scratch.Local();
      if (!s.Lengths)
      {
        s.Lengths = vtkSmartPointer<vtkDoubleArray>::New();
        s.Lengths->SetNumberOfTuples(BatchSize);
        s.Near = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(scalarType));
        s.Far = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(scalarType));
        for (vtkDataArray* a : { s.Near.Get(), s.Far.Get() })
        {
          a->SetNumberOfComponents(ncomp);
          a->SetNumberOfTuples(BatchSize);
        }
      }
      // Integrate segments [first, first + count) of `ray` into `color`.
      auto integrate = [&](const Traversal::RaySegments& ray, size_t first, int count,
                         float color[4]) {
        mesh.Fill(ray, first, count, source, s.Lengths, s.Near, s.Far, nullptr);
        integrator->Integrate(s.Lengths, s.Near, s.Far, color);
        s.Count += count;
      };
      for (vtkIdType tile = tileBegin; tile < tileEnd; ++tile)
      {
        const int i0 = static_cast<int>(tile % tilesX) * TileSize;
        const int j0 = static_cast<int>(tile / tilesX) * TileSize;
        const int i1 = std::min(W, i0 + TileSize) - 1, j1 = std::min(H, j0 + TileSize) - 1;
        if (!walk)
        {
          // Each listed cell is loaded once for the up to TileSize^2 rays of
          // the tile that its pixel range covers.
          for (int j = j0; j <= j1; ++j)
          {
            for (int i = i0; i <= i1; ++i)
            {
              const int p = (j - j0) * TileSize + (i - i0);
              double o[3], d[3];
              view.Ray(i, j, o, d);
              s.Frames[p].Set(o, d);
              s.Rays[p].Clear();
            }
          }
          for (const vtkIdType* it = bins.Begin(static_cast<int>(tile));
               it != bins.End(static_cast<int>(tile)); ++it)
          {
            const vtkIdType t = *it;
            const int* r = bins.Ranges.data() + 4 * t;
            const int ja = std::max(j0, r[2]), jb = std::min(j1, r[3]);
            const int ia = std::max(i0, r[0]), ib = std::min(i1, r[1]);
            for (int j = ja; j <= jb; ++j)
            {
              for (int i = ia; i <= ib; ++i)
              {
                const int p = (j - j0) * TileSize + (i - i0);
                mesh.AddSegment(s.Frames[p], t, 0.0, tMax, s.Rays[p]);
              }
            }
          }
        }
        for (int j = j0; j <= j1; ++j)
        {
          for (int i = i0; i <= i1; ++i)
          {
            float color[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
            // Past alpha 1 nothing behind can show: stop handing segments over.
            if (walk)
            {
              Traversal::RaySegments& ray = s.Rays[0];
              mesh.StartWalk(view, bins, i, j, 0.0, 0.0, tMax, s.Walk);
              int count = 0;
              while (color[3] < 1.0f && (count = mesh.WalkSegments(s.Walk, BatchSize, ray)) > 0)
              {
                integrate(ray, 0, count, color);
              }
            }
            else
            {
              Traversal::RaySegments& ray = s.Rays[(j - j0) * TileSize + (i - i0)];
              ray.Sort();
              const size_t n = ray.Segments.size();
              for (size_t b = 0; b < n && color[3] < 1.0f; b += BatchSize)
              {
                integrate(ray, b, static_cast<int>(std::min<size_t>(BatchSize, n - b)), color);
              }
            }
            float* px = image + 4 * (static_cast<size_t>(j) * W + i);
            for (int c = 0; c < 4; ++c)
            {
              px[c] = color[c];
            }
          }
        }
      }
    });

  vtkIdType total = 0;
  for (const Scratch& s : scratch)
  {
    total += s.Count;
  }
  this->NumberOfSegments = total;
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
