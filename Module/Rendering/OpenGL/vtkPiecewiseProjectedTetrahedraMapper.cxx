// vtkPiecewiseProjectedTetrahedraMapper: the vtkObject (settings, statistics,
// the float image) and Render(), a page of named steps. This file owns the
// steps' decisions: what is valid, what the integrator describes, which
// kernel and which simplified transfer-function model the slabs follow, the
// camera in the mesh's frame, and the visibility order. The work is done by
// - vtkPiecewiseSlabGeometry: the mesh, the slabs and their vertex records,
//   the frame's index buffer (CPU only);
// - vtkPiecewiseVisibilitySort: the cells' back-to-front order (MPVO);
// - vtkPiecewiseProjectedTetrahedraGPU: every OpenGL resource and the draw;
//   its GLSL is vtkPiecewiseProjectedTetrahedraShaders.h;
// - vtkPiecewiseLinearKernelFits (Piecewise::Integration): the Linear
//   kernel's special-function fits.
#include "vtkPiecewiseProjectedTetrahedraMapper.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGridBase.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vtkPiecewiseIntegratorDescription.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseLinearKernelFits.h"
#include "vtkPiecewiseMessages.h"
#include "vtkPiecewiseTransferFunction.h"

#include "vtkPiecewiseProjectedTetrahedraGPU.h"
#include "vtkPiecewiseSlabGeometry.h"
#include "vtkPiecewiseVisibilitySort.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace
{
// Discretized maps up to this many values are walked in the shader (one
// texel each); larger ones are cut into slabs like any other model.
constexpr int MaximumStepColors = 4096;
// Models up to this many intervals are walked in the shader (one texel
// column each); larger ones are cut into slabs.
constexpr int MaximumWalkedIntervals = 4096;

/// Column-major float copy of a 4x4 matrix for glUniformMatrix4fv.
void ColumnMajor(const vtkMatrix4x4* m, float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c * 4 + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
class vtkPiecewiseProjectedTetrahedraMapper::vtkInternals
{
public:
  vtkPiecewiseSlabGeometry Geometry;
  vtkPiecewiseVisibilitySort Sort;
  std::vector<std::uint32_t> Order;   // this frame's cells, back to front
  std::vector<std::uint32_t> Indices; // this frame's triangles
  vtkPiecewiseProjectedTetrahedraGPU GPU;
  /// The integrator's description at this render (its pointers are its own).
  vtkPiecewiseIntegratorDescription Description;
  // The integrator's models simplified within SlabTolerance, and what they
  // were made from (the models' versions, the tolerance, L_max).
  vtkPiecewiseTransferFunction SlabModel, SlabColorModel;
  std::array<double, 4> SlabModelKey = { { -1.0, -1.0, -1.0, -1.0 } };
  // SlabModel's intervals as the shader walks them (vtkPiecewiseProjectedTetrahedraGPU::Frame).
  std::vector<float> ModelIntervals;
  bool WarnedSkipped = false;
  bool WarnedSceneDepth = false;
};

/// What one render hands from step to step.
struct vtkPiecewiseProjectedTetrahedraMapper::vtkRenderState
{
  vtkOpenGLRenderWindow* Window = nullptr;
  vtkUnstructuredGridBase* Input = nullptr;
  vtkDataArray* Scalars = nullptr;
  int CellFlag = 0;
  vtkPiecewiseRayIntegrator* Integrator = nullptr;
  int Layout = vtkPiecewiseSlabGeometry::LAYOUT_SINGLE;
  int Kernel = KERNEL_NONE;
  // The slabs' models (simplified) and, for a discretized colour map, its bins.
  const vtkPiecewiseTransferFunction* Model = nullptr;
  const vtkPiecewiseTransferFunction* ColorModel = nullptr;
  bool StepColors = false;
  double StepRange[2] = { 0.0, 1.0 };
  bool Walk = false; // whole cells, the fragments walking the model's intervals
  vtkPiecewiseProjectedTetrahedraGPU::View View;
  bool SceneDepth = false;
  vtkShaderProgram* Program = nullptr;
};

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkPiecewiseProjectedTetrahedraMapper);
vtkCxxSetObjectMacro(
  vtkPiecewiseProjectedTetrahedraMapper, RayIntegrator, vtkUnstructuredGridVolumeRayIntegrator);

//------------------------------------------------------------------------------
vtkPiecewiseProjectedTetrahedraMapper::vtkPiecewiseProjectedTetrahedraMapper()
  : RayIntegrator(nullptr)
  , SlabTolerance(5e-4)
  , SlabMode(SLAB_MODE_AUTOMATIC)
  , LastWalked(false)
  , NumberOfSlabBreakpoints(0)
  , Kernel(KERNEL_NONE)
  , VisibilitySort(SORT_MPVO)
  , NumberOfTetrahedra(0)
  , NumberOfSlabs(0)
  , NumberOfForcedCells(0)
  , LastSortTime(0.0)
  , Internals(new vtkInternals)
{
  // The documented default, visible (and adjustable) before the first render.
  vtkNew<vtkPiecewiseLinearIntegrator> linear;
  this->SetRayIntegrator(linear);
}

//------------------------------------------------------------------------------
vtkPiecewiseProjectedTetrahedraMapper::~vtkPiecewiseProjectedTetrahedraMapper()
{
  this->SetRayIntegrator(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
int vtkPiecewiseProjectedTetrahedraMapper::GetKernelFor(
  vtkUnstructuredGridVolumeRayIntegrator* integrator)
{
  auto* piecewise = vtkPiecewiseRayIntegrator::SafeDownCast(integrator);
  return piecewise ? piecewise->GetKernel() : KERNEL_NONE;
}

//------------------------------------------------------------------------------
double vtkPiecewiseProjectedTetrahedraMapper::GetSpecialFunctionFitError()
{
  return vtkPiecewiseLinearKernelFits::GetFitError();
}

//------------------------------------------------------------------------------
vtkImageData* vtkPiecewiseProjectedTetrahedraMapper::GetFloatImage()
{
  return this->Internals->GPU.GetImage();
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->GPU.ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  vtkInternals* internals = this->Internals;
  // The statistics and the float image are the last render's: empty until
  // this one draws.
  this->LastMessage.clear();
  this->Kernel = KERNEL_NONE;
  this->NumberOfTetrahedra = 0;
  this->NumberOfSlabs = 0;
  this->TimeToDraw = 0.0;
  internals->GPU.ClearImage();
  vtkNew<vtkTimerLog> drawTimer;
  drawTimer->StartTimer();
  vtkRenderState state;

  // An OpenGL window, cells, a Piecewise integrator (the default when none
  // is set) and scalars.
  if (!this->ValidateInput(renderer, volume, state))
  {
    return;
  }
  // The integrator classifies the scalars and builds its models; the mapper
  // reads its description only (vtkPiecewiseIntegratorDescription).
  if (!this->DescribeIntegrator(volume, state))
  {
    return;
  }
  // The input's tetrahedra and their adjacency (cached until it changes).
  if (!this->UpdateMesh(state))
  {
    return;
  }
  // The integrator's kernel, or Linear where its tables do not serve the mesh.
  this->ChooseKernel(state);
  // The models the slabs follow: the integrator's, simplified within
  // SlabTolerance; a discretized colour map's steps walked per fragment.
  this->ChooseSlabModel(state);
  // The camera and the volume's matrix in the mesh's local frame.
  if (!this->SetUpView(renderer, volume, state))
  {
    return;
  }
  // Cells cut into slabs (rebuilt when the models change), then the frame's
  // triangles in visibility order.
  internals->Geometry.UpdateSlabs(state.Model,
    state.Walk ? vtkPiecewiseSlabGeometry::CUT_NONE_WALK
               : (state.Kernel != KERNEL_PRE_INTEGRATION ? vtkPiecewiseSlabGeometry::CUT_AT_BREAKPOINTS
                                                          : vtkPiecewiseSlabGeometry::CUT_NONE),
    state.ColorModel);
  this->SortSlabs(state);

  vtkOpenGLClearErrorMacro();
  internals->GPU.Upload(internals->Geometry, internals->Indices);
  this->PrepareKernelTables(volume, state);
  // Opaque geometry ends the rays at its depth.
  this->CaptureSceneDepth(renderer, state);
  if (!this->ReadyProgram(state))
  {
    return;
  }
  this->DrawSlabs(state);
  // Read back at the end of every render (under 1 % of a frame, measured by
  // the benchmark's read-back column): the window's resources, this
  // framebuffer among them, go before its props are told, so a later read
  // could find nothing.
  internals->GPU.ReadImage();
  internals->GPU.Composite(state.Window);
  vtkOpenGLCheckErrorMacro("failed after Render");

  this->Kernel = state.Kernel;
  this->LastWalked = state.Walk;
  drawTimer->StopTimer();
  this->TimeToDraw = drawTimer->GetElapsedTime();
  this->NumberOfTetrahedra = static_cast<vtkIdType>(internals->Geometry.GetTets().size());
  this->NumberOfSlabs = internals->Geometry.GetNumberOfSlabs();
}

//------------------------------------------------------------------------------
bool vtkPiecewiseProjectedTetrahedraMapper::ValidateInput(
  vtkRenderer* renderer, vtkVolume* volume, vtkRenderState& state)
{
  state.Window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  state.Input = this->GetInput();
  if (!state.Window || !state.Input || !volume || !volume->GetProperty())
  {
    vtkPiecewiseErrorMacro("Needs an OpenGL render window, an input and a volume with a property.");
    return false;
  }
  if (state.Input->GetNumberOfCells() == 0)
  {
    return false; // nothing to draw, as the float filter: not an error
  }
  if (!this->RayIntegrator)
  {
    vtkNew<vtkPiecewiseLinearIntegrator> linear;
    this->SetRayIntegrator(linear);
  }
  if (GetKernelFor(this->RayIntegrator) == KERNEL_NONE)
  {
    vtkPiecewiseErrorMacro(<< this->RayIntegrator->GetClassName()
                           << " has no GPU kernel: use a Piecewise integrator. Nothing drawn.");
    return false;
  }
  state.Scalars = vtkAbstractMapper::GetScalars(state.Input, this->ScalarMode,
    this->ArrayAccessMode, this->ArrayId, this->ArrayName, state.CellFlag);
  if (!state.Scalars)
  {
    vtkPiecewiseErrorMacro("No scalars to render. Nothing drawn.");
    return false;
  }
  state.Integrator = static_cast<vtkPiecewiseRayIntegrator*>(this->RayIntegrator);
  return true;
}

//------------------------------------------------------------------------------
bool vtkPiecewiseProjectedTetrahedraMapper::DescribeIntegrator(
  vtkVolume* volume, vtkRenderState& state)
{
  vtkPiecewiseRayIntegrator* integrator = state.Integrator;
  integrator->Initialize(volume, state.Scalars);
  vtkPiecewiseIntegratorDescription& described = this->Internals->Description;
  integrator->Describe(described);
  if (integrator->IsValid() && described.DataLayout == vtkPiecewiseRayIntegrator::INDEPENDENT)
  {
    vtkPiecewiseErrorMacro("Scalars with " << described.NumberOfComponents
                                  << " independent components: one component, or two or four "
                                     "dependent ones, are supported. Nothing drawn.");
    return false;
  }
  if (described.Kernel == KERNEL_NONE)
  {
    return false; // the integrator reported why; it would add nothing to any ray
  }
  state.Layout = described.DataLayout; // the slab geometry's layouts are the integrator's
  return true;
}

//------------------------------------------------------------------------------
bool vtkPiecewiseProjectedTetrahedraMapper::UpdateMesh(vtkRenderState& state)
{
  vtkInternals* internals = this->Internals;
  vtkPiecewiseSlabGeometry& geometry = internals->Geometry;
  const int mesh = geometry.UpdateMesh(state.Input, state.Scalars, state.CellFlag, state.Layout,
    internals->Description.ColorScale);
  if (mesh != vtkPiecewiseSlabGeometry::MESH_UNCHANGED)
  {
    if (geometry.GetNumberOfSkippedCells() > 0 && !internals->WarnedSkipped)
    {
      vtkWarningMacro(<< geometry.GetNumberOfSkippedCells()
                      << " cells or tetrahedra are not drawn (not 3-D, "
                         "degenerate, or NaN scalars).");
      internals->WarnedSkipped = true;
    }
    internals->Sort.Build(geometry.GetCells(), geometry.GetPoints());
  }
  return mesh != vtkPiecewiseSlabGeometry::MESH_EMPTY;
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::ChooseKernel(vtkRenderState& state)
{
  const vtkPiecewiseIntegratorDescription& described = this->Internals->Description;
  state.Kernel = described.Kernel;
  if (state.Kernel == KERNEL_PRE_INTEGRATION &&
    this->Internals->Geometry.GetLongestChord() > described.LongestTabulatedSegment)
  {
    // The C++ integrator integrates segments longer than its tables serve
    // exactly, which the shader cannot: the exact kernel for this mesh.
    state.Kernel = KERNEL_LINEAR;
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::ChooseSlabModel(vtkRenderState& state)
{
  vtkInternals* internals = this->Internals;
  const vtkPiecewiseIntegratorDescription& described = internals->Description;
  const vtkPiecewiseTransferFunction* fullModel = described.OpacityModel;
  const vtkPiecewiseTransferFunction* fullColorModel = described.ColorModel;
  // A discretized colour map's steps are walked per fragment (exact: the
  // colour is constant between two bin edges) rather than cut into slabs,
  // so the slabs follow the opacity alone (the description's model of it):
  // ParaView's default map draws as many slabs as a two-node one. The
  // pre-integration kernel keeps its tables, which carry the steps.
  const bool stepColors = state.Layout == vtkPiecewiseSlabGeometry::LAYOUT_SINGLE &&
    state.Kernel != KERNEL_PRE_INTEGRATION && described.StepColors &&
    described.StepColors->size() <= 3 * static_cast<size_t>(MaximumStepColors);
  state.StepColors = stepColors;
  if (stepColors)
  {
    std::copy(described.StepRange, described.StepRange + 2, state.StepRange);
    fullModel = described.StepOpacityModel;
  }
  // The models the slabs and the kernel use: the integrator's, simplified
  // within the slab tolerance (half to L, half to tau: a relative tau
  // error e moves a pixel by at most 2 e L_max).
  // Direct colours (four components) and steps are not the model's.
  double lmax = std::max(fullModel->GetMaximumLuminance(),
    fullColorModel ? fullColorModel->GetMaximumLuminance() : 0.0);
  for (size_t k = 0; stepColors && k < described.StepColors->size(); ++k)
  {
    lmax = std::max(lmax, double((*described.StepColors)[k]));
  }
  for (int c = 0; state.Layout == vtkPiecewiseSlabGeometry::LAYOUT_RGBA && c < 3; ++c)
  {
    lmax = std::max(lmax, state.Scalars->GetRange(c)[1] * described.ColorScale);
  }
  const double tol = this->SlabTolerance;
  // Once per change of the models or the tolerance, not per frame.
  const std::array<double, 4> key = { static_cast<double>(fullModel->GetVersion()),
    fullColorModel ? static_cast<double>(fullColorModel->GetVersion()) : 0.0, tol, lmax };
  if (key != internals->SlabModelKey)
  {
    internals->SlabModel = fullModel->Simplified(0.5 * tol, 0.25 * tol / std::max(lmax, 1e-300));
    if (fullColorModel)
    {
      internals->SlabColorModel =
        fullColorModel->Simplified(0.5 * tol, 0.25 * tol / std::max(lmax, 1e-300));
    }
    internals->SlabModelKey = key;
    // The intervals the fragments walk, as the texture's rows: intervals
    // -1..n-1 in columns 0..n; the value, the slope, (x0, lower, upper, 0).
    const vtkPiecewiseTransferFunction& m = internals->SlabModel;
    const int n = m.GetNumberOfBreakpoints();
    const size_t columns = static_cast<size_t>(n + 1);
    internals->ModelIntervals.assign(n > 0 ? 12 * columns : 0, 0.0f);
    for (int j = -1; n > 0 && j < n; ++j)
    {
      float* value = &internals->ModelIntervals[4 * static_cast<size_t>(j + 1)];
      float* slope = value + 4 * columns;
      float* bounds = slope + 4 * columns;
      bounds[0] = static_cast<float>(vtkPiecewiseSlabGeometry::IntervalOf(&m, j, value, slope));
      bounds[1] =
        static_cast<float>(j >= 0 ? m.GetBreakpoint(j) : -vtkPiecewiseSlabGeometry::Unbounded);
      bounds[2] = static_cast<float>(
        j + 1 < n ? m.GetBreakpoint(j + 1) : vtkPiecewiseSlabGeometry::Unbounded);
    }
  }
  state.Model = &internals->SlabModel;
  // One component's cells drawn whole, their fragments walking the
  // model's intervals, unless cutting is asked for (the pre-integration
  // kernel's tables carry the breakpoints; discretized maps walk their
  // steps; two fields are cut in both).
  state.Walk = this->SlabMode != SLAB_MODE_CUT &&
    state.Layout == vtkPiecewiseSlabGeometry::LAYOUT_SINGLE &&
    state.Kernel != KERNEL_PRE_INTEGRATION && !stepColors &&
    state.Model->GetNumberOfBreakpoints() > 0 &&
    state.Model->GetNumberOfBreakpoints() < MaximumWalkedIntervals;
  if (state.Walk && this->SlabMode == SLAB_MODE_AUTOMATIC)
  {
    const vtkIdType cells = internals->Geometry.CountSlabs(state.Model, false);
    state.Walk = internals->Geometry.CountSlabs(state.Model, true) >
      MaximumSlabsPerCell * static_cast<double>(cells);
  }
  state.ColorModel = fullColorModel ? &internals->SlabColorModel : nullptr;
  this->NumberOfSlabBreakpoints = state.Model->GetNumberOfBreakpoints();
}

//------------------------------------------------------------------------------
bool vtkPiecewiseProjectedTetrahedraMapper::SetUpView(
  vtkRenderer* renderer, vtkVolume* volume, vtkRenderState& state)
{
  vtkPiecewiseProjectedTetrahedraGPU::View& view = state.View;
  int* size = view.Size;
  renderer->GetTiledSizeAndOrigin(size, size + 1, view.Origin, view.Origin + 1);
  if (size[0] < 1 || size[1] < 1)
  {
    return false;
  }
  const double* shift = this->Internals->Geometry.GetShift();

  // Camera and volume transforms, into the mesh's local frame (minus the shift).
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> localToWorld;
  localToWorld->DeepCopy(volume->GetMatrix());
  {
    vtkNew<vtkMatrix4x4> shiftMatrix;
    for (int k = 0; k < 3; ++k)
    {
      shiftMatrix->SetElement(k, 3, shift[k]);
    }
    vtkMatrix4x4::Multiply4x4(localToWorld, shiftMatrix, localToWorld);
  }
  vtkNew<vtkMatrix4x4> worldToLocal;
  vtkMatrix4x4::Invert(localToWorld, worldToLocal);
  vtkNew<vtkMatrix4x4> localToDevice;
  vtkMatrix4x4::Multiply4x4(
    camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1),
    localToWorld, localToDevice);
  ColumnMajor(localToDevice, view.DeviceMatrix);
  view.Parallel = camera->GetParallelProjection() != 0;
  double dop[3], position[4], range[2];
  camera->GetDirectionOfProjection(dop);
  camera->GetPosition(position);
  camera->GetClippingRange(range);
  position[3] = 1.0;
  worldToLocal->MultiplyPoint(position, view.Eye);
  const double dop4[4] = { dop[0], dop[1], dop[2], 0.0 };
  worldToLocal->MultiplyPoint(dop4, view.Direction);
  // Near plane: dop.(x - (eye + near dop)) >= 0 in world, pulled back.
  const double nearWorld[4] = { dop[0], dop[1], dop[2],
    -(dop[0] * (position[0] + range[0] * dop[0]) + dop[1] * (position[1] + range[0] * dop[1]) +
      dop[2] * (position[2] + range[0] * dop[2])) };
  float* nearLocal = view.NearPlane;
  for (int j = 0; j < 4; ++j)
  {
    double v = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      v += nearWorld[i] * localToWorld->GetElement(i, j);
    }
    nearLocal[j] = static_cast<float>(v);
  }
  // Clipping at the near plane costs a division per fragment: only when
  // some corner of the mesh's bounds is in front of it (or nearly).
  view.NearClip = false;
  {
    double bounds[6];
    state.Input->GetBounds(bounds);
    const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    const double n = std::sqrt(nearLocal[0] * nearLocal[0] + nearLocal[1] * nearLocal[1] +
      nearLocal[2] * nearLocal[2]);
    for (int corner = 0; corner < 8; ++corner)
    {
      double side = nearLocal[3];
      for (int k = 0; k < 3; ++k)
      {
        side += nearLocal[k] * (bounds[2 * k + ((corner >> k) & 1)] - shift[k]);
      }
      view.NearClip = view.NearClip || !(side > 1e-4 * n * diagonal);
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      view.LengthMatrix[c * 3 + r] = static_cast<float>(localToWorld->GetElement(r, c));
    }
  }
  // A similarity (rotation, uniform scale, mirror) scales every length
  // alike: |M v| = c |v| saves a 3 x 3 product per fragment.
  view.LengthScale = 0.0f;
  {
    double gram[3][3], trace = 0.0, off = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        gram[i][j] = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          gram[i][j] += localToWorld->GetElement(k, i) * localToWorld->GetElement(k, j);
        }
      }
      trace += gram[i][i];
    }
    const double c2 = trace / 3.0;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        off = std::max(off, std::abs(gram[i][j] - (i == j ? c2 : 0.0)));
      }
    }
    if (c2 > 0.0 && off <= 1e-7 * c2)
    {
      view.LengthScale = static_cast<float>(std::sqrt(c2));
    }
  }
  view.Mirrored = localToWorld->Determinant() < 0.0;
  return true;
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::SortSlabs(vtkRenderState& state)
{
  vtkInternals* internals = this->Internals;
  const vtkPiecewiseProjectedTetrahedraGPU::View& view = state.View;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  internals->Sort.Sort(view.Eye, view.Direction, view.Parallel,
    this->VisibilitySort == SORT_MPVO, internals->Order);
  internals->Geometry.AssembleIndices(
    internals->Order, view.Eye, view.Direction, view.Parallel, internals->Indices);
  timer->StopTimer();
  this->LastSortTime = timer->GetElapsedTime();
  this->NumberOfForcedCells = internals->Sort.GetNumberOfForcedCells();
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::PrepareKernelTables(
  vtkVolume* volume, vtkRenderState& state)
{
  // The pre-integration tables change with the model (property), the
  // integrator and the input (automatic maximum length).
  const vtkMTimeType preKey = state.Kernel == KERNEL_PRE_INTEGRATION
    ? std::max({ volume->GetProperty()->GetMTime(), state.Integrator->GetMTime(),
        state.Input->GetMTime() })
    : 0;
  this->Internals->GPU.PrepareKernelTables(
    state.Window, state.Kernel, this->Internals->Description, preKey, state.Integrator);
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::CaptureSceneDepth(
  vtkRenderer* renderer, vtkRenderState& state)
{
  // Opaque geometry drawn before the volume ends the rays at its depth, as
  // in VTK's ray-cast mappers: capture the depth buffer when the renderer
  // has any visible prop other than volumes (their passes write no depth).
  bool sceneDepth = false;
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    sceneDepth = sceneDepth ||
      (prop->GetVisibility() && vtkProp3D::SafeDownCast(prop) && !vtkVolume::SafeDownCast(prop));
  }
  const int captured =
    sceneDepth ? this->Internals->GPU.CaptureSceneDepth(state.Window, state.View) : 0;
  if (sceneDepth && captured < 0 && !this->Internals->WarnedSceneDepth)
  {
    vtkPiecewiseWarningMacro("The renderer's depth buffer cannot be read: opaque geometry does "
                             "not occlude the volume.");
    this->Internals->WarnedSceneDepth = true;
  }
  state.SceneDepth = captured > 0;
}

//------------------------------------------------------------------------------
bool vtkPiecewiseProjectedTetrahedraMapper::ReadyProgram(vtkRenderState& state)
{
  vtkPiecewiseProjectedTetrahedraGPU::Variant variant;
  variant.Kernel = state.Kernel;
  variant.Parallel = state.View.Parallel;
  variant.NearClip = state.View.NearClip;
  variant.LengthScale = state.View.LengthScale > 0.0f;
  variant.SceneDepth = state.SceneDepth;
  variant.DirectColor = state.Layout != vtkPiecewiseSlabGeometry::LAYOUT_SINGLE;
  variant.TwoFields = state.Layout == vtkPiecewiseSlabGeometry::LAYOUT_LA;
  variant.StepColors = state.StepColors;
  variant.WalkModel = state.Walk;
  state.Program = this->Internals->GPU.ReadyProgram(
    state.Window, variant, this->Internals->Geometry.VertexFloats());
  if (!state.Program)
  {
    vtkPiecewiseErrorMacro("The shader program did not compile. Nothing drawn.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::DrawSlabs(vtkRenderState& state)
{
  vtkPiecewiseProjectedTetrahedraGPU::Frame frame;
  frame.Program = state.Program;
  frame.IndexCount = static_cast<int>(this->Internals->Indices.size());
  // The model's constant values below and above its breakpoints (the
  // pre-integration kernel's pieces outside the table).
  float slope[4];
  vtkPiecewiseSlabGeometry::IntervalOf(state.Model, -1, frame.Below, slope);
  vtkPiecewiseSlabGeometry::IntervalOf(
    state.Model, state.Model->GetNumberOfBreakpoints() - 1, frame.Above, slope);
  frame.StepColors = state.StepColors ? this->Internals->Description.StepColors : nullptr;
  std::copy(state.StepRange, state.StepRange + 2, frame.StepRange);
  frame.ModelIntervals = state.Walk ? &this->Internals->ModelIntervals : nullptr;
  frame.SceneDepth = state.SceneDepth;
  this->Internals->GPU.Draw(state.Window, state.View, frame);
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RayIntegrator: ";
  if (this->RayIntegrator)
  {
    static const char* names[] = { "none (unsupported)", "Homogeneous", "Linear", "PsiTable",
      "PreIntegration" };
    const int k = GetKernelFor(this->RayIntegrator);
    auto* piecewise = vtkPiecewiseRayIntegrator::SafeDownCast(this->RayIntegrator);
    os << this->RayIntegrator->GetClassName() << " (GPU kernel " << names[k]
       << (piecewise && !piecewise->GetKernelIsOwn()
              ? ", the exact kernel in place of the integrator's own"
              : "")
       << ")\n";
  }
  else
  {
    os << "(none: vtkPiecewiseLinearIntegrator at the first render)\n";
  }
  os << indent << "SlabTolerance: " << this->SlabTolerance << "\n";
  os << indent << "SlabMode: "
     << (this->SlabMode == SLAB_MODE_CUT ? "Cut" : (this->SlabMode == SLAB_MODE_WALK ? "Walk" : "Automatic"))
     << "\n";
  os << indent << "LastWalked: " << this->LastWalked << "\n";
  os << indent << "VisibilitySort: " << (this->VisibilitySort == SORT_MPVO ? "MPVO" : "Centroid")
     << "\n";
  os << indent << "NumberOfTetrahedra: " << this->NumberOfTetrahedra << "\n";
  os << indent << "NumberOfSlabs: " << this->NumberOfSlabs << "\n";
  os << indent << "NumberOfForcedCells: " << this->NumberOfForcedCells << "\n";
  os << indent << "LastSortTime: " << this->LastSortTime << "\n";
}
