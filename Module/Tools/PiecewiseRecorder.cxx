// The recorder of Integrate() calls and its replay (PiecewiseRecorder.h).
#include "PiecewiseRecorder.h"

#include "vtkDataArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

namespace PiecewiseTools
{
//------------------------------------------------------------------------------
vtkCallRecorder* vtkCallRecorder::New()
{
  auto* o = new vtkCallRecorder;
  o->InitializeObjectBase();
  return o;
}

//------------------------------------------------------------------------------
void vtkCallRecorder::Initialize(vtkVolume* volume, vtkDataArray* scalars)
{
  if (this->Inner)
  {
    this->Inner->Initialize(volume, scalars);
  }
}

//------------------------------------------------------------------------------
void vtkCallRecorder::Integrate(
  vtkDoubleArray* l, vtkDataArray* n, vtkDataArray* f, float color[4])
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

//------------------------------------------------------------------------------
void vtkCallRecorder::Finish()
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

//------------------------------------------------------------------------------
void vtkCallRecorder::Load(size_t b)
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

//------------------------------------------------------------------------------
float vtkCallRecorder::Replay(vtkUnstructuredGridVolumeRayIntegrator* integrator)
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

//------------------------------------------------------------------------------
double vtkCallRecorder::TimeReplay(
  vtkUnstructuredGridVolumeRayIntegrator* integrator, int repeats)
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

} // namespace PiecewiseTools
