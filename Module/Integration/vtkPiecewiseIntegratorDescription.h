/**
 * @class   vtkPiecewiseIntegratorDescription
 * @brief   What a mapper needs to reproduce a Piecewise integrator's segments.
 *
 * A plain value, filled by vtkPiecewiseRayIntegrator::Describe() after
 * Initialize(): the data layout the model was built for, the models
 * themselves, the piece kernel that reproduces the integrator (its own, or
 * the exact linear kernel standing in for one without a closed form), views
 * of its tables and the limits the kernels keep. A mapper that draws with
 * its own kernels (vtkPiecewiseProjectedTetrahedraMapper's shaders) reads
 * only this: it never asks which integrator it holds, and a new integrator
 * needs no mapper change as long as it names one of these kernels.
 *
 * Pointers refer to the integrator's state; they stay valid until its next
 * Initialize() or its destruction. Not wrapped.
 *
 * @sa vtkPiecewiseRayIntegrator
 */

#ifndef vtkPiecewiseIntegratorDescription_h
#define vtkPiecewiseIntegratorDescription_h

#include <memory> // For the shared Psi table
#include <vector> // For the table views

class vtkPiecewiseTransferFunction;

struct vtkPiecewiseIntegratorDescription
{
  /// The piece kernel (vtkPiecewiseRayIntegrator::KERNEL_*).
  int Kernel = 0;
  /// False when the exact linear kernel stands in for the integrator's own
  /// (the drawn image is then the exact integral, which the integrator
  /// approximates within its documented bound).
  bool KernelIsOwn = true;

  /// vtkPiecewiseRayIntegrator::Layout of the scalars the model was built for.
  int DataLayout = 0;
  int NumberOfComponents = 0;
  /// DEPENDENT_RGBA: the factor from stored colour values to [0, 1].
  double ColorScale = 1.0;
  /// The opacity's model (component 0, 1 for DEPENDENT_LA, 3 for
  /// DEPENDENT_RGBA) and, for DEPENDENT_LA, the colour's (else nullptr).
  const vtkPiecewiseTransferFunction* OpacityModel = nullptr;
  const vtkPiecewiseTransferFunction* ColorModel = nullptr;
  ///@{
  /**
   * SINGLE with a discretized colour map
   * (vtkPiecewiseTransferFunction::GetColorSteps): its bin colours (RGB,
   * NumberOfValues of them over StepRange) and the opacity's own model, for
   * a mapper that walks the steps itself instead of cutting at each of them
   * (the colour is constant between two bin edges). nullptr otherwise.
   */
  const std::vector<float>* StepColors = nullptr;
  double StepRange[2] = { 0.0, 1.0 };
  const vtkPiecewiseTransferFunction* StepOpacityModel = nullptr;
  ///@}

  /// Attenuation kept finite in float storage (tables, vertex data): the
  /// per-unit-distance model maps opacity 1 to infinity, and inf * 0 weights
  /// would be NaN; beyond this a piece is opaque anyway.
  static constexpr double MaximumStoredTau = 1e30;

  ///@{
  /// KERNEL_PSI_TABLE: the shared Psi table in use, TableSize[0] rows along
  /// the mean depth, TableSize[1] columns along the depth ratio.
  std::shared_ptr<const std::vector<float>> PsiTable;
  int PsiTableSize[2] = { 0, 0 };
  ///@}

  ///@{
  /**
   * KERNEL_PRE_INTEGRATION: the tables (layout documented at
   * vtkPiecewisePreIntegrator::GetMeanTauTable()), their axes, and the
   * longest segment the tables serve: longer ones are integrated exactly, so
   * a mapper whose segments can be longer must use KERNEL_LINEAR.
   */
  const std::vector<float>* MeanTauTable = nullptr;
  const std::vector<float>* ColorPerOpacityTable = nullptr;
  int TableScalarResolution = 0;
  int TableLengthResolution = 0;
  double TableScalarRange[2] = { 0.0, 1.0 };
  double TableLogMinimumLength = 0.0;
  double TableLogLengthScale = 1.0;
  double TableMaximumLength = 0.0;
  double LongestTabulatedSegment = 0.0;
  ///@}
};

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseIntegratorDescription.h
