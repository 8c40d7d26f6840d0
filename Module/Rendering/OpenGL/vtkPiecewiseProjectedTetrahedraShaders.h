/**
 * @file   vtkPiecewiseProjectedTetrahedraShaders.h
 * @brief  GLSL of vtkPiecewiseProjectedTetrahedraMapper (private header).
 *
 * The fragment shader mirrors the C++ core under the same names: the kernels
 * Homogeneous, Linear and PsiTable of vtkPiecewiseKernels.h (Linear after
 * vtkPiecewiseLinearKernel::Weights), and for the pre-integration kernel the
 * table path of vtkPiecewisePreIntegrator (PreSegment, PreInside, PreLookUp),
 * so the two can be read side by side. Either each slab lies in one
 * interval of the model, or (WALK_MODEL) the fragment walks the intervals
 * of its cell as vtkPiecewiseTransferFunction::ForEachPiece does, and the
 * pre-integration tables carry the breakpoints (see
 * vtkPiecewiseProjectedTetrahedraMapper). All arithmetic is float. The
 * kernel and the variants are chosen by #defines inserted after the version
 * line.
 */
#ifndef vtkPiecewiseProjectedTetrahedraShaders_h
#define vtkPiecewiseProjectedTetrahedraShaders_h

#include "vtkPiecewiseLinearKernelFits.h" // For the fits' sizes

namespace vtkPiecewiseProjectedTetrahedraShaders
{
/// The special-function fits the Linear kernel evaluates (their sizes and
/// map; the coefficients are uniforms): vtkPiecewiseLinearKernelFits.
constexpr int ErfcxTerms = vtkPiecewiseLinearKernelFits::ErfcxTerms;
constexpr int DawsonTerms = vtkPiecewiseLinearKernelFits::DawsonTerms;
constexpr double ChebyshevScale = vtkPiecewiseLinearKernelFits::ChebyshevScale;
/// The Linear kernel's power series for optical depths a + b up to
/// SeriesMaximum, with SeriesTerms terms (the last below 1e-8 of the sum);
/// above, the closed forms, whose cancellation is then at most ~5 (a few
/// 1e-7 in float). The C++ kernel switches at 1 for double precision.
constexpr double SeriesMaximum = 0.5;
constexpr int SeriesTerms = 10;

// Each tetrahedron is drawn as its own four outward faces; culling keeps the
// ones facing away from the eye, which cover the footprint exactly once. The
// cell's data rides on its four vertices. Everything a fragment needs that
// is affine in its position (the ray-plane terms, the scalar and its rate
// along the ray) is computed per vertex and interpolated, which is exact
// for affine functions under perspective-correct interpolation; what is the
// same for the whole cell is flat. Few varyings: llvmpipe sets up every one
// per triangle.
constexpr const char* VertexShader = R"GLSL(//VTK::System::Dec
in vec3 vertexMC; // position relative to the mesh centre
in vec4 cellCenterIn;
in vec4 cellPlane0, cellPlane1, cellPlane2, cellPlane3;
in vec4 cellFieldIn; // the scalar: f(x) = f.xyz . (x - centre) + f.w
in vec4 cellValueIn, cellSlopeIn, cellIntervalIn;
#if defined(DIRECT_COLOR)
in vec4 cellColorRIn, cellColorGIn, cellColorBIn; // linear forms, as cellFieldIn
out vec3 colorTerm, colorRate; // the direct colour here, its rate along the ray
#endif
#if defined(TWO_FIELDS)
// The colour's scalar (a linear form) and the slab's bounds in it.
in vec4 cellField0In, cellBounds0In;
out vec2 scalar0Term; // the colour's scalar here, its rate along the ray
flat out vec2 cellBounds0;
#endif
uniform mat4 MCDCMatrix;
#if defined(PARALLEL)
uniform vec3 directionLocal;
out vec3 positionLocal;
#else
uniform vec3 eyeLocal;
out vec3 rayDirection; // x - eye: the ray leaves the cell at t = 1
#endif
// The barycentric coordinates of this point (lambda_k = -(n_k.x + d_k),
// centroid-relative planes), interpolated; per cell, flat: the planes'
// values at the eye (perspective) or their rates n_k.v along the direction
// of projection (parallel). The fragment finds where its ray enters from
// these without cancellation (see the fragment shader).
out vec4 planeTerm;
flat out vec4 cellRayTerm;
out vec2 scalarTerm; // the scalar at this point, its rate along the ray
flat out vec4 cellValue, cellSlope, cellInterval;
void main()
{
  mat4 planes = mat4(cellPlane0, cellPlane1, cellPlane2, cellPlane3);
  // s = sum_k lambda_k s_k with lambda_k = -(n_k.x + d_k): one linear form,
  // made once per cell in double.
  vec4 gradient = cellFieldIn;
  vec3 p = vertexMC - cellCenterIn.xyz;
  planeTerm = -(vec4(p, 1.0) * planes);
#if defined(PARALLEL)
  positionLocal = vertexMC;
  cellRayTerm = vec4(directionLocal, 0.0) * planes;
  scalarTerm = vec2(dot(gradient.xyz, p) + gradient.w, dot(gradient.xyz, directionLocal));
#else
  rayDirection = vertexMC - eyeLocal;
  cellRayTerm = vec4(eyeLocal - cellCenterIn.xyz, 1.0) * planes;
  scalarTerm = vec2(dot(gradient.xyz, p) + gradient.w, dot(gradient.xyz, rayDirection));
#endif
#if defined(DIRECT_COLOR)
  // Each channel is a linear field too.
#if defined(PARALLEL)
  vec3 along = directionLocal;
#else
  vec3 along = rayDirection;
#endif
  vec4 gr = cellColorRIn, gg = cellColorGIn, gb = cellColorBIn;
  colorTerm = vec3(dot(gr.xyz, p) + gr.w, dot(gg.xyz, p) + gg.w, dot(gb.xyz, p) + gb.w);
  colorRate = vec3(dot(gr.xyz, along), dot(gg.xyz, along), dot(gb.xyz, along));
#endif
#if defined(TWO_FIELDS)
  vec4 g0 = cellField0In;
  scalar0Term = vec2(dot(g0.xyz, p) + g0.w, dot(g0.xyz, along));
  cellBounds0 = cellBounds0In.xy;
#endif
  cellValue = cellValueIn;
  cellSlope = cellSlopeIn;
  cellInterval = cellIntervalIn;
  gl_Position = MCDCMatrix * vec4(vertexMC, 1.0);
}
)GLSL";

constexpr const char* FragmentShader = R"GLSL(//VTK::System::Dec
#if defined(PARALLEL)
in vec3 positionLocal;
#else
in vec3 rayDirection;
#endif
in vec4 planeTerm;
flat in vec4 cellRayTerm;
in vec2 scalarTerm;
#if defined(DIRECT_COLOR)
in vec3 colorTerm, colorRate;
#endif
#if defined(TWO_FIELDS)
// Two dependent components: the slab lies in one interval of the colour's
// model too, cellBounds0.x <= s0 <= cellBounds0.y, on which the colour is
// the linear field colorTerm.
in vec2 scalar0Term;
flat in vec2 cellBounds0;
#endif
// The cell's 4 face planes (relative to its centroid, outward, scaled so
// that -(n.x + d) is the barycentric coordinate of the opposite vertex) meet
// the ray at -num_k / den_k: see the vertex shader.
// The slab (the cell's part with cellInterval.y <= s <= cellInterval.z) lies
// in one interval of the model: L and tau there are cellValue +
// (s - cellInterval.x) cellSlope.
flat in vec4 cellValue, cellSlope, cellInterval;

#if defined(PARALLEL)
uniform vec3 directionLocal; // the direction of projection
#else
uniform vec3 eyeLocal;       // the eye
#endif
uniform vec4 nearPlaneLocal; // visible where n.x + d >= 0
#if defined(SCENE_DEPTH)
uniform mat4 MCDCMatrix;      // mesh frame to clip coordinates
uniform sampler2D sceneDepth; // the opaque geometry's window depth, per pixel
#endif
#if defined(LENGTH_SCALE)
uniform float lengthScale;   // local lengths to world lengths (a similarity)
#else
uniform mat3 lengthMatrix;   // local vectors to world lengths
#endif
uniform float erfcxCoefficients[DAWSON_TERMS]; // zeros beyond ERFCX_TERMS
uniform float dawsonLow[DAWSON_TERMS];  // u in [-1, 0]
uniform float dawsonHigh[DAWSON_TERMS]; // u in [0, 1]
uniform sampler2D psiTable; // beta over (q, w), GL_LINEAR
uniform vec4 psiTableMap;   // texture coordinate = (q, w) * xy + zw
uniform sampler2D preMeanTau; // T over (j back, i front), GL_LINEAR
uniform sampler3D preColor;   // T C / alpha over (k length, j back, i front), GL_LINEAR
uniform vec4 preAxes;         // smin, smax, (N-1)/(smax-smin), N
uniform vec4 preLengths;      // log of the first length, (K-1)/ln range, K, lmax
uniform vec4 preBelow, preAbove; // the model's constant (L rgb, tau) outside [smin, smax]
#if defined(STEP_COLORS)
uniform sampler2D stepColors; // a discretized map's bins: N x 1 RGB, nearest
uniform vec3 stepAxis;        // range start, N / range width, N
#endif
#if defined(WALK_MODEL)
// The model's intervals -1..n-1 in texel columns 0..n, nearest: row 0 the
// value (L rgb, tau) at x0, row 1 the slope, row 2 (x0, lower, upper, 0).
// The cell's value is (first, last, 0, 0): the intervals its range meets.
uniform sampler2D modelIntervals;
#endif
//VTK::Output::Dec

const float OpaqueAlpha = 0.99999994;

void Under(inout vec4 acc, vec4 c)
{
  acc.rgb += (1.0 - acc.a) * c.rgb;
  acc.a += (1.0 - acc.a) * c.a;
}

// 1 - exp(-x) for x >= 0 without cancellation.
float Opacity(float x)
{
  if (x < 0.125)
  {
    return x * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x * (1.0 / 120.0 -
      x * (1.0 / 720.0))))));
  }
  return 1.0 - exp(-x);
}

vec4 Emit(vec4 f, vec4 b, float wf, float wb, float alpha)
{
  return vec4(wf * f.rgb + wb * b.rgb, alpha);
}

// vtkPiecewiseKernels::Homogeneous.
vec4 Homogeneous(float l, vec4 f, vec4 b)
{
  float a = max(f.a * l, 0.0), c = max(b.a * l, 0.0), s = a + c;
  if (!(s > 0.0))
  {
    return vec4(0.0);
  }
  if (isinf(s))
  {
    float wf = a >= c ? 1.0 : 0.5;
    return Emit(f, b, wf, 1.0 - wf, 1.0);
  }
  float alpha = Opacity(0.5 * s);
  float wf = (2.0 * a + c) / (3.0 * s);
  return Emit(f, b, alpha * wf, alpha * (1.0 - wf), alpha);
}

// Chebyshev series (Clenshaw) of the fits made in C++ from
// vtkPiecewiseLinearKernel::Erfcx and ::Dawson, in u = (x - K)/(x + K),
// x >= 0. The erfcx coefficients are padded with zeros to DAWSON_TERMS.
// erfcx (rising tau) or Dawson's F (falling tau) at the two ends x = (a, b)
// / sqrt(2 |d|), in one Chebyshev pass: llvmpipe runs both sides of every
// branch, so one pass with the coefficients selected per term costs half of
// an erfcx pass and a Dawson pass.
#define SPECIAL_COEFFICIENT(k)                                                                     \
  (rising ? vec2(erfcxCoefficients[k])                                                             \
          : vec2(high.x ? dawsonHigh[k] : dawsonLow[k], high.y ? dawsonHigh[k] : dawsonLow[k]))
vec2 Special(bool rising, vec2 x)
{
  vec2 u = (x - CHEBYSHEV_SCALE) / (x + CHEBYSHEV_SCALE);
  // erfcx(x) (K + x) on u in [-1, 1]; F(x) (K^2 + x^2) / x on each half.
  bvec2 high = greaterThanEqual(u, vec2(0.0));
  vec2 t = rising ? u : 2.0 * u + mix(vec2(1.0), vec2(-1.0), high);
  vec2 b1 = vec2(0.0), b2 = vec2(0.0);
  for (int k = DAWSON_TERMS - 1; k >= 1; --k)
  {
    vec2 next = 2.0 * t * b1 - b2 + SPECIAL_COEFFICIENT(k);
    b2 = b1;
    b1 = next;
  }
  vec2 r = t * b1 - b2 + SPECIAL_COEFFICIENT(0);
  return rising ? r / (CHEBYSHEV_SCALE + x) : r * x / (CHEBYSHEV_SCALE * CHEBYSHEV_SCALE + x * x);
}

// vtkPiecewiseKernels::Linear (vtkPiecewiseLinearKernel::Weights): exact
// for L and tau linear; the power series for a + b <= 1, erfcx/Dawson above.
vec4 Linear(float l, vec4 f, vec4 bk)
{
  float a = f.a * l, b = bk.a * l;
  a = a > 0.0 ? a : 0.0;
  b = b > 0.0 ? b : 0.0;
  if (isinf(a) || isinf(b))
  {
    return vec4(f.rgb, 1.0);
  }
  float s = a + b;
  if (s == 0.0)
  {
    return vec4(0.0);
  }
  float d = b - a;
  if (s <= SERIES_MAXIMUM)
  {
    // e^{-T(u)} = sum c_n u^n, (n+1) c_{n+1} = -(a c_n + d c_{n-1}); for
    // a + b <= SERIES_MAXIMUM the terms fall below float rounding within
    // SERIES_TERMS. A fixed count (unrolled, constant denominators) rather
    // than a convergence test: llvmpipe runs a loop until its slowest
    // fragment is done.
    float c0 = 1.0, cm = 0.0, kB = a + 2.0 * b, kF = 2.0 * a + b;
    float sumB = 0.0, sumF = 0.0;
    for (int n = 0; n < SERIES_TERMS; ++n)
    {
      float fn = float(n);
      float r = 1.0 / ((fn + 1.0) * (fn + 2.0) * (fn + 3.0));
      sumB += c0 * kB * (fn + 1.0) * r;
      sumF += c0 * kF * r;
      kB += b;
      kF += b;
      float c1 = -(a * c0 + d * cm) / (fn + 1.0);
      cm = c0;
      c0 = c1;
    }
    return Emit(f, bk, sumF, sumB, sumF + sumB);
  }
  float zeta = exp(-0.5 * s);
  float alpha = 1.0 - zeta;
  // Rising tau (d > 0): psi = sqrt(pi) r (erfcx(a r) - zeta erfcx(b r));
  // falling: psi = 2 r (F(a r) - zeta F(b r)); r = 1 / sqrt(2 |d|).
  bool rising = d > 0.0;
  float ir = inversesqrt(2.0 * abs(d));
  vec2 g = Special(rising, vec2(a, b) * ir);
  float psi = (rising ? 1.7724538509 : 2.0) * ir * (g.x - zeta * g.y);
  psi = d == 0.0 ? alpha / a : psi;
  float wb = clamp(psi - zeta, 0.0, alpha);
  return Emit(f, bk, max(alpha - wb, 0.0), wb, alpha);
}

// vtkPiecewiseKernels::PsiTable: exact alpha, beta from the shared table
// on w = 1 - 1/sqrt(1 + t), q = sqrt(a / (a + b)), hardware bilinear.
vec4 PsiTable(float l, vec4 f, vec4 b)
{
  float a = max(f.a * l, 0.0), c = max(b.a * l, 0.0), s = a + c;
  if (!(s > 0.0))
  {
    return vec4(0.0);
  }
  float t = 0.5 * s;
  if (isinf(t))
  {
    return vec4(f.rgb, 1.0);
  }
  float alpha = Opacity(t);
  float w = t / ((1.0 + t) + sqrt(1.0 + t)); // 1 - 1/sqrt(1+t) without cancellation
  float q = sqrt(a / s);
  vec2 coord = vec2(q, w) * psiTableMap.xy + psiTableMap.zw; // texel centres at the ends
  float beta = texture(psiTable, coord).r;
  return Emit(f, b, alpha * (1.0 - beta), alpha * beta, alpha);
}

vec4 Kernel(float l, vec4 f, vec4 b)
{
#if defined(KERNEL_HOMOGENEOUS)
  return Homogeneous(l, f, b);
#elif defined(KERNEL_PSI_TABLE)
  return PsiTable(l, f, b);
#else
  return Linear(l, f, b);
#endif
}

#if defined(STEP_COLORS)
// A discretized colour map's steps, walked: along the piece tau is linear
// (the slabs follow the opacity alone) and the colour constant between two
// bin edges, so each run between edges is exact whatever the kernel (all of
// them give L alpha for constant L): C = sum_k L_k (T(u_k) - T(u_k+1)),
// T(u) = e^-D(u), D(u) = u (a + c u), c = (b - a)/2 the optical depth from
// the front. alpha comes from the whole piece without cancellation, and a
// piece inside one bin (most of them) is L alpha; one exponential per edge
// crossed (llvmpipe runs both sides of a branch, so no series there): the
// differences of T lose at most float rounding of 1 per edge.
vec4 Steps(float l, float sf, float sb, float tf, float tb)
{
  float a = max(tf * l, 0.0), b = max(tb * l, 0.0);
  float n = stepAxis.z;
  float xf = (sf - stepAxis.x) * stepAxis.y, xb = (sb - stepAxis.x) * stepAxis.y;
  int kf = int(clamp(floor(xf), 0.0, n - 1.0)), kb = int(clamp(floor(xb), 0.0, n - 1.0));
  if (isinf(a) || isinf(b))
  {
    return vec4(texelFetch(stepColors, ivec2(kf, 0), 0).rgb, 1.0);
  }
  float alpha = Opacity(0.5 * (a + b));
  float c = 0.5 * (b - a);
  int dir = kb > kf ? 1 : -1;
  int count = abs(kb - kf);
  float inv = xb != xf ? 1.0 / (xb - xf) : 0.0;
  vec3 rgb = vec3(0.0);
  float T = 1.0;
  int k = kf;
  for (int i = 0; i < count; ++i)
  {
    // The run in bin k ends at its edge towards kb.
    float u = clamp((float(dir > 0 ? k + 1 : k) - xf) * inv, 0.0, 1.0);
    float next = exp(-u * (a + c * u));
    rgb += (T - next) * texelFetch(stepColors, ivec2(k, 0), 0).rgb;
    T = next;
    k += dir;
  }
  rgb += (T - (1.0 - alpha)) * texelFetch(stepColors, ivec2(kb, 0), 0).rgb;
  return vec4(rgb, alpha);
}
#endif

#if defined(WALK_MODEL)
// The interval of [first, last] holding s (the ends open outwards, so that
// scalars rounded past the cell's range still fall in one): bisection on
// the intervals' lower bounds, at most 13 fetches for 4096 intervals.
int FindInterval(float s, int first, int last)
{
  int lo = first, hi = last;
  for (int it = 0; it < 13 && lo < hi; ++it)
  {
    int mid = (lo + hi + 1) / 2;
    if (s >= texelFetch(modelIntervals, ivec2(mid + 1, 2), 0).y)
    {
      lo = mid;
    }
    else
    {
      hi = mid - 1;
    }
  }
  return lo;
}

// vtkPiecewiseTransferFunction::ForEachPiece: the fragment's segment cut
// where it crosses a breakpoint of its cell's intervals, front to back,
// one kernel call per piece, composited under; the ends of a piece inside
// the segment are the breakpoints themselves.
vec4 Walk(float l, float sf, float sb)
{
  int first = int(cellValue.x), last = int(cellValue.y);
  int jf = FindInterval(sf, first, last), jb = FindInterval(sb, first, last);
  int dir = jb >= jf ? 1 : -1;
  int count = abs(jb - jf) + 1;
  float inv = count > 1 ? 1.0 / (sb - sf) : 0.0; // sf != sb when they differ
  vec4 acc = vec4(0.0);
  float u0 = 0.0, a = sf;
  for (int k = 0; k < count; ++k)
  {
    int column = jf + dir * k + 1;
    vec4 bounds = texelFetch(modelIntervals, ivec2(column, 2), 0);
    float u1 = 1.0, b = sb;
    if (k + 1 < count)
    {
      b = dir > 0 ? bounds.z : bounds.y; // the breakpoint leaving the interval
      u1 = clamp((b - sf) * inv, u0, 1.0);
    }
    vec4 value = texelFetch(modelIntervals, ivec2(column, 0), 0);
    vec4 slope = texelFetch(modelIntervals, ivec2(column, 1), 0);
    Under(acc, Kernel((u1 - u0) * l, max(value + (a - bounds.x) * slope, 0.0),
      max(value + (b - bounds.x) * slope, 0.0)));
    u0 = u1;
    a = b;
  }
  return acc;
}
#endif

#if defined(KERNEL_PRE_INTEGRATION)
vec4 ConstantPiece(float l, vec4 v)
{
  float alpha = Opacity(max(v.a * l, 0.0));
  return vec4(v.rgb * alpha, alpha);
}

// vtkPiecewisePreIntegrator::LookUp: tau-weighted bilinear in (s_f, s_b),
// linear in log l. The colour texture holds T C / alpha, so the hardware's
// trilinear filter gives sum_c w_c T_c (C / alpha)_c directly and the
// bilinear filter of T its weight sum_c w_c T_c (texel centres at the grid
// nodes, edges clamped as the C++ lookup clamps).
vec4 PreLookUp(float l, float sf, float sb)
{
  float n = preAxes.w;
  float x = clamp((sf - preAxes.x) * preAxes.z, 0.0, n - 1.0);
  float y = clamp((sb - preAxes.x) * preAxes.z, 0.0, n - 1.0);
  vec2 ji = (vec2(y, x) + 0.5) / n;
  float tau = texture(preMeanTau, ji).r;
  float kn = preLengths.z;
  float z = clamp((log(l) - preLengths.x) * preLengths.y, 0.0, kn - 1.0);
  vec3 rgb = texture(preColor, vec3((z + 0.5) / kn, ji)).rgb;
  float alpha = Opacity(tau * l);
  return tau > 0.0 ? vec4(rgb * (alpha / tau), alpha) : vec4(0.0);
}

// vtkPiecewisePreIntegrator::IntegrateInside: longer segments than the
// table's maximum length as equal sub-segments (the mapper draws with the
// Linear kernel instead when a cell could need more than 64). One loop with
// one lookup: llvmpipe runs every inlined copy for every fragment.
void PreInside(inout vec4 acc, float l, float sf, float sb)
{
  int parts = int(clamp(ceil(l / preLengths.w), 1.0, 64.0));
  float sub = l / float(parts), ds = (sb - sf) / float(parts);
  for (int p = 0; p < parts && acc.a < OpaqueAlpha; ++p)
  {
    float a = sf + float(p) * ds, b = (p + 1 == parts) ? sb : sf + float(p + 1) * ds;
    Under(acc, PreLookUp(sub, a, b));
  }
}

// vtkPiecewisePreIntegrator::IntegrateSegment: constant cells exactly (the
// slab carries their value), the parts outside the table's range as the
// model's constant pieces there, the rest looked up.
vec4 PreSegment(float l, float sf, float sb)
{
  float smin = preAxes.x, smax = preAxes.y;
  float u0 = 0.0, u1 = 1.0;
  bool constant = cellInterval.w != 0.0;
  if (constant)
  {
    u0 = u1 = 1.0; // all of it the front constant piece, with the cell's value
  }
  else if (!(sf >= smin && sf <= smax && sb >= smin && sb <= smax))
  {
    // Where the segment enters and leaves the range (all outside when flat).
    float inv = sb != sf ? 1.0 / (sb - sf) : 0.0;
    float ua = (smin - sf) * inv, ub = (smax - sf) * inv;
    u0 = sb != sf ? clamp(min(ua, ub), 0.0, 1.0) : 1.0;
    u1 = sb != sf ? clamp(max(ua, ub), 0.0, 1.0) : 1.0;
  }
  vec4 acc = vec4(0.0);
  if (u0 > 0.0)
  {
    Under(acc, ConstantPiece(u0 * l, constant ? cellValue : (sf < smin ? preBelow : preAbove)));
  }
  if (u1 > u0)
  {
    float a = u0 > 0.0 ? (sb > sf ? smin : smax) : sf;
    float b = u1 < 1.0 ? (sb > sf ? smax : smin) : sb;
    PreInside(acc, (u1 - u0) * l, clamp(a, smin, smax), clamp(b, smin, smax));
  }
  if (u1 < 1.0)
  {
    Under(acc, ConstantPiece((1.0 - u1) * l, sb < smin ? preBelow : preAbove));
  }
  return acc;
}
#endif

void main()
{
  // The ray x(t) = x0 + t v leaves the cell at t = tExit through the face
  // being drawn; the piece is [tExit - u, tExit]. Along the ray plane k's
  // value is -lambda_k at the exit, so it enters the cell through plane k
  // u_k before the exit with (perspective, the eye at t = 0, num_k the
  // plane's value there, entering where the eye is outside: num_k > 0)
  //   u_k = lambda_k / (num_k + lambda_k),
  // or (parallel, entering where n_k.v < 0) u_k = lambda_k / -(n_k.v):
  // sums and ratios of terms of one sign, no cancellation, so thin pieces
  // far from the eye keep their digits and a ray grazing a face cannot
  // lose its entry (the difference of plane values at the exit and at the
  // eye, which this replaced, did both).
  vec4 lambda = max(planeTerm, 0.0);
#if defined(PARALLEL)
  vec3 v = directionLocal;
  float tExit = 0.0;
  vec3 x0 = positionLocal;
  vec3 xExit = positionLocal;
  float u = 3.0e38;
  for (int k = 0; k < 4; ++k)
  {
    if (cellRayTerm[k] < 0.0)
    {
      u = min(u, lambda[k] / -cellRayTerm[k]);
    }
  }
#else
  vec3 v = rayDirection;
  float tExit = 1.0;
  vec3 x0 = eyeLocal;
  vec3 xExit = eyeLocal + rayDirection;
  float u = 1.0; // no nearer than the eye
  for (int k = 0; k < 4; ++k)
  {
    if (cellRayTerm[k] > 0.0)
    {
      u = min(u, lambda[k] / (cellRayTerm[k] + lambda[k]));
    }
  }
#endif
#if defined(NEAR_CLIP)
  // Only when some of the mesh lies in front of the near plane: the near
  // plane's value at the exit over its rate along the ray.
  float nearDen = dot(nearPlaneLocal.xyz, v);
  if (nearDen > 0.0)
  {
    u = min(u, (dot(nearPlaneLocal.xyz, xExit) + nearPlaneLocal.w) / nearDen);
  }
#endif
  // The slab's iso-planes: the scalar along the ray is sExit + (t - tExit) rate.
  float lo = cellInterval.y, hi = cellInterval.z;
  float sExit = scalarTerm.x, rate = scalarTerm.y;
  if (rate != 0.0)
  {
    // Rising towards the exit: the entry is at lo at the earliest; falling: hi.
    u = min(u, (sExit - (rate > 0.0 ? lo : hi)) / rate);
  }
#if defined(TWO_FIELDS)
  if (scalar0Term.y != 0.0)
  {
    u = min(u, (scalar0Term.x - (scalar0Term.y > 0.0 ? cellBounds0.x : cellBounds0.y)) /
      scalar0Term.y);
  }
#endif
  if (!(u > 0.0) || u > 1.0e38)
  {
    discard;
  }
#if defined(DIRECT_COLOR)
  vec3 colorExit = colorTerm;
#endif
#if defined(SCENE_DEPTH)
  // Opaque geometry in front of the exit ends the segment there: the ray
  // point whose window depth is the pixel's, from its clip coordinates
  // c0 + t c1 (glDepthRange 0..1).
  float depth = texelFetch(sceneDepth, ivec2(gl_FragCoord.xy), 0).r;
  if (depth < 1.0)
  {
    vec4 c0 = MCDCMatrix * vec4(x0, 1.0), c1 = MCDCMatrix * vec4(v, 0.0);
    float z = 2.0 * depth - 1.0;
    float dz = c1.z - z * c1.w;
    float tOpaque = dz != 0.0 ? (z * c0.w - c0.z) / dz : tExit;
    if (tOpaque < tExit)
    {
      float back = tExit - tOpaque;
      sExit -= back * rate;
#if defined(DIRECT_COLOR)
      colorExit -= back * colorRate;
#endif
      u -= back;
      if (!(u > 0.0))
      {
        discard;
      }
    }
  }
#endif
  // The scalars at the ends, within the slab's interval (rounding aside).
  float sBack = clamp(sExit, lo, hi);
  float sFront = clamp(sExit - u * rate, lo, hi);
#if defined(LENGTH_SCALE)
  float l = u * lengthScale * length(v);
#else
  float l = u * length(lengthMatrix * v);
#endif
#if defined(KERNEL_PRE_INTEGRATION)
  vec4 color = PreSegment(l, sFront, sBack);
#elif defined(DIRECT_COLOR)
  // RGB direct (clamped at 0 as the C++ core does), tau from the fourth
  // component's opacity function.
  vec3 colorFront = colorExit - u * colorRate;
  vec4 color = Kernel(l,
    vec4(max(colorFront, 0.0), cellValue.a + (sFront - cellInterval.x) * cellSlope.a),
    vec4(max(colorExit, 0.0), cellValue.a + (sBack - cellInterval.x) * cellSlope.a));
#elif defined(WALK_MODEL)
  vec4 color = Walk(l, sFront, sBack);
#elif defined(STEP_COLORS)
  vec4 color = Steps(l, sFront, sBack, cellValue.a + (sFront - cellInterval.x) * cellSlope.a,
    cellValue.a + (sBack - cellInterval.x) * cellSlope.a);
#else
  vec4 color = Kernel(l, cellValue + (sFront - cellInterval.x) * cellSlope,
    cellValue + (sBack - cellInterval.x) * cellSlope);
#endif
  if (!(color.a > 0.0))
  {
    discard;
  }
  gl_FragData[0] = color;
}
)GLSL";

// Composites the float image onto the window with premultiplied *over*.
constexpr const char* CompositeShader = R"GLSL(//VTK::System::Dec
in vec2 texCoord;
uniform sampler2D image;
//VTK::Output::Dec
void main()
{
  gl_FragData[0] = texture(image, texCoord);
}
)GLSL";
} // namespace vtkPiecewiseProjectedTetrahedraShaders

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseProjectedTetrahedraShaders.h
