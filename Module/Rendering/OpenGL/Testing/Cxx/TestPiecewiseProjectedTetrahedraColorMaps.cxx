// vtkPiecewiseProjectedTetrahedraMapper with the colour maps people use
// (Module/Tools/PiecewiseColorMaps.h) on the real meshes post.vtk and
// disk_out_ref.ex2: its float image against vtkPiecewiseRayCastImageFilter's
// with the same integrator. The slabs simplify the integrator's model within
// SlabTolerance, which bounds the difference by SlabTolerance (plus float
// rounding and the rare edge-on pixel of Documentation/projected-tetrahedra.md),
// so every map must give at most 0.1 % of the pixels off by more than 1e-3
// (the default SlabTolerance is half of that) and 99 % of them within
// SlabTolerance. The slab count stays bounded for ParaView's default
// (its 256 steps): at most one slab per cell and model interval the cell's
// range meets, and at most 257 breakpoints. Hexahedral and mixed meshes
// (disk_out_ref.ex2 as read, and half of it tetrahedralised) match the
// filter as well: the mapper splits every 3-D cell as the filter does.
#include "PiecewiseColorMaps.h"
#include "PiecewiseScene.h"
#include "PiecewiseTestSupport.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewisePartialPreIntegrator.h"
#include "vtkPiecewiseProjectedTetrahedraMapper.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkAppendFilter.h"
#include "vtkExtractCells.h"
#include "vtkIdList.h"
#include "vtkSmartPointer.h"
#include "vtkPiecewiseRayIntegrator.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using PiecewiseTest::Check;
constexpr int Size = 160;

/// Slabs the model allows at most: per cell, the intervals of `model`
/// that its scalar range meets.
vtkIdType SlabBound(vtkUnstructuredGrid* grid, const vtkPiecewiseTransferFunction& model)
{
  vtkDataArray* s = grid->GetPointData()->GetScalars();
  vtkIdType bound = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    grid->GetCellPoints(c, n, ids);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (vtkIdType k = 0; k < n; ++k)
    {
      lo = std::min(lo, s->GetTuple1(ids[k]));
      hi = std::max(hi, s->GetTuple1(ids[k]));
    }
    int inside = 0;
    for (int j = 0; j < model.GetNumberOfBreakpoints(); ++j)
    {
      inside += model.GetBreakpoint(j) > lo && model.GetBreakpoint(j) < hi;
    }
    bound += 1 + inside;
  }
  return bound;
}

/// Draw `grid` with `mapper` (and `integrator`) and with the float filter
/// (a fresh integrator of the same class) and check the images match; one
/// row of the table.
void Match(vtkRenderWindow* window, vtkRenderer* renderer, vtkUnstructuredGrid* grid,
  vtkVolumeProperty* property, vtkCamera* camera, vtkPiecewiseProjectedTetrahedraMapper* mapper,
  vtkPiecewiseRayIntegrator* integrator, const std::string& what, const std::string& map)
{
  mapper->SetInputData(grid);
  mapper->SetRayIntegrator(integrator);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  renderer->SetActiveCamera(camera);
  renderer->ResetCameraClippingRange();
  window->Render();
  vtkImageData* image = mapper->GetFloatImage();
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetInputData(grid);
  filter->SetVolumeProperty(property);
  filter->SetCamera(camera);
  filter->SetImageSize(Size, Size);
  vtkSmartPointer<vtkPiecewiseRayIntegrator> exact;
  exact.TakeReference(vtkPiecewiseRayIntegrator::SafeDownCast(integrator->NewInstance()));
  filter->SetRayIntegrator(exact);
  filter->Update();
  auto* a = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  auto* b = vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("RGBA"));
  if (!Check(a && b && a->GetNumberOfValues() == b->GetNumberOfValues() &&
        a->GetNumberOfValues() == 4 * Size * Size,
        what + ": both images drawn"))
  {
    return;
  }
  double sum = 0.0, alpha = 0.0;
  int off = 0;
  std::vector<double> pixel(Size * Size);
  for (vtkIdType p = 0; p < Size * Size; ++p)
  {
    double d = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      const double e = std::abs(double(a->GetValue(4 * p + c)) - b->GetValue(4 * p + c));
      d = std::max(d, e);
      sum += e * e;
    }
    alpha = std::max(alpha, double(b->GetValue(4 * p + 3)));
    pixel[p] = d;
    off += d > 1e-3;
  }
  const double rms = std::sqrt(sum / (4.0 * Size * Size));
  std::sort(pixel.begin(), pixel.end());
  const double worst = pixel.back(), p99 = pixel[pixel.size() * 99 / 100];
  std::cout << "| " << what << " | " << mapper->GetNumberOfTetrahedra() << " | "
            << mapper->GetNumberOfSlabBreakpoints() << " | " << mapper->GetNumberOfSlabs() << " | "
            << std::setprecision(2) << worst << " | " << p99 << " | " << rms << " | " << off
            << " |\n";
  Check(alpha > 0.05, what + ": the volume is visible");
  Check(off <= Size * Size / 1000,
    what + ": " + std::to_string(off) + " pixels off by more than 1e-3");
  Check(p99 <= mapper->GetSlabTolerance(),
    what + ": 99 % of the pixels within " + std::to_string(p99) + ", above SlabTolerance");
  (void)map;
}
} // namespace

int TestPiecewiseProjectedTetrahedraColorMaps(int argc, char* argv[])
{
  const std::string dir = PiecewiseTest::DataDirectory(argc, argv);
  const std::pair<const char*, const char*> files[] = { { "post.vtk", "Pressure" },
    { "disk_out_ref.ex2", "Temp" } };
  const char* maps[] = { "paraview", "cool-to-warm", "viridis", "cividis", "turbo", "vedo",
    "blue-orange", "rainbow-hsv", "spectrum-step" };
  vtkNew<vtkRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);
  std::cout << "| scene / map | tetrahedra | slab breakpoints | slabs | max | 99 % | RMS | "
               "pixels > 1e-3 |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& file : files)
  {
    PiecewiseScene::Scene scene;
    std::string error;
    vtkNew<vtkVolumeProperty> defaults;
    vtkNew<vtkCamera> camera;
    if (!Check(PiecewiseScene::Load(dir + "/" + file.first, file.second, nullptr, scene, error) &&
          PiecewiseScene::DefaultView(scene, defaults, camera),
          std::string(file.first) + ": " + error))
    {
      continue;
    }
    vtkNew<vtkDataSetTriangleFilter> tetra;
    tetra->SetInputData(scene.Data);
    tetra->Update();
    vtkUnstructuredGrid* grid = tetra->GetOutput();
    renderer->SetActiveCamera(camera);
    for (const char* map : maps)
    {
      // disk_out_ref (44 832 tetrahedra, a million slabs for ParaView's
      // default) with the maps that differ most, to keep the test short.
      const std::string name = map;
      if (std::string(file.first) != "post.vtk" && name != "paraview" && name != "viridis" &&
        name != "turbo" && name != "vedo")
      {
        continue;
      }
      vtkNew<vtkVolumeProperty> property;
      property->DeepCopy(defaults);
      Check(PiecewiseColorMaps::Apply(map, scene.Range[0], scene.Range[1], property, error),
        std::string(map) + ": " + error);
      vtkNew<vtkPiecewiseProjectedTetrahedraMapper> mapper;
      vtkNew<vtkPiecewiseLinearIntegrator> integrator;
      const std::string what = std::string(file.first) + " / " + map;
      Match(window, renderer, grid, property, camera, mapper, integrator, what, map);
      if (std::string(map) == "paraview")
      {
        const vtkPiecewiseTransferFunction* model = integrator->GetTransferFunctionModel(0);
        Check(model && model->GetNumberOfBreakpoints() <= 257 &&
            mapper->GetNumberOfSlabBreakpoints() <= model->GetNumberOfBreakpoints(),
          what + ": ParaView's default is at most its 256 steps");
        const vtkIdType bound = model ? SlabBound(grid, *model) : 0;
        Check(mapper->GetNumberOfSlabs() <= bound,
          what + ": " + std::to_string(mapper->GetNumberOfSlabs()) +
            " slabs, more than the model's intervals in the cells' ranges (" +
            std::to_string(bound) + ")");
      }
    }
    if (std::string(file.first) != "disk_out_ref.ex2")
    {
      continue;
    }
    // Hexahedra as they are, and a mixed mesh (the first half of the cells
    // hexahedra, the rest tetrahedralised beforehand): the mapper splits
    // them as the filter does, so the images match as for tetrahedra.
    vtkUnstructuredGrid* hexahedra = vtkUnstructuredGrid::SafeDownCast(scene.Data);
    if (!Check(hexahedra && hexahedra->GetCellType(0) == VTK_HEXAHEDRON,
          "disk_out_ref.ex2 is read as hexahedra"))
    {
      continue;
    }
    vtkNew<vtkIdList> first, second;
    const vtkIdType n = hexahedra->GetNumberOfCells();
    for (vtkIdType c = 0; c < n; ++c)
    {
      (c < n / 2 ? first : second)->InsertNextId(c);
    }
    vtkNew<vtkExtractCells> keep, split;
    keep->SetInputData(hexahedra);
    keep->SetCellList(first);
    split->SetInputData(hexahedra);
    split->SetCellList(second);
    vtkNew<vtkDataSetTriangleFilter> splitTetra;
    splitTetra->SetInputConnection(split->GetOutputPort());
    vtkNew<vtkAppendFilter> mixed;
    mixed->AddInputConnection(keep->GetOutputPort());
    mixed->AddInputConnection(splitTetra->GetOutputPort());
    mixed->MergePointsOn();
    mixed->Update();
    for (vtkUnstructuredGrid* mesh : { hexahedra, mixed->GetOutput() })
    {
      const std::string what = std::string(file.first) +
        (mesh == hexahedra ? " hexahedra" : " mixed hexahedra + tetrahedra") + " / default";
      vtkNew<vtkPiecewiseProjectedTetrahedraMapper> mapper;
      vtkNew<vtkPiecewisePartialPreIntegrator> integrator;
      Match(window, renderer, mesh, defaults, camera, mapper, integrator, what, "default");
      Check(mapper->GetNumberOfTetrahedra() > mesh->GetNumberOfCells(),
        what + ": every cell drawn as tetrahedra (" +
          std::to_string(mapper->GetNumberOfTetrahedra()) + " of " +
          std::to_string(mesh->GetNumberOfCells()) + " cells)");
    }
  }
  return PiecewiseTest::Result();
}
