// vtkPiecewiseAdaptiveIntegrator keeps every pixel within its tolerance of
// the reference (Documentation/adaptive.md derives the budget), on the
// generated scene with its default transfer function and with a densely
// noded one (where the simplified model must drop breakpoints), for several
// tolerances; and on post.vtk when the real data is present.
#include "PiecewiseScene.h"
#include "PiecewiseTestUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPiecewiseReferenceIntegrator.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

using PiecewiseTest::Check;

namespace
{
std::vector<float> Render(vtkDataSet* data, vtkVolumeProperty* property, vtkCamera* camera,
  vtkUnstructuredGridVolumeRayIntegrator* integrator)
{
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetInputData(data);
  filter->SetVolumeProperty(property);
  filter->SetCamera(camera);
  filter->SetImageSize(64, 64);
  filter->SetRayIntegrator(integrator);
  filter->Update();
  vtkFloatArray* rgba =
    vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("RGBA"));
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
}

void CheckScene(const char* name, vtkDataSet* data, vtkVolumeProperty* property, vtkCamera* camera,
  int* fewerBreakpoints)
{
  vtkNew<vtkPiecewiseReferenceIntegrator> reference;
  const std::vector<float> ref = Render(data, property, camera, reference);
  for (double tol : { 1.0 / 64, 1.0 / 256, 1.0 / 1024, 1.0 / 4096 })
  {
    vtkNew<vtkPiecewiseAdaptiveIntegrator> adaptive;
    adaptive->SetTolerance(tol);
    const std::vector<float> img = Render(data, property, camera, adaptive);
    double worst = 0.0;
    for (size_t i = 0; i < img.size(); ++i)
    {
      worst = std::max(worst, std::abs(double(img[i]) - ref[i]));
    }
    std::cout << name << ": tolerance " << tol << " max pixel error " << worst << " ("
              << adaptive->GetNumberOfSimplifiedBreakpoints() << " of "
              << adaptive->GetTransferFunctionModel(0)->GetNumberOfBreakpoints()
              << " breakpoints)\n";
    Check(worst <= tol, std::string(name) + ": within tolerance " + std::to_string(tol));
    if (adaptive->GetNumberOfSimplifiedBreakpoints() <
      adaptive->GetTransferFunctionModel(0)->GetNumberOfBreakpoints())
    {
      ++*fewerBreakpoints;
    }
  }
}
} // namespace

int TestPiecewiseAdaptiveIntegrator(int argc, char* argv[])
{
  vtkNew<vtkPiecewiseSceneSource> scene;
  scene->SetResolution(10);
  scene->Update();
  vtkNew<vtkCamera> camera;
  camera->SetPosition(3, 2, 4);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewAngle(30);

  int fewer = 0;
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);
  CheckScene("generated scene", scene->GetOutput(), property, camera, &fewer);

  // A densely noded, smooth transfer function (a preset sampled from smooth
  // curves): most nodes are redundant at loose tolerances.
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  for (int i = 0; i <= 64; ++i)
  {
    const double s = i / 64.0;
    color->AddRGBPoint(s, 0.5 + 0.5 * std::sin(3 * s), 0.5 + 0.4 * std::cos(5 * s), s);
    opacity->AddPoint(s, 0.2 + 0.5 * s + 0.001 * std::sin(20 * s));
  }
  vtkNew<vtkVolumeProperty> dense;
  dense->SetColor(color);
  dense->SetScalarOpacity(opacity);
  dense->SetScalarOpacityUnitDistance(0.3);
  fewer = 0;
  CheckScene("dense transfer function", scene->GetOutput(), dense, camera, &fewer);
  Check(fewer >= 1, "loose tolerances simplify a densely noded transfer function");

  // The real scene, when present.
  const std::string dir = PiecewiseTest::DataDirectory(argc, argv);
  const std::string post = dir + "/post.vtk";
  if (!dir.empty() && std::ifstream(post).good())
  {
    PiecewiseScene::Scene real;
    std::string error;
    vtkNew<vtkVolumeProperty> p;
    vtkNew<vtkCamera> c;
    const bool loaded = PiecewiseScene::Load(post, "Pressure", nullptr, real, error) &&
      PiecewiseScene::DefaultView(real, p, c);
    Check(loaded, "post.vtk loads: " + error);
    vtkDataSet* data = real.Data;
    int unused = 0;
    if (loaded)
    {
      CheckScene("post.vtk", data, p, c, &unused);
    }
  }
  else
  {
    std::cout << "post.vtk not found in '" << dir << "': the real-scene part is skipped\n";
  }
  return PiecewiseTest::Result();
}
