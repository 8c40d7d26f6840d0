/**
 * @class   vtkPiecewiseSceneSource
 * @brief   The generated default scene: a tetrahedral mesh with a smooth field.
 *
 * Produces a conforming tetrahedral mesh of the cube [-1, 1]^3 (each of
 * Resolution^3 hexahedra split into six tetrahedra along its main diagonal,
 * the same way everywhere) with a point array "Field" in [0, 1]:
 * exp(-2 r^2) (0.6 + 0.4 sin(3x + 2y - z)). It needs no download and no
 * dataset, so tests, the demo and the benchmark can always run it.
 *
 * ConfigureProperty() sets up the matching default transfer functions: colour
 * and opacity nodes that do not line up, and a narrow opacity spike — the
 * case VTK's Linear and PartialPreIntegration integrators get wrong.
 *
 * @sa vtkPiecewiseLinearIntegrator
 */

#ifndef vtkPiecewiseSceneSource_h
#define vtkPiecewiseSceneSource_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkUnstructuredGridAlgorithm.h"

class vtkVolumeProperty;

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseSceneSource : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkPiecewiseSceneSource* New();
  vtkTypeMacro(vtkPiecewiseSceneSource, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Hexahedra per axis (each becomes 6 tetrahedra). Default 16, at least 1.
   */
  vtkSetClampMacro(Resolution, int, 1, 512);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Store the field as cell data (the value at each cell's centroid) instead
   * of point data. Default off.
   */
  vtkSetMacro(CellScalars, bool);
  vtkGetMacro(CellScalars, bool);
  vtkBooleanMacro(CellScalars, bool);
  ///@}

  /// The analytic field sampled at the mesh points.
  static double Field(double x, double y, double z);

  /**
   * Give `property` the default scene's transfer functions (RGB colour nodes
   * at 0, 0.3, 0.65, 1; opacity nodes at 0.1, 0.45, 0.9 and a spike at 0.7)
   * and a scalar opacity unit distance of 0.2.
   */
  static void ConfigureProperty(vtkVolumeProperty* property);

  /**
   * The same transfer functions stretched over the scalar range [lo, hi],
   * with the given unit distance: the default transfer function for any
   * dataset (the benchmark and the real-data tests use it).
   */
  static void ConfigureProperty(
    vtkVolumeProperty* property, double lo, double hi, double unitDistance);

protected:
  vtkPiecewiseSceneSource();
  ~vtkPiecewiseSceneSource() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Resolution;
  bool CellScalars;

private:
  vtkPiecewiseSceneSource(const vtkPiecewiseSceneSource&) = delete;
  void operator=(const vtkPiecewiseSceneSource&) = delete;
};

#endif
