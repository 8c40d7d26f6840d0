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

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

namespace PiecewiseTools
{
class vtkCallRecorder : public vtkUnstructuredGridVolumeRayIntegrator
{
public:
  static vtkCallRecorder* New()
  {
    auto* o = new vtkCallRecorder;
    o->InitializeObjectBase();
    return o;
  }
  vtkTypeMacro(vtkCallRecorder, vtkUnstructuredGridVolumeRayIntegrator);

  /// Optional: the integrator that gives the front end its colours.
  vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> Inner;

  void Initialize(vtkVolume* volume, vtkDataArray* scalars) override
  {
    if (this->Inner)
    {
      this->Inner->Initialize(volume, scalars);
    }
  }

  void Integrate(vtkDoubleArray* l, vtkDataArray* n, vtkDataArray* f, float color[4]) override
  {
    Store& s = this->Stores.Local();
    const vtkIdType count = l->GetNumberOfTuples();
    const int nc = n->GetNumberOfComponents();
    if (!s.Prototype)
    {
      s.Prototype.TakeReference(n->NewInstance());
      s.Components = nc;
      s.ValueSize = n->GetDataTypeSize();
    }
    s.Offsets.push_back(s.Lengths.size());
    s.First.push_back(color[0] == 0.0f && color[1] == 0.0f && color[2] == 0.0f && color[3] == 0.0f);
    s.Lengths.insert(s.Lengths.end(), l->GetPointer(0), l->GetPointer(0) + count);
    const size_t bytes = static_cast<size_t>(count) * nc * s.ValueSize;
    const char* np = static_cast<const char*>(n->GetVoidPointer(0));
    const char* fp = static_cast<const char*>(f->GetVoidPointer(0));
    s.NearBytes.insert(s.NearBytes.end(), np, np + bytes);
    s.FarBytes.insert(s.FarBytes.end(), fp, fp + bytes);
    if (this->Inner)
    {
      this->Inner->Integrate(l, n, f, color);
    }
  }

  /// After the render: joins the per-thread stores and sets up the replay arrays.
  void Finish()
  {
    this->All = Store();
    for (Store& s : this->Stores)
    {
      if (!s.Prototype)
      {
        continue;
      }
      if (!this->All.Prototype)
      {
        this->All.Prototype = s.Prototype;
        this->All.Components = s.Components;
        this->All.ValueSize = s.ValueSize;
      }
      const size_t base = this->All.Lengths.size();
      for (size_t o : s.Offsets)
      {
        this->All.Offsets.push_back(base + o);
      }
      this->All.First.insert(this->All.First.end(), s.First.begin(), s.First.end());
      this->All.Lengths.insert(this->All.Lengths.end(), s.Lengths.begin(), s.Lengths.end());
      this->All.NearBytes.insert(this->All.NearBytes.end(), s.NearBytes.begin(), s.NearBytes.end());
      this->All.FarBytes.insert(this->All.FarBytes.end(), s.FarBytes.begin(), s.FarBytes.end());
      s = Store();
    }
    if (this->All.Prototype)
    {
      this->Near.TakeReference(this->All.Prototype->NewInstance());
      this->Far.TakeReference(this->All.Prototype->NewInstance());
      this->Near->SetNumberOfComponents(this->All.Components);
      this->Far->SetNumberOfComponents(this->All.Components);
    }
  }

  size_t NumberOfCalls() const { return this->All.Offsets.size(); }
  vtkIdType NumberOfSegments() const { return static_cast<vtkIdType>(this->All.Lengths.size()); }
  bool StartsPixel(size_t b) const { return this->All.First[b]; }

  /// Fills L, Near and Far with call b, as a front end fills its arrays.
  void Load(size_t b)
  {
    const Store& s = this->All;
    const size_t begin = s.Offsets[b];
    const size_t end = b + 1 < s.Offsets.size() ? s.Offsets[b + 1] : s.Lengths.size();
    const vtkIdType count = static_cast<vtkIdType>(end - begin);
    const size_t stride = s.Components * s.ValueSize;
    this->L->SetNumberOfTuples(count);
    this->Near->SetNumberOfTuples(count);
    this->Far->SetNumberOfTuples(count);
    std::memcpy(this->L->GetPointer(0), &s.Lengths[begin], count * sizeof(double));
    std::memcpy(this->Near->GetVoidPointer(0), &s.NearBytes[begin * stride], count * stride);
    std::memcpy(this->Far->GetVoidPointer(0), &s.FarBytes[begin * stride], count * stride);
  }

  /// Every call through `integrator` (initialised), the colour carried within
  /// each pixel; returns a checksum of the colours (to be kept).
  float Replay(vtkUnstructuredGridVolumeRayIntegrator* integrator)
  {
    float color[4] = { 0, 0, 0, 0 };
    float sum = 0.0f;
    for (size_t b = 0; b < this->NumberOfCalls(); ++b)
    {
      if (this->StartsPixel(b))
      {
        sum += color[0] + color[1] + color[2] + color[3];
        color[0] = color[1] = color[2] = color[3] = 0.0f;
      }
      this->Load(b);
      integrator->Integrate(this->L, this->Near, this->Far, color);
    }
    return sum + color[0] + color[1] + color[2] + color[3];
  }

  /// Median wall time in ms of `repeats` replays.
  double TimeReplay(vtkUnstructuredGridVolumeRayIntegrator* integrator, int repeats)
  {
    std::vector<double> times;
    float sum = 0.0f;
    for (int r = 0; r < repeats; ++r)
    {
      const auto t0 = std::chrono::steady_clock::now();
      sum += this->Replay(integrator);
      times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    volatile float keep = sum; // the replays must not be optimised away
    (void)keep;
    std::sort(times.begin(), times.end());
    return times.empty() ? std::nan("") : times[times.size() / 2];
  }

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
