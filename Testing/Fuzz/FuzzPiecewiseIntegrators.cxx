// libFuzzer: arbitrary transfer functions (node positions and values,
// clamping, colour space, unit distance, opacity model) and arbitrary
// segments (lengths and scalars, NaN and infinities included) through
// Initialize() and Integrate() of the Piecewise integrators. Any NaN,
// infinity, negative colour or alpha outside [0, 1] aborts (a finding), as do
// the sanitizers' reports.
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewisePreIntegrator.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
struct Input
{
  const uint8_t* Data;
  size_t Size, Pos = 0;
  uint8_t Byte() { return this->Pos < this->Size ? this->Data[this->Pos++] : 0; }
  // Doubles from raw bytes (any bit pattern: NaN, inf, denormals) or small
  // "nice" values, chosen by a selector byte so both are reachable.
  double Real()
  {
    const uint8_t sel = this->Byte();
    if (sel < 64)
    {
      double v = 0.0;
      uint8_t b[8];
      for (auto& x : b)
      {
        x = this->Byte();
      }
      std::memcpy(&v, b, 8);
      return v;
    }
    return (static_cast<int>(this->Byte()) - 64) / 32.0;
  }
};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  // One thread: coverage from SMP worker threads (the pre-integration
  // chooser measures in parallel) would add to the run-to-run variation of
  // what the seeded run explores; one thread is also faster here.
  static const bool sequential = (vtkSMPTools::Initialize(1), true);
  (void)sequential;
  static bool quiet = [] {
    vtkObject::GlobalWarningDisplayOff(); // errors on bad input are expected
    return true;
  }();
  (void)quiet;
  Input in{ data, size };
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  const int nc = in.Byte() % 12, no = in.Byte() % 12;
  for (int i = 0; i < nc; ++i)
  {
    const double x = in.Real();
    if (std::isfinite(x))
    {
      color->AddRGBPoint(x, in.Real(), in.Real(), in.Real(), in.Byte() / 255.0, in.Byte() / 255.0);
    }
  }
  for (int i = 0; i < no; ++i)
  {
    const double x = in.Real();
    if (std::isfinite(x))
    {
      opacity->AddPoint(x, in.Real(), in.Byte() / 255.0, in.Byte() / 255.0);
    }
  }
  const uint8_t flags = in.Byte();
  color->SetClamping(flags & 1);
  opacity->SetClamping((flags >> 1) & 1);
  color->SetColorSpace((flags >> 2) % 6);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(in.Real());
  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);
  vtkNew<vtkDoubleArray> scalars;
  scalars->InsertNextValue(0.0);

  vtkNew<vtkDoubleArray> lengths, nearS, farS;
  const int ns = 1 + in.Byte() % 40;
  for (int i = 0; i < ns; ++i)
  {
    lengths->InsertNextValue(in.Real());
    nearS->InsertNextValue(in.Real());
    farS->InsertNextValue(in.Real());
  }

  // Every integrator of the registry, at its defaults but two: full
  // pre-integration with tables chosen from a tolerance (small caps and
  // budget keep a run short; the chooser, its measurement and the exact cells
  // are what is exercised), and no reference (an adaptive quadrature to 1e-12
  // per piece takes seconds on the fuzzer's wildest functions).
  std::vector<vtkSmartPointer<vtkPiecewiseRayIntegrator>> integrators;
  for (int i = 0; i < vtkPiecewiseRayIntegrator::GetNumberOfIntegratorNames(); ++i)
  {
    const std::string name = vtkPiecewiseRayIntegrator::GetIntegratorName(i);
    if (name == "Reference")
    {
      continue;
    }
    if (name == "Pre")
    {
      auto pre = vtkSmartPointer<vtkPiecewisePreIntegrator>::New();
      pre->SetScalarResolution(32);
      pre->SetLengthResolution(8);
      const int t = in.Byte();
      pre->SetTableTolerance(t % 4 == 0 ? 0.0 : std::ldexp(1.0, -(1 + t % 20)));
      // A small measurement budget (2^10 .. 2^20 piece integrations): the
      // limited paths are explored and a dense function costs a run at most
      // a fraction of a second.
      pre->SetMeasurementBudget(std::ldexp(1.0, 10 + in.Byte() % 11));
      integrators.push_back(pre);
      continue;
    }
    vtkSmartPointer<vtkPiecewiseRayIntegrator> integrator;
    integrator.TakeReference(vtkPiecewiseRayIntegrator::NewByName(name.c_str()));
    integrators.push_back(integrator);
  }
  for (auto& integ : integrators)
  {
    if (flags & 0x80)
    {
      integ->SetOpacityModelToOpacityPerUnitDistance();
    }
    integ->Initialize(volume, scalars);
    float rgba[4] = { 0, 0, 0, 0 };
    integ->Integrate(lengths, nearS, farS, rgba);
    for (int c = 0; c < 4; ++c)
    {
      if (!std::isfinite(rgba[c]) || rgba[c] < 0.0f || (c == 3 && rgba[c] > 1.0f))
      {
        std::abort();
      }
    }
  }
  return 0;
}
