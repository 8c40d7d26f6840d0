#include "vtkPiecewiseProjectedTetrahedraMapper.h"

#include "vtkPiecewiseMessages.h"
#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPointData.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGridBase.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include "vtkPiecewiseIntegratorDescription.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseLinearKernel.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseTetraTraversal.h"
#include "vtkPiecewiseTransferFunction.h"

#include "vtkPiecewiseProjectedTetrahedraShaders.h"
#include "vtkPiecewiseVisibilitySort.h"

#include <algorithm>
#include <functional>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace Shaders = vtkPiecewiseProjectedTetrahedraShaders;

namespace
{
// Local vertices of the face opposite each vertex of a tetrahedron.
constexpr int FaceVertices[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };

// Per-cell data, in vec4s: centroid, 4 scaled face planes, the scalar's
// linear form, then for dependent components only the linear forms of the
// colours R, G, B (a linear form f: f(x) = f.xyz . (x - centroid) + f.w,
// made in double from the vertex values: the vertex shader evaluates it).
constexpr int CellVec4s = 6;
constexpr int ColorVec4s = 3;
// The scalars' layouts drawn, as the C++ core reads them: one component;
// four dependent ones (RGB direct, opacity from the fourth); two dependent
// ones (colour from the first through the colour function, opacity from
// the second).
enum Layout
{
  LAYOUT_SINGLE = 0,
  LAYOUT_RGBA = 1,
  LAYOUT_LA = 2
};
// Floats per vertex: the position (padded to 4), its cell's data, its
// slab's transfer-function interval (value, slope, (x0, lo, hi, constant))
// and for two dependent components the colour scalar's linear form and the
// slab's bounds in it (lo, hi, 0, 0); a constant cell
// carries its exact value, slope 0 and constant = 1.
// (4 + 4 * (CellVec4s + colour vec4s) + 12 [+ 8]: vtkInternals::VertexFloats().)
// The unbounded scalar interval of an unsplit cell (the pre-integration kernel).
constexpr double Unbounded = 3e38;
constexpr double MaximumStoredTau = vtkPiecewiseIntegratorDescription::MaximumStoredTau;
// Discretized maps up to this many values are walked in the shader (one
// texel each); larger ones are cut into slabs like any other model.
constexpr int MaximumStepColors = 4096;

/// The Chebyshev fits of the Linear kernel's special functions, made once
/// from the double-precision kernel (vtkPiecewiseLinearKernel), in
/// u = (x - K)/(x + K): erfcx(x)(K + x) on u in [-1, 1], and F(x)(K^2 + x^2)/x
/// (Dawson) on u in [-1, 0] and [0, 1] (its tail converges slowly in one piece).
struct SpecialFunctionFits
{
  // The shader runs one Chebyshev pass of DawsonTerms for either function.
  static_assert(Shaders::ErfcxTerms <= Shaders::DawsonTerms, "erfcx is padded to DawsonTerms");
  float Erfcx[Shaders::DawsonTerms] = {}; // zeros beyond ErfcxTerms
  float DawsonLow[Shaders::DawsonTerms];
  float DawsonHigh[Shaders::DawsonTerms];
  std::vector<double> Coefficients[3]; // erfcx, Dawson low, Dawson high

  /// The u of fit `which` at t in [-1, 1]; the function fitted (0 erfcx, else Dawson).
  static double U(int which, double t)
  {
    return which == 0 ? t : (which == 1 ? 0.5 * (t - 1.0) : 0.5 * (t + 1.0));
  }
  static double Fitted(int which, double x)
  {
    const double k = Shaders::ChebyshevScale;
    if (which == 0)
    {
      return vtkPiecewiseLinearKernel::Erfcx(x) * (k + x);
    }
    return x > 0.0 ? vtkPiecewiseLinearKernel::Dawson(x) * (k * k + x * x) / x : k * k;
  }

  SpecialFunctionFits()
  {
    const double pi = 3.14159265358979323846;
    const double k = Shaders::ChebyshevScale;
    for (int which = 0; which < 3; ++which)
    {
      const int n = which == 0 ? Shaders::ErfcxTerms : Shaders::DawsonTerms;
      for (int m = 0; m < n; ++m)
      {
        double sum = 0.0;
        for (int j = 0; j < n; ++j)
        {
          const double u = U(which, std::cos(pi * (j + 0.5) / n));
          sum += Fitted(which, k * (1.0 + u) / (1.0 - u)) * std::cos(pi * m * (j + 0.5) / n);
        }
        this->Coefficients[which].push_back(sum * (m == 0 ? 1.0 : 2.0) / n);
      }
    }
    std::copy(this->Coefficients[0].begin(), this->Coefficients[0].end(), this->Erfcx);
    std::copy(this->Coefficients[1].begin(), this->Coefficients[1].end(), this->DawsonLow);
    std::copy(this->Coefficients[2].begin(), this->Coefficients[2].end(), this->DawsonHigh);
  }

  /// The fitted function at x from the series (double arithmetic).
  double Evaluate(int function, double x) const
  {
    const double k = Shaders::ChebyshevScale;
    const double u = (x - k) / (x + k);
    const int which = function == 0 ? 0 : (u < 0.0 ? 1 : 2);
    const double t = which == 0 ? u : (which == 1 ? 2.0 * u + 1.0 : 2.0 * u - 1.0);
    const std::vector<double>& c = this->Coefficients[which];
    double b1 = 0.0, b2 = 0.0;
    for (int m = static_cast<int>(c.size()) - 1; m >= 1; --m)
    {
      const double v = 2.0 * t * b1 - b2 + c[m];
      b2 = b1;
      b1 = v;
    }
    return t * b1 - b2 + c[0];
  }
};

const SpecialFunctionFits& Fits()
{
  static const SpecialFunctionFits fits;
  return fits;
}

/// Release a texture's storage and set its sampling: `filter` both ways,
/// clamped to the edge on every axis (the kernels' tables and the depth).
void ResetTexture(vtkTextureObject* t, vtkOpenGLRenderWindow* renWin, int filter)
{
  t->SetContext(renWin);
  t->ReleaseGraphicsResources(renWin);
  t->ResetFormatAndType();
  t->SetMinificationFilter(filter);
  t->SetMagnificationFilter(filter);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetWrapR(vtkTextureObject::ClampToEdge);
}

/**
 * Interval j (-1..n-1) of the model, as the GLSL reads it: L, tau =
 * value + (s - x0) slope (L rgb, tau; tau capped to stay finite in float).
 * Returns x0, the interval's start (the first breakpoint for j = -1, where
 * the model is constant).
 */
double IntervalOf(const vtkPiecewiseTransferFunction* model, int j, float value[4], float slope[4])
{
  const int n = model->GetNumberOfBreakpoints();
  const double x0 = model->GetBreakpoint(j >= 0 ? j : 0);
  const vtkPiecewiseTransferFunction::Value v0 = model->ValueIn(j, x0);
  const double start[4] = { v0.L[0], v0.L[1], v0.L[2], std::min(v0.Tau, MaximumStoredTau) };
  double rate[4] = { 0.0, 0.0, 0.0, 0.0 };
  if (j >= 0 && j + 1 < n) // the constant regions at both ends have slope 0
  {
    const double x1 = model->GetBreakpoint(j + 1);
    const vtkPiecewiseTransferFunction::Value v1 = model->ValueIn(j, x1);
    const double end[4] = { v1.L[0], v1.L[1], v1.L[2], std::min(v1.Tau, MaximumStoredTau) };
    for (int k = 0; k < 4; ++k)
    {
      rate[k] = (end[k] - start[k]) / (x1 - x0);
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    value[k] = static_cast<float>(start[k]);
    slope[k] = static_cast<float>(rate[k]);
  }
  return x0;
}

/// The linear form f of the field with `values` at a cell's vertices, from
/// its scaled face planes (-(n_k.x + d_k) the barycentric coordinate of
/// vertex k): f(x) = f.xyz . (x - centroid) + f.w.
template <typename T>
void LinearForm(const double plane[4][4], const double values[4], T out[4])
{
  for (int k = 0; k < 4; ++k)
  {
    out[k] = static_cast<T>(-(values[0] * plane[0][k] + values[1] * plane[1][k] +
      values[2] * plane[2][k] + values[3] * plane[3][k]));
  }
}

/// Column-major float copy of a 4x4 matrix for glUniformMatrix4fv.
void ColumnMajor(const vtkMatrix4x4* m, float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c * 4 + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
class vtkPiecewiseProjectedTetrahedraMapper::vtkInternals
{
public:
  // The mesh, rebuilt when the input or the scalars change.
  const void* MeshInput = nullptr;
  vtkMTimeType MeshTime = 0;
  const void* MeshScalars = nullptr;
  vtkMTimeType MeshScalarsTime = 0;
  int MeshCellFlag = -1;
  double MeshColorScale = -1.0; // dependent RGBA: direct colours times it
  int MeshLayout = -1;           // LAYOUT_*
  /// Floats per vertex: the colours only for dependent components, the
  /// colour scalar only for two.
  int VertexFloats() const
  {
    return 4 + 4 * (CellVec4s + (this->MeshLayout != LAYOUT_SINGLE ? ColorVec4s : 0)) + 12 +
      (this->MeshLayout == LAYOUT_LA ? 8 : 0);
  }
  double Shift[3] = { 0.0, 0.0, 0.0 };
  // One record per drawn tetrahedron (local coordinates).
  struct Tet
  {
    double P[4][3];
    std::int64_t Id[4]; // point ids (orders edges the same way in every cell)
    // The scalars at the vertices (cell scalars: four equal): field 1 the
    // opacity's, field 0 the colour's (two dependent components; else a
    // copy of field 1), and their linear forms (the gradient, the value at
    // the centroid), in double.
    double S[2][4];
    double Field[2][4];
    double Centroid[3];
    int Face[4][3];     // outward windings, local vertex indices
    double Plane[4][4]; // the scaled face planes (centroid-relative), in double
    float Data[4 * (CellVec4s + ColorVec4s)]; // centroid, planes, linear forms
  };
  std::vector<Tet> Tets;
  double LongestChord = 0.0; // the largest cell bounding-box diagonal
  // The integrator's models simplified within SlabTolerance (Render), and
  // what they were made from (the models' versions, the tolerance, L_max).
  vtkPiecewiseTransferFunction SlabModel, SlabColorModel;
  std::array<double, 4> SlabModelKey = { { -1.0, -1.0, -1.0, -1.0 } };
  // A discretized colour map walked per fragment: its bins' colours (the
  // texture), and the opacity's own model that the slabs then follow.
  std::vector<float> StepColors, UploadedStepColors;
  vtkNew<vtkTextureObject> StepTexture;
  vtkPiecewiseTransferFunction OpacityModel;
  vtkMTimeType OpacityModelKey = 0;

  // Slabs: each cell cut at the breakpoints inside its scalar range into
  // convex pieces lying in one interval of the model (one piece when none
  // is inside, or for the pre-integration kernel); transparent ones dropped.
  std::vector<float> SlabSignature;         // the model and mode they were built for
  std::vector<float> Vertices;              // VertexFloats per vertex
  std::vector<std::uint32_t> SlabTriangles; // back-to-front order within a slab irrelevant
  std::vector<std::uint32_t> SlabFirst;     // per slab: first index into SlabTriangles
  // Per slab triangle: its unit outward normal and offset (n.x = d on it),
  // from the float positions GL draws, to leave the faces turned towards
  // the eye out of the frame's index buffer (GL culls them anyway).
  std::vector<std::array<double, 4>> TrianglePlanes;
  std::vector<std::uint8_t> Keep; // this frame: the triangle may face away
  double MeshScale = 0.0; // the largest coordinate of the mesh (local)
  // Per slab: its range in field 1 and in field 0 (for a colour field).
  std::vector<std::array<double, 4>> SlabRange;
  std::vector<std::uint32_t> TetSlabs;      // per cell: first slab (size cells + 1)
  bool SlabsUploaded = false;
  vtkIdType SkippedCells = 0;              // not 3-D, degenerate or NaN
  vtkPiecewiseTetraTraversal Tetrahedra;   // the input's 3-D cells as tetrahedra
  vtkPiecewiseVisibilitySort Sort;
  std::vector<std::uint32_t> Order;
  std::vector<std::uint32_t> Indices;

  // OpenGL resources.
  vtkNew<vtkOpenGLBufferObject> VBO;
  vtkNew<vtkOpenGLBufferObject> IBO;
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* VAOProgram = nullptr;
  vtkNew<vtkTextureObject> PsiTexture;
  std::shared_ptr<const std::vector<float>> PsiTable;
  vtkNew<vtkTextureObject> PreTauTexture;
  vtkNew<vtkTextureObject> PreColorTexture;
  vtkNew<vtkTextureObject> SceneDepth; // the opaque geometry's depth, this frame
  // A multisampled depth buffer cannot be copied into a texture: it is
  // resolved by a blit into this framebuffer (SceneDepth its depth, a
  // colour texture for completeness), whose depth format matches the source.
  vtkNew<vtkOpenGLFramebufferObject> SceneDepthFBO;
  vtkNew<vtkTextureObject> SceneDepthColor;
  int SceneDepthFormat[3] = { -1, 0, 0 }; // the source's (bits, float, stencil bits)
  bool WarnedSceneDepth = false;

  /// The renderer's depth in [x, x + w) x [y, y + h) into SceneDepth: 1
  /// captured, 0 the framebuffer has no depth (nothing occludes), -1 it
  /// cannot be read.
  int CaptureSceneDepth(vtkOpenGLRenderWindow* renWin, int x, int y, int w, int h);
  vtkMTimeType PreKey = 0;
  const void* PreIntegrator = nullptr;
  /// The integrator's description at this render (its pointers are its own).
  vtkPiecewiseIntegratorDescription Description;
  vtkNew<vtkOpenGLFramebufferObject> FBO;
  int FBOSize[2] = { 0, 0 };
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;

  // The float image of the last render, read back on demand.
  vtkNew<vtkImageData> Image;
  vtkWeakPointer<vtkOpenGLRenderWindow> ImageWindow;
  bool ImageStale = false;
  /// Read the float framebuffer into Image when a render left it unread.
  void ReadImage();

  bool WarnedSkipped = false;

  /// `layout` one of LAYOUT_*; for LAYOUT_RGBA the direct colours are the
  /// components times colorScale.
  bool UpdateMesh(vtkPiecewiseProjectedTetrahedraMapper* self, vtkUnstructuredGridBase* input,
    vtkDataArray* scalars, int cellFlag, int layout, double colorScale);
  /// `colorModel`: the colour's model of two dependent components (their
  /// slabs are cut at its breakpoints in field 0 too), or nullptr.
  void BuildSlabs(const vtkPiecewiseTransferFunction* model, bool split,
    const vtkPiecewiseTransferFunction* colorModel);
  /// A slab's interval of one model: scalars [A, B] in interval Interval,
  /// or the whole cell (no bounds).
  struct Piece
  {
    const vtkPiecewiseTransferFunction* Model;
    int Interval;
    double A, B;
    bool Whole;
  };
  /// The cell's part in `piece` of field 1 and in `colorPiece` of field 0.
  void AppendSlab(const Tet& tet, const Piece& piece, const Piece* colorPiece);
  /// The program for a kernel; parallel, nearClip, lengthScale and
  /// sceneDepth select the shaders' variants (parallel projection, clipping
  /// at the near plane, a similarity transform, rays ending at opaque
  /// geometry): llvmpipe runs both sides of every branch.
  vtkShaderProgram* ReadyProgram(vtkOpenGLRenderWindow* renWin, int kernel,
    bool parallel, bool nearClip, bool lengthScale, bool sceneDepth, bool directColor,
    bool twoFields, bool stepColors);
  void ReleaseGraphicsResources(vtkWindow* window);
};

//------------------------------------------------------------------------------
bool vtkPiecewiseProjectedTetrahedraMapper::vtkInternals::UpdateMesh(
  vtkPiecewiseProjectedTetrahedraMapper* self, vtkUnstructuredGridBase* input,
  vtkDataArray* scalars, int cellFlag, int layout, double colorScale)
{
  if (this->MeshInput == input && this->MeshTime == input->GetMTime() &&
    this->MeshScalars == scalars && this->MeshScalarsTime == scalars->GetMTime() &&
    this->MeshCellFlag == cellFlag && this->MeshLayout == layout &&
    this->MeshColorScale == colorScale)
  {
    return true;
  }
  this->MeshColorScale = colorScale;
  this->MeshLayout = layout;
  // The scalars the slabs follow: the opacity's (field 1: the fourth
  // component of RGBA, the second of two) and the colour's (field 0).
  const int scalarComponent = layout == LAYOUT_RGBA ? 3 : (layout == LAYOUT_LA ? 1 : 0);
  this->MeshInput = input;
  this->MeshTime = input->GetMTime();
  this->MeshScalars = scalars;
  this->MeshScalarsTime = scalars->GetMTime();
  this->MeshCellFlag = cellFlag;
  this->Tets.clear();
  this->LongestChord = 0.0;
  this->SlabSignature.clear(); // rebuild the slabs
  this->SkippedCells = 0;

  double bounds[6];
  input->GetBounds(bounds);
  for (int k = 0; k < 3; ++k)
  {
    // Local coordinates relative to the centre keep float precision.
    this->Shift[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  std::vector<double> points(3 * static_cast<size_t>(numPoints));
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    for (int k = 0; k < 3; ++k)
    {
      points[3 * i + k] = p[k] - this->Shift[k];
    }
  }

  std::vector<std::array<std::int64_t, 4>> cells;
  // Every 3-D cell as the float filter splits it (vtkCell::Triangulate, the
  // same tetrahedra), degenerate ones dropped there.
  this->Tetrahedra.Update(input);
  const vtkIdType numTetrahedra = this->Tetrahedra.GetNumberOfTetrahedra();
  {
    std::vector<bool> used(input->GetNumberOfCells(), false);
    for (vtkIdType t = 0; t < numTetrahedra; ++t)
    {
      used[this->Tetrahedra.GetTetraCell()[t]] = true;
    }
    this->SkippedCells = std::count(used.begin(), used.end(), false);
  }
  for (vtkIdType t = 0; t < numTetrahedra; ++t)
  {
    const vtkIdType* ids = this->Tetrahedra.GetTetra() + 4 * t;
    const vtkIdType c = this->Tetrahedra.GetTetraCell()[t];
    std::array<std::int64_t, 4> pid;
    const double* p[4];
    double s[4], s0[4];
    bool finite = true;
    for (int v = 0; v < 4; ++v)
    {
      pid[v] = ids[v];
      p[v] = points.data() + 3 * pid[v];
      s[v] = scalars->GetComponent(cellFlag ? c : pid[v], scalarComponent);
      s0[v] = layout == LAYOUT_LA ? scalars->GetComponent(cellFlag ? c : pid[v], 0) : s[v];
      finite = finite && std::isfinite(s[v]) && std::isfinite(s0[v]);
    }
    double e[3][3], longest = 0.0;
    for (int v = 0; v < 3; ++v)
    {
      for (int k = 0; k < 3; ++k)
      {
        e[v][k] = p[v + 1][k] - p[0][k];
      }
    }
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        const double d[3] = { p[b][0] - p[a][0], p[b][1] - p[a][1], p[b][2] - p[a][2] };
        longest = std::max(longest, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
      }
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    // Degenerate (volume below 1e-12 longest edge cubed, as the float
    // filter) or NaN scalars (transparent): not drawn.
    if (!finite || !(std::abs(det) > 6e-12 * longest * longest * longest))
    {
      ++this->SkippedCells;
      continue;
    }
    cells.push_back(pid);
    Tet tet;
    for (int v = 0; v < 4; ++v)
    {
      std::copy_n(p[v], 3, tet.P[v]);
      tet.Id[v] = pid[v];
      tet.S[1][v] = cellFlag ? s[0] : s[v];
      tet.S[0][v] = cellFlag ? s0[0] : s0[v];
    }
    for (int k = 0; k < 3; ++k)
    {
      tet.Centroid[k] = 0.25 * (p[0][k] + p[1][k] + p[2][k] + p[3][k]);
    }
    float* data = tet.Data;
    for (int k = 0; k < 3; ++k)
    {
      *data++ = static_cast<float>(tet.Centroid[k]);
    }
    *data++ = 0.0f;
    for (int f = 0; f < 4; ++f)
    {
      int a = FaceVertices[f][0], b = FaceVertices[f][1], c2 = FaceVertices[f][2];
      double u[3], w[3], n[3];
      for (int k = 0; k < 3; ++k)
      {
        u[k] = p[b][k] - p[a][k];
        w[k] = p[c2][k] - p[a][k];
      }
      n[0] = u[1] * w[2] - u[2] * w[1];
      n[1] = u[2] * w[0] - u[0] * w[2];
      n[2] = u[0] * w[1] - u[1] * w[0];
      const double toOpposite = n[0] * (p[f][0] - p[a][0]) + n[1] * (p[f][1] - p[a][1]) +
        n[2] * (p[f][2] - p[a][2]);
      if (toOpposite > 0.0)
      {
        // Outward winding: counter-clockwise seen from outside.
        std::swap(b, c2);
        for (double& x : n)
        {
          x = -x;
        }
      }
      // Scaled so that -(n.x + d) is the barycentric coordinate of vertex f
      // (1 there, 0 on the face): the scalar is then interpolated with
      // weights in [0, 1] rather than through a gradient, which loses all
      // precision in float for slivers.
      double d = 0.0, h = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        d -= n[k] * (p[a][k] - tet.Centroid[k]);
        h -= n[k] * (p[f][k] - tet.Centroid[k]);
      }
      h -= d;
      for (int k = 0; k < 3; ++k)
      {
        tet.Plane[f][k] = n[k] / h;
        *data++ = static_cast<float>(tet.Plane[f][k]);
      }
      tet.Plane[f][3] = d / h;
      *data++ = static_cast<float>(tet.Plane[f][3]);
      tet.Face[f][0] = a;
      tet.Face[f][1] = b;
      tet.Face[f][2] = c2;
    }
    for (int f = 0; f < 2; ++f)
    {
      LinearForm(tet.Plane, tet.S[f], tet.Field[f]);
    }
    LinearForm(tet.Plane, tet.S[1], data);
    data += 4;
    // Direct colours, per channel (as the C++ core reads them: component
    // times the scale); a colour field's are per slab.
    for (int channel = 0; channel < 3; ++channel)
    {
      double colour[4] = { 0.0, 0.0, 0.0, 0.0 };
      for (int v = 0; v < 4 && layout == LAYOUT_RGBA; ++v)
      {
        colour[v] = scalars->GetComponent(cellFlag ? c : pid[v], channel) * colorScale;
      }
      LinearForm(tet.Plane, colour, data);
      data += 4;
    }
    double diagonal = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double a = std::min({ tet.P[0][k], tet.P[1][k], tet.P[2][k], tet.P[3][k] });
      const double b = std::max({ tet.P[0][k], tet.P[1][k], tet.P[2][k], tet.P[3][k] });
      diagonal += (b - a) * (b - a);
    }
    this->LongestChord = std::max(this->LongestChord, std::sqrt(diagonal));
    this->Tets.push_back(tet);
  }
  if (this->SkippedCells > 0 && !this->WarnedSkipped)
  {
    vtkWarningWithObjectMacro(self, << this->SkippedCells
                                    << " cells or tetrahedra are not drawn (not 3-D, "
                                       "degenerate, or NaN scalars).");
    this->WarnedSkipped = true;
  }
  this->Sort.Build(cells, points.data());
  return !cells.empty();
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::vtkInternals::AppendSlab(
  const Tet& tet, const Piece& piece, const Piece* colorPiece)
{
  const vtkPiecewiseTransferFunction* model = piece.Model;
  const int j = piece.Interval;
  // The interval's linear expression, then the slab's scalar bounds.
  float extra[12];
  extra[8] = static_cast<float>(IntervalOf(model, j, extra, extra + 4));
  // A whole cell has no iso-plane faces: unbounded, so that the shader's
  // iso-plane test, ill-conditioned where the field is (nearly) constant,
  // never applies to it.
  extra[9] = static_cast<float>(piece.Whole ? -Unbounded : piece.A);
  extra[10] = static_cast<float>(piece.Whole ? Unbounded : piece.B);
  extra[11] = 0.0f;
  if (tet.S[1][0] == tet.S[1][1] && tet.S[1][1] == tet.S[1][2] && tet.S[1][2] == tet.S[1][3])
  {
    // A constant cell (cell scalars among them): its exact value, which the
    // pre-integration kernel integrates as vtkPiecewisePreIntegrator does.
    const vtkPiecewiseTransferFunction::Value v = model->ValueIn(j, tet.S[1][0]);
    for (int k = 0; k < 3; ++k)
    {
      extra[k] = static_cast<float>(v.L[k]);
      extra[4 + k] = 0.0f;
    }
    extra[3] = static_cast<float>(std::min(v.Tau, MaximumStoredTau));
    extra[7] = 0.0f;
    extra[8] = static_cast<float>(tet.S[1][0]);
    extra[11] = 1.0f;
  }
  // The cell's data; for a colour field (two dependent components) the
  // colour interval's linear expression of L at the four vertices (extended
  // beyond the piece: L is linear in the cell there), and that piece's bounds.
  const int dataFloats = 4 * (CellVec4s + (this->MeshLayout != LAYOUT_SINGLE ? ColorVec4s : 0));
  float data[4 * (CellVec4s + ColorVec4s)];
  std::copy_n(tet.Data, dataFloats, data);
  float tail[8] = { 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f };
  if (colorPiece)
  {
    float value[4], slope[4];
    const double x0 = IntervalOf(colorPiece->Model, colorPiece->Interval, value, slope);
    for (int channel = 0; channel < 3; ++channel)
    {
      double colour[4];
      for (int v = 0; v < 4; ++v)
      {
        colour[v] = value[channel] + (tet.S[0][v] - x0) * slope[channel];
      }
      LinearForm(tet.Plane, colour, data + 4 * (CellVec4s + channel));
    }
    LinearForm(tet.Plane, tet.S[0], tail);
    tail[4] = static_cast<float>(colorPiece->Whole ? -Unbounded : colorPiece->A);
    tail[5] = static_cast<float>(colorPiece->Whole ? Unbounded : colorPiece->B);
  }

  using Point = std::array<double, 3>;
  // The slab's faces share its corners (bit-identical by construction):
  // one vertex each, so llvmpipe shades each corner once.
  std::vector<std::pair<Point, std::uint32_t>> shared;
  auto vertex = [&](const Point& x) {
    for (const auto& c : shared)
    {
      if (c.first == x)
      {
        return c.second;
      }
    }
    const auto index = static_cast<std::uint32_t>(this->Vertices.size() / this->VertexFloats());
    shared.emplace_back(x, index);
    for (int k = 0; k < 3; ++k)
    {
      this->Vertices.push_back(static_cast<float>(x[k]));
    }
    this->Vertices.push_back(0.0f);
    this->Vertices.insert(this->Vertices.end(), data, data + dataFloats);
    this->Vertices.insert(this->Vertices.end(), extra, extra + 12);
    if (this->MeshLayout == LAYOUT_LA)
    {
      this->Vertices.insert(this->Vertices.end(), tail, tail + 8);
    }
    return index;
  };

  // A corner of the slab: its position, the two fields there (field 1 the
  // opacity's scalar, field 0 the colour's), and the cell vertices whose
  // span it lies on (a vertex, an edge, or a face). Every corner not at a
  // cell vertex is computed from its edge or face in point-id order, so the
  // faces, the iso-polygons and the neighbouring cells share bit-identical
  // vertices: GL rasterises their common edges without cracks or overlaps.
  struct Corner
  {
    Point X;
    double V[2];
    int Span[3];
    int N;
  };
  auto atVertex = [&tet](int v) {
    return Corner{ { { tet.P[v][0], tet.P[v][1], tet.P[v][2] } }, { tet.S[0][v], tet.S[1][v] },
      { v, -1, -1 }, 1 };
  };
  // On edge (v, w) where field f is at `level`.
  auto onEdge = [&tet](int v, int w, int f, double level) {
    if (tet.Id[w] < tet.Id[v])
    {
      std::swap(v, w);
    }
    const double t = (level - tet.S[f][v]) / (tet.S[f][w] - tet.S[f][v]);
    Corner c{ { { tet.P[v][0] + t * (tet.P[w][0] - tet.P[v][0]),
                tet.P[v][1] + t * (tet.P[w][1] - tet.P[v][1]),
                tet.P[v][2] + t * (tet.P[w][2] - tet.P[v][2]) } },
      { 0.0, 0.0 }, { v, w, -1 }, 2 };
    c.V[f] = level;
    c.V[1 - f] = tet.S[1 - f][v] + t * (tet.S[1 - f][w] - tet.S[1 - f][v]);
    return c;
  };
  // On the face spanned by (u, v, w) where field 1 is at `level1` and
  // field 0 at `level0`.
  auto onFace = [&tet](int u, int v, int w, double level0, double level1) {
    int q[3] = { u, v, w };
    std::sort(q, q + 3, [&tet](int x, int y) { return tet.Id[x] < tet.Id[y]; });
    const double m[2][2] = { { tet.S[1][q[1]] - tet.S[1][q[0]], tet.S[1][q[2]] - tet.S[1][q[0]] },
      { tet.S[0][q[1]] - tet.S[0][q[0]], tet.S[0][q[2]] - tet.S[0][q[0]] } };
    const double r[2] = { level1 - tet.S[1][q[0]], level0 - tet.S[0][q[0]] };
    const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    // Met only where the level lines cross inside the face; nearly parallel
    // ones are ill-conditioned, so the point is kept on the face (the same
    // in every slab and cell: no cracks either way).
    double x = det != 0.0 ? (r[0] * m[1][1] - m[0][1] * r[1]) / det : 0.0;
    double y = det != 0.0 ? (m[0][0] * r[1] - m[1][0] * r[0]) / det : 0.0;
    x = std::min(std::max(x, 0.0), 1.0);
    y = std::min(std::max(y, 0.0), 1.0 - x);
    Corner c{ {}, { level0, level1 }, { q[0], q[1], q[2] }, 3 };
    for (int k = 0; k < 3; ++k)
    {
      c.X[k] = tet.P[q[0]][k] + x * (tet.P[q[1]][k] - tet.P[q[0]][k]) +
        y * (tet.P[q[2]][k] - tet.P[q[0]][k]);
    }
    return c;
  };
  // Sutherland-Hodgman: keep sign (V[f] - level) >= 0. A new corner lies on
  // the span of its segment's two ends: an edge, or a face (the segment then
  // runs along the other field's level line on it).
  auto clip = [&](const std::vector<Corner>& in, int f, double level, double sign) {
    std::vector<Corner> out;
    for (size_t i = 0; i < in.size(); ++i)
    {
      const Corner& c0 = in[i];
      const Corner& c1 = in[(i + 1) % in.size()];
      const double d0 = sign * (c0.V[f] - level), d1 = sign * (c1.V[f] - level);
      if (d0 >= 0.0)
      {
        out.push_back(c0);
      }
      if ((d0 >= 0.0) == (d1 >= 0.0))
      {
        continue;
      }
      int span[6], n = 0;
      for (const Corner* c : { &c0, &c1 })
      {
        for (int k = 0; k < c->N; ++k)
        {
          if (std::find(span, span + n, c->Span[k]) == span + n)
          {
            span[n++] = c->Span[k];
          }
        }
      }
      if (n == 2)
      {
        out.push_back(onEdge(span[0], span[1], f, level));
      }
      else if (n == 3)
      {
        const double other = c0.V[1 - f];
        out.push_back(f == 1 ? onFace(span[0], span[1], span[2], other, level)
                             : onFace(span[0], span[1], span[2], level, other));
      }
      else
      {
        // Inside the cell: never met, the iso-polygons are clipped by the
        // other field only, and along its level lines no bound is crossed.
        const double t = d0 / (d0 - d1);
        Corner c = c0;
        for (int k = 0; k < 3; ++k)
        {
          c.X[k] = c0.X[k] + t * (c1.X[k] - c0.X[k]);
        }
        c.V[f] = level;
        c.V[1 - f] = c0.V[1 - f] + t * (c1.V[1 - f] - c0.V[1 - f]);
        out.push_back(c);
      }
    }
    return out;
  };
  // The slab's bounds per field (none where the piece spans the cell).
  struct Bound
  {
    int F;
    double Level, Sign;
  };
  std::vector<Bound> bounds;
  const Piece* pieces[2] = { colorPiece, &piece };
  for (int f = 0; f < 2; ++f)
  {
    if (pieces[f] && !pieces[f]->Whole)
    {
      bounds.push_back({ f, pieces[f]->A, 1.0 });
      bounds.push_back({ f, pieces[f]->B, -1.0 });
    }
  }
  auto clipAll = [&](std::vector<Corner> polygon, int skip) {
    for (const Bound& bound : bounds)
    {
      if (bound.F != skip && polygon.size() >= 3)
      {
        polygon = clip(polygon, bound.F, bound.Level, bound.Sign);
      }
    }
    return polygon;
  };
  // A convex polygon, counter-clockwise seen from outside the slab: a fan.
  const size_t firstTriangle = this->SlabTriangles.size();
  auto polygon = [&](const std::vector<Corner>& corners) {
    if (corners.size() < 3)
    {
      return;
    }
    std::vector<std::uint32_t> ids;
    for (const Corner& c : corners)
    {
      ids.push_back(vertex(c.X));
    }
    for (size_t i = 1; i + 1 < ids.size(); ++i)
    {
      this->SlabTriangles.insert(this->SlabTriangles.end(), { ids[0], ids[i], ids[i + 1] });
    }
  };

  // The tetrahedron's faces clipped to the bounds.
  for (const auto& face : tet.Face)
  {
    polygon(clipAll({ atVertex(face[0]), atVertex(face[1]), atVertex(face[2]) }, -1));
  }
  // The iso-polygons that close it: the cell's section at each bound,
  // clipped to the other field's bounds.
  for (const Bound& bound : bounds)
  {
    const int f = bound.F;
    const double level = bound.Level;
    const double* g = tet.Field[f];
    const double gg = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    const double lo = *std::min_element(tet.S[f], tet.S[f] + 4);
    const double hi = *std::max_element(tet.S[f], tet.S[f] + 4);
    if (!(gg > 0.0) || !(level > lo && level < hi))
    {
      continue; // the slab reaches the cell's boundary on this side
    }
    // The section at the level: 3 or 4 points on the cell's edges.
    std::vector<Corner> corners;
    for (int v = 0; v < 4; ++v)
    {
      for (int w = v + 1; w < 4; ++w)
      {
        const double dv = tet.S[f][v] - level, dw = tet.S[f][w] - level;
        if ((dv < 0.0 && dw > 0.0) || (dv > 0.0 && dw < 0.0))
        {
          corners.push_back(onEdge(v, w, f, level));
        }
      }
      if (tet.S[f][v] == level)
      {
        corners.push_back(atVertex(v));
      }
    }
    if (corners.size() < 3)
    {
      continue;
    }
    // Counter-clockwise about the outward normal: -g at a lower bound, +g
    // at an upper one.
    Point c = { { 0.0, 0.0, 0.0 } };
    for (const Corner& q : corners)
    {
      for (int k = 0; k < 3; ++k)
      {
        c[k] += q.X[k] / corners.size();
      }
    }
    const double nrm[3] = { g[0] / gg, g[1] / gg, g[2] / gg };
    const double u[3] = { corners[0].X[0] - c[0], corners[0].X[1] - c[1], corners[0].X[2] - c[2] };
    const double w[3] = { nrm[1] * u[2] - nrm[2] * u[1], nrm[2] * u[0] - nrm[0] * u[2],
      nrm[0] * u[1] - nrm[1] * u[0] };
    std::vector<std::pair<double, size_t>> sorted;
    for (size_t i = 0; i < corners.size(); ++i)
    {
      const Point& x = corners[i].X;
      const double r[3] = { x[0] - c[0], x[1] - c[1], x[2] - c[2] };
      sorted.emplace_back(std::atan2(r[0] * w[0] + r[1] * w[1] + r[2] * w[2],
                            r[0] * u[0] + r[1] * u[1] + r[2] * u[2]),
        i);
    }
    std::sort(sorted.begin(), sorted.end());
    std::vector<Corner> ordered;
    for (const auto& e : sorted)
    {
      ordered.push_back(corners[e.second]);
    }
    if (bound.Sign > 0.0)
    {
      std::reverse(ordered.begin(), ordered.end());
    }
    polygon(clipAll(ordered, f));
  }
  if (this->SlabTriangles.size() == firstTriangle)
  {
    return; // the pieces' bounds do not meet inside the cell
  }
  this->SlabFirst.push_back(static_cast<std::uint32_t>(firstTriangle));
  this->SlabRange.push_back({ { piece.A, piece.B, colorPiece ? colorPiece->A : 0.0,
    colorPiece ? colorPiece->B : 0.0 } });
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::vtkInternals::BuildSlabs(
  const vtkPiecewiseTransferFunction* model, bool split,
  const vtkPiecewiseTransferFunction* colorModel)
{
  this->Vertices.clear();
  this->SlabTriangles.clear();
  this->SlabFirst.clear();
  this->SlabRange.clear();
  this->TetSlabs.assign(1, 0);
  this->SlabsUploaded = false;
  // The pieces [a, b] of a cell's range of `values`, one per interval of
  // `m` it meets.
  auto piecesOf = [](const vtkPiecewiseTransferFunction* m, const double* values) {
    const double lo = *std::min_element(values, values + 4);
    const double hi = *std::max_element(values, values + 4);
    const int n = m->GetNumberOfBreakpoints();
    std::vector<double> cuts = { lo };
    for (int j = m->Locate(lo) + 1; j < n && m->GetBreakpoint(j) < hi; ++j)
    {
      if (m->GetBreakpoint(j) > lo)
      {
        cuts.push_back(m->GetBreakpoint(j));
      }
    }
    cuts.push_back(hi);
    std::vector<Piece> pieces;
    for (size_t i = 0; i + 1 < std::max<size_t>(2, cuts.size()); ++i)
    {
      const double a = cuts[i], b = cuts[std::min(i + 1, cuts.size() - 1)];
      pieces.push_back({ m, m->Locate(0.5 * (a + b)), a, b, cuts.size() <= 2 });
    }
    return pieces;
  };
  // tau is linear on an interval and not negative: zero at both ends of a
  // range inside it means the range is transparent.
  auto clear = [](const Piece& q) {
    return q.Model->ValueIn(q.Interval, q.A).Tau == 0.0 &&
      q.Model->ValueIn(q.Interval, q.B).Tau == 0.0;
  };
  for (const Tet& tet : this->Tets)
  {
    const std::vector<Piece> pieces = piecesOf(model, tet.S[1]);
    if (!std::all_of(pieces.begin(), pieces.end(), clear))
    {
      if (!split)
      {
        // The whole cell, unbounded: the kernel integrates across breakpoints.
        this->AppendSlab(tet, { model, pieces[0].Interval, -Unbounded, Unbounded, true }, nullptr);
      }
      else
      {
        const std::vector<Piece> colors =
          colorModel ? piecesOf(colorModel, tet.S[0]) : std::vector<Piece>();
        for (const Piece& piece : pieces)
        {
          if (clear(piece))
          {
            continue;
          }
          if (colors.empty())
          {
            this->AppendSlab(tet, piece, nullptr);
          }
          for (const Piece& color : colors)
          {
            this->AppendSlab(tet, piece, &color);
          }
        }
      }
    }
    this->TetSlabs.push_back(static_cast<std::uint32_t>(this->SlabFirst.size()));
  }
  this->SlabFirst.push_back(static_cast<std::uint32_t>(this->SlabTriangles.size()));
  const int stride = this->VertexFloats();
  this->TrianglePlanes.resize(this->SlabTriangles.size() / 3);
  this->MeshScale = 0.0;
  for (size_t t = 0; t < this->TrianglePlanes.size(); ++t)
  {
    double p[3][3];
    for (int v = 0; v < 3; ++v)
    {
      const size_t first = static_cast<size_t>(this->SlabTriangles[3 * t + v]) * stride;
      const float* x = &this->Vertices[first];
      for (int k = 0; k < 3; ++k)
      {
        p[v][k] = x[k];
        this->MeshScale = std::max(this->MeshScale, std::abs(p[v][k]));
      }
    }
    const double e[2][3] = { { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] },
      { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] } };
    double n[3] = { e[0][1] * e[1][2] - e[0][2] * e[1][1], e[0][2] * e[1][0] - e[0][0] * e[1][2],
      e[0][0] * e[1][1] - e[0][1] * e[1][0] };
    const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n)
    {
      c = norm > 0.0 ? c / norm : 0.0; // degenerate: always kept, GL drops it
    }
    const double d = n[0] * p[0][0] + n[1] * p[0][1] + n[2] * p[0][2];
    this->TrianglePlanes[t] = { { n[0], n[1], n[2], d } };
  }
}

//------------------------------------------------------------------------------
int vtkPiecewiseProjectedTetrahedraMapper::vtkInternals::CaptureSceneDepth(
  vtkOpenGLRenderWindow* renWin, int x, int y, int w, int h)
{
  vtkOpenGLState* ostate = renWin->GetState();
  vtkTextureObject* depth = this->SceneDepth;
  depth->SetContext(renWin);
  vtkOpenGLClearErrorMacro();
  // The source: the renderer's framebuffer, still bound for reading.
  GLint readFramebuffer = 0, samples = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer);
  glGetIntegerv(GL_SAMPLES, &samples);
  int format[3] = { 24, 0, 0 };
  if (readFramebuffer != 0)
  {
    GLint type = GL_NONE, bits = 0, stencil = 0;
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type == GL_NONE)
    {
      return 0; // no depth attachment: nothing to honour
    }
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
    glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
      GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
    format[0] = bits;
    format[1] = type == GL_FLOAT ? 1 : 0;
    format[2] = stencil;
  }
  const bool sizeChanged = static_cast<int>(depth->GetWidth()) != w ||
    static_cast<int>(depth->GetHeight()) != h || !depth->GetHandle();
  const bool formatChanged = !std::equal(format, format + 3, this->SceneDepthFormat);
  if (sizeChanged || formatChanged)
  {
    ResetTexture(depth, renWin, vtkTextureObject::Nearest);
    if (samples == 0)
    {
      // Copied below: any depth format converts.
      depth->AllocateDepth(w, h, vtkTextureObject::Float32);
    }
    else if (format[2] > 0)
    {
      depth->AllocateDepthStencil(w, h); // a blit needs the source's format
    }
    else
    {
      depth->AllocateDepth(w, h,
        format[1] ? vtkTextureObject::Float32
                  : (format[0] <= 16 ? vtkTextureObject::Fixed16
                                     : (format[0] <= 24 ? vtkTextureObject::Fixed24
                                                        : vtkTextureObject::Fixed32)));
    }
    std::copy(format, format + 3, this->SceneDepthFormat);
    this->SceneDepthFBO->ReleaseGraphicsResources(renWin);
  }
  if (samples == 0)
  {
    depth->CopyFromFrameBuffer(x, y, 0, 0, w, h);
  }
  else
  {
    // Resolve by a blit (one sample per pixel) into our depth texture.
    vtkTextureObject* color = this->SceneDepthColor;
    color->SetContext(renWin);
    if (static_cast<int>(color->GetWidth()) != w || static_cast<int>(color->GetHeight()) != h ||
      !color->GetHandle())
    {
      color->ReleaseGraphicsResources(renWin);
      color->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
    }
    this->SceneDepthFBO->SetContext(renWin);
    ostate->PushDrawFramebufferBinding();
    this->SceneDepthFBO->Bind(GL_DRAW_FRAMEBUFFER);
    this->SceneDepthFBO->AddColorAttachment(0, color);
    this->SceneDepthFBO->AddDepthAttachment(depth);
    const bool complete =
      this->SceneDepthFBO->CheckFrameBufferStatus(GL_DRAW_FRAMEBUFFER) != 0;
    if (complete)
    {
      ostate->vtkglBlitFramebuffer(
        x, y, x + w, y + h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    }
    ostate->PopDrawFramebufferBinding();
    if (!complete)
    {
      return -1;
    }
  }
  return glGetError() == GL_NO_ERROR ? 1 : -1;
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkPiecewiseProjectedTetrahedraMapper::vtkInternals::ReadyProgram(
  vtkOpenGLRenderWindow* renWin, int kernel, bool parallel, bool nearClip,
  bool lengthScale, bool sceneDepth, bool directColor, bool twoFields, bool stepColors)
{
  static const char* defines[] = { "", "#define KERNEL_HOMOGENEOUS\n", "#define KERNEL_LINEAR\n",
    "#define KERNEL_PSI_TABLE\n", "#define KERNEL_PRE_INTEGRATION\n" };
  std::string fs = Shaders::FragmentShader;
  const std::string header = std::string("//VTK::System::Dec\n") + defines[kernel] +
    "#define ERFCX_TERMS " + std::to_string(Shaders::ErfcxTerms) + "\n" +
    "#define DAWSON_TERMS " + std::to_string(Shaders::DawsonTerms) + "\n" +
    "#define CHEBYSHEV_SCALE " + std::to_string(Shaders::ChebyshevScale) + "\n" +
    "#define SERIES_MAXIMUM " + std::to_string(Shaders::SeriesMaximum) + "\n" +
    "#define SERIES_TERMS " + std::to_string(Shaders::SeriesTerms) + "\n" +
    (nearClip ? "#define NEAR_CLIP\n" : "") + (lengthScale ? "#define LENGTH_SCALE\n" : "") +
    (parallel ? "#define PARALLEL\n" : "") + (sceneDepth ? "#define SCENE_DEPTH\n" : "") +
    (directColor ? "#define DIRECT_COLOR\n" : "") + (twoFields ? "#define TWO_FIELDS\n" : "") +
    (stepColors ? "#define STEP_COLORS\n" : "");
  vtkShaderProgram::Substitute(fs, "//VTK::System::Dec\n", header, false);
  std::string vs = Shaders::VertexShader;
  vtkShaderProgram::Substitute(vs, "//VTK::System::Dec\n",
    std::string("//VTK::System::Dec\n") + (parallel ? "#define PARALLEL\n" : "") +
      (directColor ? "#define DIRECT_COLOR\n" : "") + (twoFields ? "#define TWO_FIELDS\n" : ""),
    false);
  return renWin->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::vtkInternals::ReleaseGraphicsResources(
  vtkWindow* window)
{
  this->VBO->ReleaseGraphicsResources();
  this->SlabsUploaded = false;
  this->IBO->ReleaseGraphicsResources();
  this->VAO->ReleaseGraphicsResources();
  this->VAOProgram = nullptr;
  for (vtkTextureObject* t :
    { this->PsiTexture.Get(), this->PreTauTexture.Get(), this->PreColorTexture.Get(),
      this->SceneDepth.Get(), this->SceneDepthColor.Get(), this->StepTexture.Get() })
  {
    t->ReleaseGraphicsResources(window);
  }
  this->PsiTable.reset();
  this->UploadedStepColors.clear();
  this->PreIntegrator = nullptr;
  this->PreKey = 0;
  this->FBO->ReleaseGraphicsResources(window);
  this->SceneDepthFBO->ReleaseGraphicsResources(window);
  this->SceneDepthFormat[0] = -1;
  this->ImageStale = false; // its framebuffer is gone
  this->FBOSize[0] = this->FBOSize[1] = 0;
  this->Quad.reset();
}

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkPiecewiseProjectedTetrahedraMapper);
vtkCxxSetObjectMacro(
  vtkPiecewiseProjectedTetrahedraMapper, RayIntegrator, vtkUnstructuredGridVolumeRayIntegrator);

//------------------------------------------------------------------------------
vtkPiecewiseProjectedTetrahedraMapper::vtkPiecewiseProjectedTetrahedraMapper()
  : RayIntegrator(nullptr)
  , SlabTolerance(5e-4)
  , NumberOfSlabBreakpoints(0)
  , Kernel(KERNEL_NONE)
  , VisibilitySort(SORT_MPVO)
  , NumberOfTetrahedra(0)
  , NumberOfSlabs(0)
  , NumberOfForcedCells(0)
  , LastSortTime(0.0)
  , Internals(new vtkInternals)
{
  // The documented default, visible (and adjustable) before the first render.
  vtkNew<vtkPiecewiseLinearIntegrator> linear;
  this->SetRayIntegrator(linear);
}

//------------------------------------------------------------------------------
vtkPiecewiseProjectedTetrahedraMapper::~vtkPiecewiseProjectedTetrahedraMapper()
{
  this->SetRayIntegrator(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
int vtkPiecewiseProjectedTetrahedraMapper::GetKernelFor(
  vtkUnstructuredGridVolumeRayIntegrator* integrator)
{
  auto* piecewise = vtkPiecewiseRayIntegrator::SafeDownCast(integrator);
  return piecewise ? piecewise->GetKernel() : KERNEL_NONE;
}

//------------------------------------------------------------------------------
double vtkPiecewiseProjectedTetrahedraMapper::GetSpecialFunctionFitError()
{
  const SpecialFunctionFits& fits = Fits();
  double worst = 0.0;
  for (int i = 0; i <= 20000; ++i)
  {
    // Dense near 0, logarithmic up to 1e6.
    const double x = i < 10000 ? 10.0 * i / 10000.0 : 10.0 * std::pow(1e5, (i - 10000) / 10000.0);
    const double fe = SpecialFunctionFits::Fitted(0, x);
    const double fd = SpecialFunctionFits::Fitted(1, x);
    worst = std::max(worst, std::abs(fits.Evaluate(0, x) - fe) / fe);
    worst = std::max(worst, std::abs(fits.Evaluate(1, x) - fd) / fd);
  }
  return worst;
}

//------------------------------------------------------------------------------
vtkImageData* vtkPiecewiseProjectedTetrahedraMapper::GetFloatImage()
{
  return this->Internals->Image;
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::vtkInternals::ReadImage()
{
  vtkOpenGLRenderWindow* renWin = this->ImageWindow;
  if (this->ImageStale && renWin)
  {
    // Read the float framebuffer of the last render.
    renWin->MakeCurrent();
    vtkOpenGLState* ostate = renWin->GetState();
    const int width = this->FBOSize[0], height = this->FBOSize[1];
    vtkImageData* image = this->Image;
    image->SetDimensions(width, height, 1);
    image->SetSpacing(1.0, 1.0, 1.0);
    image->SetOrigin(0.0, 0.0, 0.0);
    vtkNew<vtkFloatArray> rgba;
    rgba->SetName("RGBA");
    rgba->SetNumberOfComponents(4);
    rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
    ostate->PushFramebufferBindings();
    this->FBO->Bind();
    this->FBO->ActivateReadBuffer(0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba->GetPointer(0));
    ostate->PopFramebufferBindings();
    image->GetPointData()->SetScalars(rgba);
    image->Modified();
  }
  this->ImageStale = false;
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  vtkInternals* internals = this->Internals;
  this->LastMessage.clear();
  this->Kernel = KERNEL_NONE;
  this->NumberOfTetrahedra = 0;
  this->NumberOfSlabs = 0;
  this->TimeToDraw = 0.0;
  // The float image is the last render's: empty until this one draws.
  internals->ImageStale = false;
  internals->Image->Initialize();
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  vtkUnstructuredGridBase* input = this->GetInput();
  if (!renWin || !input || !volume || !volume->GetProperty())
  {
    vtkPiecewiseErrorMacro("Needs an OpenGL render window, an input and a volume with a property.");
    return;
  }
  if (input->GetNumberOfCells() == 0)
  {
    return; // nothing to draw, as the float filter: not an error
  }
  vtkNew<vtkTimerLog> drawTimer;
  drawTimer->StartTimer();
  if (!this->RayIntegrator)
  {
    vtkNew<vtkPiecewiseLinearIntegrator> linear;
    this->SetRayIntegrator(linear);
  }
  if (GetKernelFor(this->RayIntegrator) == KERNEL_NONE)
  {
    vtkPiecewiseErrorMacro(<< this->RayIntegrator->GetClassName()
                  << " has no GPU kernel: use a Piecewise integrator. Nothing drawn.");
    return;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    vtkPiecewiseErrorMacro("No scalars to render. Nothing drawn.");
    return;
  }
  // The integrator classifies the scalars and builds the models; the mapper
  // reads its description only (vtkPiecewiseIntegratorDescription).
  auto* integrator = static_cast<vtkPiecewiseRayIntegrator*>(this->RayIntegrator);
  integrator->Initialize(volume, scalars);
  vtkPiecewiseIntegratorDescription& described = internals->Description;
  integrator->Describe(described);
  if (integrator->IsValid() && described.DataLayout == vtkPiecewiseRayIntegrator::INDEPENDENT)
  {
    vtkPiecewiseErrorMacro("Scalars with " << described.NumberOfComponents
                                  << " independent components: one component, or two or four "
                                     "dependent ones, are supported. Nothing drawn.");
    return;
  }
  if (described.Kernel == KERNEL_NONE)
  {
    return; // the integrator reported why; it would add nothing to any ray
  }
  // The layouts drawn: one component; four dependent ones (RGB direct,
  // opacity from the fourth); two dependent ones (colour from the first
  // through the colour function, opacity from the second).
  const int layout = described.DataLayout == vtkPiecewiseRayIntegrator::DEPENDENT_RGBA
    ? LAYOUT_RGBA
    : (described.DataLayout == vtkPiecewiseRayIntegrator::DEPENDENT_LA ? LAYOUT_LA : LAYOUT_SINGLE);
  const bool directColor = layout != LAYOUT_SINGLE;
  const double colorScale = described.ColorScale;
  const vtkPiecewiseTransferFunction* fullModel = described.OpacityModel;
  const vtkPiecewiseTransferFunction* fullColorModel = described.ColorModel;
  if (!internals->UpdateMesh(this, input, scalars, cellFlag, layout, colorScale))
  {
    return;
  }
  int kernel = described.Kernel;
  if (kernel == KERNEL_PRE_INTEGRATION && internals->LongestChord > described.LongestTabulatedSegment)
  {
    // The C++ integrator integrates segments longer than its tables serve
    // exactly, which the shader cannot: the exact kernel for this mesh.
    kernel = KERNEL_LINEAR;
  }

  // A discretized colour map's steps are walked per fragment (exact: the
  // colour is constant between two bin edges) rather than cut into slabs,
  // so the slabs follow the opacity alone: ParaView's default map draws as
  // many slabs as a two-node one. The pre-integration kernel keeps its
  // tables, which carry the steps.
  vtkVolumeProperty* property = volume->GetProperty();
  double stepRange[2] = { 0.0, 1.0 };
  const bool stepColors = layout == LAYOUT_SINGLE && kernel != KERNEL_PRE_INTEGRATION &&
    property->GetColorChannels(0) == 3 &&
    vtkPiecewiseTransferFunction::GetColorSteps(
      property->GetRGBTransferFunction(0), stepRange, internals->StepColors) &&
    internals->StepColors.size() <= 3 * static_cast<size_t>(MaximumStepColors);
  if (stepColors)
  {
    // The opacity's own model, built as the integrator builds its own.
    vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
    const vtkMTimeType key = std::max(
      { property->GetMTime(), opacity->GetMTime(), integrator->GetMTime() });
    if (key != internals->OpacityModelKey)
    {
      std::string error;
      if (!internals->OpacityModel.Build(nullptr, nullptr, opacity,
            property->GetScalarOpacityUnitDistance(0), described.OpacityUnits,
            described.TransferFunctionTolerance, &error))
      {
        vtkPiecewiseErrorMacro("The opacity function: " << error << ". Nothing drawn.");
        return;
      }
      internals->OpacityModelKey = key;
    }
    fullModel = &internals->OpacityModel;
  }
  // The models the slabs and the kernel use: the integrator's, simplified
  // within the slab tolerance (half to L, half to tau: a relative tau
  // error e moves a pixel by at most 2 e L_max).
  {
    // Direct colours (four components) and steps are not the model's.
    double lmax = std::max(fullModel->GetMaximumLuminance(),
      fullColorModel ? fullColorModel->GetMaximumLuminance() : 0.0);
    for (float v : internals->StepColors)
    {
      lmax = stepColors ? std::max(lmax, double(v)) : lmax;
    }
    for (int c = 0; layout == LAYOUT_RGBA && c < 3; ++c)
    {
      lmax = std::max(lmax, scalars->GetRange(c)[1] * colorScale);
    }
    const double tol = this->SlabTolerance;
    // Once per change of the models or the tolerance, not per frame.
    const std::array<double, 4> key = { static_cast<double>(fullModel->GetVersion()),
      fullColorModel ? static_cast<double>(fullColorModel->GetVersion()) : 0.0, tol, lmax };
    if (key != internals->SlabModelKey)
    {
      internals->SlabModel = fullModel->Simplified(0.5 * tol, 0.25 * tol / std::max(lmax, 1e-300));
      if (fullColorModel)
      {
        internals->SlabColorModel =
          fullColorModel->Simplified(0.5 * tol, 0.25 * tol / std::max(lmax, 1e-300));
      }
      internals->SlabModelKey = key;
    }
  }
  const vtkPiecewiseTransferFunction* model = &internals->SlabModel;
  const vtkPiecewiseTransferFunction* colorModel =
    fullColorModel ? &internals->SlabColorModel : nullptr;
  this->NumberOfSlabBreakpoints = model->GetNumberOfBreakpoints();

  int width, height, originX, originY;
  renderer->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  if (width < 1 || height < 1)
  {
    return;
  }

  // Camera and volume transforms, into the mesh's local frame (minus Shift).
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> localToWorld;
  localToWorld->DeepCopy(volume->GetMatrix());
  {
    vtkNew<vtkMatrix4x4> shift;
    for (int k = 0; k < 3; ++k)
    {
      shift->SetElement(k, 3, internals->Shift[k]);
    }
    vtkMatrix4x4::Multiply4x4(localToWorld, shift, localToWorld);
  }
  vtkNew<vtkMatrix4x4> worldToLocal;
  vtkMatrix4x4::Invert(localToWorld, worldToLocal);
  vtkNew<vtkMatrix4x4> localToDevice;
  vtkMatrix4x4::Multiply4x4(
    camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1),
    localToWorld, localToDevice);
  const bool parallel = camera->GetParallelProjection() != 0;
  double dop[3], position[4], range[2];
  camera->GetDirectionOfProjection(dop);
  camera->GetPosition(position);
  camera->GetClippingRange(range);
  position[3] = 1.0;
  double eyeLocal[4], directionLocal[4];
  worldToLocal->MultiplyPoint(position, eyeLocal);
  const double dop4[4] = { dop[0], dop[1], dop[2], 0.0 };
  worldToLocal->MultiplyPoint(dop4, directionLocal);
  // Near plane: dop.(x - (eye + near dop)) >= 0 in world, pulled back.
  const double nearWorld[4] = { dop[0], dop[1], dop[2],
    -(dop[0] * (position[0] + range[0] * dop[0]) + dop[1] * (position[1] + range[0] * dop[1]) +
      dop[2] * (position[2] + range[0] * dop[2])) };
  float nearLocal[4];
  for (int j = 0; j < 4; ++j)
  {
    double v = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      v += nearWorld[i] * localToWorld->GetElement(i, j);
    }
    nearLocal[j] = static_cast<float>(v);
  }
  // Clipping at the near plane costs a division per fragment: only when
  // some corner of the mesh's bounds is in front of it (or nearly).
  bool nearClip = false;
  {
    double bounds[6];
    input->GetBounds(bounds);
    const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    const double n = std::sqrt(nearLocal[0] * nearLocal[0] + nearLocal[1] * nearLocal[1] +
      nearLocal[2] * nearLocal[2]);
    for (int corner = 0; corner < 8; ++corner)
    {
      double side = nearLocal[3];
      for (int k = 0; k < 3; ++k)
      {
        side += nearLocal[k] * (bounds[2 * k + ((corner >> k) & 1)] - internals->Shift[k]);
      }
      nearClip = nearClip || !(side > 1e-4 * n * diagonal);
    }
  }
  float lengthMatrix[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      lengthMatrix[c * 3 + r] = static_cast<float>(localToWorld->GetElement(r, c));
    }
  }
  // A similarity (rotation, uniform scale, mirror) scales every length
  // alike: |M v| = c |v| saves a 3 x 3 product per fragment.
  float lengthScale = 0.0f;
  {
    double gram[3][3], trace = 0.0, off = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        gram[i][j] = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          gram[i][j] += localToWorld->GetElement(k, i) * localToWorld->GetElement(k, j);
        }
      }
      trace += gram[i][i];
    }
    const double c2 = trace / 3.0;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        off = std::max(off, std::abs(gram[i][j] - (i == j ? c2 : 0.0)));
      }
    }
    if (c2 > 0.0 && off <= 1e-7 * c2)
    {
      lengthScale = static_cast<float>(std::sqrt(c2));
    }
  }
  const bool mirrored = localToWorld->Determinant() < 0.0;

  // The slabs are rebuilt when the models (each interval's start, value and
  // slope, as the slabs carry them) or the kernel's need to split change.
  {
    const bool split = kernel != KERNEL_PRE_INTEGRATION;
    std::vector<float> signature = { split ? 1.0f : 0.0f };
    for (const vtkPiecewiseTransferFunction* m : { model, colorModel })
    {
      for (int j = -1; m && j < m->GetNumberOfBreakpoints(); ++j)
      {
        float value[4], slope[4];
        signature.push_back(static_cast<float>(IntervalOf(m, j, value, slope)));
        signature.insert(signature.end(), value, value + 4);
        signature.insert(signature.end(), slope, slope + 4);
      }
    }
    if (signature != internals->SlabSignature)
    {
      internals->BuildSlabs(model, split, colorModel);
      internals->SlabSignature.swap(signature);
    }
  }

  // Visibility order.
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  internals->Sort.Sort(eyeLocal, directionLocal, parallel, this->VisibilitySort == SORT_MPVO,
    internals->Order);
  // Faces turned towards the eye cover nothing GL keeps (front faces are
  // culled): they are left out of the frame's index buffer, which halves
  // llvmpipe's triangles, unless the eye is within cullMargin of their plane
  // (well above the float rounding of the positions GL transforms, relative
  // 6e-8, and well below any face that shows), where GL's own test decides.
  const double eyeNorm =
    std::sqrt(eyeLocal[0] * eyeLocal[0] + eyeLocal[1] * eyeLocal[1] + eyeLocal[2] * eyeLocal[2]);
  const double cullMargin = parallel ? 1e-6 : 1e-6 * (internals->MeshScale + eyeNorm);
  const size_t numTriangles = internals->TrianglePlanes.size();
  internals->Keep.resize(numTriangles);
  {
    const double q[4] = { parallel ? -directionLocal[0] : eyeLocal[0],
      parallel ? -directionLocal[1] : eyeLocal[1], parallel ? -directionLocal[2] : eyeLocal[2],
      parallel ? 0.0 : -1.0 };
    const std::array<double, 4>* n = internals->TrianglePlanes.data();
    std::uint8_t* keep = internals->Keep.data();
    for (size_t k = 0; k < numTriangles; ++k)
    {
      keep[k] = !(n[k][0] * q[0] + n[k][1] * q[1] + n[k][2] * q[2] + n[k][3] * q[3] > cullMargin);
    }
  }
  const std::uint8_t* keep = internals->Keep.data();
  internals->Indices.resize(3 * numTriangles);
  std::uint32_t* out = internals->Indices.data();
  // Within a cell, slabs are separated by parallel iso-planes (of each
  // field, for two dependent components). Along every ray from the eye a
  // field is monotone from the eye's value sEye (the cell's linear field
  // extended), so of two slabs on the same side of sEye the one farther
  // from it in scalar is farther along the ray, and slabs on opposite sides
  // share no ray: sort by the scalar distance from sEye to the slab's range
  // (parallel: its position along the gradient's sense). With two fields a
  // farther slab is at least as far in both, so the sum of the distances,
  // each relative to the cell's range in that field, orders them.
  const int fields = layout == LAYOUT_LA ? 2 : 1;
  std::vector<std::pair<double, std::uint32_t>> slabs;
  for (const std::uint32_t c : internals->Order)
  {
    const std::uint32_t first = internals->TetSlabs[c], last = internals->TetSlabs[c + 1];
    slabs.clear();
    if (last - first > 1)
    {
      const vtkInternals::Tet& tet = internals->Tets[c];
      double sEye[2], sense[2], span[2];
      for (int f = 0; f < 2; ++f)
      {
        const double* g = tet.Field[f];
        const double* sf = tet.S[f];
        sEye[f] = g[3];
        sense[f] = g[0] * directionLocal[0] + g[1] * directionLocal[1] + g[2] * directionLocal[2];
        for (int k = 0; k < 3; ++k)
        {
          sEye[f] += g[k] * (eyeLocal[k] - tet.Centroid[k]);
        }
        span[f] = *std::max_element(sf, sf + 4) - *std::min_element(sf, sf + 4);
        span[f] = fields > 1 && span[f] > 0.0 ? span[f] : 1.0;
      }
      for (std::uint32_t q = first; q < last; ++q)
      {
        double key = 0.0;
        for (int f = 2 - fields; f < 2; ++f)
        {
          // Field 1's range first in SlabRange, then field 0's.
          const double a = internals->SlabRange[q][2 - 2 * f];
          const double b = internals->SlabRange[q][3 - 2 * f];
          const double distance = parallel ? (sense[f] > 0.0 ? a : -b)
                                           : std::max({ a - sEye[f], sEye[f] - b, 0.0 });
          key += distance / span[f];
        }
        slabs.emplace_back(key, q);
      }
      std::sort(slabs.begin(), slabs.end(), std::greater<std::pair<double, std::uint32_t>>());
    }
    else if (last > first)
    {
      slabs.emplace_back(0.0, first);
    }
    for (const auto& slab : slabs)
    {
      const std::uint32_t* t = internals->SlabTriangles.data();
      const std::uint32_t t0 = internals->SlabFirst[slab.second] / 3;
      const std::uint32_t t1 = internals->SlabFirst[slab.second + 1] / 3;
      for (std::uint32_t k = t0; k < t1; ++k)
      {
        if (keep[k])
        {
          *out++ = t[3 * k];
          *out++ = t[3 * k + 1];
          *out++ = t[3 * k + 2];
        }
      }
    }
  }
  internals->Indices.resize(out - internals->Indices.data());
  timer->StopTimer();
  this->LastSortTime = timer->GetElapsedTime();
  this->NumberOfForcedCells = internals->Sort.GetNumberOfForcedCells();

  vtkOpenGLClearErrorMacro();
  vtkOpenGLState* ostate = renWin->GetState();

  // Mesh buffers (static until the mesh changes) and this frame's order.
  if (!internals->SlabsUploaded)
  {
    internals->VBO->Upload(internals->Vertices, vtkOpenGLBufferObject::ArrayBuffer);
    internals->SlabsUploaded = true;
  }
  internals->IBO->Upload(internals->Indices, vtkOpenGLBufferObject::ElementArrayBuffer);

  // Kernel tables.
  float psiSize[2] = { 2.0f, 2.0f };
  float preAxes[4] = { 0.0f, 1.0f, 1.0f, 2.0f };
  float preLengths[4] = { 0.0f, 1.0f, 2.0f, 1.0f };
  vtkTextureObject* psiTexture = nullptr;
  vtkTextureObject* preTau = nullptr;
  vtkTextureObject* preColor = nullptr;
  if (kernel == KERNEL_PSI_TABLE)
  {
    const int* size = described.PsiTableSize; // TableSize, or the size TableTolerance chose
    const auto& table = described.PsiTable;
    if (table != internals->PsiTable)
    {
      internals->PsiTable = table;
      vtkTextureObject* t = internals->PsiTexture;
      ResetTexture(t, renWin, vtkTextureObject::Linear);
      // beta[i * NR + j]: rows along w (NG), columns along q (NR).
      t->Create2DFromRaw(size[1], size[0], 1, VTK_FLOAT, const_cast<float*>(table->data()));
    }
    psiSize[0] = static_cast<float>(size[1]);
    psiSize[1] = static_cast<float>(size[0]);
    psiTexture = internals->PsiTexture;
  }
  else if (kernel == KERNEL_PRE_INTEGRATION)
  {
    const int n = described.TableScalarResolution, nk = described.TableLengthResolution;
    // The tables change with the model (property), the integrator and the
    // input (automatic maximum length).
    const vtkMTimeType key = std::max(
      { volume->GetProperty()->GetMTime(), integrator->GetMTime(), input->GetMTime() });
    if (key != internals->PreKey || internals->PreIntegrator != integrator)
    {
      internals->PreKey = key;
      internals->PreIntegrator = integrator;
      // The hardware's (tri)linear filter is the lookup's interpolation.
      ResetTexture(internals->PreTauTexture, renWin, vtkTextureObject::Linear);
      ResetTexture(internals->PreColorTexture, renWin, vtkTextureObject::Linear);
      const std::vector<float>& tau = *described.MeanTauTable;
      const std::vector<float>& ratio = *described.ColorPerOpacityTable;
      internals->PreTauTexture->Create2DFromRaw(n, n, 1, VTK_FLOAT, const_cast<float*>(tau.data()));
      // T C / alpha: its trilinear filter is the tau-weighted interpolation
      // sum_c w_c T_c (C / alpha)_c of vtkPiecewisePreIntegrator::LookUp.
      std::vector<float> weighted(ratio.size());
      for (size_t e = 0; e < tau.size(); ++e)
      {
        for (size_t q = 3 * e * nk; q < 3 * (e + 1) * nk; ++q)
        {
          weighted[q] = tau[e] * ratio[q];
        }
      }
      internals->PreColorTexture->Create3DFromRaw(nk, n, n, 3, VTK_FLOAT, weighted.data());
    }
    const double* srange = described.TableScalarRange;
    preAxes[0] = static_cast<float>(srange[0]);
    preAxes[1] = static_cast<float>(srange[1]);
    preAxes[2] = static_cast<float>((n - 1) / (srange[1] - srange[0]));
    preAxes[3] = static_cast<float>(n);
    preLengths[0] = static_cast<float>(described.TableLogMinimumLength);
    preLengths[1] = static_cast<float>(described.TableLogLengthScale);
    preLengths[2] = static_cast<float>(nk);
    preLengths[3] = static_cast<float>(described.TableMaximumLength);
    preTau = internals->PreTauTexture;
    preColor = internals->PreColorTexture;
  }

  // Opaque geometry drawn before the volume ends the rays at its depth, as
  // in VTK's ray-cast mappers: capture the depth buffer when the renderer
  // has any visible prop other than volumes (their passes write no depth).
  bool sceneDepth = false;
  {
    vtkPropCollection* props = renderer->GetViewProps();
    vtkCollectionSimpleIterator it;
    props->InitTraversal(it);
    while (vtkProp* prop = props->GetNextProp(it))
    {
      sceneDepth = sceneDepth ||
        (prop->GetVisibility() && vtkProp3D::SafeDownCast(prop) && !vtkVolume::SafeDownCast(prop));
    }
  }
  const int captured =
    sceneDepth ? internals->CaptureSceneDepth(renWin, originX, originY, width, height) : 0;
  if (sceneDepth && captured < 0)
  {
    if (!internals->WarnedSceneDepth)
    {
      vtkPiecewiseWarningMacro("The renderer's depth buffer cannot be read: opaque geometry does not "
                      "occlude the volume.");
      internals->WarnedSceneDepth = true;
    }
  }
  sceneDepth = captured > 0;
  vtkShaderProgram* program = internals->ReadyProgram(
    renWin, kernel, parallel, nearClip, lengthScale > 0.0f, sceneDepth, directColor,
    layout == LAYOUT_LA, stepColors && kernel != KERNEL_PRE_INTEGRATION);
  if (!program)
  {
    vtkPiecewiseErrorMacro("The shader program did not compile. Nothing drawn.");
    return;
  }
  if (program != internals->VAOProgram)
  {
    internals->VAO->ShaderProgramChanged();
    internals->VAO->Bind();
    internals->VBO->Bind();
    // The vertex record in vec4s (vtkInternals::VertexFloats()); the
    // colours exist for dependent components only, the colour scalar and
    // its bounds for two.
    const char* attributes[] = { "vertexMC", "cellCenterIn", "cellPlane0", "cellPlane1",
      "cellPlane2", "cellPlane3", "cellFieldIn", "cellColorRIn", "cellColorGIn", "cellColorBIn",
      "cellValueIn", "cellSlopeIn", "cellIntervalIn", "cellField0In", "cellBounds0In" };
    int vec4 = 0;
    for (int a = 0; a < 15; ++a)
    {
      const bool color = a >= 1 + CellVec4s && a < 1 + CellVec4s + ColorVec4s;
      const bool field0 = a >= 13;
      if ((color && !directColor) || (field0 && layout != LAYOUT_LA))
      {
        continue; // not in the record
      }
      // The kernels read different ones.
      if (program->IsAttributeUsed(attributes[a]))
      {
        internals->VAO->AddAttributeArray(program, internals->VBO, attributes[a],
          4 * vec4 * static_cast<int>(sizeof(float)), internals->VertexFloats() * sizeof(float),
          VTK_FLOAT, a == 0 ? 3 : 4, false);
      }
      ++vec4;
    }
    internals->VAO->Release();
    internals->VAOProgram = program;
  }

  // The float framebuffer, the renderer's size.
  if (internals->FBOSize[0] != width || internals->FBOSize[1] != height)
  {
    ostate->PushFramebufferBindings();
    internals->FBO->SetContext(renWin);
    if (internals->FBOSize[0] == 0)
    {
      internals->FBO->PopulateFramebuffer(width, height, true, 1, VTK_FLOAT, false, 0, 0);
    }
    else
    {
      internals->FBO->Bind();
      internals->FBO->Resize(width, height);
    }
    ostate->PopFramebufferBindings();
    internals->FBOSize[0] = width;
    internals->FBOSize[1] = height;
  }

  {
    ostate->PushFramebufferBindings();
    internals->FBO->Bind();
    internals->FBO->ActivateDrawBuffer(0);
    vtkOpenGLState::ScopedglViewport viewport(ostate);
    vtkOpenGLState::ScopedglScissor scissor(ostate);
    vtkOpenGLState::ScopedglClearColor clearColor(ostate);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(ostate);
    vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
    vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable cull(ostate, GL_CULL_FACE);
    vtkOpenGLState::ScopedglEnableDisable scissorTest(ostate, GL_SCISSOR_TEST);
    ostate->vtkglViewport(0, 0, width, height);
    ostate->vtkglScissor(0, 0, width, height);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->vtkglEnable(GL_BLEND);
    // Premultiplied *over*, back to front, for colour and alpha alike.
    ostate->vtkglBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDepthMask(GL_FALSE);
    // Keep the faces facing away from the eye (outward windings).
    ostate->vtkglEnable(GL_CULL_FACE);
    ostate->vtkglCullFace(mirrored ? GL_BACK : GL_FRONT);

    float mcdc[16];
    ColumnMajor(localToDevice, mcdc);
    program->SetUniformMatrix4x4("MCDCMatrix", mcdc);
    const float eye[3] = { static_cast<float>(eyeLocal[0]), static_cast<float>(eyeLocal[1]),
      static_cast<float>(eyeLocal[2]) };
    const float dir[3] = { static_cast<float>(directionLocal[0]),
      static_cast<float>(directionLocal[1]), static_cast<float>(directionLocal[2]) };
    program->SetUniform3f("eyeLocal", eye);
    program->SetUniform3f("directionLocal", dir);
    program->SetUniform4f("nearPlaneLocal", nearLocal);
    if (lengthScale > 0.0f)
    {
      program->SetUniformf("lengthScale", lengthScale);
    }
    else
    {
      program->SetUniformMatrix3x3("lengthMatrix", lengthMatrix);
    }
    // The model's constant values below and above its breakpoints (the
    // pre-integration kernel's pieces outside the table).
    float below[4], above[4], slope[4];
    IntervalOf(model, -1, below, slope);
    IntervalOf(model, model->GetNumberOfBreakpoints() - 1, above, slope);
    program->SetUniform4f("preBelow", below);
    program->SetUniform4f("preAbove", above);
    program->SetUniform1fv("erfcxCoefficients", Shaders::DawsonTerms, Fits().Erfcx);
    program->SetUniform1fv("dawsonLow", Shaders::DawsonTerms, Fits().DawsonLow);
    program->SetUniform1fv("dawsonHigh", Shaders::DawsonTerms, Fits().DawsonHigh);
    // Texel centres at the table's ends: coordinate (x (N - 1) + 0.5) / N.
    const float psiMap[4] = { (psiSize[0] - 1.0f) / psiSize[0], (psiSize[1] - 1.0f) / psiSize[1],
      0.5f / psiSize[0], 0.5f / psiSize[1] };
    program->SetUniform4f("psiTableMap", psiMap);
    program->SetUniform4f("preAxes", preAxes);
    program->SetUniform4f("preLengths", preLengths);

    std::vector<std::pair<const char*, vtkTextureObject*>> textures;
    if (stepColors && kernel != KERNEL_PRE_INTEGRATION)
    {
      const int n = static_cast<int>(internals->StepColors.size() / 3);
      if (internals->StepColors != internals->UploadedStepColors)
      {
        vtkTextureObject* t = internals->StepTexture;
        ResetTexture(t, renWin, vtkTextureObject::Nearest);
        t->Create2DFromRaw(n, 1, 3, VTK_FLOAT, internals->StepColors.data());
        internals->UploadedStepColors = internals->StepColors;
      }
      const float axis[3] = { static_cast<float>(stepRange[0]),
        static_cast<float>(n / (stepRange[1] - stepRange[0])), static_cast<float>(n) };
      program->SetUniform3f("stepAxis", axis);
      textures.emplace_back("stepColors", internals->StepTexture.Get());
    }
    if (psiTexture)
    {
      textures.emplace_back("psiTable", psiTexture);
    }
    if (preTau)
    {
      textures.emplace_back("preMeanTau", preTau);
      textures.emplace_back("preColor", preColor);
    }
    if (sceneDepth)
    {
      textures.emplace_back("sceneDepth", internals->SceneDepth.Get());
    }
    for (auto& t : textures)
    {
      t.second->Activate();
      program->SetUniformi(t.first, t.second->GetTextureUnit());
    }

    internals->VAO->Bind();
    internals->IBO->Bind();
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(internals->Indices.size()), GL_UNSIGNED_INT,
      nullptr);
    internals->IBO->Release();
    internals->VAO->Release();
    for (auto& t : textures)
    {
      t.second->Deactivate();
    }
    ostate->vtkglCullFace(GL_BACK);

    internals->ImageWindow = renWin;
    internals->ImageStale = true;
    ostate->PopFramebufferBindings();
    // Kept at the end of every render (under 1 % of a frame, measured by
    // the benchmark's read-back column): the window's resources, this
    // framebuffer among them, go before its props are told, so a later
    // read could find nothing.
    internals->ReadImage();
  }

  // Composite the float image onto the window: premultiplied *over*.
  {
    if (!internals->Quad)
    {
      internals->Quad.reset(
        new vtkOpenGLQuadHelper(renWin, nullptr, Shaders::CompositeShader, nullptr));
    }
    else
    {
      renWin->GetShaderCache()->ReadyShaderProgram(internals->Quad->Program);
    }
    vtkShaderProgram* quad = internals->Quad->Program;
    if (quad)
    {
      vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(ostate);
      vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
      vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
      vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
      ostate->vtkglEnable(GL_BLEND);
      ostate->vtkglBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      ostate->vtkglDisable(GL_DEPTH_TEST);
      ostate->vtkglDepthMask(GL_FALSE);
      vtkTextureObject* color = internals->FBO->GetColorAttachmentAsTextureObject(0);
      color->Activate();
      quad->SetUniformi("image", color->GetTextureUnit());
      internals->Quad->Render();
      color->Deactivate();
    }
  }
  vtkOpenGLCheckErrorMacro("failed after Render");
  this->Kernel = kernel;
  drawTimer->StopTimer();
  this->TimeToDraw = drawTimer->GetElapsedTime();
  this->NumberOfTetrahedra = static_cast<vtkIdType>(internals->Tets.size());
  this->NumberOfSlabs = static_cast<vtkIdType>(internals->SlabRange.size());
}

//------------------------------------------------------------------------------
void vtkPiecewiseProjectedTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RayIntegrator: ";
  if (this->RayIntegrator)
  {
    static const char* names[] = { "none (unsupported)", "Homogeneous", "Linear", "PsiTable",
      "PreIntegration" };
    const int k = GetKernelFor(this->RayIntegrator);
    auto* piecewise = vtkPiecewiseRayIntegrator::SafeDownCast(this->RayIntegrator);
    os << this->RayIntegrator->GetClassName() << " (GPU kernel " << names[k]
       << (piecewise && !piecewise->GetKernelIsOwn()
              ? ", the exact kernel in place of the integrator's own"
              : "")
       << ")\n";
  }
  else
  {
    os << "(none: vtkPiecewiseLinearIntegrator at the first render)\n";
  }
  os << indent << "VisibilitySort: " << (this->VisibilitySort == SORT_MPVO ? "MPVO" : "Centroid")
     << "\n";
  os << indent << "NumberOfTetrahedra: " << this->NumberOfTetrahedra << "\n";
 os << indent << "NumberOfSlabs: " << this->NumberOfSlabs << "\n";
  os << indent << "NumberOfForcedCells: " << this->NumberOfForcedCells << "\n";
  os << indent << "LastSortTime: " << this->LastSortTime << "\n";
}
