// Internal to PiecewiseToolsAtlas: one (regime, integrator) or (mesh, front
// end) run in the sandbox's children (PiecewiseAtlasBodies.cxx). Every ray or
// pixel comes back in the Outcome, a crash as its signal.
#ifndef PiecewiseAtlasBodies_h
#define PiecewiseAtlasBodies_h

#include "PiecewiseAtlas.h"
#include "PiecewiseAtlasRegimes.h"
#include "PiecewiseAtlasSandbox.h"

class vtkUnstructuredGrid;

namespace PiecewiseAtlas
{
/// The regime's rays through a fresh integrator of `info` (restarted after a
/// crash); with a Piecewise integrator also the twin regime's rays.
Outcome RunSegmentCase(const SegmentCase& c, const Integrator& info, int timeoutSeconds);

/// The case's image of `data` (m.Data or m.Twin) through
/// vtkPiecewiseRayCastImageFilter with `info`'s integrator.
Outcome RunMesh(
  const MeshCase& m, vtkUnstructuredGrid* data, const Integrator& info, int timeoutSeconds);

/// The case's image of `data` through front end `fe`, with the camera that
/// makes its rays the filter's.
Outcome RunMapper(
  const MeshCase& m, vtkUnstructuredGrid* data, const FrontEnd& fe, int timeoutSeconds);
} // namespace PiecewiseAtlas

#endif
