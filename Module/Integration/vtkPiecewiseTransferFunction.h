/**
 * @class   vtkPiecewiseTransferFunction
 * @brief   Piecewise-linear model of one component's transfer functions.
 *
 * The shared transfer-function core of Piecewise: every integrator and every
 * mapper reads VTK's colour and opacity functions through this class and
 * nowhere else. Build() (main thread, once per Initialize) turns a
 * vtkColorTransferFunction (or gray vtkPiecewiseFunction) and a scalar
 * opacity vtkPiecewiseFunction into breakpoints x_j at which luminance
 * L = (r, g, b) and attenuation tau jump or bend; between two breakpoints all
 * four are linear in the scalar. The breakpoints are the union of the colour
 * and the opacity nodes, plus bisection points wherever VTK's own evaluation
 * (colour spaces HSV/Lab/Diverging, node midpoint and sharpness, log scale,
 * the per-unit-distance opacity model) is not linear within Tolerance.
 *
 * After Build() the object is immutable, so ForEachPiece() and Evaluate() are
 * re-entrant: one instance may be read by all mapper threads.
 *
 * Outside the node range the functions are clamped to the end values when
 * the VTK function clamps, else zero, exactly as vtkColorTransferFunction and
 * vtkPiecewiseFunction evaluate. A jump (for example the edge of a non-clamped
 * range, or a sharpness-1 node) is a breakpoint with different left and right
 * values.
 *
 * This is an internal API shared by the Piecewise modules, not a vtkObject.
 *
 * @sa vtkPiecewiseRayIntegrator
 */

#ifndef vtkPiecewiseTransferFunction_h
#define vtkPiecewiseTransferFunction_h

#include "PiecewiseIntegrationModule.h" // For export macro

#include <algorithm> // For std::upper_bound
#include <string>    // For error messages
#include <vector>    // For the breakpoints

class vtkColorTransferFunction;
class vtkPiecewiseFunction;

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseTransferFunction
{
public:
  /// How opacity TF values become an attenuation coefficient tau.
  enum OpacityModel
  {
    /// VTK's model: tau = opacity / unit distance, alpha = 1 - exp(-tau l).
    Extinction = 0,
    /// VTK's GPU image mappers: tau = -ln(1 - opacity) / unit distance, i.e.
    /// opacity is the alpha of a slab one unit distance thick.
    OpacityPerUnitDistance = 1
  };

  /// Luminance and attenuation at one point.
  struct Value
  {
    double L[3];
    double Tau;
  };

  /**
   * Build the model. Luminance comes from `color`, else `gray` (one colour
   * channel), else is zero; attenuation from `opacity`, else zero (the
   * dependent-component layouts use colour-only and opacity-only models).
   * Functions without nodes count as absent. `unitDistance` must be > 0 and
   * finite. Returns false and fills `error` when the input cannot be used;
   * the model is then empty (transparent everywhere).
   */
  bool Build(vtkColorTransferFunction* color, vtkPiecewiseFunction* gray,
    vtkPiecewiseFunction* opacity, double unitDistance, int opacityModel, double tolerance,
    std::string* error);

  /// Build from explicit nodes, for tests and tools: a piecewise-linear,
  /// clamped function with x sorted ascending (rgb and tau per node).
  bool BuildLinear(const std::vector<double>& x, const std::vector<Value>& values);

  /// Number of distinct breakpoints (0 when empty).
  int GetNumberOfBreakpoints() const { return static_cast<int>(this->X.size()); }
  double GetBreakpoint(int j) const { return this->X[j]; }
  /// True when nothing is emitted or absorbed anywhere.
  bool IsTransparent() const { return this->Transparent; }
  /// Largest tau anywhere (for table ranges and adaptive choices).
  double GetMaximumTau() const { return this->MaxTau; }
  /// Range of the breakpoints.
  double GetMinimumScalar() const { return this->X.empty() ? 0.0 : this->X.front(); }
  double GetMaximumScalar() const { return this->X.empty() ? 0.0 : this->X.back(); }

  /**
   * The model's value at scalar s (right-sided at a jump). NaN gives a
   * transparent value.
   */
  Value Evaluate(double s) const;

  /**
   * Split the segment running from scalar `sf` (front) to `sb` (back) over
   * `length` at every breakpoint strictly inside it and call
   * `piece(length_i, front, back)` front to back for each piece of positive
   * length; `front`/`back` are the model's values at the piece's ends, taken
   * from the side inside the piece. Scalars must be finite.
   */
  template <typename F>
  void ForEachPiece(double sf, double sb, double length, F&& piece) const;

  /// Index of the last breakpoint <= s, in [-1, n-1] (for multi-function
  /// splitting: locate once at a piece's midpoint, then ValueIn at its ends).
  int Locate(double s) const
  {
    return static_cast<int>(std::upper_bound(this->X.begin(), this->X.end(), s) - this->X.begin()) -
      1;
  }
  /// The model's linear expression on interval j (from Locate) evaluated at s.
  Value ValueIn(int j, double s) const
  {
    const int n = static_cast<int>(this->X.size());
    return j < 0 ? this->Left[0] : (j >= n - 1 ? this->Right[n - 1] : this->Lerp(j, s));
  }
  /// Call `f(u)` for every breakpoint strictly between sf and sb, with
  /// u = (x_j - sf) / (sb - sf) in (0, 1), in increasing u.
  template <typename F>
  void ForEachCrossing(double sf, double sb, F&& f) const
  {
    const int n = static_cast<int>(this->X.size());
    const double* x = this->X.data();
    if (n == 0 || !(sb != sf))
    {
      return;
    }
    const double inv = 1.0 / (sb - sf);
    if (sb > sf)
    {
      for (int j = static_cast<int>(std::upper_bound(x, x + n, sf) - x); j < n && x[j] < sb; ++j)
      {
        f((x[j] - sf) * inv);
      }
    }
    else
    {
      for (int j = static_cast<int>(std::lower_bound(x, x + n, sf) - x) - 1; j >= 0 && x[j] > sb;
           --j)
      {
        f((x[j] - sf) * inv);
      }
    }
  }

private:
  void Finish();
  // Value inside (x_{j}, x_{j+1}) at s, linear between Right[j] and Left[j+1].
  Value Lerp(int j, double s) const;
  static Value Blend(const Value& a, const Value& b, double t);

  std::vector<double> X;    // distinct breakpoints, ascending
  std::vector<Value> Left;  // value approaching X[j] from below
  std::vector<Value> Right; // value leaving X[j] upwards
  double MaxTau = 0.0;
  bool Transparent = true;
};

//------------------------------------------------------------------------------
inline vtkPiecewiseTransferFunction::Value vtkPiecewiseTransferFunction::Blend(
  const Value& a, const Value& b, double t)
{
  Value v;
  v.L[0] = a.L[0] + t * (b.L[0] - a.L[0]);
  v.L[1] = a.L[1] + t * (b.L[1] - a.L[1]);
  v.L[2] = a.L[2] + t * (b.L[2] - a.L[2]);
  v.Tau = a.Tau + t * (b.Tau - a.Tau);
  return v;
}

//------------------------------------------------------------------------------
inline vtkPiecewiseTransferFunction::Value vtkPiecewiseTransferFunction::Lerp(int j, double s) const
{
  const double x0 = this->X[j], x1 = this->X[j + 1];
  return Blend(this->Right[j], this->Left[j + 1], (s - x0) / (x1 - x0));
}

//------------------------------------------------------------------------------
inline vtkPiecewiseTransferFunction::Value vtkPiecewiseTransferFunction::Evaluate(double s) const
{
  const int n = static_cast<int>(this->X.size());
  if (n == 0 || !(s == s))
  {
    return Value{ { 0.0, 0.0, 0.0 }, 0.0 };
  }
  // j: last breakpoint <= s.
  const int j =
    static_cast<int>(std::upper_bound(this->X.begin(), this->X.end(), s) - this->X.begin()) - 1;
  if (j < 0)
  {
    return this->Left[0];
  }
  if (j == n - 1 || s == this->X[j])
  {
    return this->Right[j];
  }
  return this->Lerp(j, s);
}

//------------------------------------------------------------------------------
template <typename F>
void vtkPiecewiseTransferFunction::ForEachPiece(
  double sf, double sb, double length, F&& piece) const
{
  const int n = static_cast<int>(this->X.size());
  if (n == 0 || this->Transparent)
  {
    return;
  }
  const double* x = this->X.data();
  if (sb == sf)
  {
    const Value v = this->Evaluate(sf);
    piece(length, v, v);
    return;
  }
  const double inv = 1.0 / (sb - sf);
  double uPrev = 0.0;
  Value front, back;
  if (sb > sf)
  {
    // First breakpoint > sf; the front value is the one leaving sf upwards.
    int j = static_cast<int>(std::upper_bound(x, x + n, sf) - x);
    front = (j == 0) ? this->Left[0] : (j == n ? this->Right[n - 1] : this->Lerp(j - 1, sf));
    for (; j < n && x[j] < sb; ++j)
    {
      const double u = (x[j] - sf) * inv;
      if (u > uPrev)
      {
        piece((u - uPrev) * length, front, this->Left[j]);
      }
      front = this->Right[j];
      uPrev = u;
    }
    // Back value approaching sb from below.
    back = (j == 0) ? this->Left[0]
                    : (j == n ? this->Right[n - 1]
                              : (x[j] == sb ? this->Left[j] : this->Lerp(j - 1, sb)));
  }
  else
  {
    // Last breakpoint < sf; the front value is the one leaving sf downwards.
    int j = static_cast<int>(std::lower_bound(x, x + n, sf) - x) - 1;
    front = (j == n - 1) ? this->Right[n - 1] : (j < 0 ? this->Left[0] : this->Lerp(j, sf));
    for (; j >= 0 && x[j] > sb; --j)
    {
      const double u = (x[j] - sf) * inv;
      if (u > uPrev)
      {
        piece((u - uPrev) * length, front, this->Right[j]);
      }
      front = this->Left[j];
      uPrev = u;
    }
    back = (j == n - 1) ? this->Right[n - 1]
                        : (j < 0 ? this->Left[0]
                                 : (x[j] == sb ? this->Right[j] : this->Lerp(j, sb)));
  }
  if (uPrev < 1.0)
  {
    piece((1.0 - uPrev) * length, front, back);
  }
}

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseTransferFunction.h
