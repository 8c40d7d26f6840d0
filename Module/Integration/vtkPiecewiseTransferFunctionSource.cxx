// The readers of VTK's transfer functions (vtkPiecewiseTransferFunctionSource.h).
#include "vtkPiecewiseTransferFunctionSource.h"

#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <cmath>

namespace vtkPiecewiseTransferFunctionSource
{
//------------------------------------------------------------------------------
void Source::Sample()
{
  const int n = this->Color->GetSize();
  this->SampledNodes.resize(n);
  for (int i = 0; i < n; ++i)
  {
    double v[6];
    this->Color->GetNodeValue(i, v);
    this->SampledNodes[i] = v[0];
  }
  this->Samples.assign(3 * static_cast<size_t>(SampledValues) * std::max(0, n - 1), 0.0);
  for (int i = 0; i + 1 < n; ++i)
  {
    // Just inside the nodes: at a node itself VTK reads the interval below.
    const double x0 = this->SampledNodes[i], x1 = this->SampledNodes[i + 1];
    const double a = std::nextafter(x0, x1), b = std::nextafter(x1, x0);
    if (!(b > a))
    {
      continue;
    }
    double* samples = this->Samples.data() + 3 * SampledValues * i;
    double v[6], w[6];
    this->Color->GetNodeValue(i, v);
    this->Color->GetNodeValue(i + 1, w);
    if (v[1] == w[1] && v[2] == w[2] && v[3] == w[3])
    {
      // Between two equal colours the path is that colour. VTK 9.1 does not
      // reuse a zero-length path within GetTable: about 50 ms a sample, 50 s
      // for this interval (a libFuzzer slow unit). One sample, copied.
      this->Color->GetTable(0.5 * (a + b), 0.5 * (a + b), 1, samples);
      for (int k = 1; k < SampledValues; ++k)
      {
        std::copy_n(samples, 3, samples + 3 * k);
      }
      continue;
    }
    this->Color->GetTable(a, b, SampledValues, samples);
  }
}

//------------------------------------------------------------------------------
void Source::Eval(double s, double out[3]) const
{
  const std::vector<double>& x = this->SampledNodes;
  if (!x.empty() && s > x.front() && s < x.back())
  {
    const size_t k = std::upper_bound(x.begin(), x.end(), s) - x.begin() - 1;
    const double t = (s - x[k]) / (x[k + 1] - x[k]) * (SampledValues - 1);
    const int j = std::min(static_cast<int>(t), SampledValues - 2);
    const double* p = this->Samples.data() + 3 * (SampledValues * k + j);
    for (int c = 0; c < 3; ++c)
    {
      out[c] = p[c] + (t - j) * (p[c + 3] - p[c]);
    }
    return;
  }
  if (this->Color)
  {
    this->Color->GetColor(s, out);
  }
  else if (this->Function)
  {
    out[0] = out[1] = out[2] = this->Function->GetValue(s);
  }
  else
  {
    out[0] = out[1] = out[2] = 0.0; // absent: no emission / no attenuation
  }
}

//------------------------------------------------------------------------------
int Source::ShapeAt(double s) const
{
  if (this->Points.size() < 2 || !(s > this->Points.front()) || !(s < this->Points.back()))
  {
    return Constant;
  }
  const size_t k = std::upper_bound(this->Points.begin(), this->Points.end(), s) -
    this->Points.begin() - 1;
  return this->Shapes[std::min(k, this->Shapes.size() - 1)];
}

//------------------------------------------------------------------------------
void Source::Add(double x, int shape)
{
  if (!std::isfinite(x) || (!this->Points.empty() && !(x > this->Points.back())))
  {
    return;
  }
  if (!this->Points.empty())
  {
    this->Shapes.push_back(static_cast<unsigned char>(shape));
  }
  this->Points.push_back(x);
}

//------------------------------------------------------------------------------
void Source::AddNodeInterval(
  double x0, double x1, double midpoint, bool logScale, int shape, bool bends)
{
  this->Add(x0, Constant);
  if (bends && !(shape == Linear && midpoint == 0.5))
  {
    this->Add(MidpointOf(x0, x1, midpoint, logScale), shape);
  }
  this->Add(x1, shape);
}

//------------------------------------------------------------------------------
void Source::AddLinearInterval(double x0, double x1, double midpoint, const double* y0,
  const double* y1, int channels, double lo, double hi)
{
  const double xm = MidpointOf(x0, x1, midpoint, false);
  double ym[3];
  for (int c = 0; c < channels; ++c)
  {
    ym[c] = 0.5 * (y0[c] + y1[c]); // VTK's midpoint value
  }
  this->Add(x0, Constant);
  const double xs[3] = { x0, xm, x1 };
  const double* ys[3] = { y0, ym, y1 };
  for (int half = 0; half < 2; ++half)
  {
    std::vector<double> cuts;
    for (int c = 0; c < channels; ++c)
    {
      for (double limit : { lo, hi })
      {
        const double p = ys[half][c] - limit, q = ys[half + 1][c] - limit;
        if ((p < 0.0 && q > 0.0) || (p > 0.0 && q < 0.0))
        {
          cuts.push_back(xs[half] + p / (p - q) * (xs[half + 1] - xs[half]));
        }
      }
    }
    std::sort(cuts.begin(), cuts.end());
    for (double x : cuts)
    {
      this->Add(x, Linear);
    }
    this->Add(xs[half + 1], Linear);
  }
}

//------------------------------------------------------------------------------
double Source::MidpointOf(double x0, double x1, double midpoint, bool logScale)
{
  // VTK keeps the midpoint away from the ends, and in log scale it is a
  // fraction of the interval's logarithmic length.
  const double m = std::min(0.99999, std::max(0.00001, midpoint));
  return logScale && x0 > 0.0
    ? std::pow(10.0, std::log10(x0) + m * (std::log10(x1) - std::log10(x0)))
    : x0 + m * (x1 - x0);
}

//------------------------------------------------------------------------------
void Source::EvalIn(double s, double mid, double out[3]) const
{
  if (this->ShapeAt(mid) == Constant)
  {
    this->Eval(mid, out);
    return;
  }
  this->Eval(s == this->Points.front() ? Nudge(s, mid) : s, out);
}

//------------------------------------------------------------------------------
double Source::Nudge(double x, double toward)
{
  const double y = std::nextafter(x, toward);
  return std::isfinite(y) ? y : x;
}

// A discretized colour map is what VTK draws with it: NumberOfValues
// constant bins over the range (uniform in log10 when the map uses a log
// scale), each with the lookup table's 8-bit colour; outside, the end bins
// (or the below/above-range colours).
bool ReadBins(vtkDiscretizableColorTransferFunction* f, Source& src, std::string& error)
{
  const long long n = f->GetNumberOfValues();
  if (n < 1 || n > MaximumSteps)
  {
    error = "a discretized colour map needs 1 to " + std::to_string(MaximumSteps) +
      " values, not " + std::to_string(n);
    return false;
  }
  double range[2];
  f->GetRange(range);
  const bool logScale = f->GetUseLogScale() && (range[0] > 0.0 || range[1] < 0.0);
  double lo = range[0], hi = range[1];
  if (logScale)
  {
    lo = range[0] > 0.0 ? std::log10(range[0]) : -std::log10(-range[0]);
    hi = range[0] > 0.0 ? std::log10(range[1]) : -std::log10(-range[1]);
  }
  src.Add(range[0], Constant);
  for (long long i = 1; i < n; ++i)
  {
    const double t = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n);
    src.Add(logScale ? (range[0] > 0.0 ? std::pow(10.0, t) : -std::pow(10.0, -t)) : t, Constant);
  }
  src.Add(range[1], Constant);
  return true;
}

bool ReadColor(vtkColorTransferFunction* f, Source& src, std::string& error)
{
  src.Color = f;
  if (f->GetIndexedLookup())
  {
    error = "IndexedLookup colour maps (categorical, annotated values only) have no colour "
            "between their values and cannot be volume rendered; turn IndexedLookup off";
    return false;
  }
  auto* discretizable = vtkDiscretizableColorTransferFunction::SafeDownCast(f);
  if (discretizable && discretizable->GetDiscretize())
  {
    return ReadBins(discretizable, src, error);
  }
  const int space = f->GetColorSpace();
  double range[2];
  f->GetRange(range);
  const bool logScale = f->GetScale() == VTK_CTF_LOG10 && range[0] > 0.0;
  src.Quantized = space == VTK_CTF_LAB_CIEDE2000;
  if (src.Quantized)
  {
    src.Sample();
  }
  const int n = f->GetSize();
  double v[6], w[6];
  for (int i = 0; i + 1 < n; ++i)
  {
    f->GetNodeValue(i, v);
    f->GetNodeValue(i + 1, w);
    if (space == VTK_CTF_RGB && v[5] < 0.01 && !logScale)
    {
      // VTK clamps the interpolated colour to [0, 1].
      src.AddLinearInterval(v[0], w[0], v[4], v + 1, w + 1, 3, 0.0, 1.0);
      continue;
    }
    // The step colour space takes the next node's colour on the whole
    // interval: no midpoint.
    src.AddNodeInterval(v[0], w[0], v[4], logScale,
      space == VTK_CTF_STEP || v[5] > 0.99 ? Constant : Smooth, space != VTK_CTF_STEP);
  }
  if (n == 1)
  {
    f->GetNodeValue(0, v);
    src.Add(v[0], Constant);
  }
  return true;
}

// `nonlinear`: the value is used through a non-linear map (the
// per-unit-distance opacity model), so no interval is a straight line.
void ReadFunction(vtkPiecewiseFunction* f, bool opacity, bool nonlinear, Source& src)
{
  src.Function = f;
  const bool logScale = f->GetUseLogScale();
  const int n = f->GetSize();
  double v[4], w[4];
  for (int i = 0; i + 1 < n; ++i)
  {
    f->GetNodeValue(i, v);
    f->GetNodeValue(i + 1, w);
    if (v[3] < 0.01 && !logScale && !nonlinear)
    {
      // Opacities are clamped to [0, 1], luminance at 0.
      src.AddLinearInterval(v[0], w[0], v[2], v + 1, w + 1, 1, 0.0, opacity ? 1.0 : HUGE_VAL);
      continue;
    }
    src.AddNodeInterval(v[0], w[0], v[2], logScale, v[3] > 0.99 ? Constant : Smooth, true);
  }
  if (n == 1)
  {
    f->GetNodeValue(0, v);
    src.Add(v[0], Constant);
  }
}
} // namespace vtkPiecewiseTransferFunctionSource
