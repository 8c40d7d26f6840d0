// What the atlas's child processes run (the bodies the sandbox forks):
// - a per-segment regime: Initialize() once with every scalar tuple the
//   regime uses, then Integrate() ray by ray, and the twin regime;
// - a mesh regime through vtkPiecewiseRayCastImageFilter;
// - a mesh regime through VTK's mappers (ray cast with the Piecewise or the
//   Bunyk function, ZSweep), in an off-screen window, reading the mapper's
//   own image.
// Also the VTK classes they need: a mapper that renders nothing (VTK's
// integrators read the volume's mapper in Initialize), a forwarding
// integrator that gives VTK's integrators such a mapper inside the filter,
// and the two mappers with their images exposed.
#include "PiecewiseAtlasBodies.h"

#include "PiecewiseAtlasSandbox.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseRayCastFunction.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStringOutputWindow.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridLinearRayIntegrator.h"
#include "vtkUnstructuredGridPreIntegration.h"
#include "vtkUnstructuredGridVolumeMapper.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkUnstructuredGridVolumeZSweepMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace PiecewiseAtlas
{
namespace
{
//------------------------------------------------------------------------------
// Per-segment regimes.

/// A volume mapper that renders nothing: gives VTK's integrators the mapper
/// (and the bounds) they read in Initialize without any rendering back end.
class vtkAtlasNullMapper : public vtkUnstructuredGridVolumeMapper
{
public:
  static vtkAtlasNullMapper* New();
  vtkTypeMacro(vtkAtlasNullMapper, vtkUnstructuredGridVolumeMapper);
  void Render(vtkRenderer*, vtkVolume*) override {}
};
vtkStandardNewMacro(vtkAtlasNullMapper);

/// A tetrahedral grid for VTK's integrators' mappers (their Initialize reads
/// the volume's bounds): the cube [-1, 1]^3 in six tetrahedra.
vtkUnstructuredGrid* SmallGrid()
{
  static vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (!grid)
  {
    vtkNew<vtkPiecewiseSceneSource> source;
    source->SetResolution(1);
    source->Update();
    grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->DeepCopy(source->GetOutput());
  }
  return grid;
}

/// The Initialize() scalars: every tuple the rays use (a mapper passes the
/// whole data set's scalars, so VTK's tables cover all of them).
vtkSmartPointer<vtkDataArray> CaseScalars(const SegmentCase& c, const std::vector<Ray>& rays)
{
  vtkSmartPointer<vtkDataArray> a;
  a.TakeReference(vtkDataArray::CreateDataArray(c.ScalarType));
  a->SetNumberOfComponents(c.Components);
  vtkIdType n = 0;
  for (const Ray& r : rays)
  {
    n += 2 * static_cast<vtkIdType>(r.size());
  }
  a->SetNumberOfTuples(std::max<vtkIdType>(n, 1));
  vtkIdType t = 0;
  for (int k = 0; k < c.Components; ++k)
  {
    a->SetComponent(0, k, 0.0);
  }
  for (const Ray& r : rays)
  {
    for (const Segment& g : r)
    {
      for (int k = 0; k < c.Components; ++k)
      {
        a->SetComponent(t, k, g.Front[k]);
        a->SetComponent(t + 1, k, g.Back[k]);
      }
      t += 2;
    }
  }
  return a;
}

/// One Integrate() call with the whole ray (lengths as vtkDoubleArray, near
/// and far scalars in the regime's type and components), from transparent.
std::array<float, 4> IntegrateRay(vtkUnstructuredGridVolumeRayIntegrator* integrator,
  const SegmentCase& c, const Ray& ray)
{
  std::array<float, 4> rgba = { 0, 0, 0, 0 };
  if (ray.empty())
  {
    return rgba;
  }
  vtkNew<vtkDoubleArray> lengths;
  vtkSmartPointer<vtkDataArray> nearA, farA;
  nearA.TakeReference(vtkDataArray::CreateDataArray(c.ScalarType));
  farA.TakeReference(vtkDataArray::CreateDataArray(c.ScalarType));
  nearA->SetNumberOfComponents(c.Components);
  farA->SetNumberOfComponents(c.Components);
  nearA->SetNumberOfTuples(static_cast<vtkIdType>(ray.size()));
  farA->SetNumberOfTuples(static_cast<vtkIdType>(ray.size()));
  for (size_t i = 0; i < ray.size(); ++i)
  {
    lengths->InsertNextValue(ray[i].Length);
    for (int k = 0; k < c.Components; ++k)
    {
      nearA->SetComponent(static_cast<vtkIdType>(i), k, ray[i].Front[k]);
      farA->SetComponent(static_cast<vtkIdType>(i), k, ray[i].Back[k]);
    }
  }
  integrator->Integrate(lengths, nearA, farA, rgba.data());
  return rgba;
}

/// Initialize once, then integrate rays [first, end) (and the twin, in
/// process only), reporting each ray.
void RunSegmentBody(const SegmentCase& c, const Integrator& info, size_t first,
  bool withTwin, const Emit& emit, vtkStringOutputWindow* stray)
{
  vtkNew<vtkVolumeProperty> property;
  c.Property(property);
  vtkNew<vtkAtlasNullMapper> mapper;
  mapper->SetInputData(SmallGrid());
  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);
  volume->SetMapper(mapper);
  auto integrator = info.Make(c.OpacityModel);
  vtkNew<MessageCounter> errors, warnings;
  integrator->AddObserver(vtkCommand::ErrorEvent, errors);
  integrator->AddObserver(vtkCommand::WarningEvent, warnings);
  if (auto* pre = vtkUnstructuredGridPreIntegration::SafeDownCast(integrator))
  {
    // Its inner integrator reports through its own object.
    if (pre->GetIntegrator())
    {
      pre->GetIntegrator()->AddObserver(vtkCommand::ErrorEvent, errors);
      pre->GetIntegrator()->AddObserver(vtkCommand::WarningEvent, warnings);
    }
  }
  auto scalars = CaseScalars(c, c.Rays);
  integrator->Initialize(volume, scalars);
  int valid = 1;
  if (auto* pw = vtkPiecewiseRayIntegrator::SafeDownCast(integrator))
  {
    valid = pw->IsValid();
  }
  Record init = MakeRecord(RECORD_INITIALIZED, -1, nullptr, errors, warnings, stray);
  init.Valid = valid;
  emit(init);
  for (size_t i = first; i < c.Rays.size(); ++i)
  {
    const auto rgba = IntegrateRay(integrator, c, c.Rays[i]);
    emit(MakeRecord(RECORD_RAY, static_cast<int>(i), rgba.data(), errors, warnings, stray));
  }
  if (withTwin && c.Twin)
  {
    // The defined answer: a fresh integrator of the same kind on the twin
    // (its own messages are not counted).
    vtkNew<vtkVolumeProperty> tp;
    c.Twin->Property(tp);
    vtkNew<vtkVolume> tv;
    tv->SetProperty(tp);
    tv->SetMapper(mapper);
    auto twin = info.Make(c.Twin->OpacityModel);
    vtkNew<MessageCounter> te;
    twin->AddObserver(vtkCommand::ErrorEvent, te);
    twin->AddObserver(vtkCommand::WarningEvent, te);
    twin->Initialize(tv, CaseScalars(*c.Twin, c.Twin->Rays));
    for (size_t i = 0; i < c.Twin->Rays.size(); ++i)
    {
      const auto rgba = IntegrateRay(twin, *c.Twin, c.Twin->Rays[i]);
      emit(MakeRecord(
        RECORD_TWIN, static_cast<int>(i), rgba.data(), nullptr, nullptr, nullptr));
    }
  }
}

//------------------------------------------------------------------------------
// Mesh regimes through vtkPiecewiseRayCastImageFilter.

/// Forwards to another integrator, initialising it with a volume that has a
/// mapper on the mesh (vtkPiecewiseRayCastImageFilter's internal volume has
/// none, on which VTK's pre-integration dereferences a null pointer).
class vtkAtlasMappedIntegrator : public vtkUnstructuredGridVolumeRayIntegrator
{
public:
  static vtkAtlasMappedIntegrator* New();
  vtkTypeMacro(vtkAtlasMappedIntegrator, vtkUnstructuredGridVolumeRayIntegrator);
  void Initialize(vtkVolume* volume, vtkDataArray* scalars) override
  {
    this->Volume->SetProperty(volume ? volume->GetProperty() : nullptr);
    this->Inner->Initialize(this->Volume, scalars);
  }
  void Integrate(vtkDoubleArray* l, vtkDataArray* n, vtkDataArray* f, float c[4]) override
  {
    this->Inner->Integrate(l, n, f, c);
  }
  vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> Inner;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkAtlasNullMapper> Mapper;

protected:
  vtkAtlasMappedIntegrator() { this->Volume->SetMapper(this->Mapper); }
};
vtkStandardNewMacro(vtkAtlasMappedIntegrator);

/// The case's image of `data` through the filter with a new instance of
/// `info`'s integrator (VTK's wrapped, see above), reporting every pixel; the
/// filter's errors and warnings count as FilterErrors.
void RenderMeshBody(const MeshCase& m, vtkUnstructuredGrid* data, const Integrator& info,
  const Emit& emit, vtkStringOutputWindow* stray)
{
  vtkNew<vtkVolumeProperty> property;
  m.Property(property);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(m.Position);
  camera->SetFocalPoint(m.Focal);
  camera->SetViewUp(m.Up);
  camera->SetParallelProjection(m.Parallel);
  camera->SetParallelScale(m.Scale);
  camera->SetViewAngle(m.Angle);
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetInputData(data);
  filter->SetCamera(camera);
  filter->SetVolumeProperty(property);
  filter->SetImageSize(m.Size, m.Size);
  vtkNew<MessageCounter> errors, warnings, filterErrors;
  auto integrator = info.Make(vtkPiecewiseRayIntegrator::EXTINCTION);
  integrator->AddObserver(vtkCommand::ErrorEvent, errors);
  integrator->AddObserver(vtkCommand::WarningEvent, warnings);
  filter->AddObserver(vtkCommand::ErrorEvent, filterErrors);
  filter->AddObserver(vtkCommand::WarningEvent, filterErrors);
  if (info.Vtk)
  {
    vtkNew<vtkAtlasMappedIntegrator> mapped;
    mapped->Inner = integrator;
    mapped->Mapper->SetInputData(data);
    filter->SetRayIntegrator(mapped);
  }
  else
  {
    filter->SetRayIntegrator(integrator);
  }
  emit(MakeRecord(RECORD_INITIALIZED, -1, nullptr, errors, warnings, stray, filterErrors));
  filter->Update();
  vtkFloatArray* rgba =
    vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("RGBA"));
  const int n = m.Size * m.Size;
  for (int p = 0; p < n; ++p)
  {
    float px[4] = { 0, 0, 0, 0 };
    if (rgba && rgba->GetNumberOfTuples() == n && rgba->GetNumberOfComponents() == 4)
    {
      rgba->GetTypedTuple(p, px);
    }
    emit(MakeRecord(RECORD_RAY, p, px, errors, warnings, stray, filterErrors));
  }
}

//------------------------------------------------------------------------------
// Mesh regimes through VTK's mappers. Each child process opens its own
// (off-screen) render window; the mapper's own image is read, not the window,
// so no texture filtering or blending stands between the rays and the pixels.

/// Pixel (i, j) of a mapper's RGBA image (row 0 at the bottom, rows of
/// memory[0] pixels, `inUse` of them valid), scaled to [0, 1].
template <typename T>
bool MapperPixel(const T* image, const int inUse[2], const int memory[2], int i, int j,
  float scale, float rgba[4])
{
  if (!image || i >= inUse[0] || j >= inUse[1])
  {
    return false;
  }
  const T* p = image + 4 * (j * memory[0] + i);
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = p[c] * scale;
  }
  return true;
}

/// The ray-cast mapper with its 8-bit image exposed.
class vtkAtlasRayCastMapper : public vtkUnstructuredGridVolumeRayCastMapper
{
public:
  static vtkAtlasRayCastMapper* New();
  vtkTypeMacro(vtkAtlasRayCastMapper, vtkUnstructuredGridVolumeRayCastMapper);
  /// RGBA of pixel (i, j), row 0 at the bottom, in [0, 1] (premultiplied).
  bool Pixel(int i, int j, float rgba[4]) const
  {
    return MapperPixel(
      this->Image, this->ImageInUseSize, this->ImageMemorySize, i, j, 1.0f / 255.0f, rgba);
  }
};
vtkStandardNewMacro(vtkAtlasRayCastMapper);

/// ZSweep with its float image exposed (it composites in float, then rounds).
class vtkAtlasZSweepMapper : public vtkUnstructuredGridVolumeZSweepMapper
{
public:
  static vtkAtlasZSweepMapper* New();
  vtkTypeMacro(vtkAtlasZSweepMapper, vtkUnstructuredGridVolumeZSweepMapper);
  bool Pixel(int i, int j, float rgba[4]) const
  {
    return MapperPixel(
      this->RealRGBAImage, this->ImageInUseSize, this->ImageMemorySize, i, j, 1.0f, rgba);
  }
};
vtkStandardNewMacro(vtkAtlasZSweepMapper);

/// The mapper's camera for a mesh case, such that its rays are the filter's
/// (which casts pixel i of a W-pixel image at normalised viewport coordinate
/// (i + 0.5) / W). vtkPiecewiseRayCastFunction casts where the ray-cast
/// mapper displays texel i, i / (W - 1) (the first and last rays on the
/// viewport's edges), and ZSweep rasterises at the same places: a view narrowed
/// by (W - 1) / W. VTK's Bunyk function casts at i / W, half a pixel from
/// where the texel is displayed: the window centre moves by half a pixel
/// (1 / W in normalised device coordinates). Both were measured: on the 4³
/// grid with rays along grid lines any other choice moves a column of pixels
/// off the cube's faces.
void MapperCamera(const MeshCase& m, FrontEndKind kind, vtkCamera* camera)
{
  const double k = kind == RAY_CAST_BUNYK ? 1.0 : (m.Size - 1.0) / m.Size;
  camera->SetPosition(m.Position);
  camera->SetFocalPoint(m.Focal);
  camera->SetViewUp(m.Up);
  camera->SetParallelProjection(m.Parallel);
  camera->SetParallelScale(m.Scale * k);
  camera->SetViewAngle(360.0 / M_PI * std::atan(k * std::tan(m.Angle * M_PI / 360.0)));
  if (kind == RAY_CAST_BUNYK)
  {
    camera->SetWindowCenter(1.0 / m.Size, 1.0 / m.Size);
  }
  // Rays start at the near plane: 1e-6 of the distance misses at most that
  // much of the path when the eye is inside the mesh.
  const double d = camera->GetDistance();
  camera->SetClippingRange(1e-6 * d, 1e3 * d);
}

/// The case's image of `data` through front end `fe` (Piecewise's or VTK's
/// Linear integrator, one thread, one ray per pixel), reporting every pixel of
/// the mapper's own image; the mapper's errors and warnings count as
/// FilterErrors.
void RenderMapperBody(const MeshCase& m, vtkUnstructuredGrid* data, const FrontEnd& fe,
  const Emit& emit, vtkStringOutputWindow* stray)
{
  vtkNew<vtkVolumeProperty> property;
  m.Property(property);
  vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> integrator;
  if (fe.VtkIntegrator)
  {
    integrator = vtkSmartPointer<vtkUnstructuredGridLinearRayIntegrator>::New();
  }
  else
  {
    auto linear = vtkSmartPointer<vtkPiecewiseLinearIntegrator>::New();
    linear->SetOpacityModel(vtkPiecewiseRayIntegrator::EXTINCTION);
    integrator = linear;
  }
  vtkNew<MessageCounter> errors, warnings, mapperErrors;
  integrator->AddObserver(vtkCommand::ErrorEvent, errors);
  integrator->AddObserver(vtkCommand::WarningEvent, warnings);

  vtkNew<vtkAtlasRayCastMapper> rayCast;
  vtkNew<vtkAtlasZSweepMapper> zsweep;
  vtkUnstructuredGridVolumeMapper* mapper = nullptr;
  if (fe.Kind == ZSWEEP)
  {
    zsweep->SetRayIntegrator(integrator);
    zsweep->SetAutoAdjustSampleDistances(0);
    zsweep->SetImageSampleDistance(1.0f);
    mapper = zsweep;
  }
  else
  {
    if (fe.Kind == RAY_CAST_PIECEWISE)
    {
      vtkNew<vtkPiecewiseRayCastFunction> function;
      rayCast->SetRayCastFunction(function);
    }
    rayCast->SetRayIntegrator(integrator);
    rayCast->SetAutoAdjustSampleDistances(0);
    rayCast->SetImageSampleDistance(1.0f);
    rayCast->SetNumberOfThreads(1);
    mapper = rayCast;
  }
  mapper->SetInputData(data);
  mapper->AddObserver(vtkCommand::ErrorEvent, mapperErrors);
  mapper->AddObserver(vtkCommand::WarningEvent, mapperErrors);

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->AddVolume(volume);
  MapperCamera(m, fe.Kind, renderer->GetActiveCamera());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(m.Size, m.Size);
  window->AddRenderer(renderer);
  emit(MakeRecord(RECORD_INITIALIZED, -1, nullptr, errors, warnings, stray, mapperErrors));
  window->Render();
  for (int p = 0; p < m.Size * m.Size; ++p)
  {
    float px[4] = { 0, 0, 0, 0 };
    const int i = p % m.Size, j = p / m.Size;
    if (!(fe.Kind == ZSWEEP ? zsweep->Pixel(i, j, px) : rayCast->Pixel(i, j, px)))
    {
      std::fill(px, px + 4, 0.0f); // nothing rendered (e.g. no scalars)
    }
    emit(MakeRecord(RECORD_RAY, p, px, errors, warnings, stray, mapperErrors));
  }
}
} // namespace

Outcome RunSegmentCase(const SegmentCase& c, const Integrator& info, int timeoutSeconds)
{
  // Every integrator runs in children, restarted after a crash: VTK's to
  // report what they do, Piecewise's so that a crash is a failed check
  // rather than the end of the sweep. The twin runs with Piecewise's only.
  return RunRestarting(c.Rays.size(),
    [&](size_t first, const Emit& emit, vtkStringOutputWindow* stray) {
      RunSegmentBody(c, info, first, !info.Vtk, emit, stray);
    },
    timeoutSeconds);
}

Outcome RunMesh(
  const MeshCase& m, vtkUnstructuredGrid* data, const Integrator& info, int timeoutSeconds)
{
  using namespace std::placeholders;
  return RunPixels(m.Size * m.Size,
    std::bind(RenderMeshBody, std::cref(m), data, std::cref(info), _1, _2), timeoutSeconds);
}

Outcome RunMapper(
  const MeshCase& m, vtkUnstructuredGrid* data, const FrontEnd& fe, int timeoutSeconds)
{
  using namespace std::placeholders;
  return RunPixels(m.Size * m.Size,
    std::bind(RenderMapperBody, std::cref(m), data, std::cref(fe), _1, _2), timeoutSeconds);
}
} // namespace PiecewiseAtlas
