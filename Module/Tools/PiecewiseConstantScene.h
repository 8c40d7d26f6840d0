// The constant-opacity scene of the analytic chords, shared by the atlas's
// mesh regimes and the ray-cast tests (TestPiecewiseRayCastImageFilter,
// TestPiecewiseRayCastFunction): the generated cube with its field made
// constant, its property, and the analytic rays and chords that give every
// pixel's alpha exactly.
#ifndef PiecewiseConstantScene_h
#define PiecewiseConstantScene_h

#include "vtkSmartPointer.h"

class vtkUnstructuredGrid;
class vtkVolumeProperty;

namespace PiecewiseScene
{
/// A copy of vtkPiecewiseSceneSource's output at resolution n (its field as
/// point or cell scalars).
vtkSmartPointer<vtkUnstructuredGrid> GeneratedScene(int n, bool cells);

/// The constant-opacity scene of the analytic chords: white
/// emission and opacity ConstantTau per unit distance 1 (ConstantProperty) on
/// the generated cube [-1, 1]^3 at resolution n with its field replaced by
/// the constant 0.5, point or cell scalars (ConstantScene). A ray's alpha is
/// 1 - exp(-ConstantTau * chord) (vtkPiecewiseRayIntegrator::EXTINCTION).
constexpr double ConstantTau = 0.8;
vtkSmartPointer<vtkUnstructuredGrid> ConstantScene(int n, bool cells = false);
void ConstantProperty(vtkVolumeProperty* p);

/// The ray of pixel (i, j) of a w x h image as vtkPiecewiseRayCastImageFilter
/// casts it, from the camera's parameters (not its matrices): a parallel
/// camera of the given parallel scale, else a perspective one of the given
/// view angle (degrees); d is unit.
void PixelRay(const double position[3], const double focal[3], const double up[3],
  bool parallel, double scaleOrAngle, int w, int h, int i, int j, double o[3], double d[3]);
/// The length of the part t >= 0 of the ray o + t d inside the box [lo, hi].
double Chord(const double o[3], const double d[3], const double lo[3], const double hi[3]);

} // namespace PiecewiseScene

#endif
