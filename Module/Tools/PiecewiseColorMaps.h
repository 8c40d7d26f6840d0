/**
 * @file   PiecewiseColorMaps.h
 * @brief  The colour maps people use, for the tools and tests (not installed).
 *
 * Named maps built as their applications build them, stretched over a
 * scalar range, and ParaView preset files read as ParaView reads them:
 * - `paraview`: ParaView 5.11's default, "Cool to Warm" (3 nodes, Diverging
 *   colour space) in a vtkDiscretizableColorTransferFunction with Discretize
 *   on and 256 values, and ParaView's default opacity, a ramp from 0 to 1;
 * - `cool-to-warm`: the same colours, continuous;
 * - `viridis`, `inferno`: ParaView 5.11's 256-node matplotlib presets
 *   (Diverging colour space, as ParaView 5.11 ships them);
 * - `cividis`: 256 nodes, Lab; `blue-orange`: 46 nodes, Lab;
 * - `turbo`: 256 nodes, RGB; `jet`: 7 nodes, RGB;
 * - `rainbow-hsv`: "Blue to Red Rainbow", HSV; `spectrum-step`: the Step
 *   colour space;
 * - `vedo`: 64 RGB nodes sampled from Viridis, as vedo's Volume.color()
 *   builds a named colour map;
 * - `FILE.json:NAME`: preset NAME of a ParaView preset file (`FILE.json`
 *   alone: its first preset).
 * The presets are ParaView 5.11's (Remoting/Views/ColorMaps.json), copied
 * into Module/Tools/ColorMapPresets.json with their origin and licence noted
 * in Module/Tools/README.md. Except `paraview`, a map sets the colour only.
 */
#ifndef PiecewiseColorMaps_h
#define PiecewiseColorMaps_h

#include <string>
#include <vector>

class vtkVolumeProperty;

namespace PiecewiseColorMaps
{
/// The built-in names, in the order of the tools' help.
std::vector<std::string> Names();

/**
 * Give `property` (component 0) the colour map `name` over [lo, hi].
 * "default" (or empty) leaves the property as it is. False with a one-line
 * `error` for an unknown name, an unreadable file or a missing preset.
 */
bool Apply(const std::string& name, double lo, double hi, vtkVolumeProperty* property,
  std::string& error);
} // namespace PiecewiseColorMaps

#endif
