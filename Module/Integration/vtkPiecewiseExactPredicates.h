/**
 * @file    vtkPiecewiseExactPredicates.h
 * @brief   Exact, watertight ray-tetrahedron predicates of the Piecewise ray casters.
 *
 * Private (not installed, not wrapped). Owns the arithmetic of one ray
 * against one tetrahedron: the ray-centred frame (RayFrame), the 2-D edge
 * functions with exact signs and symbolic perturbation (EdgeSign,
 * OrientedEdge), the test of one face (CrossedFace, with its FaceHit) and of
 * a whole tetrahedron (IntersectTetra), and the local numbering of vertices,
 * edges and faces that the prepared mesh (vtkPiecewiseTetraMesh) shares.
 * The traversal (vtkPiecewiseRayTraversal) calls them; nothing here knows
 * about cameras, pixels or meshes.
 *
 * Watertightness (the one place it is explained; the other ray-casting
 * headers refer here):
 *
 * - Frame. The vertices are moved into a ray-centred frame: origin on the
 *   ray, ray along +z after a permutation of the axes (the largest component
 *   of the direction becomes z) and a shear (Woop, Benthin and Wald 2013,
 *   "Watertight ray/triangle intersection"). The ray is then the z axis, and
 *   whether it crosses a face is a 2-D question about the projected (x, y).
 * - Edge functions. The edge a -> b is seen from the ray through
 *   a x b = ax by - ay bx. It is evaluated with the end points in increasing
 *   point-id order and negated for the other orientation, so that all faces
 *   sharing an edge see exactly opposite values (the same bits).
 * - Exact signs. A floating-point filter (3 ulp of |ax by| + |ay bx|) settles
 *   almost all signs; the rest are exact, from an error-free expansion of the
 *   2x2 determinant (the products' remainders by fma, summed with Shewchuk's
 *   grow-expansion, SignOfSum).
 * - Symbolic perturbation. An exact zero (the ray through the edge's line) is
 *   resolved by moving the ray to (eps, eps^2) in the frame:
 *   (a - p) x (b - p) = a x b - eps (by - ay) + eps^2 (bx - ax), so the sign
 *   becomes -sign(dy), or sign(dx) when dy = 0, of the edge direction; only
 *   an edge along the ray keeps 0.
 * - Consequence. Every face is either crossed (its three oriented edge signs
 *   agree and are not 0) or not, identically for both cells that share it,
 *   and each tetrahedron has either no crossed face or exactly two. A ray
 *   through a vertex, an edge or along a face is counted in exactly one of
 *   the cells around it, never in none or two: no dark or doubled lines along
 *   the tetrahedralisation, and a walk from cell to neighbour never loses the
 *   ray.
 * - Hits. Depth and scalars at a crossed face come from its barycentric
 *   weights (the three edge values, linear on the face, so perspective-
 *   correct), summed in point-id order, so both cells of a face agree bit for
 *   bit on the shared end point of their segments.
 *
 * The small predicates are inline here on purpose: the traversal's walk
 * (vtkPiecewiseRayTraversal) recomputes one cell's edges and faces with the
 * very same arithmetic as IntersectTetra(), and they are the inner loop of
 * every frame. Everything is const and thread-safe.
 */

#ifndef vtkPiecewiseExactPredicates_h
#define vtkPiecewiseExactPredicates_h

#include "vtkType.h"

#include <cmath>
#include <utility>

#include "vtkPiecewiseInline.h"

namespace vtkPiecewiseExactPredicates
{
//------------------------------------------------------------------------------
// Local numbering of one tetrahedron (vertices 0-3 in the mesh's order).

/// Outward-oriented faces of a positively oriented tetrahedron; face k is
/// opposite vertex k (the test is orientation-agnostic: a face is crossed
/// when its three oriented edge signs agree, whichever they are).
inline constexpr int Faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
/// Index of the edge (i, j), i < j, in the edge arrays.
inline constexpr int EdgeIndex[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 },
  { 2, 4, 5, -1 } };
/// End points of each edge.
inline constexpr int EdgeEnds[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 },
  { 2, 3 } };
/// The edges of face k (those not incident to vertex k), in increasing order.
inline constexpr int FaceEdges[4][3] = { { 3, 4, 5 }, { 1, 2, 5 }, { 0, 2, 4 }, { 0, 1, 3 } };
/// The edges incident to vertex k.
inline constexpr int VertexEdges[4][3] = { { 0, 1, 2 }, { 0, 3, 4 }, { 1, 3, 5 }, { 2, 4, 5 } };

//------------------------------------------------------------------------------
/// A ray in the ray-centred frame: origin on the ray, ray along +z after the
/// permutation (Kx, Ky, Kz) and the shear (Sx, Sy, Sz).
struct RayFrame
{
  double O[3];
  int Kx, Ky, Kz;
  double Sx, Sy, Sz;
  /// From the origin and the direction (any non-zero length; t is then in
  /// units of |d|).
  void Set(const double o[3], const double d[3]);
};

/// One crossed face: global point ids in increasing order, their
/// barycentric weights (not normalised), the sum and the ray parameter.
struct FaceHit
{
  vtkIdType V[3];
  double W[3];
  double Sum;
  double T;
};

/// Exact sign of v[0] + v[1] + v[2] + v[3] (Shewchuk's grow-expansion with
/// zero elimination: the components stay non-overlapping, so the largest
/// one, the last non-zero, has the sign of the sum). The slow path of
/// EdgeSign().
int SignOfSum(const double (&v)[4]);

//------------------------------------------------------------------------------
/// Edge function of the edge a -> b seen from the frame's origin (the ray):
/// value a x b in double, returned in `value`, and its sign, exact, with an
/// exact zero resolved by moving the ray to (eps, eps^2):
/// (a - p) x (b - p) = a x b - p x (b - a) = -eps dy + eps^2 dx.
VTK_PIECEWISE_ALWAYS_INLINE inline int EdgeSign(
  double ax, double ay, double bx, double by, double& value)
{
  const double p = ax * by;
  const double q = ay * bx;
  const double d = p - q;
  value = d;
  // Both products and the difference are rounded once: 3 ulp bounds the error.
  const double bound = 3.3306690738754716e-16 * (std::abs(p) + std::abs(q));
  if (d > bound)
  {
    return 1;
  }
  if (d < -bound)
  {
    return -1;
  }
  const double pe = std::fma(ax, by, -p); // exact remainders of the products
  const double qe = std::fma(ay, bx, -q);
  const double terms[4] = { p, -q, pe, -qe };
  const int s = SignOfSum(terms);
  if (s != 0)
  {
    return s;
  }
  const double dy = by - ay; // differences of doubles keep the exact sign
  if (dy != 0.0)
  {
    return dy > 0.0 ? -1 : 1;
  }
  const double dx = bx - ax;
  if (dx != 0.0)
  {
    return dx > 0.0 ? 1 : -1;
  }
  return 0; // a and b project to the same point: the edge is along the ray
}

/// The ray-frame coordinates of a point.
VTK_PIECEWISE_ALWAYS_INLINE inline void ToFrame(
  const RayFrame& r, const double* p, double& x, double& y, double& z)
{
  const double a[3] = { p[0] - r.O[0], p[1] - r.O[1], p[2] - r.O[2] };
  x = a[r.Kx] - r.Sx * a[r.Kz];
  y = a[r.Ky] - r.Sy * a[r.Kz];
  z = r.Sz * a[r.Kz];
}

/// Edge e (i -> j) of a tetrahedron with point ids `ids` and frame
/// coordinates x, y: value and sign in the canonical order by point id, so
/// the shared edge of two cells gives the same bits; the other orientation
/// is the exact negation.
VTK_PIECEWISE_ALWAYS_INLINE inline void OrientedEdge(
  int e, const vtkIdType* ids, const double* x, const double* y, double& value, int& sign)
{
  const int i = EdgeEnds[e][0], j = EdgeEnds[e][1];
  if (ids[i] < ids[j])
  {
    sign = EdgeSign(x[i], y[i], x[j], y[j], value);
  }
  else
  {
    sign = -EdgeSign(x[j], y[j], x[i], y[i], value);
    value = -value;
  }
}

/// OrientedEdge() for a cell whose point ids increase with the local index
/// (vtkPiecewiseTetraMesh's): the canonical order is the local one, so the
/// same bits with no comparison.
VTK_PIECEWISE_ALWAYS_INLINE inline void OrientedEdgeSorted(
  int e, const double* x, const double* y, double& value, int& sign)
{
  const int i = EdgeEnds[e][0], j = EdgeEnds[e][1];
  sign = EdgeSign(x[i], y[i], x[j], y[j], value);
}

/// Face k crossed? The common sign of its three oriented edge functions
/// when they agree and are not 0, else 0.
VTK_PIECEWISE_ALWAYS_INLINE inline int FaceSign(int k, const int sign[6])
{
  const int(&f)[3] = Faces[k];
  auto oriented = [&](int i, int j) {
    const int e = EdgeIndex[i][j];
    return i < j ? sign[e] : -sign[e];
  };
  const int sc = oriented(f[0], f[1]);
  const int sa = oriented(f[1], f[2]);
  const int sb = oriented(f[2], f[0]);
  return sa != 0 && sa == sb && sb == sc ? sa : 0;
}

/// The hit `h` of a crossed face k (depths z of the vertices in the frame).
/// SortedIds: the cell's ids increase with the local index, so the sort by
/// id is the sort by local index (constant for a constant k).
template <bool SortedIds = false>
VTK_PIECEWISE_ALWAYS_INLINE inline void FaceHitOf(
  int k, const double value[6], const vtkIdType* ids, const double z[4], FaceHit& h)
{
  const int(&f)[3] = Faces[k];
  auto oriented = [&](int i, int j) {
    const int e = EdgeIndex[i][j];
    return i < j ? value[e] : -value[e];
  };
  int v[3] = { f[0], f[1], f[2] };
  // The weight of each vertex is the edge function of the edge opposite it.
  double w[3] = { oriented(f[1], f[2]), oriented(f[2], f[0]), oriented(f[0], f[1]) };
  // Sort by point id so that both cells sum in the same order.
  for (int s = 0; s < 2; ++s)
  {
    for (int u = 0; u < 2 - s; ++u)
    {
      if (SortedIds ? v[u] > v[u + 1] : ids[v[u]] > ids[v[u + 1]])
      {
        std::swap(v[u], v[u + 1]);
        std::swap(w[u], w[u + 1]);
      }
    }
  }
  double sum = (w[0] + w[1]) + w[2];
  if (!(sum != 0.0))
  {
    // Weights rounded to zero on a face seen edge-on within rounding: any
    // point of it is as good.
    w[0] = w[1] = w[2] = 1.0;
    sum = 3.0;
  }
  for (int c = 0; c < 3; ++c)
  {
    h.V[c] = ids[v[c]];
    h.W[c] = w[c];
  }
  h.Sum = sum;
  h.T = ((w[0] * z[v[0]] + w[1] * z[v[1]]) + w[2] * z[v[2]]) / sum;
}

/// Face k crossed (its three oriented edge signs agree)? Then its hit `h`
/// and the common sign. SortedIds as for FaceHitOf().
template <bool SortedIds = false>
VTK_PIECEWISE_ALWAYS_INLINE inline bool CrossedFace(int k, const double value[6],
  const int sign[6], const vtkIdType* ids, const double z[4], FaceHit& h, int& common)
{
  common = FaceSign(k, sign);
  if (common == 0)
  {
    return false;
  }
  FaceHitOf<SortedIds>(k, value, ids, z, h);
  return true;
}

/// A face the ray crosses with edge sign `sign` in a tetrahedron of
/// orientation `orientation` (sign of its volume) is where the (perturbed)
/// ray enters it.
inline bool Enters(int sign, int orientation)
{
  return sign * orientation < 0;
}

//------------------------------------------------------------------------------
/**
 * Intersect the ray with one tetrahedron (point ids `ids` into `points`, 3
 * coordinates each); true with entry and exit faces (hits[0].T <= hits[1].T)
 * when exactly two faces are crossed. Optionally with the local index of each
 * hit's face (Faces[k] is opposite vertex k) and the common sign of its
 * oriented edge functions.
 */
bool IntersectTetra(const RayFrame& r, const double* points, const vtkIdType* ids,
  FaceHit hits[2], int* faceIndex = nullptr, int* faceSign = nullptr);
} // namespace vtkPiecewiseExactPredicates

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseExactPredicates.h
