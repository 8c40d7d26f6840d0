// vtkPiecewiseRayCastFunction inside VTK's vtkUnstructuredGridVolumeRayCastMapper
// with vtkPiecewiseLinearIntegrator:
//   1. baseline image of the generated scene;
//   2. watertightness: a tetrahedralised grid with a constant field seen along
//      an axis, rays exactly through grid lines, edges and vertices: no line;
//   3. agreement of the mapper's 8-bit image with vtkPiecewiseRayCastImageFilter
//      (point scalars, and cell scalars the mapper looks up by cell);
//   4. hexahedra: split once per input change, not per render, silently;
//   5. intermixed opaque geometry: an actor in front hides the volume, one
//      cutting through it ends the rays at its depth.
// VTK's Bunyk function on the same setups is printed, never asserted.
// With --benchmark [--data-dir DIR]: ms per frame (median of 5 after a
// warm-up) of both functions on the generated scene and on DIR/post.vtk, and
// their mean 8-bit difference to the float filter.
#include "PiecewiseConstantScene.h"
#include "PiecewiseScene.h"
#include "PiecewiseTestSupport.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkCellArray.h"
#include "vtkDataSetReader.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseRayCastFunction.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridBunykRayCastFunction.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkPiecewiseRayCastImageFilter.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using PiecewiseTest::Check;
using EventCounter = PiecewiseTest::EventCounter;

using PiecewiseTest::Num;

// White emission, constant opacity Tau per unit distance on the generated
// cube with a constant field: alpha = 1 - exp(-Tau * chord).
constexpr double Tau = PiecewiseScene::ConstantTau;

// The generated scene at a resolution, with the property it is meant for.
struct GeneratedScene
{
  vtkNew<vtkPiecewiseSceneSource> Source;
  vtkNew<vtkVolumeProperty> Property;
  vtkDataSet* Data;
  explicit GeneratedScene(int resolution, bool cellScalars = false)
  {
    this->Source->SetResolution(resolution);
    this->Source->SetCellScalars(cellScalars);
    this->Source->Update();
    this->Data = this->Source->GetOutput();
    vtkPiecewiseSceneSource::ConfigureProperty(this->Property);
  }
};

// The view of tests 1 and 3 (the baseline images' view).
using PiecewiseTest::BaselineView;

// One window (one X connection, one context) for every render of the test.
vtkRenderWindow* SharedWindow()
{
  static vtkSmartPointer<vtkRenderWindow> window;
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetMultiSamples(0);
  }
  return window;
}

// A mapper + volume + renderer around a dataset, in the shared window.
struct Scene
{
  vtkNew<vtkUnstructuredGridVolumeRayCastMapper> Mapper;
  vtkNew<vtkPiecewiseLinearIntegrator> Integrator;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkRenderWindow* Window = SharedWindow();
  vtkNew<EventCounter> Events;

  Scene(vtkDataSet* data, vtkVolumeProperty* property, int w, int h)
  {
    this->Mapper->SetInputData(data);
    this->Mapper->SetRayIntegrator(this->Integrator);
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->SetImageSampleDistance(1.0f);
    this->Events->Watch(this->Mapper);
    // (VTK's Bunyk function hands NaN scalars over on some rays: the
    // integrator warns; counted, asserted only for the Piecewise function.)
    this->Events->Watch(this->Integrator);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0, 0, 0);
    this->Window->SetSize(w, h);
    this->Window->AddRenderer(this->Renderer);
  }
  // The generated scene through `f`, n x n, in the baseline images' view.
  Scene(GeneratedScene& generated, int n, vtkUnstructuredGridVolumeRayCastFunction* f)
    : Scene(generated.Data, generated.Property, n, n)
  {
    this->Use(f);
    BaselineView(this->Renderer);
  }
  ~Scene() { this->Window->RemoveRenderer(this->Renderer); }
  Scene(const Scene&) = delete;
  void operator=(const Scene&) = delete;
  void Use(vtkUnstructuredGridVolumeRayCastFunction* f)
  {
    this->Events->Watch(f);
    this->Mapper->SetRayCastFunction(f);
  }
  vtkCamera* Camera() { return this->Renderer->GetActiveCamera(); }
  // Render and read the window: RGBA floats, row 0 at the bottom.
  std::vector<float> Render()
  {
    this->Mapper->Modified();
    this->Window->Render();
    const int* size = this->Window->GetSize();
    vtkNew<vtkFloatArray> rgba;
    this->Window->GetRGBAPixelData(0, 0, size[0] - 1, size[1] - 1, 1, rgba);
    return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * rgba->GetNumberOfTuples());
  }
};

// VTK's Bunyk function, or Piecewise's.
vtkSmartPointer<vtkUnstructuredGridVolumeRayCastFunction> NewFunction(bool bunyk)
{
  if (bunyk)
  {
    return vtkSmartPointer<vtkUnstructuredGridBunykRayCastFunction>::New();
  }
  return vtkSmartPointer<vtkPiecewiseRayCastFunction>::New();
}

// The constant-opacity cube at resolution 4 (grid lines every 0.5).
struct ConstantCube
{
  vtkSmartPointer<vtkUnstructuredGrid> Data = PiecewiseScene::ConstantScene(4);
  vtkNew<vtkVolumeProperty> Property;
  ConstantCube() { PiecewiseScene::ConstantProperty(this->Property); }
};

// The float filter's image (its default integrator, Piecewise's Linear) for
// the same data, property and camera, n x n.
std::vector<float> FilterImage(vtkDataSet* data, vtkVolumeProperty* property, vtkCamera* camera,
  int n)
{
  return PiecewiseTest::FloatImage(data, property, camera, nullptr, n);
}

// Mean absolute difference of the RGB channels (premultiplied, over black),
// the float image clamped to [0, 1].
double MeanRGBDifference(const std::vector<float>& window, const std::vector<float>& reference)
{
  if (window.size() != reference.size() || window.empty())
  {
    return HUGE_VAL;
  }
  double sum = 0.0;
  for (size_t k = 0; k < window.size(); k += 4)
  {
    for (int c = 0; c < 3; ++c)
    {
      sum += std::abs(window[k + c] - std::min(1.0f, std::max(0.0f, reference[k + c])));
    }
  }
  return sum / (3.0 * window.size() / 4);
}

//------------------------------------------------------------------------------
// 1. Baseline image of the generated scene.
int TestBaseline(int argc, char* argv[])
{
  GeneratedScene generated(10);
  vtkNew<vtkPiecewiseRayCastFunction> function;
  Scene scene(generated, 200, function);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(scene.Window);
  scene.Window->Render();
  const int result = vtkRegressionTestImageThreshold(scene.Window, 0.05);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  Check(result != vtkRegressionTester::FAILED, "baseline image of the generated scene");
  Check(scene.Events->Count == 0, "no error or warning rendering the scene");
  return result;
}

//------------------------------------------------------------------------------
// 2. Rays through grid lines: every interior pixel shows the chord 2.
void TestWatertight()
{
  ConstantCube cube; // grid lines every 0.5
  // 161 pixels, parallel scale 1.25: the mapper's pixel k is cast at
  // (k - 80) / 64 exactly, on a grid line every 32 pixels.
  const int n = 161;
  const double alpha = 1.0 - std::exp(-Tau * 2.0);
  const double expected = std::floor(alpha * 255.0) / 255.0; // the mapper truncates
  struct Axis
  {
    double pos[3], up[3];
  };
  const Axis axes[] = { { { 0, 0, 5 }, { 0, 1, 0 } }, { { 5, 0, 0 }, { 0, 0, 1 } } };
  for (int bunyk = 0; bunyk < 2; ++bunyk)
  {
    Scene scene(cube.Data, cube.Property, n, n);
    scene.Use(NewFunction(bunyk));
    vtkCamera* camera = scene.Camera();
    camera->ParallelProjectionOn();
    camera->SetParallelScale(1.25);
    for (const Axis& a : axes)
    {
      camera->SetFocalPoint(0, 0, 0);
      camera->SetPosition(a.pos);
      camera->SetViewUp(a.up);
      scene.Renderer->ResetCameraClippingRange();
      const std::vector<float> img = scene.Render();
      double worst = 0.0, darkest = 1.0;
      int off = 0;
      for (int j = 20; j <= 140; ++j)
      {
        for (int i = 20; i <= 140; ++i)
        {
          for (int c = 0; c < 3; ++c)
          {
            const double v = img[4 * (j * n + i) + c];
            worst = std::max(worst, std::abs(v - expected));
            darkest = std::min(darkest, v);
            off += std::abs(v - expected) > 1.01 / 255.0;
          }
        }
      }
      const std::string axis = a.pos[2] != 0 ? "z" : "x";
      if (bunyk)
      {
        std::cout << "Bunyk, rays through grid lines along " << axis << ": " << off
                  << " interior pixel values off by more than 1/255, worst "
                  << worst * 255.0 << "/255, darkest " << darkest * 255.0 << "/255 (expected "
                  << expected * 255.0 << "/255)\n";
      }
      else
      {
        std::cout << "Piecewise, rays through grid lines along " << axis << ": worst "
                  << worst * 255.0 << "/255, darkest " << darkest * 255.0 << "/255\n";
        Check(off == 0 && worst <= 1.01 / 255.0,
          "watertight along " + axis + ": every interior pixel within 1/255 of " +
            Num(expected * 255.0) + "/255, worst " + Num(worst * 255.0) + "/255");
      }
    }
    if (!bunyk)
    {
      Check(scene.Events->Count == 0, "watertight grid: no error or warning");
    }
  }
}

//------------------------------------------------------------------------------
// 3. The mapper's 8-bit image against the float filter's.
void TestAgainstFilter()
{
  GeneratedScene generated(10);
  const int n = 200;
  for (int bunyk = 0; bunyk < 2; ++bunyk)
  {
    Scene scene(generated, n, NewFunction(bunyk));
    const std::vector<float> img = scene.Render();
    const double mean =
      MeanRGBDifference(img, FilterImage(generated.Data, generated.Property, scene.Camera(), n));
    double lit = 0.0;
    for (size_t k = 0; k < img.size(); k += 4)
    {
      lit += img[k] + img[k + 1] + img[k + 2] > 0.05f;
    }
    std::cout << (bunyk ? "Bunyk" : "Piecewise") << " vs float filter, 200x200: mean |RGB| "
              << mean * 255.0 << "/255 (" << lit << " lit pixels)\n";
    if (!bunyk)
    {
      Check(lit > 1000, "the scene is visible, lit pixels " + Num(lit));
      Check(mean <= 1.0 / 255.0,
        "8-bit image within 1/255 mean of the float filter: " + Num(mean * 255.0) + "/255");
      Check(scene.Events->Count == 0, "no error or warning against the filter");
    }
  }
}

// 3a. An explicit projection matrix (ParaView's parallel compositing sets
// one, in OpenGL's [-1, 1] depth) must not move the near plane: under a
// parallel projection it used to start the rays halfway through the view.
void TestExplicitProjection()
{
  GeneratedScene generated(10);
  const int n = 160;
  for (int parallel = 0; parallel < 2; ++parallel)
  {
    vtkNew<vtkPiecewiseRayCastFunction> function;
    Scene scene(generated, n, function);
    scene.Camera()->SetParallelProjection(parallel);
    scene.Renderer->ResetCamera();
    const std::vector<float> plain = scene.Render();
    vtkNew<vtkMatrix4x4> explicitMatrix;
    explicitMatrix->DeepCopy(scene.Camera()->GetProjectionTransformMatrix(1.0, -1.0, 1.0));
    scene.Camera()->SetExplicitProjectionTransformMatrix(explicitMatrix);
    scene.Camera()->UseExplicitProjectionTransformMatrixOn();
    const std::vector<float> withExplicit = scene.Render();
    const double mean = MeanRGBDifference(withExplicit, plain);
    const std::string what = parallel ? "parallel" : "perspective";
    std::cout << "explicit projection matrix, " << what << ": mean |RGB| " << mean * 255.0
              << "/255 from the same camera without it\n";
    Check(mean <= 0.1 / 255.0,
      what + " projection: an explicit projection matrix changes nothing, mean " +
        Num(mean * 255.0) + "/255");
    Check(scene.Events->Count == 0, what + " explicit projection: no error or warning");
  }
}

// 3b. Cell scalars: the mapper looks the values up from the returned cells.
void TestCellScalars()
{
  GeneratedScene generated(6, true);
  const int n = 120;
  vtkNew<vtkPiecewiseRayCastFunction> function;
  Scene scene(generated, n, function);
  const std::vector<float> img = scene.Render();
  const double mean =
    MeanRGBDifference(img, FilterImage(generated.Data, generated.Property, scene.Camera(), n));
  std::cout << "Piecewise with cell scalars vs float filter: mean |RGB| " << mean * 255.0
            << "/255\n";
  Check(mean <= 1.0 / 255.0, "cell scalars: within 1/255 mean of the filter, " + Num(mean * 255.0));
  Check(scene.Events->Count == 0, "cell scalars: no error or warning");
}

// 3c. The cells the mapper's Piecewise integrator adds nothing for (opacity
// 0 below 0.1) are walked through, not returned: the window is the one the
// same integrator gives hidden from the function, bit for bit, with fewer
// segments; after the opacity changes, none is skipped. Point and cell
// scalars.
class CountingAdaptive : public vtkPiecewiseAdaptiveIntegrator
{
public:
  static CountingAdaptive* New();
  vtkTypeMacro(CountingAdaptive, vtkPiecewiseAdaptiveIntegrator);
  void Integrate(vtkDoubleArray* lengths, vtkDataArray* nearScalars, vtkDataArray* farScalars,
    float color[4]) override
  {
    this->Segments += lengths->GetNumberOfTuples();
    this->Superclass::Integrate(lengths, nearScalars, farScalars, color);
  }
  std::atomic<long long> Segments{ 0 };
};
vtkStandardNewMacro(CountingAdaptive);

void TestClearCells(bool cellScalars)
{
  GeneratedScene generated(8, cellScalars);
  vtkNew<vtkPiecewiseRayCastFunction> function;
  Scene scene(generated, 96, function);
  vtkNew<CountingAdaptive> adaptive;
  vtkNew<PiecewiseTest::ForwardingIntegrator> hidden;
  hidden->Inner = adaptive;
  for (int round = 0; round < 2; ++round)
  {
    if (round == 1)
    {
      generated.Property->GetScalarOpacity()->AddPoint(0.0, 0.3);
    }
    scene.Mapper->SetRayIntegrator(adaptive);
    adaptive->Segments = 0;
    const std::vector<float> skipped = scene.Render();
    const long long fewer = adaptive->Segments;
    scene.Mapper->SetRayIntegrator(hidden);
    adaptive->Segments = 0;
    const std::vector<float> all = scene.Render();
    const long long every = adaptive->Segments;
    const std::string what = std::string(cellScalars ? "cell scalars, " : "point scalars, ") +
      (round ? "opacity everywhere" : "opacity 0 below 0.1");
    std::cout << what << ": " << fewer << " of " << every << " segments handed over\n";
    Check(!all.empty() && all.size() == skipped.size() &&
        std::memcmp(all.data(), skipped.data(), 4 * all.size()) == 0,
      what + ": the same window with and without the clear cells");
    Check(round ? fewer == every : fewer > 0 && fewer < every,
      what + ": " + std::to_string(fewer) + " of " + std::to_string(every) + " segments");
  }
  Check(scene.Events->Count == 0, "clear cells: no error or warning");
}

//------------------------------------------------------------------------------
// 4. Hexahedra: tetrahedralised once, silently, and rendered like the filter.
void TestHexahedra()
{
  const int m = 3; // 3 x 3 x 3 points, 8 hexahedra
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> field;
  field->SetName("Field");
  for (int k = 0; k < m; ++k)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < m; ++i)
      {
        const double x = i - 1.0, y = j - 1.0, z = k - 1.0;
        points->InsertNextPoint(x, y, z);
        field->InsertNextValue(vtkPiecewiseSceneSource::Field(x, y, z));
      }
    }
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  auto id = [&](int i, int j, int k) { return static_cast<vtkIdType>(i + m * (j + m * k)); };
  for (int k = 0; k + 1 < m; ++k)
  {
    for (int j = 0; j + 1 < m; ++j)
    {
      for (int i = 0; i + 1 < m; ++i)
      {
        const vtkIdType hex[8] = { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k),
          id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
          id(i, j + 1, k + 1) };
        grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
      }
    }
  }
  grid->GetPointData()->SetScalars(field);
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);

  const int n = 120;
  Scene scene(grid, property, n, n);
  vtkNew<vtkPiecewiseRayCastFunction> function;
  scene.Use(function);
  BaselineView(scene.Renderer);
  const std::vector<float> first = scene.Render();
  const vtkIdType splits = function->GetNumberOfTetrahedralizations();
  const vtkIdType tetra = function->GetNumberOfTetrahedra();
  const std::vector<float> second = scene.Render();
  double lit = 0.0;
  for (size_t k = 0; k < first.size(); k += 4)
  {
    lit += first[k] + first[k + 1] + first[k + 2] > 0.05f;
  }
  Check(scene.Events->Count == 0,
    "hexahedra render without error or warning (" + Num(scene.Events->Count) + ")");
  Check(lit > 500, "hexahedra are visible, lit pixels " + Num(lit));
  Check(tetra >= 40 && tetra <= 48, "8 hexahedra give 40 to 48 tetrahedra: " + Num(tetra));
  Check(splits == 1 && function->GetNumberOfTetrahedralizations() == 1,
    "a second render does not tetrahedralise again (" +
      Num(function->GetNumberOfTetrahedralizations()) + " splits)");
  Check(first == second, "two renders give the same image");
  grid->Modified();
  scene.Render();
  Check(function->GetNumberOfTetrahedralizations() == 2, "a modified input is split again");
  const double mean =
    MeanRGBDifference(second, FilterImage(grid, property, scene.Camera(), n));
  std::cout << "Piecewise on hexahedra vs float filter: mean |RGB| " << mean * 255.0 << "/255\n";
  Check(mean <= 1.0 / 255.0, "hexahedra: within 1/255 mean of the filter, " + Num(mean * 255.0));
}

//------------------------------------------------------------------------------
// 5. Opaque geometry in front of and through the volume.
vtkSmartPointer<vtkActor> Plane(double x0, double x1, double y0, double y1, double z)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(x0, y0, z);
  points->InsertNextPoint(x1, y0, z);
  points->InsertNextPoint(x1, y1, z);
  points->InsertNextPoint(x0, y1, z);
  vtkNew<vtkCellArray> quads;
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  quads->InsertNextCell(4, quad);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetPolys(quads);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1, 0, 0);
  actor->GetProperty()->LightingOff();
  return actor;
}

void TestIntermixed()
{
  ConstantCube cube;
  const int n = 160;
  for (int bunyk = 0; bunyk < 2; ++bunyk)
  {
    Scene scene(cube.Data, cube.Property, n, n);
    scene.Use(NewFunction(bunyk));
    vtkCamera* camera = scene.Camera();
    camera->SetPosition(0, 0, 5);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30);
    const char* name = bunyk ? "Bunyk" : "Piecewise";

    // An opaque plane in front of everything: only its colour shows.
    vtkSmartPointer<vtkActor> front = Plane(-5, 5, -5, 5, 1.5);
    scene.Renderer->AddActor(front);
    scene.Renderer->ResetCameraClippingRange();
    std::vector<float> img = scene.Render();
    double worst = 0.0;
    for (size_t k = 0; k < img.size(); k += 4)
    {
      worst = std::max(worst, double(std::abs(img[k] - 1.0f)));
      worst = std::max(worst, double(std::abs(img[k + 1])));
      worst = std::max(worst, double(std::abs(img[k + 2])));
    }
    std::cout << name << ", opaque plane in front: worst " << worst * 255.0
              << "/255 from its colour\n";
    if (!bunyk)
    {
      Check(worst <= 1.0 / 255.0,
        "opaque plane in front of the volume: the image is its colour, worst " +
          Num(worst * 255.0) + "/255");
    }
    scene.Renderer->RemoveActor(front);

    // A plane through the middle (z = 0) over the left half: rays end there.
    scene.Renderer->AddActor(Plane(-3, 0, -3, 3, 0.0));
    scene.Renderer->ResetCameraClippingRange();
    img = scene.Render();
    const double t = std::tan(vtkMath::RadiansFromDegrees(15.0));
    double worstClipped = 0.0, worstFull = 0.0, sumClipped = 0.0, sumFull = 0.0;
    int clipped = 0, full = 0;
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double xn = (2.0 * i + 1.0) / n - 1.0, yn = (2.0 * j + 1.0) / n - 1.0;
        const double dx = t * xn, dy = t * yn; // direction (dx, dy, -1)
        // x, y at z = 1, 0, -1 (distances 4, 5, 6 from the eye).
        const double xf = 4 * dx, yf = 4 * dy, xm = 5 * dx, xb = 6 * dx, yb = 6 * dy;
        if (std::max(std::abs(xb), std::abs(yb)) > 0.9 || std::max(std::abs(xf), std::abs(yf)) > 0.9 ||
          std::abs(xm) < 0.08)
        {
          continue; // near the silhouette or the plane's edge
        }
        const double secant = std::sqrt(dx * dx + dy * dy + 1.0);
        const double chord = (xm < 0 ? 1.0 : 2.0) * secant;
        const double g = 1.0 - std::exp(-Tau * chord);
        const double err = std::abs(img[4 * (j * n + i) + 1] - g);
        if (xm < 0)
        {
          ++clipped;
          sumClipped += err;
          worstClipped = std::max(worstClipped, err);
        }
        else
        {
          ++full;
          sumFull += err;
          worstFull = std::max(worstFull, err);
        }
      }
    }
    std::cout << name << ", opaque plane through the middle, green: in front of it (" << clipped
              << " pixels) mean " << sumClipped / std::max(clipped, 1) * 255.0 << "/255, worst "
              << worstClipped * 255.0 << "/255; beside it (" << full << " pixels) mean "
              << sumFull / std::max(full, 1) * 255.0 << "/255, worst " << worstFull * 255.0
              << "/255\n";
    if (!bunyk)
    {
      Check(clipped > 1000 && full > 1000, "plane through the volume: pixels on both sides");
      Check(worstClipped <= 2.0 / 255.0,
        "rays end at the opaque plane (chord to z = 0), worst " + Num(worstClipped * 255.0) +
          "/255");
      Check(worstFull <= 2.0 / 255.0,
        "beside the plane the whole chord shows, worst " + Num(worstFull * 255.0) + "/255");
      Check(scene.Events->Count == 0, "intermixed geometry: no error or warning");
    }
  }
}

//------------------------------------------------------------------------------
// Benchmark: ms per frame, median of 5 after a warm-up, and the 8-bit vs
// float mean difference.
void Benchmark(vtkDataSet* data, vtkVolumeProperty* property, const std::string& name,
  void (*view)(vtkRenderer*, vtkDataSet*))
{
  const int n = 256;
  for (int bunyk = 0; bunyk < 2; ++bunyk)
  {
    Scene scene(data, property, n, n);
    scene.Use(NewFunction(bunyk));
    view(scene.Renderer, data);
    std::vector<float> img = scene.Render(); // warm-up: set-up, tetrahedra, tables
    std::vector<double> ms, cpu;
    for (int run = 0; run < 5; ++run)
    {
      scene.Mapper->Modified();
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      scene.Window->Render();
      cpu.push_back(1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC);
      ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu.begin(), cpu.end());
    const double mean = MeanRGBDifference(img, FilterImage(data, property, scene.Camera(), n));
    std::cout << "benchmark " << name << " " << n << "x" << n << " "
              << (bunyk ? "Bunyk    " : "Piecewise") << ": " << ms[2] << " ms per frame (min "
              << ms[0] << ", max " << ms[4] << "; CPU " << cpu[2]
              << " ms), mean |RGB| vs float filter " << mean * 255.0
              << "/255, " << scene.Events->Count << " errors/warnings, "
              << scene.Mapper->GetNumberOfThreads() << " mapper threads\n";
  }
}

void SceneView(vtkRenderer* renderer, vtkDataSet*)
{
  BaselineView(renderer);
}

// The real scenes' camera (PiecewiseScene::DefaultView), set by RunBenchmarks.
vtkCamera* BenchmarkCamera = nullptr;
void RealView(vtkRenderer* renderer, vtkDataSet*)
{
  if (BenchmarkCamera)
  {
    renderer->GetActiveCamera()->DeepCopy(BenchmarkCamera);
  }
  renderer->ResetCameraClippingRange();
}

void RunBenchmarks(const std::string& dir)
{
  GeneratedScene generated(16);
  Benchmark(generated.Data, generated.Property, "scene(16)", SceneView);

  // Real scenes, tetrahedralised so that Bunyk's function can render them too.
  const std::pair<const char*, const char*> files[] = { { "post.vtk", "Pressure" },
    { "disk_out_ref.ex2", "Temp" } };
  for (const auto& file : files)
  {
    PiecewiseScene::Scene scene;
    std::string error;
    vtkNew<vtkVolumeProperty> realProperty;
    vtkNew<vtkCamera> camera;
    if (dir.empty() ||
      !PiecewiseScene::Load(dir + "/" + file.first, file.second, nullptr, scene, error) ||
      !PiecewiseScene::DefaultView(scene, realProperty, camera))
    {
      std::cout << "benchmark " << file.first << " skipped: " << error << "\n";
      continue;
    }
    vtkNew<vtkDataSetTriangleFilter> tetra;
    tetra->SetInputData(scene.Data);
    tetra->Update();
    std::cout << file.first << ": " << tetra->GetOutput()->GetNumberOfCells() << " tetrahedra\n";
    BenchmarkCamera = camera;
    Benchmark(tetra->GetOutput(), realProperty, file.first, RealView);
    BenchmarkCamera = nullptr;
  }
}
} // namespace

int TestPiecewiseRayCastFunction(int argc, char* argv[])
{
  bool benchmark = false;
  const std::string dir = PiecewiseTest::DataDirectory(argc, argv);
  for (int i = 1; i < argc; ++i)
  {
    benchmark = benchmark || !std::strcmp(argv[i], "--benchmark");
  }
  if (benchmark)
  {
    RunBenchmarks(dir);
    return EXIT_SUCCESS;
  }
  const int baseline = TestBaseline(argc, argv);
  TestWatertight();
  TestAgainstFilter();
  TestExplicitProjection();
  TestCellScalars();
  TestClearCells(false);
  TestClearCells(true);
  TestHexahedra();
  TestIntermixed();
  if (baseline == vtkRegressionTester::NOT_RUN)
  {
    std::cout << "(no baseline given: image comparison not run)\n";
  }
  return PiecewiseTest::Result();
}
