/**
 * @class   vtkPiecewiseProjectedTetrahedraMapper
 * @brief   Projected tetrahedra on OpenGL whose fragments are integrated by
 *          the Piecewise kernels.
 *
 * A vtkUnstructuredGridVolumeMapper for the OpenGL2 backend, usable wherever
 * vtkProjectedTetrahedraMapper is. Each tetrahedron covers its Shirley-Tuchman
 * footprint; rather than interpolating thickness and scalars linearly across
 * the footprint's triangles (not perspective-correct), the cell's faces that
 * face away from the eye are rasterised (they cover the footprint exactly
 * once) and each fragment intersects its eye ray with the cell's face
 * planes: exact entry and exit, the entry clamped at the near plane (so
 * cells crossing it are clipped, not dropped), and by barycentric
 * interpolation exact s_front and s_back; the length is measured in world
 * coordinates (the volume's matrix applied).
 *
 * Transfer-function nodes: each tetrahedron is cut at the iso-values of the
 * breakpoints of the integrator's model
 * (vtkPiecewiseRayIntegrator::GetTransferFunctionModel), simplified within
 * SlabTolerance, that fall inside its scalar range into convex slabs, each inside one interval of the model where
 * L and tau are linear; a fragment of a slab is then exactly one piece of the
 * C++ core's split (or, for dense maps, SlabMode: the cell is drawn whole and
 * each fragment walks the same intervals in the shader), integrated in GLSL
 * by the kernel of the integrator set with SetRayIntegrator():
 * - vtkPiecewiseHomogeneousIntegrator: Homogeneous;
 * - vtkPiecewiseLinearIntegrator: Linear, evaluated in the shader (power
 *   series, erfcx and Dawson as in vtkPiecewiseLinearKernel, in float, the
 *   special functions from Chebyshev fits of the C++ kernel's,
 *   vtkPiecewiseLinearKernelFits);
 * - vtkPiecewisePartialPreIntegrator: PsiTable, its shared beta table as a
 *   float 2-D texture with linear filtering (partial pre-integration);
 * - vtkPiecewisePreIntegrator: its (s_f, s_b, log l) tables as a 2-D and a
 *   3-D texture with linear filtering, the colour table weighted by T so
 *   that the hardware filter is the lookup's tau-weighted interpolation
 *   (full pre-integration; cells are not cut, the tables carry the nodes).
 *   A maximum length under 1/64 of the largest cell, and tables chosen
 *   from a TableTolerance that leave exact cells (GetNumberOfExactCells()
 *   > 0), are drawn with the Linear kernel instead: the C++ integrator is
 *   exact there and the shader has no per-cell exact path;
 * - vtkPiecewiseAdaptiveIntegrator, vtkPiecewiseReferenceIntegrator,
 *   vtkPiecewiseQuadratureIntegrator: the exact Linear kernel (they have no
 *   GPU kernel of their own; Linear is within float rounding of the
 *   reference, hence at least as accurate as each of them);
 * - any other integrator (VTK's own): refused with an error, nothing drawn.
 * Slabs where the model is transparent are not drawn. Default (no integrator
 * set): a vtkPiecewiseLinearIntegrator.
 *
 * Visibility: back to front by MPVO over the cells (exact for convex meshes
 * with an acyclic visibility graph; centroid order among unconstrained cells
 * and to break cycles; see Documentation/projected-tetrahedra.md), or VTK's
 * cell-centre order (SetVisibilitySortToCentroid); within a cell the slabs,
 * separated by parallel planes, in exact order. The adjacency is cached until
 * the input changes, the slabs until the model changes.
 *
 * Blending: premultiplied *over* into an RGBA32F framebuffer of the
 * renderer's size, then composited onto the render window with *over*. The
 * float image of the last render is read back at its end (GetFloatImage()).
 *
 * Opaque geometry: when the renderer has visible props other than volumes,
 * its depth buffer is copied before the volume is drawn (a multisampled one
 * resolved by a blit, one sample per pixel), and every segment
 * ends where its ray meets that depth (the exact point along the ray, with
 * the scalar there), as VTK's ray-cast mappers do with the z-buffer. The
 * float image is then the volume in front of the geometry.
 *
 * Input: any 3-D cells, split into tetrahedra exactly as
 * vtkPiecewiseRayCastImageFilter splits them (vtkCell::Triangulate, cached
 * until the input changes), so hexahedral and mixed meshes draw the filter's
 * image; 0- to 2-D cells, degenerate cells and cells with NaN scalars are
 * skipped with one warning; one-component point or cell
 * scalars (cell scalars: a constant field per cell), or dependent
 * components (IndependentComponents off), as vtkPiecewiseRayIntegrator reads
 * them: four (RGB direct, times 1/max of the type for integer arrays,
 * clamped at 0, and the opacity function of component 0 on the fourth; the
 * slabs follow the fourth component) or two (colour from the first through
 * the colour function, opacity from the second through the opacity
 * function; the slabs are cut at the breakpoints of both, each field's
 * iso-planes, so L and tau are linear on every slab). Independent
 * components and other counts are refused with an error.
 *
 * @sa vtkProjectedTetrahedraMapper vtkPiecewiseRayCastImageFilter
 * vtkPiecewiseLinearIntegrator
 */

#ifndef vtkPiecewiseProjectedTetrahedraMapper_h
#define vtkPiecewiseProjectedTetrahedraMapper_h

#include "PiecewiseRenderingOpenGLModule.h" // For export macro
#include "vtkPiecewiseRayIntegrator.h" // For the kernels
#include "vtkUnstructuredGridVolumeMapper.h"

#include <string> // For the last message

class vtkImageData;
class vtkUnstructuredGridVolumeRayIntegrator;

class PIECEWISERENDERINGOPENGL_EXPORT vtkPiecewiseProjectedTetrahedraMapper
  : public vtkUnstructuredGridVolumeMapper
{
public:
  static vtkPiecewiseProjectedTetrahedraMapper* New();
  vtkTypeMacro(vtkPiecewiseProjectedTetrahedraMapper, vtkUnstructuredGridVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The integrator whose kernel and transfer-function model the fragments
   * use (see the class documentation for the mapping). Default: a
   * vtkPiecewiseLinearIntegrator, made by the constructor (and again at
   * the next render after SetRayIntegrator(nullptr)).
   */
  virtual void SetRayIntegrator(vtkUnstructuredGridVolumeRayIntegrator*);
  vtkGetObjectMacro(RayIntegrator, vtkUnstructuredGridVolumeRayIntegrator);
  ///@}

  /// GPU kernels: one shader per vtkPiecewiseRayIntegrator::Kernel.
  enum
  {
    KERNEL_NONE = vtkPiecewiseRayIntegrator::KERNEL_NONE,
    KERNEL_HOMOGENEOUS = vtkPiecewiseRayIntegrator::KERNEL_HOMOGENEOUS,
    KERNEL_LINEAR = vtkPiecewiseRayIntegrator::KERNEL_LINEAR,
    KERNEL_PSI_TABLE = vtkPiecewiseRayIntegrator::KERNEL_PSI_TABLE,
    KERNEL_PRE_INTEGRATION = vtkPiecewiseRayIntegrator::KERNEL_PRE_INTEGRATION
  };

  ///@{
  /**
   * The pixel error the slabs may add to the integrator's own image
   * (vtkPiecewiseRayCastImageFilter with the same integrator), in final
   * premultiplied colour units: the integrator's transfer-function model is
   * simplified before the cells are cut, dropping breakpoints while L stays
   * within SlabTolerance / 2 and tau within a relative SlabTolerance /
   * (4 L_max) of it, which bounds the difference by SlabTolerance to first
   * order (Documentation/transfer-functions.md). A smooth 256-node preset
   * then needs tens of slabs per cell range instead of one per node; the
   * steps of a discretized map stay unless they are smaller than
   * SlabTolerance (ParaView's default map: steps of 1/255 to 2/255, so from
   * 4e-3 on its staircase is drawn as the line through it). 0 keeps every
   * breakpoint.
   * Default 5e-4 (1/8 of an 8-bit step, half the 1e-3 at which an image
   * is said to match).
   */
  vtkSetClampMacro(SlabTolerance, double, 0.0, 1.0);
  vtkGetMacro(SlabTolerance, double);
  ///@}

  /// Breakpoints of the (simplified) model the last render cut the cells at.
  vtkGetMacro(NumberOfSlabBreakpoints, int);

  enum
  {
    SLAB_MODE_AUTOMATIC = 0,
    SLAB_MODE_CUT = 1,
    SLAB_MODE_WALK = 2
  };
  ///@{
  /**
   * How a cell's fragments meet the (simplified) model's breakpoints with
   * one scalar component:
   * - SLAB_MODE_CUT: each cell is cut into slabs at the breakpoints, one
   *   interval of the model each, one fragment per slab and pixel (built
   *   once per model);
   * - SLAB_MODE_WALK: each cell is drawn whole and each fragment walks the
   *   intervals between its two scalars, the kernel once per interval
   *   crossed, composited front to back in the shader: the same pieces as
   *   the C++ core's split (the same image to float rounding, without the
   *   slabs' seams), one fragment per cell and pixel, one slab per cell to
   *   build whatever the map, but every cell drawn whole (its transparent
   *   parts too) and a heavier fragment;
   * - SLAB_MODE_AUTOMATIC (default): walk when cutting would make more than
   *   MaximumSlabsPerCell (6) slabs per drawn cell on average (dense maps,
   *   whose slabs cost more to build and draw than the walk), else cut.
   * Discretized colour maps walk their steps, and the pre-integration
   * kernel and two or four dependent components are cut (or whole), in
   * every mode. GetSlabMode() is the setting; GetNumberOfSlabs() shows
   * what the last render did.
   */
  vtkSetClampMacro(SlabMode, int, SLAB_MODE_AUTOMATIC, SLAB_MODE_WALK);
  vtkGetMacro(SlabMode, int);
  void SetSlabModeToAutomatic() { this->SetSlabMode(SLAB_MODE_AUTOMATIC); }
  void SetSlabModeToCut() { this->SetSlabMode(SLAB_MODE_CUT); }
  void SetSlabModeToWalk() { this->SetSlabMode(SLAB_MODE_WALK); }
  ///@}
  /// The automatic mode's threshold: cut slabs per drawn cell above which it walks.
  static constexpr double MaximumSlabsPerCell = 6.0;
  /// True when the last render walked the intervals (SlabMode), false when it cut.
  vtkGetMacro(LastWalked, bool);

  /**
   * The kernel used for `integrator`, as the integrator declares it
   * (vtkPiecewiseRayIntegrator::GetKernel(); KERNEL_NONE: not a Piecewise
   * integrator). A render may still fall back to KERNEL_LINEAR for an input
   * the integrator's tables do not serve (GetKernel() reports it).
   */
  static int GetKernelFor(vtkUnstructuredGridVolumeRayIntegrator* integrator);

  /// The kernel of the last render (KERNEL_NONE before or after a failure).
  vtkGetMacro(Kernel, int);

  enum
  {
    SORT_MPVO = 0,
    SORT_CENTROID = 1
  };

  ///@{
  /**
   * Visibility order: SORT_MPVO (default) or SORT_CENTROID (VTK's
   * cell-centre distance sort, for comparison).
   */
  vtkSetClampMacro(VisibilitySort, int, SORT_MPVO, SORT_CENTROID);
  vtkGetMacro(VisibilitySort, int);
  void SetVisibilitySortToMPVO() { this->SetVisibilitySort(SORT_MPVO); }
  void SetVisibilitySortToCentroid() { this->SetVisibilitySort(SORT_CENTROID); }
  ///@}

  /**
   * The float image of the last render: the renderer's size in pixels,
   * point scalars "RGBA", 4 floats, premultiplied linear RGBA of the volume
   * alone, row 0 at the bottom (the layout of vtkPiecewiseRayCastImageFilter's
   * output). Read back from the float framebuffer at the end of every render
   * (under 1 % of a frame), so it outlives the render window; empty when
   * the last render drew nothing (an empty input, a refused input, a
   * transparent model). From Python, piecewise.float_image_to_numpy(mapper)
   * gives it as an H x W x 4 array, top row first.
   */
  vtkImageData* GetFloatImage();

  /**
   * The last error or warning the mapper reported, prefixed "error: " or
   * "warning: " ("" when the last render reported none; the integrator's
   * own are its GetLastMessage()). Kept also when VTK's messages are not
   * displayed (vtkObject::GlobalWarningDisplayOff(), which vedo's Plotter
   * calls for the whole process).
   */
  const char* GetLastMessage() const { return this->LastMessage.c_str(); }

  /// Tetrahedra of the input the last render used (skipped cells excluded).
  vtkGetMacro(NumberOfTetrahedra, vtkIdType);

  /**
   * Convex pieces drawn by the last render: each tetrahedron cut at the
   * transfer-function breakpoints inside its scalar range (uncut for the
   * pre-integration kernel), transparent pieces dropped.
   */
  vtkGetMacro(NumberOfSlabs, vtkIdType);

  /// Cells the last MPVO sort had to place by the centroid fallback (cycles).
  vtkGetMacro(NumberOfForcedCells, vtkIdType);

  /// Seconds spent in the visibility sort by the last render.
  vtkGetMacro(LastSortTime, double);

  /**
   * Largest absolute error of the float Chebyshev fits of erfcx(x)(K + x)
   * and F(x)(K^2 + x^2)/x the Linear kernel uses, relative to the fitted
   * function, over a dense sample of x in [0, 1e6] (for tests).
   */
  static double GetSpecialFunctionFitError();

  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkPiecewiseProjectedTetrahedraMapper();
  ~vtkPiecewiseProjectedTetrahedraMapper() override;

  vtkUnstructuredGridVolumeRayIntegrator* RayIntegrator;
  double SlabTolerance;
  int SlabMode;
  bool LastWalked;
  int NumberOfSlabBreakpoints;
  int Kernel;
  int VisibilitySort;
  vtkIdType NumberOfTetrahedra;
  vtkIdType NumberOfSlabs;
  vtkIdType NumberOfForcedCells;
  double LastSortTime;
  std::string LastMessage;

private:
  class vtkInternals;
  vtkInternals* Internals;

  ///@{
  /**
   * The steps of Render(), in order; each hands on what it found in the
   * render's state, and a false return ends the render (after reporting
   * why, when it is an error).
   */
  struct vtkRenderState;
  bool ValidateInput(vtkRenderer* renderer, vtkVolume* volume, vtkRenderState& state);
  bool DescribeIntegrator(vtkVolume* volume, vtkRenderState& state);
  bool UpdateMesh(vtkRenderState& state);
  void ChooseKernel(vtkRenderState& state);
  void ChooseSlabModel(vtkRenderState& state);
  bool SetUpView(vtkRenderer* renderer, vtkVolume* volume, vtkRenderState& state);
  void SortSlabs(vtkRenderState& state);
  void PrepareKernelTables(vtkVolume* volume, vtkRenderState& state);
  void CaptureSceneDepth(vtkRenderer* renderer, vtkRenderState& state);
  bool ReadyProgram(vtkRenderState& state);
  void DrawSlabs(vtkRenderState& state);
  ///@}

  vtkPiecewiseProjectedTetrahedraMapper(const vtkPiecewiseProjectedTetrahedraMapper&) = delete;
  void operator=(const vtkPiecewiseProjectedTetrahedraMapper&) = delete;
};

#endif
