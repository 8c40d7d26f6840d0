// vtkPiecewiseProjectedTetrahedraMapper against vtkPiecewiseRayCastImageFilter:
// the same scene, camera, size and integrator must give the same float image
// within the tolerance of float GPU arithmetic and the tables, for every GPU
// kernel, in perspective, in parallel projection and with the camera inside
// the mesh (near-plane clipping); the MPVO order must be exact on a convex
// Delaunay mesh where the cell-centre order is not; and VTK's vtkProjectedTetrahedraMapper must be
// measurably farther from the exact image on the default (unaligned)
// transfer function. Documentation/projected-tetrahedra.md quotes the numbers.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkClipDataSet.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkMath.h"
#include "vtkPlane.h"
#include "vtkSphere.h"
#include "vtkPolyDataMapper.h"
#include "vtkDelaunay3D.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseProjectedTetrahedraMapper.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkUnstructuredGridHomogeneousRayIntegrator.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include "PiecewiseTestSupport.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkPiecewiseHomogeneousIntegrator.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewisePartialPreIntegrator.h"
#include "vtkPiecewisePreIntegrator.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int Size = 160;

struct Error
{
  double Max = 0.0, Rms = 0.0;
  int Outliers = 0; // pixels with a channel off by more than OutlierLevel
};
constexpr double OutlierLevel = 1e-4;

/// Per-channel errors of two images of Size x Size pixels, `nc` channels.
Error Compare(const std::vector<float>& a, const std::vector<float>& b, int nc = 4)
{
  Error e;
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); i += nc)
  {
    bool off = false;
    for (int c = 0; c < nc; ++c)
    {
      const double d = std::abs(static_cast<double>(a[i + c]) - b[i + c]);
      e.Max = std::max(e.Max, d);
      off = off || d > OutlierLevel;
      sum += d * d;
    }
    e.Outliers += off ? 1 : 0;
  }
  e.Rms = std::sqrt(sum / a.size());
  return e;
}

std::vector<float> Pixels(vtkImageData* image)
{
  auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!rgba || rgba->GetNumberOfComponents() != 4 ||
    rgba->GetNumberOfTuples() != static_cast<vtkIdType>(Size) * Size)
  {
    return std::vector<float>(4 * Size * Size, -1.0f);
  }
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * Size * Size);
}

/// RGB of the window (8 bits, over the black background) as floats in [0, 1].
std::vector<float> WindowRGB(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkDataArray* rgb = grab->GetOutput()->GetPointData()->GetScalars();
  std::vector<float> out(3 * Size * Size);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(Size) * Size; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[3 * i + c] = static_cast<float>(rgb->GetComponent(i, c) / 255.0);
    }
  }
  return out;
}

/// The exact image's RGB as the window would show it (clamped to [0, 1]).
std::vector<float> RGBOf(const std::vector<float>& rgba)
{
  std::vector<float> out;
  for (size_t i = 0; i < rgba.size(); i += 4)
  {
    for (int c = 0; c < 3; ++c)
    {
      out.push_back(std::min(1.0f, rgba[i + c]));
    }
  }
  return out;
}

vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> Make(const std::string& name)
{
  if (name == "Homogeneous")
  {
    return vtkSmartPointer<vtkPiecewiseHomogeneousIntegrator>::New();
  }
  if (name == "PartialPre")
  {
    return vtkSmartPointer<vtkPiecewisePartialPreIntegrator>::New();
  }
  if (name == "Pre")
  {
    // The filter's internal volume has no mapper, so the automatic maximum
    // length would differ between the two: fix it (about the largest cell).
    auto pre = vtkSmartPointer<vtkPiecewisePreIntegrator>::New();
    pre->SetMaximumLength(0.4);
    return pre;
  }
  return vtkSmartPointer<vtkPiecewiseLinearIntegrator>::New();
}
} // namespace

int TestPiecewiseProjectedTetrahedraFilterMatch(int, char*[])
{
  using PiecewiseTest::Check;

  // The float Chebyshev fits of erfcx and Dawson behind the Linear kernel.
  const double fit = vtkPiecewiseProjectedTetrahedraMapper::GetSpecialFunctionFitError();
  std::cout << "erfcx/Dawson fit: max relative error " << fit << "\n";
  Check(fit < 1e-7, "special-function fits within 1e-7 (below float rounding)");

  vtkNew<vtkPiecewiseSceneSource> source;
  source->SetResolution(10);
  source->Update();
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);

  vtkNew<vtkPiecewiseProjectedTetrahedraMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0, 0, 0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();

  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->SetCamera(camera);
  filter->SetVolumeProperty(property);
  filter->SetImageSize(Size, Size);

  auto outside = [&](bool parallel) {
    camera->SetPosition(0, 0, 1);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelProjection(parallel);
    renderer->ResetCamera();
    camera->Azimuth(30);
    camera->Elevation(20);
    camera->Zoom(1.5);
    renderer->ResetCameraClippingRange();
  };
  auto inside = [&]() {
    // Eye inside the mesh: every cell around it crosses the near plane.
    camera->SetParallelProjection(false);
    camera->SetPosition(0.15, -0.1, 0.3);
    camera->SetFocalPoint(-1.0, 0.4, -0.8);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(60);
    camera->SetClippingRange(1e-5, 10.0);
  };

  // Tolerances, per channel. The fragment works in float: the plane
  // intersections, s_front/s_back and the kernel each carry relative errors
  // of a few 1e-7, amplified where a pixel's ray crosses ~30 cells and by
  // thin pieces at cell edges: 1e-4 (a quarter of an 8-bit step) on every
  // channel of all but 0.1% of the pixels, 2e-5 RMS, and 1e-3 at worst
  // (measured: max 1.8e-5 except single pixels at 1e-4..4.5e-4 where a ray
  // grazes a thin slab; RMS <= 2.4e-6). With the eye inside the mesh the
  // mapper starts at the near plane (1e-5) and the filter at the eye: that
  // slab adds at most tau_max * 1e-5 / cos(30 deg) = 6e-5. The table kernels
  // (PsiTable, Pre) use the very tables of their C++ integrators.
  auto within = [](const Error& e) {
    return e.Max <= 1e-3 && e.Rms <= 2e-5 && e.Outliers <= Size * Size / 1000;
  };
  const char* kernels[] = { "Homogeneous", "Linear", "PartialPre", "Pre" };
  const char* views[] = { "perspective", "parallel", "inside" };
  std::vector<float> exactLinear;
  std::cout << std::setprecision(3);
  for (int view = 0; view < 3; ++view)
  {
    if (view < 2)
    {
      outside(view == 1);
    }
    else
    {
      inside();
    }
    // Cut at the breakpoints (the automatic choice for this map), then
    // walked per fragment (never for Pre, whose tables carry them).
    for (int walked = 0; walked < 2; ++walked)
    for (const char* name : kernels)
    {
      if (walked && std::string(name) == "Pre")
      {
        continue;
      }
      mapper->SetSlabMode(walked ? vtkPiecewiseProjectedTetrahedraMapper::SLAB_MODE_WALK
                                 : vtkPiecewiseProjectedTetrahedraMapper::SLAB_MODE_AUTOMATIC);
      mapper->SetRayIntegrator(Make(name));
      window->Render();
      Check(mapper->GetLastWalked() == (walked != 0), "the slab mode is the one asked for");
      const std::vector<float> gpu = Pixels(mapper->GetFloatImage());
      filter->SetRayIntegrator(Make(name));
      filter->Update();
      const std::vector<float> exact = Pixels(filter->GetOutput());
      const Error e = Compare(gpu, exact);
      double peak = 0.0;
      for (size_t i = 3; i < exact.size(); i += 4)
      {
        peak = std::max(peak, static_cast<double>(exact[i]));
      }
      std::cout << views[view] << " " << name << (walked ? " walked" : "") << ": max " << e.Max
                << ", RMS " << e.Rms << ", "
                << e.Outliers << " pixels above " << OutlierLevel << " (peak alpha " << peak
                << ", " << mapper->GetNumberOfSlabs() << " slabs of "
                << mapper->GetNumberOfTetrahedra() << " cells, "
                << mapper->GetNumberOfForcedCells() << " forced)\n";
      Check(peak > 0.2, std::string(views[view]) + " " + name + ": the view shows the volume");
      Check(within(e), std::string(views[view]) + " " + name + " matches the filter");
      if (view == 0 && std::string(name) == "Linear")
      {
        exactLinear = exact;
      }
    }
  }
  mapper->SetSlabModeToAutomatic();

  // The window through our mapper, for the 8-bit comparison below.
  outside(false);
  mapper->SetRayIntegrator(Make("Linear"));
  window->Render();
  const std::vector<float> ours8 = WindowRGB(window);

  // VTK's projected tetrahedra on the same view: 8-bit window against the
  // exact image's RGB; ours through the same 8-bit window for fairness.
  vtkNew<vtkProjectedTetrahedraMapper> vtkMapper;
  vtkMapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkVolume> vtkPTVolume;
  vtkPTVolume->SetMapper(vtkMapper);
  vtkPTVolume->SetProperty(property);
  renderer->RemoveVolume(volume);
  renderer->AddVolume(vtkPTVolume);
  window->Render();
  const std::vector<float> theirs8 = WindowRGB(window);
  renderer->RemoveVolume(vtkPTVolume);
  renderer->AddVolume(volume);
  const std::vector<float> exactRGB = RGBOf(exactLinear);
  const Error ours = Compare(ours8, exactRGB, 3);
  const Error theirs = Compare(theirs8, exactRGB, 3);
  std::cout << "8-bit window vs exact RGB: Piecewise PT max " << ours.Max << " RMS " << ours.Rms
            << "; VTK PT max " << theirs.Max << " RMS " << theirs.Rms << "\n";
  // Ours: within 8-bit quantisation (1/255 rounding, 0.5/255 typical).
  Check(ours.Max <= 1.5 / 255.0 + 2e-3, "Piecewise PT window within 8-bit rounding of the exact image");
  Check(theirs.Rms > 5.0 * ours.Rms && theirs.Rms > 0.01,
    "VTK's PT mapper measurably farther from the exact image");

  // Cell scalars: a constant field per cell (exact for every kernel; the
  // pre-integration kernel integrates constant cells as constant pieces).
  source->SetCellScalars(true);
  outside(false);
  for (const char* name : { "Homogeneous", "Linear", "PartialPre", "Pre" })
  {
    mapper->SetRayIntegrator(Make(name));
    window->Render();
    filter->SetRayIntegrator(Make(name));
    filter->Update();
    const Error e = Compare(Pixels(mapper->GetFloatImage()), Pixels(filter->GetOutput()));
    std::cout << "cell scalars " << name << ": max " << e.Max << ", RMS " << e.Rms << "\n";
    Check(within(e) && e.Rms > 0.0, std::string("cell scalars ") + name + " match the filter");
  }
  source->SetCellScalars(false);

  // Pre-integration tables chosen from a tolerance leave exact cells on this
  // transfer function (its opacity-1 node): the mapper keeps the tolerance
  // with the exact kernel, so its image is the Linear one.
  {
    auto chosen = vtkSmartPointer<vtkPiecewisePreIntegrator>::New();
    chosen->SetTableTolerance(1.0 / 64);
    mapper->SetRayIntegrator(chosen);
    window->Render();
    Check(chosen->GetNumberOfExactCells() > 0 &&
        mapper->GetKernel() == vtkPiecewiseProjectedTetrahedraMapper::KERNEL_LINEAR,
      "Pre with exact cells is drawn with the Linear kernel");
    filter->SetRayIntegrator(Make("Linear"));
    filter->Update();
    const Error e = Compare(Pixels(mapper->GetFloatImage()), Pixels(filter->GetOutput()));
    std::cout << "Pre with TableTolerance 1/64 (" << chosen->GetNumberOfExactCells()
              << " exact cells): max " << e.Max << ", RMS " << e.Rms << "\n";
    Check(within(e), "Pre with exact cells matches the filter's Linear image");
  }

  // A maximum length so short that a cell's chord could exceed 64 of them:
  // the C++ integrator integrates such segments exactly, so the mapper draws
  // with the exact kernel.
  {
    auto shortTables = vtkSmartPointer<vtkPiecewisePreIntegrator>::New();
    shortTables->SetMaximumLength(1e-3);
    shortTables->SetScalarResolution(32);
    shortTables->SetLengthResolution(4);
    mapper->SetRayIntegrator(shortTables);
    window->Render();
    Check(mapper->GetKernel() == vtkPiecewiseProjectedTetrahedraMapper::KERNEL_LINEAR,
      "Pre with a maximum length below 1/64 of the cell size is drawn with the Linear kernel");
  }

  // Opaque geometry ends the rays at its depth: an oblique opaque quad through
  // the mesh, drawn by the same renderer, must give the image of the mesh
  // clipped at its plane (the clip interpolates the linear field exactly),
  // and an image that differs from the unclipped one.
  {
    outside(false);
    // 5 degrees off the view above, whose one grazing pixel (a ray along a
    // thin slab, 4.5e-4 there) would hide what this measures.
    camera->Azimuth(5);
    mapper->SetRayIntegrator(Make("Linear"));
    window->Render();
    const std::vector<float> whole = Pixels(mapper->GetFloatImage());

    const double normal[3] = { 0.3, 0.2, 1.0 }, origin[3] = { 0.05, -0.03, 0.02 };
    // Two directions in the plane.
    const double up[3] = { 0.0, 1.0, 0.0 };
    double u[3], w[3];
    vtkMath::Cross(normal, up, u);
    vtkMath::Cross(normal, u, w);
    vtkMath::Normalize(u);
    vtkMath::Normalize(w);
    vtkNew<vtkPoints> corners;
    for (int c = 0; c < 4; ++c)
    {
      const double a = (c == 1 || c == 2) ? 5.0 : -5.0, b = c >= 2 ? 5.0 : -5.0;
      corners->InsertNextPoint(origin[0] + a * u[0] + b * w[0], origin[1] + a * u[1] + b * w[1],
        origin[2] + a * u[2] + b * w[2]);
    }
    vtkNew<vtkCellArray> quad;
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    quad->InsertNextCell(4, ids);
    vtkNew<vtkPolyData> wall;
    wall->SetPoints(corners);
    wall->SetPolys(quad);
    vtkNew<vtkPolyDataMapper> wallMapper;
    wallMapper->SetInputData(wall);
    vtkNew<vtkActor> wallActor;
    wallActor->SetMapper(wallMapper);
    renderer->AddActor(wallActor);
    renderer->ResetCameraClippingRange(source->GetOutput()->GetBounds());
    window->Render();
    const std::vector<float> cut = Pixels(mapper->GetFloatImage());

    // The same in a multisampled window (VTK's default): its depth buffer
    // cannot be copied, the mapper resolves it by a blit, which keeps one
    // sample's depth per pixel (up to half a pixel off the pixel centre along
    // the oblique quad). So the image must be the truncated one up to that
    // shift: far closer to it than the untruncated image is.
    const Error shift = Compare(whole, cut);
    {
      vtkNew<vtkRenderWindow> msaaWindow;
      msaaWindow->SetSize(Size, Size);
      msaaWindow->SetMultiSamples(8);
      vtkNew<vtkRenderer> msaaRenderer;
      msaaWindow->AddRenderer(msaaRenderer);
      vtkNew<vtkPiecewiseProjectedTetrahedraMapper> msaaMapper;
      msaaMapper->SetInputConnection(source->GetOutputPort());
      msaaMapper->SetRayIntegrator(Make("Linear"));
      vtkNew<vtkVolume> msaaVolume;
      msaaVolume->SetMapper(msaaMapper);
      msaaVolume->SetProperty(property);
      msaaRenderer->AddVolume(msaaVolume);
      vtkNew<vtkActor> msaaWall;
      msaaWall->SetMapper(wallMapper);
      msaaRenderer->AddActor(msaaWall);
      msaaRenderer->GetActiveCamera()->DeepCopy(camera);
      msaaWindow->Render();
      const Error m = Compare(Pixels(msaaMapper->GetFloatImage()), cut);
      std::cout << "opaque quad, multisampled: max " << m.Max << ", RMS " << m.Rms
                << " against one sample per pixel (the quad changes the image by RMS "
                << shift.Rms << "; " << msaaWindow->GetMultiSamples() << " samples per pixel)\n";
      Check(msaaWindow->GetMultiSamples() > 1 && m.Rms <= 0.01 * shift.Rms &&
          m.Max <= 0.05 * shift.Max,
        "a multisampled window's depth is honoured too");
    }
    renderer->RemoveActor(wallActor);

    // The part of the mesh on the camera's side of the plane.
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(origin[0], origin[1], origin[2]);
    plane->SetNormal(normal[0], normal[1], normal[2]);
    const double* eye = camera->GetPosition();
    const bool eyeAbove = plane->EvaluateFunction(eye[0], eye[1], eye[2]) > 0.0;
    vtkNew<vtkClipDataSet> clip;
    clip->SetInputConnection(source->GetOutputPort());
    clip->SetClipFunction(plane);
    clip->SetInsideOut(!eyeAbove);
    vtkNew<vtkDataSetTriangleFilter> tetra;
    tetra->SetInputConnection(clip->GetOutputPort());
    filter->SetInputConnection(tetra->GetOutputPort());
    filter->SetRayIntegrator(Make("Linear"));
    filter->Update();
    const std::vector<float> clipped = Pixels(filter->GetOutput());
    filter->SetInputConnection(source->GetOutputPort());
    const Error e = Compare(cut, clipped), d = Compare(whole, clipped);
    std::cout << "opaque quad through the mesh: max " << e.Max << ", RMS " << e.Rms << ", "
              << e.Outliers << " pixels above " << OutlierLevel << " against the clipped mesh ("
              << "unclipped image: max " << d.Max << ")\n";
    Check(within(e), "opaque geometry ends the rays: the image of the clipped mesh");
    Check(d.Max > 0.05, "the opaque quad changes the image");
    // The same with the cells walked per fragment.
    renderer->AddActor(wallActor);
    mapper->SetSlabModeToWalk();
    window->Render();
    const Error walkedCut = Compare(Pixels(mapper->GetFloatImage()), clipped);
    std::cout << "opaque quad through the mesh, walked: max " << walkedCut.Max << ", RMS "
              << walkedCut.Rms << ", " << walkedCut.Outliers << " pixels above " << OutlierLevel
              << "\n";
    Check(mapper->GetLastWalked() && within(walkedCut),
      "opaque geometry ends the walked rays too");
    mapper->SetSlabModeToAutomatic();
    renderer->RemoveActor(wallActor);
  }

  // Refused input: an integrator without a GPU kernel (VTK's own) and
  // multi-component scalars are reported, nothing is drawn, nothing crashes.
  vtkNew<PiecewiseTest::EventCounter> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkUnstructuredGridHomogeneousRayIntegrator> vtkIntegrator;
  mapper->SetRayIntegrator(vtkIntegrator);
  window->Render();
  Check(errors->Count == 1 &&
      mapper->GetKernel() == vtkPiecewiseProjectedTetrahedraMapper::KERNEL_NONE,
    "VTK's integrator refused with one error");
  vtkNew<vtkUnstructuredGrid> twoComponents;
  twoComponents->DeepCopy(source->GetOutput());
  vtkNew<vtkFloatArray> vectors;
  vectors->SetNumberOfComponents(2);
  vectors->SetNumberOfTuples(twoComponents->GetNumberOfPoints());
  vectors->Fill(0.5);
  twoComponents->GetPointData()->SetScalars(vectors);
  mapper->SetInputData(twoComponents);
  mapper->SetRayIntegrator(Make("Linear"));
  window->Render();
  Check(errors->Count == 2 &&
      mapper->GetKernel() == vtkPiecewiseProjectedTetrahedraMapper::KERNEL_NONE,
    "two independent components refused with one error");
  mapper->RemoveObserver(errors);

  // Four dependent components: RGB direct (linear fields, one channel
  // negative somewhere, clamped at 0 as the C++ core does), opacity from
  // the fourth through the opacity function.
  {
    outside(false);
    vtkNew<vtkUnstructuredGrid> rgba;
    rgba->DeepCopy(source->GetOutput());
    vtkDataArray* scalar = source->GetOutput()->GetPointData()->GetScalars();
    vtkNew<vtkFloatArray> direct;
    direct->SetName("RGBA");
    direct->SetNumberOfComponents(4);
    direct->SetNumberOfTuples(rgba->GetNumberOfPoints());
    for (vtkIdType i = 0; i < rgba->GetNumberOfPoints(); ++i)
    {
      double x[3];
      rgba->GetPoint(i, x);
      direct->SetTuple4(i, 0.5 + 0.4 * x[0], 0.6 * x[1], 0.5 - 0.3 * x[2], scalar->GetTuple1(i));
    }
    rgba->GetPointData()->SetScalars(direct);
    vtkNew<vtkVolumeProperty> dependent;
    dependent->DeepCopy(property);
    dependent->IndependentComponentsOff();
    volume->SetProperty(dependent);
    filter->SetVolumeProperty(dependent);
    // The mapper against the filter on `data` with each table kernel; Pre
    // has no tables for dependent components and draws with Linear.
    auto matchFilter = [&](const std::string& label, vtkUnstructuredGrid* data) {
      mapper->SetInputData(data);
      filter->SetInputData(data);
      for (const char* name : { "Linear", "PartialPre", "Pre" })
      {
        mapper->SetRayIntegrator(Make(name));
        window->Render();
        filter->SetRayIntegrator(Make(name));
        filter->Update();
        const Error e = Compare(Pixels(mapper->GetFloatImage()), Pixels(filter->GetOutput()));
        std::cout << label << " " << name << ": max " << e.Max << ", RMS " << e.Rms << ", "
                  << e.Outliers << " pixels above " << OutlierLevel << ", kernel "
                  << mapper->GetKernel() << ", " << mapper->GetNumberOfSlabs() << " slabs\n";
        Check(within(e) && e.Rms > 0.0, label + " " + name + " matches the filter");
      }
      Check(mapper->GetKernel() == vtkPiecewiseProjectedTetrahedraMapper::KERNEL_LINEAR,
        label + ": Pre is drawn with the Linear kernel (no tables there)");
    };
    matchFilter("dependent RGBA", rgba);

    // Two dependent components: colour from the first through the colour
    // function, opacity from the second through the opacity function. The
    // colour's field is not the opacity's (its iso-planes cross the
    // opacity's in every cell), so the slabs are cut by both families of
    // iso-planes.
    vtkNew<vtkUnstructuredGrid> la;
    la->DeepCopy(source->GetOutput());
    double range[2];
    scalar->GetRange(range);
    vtkNew<vtkFloatArray> twoFields;
    twoFields->SetName("LA");
    twoFields->SetNumberOfComponents(2);
    twoFields->SetNumberOfTuples(la->GetNumberOfPoints());
    for (vtkIdType i = 0; i < la->GetNumberOfPoints(); ++i)
    {
      double x[3];
      la->GetPoint(i, x);
      const double u = 0.5 + 0.35 * x[0] - 0.25 * x[1] + 0.3 * x[2] * x[2];
      twoFields->SetTuple2(i, range[0] + (range[1] - range[0]) * u, scalar->GetTuple1(i));
    }
    la->GetPointData()->SetScalars(twoFields);
    matchFilter("dependent LA", la);
    // The order of slabs cut by two families of planes, in the other views.
    mapper->SetRayIntegrator(Make("Linear"));
    filter->SetRayIntegrator(Make("Linear"));
    for (int view = 1; view < 3; ++view)
    {
      view == 1 ? outside(true) : inside();
      window->Render();
      filter->Update();
      const Error e = Compare(Pixels(mapper->GetFloatImage()), Pixels(filter->GetOutput()));
      std::cout << "dependent LA Linear, " << views[view] << ": max " << e.Max << ", RMS " << e.Rms
                << ", " << e.Outliers << " pixels above " << OutlierLevel << "\n";
      Check(within(e) && e.Rms > 0.0, std::string("dependent LA matches the filter, ") + views[view]);
    }
    outside(false);
    // Both components the one scalar: the colour's and the opacity's
    // breakpoints together are the one-component model's, so the slabs and
    // the image must be those of one component (the colour then comes from
    // per-vertex colour fields instead of the interval's expression).
    for (vtkIdType i = 0; i < la->GetNumberOfPoints(); ++i)
    {
      twoFields->SetTuple2(i, scalar->GetTuple1(i), scalar->GetTuple1(i));
    }
    twoFields->Modified();
    mapper->SetRayIntegrator(Make("Linear"));
    window->Render();
    const std::vector<float> twoImage = Pixels(mapper->GetFloatImage());
    const vtkIdType twoSlabs = mapper->GetNumberOfSlabs();
    volume->SetProperty(property);
    mapper->SetInputConnection(source->GetOutputPort());
    mapper->SetSlabModeToCut(); // as two components always are
    window->Render();
    const std::vector<float> cutImage = Pixels(mapper->GetFloatImage());
    const Error e = Compare(twoImage, cutImage);
    std::cout << "dependent LA, both components the scalar: " << twoSlabs << " slabs (one component: "
              << mapper->GetNumberOfSlabs() << "), image max " << e.Max << ", RMS " << e.Rms
              << " against one component\n";
    Check(twoSlabs == mapper->GetNumberOfSlabs() && e.Max < 1e-5,
      "two dependent components that are one scalar draw as one component");
    // Walking the intervals per fragment integrates the same pieces as the
    // slabs, from one slab per cell, without the slabs' seams: against the
    // filter, no pixel above the outlier level (the cut slabs have a few).
    mapper->SetSlabModeToWalk();
    window->Render();
    filter->SetVolumeProperty(property);
    filter->SetInputConnection(source->GetOutputPort());
    filter->Update();
    const Error walk = Compare(Pixels(mapper->GetFloatImage()), Pixels(filter->GetOutput()));
    const Error cut = Compare(cutImage, Pixels(filter->GetOutput()));
    std::cout << "one component walked: " << mapper->GetNumberOfSlabs() << " slabs, max " << walk.Max
              << ", RMS " << walk.Rms << ", " << walk.Outliers << " pixels above " << OutlierLevel
              << " against the filter (cut slabs: max " << cut.Max << ", " << cut.Outliers
              << " above)\n";
    Check(within(walk) && walk.Outliers == 0 && walk.Rms > 0.0,
      "the walk matches the filter without outliers");
    Check(mapper->GetLastWalked() &&
        mapper->GetNumberOfSlabs() <= static_cast<vtkIdType>(source->GetOutput()->GetNumberOfCells()),
      "the walk draws at most one slab per cell");
    mapper->SetSlabModeToAutomatic();
    Check(walk.Max < 1e-5, "the walk draws the cut slabs' image");
    volume->SetProperty(property);
    mapper->SetInputConnection(source->GetOutputPort());
    filter->SetInputConnection(source->GetOutputPort());
    filter->SetVolumeProperty(property);
  }

  // MPVO against the cell-centre order on an irregular convex mesh (the
  // Delaunay tetrahedralisation of random points, where neighbouring cells
  // differ in size and the centroid order is wrong for some pairs).
  vtkNew<vtkPoints> points;
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(7);
  for (int i = 0; i < 8; ++i)
  {
    points->InsertNextPoint(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  }
  for (int i = 0; i < 1500; ++i)
  {
    double p[3];
    for (double& x : p)
    {
      x = random->GetNextRangeValue(-1.0, 1.0);
    }
    points->InsertNextPoint(p);
  }
  vtkNew<vtkFloatArray> field;
  field->SetName("Field");
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    field->InsertNextValue(static_cast<float>(vtkPiecewiseSceneSource::Field(p[0], p[1], p[2])));
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  cloud->GetPointData()->SetScalars(field);
  vtkNew<vtkDelaunay3D> delaunay;
  delaunay->SetInputData(cloud);
  delaunay->Update();
  // MPVO and the cell-centre order on `mesh` against the exact image.
  struct OrderErrors
  {
    Error Mpvo, Centroid;
    vtkIdType Forced, Drawn;
  };
  auto orders = [&](vtkAlgorithmOutput* mesh) {
    mapper->SetInputConnection(mesh);
    filter->SetInputConnection(mesh);
    outside(false);
    mapper->SetRayIntegrator(Make("Linear"));
    window->Render();
    filter->SetRayIntegrator(Make("Linear"));
    filter->Update();
    const std::vector<float> exact = Pixels(filter->GetOutput());
    OrderErrors r;
    r.Mpvo = Compare(Pixels(mapper->GetFloatImage()), exact);
    r.Forced = mapper->GetNumberOfForcedCells();
    r.Drawn = mapper->GetNumberOfTetrahedra();
    mapper->SetVisibilitySortToCentroid();
    window->Render();
    r.Centroid = Compare(Pixels(mapper->GetFloatImage()), exact);
    mapper->SetVisibilitySortToMPVO();
    return r;
  };
  const OrderErrors d = orders(delaunay->GetOutputPort());
  std::cout << "Delaunay mesh (" << d.Drawn << " cells, " << d.Forced
            << " forced): MPVO max " << d.Mpvo.Max << " RMS " << d.Mpvo.Rms << " ("
            << d.Mpvo.Outliers << " pixels above 1e-4); cell-centre sort max " << d.Centroid.Max
            << " RMS " << d.Centroid.Rms << "\n";
  Check(d.Drawn > 5000 && d.Forced == 0, "MPVO: acyclic on the Delaunay mesh, no fallback");
  Check(within(d.Mpvo), "MPVO order exact on the convex Delaunay mesh (the float tolerance)");
  Check(d.Centroid.Rms > 10.0 * d.Mpvo.Rms && d.Centroid.Max > 5.0 * d.Mpvo.Max,
    "the cell-centre order is measurably wrong there");

  // A non-convex mesh: the generated one with a spherical bite out of an
  // edge, so rays leave the mesh and re-enter it. MPVO is not exact there in
  // general (no MPVONC: the boundary faces impose nothing); on this mesh it
  // is, and the cell-centre order is not.
  vtkNew<vtkSphere> bite;
  bite->SetCenter(1.0, 1.0, 0.0);
  bite->SetRadius(1.2);
  vtkNew<vtkClipDataSet> bitten;
  bitten->SetInputConnection(source->GetOutputPort());
  bitten->SetClipFunction(bite);
  vtkNew<vtkDataSetTriangleFilter> concave;
  concave->SetInputConnection(bitten->GetOutputPort());
  const OrderErrors n = orders(concave->GetOutputPort());
  std::cout << "non-convex mesh (" << n.Drawn << " cells, " << n.Forced
            << " forced): MPVO max " << n.Mpvo.Max << " RMS " << n.Mpvo.Rms << " ("
            << n.Mpvo.Outliers << " pixels above 1e-4); cell-centre sort max " << n.Centroid.Max
            << " RMS " << n.Centroid.Rms << " (" << n.Centroid.Outliers << " pixels above 1e-4)\n";
  Check(within(n.Mpvo), "MPVO matches the filter on the bitten mesh");
  Check(n.Centroid.Rms > 10.0 * n.Mpvo.Rms && n.Centroid.Max > 5.0 * n.Mpvo.Max,
    "the cell-centre order is measurably wrong on the bitten mesh");

  // A visibility cycle: three tetrahedra around one edge, each sharing a
  // face with the other two, placed so that they overlap (an invalid mesh;
  // the points and the eye were found by a random search). No cell is
  // ready, MPVO emits the farthest one (its fallback) and draws all three.
  {
    const double corners[5][3] = { { 0.4414, 0.7133, -0.1995 }, { 0.4672, 0.9205, -0.0652 },
      { -0.5408, -0.5304, 0.4354 }, { 0.3507, 0.9174, 0.7078 }, { -0.5158, -0.6208, -0.4828 } };
    vtkNew<vtkUnstructuredGrid> ring;
    vtkNew<vtkPoints> ringPoints;
    vtkNew<vtkFloatArray> ringScalars;
    for (int i = 0; i < 5; ++i)
    {
      ringPoints->InsertNextPoint(corners[i]);
      ringScalars->InsertNextValue(static_cast<float>(-0.4 + 0.2 * i));
    }
    ring->SetPoints(ringPoints);
    ring->GetPointData()->SetScalars(ringScalars);
    const vtkIdType tets[3][4] = { { 0, 1, 2, 3 }, { 1, 2, 3, 4 }, { 0, 2, 3, 4 } };
    for (const auto& t : tets)
    {
      ring->InsertNextCell(VTK_TETRA, 4, t);
    }
    mapper->SetInputData(ring);
    camera->SetParallelProjection(false);
    camera->SetPosition(2.9208, -1.4927, -0.6136);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    camera->SetViewAngle(30);
    renderer->ResetCameraClippingRange();
    window->Render();
    const std::vector<float> image = Pixels(mapper->GetFloatImage());
    float peak = 0.0f;
    for (size_t i = 3; i < image.size(); i += 4)
    {
      peak = std::max(peak, image[i]);
    }
    std::cout << "visibility cycle: " << mapper->GetNumberOfForcedCells() << " forced of "
              << mapper->GetNumberOfTetrahedra() << " cells, peak alpha " << peak << "\n";
    Check(mapper->GetNumberOfForcedCells() >= 1 && mapper->GetNumberOfTetrahedra() == 3 &&
        peak > 0.0f,
      "a visibility cycle falls back to the farthest cell and draws every cell");
  }

  return PiecewiseTest::Result();
}
