/**
 * @class   vtkPiecewiseRayIntegrator
 * @brief   Base of the Piecewise integrators: segments to pieces to colour.
 *
 * Owns what every Piecewise integrator shares: Initialize() validates the
 * volume, its property and the scalars and builds one
 * vtkPiecewiseTransferFunction per transfer function; Integrate() (in the
 * subclasses, through a template over their kernel) reads each segment's
 * length and end scalars, splits it at the transfer-function breakpoints into
 * pieces along which luminance L and attenuation tau are linear, integrates
 * each piece with the subclass's kernel and composites the pieces front to
 * back with *under*.
 *
 * Data handling (documented in Documentation/optical-model.md):
 * - one component, or any array the ZSweep mapper reduced to one value:
 *   component 0's transfer functions;
 * - independent components (up to 4): each component through its own
 *   functions, mixed as a sum of emitting and absorbing species:
 *   tau = sum_c w_c tau_c and L = sum_c w_c tau_c L_c / tau at the piece ends
 *   (w_c: the property's component weights);
 * - dependent, 2 components: colour from component 0 through the colour
 *   function, opacity from component 1 through the opacity function;
 * - dependent, 4 components: RGB taken from components 0-2 (integer types
 *   divided by their maximum), opacity from component 3 through the opacity
 *   function.
 *
 * Bad input gets a defined answer: NaN scalars make their segment
 * transparent (one warning per Initialize); segments with a non-positive or
 * non-finite length contribute nothing; a missing volume or property, an
 * empty transfer function or a unit distance <= 0 is reported with
 * vtkErrorMacro and the integrator then adds nothing to any ray.
 *
 * Initialize() runs on the main thread; Integrate() only reads, so one
 * instance serves all mapper threads.
 *
 * @sa vtkPiecewiseTransferFunction vtkPiecewiseLinearIntegrator
 */

#ifndef vtkPiecewiseRayIntegrator_h
#define vtkPiecewiseRayIntegrator_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkUnstructuredGridVolumeRayIntegrator.h"

#include "vtkPiecewiseIntegratorDescription.h" // For Describe()
#include "vtkPiecewiseTransferFunction.h"       // For the transfer-function core
#include "vtkWrappingHints.h"             // For VTK_NEWINSTANCE

#include <atomic> // For the once-per-Initialize warning
#include <string> // For the last message
#include <vector> // For the per-component functions

class vtkVolumeProperty;

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseRayIntegrator
  : public vtkUnstructuredGridVolumeRayIntegrator
{
public:
  vtkTypeMacro(vtkPiecewiseRayIntegrator, vtkUnstructuredGridVolumeRayIntegrator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum
  {
    /// VTK's model: tau = opacity / unit distance (the default).
    EXTINCTION = vtkPiecewiseTransferFunction::Extinction,
    /// VTK's GPU image mappers: tau = -ln(1 - opacity) / unit distance.
    OPACITY_PER_UNIT_DISTANCE = vtkPiecewiseTransferFunction::OpacityPerUnitDistance
  };

  ///@{
  /**
   * How opacity transfer-function values become attenuation. Default
   * EXTINCTION, so swapping a VTK integrator for a Piecewise one changes
   * accuracy, not the look.
   */
  vtkSetClampMacro(OpacityModel, int, EXTINCTION, OPACITY_PER_UNIT_DISTANCE);
  vtkGetMacro(OpacityModel, int);
  void SetOpacityModelToExtinction() { this->SetOpacityModel(EXTINCTION); }
  void SetOpacityModelToOpacityPerUnitDistance()
  {
    this->SetOpacityModel(OPACITY_PER_UNIT_DISTANCE);
  }
  ///@}

  ///@{
  /**
   * Largest deviation allowed between VTK's evaluation of the transfer
   * functions (colour spaces, midpoint/sharpness, log scale) and the
   * piecewise-linear model the kernels integrate, in colour and opacity
   * units. Functions that are linear between their nodes (RGB, midpoint 0.5,
   * sharpness 0) are modelled exactly whatever this is. Default 1e-6.
   */
  vtkSetClampMacro(TransferFunctionTolerance, double, 1e-12, 1.0);
  vtkGetMacro(TransferFunctionTolerance, double);
  ///@}

  /**
   * Validate the input and build the transfer-function model (rebuilt only
   * when the property, its functions, the scalars' layout or this object
   * changed).
   */
  void Initialize(vtkVolume* volume, vtkDataArray* scalars) override;

  /// False when the last Initialize() failed (the integrator is transparent).
  bool IsValid() const { return this->Valid; }

  /**
   * The accumulated alpha at and past which Integrate() adds nothing (it
   * returns at once for a colour whose alpha, as a double, is at least
   * this): 1 - 1e-9, where nothing behind can change a float pixel, unless
   * the integrator's tolerance lets it drop the ray's tail sooner
   * (vtkPiecewiseAdaptiveIntegrator). Ray casters that feed one ray's
   * segments batch by batch stop finding segments there (the same image,
   * bit for bit). Valid once Initialize() has run.
   */
  virtual double GetStopAlpha() const;

  /**
   * True when Integrate() adds exactly nothing, bit for bit, for every
   * segment of one-component scalars whose two ends lie in [lo, hi],
   * whatever its length: the model's attenuation is 0 there. Ray casters
   * skip the cells whose scalars all lie in such a range
   * (vtkPiecewiseRayCastImageFilter). False when the integrator cannot
   * promise it (more than one component, an invalid Initialize(), full
   * pre-integration's tables). Valid once Initialize() has run.
   */
  virtual bool IsClear(double lo, double hi) const;

  /**
   * The last error or warning this integrator reported, prefixed "error: "
   * or "warning: " ("" when Initialize() reported none). Kept also when VTK's
   * messages are not displayed (vtkObject::GlobalWarningDisplayOff(), which
   * vedo's Plotter calls for the whole process).
   */
  const char* GetLastMessage() const { return this->LastMessage.c_str(); }

  ///@{
  /**
   * One accuracy control for whichever integrator a user interface offers:
   * the absolute colour error (final colour units) every pixel is to stay
   * within. Integrators with such a control take it
   * (vtkPiecewiseAdaptiveIntegrator: its Tolerance) and AcceptsPixelTolerance()
   * is true for them; the others have their kernel's fixed bound
   * (GetIntegratorBound) and ignore it. Default: not accepted, ignored.
   */
  virtual bool AcceptsPixelTolerance() const { return false; }
  virtual void SetPixelTolerance(double vtkNotUsed(tolerance)) {}
  ///@}

  ///@{
  /**
   * The Piecewise integrators by name: "Adaptive", "Homogeneous", "Linear",
   * "PartialPre", "Pre", "Quadrature", "Reference" (the class name without
   * vtkPiecewise...Integrator; the full class names are accepted too, and
   * the labels user interfaces show: "Partial pre-integration",
   * "Pre-integration"). NewByName() returns a new instance (the caller owns
   * it) or nullptr for an unknown name; GetNumberOfIntegratorNames(),
   * GetIntegratorName(i) and GetIntegratorLabel(i) list them, and
   * GetIntegratorBound(i) states each one's documented error bound at its
   * defaults (Documentation/integrators.md). This is the one list of the
   * integrators: a new one added here appears in the tests, the fuzzer, the
   * tools, Python and the ParaView plugin. Its kernel for mappers is the
   * instance's GetKernel().
   */
  VTK_NEWINSTANCE static vtkPiecewiseRayIntegrator* NewByName(const char* name);
  static int GetNumberOfIntegratorNames();
  static const char* GetIntegratorName(int i);
  static const char* GetIntegratorLabel(int i);
  static const char* GetIntegratorBound(int i);
  ///@}

  /// The model of component `c` (valid after Initialize()).
  const vtkPiecewiseTransferFunction* GetTransferFunctionModel(int c) const;

  /// How Initialize() read the scalars (Data handling above).
  enum Layout
  {
    SINGLE,
    INDEPENDENT,
    DEPENDENT_LA,  // luminance (colour TF of comp 0) + alpha (opacity TF of comp 1)
    DEPENDENT_RGBA // RGB direct + alpha (opacity TF of comp 3)
  };

  /// The piece kernels a mapper may run in place of Integrate() (the PT mapper's shaders).
  enum Kernel
  {
    KERNEL_NONE = 0,
    KERNEL_HOMOGENEOUS,
    KERNEL_LINEAR,
    KERNEL_PSI_TABLE,
    KERNEL_PRE_INTEGRATION
  };

  /**
   * The kernel that reproduces this integrator's pieces, as the class
   * declares it: its own, or KERNEL_LINEAR (the exact integral) standing in
   * for one without a closed form (GetKernelIsOwn() false). Describe() may
   * narrow it once the input is known (pre-integration without tables for
   * the input, say). KERNEL_NONE here.
   */
  virtual int GetKernel() const { return KERNEL_NONE; }
  /// False when GetKernel() stands in for the integrator's own kernel.
  virtual bool GetKernelIsOwn() const { return true; }

#ifndef __VTK_WRAP__
  /**
   * What a mapper needs to reproduce Integrate() for the last Initialize():
   * layout, models, kernel, tables and limits. Subclasses with tables add
   * them (and may narrow the kernel) after calling this.
   */
  virtual void Describe(vtkPiecewiseIntegratorDescription& description) const;
#endif

protected:
  vtkPiecewiseRayIntegrator();
  ~vtkPiecewiseRayIntegrator() override;

  /**
   * Hook for subclasses: build kernel state (tables) after the model was
   * (re)built or when `modelChanged` is false but Initialize was called
   * again. Return false after reporting an error to make the integrator
   * transparent.
   */
  virtual bool InitializeKernel(vtkVolume* volume, bool modelChanged);

  /// Tolerance used to build the model; the reference integrator tightens it.
  virtual double GetBuildTolerance() { return this->TransferFunctionTolerance; }

  /**
   * An upper bound on the length of any segment of the volume's mapper
   * input: its longest cell bounding-box diagonal (no chord of a cell is
   * longer), cached on the data set and its MTime. 0 when the volume has no
   * mapper or the input no cells (the length is then unknown).
   */
  double GetLongestCellChord(vtkVolume* volume);

  /// The largest luminance of the models (valid once the model is built).
  double GetModelMaximumLuminance() const;

  /**
   * An upper bound on the optical depth of any piece of this scene: the
   * models' largest tau times GetLongestCellChord(); HUGE_VAL when the chord
   * is unknown.
   */
  double GetMaximumOpticalDepth(vtkVolume* volume);

  /// Called once per segment whose NaN scalars made it transparent.
  void WarnNaN();

  /**
   * The Integrate() loop, written once (vtkPiecewiseRayIntegratorImpl.h):
   * reads the arrays in their own type, drops invalid segments, and calls
   * `segment(length, frontScalars, backScalars, nc, rgba)` per valid segment,
   * where rgba is the premultiplied colour accumulated in front, updated by
   * the call with *under*; stops once the ray is opaque, or once its alpha
   * reaches `stopAlpha` (an integrator whose tolerance makes the rest of the
   * ray negligible: one test per segment either way).
   */
  template <typename SegmentFunction>
  void IntegrateWith(SegmentFunction& segment, vtkDoubleArray* lengths, vtkDataArray* nearScalars,
    vtkDataArray* farScalars, float color[4], double stopAlpha = 1.0);

  /**
   * The standard segment function: split at the breakpoints of every model
   * (per the data layout), then `kernel(length, front, back, rgba)` per piece,
   * composited with *under*. A piece of one colour (a discretized map's bin)
   * is L alpha whatever the kernel (vtkPiecewiseKernels::OneColourPiece)
   * unless `OneColour` is false (the reference, which checks that).
   */
  template <bool OneColour = true, typename PieceKernel>
  void IntegratePieces(const PieceKernel& kernel, vtkDoubleArray* lengths,
    vtkDataArray* nearScalars, vtkDataArray* farScalars, float color[4]);

  /**
   * Split one segment into pieces per the data layout and call
   * `piece(length, front, back)` front to back.
   */
  template <typename PieceFunction>
  void ForEachPiece(double length, const double* sf, const double* sb, int nc,
    PieceFunction&& piece) const;
  /// The same, with a segment loop's cursor for the single-model case
  /// (vtkPiecewiseTransferFunction::Cursor; the same pieces and bits).
  template <typename PieceFunction>
  void ForEachPiece(double length, const double* sf, const double* sb, int nc,
    PieceFunction&& piece, vtkPiecewiseTransferFunction::Cursor& cursor) const;

  /// ForEachPiece for several components (out of line: the rare case).
  template <typename PieceFunction>
  void ForEachPieceMulti(double length, const double* sf, const double* sb, int nc,
    PieceFunction&& piece) const;

  /// L and tau at one point of scalar space (all components), per the layout.
  vtkPiecewiseTransferFunction::Value EvaluatePoint(const double* s, int nc) const;

  /// One model and the data component it reads.
  struct Channel
  {
    const vtkPiecewiseTransferFunction* F;
    int C;
  };
  int GetChannels(int nc, Channel channels[4]) const;
  /// The layout's mixing rule: per-channel values (and the scalars) -> L, tau.
  vtkPiecewiseTransferFunction::Value Combine(
    const vtkPiecewiseTransferFunction::Value* perChannel, const double* s, int nc) const;

  int OpacityModel;
  double TransferFunctionTolerance;

  // State built by Initialize; read-only during Integrate.
  bool Valid;
  int DataLayout;
  int NumberOfComponents;
  double ComponentWeights[4];
  double ColorScale; // DEPENDENT_RGBA: 1 / (integer type maximum) or 1
  // SINGLE/INDEPENDENT: one model per component. DEPENDENT_LA: [0] colour of
  // comp 0, [1] opacity of comp 1. DEPENDENT_RGBA: [0] opacity of comp 3.
  std::vector<vtkPiecewiseTransferFunction> Functions;

private:
  bool BuildModel(vtkVolume* volume, vtkDataArray* scalars);

  // SINGLE with a discretized colour map: its steps and the opacity alone
  // (Describe()'s StepColors, StepRange, StepOpacityModel).
  bool HasSteps = false;
  std::vector<float> StepColors;
  double StepRange[2] = { 0.0, 1.0 };
  vtkPiecewiseTransferFunction StepOpacity;

  std::atomic<bool> NaNWarned;
  std::string LastMessage;
  const void* ChordDataSet = nullptr; // identity only, never dereferenced
  vtkMTimeType ChordDataSetTime = 0;
  double LongestChord = 0.0;
  vtkMTimeType ModelKey;
  int ModelScalarType;
  int ModelComponents;

  vtkPiecewiseRayIntegrator(const vtkPiecewiseRayIntegrator&) = delete;
  void operator=(const vtkPiecewiseRayIntegrator&) = delete;
};

#endif
