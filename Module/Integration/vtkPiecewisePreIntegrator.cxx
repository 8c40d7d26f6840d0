#include "vtkPiecewisePreIntegrator.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseRayIntegratorImpl.h"
#include "vtkSMPTools.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <new>
#include <random>

vtkStandardNewMacro(vtkPiecewisePreIntegrator);

namespace
{
using Value = vtkPiecewiseTransferFunction::Value;

/// Beyond this many sub-segments the exact path costs less than the lookups.
constexpr double MaximumSplit = 64.0;

/// T is stored in float, finite (inf * 0 tau weights would be NaN).
constexpr double MaximumStoredTau = vtkPiecewiseIntegratorDescription::MaximumStoredTau;

/// A piece of a length-1 segment: fraction of its length and end values.
struct Piece
{
  double Fraction;
  Value Front, Back;
};

/// 1 - exp(-x) for x >= 0 to 1e-13 relative, at the cost of exp() rather
/// than the much slower expm1(): a series where exp() would cancel.
inline double Opacity(double x)
{
  if (x < 1e-3)
  {
    return x * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0))));
  }
  return 1.0 - std::exp(-x);
}

/// Premultiplied RGBA of a piece with constant L and tau.
inline void ConstantPiece(double length, const Value& v, double rgba[4])
{
  const double alpha = Opacity(v.Tau * length);
  rgba[0] = v.L[0] * alpha;
  rgba[1] = v.L[1] * alpha;
  rgba[2] = v.L[2] * alpha;
  rgba[3] = alpha;
}
} // namespace

//------------------------------------------------------------------------------
vtkPiecewisePreIntegrator::vtkPiecewisePreIntegrator()
  : ScalarResolution(256)
  , LengthResolution(32)
  , MaximumLength(0.0)
  , TableTolerance(0.0)
  , MaximumExactShare(0.05)
  , MeasurementBudget(1 << 27)
  , TableError(0.0)
  , MeasurementWork(0.0)
  , MeasurementLimited(false)
  , ExactShare(0.0)
  , NumberOfExactCells(0)
  , ChosenTolerance(0.0)
  , ChosenBudget(0.0)
  , ProbeData(nullptr)
  , ProbeTime(0)
  , InitializeScalars(nullptr)
  , HasTables(false)
  , TableScalarResolution(0)
  , TableLengthResolution(0)
  , TableMaximumLength(0.0)
  , TableMinimumScalar(0.0)
  , TableMaximumScalar(0.0)
  , ScalarScale(0.0)
  , LogMinimumLength(0.0)
  , LogLengthScale(0.0)
{
}

//------------------------------------------------------------------------------
vtkPiecewisePreIntegrator::~vtkPiecewisePreIntegrator() = default;

//------------------------------------------------------------------------------
size_t vtkPiecewisePreIntegrator::GetTableMemory() const
{
  const size_t floats = this->MeanTau.size() + this->ColorPerOpacity.size();
  return this->HasTables ? floats * sizeof(float) + this->ExactCells.size() : 0;
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::ReleaseTables()
{
  this->HasTables = false;
  this->TableMaximumLength = 0.0;
  std::vector<float>().swap(this->MeanTau);
  std::vector<float>().swap(this->ColorPerOpacity);
  std::vector<unsigned char>().swap(this->ExactCells);
  this->TableError = 0.0;
  this->ExactShare = 0.0;
  this->NumberOfExactCells = 0;
  this->MeasurementWork = 0.0;
  this->MeasurementLimited = false;
  this->ProbeData = nullptr;
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::Initialize(vtkVolume* volume, vtkDataArray* scalars)
{
  this->InitializeScalars = scalars; // for the scene's probe segments
  this->Superclass::Initialize(volume, scalars);
  this->InitializeScalars = nullptr;
  if (!this->Valid)
  {
    // The integrator is transparent now: do not hold on to 24 MiB for nothing.
    this->ReleaseTables();
  }
}

//------------------------------------------------------------------------------
double vtkPiecewisePreIntegrator::ComputeMaximumLength(vtkVolume* volume)
{
  const double longest = this->GetLongestCellChord(volume);
  return longest > 0.0 ? longest : 4.0 * volume->GetProperty()->GetScalarOpacityUnitDistance(0);
}

//------------------------------------------------------------------------------
bool vtkPiecewisePreIntegrator::InitializeKernel(vtkVolume* volume, bool modelChanged)
{
  if (this->DataLayout != SINGLE)
  {
    this->ReleaseTables(); // the exact path needs none
    return true;
  }
  const double maximumLength =
    this->MaximumLength > 0.0 ? this->MaximumLength : this->ComputeMaximumLength(volume);
  if (!(maximumLength > 0.0) || !(maximumLength < HUGE_VAL))
  {
    vtkErrorMacro("No usable maximum length (" << maximumLength << "): nothing will be rendered.");
    this->ReleaseTables();
    return false;
  }
  if (this->TableTolerance > 0.0)
  {
    return this->ChooseTables(volume, maximumLength, modelChanged);
  }
  if (!modelChanged && this->HasTables && this->ChosenTolerance == 0.0 &&
    this->TableScalarResolution == this->ScalarResolution &&
    this->TableLengthResolution == this->LengthResolution &&
    this->TableMaximumLength == maximumLength)
  {
    return true;
  }
  this->TableScalarResolution = this->ScalarResolution;
  this->TableLengthResolution = this->LengthResolution;
  this->TableMaximumLength = maximumLength;
  this->ChosenTolerance = 0.0;
  return this->BuildTables();
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::ScalarAxisRange(double& smin, double& smax) const
{
  // The breakpoint range, outside which the model is constant.
  const vtkPiecewiseTransferFunction& model = this->Functions[0];
  smin = model.GetMinimumScalar();
  smax = model.GetMaximumScalar();
  if (!(smax > smin))
  {
    const double half = std::max(0.5, 1e-6 * std::abs(smin));
    smin -= half;
    smax += half;
  }
}

//------------------------------------------------------------------------------
bool vtkPiecewisePreIntegrator::BuildTables()
{
  this->HasTables = false;
  std::vector<unsigned char>().swap(this->ExactCells); // every cell looked up until measured
  this->NumberOfExactCells = 0;
  this->TableError = 0.0;
  this->ExactShare = 0.0;
  const vtkPiecewiseTransferFunction& model = this->Functions[0];
  const int n = this->TableScalarResolution, nk = this->TableLengthResolution;
  const size_t nn = static_cast<size_t>(n) * n;
  try
  {
    this->MeanTau.assign(nn, 0.0f);
    this->ColorPerOpacity.assign(nn * nk * 3, 0.0f);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("Cannot allocate the tables for ScalarResolution "
      << n << " and LengthResolution " << nk << ": nothing will be rendered.");
    this->ReleaseTables();
    return false;
  }

  double smin, smax;
  this->ScalarAxisRange(smin, smax);
  this->TableMinimumScalar = smin;
  this->TableMaximumScalar = smax;
  this->ScalarScale = (n - 1) / (smax - smin);
  std::vector<double> s(n);
  for (int i = 0; i < n; ++i)
  {
    s[i] = smin + (smax - smin) * i / (n - 1);
  }
  s[n - 1] = smax; // exactly, so the last row sees the inside values

  // Length axis: logarithmic from MaximumLength * 1e-4 to MaximumLength.
  const double lmax = this->TableMaximumLength;
  this->LogMinimumLength = std::log(lmax * MinimumLengthRatio);
  this->LogLengthScale = (nk - 1) / -std::log(MinimumLengthRatio);
  std::vector<double> l(nk);
  for (int k = 0; k < nk; ++k)
  {
    l[k] = std::exp(this->LogMinimumLength + k / this->LogLengthScale);
  }
  l[nk - 1] = lmax;

  // A constant segment at a grid scalar takes the value from inside the
  // breakpoint range, also at its top end where Evaluate() would give the
  // value leaving it (zero for a non-clamped function).
  const int nb = model.GetNumberOfBreakpoints();
  auto inside = [&model, nb](double x) {
    int j = model.Locate(x);
    if (nb >= 2 && j >= nb - 1)
    {
      j = nb - 2;
    }
    return model.ValueIn(j, x);
  };

  // A segment from grid scalar s_i to s_j (w = |j - i| > 0 cells) of length
  // l is the chain of the w cells it crosses, each of length l / w. So rather
  // than integrating every (i, j, k) over all its pieces (cost growing with
  // the number of breakpoints it crosses), integrate each cell once per
  // element length l_k / w and chain w of them with a sliding window: cut
  // the cell sequence into blocks of w, keep the suffix composites of each
  // block and a running prefix composite of the next, and every window is
  // one suffix under one prefix. O(N^2 K) kernel calls whatever the number
  // of breakpoints, compositing front to back only (no subtraction).
  const int m = n - 1; // cells
  std::vector<Piece> pieces;
  std::vector<int> upStart(m + 1), downStart(m + 1);
  std::vector<double> cellTau(m);
  auto collect = [&pieces](double f, const Value& a, const Value& b) {
    pieces.push_back({ f, a, b });
  };
  for (int c = 0; c < m; ++c)
  {
    upStart[c] = static_cast<int>(pieces.size());
    model.ForEachPiece(s[c], s[c + 1], 1.0, collect);
    // The optical depth of a linear tau is exact as the trapezoid.
    double tau = 0.0;
    for (size_t q = upStart[c]; q < pieces.size(); ++q)
    {
      tau += 0.5 * pieces[q].Fraction * (pieces[q].Front.Tau + pieces[q].Back.Tau);
    }
    cellTau[c] = tau;
  }
  upStart[m] = static_cast<int>(pieces.size());
  for (int c = 0; c < m; ++c)
  {
    downStart[c] = static_cast<int>(pieces.size());
    model.ForEachPiece(s[c + 1], s[c], 1.0, collect);
  }
  downStart[m] = static_cast<int>(pieces.size());

  float* meanTau = this->MeanTau.data();
  float* colorPerOpacity = this->ColorPerOpacity.data();
  auto entry = [n](int i, int j) { return static_cast<size_t>(i) * n + j; };

  // Mean attenuation: running sums of the cells' optical depths (sums of
  // non-negative terms, no cancellation); symmetric in (i, j).
  for (int i = 0; i < n; ++i)
  {
    meanTau[entry(i, i)] = static_cast<float>(std::min(inside(s[i]).Tau, MaximumStoredTau));
    double depth = 0.0;
    for (int j = i + 1; j < n; ++j)
    {
      depth += cellTau[j - 1];
      const float tau = static_cast<float>(std::min(depth / (j - i), MaximumStoredTau));
      meanTau[entry(i, j)] = tau;
      meanTau[entry(j, i)] = tau;
    }
  }

  const vtkPiecewiseKernels::Linear kernel;
  using RGBA = std::array<double, 4>;
  std::vector<RGBA> element(m), suffix(m);
  // Store the composite of cells front..back as C / alpha at (i, j, k).
  auto store = [&](int i, int j, int k, const RGBA& rgba) {
    if (meanTau[entry(i, j)] > 0.0f && rgba[3] > 0.0)
    {
      float* r = colorPerOpacity + (entry(i, j) * nk + k) * 3;
      for (int c = 0; c < 3; ++c)
      {
        r[c] = static_cast<float>(rgba[c] / rgba[3]);
      }
    }
  };

  this->InvokeEvent(vtkCommand::StartEvent, nullptr);
  // Offset 0, constant segments: C / alpha is the colour at any length.
  for (int i = 0; i < n; ++i)
  {
    const Value v = inside(s[i]);
    for (int k = 0; k < nk; ++k)
    {
      store(i, i, k, RGBA{ v.L[0], v.L[1], v.L[2], 1.0 });
    }
  }
  double progress = 1.0 / n;
  this->InvokeEvent(vtkCommand::ProgressEvent, &progress);

  for (int w = 1; w < n; ++w) // segments spanning w cells
  {
    for (int k = 0; k < nk; ++k)
    {
      const double cellLength = l[k] / w;
      for (int dir = 0; dir < 2; ++dir)
      {
        // Elements front to back: up, cell e; down, cell m - 1 - e reversed.
        for (int e = 0; e < m; ++e)
        {
          const int c = dir ? m - 1 - e : e;
          const int q0 = dir ? downStart[c] : upStart[c];
          const int q1 = dir ? downStart[c + 1] : upStart[c + 1];
          RGBA acc = { 0.0, 0.0, 0.0, 0.0 };
          for (int q = q0; q < q1 && acc[3] < 1.0; ++q)
          {
            double rgba[4];
            kernel(pieces[q].Fraction * cellLength, pieces[q].Front, pieces[q].Back, rgba);
            vtkPiecewiseCompositing::Under(acc.data(), rgba);
          }
          element[e] = acc;
        }
        // Suffix composites within each block of w elements.
        for (int b0 = 0; b0 < m; b0 += w)
        {
          RGBA acc = { 0.0, 0.0, 0.0, 0.0 };
          for (int e = std::min(b0 + w, m) - 1; e >= b0; --e)
          {
            vtkPiecewiseCompositing::Over(acc.data(), element[e].data());
            suffix[e] = acc;
          }
        }
        // Window [e, e + w): the suffix of e's block under the prefix of the
        // next block up to e + w - 1 (nothing more when e starts a block).
        RGBA prefix = { 0.0, 0.0, 0.0, 0.0 };
        for (int e = 0; e + w <= m; ++e)
        {
          const int last = e + w - 1;
          if (last % w == 0)
          {
            prefix = RGBA{ 0.0, 0.0, 0.0, 0.0 };
          }
          vtkPiecewiseCompositing::Under(prefix.data(), element[last].data());
          RGBA window = suffix[e];
          if (e % w != 0)
          {
            vtkPiecewiseCompositing::Under(window.data(), prefix.data());
          }
          if (dir == 0)
          {
            store(e, e + w, k, window);
          }
          else
          {
            store(m - e, m - e - w, k, window);
          }
        }
      }
    }
    progress = static_cast<double>(w + 1) / n;
    this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
  }
  this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  this->HasTables = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::LocateCell(
  double sf, double sb, int& i, int& j, double& fx, double& fy) const
{
  const int n = this->TableScalarResolution;
  const double x = std::min(std::max((sf - this->TableMinimumScalar) * this->ScalarScale, 0.0),
    static_cast<double>(n - 1));
  const double y = std::min(std::max((sb - this->TableMinimumScalar) * this->ScalarScale, 0.0),
    static_cast<double>(n - 1));
  i = std::min(static_cast<int>(x), n - 2);
  j = std::min(static_cast<int>(y), n - 2);
  fx = x - i;
  fy = y - j;
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::LookUp(double length, double sf, double sb, double rgba[4]) const
{
  int i, j;
  double fx, fy;
  this->LocateCell(sf, sb, i, j, fx, fy);
  this->LookUpCell(length, i, j, fx, fy, rgba);
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::LookUpCell(
  double length, int i, int j, double fx, double fy, double rgba[4]) const
{
  const int n = this->TableScalarResolution, nk = this->TableLengthResolution;
  const size_t corner[4] = { static_cast<size_t>(i) * n + j, static_cast<size_t>(i) * n + j + 1,
    static_cast<size_t>(i + 1) * n + j, static_cast<size_t>(i + 1) * n + j + 1 };
  const double w[4] = { (1.0 - fx) * (1.0 - fy), (1.0 - fx) * fy, fx * (1.0 - fy), fx * fy };
  double wt[4], tau = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    wt[c] = w[c] * this->MeanTau[corner[c]];
    tau += wt[c];
  }
  if (!(tau > 0.0))
  {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0;
    return;
  }
  const double alpha = Opacity(tau * length);

  // Linear in log l; thinner than the first sample: its C / alpha (the limit).
  const double z = (std::log(length) - this->LogMinimumLength) * this->LogLengthScale;
  int k = 0;
  double fz = 0.0;
  if (z >= nk - 1)
  {
    k = nk - 2;
    fz = 1.0;
  }
  else if (z > 0.0)
  {
    k = static_cast<int>(z);
    fz = z - k;
  }
  double rgb[3] = { 0.0, 0.0, 0.0 };
  for (int c = 0; c < 4; ++c)
  {
    if (wt[c] > 0.0)
    {
      const float* r = this->ColorPerOpacity.data() + (corner[c] * nk + k) * 3;
      const double a = wt[c] * (1.0 - fz), b = wt[c] * fz;
      rgb[0] += a * r[0] + b * r[3];
      rgb[1] += a * r[1] + b * r[4];
      rgb[2] += a * r[2] + b * r[5];
    }
  }
  const double scale = alpha / tau;
  rgba[0] = rgb[0] * scale;
  rgba[1] = rgb[1] * scale;
  rgba[2] = rgb[2] * scale;
  rgba[3] = alpha;
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::IntegrateExactly(
  double length, double sf, double sb, double acc[4]) const
{
  this->Functions[0].ForEachPiece(
    sf, sb, length, [acc](double l, const Value& front, const Value& back) {
      double piece[4];
      vtkPiecewiseKernels::Linear()(l, front, back, piece);
      vtkPiecewiseCompositing::Under(acc, piece);
    });
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::LookUpOrExact(
  double length, double sf, double sb, double acc[4]) const
{
  int i, j;
  double fx, fy;
  this->LocateCell(sf, sb, i, j, fx,
    fy); // once: the flag and the lookup share the cell
  if (!this->ExactCells.empty() &&
    this->ExactCells[static_cast<size_t>(i) * (this->TableScalarResolution - 1) + j])
  {
    this->IntegrateExactly(length, sf, sb, acc);
    return;
  }
  double rgba[4];
  this->LookUpCell(length, i, j, fx, fy, rgba);
  vtkPiecewiseCompositing::Under(acc, rgba);
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::IntegrateInside(
  double length, double sf, double sb, double acc[4]) const
{
  const double lmax = this->TableMaximumLength;
  if (length <= lmax)
  {
    this->LookUpOrExact(length, sf, sb, acc);
    return;
  }
  const double m = std::ceil(length / lmax);
  if (!(m <= MaximumSplit))
  {
    this->IntegrateExactly(length, sf, sb, acc);
    return;
  }
  const int parts = static_cast<int>(m);
  const double sub = length / parts, ds = (sb - sf) / parts;
  for (int p = 0; p < parts && acc[3] < vtkPiecewiseDetail::OpaqueAlpha; ++p)
  {
    const double a = sf + p * ds, b = (p + 1 == parts) ? sb : sf + (p + 1) * ds;
    this->LookUpOrExact(sub, a, b, acc);
  }
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::IntegrateSegment(
  double length, double sf, double sb, double acc[4]) const
{
  const double smin = this->TableMinimumScalar, smax = this->TableMaximumScalar;
  double rgba[4];
  if (sf == sb)
  {
    // Homogeneous (cell scalars): exact and cheaper than a lookup.
    ConstantPiece(length, this->Functions[0].Evaluate(sf), rgba);
    vtkPiecewiseCompositing::Under(acc, rgba);
    return;
  }
  if (sf >= smin && sf <= smax && sb >= smin && sb <= smax)
  {
    this->IntegrateInside(length, sf, sb, acc); // the common case
    return;
  }
  // Parameter u along the segment where it enters and leaves the range; the
  // parts before u0 and after u1 are outside, where the model is constant.
  const double inv = 1.0 / (sb - sf);
  const double ua = (smin - sf) * inv, ub = (smax - sf) * inv;
  const double u0 = std::min(std::max(std::min(ua, ub), 0.0), 1.0);
  const double u1 = std::min(std::max(std::max(ua, ub), 0.0), 1.0);
  if (u0 > 0.0)
  {
    ConstantPiece(u0 * length, this->Functions[0].Evaluate(sf), rgba);
    vtkPiecewiseCompositing::Under(acc, rgba);
  }
  if (u1 > u0)
  {
    auto clamp = [smin, smax](double v) { return std::min(std::max(v, smin), smax); };
    const double a = u0 > 0.0 ? (sb > sf ? smin : smax) : sf;
    const double b = u1 < 1.0 ? (sb > sf ? smax : smin) : sb;
    this->IntegrateInside((u1 - u0) * length, clamp(a), clamp(b), acc);
  }
  if (u1 < 1.0)
  {
    ConstantPiece((1.0 - u1) * length, this->Functions[0].Evaluate(sb), rgba);
    vtkPiecewiseCompositing::Under(acc, rgba);
  }
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::Integrate(vtkDoubleArray* lengths, vtkDataArray* nearScalars,
  vtkDataArray* farScalars, float color[4])
{
  if (!this->HasTables)
  {
    // Multi-component layouts: the exact path.
    this->IntegratePieces(vtkPiecewiseKernels::Linear(), lengths, nearScalars, farScalars, color);
    return;
  }
  auto segment = [this](double length, const double* sf, const double* sb, int nc, double acc[4]) {
    if (nc == 1)
    {
      this->IntegrateSegment(length, sf[0], sb[0], acc);
      return;
    }
    this->ForEachPiece(length, sf, sb, nc, [acc](double l, const Value& front, const Value& back) {
      double rgba[4];
      vtkPiecewiseKernels::Linear()(l, front, back, rgba);
      vtkPiecewiseCompositing::Under(acc, rgba);
    });
  };
  this->IntegrateWith(segment, lengths, nearScalars, farScalars, color);
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::Describe(vtkPiecewiseIntegratorDescription& d) const
{
  this->Superclass::Describe(d);
  d.TableScalarResolution = this->GetTableScalarResolution();
  d.TableLengthResolution = this->GetTableLengthResolution();
  if (d.Kernel == KERNEL_NONE)
  {
    return;
  }
  if (d.TableScalarResolution < 2 || d.TableLengthResolution < 2 || this->NumberOfExactCells > 0 ||
    this->DataLayout != SINGLE)
  {
    // No tables for this layout, or cells a TableTolerance left to the exact
    // path (which a lookup-only kernel cannot take): the exact kernel keeps
    // the tolerance.
    d.Kernel = KERNEL_LINEAR;
    d.KernelIsOwn = false;
    return;
  }
  d.MeanTauTable = &this->MeanTau;
  d.ColorPerOpacityTable = &this->ColorPerOpacity;
  this->GetTableScalarRange(d.TableScalarRange);
  d.TableLogMinimumLength = this->LogMinimumLength;
  d.TableLogLengthScale = this->LogLengthScale;
  d.TableMaximumLength = this->TableMaximumLength;
  d.LongestTabulatedSegment = MaximumSplit * this->TableMaximumLength;
}

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScalarResolution: " << this->ScalarResolution << "\n";
  os << indent << "LengthResolution: " << this->LengthResolution << "\n";
  os << indent << "MaximumLength: " << this->MaximumLength
     << (this->MaximumLength > 0.0 ? "" : " (automatic)") << "\n";
  os << indent << "TableTolerance: " << this->TableTolerance
     << (this->TableTolerance > 0.0 ? "" : " (resolutions as set)") << "\n";
  os << indent << "MaximumExactShare: " << this->MaximumExactShare << "\n";
  os << indent << "MeasurementBudget: " << this->MeasurementBudget << "\n";
  if (this->ChosenTolerance > 0.0 && this->HasTables)
  {
    os << indent << "TableError: " << this->TableError << "\n";
    os << indent << "MeasurementWork: " << this->MeasurementWork
       << (this->MeasurementLimited ? " (limited by the budget)" : "") << "\n";
    os << indent << "ExactCells: " << this->NumberOfExactCells << " (share of the scene's segments "
       << this->ExactShare << ")\n";
  }
  os << indent << "Tables: ";
  if (this->HasTables)
  {
    os << this->TableScalarResolution << "^2 x " << this->TableLengthResolution
       << ", scalars [" << this->TableMinimumScalar << ", " << this->TableMaximumScalar
       << "], lengths up to " << this->TableMaximumLength << ", " << this->GetTableMemory()
       << " bytes\n";
  }
  else
  {
    os << "none\n";
  }
}
