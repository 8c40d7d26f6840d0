// Internal to PiecewiseToolsAtlas: what a regime is. The tables themselves
// are in PiecewiseAtlasSegmentRegimes.cxx (per-segment regimes and the chart's
// sweeps) and PiecewiseAtlasMeshRegimes.cxx (meshes and VTK's front ends).
#ifndef PiecewiseAtlasRegimes_h
#define PiecewiseAtlasRegimes_h

#include "PiecewiseAtlas.h"

#include "vtkPiecewiseRayIntegrator.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkUnstructuredGrid;
class vtkVolumeProperty;

namespace PiecewiseAtlas
{
/// One segment: length, and the scalars (up to 4 components) at its ends.
struct Segment
{
  double Length;
  double Front[4];
  double Back[4];
};
using Ray = std::vector<Segment>;

/// A one-component segment.
inline Segment Seg(double length, double front, double back)
{
  return Segment{ length, { front, 0, 0, 0 }, { back, 0, 0, 0 } };
}

/// An analytic piecewise-linear transfer function: the regime's property is
/// made from it (Apply), and the homogeneous and partial pre-integration
/// bounds are computed from it (At, Bounds: PiecewiseAtlasChecks.cxx).
struct LinearTF
{
  std::vector<double> CX;                // colour nodes
  std::vector<std::array<double, 3>> C;  // their RGB
  std::vector<double> OX, O;             // opacity nodes and values
  double Unit = 1.0;                     // ScalarOpacityUnitDistance
  bool Clamp = true;                     // clamping of both functions

  /// Sets `component`'s colour, opacity and unit distance of `p`.
  void Apply(vtkVolumeProperty* p, int component = 0) const;
  /// Linear interpolation of v (stride apart) over nodes x at s; outside the
  /// nodes the end value when clamping, else 0.
  static double Interp(
    const std::vector<double>& x, const double* v, int stride, double s, bool clamp);
  /// The value at s (RGB, tau); `side` < 0 takes the limit from below, > 0
  /// from above (the functions jump at the range ends when clamping is off).
  std::array<double, 4> At(double s, int side = 0) const;
  /// Over one ray: hb[c] = sum_i T_i (t_i/12) alpha_i |L_b,c - L_f,c| (the
  /// homogeneous kernel's bound), light = sum_i T_i alpha_i.
  void Bounds(const Ray& ray, double hb[3], double& light) const;
};

/// Colour and opacity nodes that do not line up, with a narrow spike (the
/// regimes' ordinary transfer function; PiecewiseAtlasSegmentRegimes.cxx).
std::shared_ptr<LinearTF> Mixed();

/// A per-segment regime.
struct SegmentCase
{
  std::string Group, Name, Defined;
  std::function<void(vtkVolumeProperty*)> Property;
  std::shared_ptr<LinearTF> Analytic; // for the homogeneous/partial bounds; null: none
  double Lmax = 1.0;
  int ScalarType = VTK_DOUBLE;
  int Components = 1;
  int OpacityModel = vtkPiecewiseRayIntegrator::EXTINCTION;
  std::vector<Ray> Rays;
  // Defined answers, asserted for the Piecewise integrators:
  bool ExpectTransparent = false; // every ray exactly 0
  bool ExpectInvalid = false;     // IsValid() false after Initialize
  int ExpectErrors = 0;           // ErrorEvents over Initialize + all rays
  int ExpectWarnings = 0;         // WarningEvents over Initialize + all rays
  bool CompareToReference = true;
  bool VtkComparable = true; // false: VTK has no such model (sanity only)
  // A twin regime whose results must be the same, ray by ray, per integrator.
  std::shared_ptr<SegmentCase> Twin;
  // Absolute, plus the same relative: the same integrator on an equivalent
  // input differs by float rounding only.
  double TwinTolerance = 1e-6;
  std::string TwinText;
  bool ChartOnly = false; // the tau*l sweeps of the chart: not a table row
};

/// The per-segment regimes in table order, then the chart's two sweeps
/// (ChartOnly: "equal ends" and "2:1", `chartPerDecade` points per decade).
std::vector<SegmentCase> SegmentCases(int chartPerDecade);

/// An axis-aligned box of constant opacity (the analytic chord's mesh).
struct Box
{
  double Lo[3], Hi[3];
};

/// A mesh regime: a small image of a mesh through the filter and the mappers.
struct MeshCase
{
  std::string Name, Defined;
  vtkSmartPointer<vtkUnstructuredGrid> Data;
  std::function<void(vtkVolumeProperty*)> Property;
  double Lmax = 1.0;
  bool Parallel = true;
  double Position[3], Focal[3], Up[3];
  double Scale = 1.0, Angle = 40.0;
  int Size = 16;
  bool ExpectZero = false;
  int ExpectFilterErrors = 0;
  bool ConstantPieces = false; // point scalars constant or cell scalars: every kernel exact
  std::vector<Box> Boxes;      // constant opacity: alpha = 1 - exp(-Tau * chord)
  double Tau = 0.0;
  vtkSmartPointer<vtkUnstructuredGrid> Twin; // image must be the same
  std::string TwinText;
};

/// The mesh regimes in table order.
std::vector<MeshCase> MeshCases();

/// The columns of the mapper table: Piecewise's exact linear integrator in
/// each front end (any difference to the reference is the front end's), and
/// VTK's linear integrator in VTK's two front ends for comparison.
std::vector<FrontEnd> FrontEnds();
} // namespace PiecewiseAtlas

#endif
