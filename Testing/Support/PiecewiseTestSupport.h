/**
 * @file    PiecewiseTestSupport.h
 * @brief   What the C++ tests of every module share (library PiecewiseTestSupport).
 *
 * One assertion style: PiecewiseTest::Check(ok, message) (or, for a
 * streamed message, PiecewiseTest::Fail() << ...) records a failure and
 * PiecewiseTest::Result() is the test's exit code.
 * VTK's errors and warnings are observed (EventCounter) rather than printed,
 * since ctest fails a test whose output has "ERROR: "; the class is
 * PiecewiseScene::MessageCounter, the one the tools and the atlas use. Also
 * the baseline images' view and window, the optional real datasets'
 * directory, every registered integrator, the float filter's image and an
 * integrator that hides another from the casters.
 */
#ifndef PiecewiseTestSupport_h
#define PiecewiseTestSupport_h

#include "PiecewiseScene.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h" // For ForwardingIntegrator

#include <atomic>
#include <sstream>
#include <string>
#include <vector>

class vtkCamera;
class vtkDataSet;
class vtkRenderWindow;
class vtkRenderer;
class vtkUnstructuredGridVolumeRayIntegrator;
class vtkVolumeProperty;

namespace PiecewiseTest
{
/// The view of the generated scene every baseline image uses: black
/// background, the camera reset, turned and zoomed.
void BaselineView(vtkRenderer* renderer);

/// The baseline images' window: 200 x 200, no multisampling.
vtkSmartPointer<vtkRenderWindow> BaselineWindow(vtkRenderer* renderer);

/// Record a failure when `ok` is false, its message printed for the first 20;
/// returns `ok`.
bool Check(bool ok, const std::string& what);

/// A failure with a streamed message, recorded by Check() when the statement
/// ends: `PiecewiseTest::Fail() << "x = " << x;`.
class Fail
{
public:
  Fail() = default;
  Fail(const Fail&) = delete;
  Fail& operator=(const Fail&) = delete;
  ~Fail() { Check(false, this->Message.str()); }
  template <typename T>
  Fail& operator<<(const T& value)
  {
    this->Message << value;
    return *this;
  }

private:
  std::ostringstream Message;
};

/// How many failures Check() has recorded.
int Failures();

/// `x` as the stream prints it, for failure messages.
std::string Num(double x);

/// The test's exit code: EXIT_FAILURE (with the count) after any failure.
int Result();

/// The directory of the optional real datasets: $PIECEWISE_DATA_DIR, else the
/// value after --data-dir (ctest passes Testing/Data), else empty.
std::string DataDirectory(int argc, char* argv[]);

/// One new instance of every Piecewise integrator, for tests that must cover
/// them all (vtkPiecewiseRayIntegrator's registry of names).
std::vector<vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>> AllIntegrators();

/// The float RGBA values of `data` rendered by vtkPiecewiseRayCastImageFilter
/// (size x size, `camera`, `property`, `integrator`; a null `integrator` is
/// the filter's default, vtkPiecewiseLinearIntegrator); empty on failure.
std::vector<float> FloatImage(vtkDataSet* data, vtkVolumeProperty* property, vtkCamera* camera,
  vtkUnstructuredGridVolumeRayIntegrator* integrator, int size);

/// Counts the events it observes (vtkCommand::ErrorEvent, WarningEvent, ...)
/// and keeps the first message.
using EventCounter = PiecewiseScene::MessageCounter;

/**
 * An integrator that hides another from the ray casters: Initialize() and
 * Integrate() forwarded to Inner, counting the segments handed over. The
 * casters then see no vtkPiecewiseRayIntegrator, so they skip no cells and
 * stop no walk early: the reference for what those shortcuts must not change.
 */
class ForwardingIntegrator : public vtkUnstructuredGridVolumeRayIntegrator
{
public:
  static ForwardingIntegrator* New();
  vtkTypeMacro(ForwardingIntegrator, vtkUnstructuredGridVolumeRayIntegrator);
  void Initialize(vtkVolume* volume, vtkDataArray* scalars) override;
  void Integrate(vtkDoubleArray* lengths, vtkDataArray* nearScalars, vtkDataArray* farScalars,
    float color[4]) override;
  vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> Inner;
  std::atomic<long long> Segments{ 0 };
};
} // namespace PiecewiseTest

#endif
