// Records the Integrate() calls of one render and replays them, so that the
// tools can time the integration alone (the traversal, which every
// integrator shares, dominates a whole render). Shared by piecewise-bench
// and piecewise-bench-integrators.
//
// Recording is thread-safe: each thread appends to its own store, so the
// calls of one pixel (made by one thread, in order) stay in order; Finish()
// concatenates the stores. With an Inner integrator the recorder also
// integrates, so the mapper or filter sees real colours (and stops rays where
// that integrator makes them opaque), and it notes which calls start a pixel
// (colour in (0, 0, 0, 0), as both front ends start every pixel): Replay()
// then carries the colour from call to call within a pixel.
#ifndef PiecewiseRecorder_h
#define PiecewiseRecorder_h

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"

#include <vector>

class vtkDataArray;

namespace PiecewiseTools
{
class vtkCallRecorder : public vtkUnstructuredGridVolumeRayIntegrator
{
public:
  static vtkCallRecorder* New();
  vtkTypeMacro(vtkCallRecorder, vtkUnstructuredGridVolumeRayIntegrator);

  /// Optional: the integrator that gives the front end its colours.
  vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> Inner;

  void Initialize(vtkVolume* volume, vtkDataArray* scalars) override;
  void Integrate(vtkDoubleArray* l, vtkDataArray* n, vtkDataArray* f, float color[4]) override;

  /// After the render: joins the per-thread stores and sets up the replay arrays.
  void Finish();

  size_t NumberOfCalls() const { return this->All.Offsets.size(); }
  vtkIdType NumberOfSegments() const { return static_cast<vtkIdType>(this->All.Lengths.size()); }
  bool StartsPixel(size_t b) const { return this->All.First[b]; }

  /// Fills L, Near and Far with call b, as a front end fills its arrays.
  void Load(size_t b);

  /// Every call through `integrator` (initialised), the colour carried within
  /// each pixel; returns a checksum of the colours (to be kept).
  float Replay(vtkUnstructuredGridVolumeRayIntegrator* integrator);

  /// Median wall time in ms of `repeats` replays.
  double TimeReplay(vtkUnstructuredGridVolumeRayIntegrator* integrator, int repeats);

  vtkNew<vtkDoubleArray> L;
  vtkSmartPointer<vtkDataArray> Near, Far;

private:
  struct Store
  {
    std::vector<size_t> Offsets;
    std::vector<char> First;
    std::vector<double> Lengths;
    std::vector<char> NearBytes, FarBytes;
    vtkSmartPointer<vtkDataArray> Prototype;
    int Components = 1;
    int ValueSize = 8;
  };
  vtkSMPThreadLocal<Store> Stores;
  Store All;
};
} // namespace PiecewiseTools

#endif
