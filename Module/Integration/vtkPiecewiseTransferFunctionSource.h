/**
 * @file    vtkPiecewiseTransferFunctionSource.h
 * @brief   One VTK transfer function as vtkPiecewiseTransferFunction reads it.
 *
 * Private (not installed, not wrapped). Owns how the model sees VTK's
 * functions (colour, gray, opacity): VTK's own evaluation, and where and how
 * that evaluation can bend or jump (the structural breakpoints: nodes,
 * midpoints, clamp crossings, the bins of a discretized map), with the
 * shape between them. vtkPiecewiseTransferFunction::Build() then places its
 * breakpoints from these shapes and the tolerance.
 */

#ifndef vtkPiecewiseTransferFunctionSource_h
#define vtkPiecewiseTransferFunctionSource_h

#include "vtkPiecewiseTransferFunction.h" // For the breakpoint budget

#include <string>
#include <vector>

class vtkColorTransferFunction;
class vtkDiscretizableColorTransferFunction;
class vtkPiecewiseFunction;

namespace vtkPiecewiseTransferFunctionSource
{
/// Discretized maps with more values than this are refused: their steps are
/// the model, and the model has a budget.
constexpr long long MaximumSteps = vtkPiecewiseTransferFunction::MaximumRefinedBreakpoints;

/// How VTK's evaluation of one function behaves between two consecutive
/// structural breakpoints: ordered so that the union takes the maximum.
enum Shape : unsigned char
{
  Constant = 0, // steps, bins, sharpness > 0.99, outside the range
  Linear = 1,   // RGB (or a scalar) interpolated linearly, values in range
  Smooth = 2    // anything else: colour spaces, Hermite curves, log scale, clamps
};

/// One VTK function (colour, gray or opacity) as the model reads it.
struct Source
{
  vtkColorTransferFunction* Color = nullptr;
  vtkPiecewiseFunction* Function = nullptr;
  bool Quantized = false;
  // Points[k] ascending; Shapes[k] holds on (Points[k], Points[k + 1]);
  // outside [Points.front(), Points.back()] the function is constant.
  std::vector<double> Points;
  std::vector<unsigned char> Shapes;

  // LabCIEDE2000 colours between the nodes, sampled by VTK's own GetTable
  // once per node interval (SampledValues samples each): VTK builds the
  // colour path of an interval anew at every single GetColor (60 ms each in
  // 9.1) but once per GetTable call. Its colours are rounded to 8 bits, so
  // the samples' interpolation is as good as VTK's within the slack.
  static constexpr int SampledValues = 1025;
  std::vector<double> SampledNodes;
  std::vector<double> Samples; // 3 SampledValues per node interval

  /// Sample a LabCIEDE2000 colour function between its nodes (Samples).
  void Sample();
  /// VTK's value at s (from the samples where there are some).
  void Eval(double s, double out[3]) const;
  /// The shape at s, strictly between two of the points or outside them.
  int ShapeAt(double s) const;
  /// Add the interval from the last point to x with shape `shape`.
  void Add(double x, int shape);
  /// One node interval [x0, x1] of shape `shape`. VTK bends an interval at
  /// its midpoint parameter (a kink for sharpness 0 away from 0.5, the step
  /// for sharpness above 0.99, Diverging's white point), so the midpoint is
  /// a breakpoint unless the interval is a straight line or `bends` is false.
  void AddNodeInterval(double x0, double x1, double midpoint, bool logScale, int shape, bool bends);
  /// A node interval VTK interpolates linearly (with its midpoint kink)
  /// between raw node values y0 and y1 (`channels` of them), clamped to
  /// [lo, hi] afterwards: linear between the points where a channel crosses
  /// a limit, which become breakpoints, so the model stays exact.
  void AddLinearInterval(double x0, double x1, double midpoint, const double* y0,
    const double* y1, int channels, double lo, double hi);
  /// Where VTK puts an interval's midpoint parameter.
  static double MidpointOf(double x0, double x1, double midpoint, bool logScale);
  /// VTK's value at s inside an interval of the union whose middle is
  /// `mid`: a function constant there is read at `mid`, so that no point
  /// near a step's edge rounds into the neighbouring step; at its first
  /// node one double inside, where VTK's value is the clamped outside one.
  void EvalIn(double s, double mid, double out[3]) const;
  /// The next double after x toward `toward` (x itself where that is not finite).
  static double Nudge(double x, double toward);
};

/// A discretized colour map as VTK draws it: NumberOfValues constant bins
/// over the range (uniform in log10 under a log scale); false (and why) for
/// more bins than the model's budget.
bool ReadBins(vtkDiscretizableColorTransferFunction* f, Source& src, std::string& error);
/// A colour function's breakpoints and shapes; false (and why) for what
/// cannot be volume rendered (IndexedLookup).
bool ReadColor(vtkColorTransferFunction* f, Source& src, std::string& error);
/// A gray or opacity function's; `nonlinear`: its value is used through a
/// non-linear map (the per-unit-distance opacity model).
void ReadFunction(vtkPiecewiseFunction* f, bool opacity, bool nonlinear, Source& src);
} // namespace vtkPiecewiseTransferFunctionSource

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseTransferFunctionSource.h
