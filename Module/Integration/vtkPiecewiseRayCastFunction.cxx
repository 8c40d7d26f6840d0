#include "vtkPiecewiseRayCastFunction.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseCameraRays.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseRayTraversal.h"
#include "vtkPiecewiseTetraMesh.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGridBase.h"
#include "vtkUnstructuredGridVolumeRayCastIterator.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
namespace Traversal = vtkPiecewiseRayTraversal;
} // namespace

//------------------------------------------------------------------------------
class vtkPiecewiseRayCastFunction::vtkInternals
{
public:
  // The input's tetrahedra and their neighbours, cached on its MTime.
  vtkPiecewiseTetraMesh Tetrahedra;
  // This render's rays and the tetrahedra where walks start.
  vtkPiecewiseCameraRays View;
  Traversal::Bins Bins;
  bool Valid = false;
  // Point scalars as doubles (empty for cell scalars: the mapper looks them
  // up from the cell ids).
  vtkDataArray* ScalarArray = nullptr;
  bool CellScalars = false;
  int NComp = 1;
  std::vector<double> Values;
  // Rows 2 and 3 of the camera -> depth projection (depth 0 at the near
  // clipping plane, 1 at the far one), for the iterator's Bounds.
  double Depth[2][4];

  // The camera's near clipping distance: where every ray starts.
  double Near = 0.0;

  // The camera without its explicit projection matrix, if it has one.
  vtkNew<vtkCamera> DepthCamera;

  // The mapper of the last Initialize(), whose integrator the iterators'
  // segments go to, and the tetrahedra it adds nothing for (the walks pass
  // through them without returning them).
  vtkUnstructuredGridVolumeRayCastMapper* Mapper = nullptr;
  Traversal::ClearCellCache Clear;
  const unsigned char* Skip = nullptr;
  bool SkipFound = false; // this render's Skip (found at the first NewIterator())

  // The ray parameters of the depths 0 (tStart: the near plane), b0 and b1
  // on the ray of pixel (x, y); false if [t0, t1] is empty.
  bool DepthRange(
    int x, int y, const double bounds[2], double& tStart, double& t0, double& t1) const
  {
    double o[3], d[3];
    this->View.CameraRay(x, y, o, d);
    const double* pz = this->Depth[0];
    const double* pw = this->Depth[1];
    // depth(t) = (a + b t) / (c + e t)
    const double a = pz[0] * o[0] + pz[1] * o[1] + pz[2] * o[2] + pz[3];
    const double b = pz[0] * d[0] + pz[1] * d[1] + pz[2] * d[2];
    const double c = pw[0] * o[0] + pw[1] * o[1] + pw[2] * o[2] + pw[3];
    const double e = pw[0] * d[0] + pw[1] * d[1] + pw[2] * d[2];
    auto at = [&](double depth) {
      const double den = b - depth * e;
      return den != 0.0 ? (depth * c - a) / den : std::numeric_limits<double>::infinity();
    };
    tStart = std::max(0.0, at(0.0));
    t0 = bounds[0] > 0.0 ? std::max(tStart, at(bounds[0])) : tStart;
    t1 = at(bounds[1]);
    return t1 > t0;
  }
};

//------------------------------------------------------------------------------
// The per-thread iterator: the sorted segments of one pixel's ray, handed out
// in batches.
class vtkPiecewiseRayCastFunctionIterator : public vtkUnstructuredGridVolumeRayCastIterator
{
public:
  static vtkPiecewiseRayCastFunctionIterator* New();
  vtkTypeMacro(vtkPiecewiseRayCastFunctionIterator, vtkUnstructuredGridVolumeRayCastIterator);

  void Initialize(int x, int y) override;
  vtkIdType GetNextIntersections(vtkIdList* intersectedCells, vtkDoubleArray* intersectionLengths,
    vtkDataArray* scalars, vtkDataArray* nearIntersections,
    vtkDataArray* farIntersections) override;

  void SetFunction(vtkPiecewiseRayCastFunction* f)
  {
    if (f)
    {
      f->Register(this);
    }
    if (this->Function)
    {
      this->Function->UnRegister(this);
    }
    this->Function = f;
  }

protected:
  // Batches grow as the image filter's (Traversal::NextWalkBatch), capped by
  // MaxNumberOfIntersections, which defaults to the largest batch here.
  vtkPiecewiseRayCastFunctionIterator()
  {
    this->MaxNumberOfIntersections = Traversal::MaximumWalkBatch;
  }
  ~vtkPiecewiseRayCastFunctionIterator() override { this->SetFunction(nullptr); }

  vtkPiecewiseRayCastFunction* Function = nullptr;
  Traversal::Walk Walk;
  Traversal::RaySegments Ray; // the current batch
  int Batch = Traversal::FirstWalkBatch; // the next batch's size

private:
  vtkPiecewiseRayCastFunctionIterator(const vtkPiecewiseRayCastFunctionIterator&) = delete;
  void operator=(const vtkPiecewiseRayCastFunctionIterator&) = delete;
};

vtkStandardNewMacro(vtkPiecewiseRayCastFunctionIterator);

//------------------------------------------------------------------------------
void vtkPiecewiseRayCastFunctionIterator::Initialize(int x, int y)
{
  this->Ray.Clear();
  this->Batch = Traversal::FirstWalkBatch;
  this->Walk.Starts.clear();
  this->Walk.NextStart = 0;
  this->Walk.Tetra = -1;
  const vtkPiecewiseRayCastFunction::vtkInternals* in =
    this->Function ? this->Function->Internals : nullptr;
  this->Walk.Skip = in ? in->Skip : nullptr;
  if (!in || !in->Valid)
  {
    return;
  }
  double tStart, t0, t1;
  if (!in->DepthRange(x, y, this->Bounds, tStart, t0, t1))
  {
    return;
  }
  Traversal::StartWalk(in->Tetrahedra, in->View, in->Bins, x, y, tStart, t0, t1, this->Walk);
}

//------------------------------------------------------------------------------
vtkIdType vtkPiecewiseRayCastFunctionIterator::GetNextIntersections(vtkIdList* intersectedCells,
  vtkDoubleArray* intersectionLengths, vtkDataArray* scalars, vtkDataArray* nearIntersections,
  vtkDataArray* farIntersections)
{
  const vtkPiecewiseRayCastFunction::vtkInternals* in =
    this->Function ? this->Function->Internals : nullptr;
  Traversal::Scalars source;
  bool usable = in != nullptr;
  if (in && scalars && !in->CellScalars)
  {
    source.Values = in->Values.data();
    source.NComp = in->NComp;
    // Only the array of Initialize() (the mapper's) can be interpolated.
    usable = scalars->GetNumberOfComponents() == in->NComp &&
      static_cast<size_t>(scalars->GetNumberOfTuples()) * in->NComp == in->Values.size();
    const int type = nearIntersections
      ? nearIntersections->GetDataType()
      : (farIntersections ? farIntersections->GetDataType() : VTK_DOUBLE);
    source.Round = type != VTK_FLOAT && type != VTK_DOUBLE;
  }
  else
  {
    // Cell scalars (the mapper looks them up from the cells) or none.
    nearIntersections = farIntersections = nullptr;
  }
  const int batch = static_cast<int>(std::max<vtkIdType>(
    1, std::min<vtkIdType>(this->Batch, this->MaxNumberOfIntersections)));
  this->Batch = Traversal::NextWalkBatch(this->Batch);
  const int count =
    usable ? Traversal::WalkSegments(in->Tetrahedra, this->Walk, batch, this->Ray) : 0;
  if (count == 0)
  {
    if (intersectedCells)
    {
      intersectedCells->SetNumberOfIds(0);
    }
    if (intersectionLengths)
    {
      // Reset(), not SetNumberOfTuples(0), which frees the memory that the
      // next ray's first batch would then allocate again.
      intersectionLengths->Reset();
    }
    return 0;
  }
  Traversal::Fill(in->Tetrahedra, this->Ray, 0, count, source, intersectionLengths,
    nearIntersections, farIntersections, intersectedCells);
  return count;
}

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkPiecewiseRayCastFunction);

vtkPiecewiseRayCastFunction::vtkPiecewiseRayCastFunction()
  : Internals(new vtkInternals)
{
}

vtkPiecewiseRayCastFunction::~vtkPiecewiseRayCastFunction()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkPiecewiseRayCastFunction::Initialize(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  in.Valid = false;
  if (!ren)
  {
    vtkErrorMacro("No renderer: nothing is rendered.");
    return;
  }
  if (!vol)
  {
    vtkErrorMacro("No volume: nothing is rendered.");
    return;
  }
  auto* mapper = vtkUnstructuredGridVolumeRayCastMapper::SafeDownCast(vol->GetMapper());
  if (!mapper)
  {
    vtkErrorMacro("The volume's mapper is not a vtkUnstructuredGridVolumeRayCastMapper.");
    return;
  }
  vtkUnstructuredGridBase* input = mapper->GetInput();
  if (!input)
  {
    vtkErrorMacro("The mapper has no input.");
    return;
  }
  vtkCamera* camera = ren->GetActiveCamera();
  if (input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0 || !camera)
  {
    return; // nothing to see
  }

  // The scalars the mapper integrates (it selected them the same way).
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(input, mapper->GetScalarMode(),
    mapper->GetArrayAccessMode(), mapper->GetArrayId(), mapper->GetArrayName(), cellFlag);
  if (!scalars)
  {
    return; // the mapper reports it
  }

  in.Tetrahedra.Update(input);
  if (in.Tetrahedra.GetNumberOfTetrahedra() == 0)
  {
    return;
  }
  in.ScalarArray = scalars;
  in.Mapper = mapper;
  in.SkipFound = false;
  in.Skip = nullptr;
  in.CellScalars = cellFlag == 1;
  in.NComp = scalars->GetNumberOfComponents();
  if (in.CellScalars)
  {
    in.Values.clear();
  }
  else
  {
    Traversal::ToDoubles(scalars, in.Values);
  }

  // The view of the mapper's image.
  int viewport[2], inUse[2], origin[2];
  mapper->GetImageViewportSize(viewport);
  mapper->GetImageInUseSize(inUse);
  mapper->GetImageOrigin(origin);
  if (viewport[0] < 1 || viewport[1] < 1)
  {
    return;
  }
  ren->ComputeAspect();
  const double* rendererAspect = ren->GetAspect();
  const double aspect = rendererAspect[0] / rendererAspect[1];
  if (!in.View.Set(camera, viewport[0], viewport[1], aspect))
  {
    return; // degenerate camera
  }
  // Texel k of the in-use image is displayed at normalised viewport
  // coordinate (O + k U / (U - 1)) / V: screen coordinate 2 u - 1 =
  // (2 x + A) / D with the x below, in viewport pixels.
  double mapping[2][2];
  for (int c = 0; c < 2; ++c)
  {
    const double V = viewport[c], U = inUse[c], O = origin[c];
    if (U >= 2)
    {
      mapping[c][0] = -(2.0 * O + V * (U - 1.0)) / U;
      mapping[c][1] = V * (U - 1.0) / U;
    }
    else
    {
      mapping[c][0] = 1.0 - V; // a single texel: the pixel centre
      mapping[c][1] = V;
    }
  }
  in.View.SetPixelMapping(mapping[0][0], mapping[0][1], mapping[1][0], mapping[1][1]);
  in.View.SetModelToWorld(&vol->GetMatrix()->Element[0][0]);

  // The depth of the mapper's Bounds: 0 at the near plane, 1 at the far one,
  // from the camera's parameters, as the rays are. Not from an explicit
  // projection matrix: ParaView's parallel compositing (IceT) sets one, in
  // OpenGL's [-1, 1] depth, and the camera then ignores the [0, 1] asked for,
  // which put depth 0 halfway through the view and cut off the near half of
  // every rank's piece under a parallel projection.
  vtkCamera* depthCamera = camera;
  if (camera->GetUseExplicitProjectionTransformMatrix())
  {
    in.DepthCamera->DeepCopy(camera);
    in.DepthCamera->UseExplicitProjectionTransformMatrixOff();
    depthCamera = in.DepthCamera;
  }
  vtkMatrix4x4* projection = depthCamera->GetProjectionTransformMatrix(aspect, 0.0, 1.0);
  for (int c = 0; c < 4; ++c)
  {
    in.Depth[0][c] = projection->GetElement(2, c);
    in.Depth[1][c] = projection->GetElement(3, c);
  }

  // Walks start at boundary cells or at those cut by the near plane.
  in.Near = camera->GetClippingRange()[0];
  in.Bins.Build(in.Tetrahedra, in.View, Traversal::DefaultTileSize, true, -in.Near);
  in.Valid = true;
}

//------------------------------------------------------------------------------
void vtkPiecewiseRayCastFunction::Finalize()
{
  // Keep the tetrahedra and the bins' memory for the next render.
  this->Internals->Valid = false;
}

//------------------------------------------------------------------------------
vtkUnstructuredGridVolumeRayCastIterator* vtkPiecewiseRayCastFunction::NewIterator()
{
  // VTK's mapper initialises its integrator after this function and before
  // it asks for the iterators (on the main thread): the first one of a
  // render learns from the integrator which cells it adds nothing for.
  vtkInternals& in = *this->Internals;
  if (in.Valid && !in.SkipFound)
  {
    in.SkipFound = true;
    auto* piecewise = vtkPiecewiseRayIntegrator::SafeDownCast(in.Mapper->GetRayIntegrator());
    if (piecewise && in.NComp == 1) // the flags are for one component only
    {
      // Cell scalars are not converted for the iterators (they hand over
      // cell ids, and the mapper looks the scalars up): the cache converts
      // them when it needs them.
      Traversal::Scalars source;
      source.Values = in.CellScalars ? nullptr : in.Values.data();
      source.NComp = in.NComp;
      source.Cells = in.CellScalars;
      in.Skip = in.Clear.Get(in.Tetrahedra, source, in.ScalarArray, *piecewise);
    }
  }
  vtkPiecewiseRayCastFunctionIterator* it = vtkPiecewiseRayCastFunctionIterator::New();
  it->SetFunction(this);
  return it;
}

//------------------------------------------------------------------------------
vtkIdType vtkPiecewiseRayCastFunction::GetNumberOfTetrahedralizations()
{
  return this->Internals->Tetrahedra.GetNumberOfTetrahedralizations();
}

//------------------------------------------------------------------------------
vtkIdType vtkPiecewiseRayCastFunction::GetNumberOfTetrahedra()
{
  return this->Internals->Tetrahedra.GetNumberOfTetrahedra();
}

//------------------------------------------------------------------------------
void vtkPiecewiseRayCastFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfTetrahedra: " << this->GetNumberOfTetrahedra() << "\n";
  os << indent << "NumberOfTetrahedralizations: " << this->GetNumberOfTetrahedralizations()
     << "\n";
}
