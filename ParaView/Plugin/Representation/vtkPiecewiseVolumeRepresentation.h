/**
 * @class   vtkPiecewiseVolumeRepresentation
 * @brief   ParaView's unstructured-grid volume representation, drawn by Piecewise.
 *
 * The representation behind ParaView's "Piecewise Volume" type (plugin
 * PiecewiseVolume). Everything ParaView's "Volume" representation does for
 * an unstructured grid (preprocessing, the colour and opacity maps it
 * shares with it, LOD, ordered compositing under MPI) is inherited; only
 * the mapper differs:
 *
 * - PiecewiseMode "Projected tetrahedra" (default):
 *   vtkPiecewiseProjectedTetrahedraMapper.
 * - PiecewiseMode "Ray cast": VTK's vtkUnstructuredGridVolumeRayCastMapper
 *   with vtkPiecewiseRayCastFunction (exact, watertight traversal).
 *
 * Both integrate with the integrator named by PiecewiseIntegrator (one of
 * vtkPiecewiseRayIntegrator's labels, default "Adaptive"). PiecewiseTolerance
 * (default 1/1024) is the integrator's pixel tolerance where it takes one
 * (vtkPiecewiseRayIntegrator::SetPixelTolerance: the Adaptive integrator's); the
 * projected-tetrahedra mapper's SlabTolerance is half of it, so that the two
 * errors together stay within it.
 *
 * Structured grids are accepted too (ParaView's StructuredGridRepresentation
 * offers the type as well): the inherited preprocessing splits their cells
 * into tetrahedra, as for ParaView's own structured-grid volume rendering.
 *
 * The inherited SelectMapper (ParaView's choice among its stock mappers) is
 * ignored: this representation draws with Piecewise's mappers only.
 *
 * @sa vtkPiecewiseProjectedTetrahedraMapper vtkPiecewiseRayCastFunction
 * vtkPiecewiseRayIntegrator
 */
#ifndef vtkPiecewiseVolumeRepresentation_h
#define vtkPiecewiseVolumeRepresentation_h

#include "PiecewiseParaViewRepresentationModule.h" // For export macro
#include "vtkNew.h"                                 // For members
#include "vtkSmartPointer.h"                        // For members
#include "vtkUnstructuredGridVolumeRepresentation.h"

#include <string> // For members

class vtkPiecewiseProjectedTetrahedraMapper;
class vtkPiecewiseRayCastFunction;
class vtkPiecewiseRayIntegrator;
class vtkUnstructuredGridVolumeRayCastMapper;

class PIECEWISEPARAVIEWREPRESENTATION_EXPORT vtkPiecewiseVolumeRepresentation
  : public vtkUnstructuredGridVolumeRepresentation
{
public:
  static vtkPiecewiseVolumeRepresentation* New();
  vtkTypeMacro(vtkPiecewiseVolumeRepresentation, vtkUnstructuredGridVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * "Projected tetrahedra" (default) or "Ray cast". An unknown mode is an
   * error and leaves the mode unchanged.
   */
  void SetPiecewiseMode(const char* mode);
  const char* GetPiecewiseMode() const { return this->PiecewiseMode.c_str(); }
  ///@}

  ///@{
  /**
   * The integrator, by a label or name of vtkPiecewiseRayIntegrator's
   * registry ("Adaptive" (default), "Linear", "Partial pre-integration",
   * "Pre-integration", "Homogeneous", "Quadrature", "Reference"). An
   * unknown name is an error and leaves the integrator unchanged.
   */
  void SetPiecewiseIntegrator(const char* name);
  const char* GetPiecewiseIntegrator() const { return this->PiecewiseIntegrator.c_str(); }
  ///@}

  ///@{
  /**
   * Pixel tolerance, in final premultiplied colour units: the integrator's
   * SetPixelTolerance (the Adaptive one's Tolerance), and twice the projected-tetrahedra mapper's
   * SlabTolerance. Default 1/1024; clamped to [1e-9, 1].
   */
  void SetPiecewiseTolerance(double tolerance);
  double GetPiecewiseTolerance() const { return this->PiecewiseTolerance; }
  ///@}

  /// Ignored (see the class description): ParaView's SelectMapper.
  void SetActiveVolumeMapper(const char*) override {}

  /// The two mappers and the integrator in use, for inspection.
  vtkPiecewiseProjectedTetrahedraMapper* GetProjectedTetrahedraMapper();
  vtkUnstructuredGridVolumeRayCastMapper* GetRayCastMapper();
  vtkPiecewiseRayIntegrator* GetRayIntegrator();

protected:
  vtkPiecewiseVolumeRepresentation();
  ~vtkPiecewiseVolumeRepresentation() override;

  /// Unstructured grids, structured grids and composites of them: ParaView's
  /// preprocessing splits every cell into tetrahedra.
  int FillInputPortInformation(int port, vtkInformation* info) override;

private:
  vtkPiecewiseVolumeRepresentation(const vtkPiecewiseVolumeRepresentation&) = delete;
  void operator=(const vtkPiecewiseVolumeRepresentation&) = delete;

  void ApplyTolerance();

  vtkSmartPointer<vtkPiecewiseProjectedTetrahedraMapper> ProjectedTetrahedra;
  vtkSmartPointer<vtkUnstructuredGridVolumeRayCastMapper> RayCast;
  vtkSmartPointer<vtkPiecewiseRayCastFunction> RayCastFunction;
  // One integrator per mapper: each initializes it for its own renders.
  vtkSmartPointer<vtkPiecewiseRayIntegrator> ProjectedTetrahedraIntegrator;
  vtkSmartPointer<vtkPiecewiseRayIntegrator> RayCastIntegrator;
  std::string PiecewiseMode;
  std::string PiecewiseIntegrator;
  double PiecewiseTolerance;
};

#endif
