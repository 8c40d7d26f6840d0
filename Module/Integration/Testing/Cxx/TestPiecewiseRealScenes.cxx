// Whole images of real scenes (Testing/Data, or $PIECEWISE_DATA_DIR:
// post.vtk "Pressure", disk_out_ref.ex2 "Temp", office.binary.vtk "scalars")
// through vtkPiecewiseRayCastImageFilter, with transfer functions whose
// opacity nodes do not line up with the colour nodes and that have a narrow
// opacity spike (vtkPiecewiseSceneSource::ConfigureProperty). Against the
// reference integrator (relative RMS = RMS error / RMS of the reference):
//   linear <= 1e-5, partial pre-integration <= 1e-4, pre-integration <= 1e-3,
// and no NaN or negative pixel. VTK's four built-ins on the same segments are
// printed, not asserted. Fails when the data (Testing/Data) is absent.
#include "PiecewiseScene.h"
#include "PiecewiseTestSupport.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewisePartialPreIntegrator.h"
#include "vtkPiecewisePreIntegrator.h"
#include "vtkPiecewiseReferenceIntegrator.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridHomogeneousRayIntegrator.h"
#include "vtkUnstructuredGridLinearRayIntegrator.h"
#include "vtkUnstructuredGridPartialPreIntegration.h"
#include "vtkUnstructuredGridPreIntegration.h"
#include "vtkVolumeProperty.h"
#include "vtkPiecewiseRayCastImageFilter.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
} // namespace

int TestPiecewiseRealScenes(int argc, char* argv[])
{
  const std::string dir = PiecewiseTest::DataDirectory(argc, argv);
  struct Case
  {
    const char* File;
    const char* Array;
  };
  const Case cases[] = { { "post.vtk", "Pressure" }, { "disk_out_ref.ex2", "Temp" },
    { "office.binary.vtk", "scalars" } };
  const int size = 96;
  for (const Case& c : cases)
  {
    const std::string path = dir + "/" + c.File;
    if (dir.empty() || !std::ifstream(path).good())
    {
      PiecewiseTest::Fail() << c.File << " not found in '" << dir << "' (Testing/Data)";
      continue;
    }
    PiecewiseScene::Scene scene;
    std::string error;
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkCamera> camera;
    if (!PiecewiseScene::Load(path, c.Array, nullptr, scene, error) ||
      !PiecewiseScene::DefaultView(scene, property, camera))
    {
      PiecewiseTest::Fail() << c.File << ": " << error;
      continue;
    }
    vtkDataSet* data = scene.Data;

    vtkNew<vtkPiecewiseReferenceIntegrator> reference;
    const std::vector<float> ref =
      PiecewiseTest::FloatImage(data, property, camera, reference, size);
    double norm = 0.0;
    for (float v : ref)
    {
      norm += double(v) * v;
    }
    norm = std::sqrt(norm / std::max<size_t>(ref.size(), 1));
    if (ref.empty() || !(norm > 1e-4))
    {
      PiecewiseTest::Fail() << c.File << ": the reference image is empty";
      continue;
    }
    struct Row
    {
      const char* Name;
      vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> Integrator;
      double Bound; // < 0: report only
    };
    const Row rows[] = {
      { "PiecewiseLinear", vtkSmartPointer<vtkPiecewiseLinearIntegrator>::New(), 1e-5 },
      { "PiecewisePartialPre", vtkSmartPointer<vtkPiecewisePartialPreIntegrator>::New(), 1e-4 },
      { "PiecewisePre", vtkSmartPointer<vtkPiecewisePreIntegrator>::New(), 1e-3 },
      { "VTKHomogeneous", vtkSmartPointer<vtkUnstructuredGridHomogeneousRayIntegrator>::New(),
        -1 },
      { "VTKLinear", vtkSmartPointer<vtkUnstructuredGridLinearRayIntegrator>::New(), -1 },
      { "VTKPartialPreIntegration",
        vtkSmartPointer<vtkUnstructuredGridPartialPreIntegration>::New(), -1 },
      { "VTKPreIntegration", vtkSmartPointer<vtkUnstructuredGridPreIntegration>::New(), -1 },
    };
    std::cout << c.File << " (" << c.Array << ", " << data->GetNumberOfCells() << " cells, "
              << size << "x" << size << "): relative RMS error against the reference\n";
    for (const Row& row : rows)
    {
      const std::vector<float> img =
        PiecewiseTest::FloatImage(data, property, camera, row.Integrator, size);
      double sum = 0.0;
      bool sane = img.size() == ref.size();
      for (size_t i = 0; sane && i < img.size(); ++i)
      {
        sane = std::isfinite(img[i]) && img[i] >= 0.0f;
        const double d = double(img[i]) - ref[i];
        sum += d * d;
      }
      const double rel = sane ? std::sqrt(sum / img.size()) / norm : HUGE_VAL;
      std::cout << "  " << std::left << std::setw(26) << row.Name << std::scientific
                << std::setprecision(2) << rel << (row.Bound > 0 ? "" : "   (reported)")
                << std::defaultfloat << (sane ? "" : "   NaN or negative pixels") << "\n";
      if (row.Bound > 0 && !(rel <= row.Bound))
      {
        PiecewiseTest::Fail() << c.File << ": " << row.Name << " relative RMS " << rel
                  << " above " << row.Bound;
      }
    }
  }
  return PiecewiseTest::Result();
}
