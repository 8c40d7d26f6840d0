// vtkPiecewiseVisibilitySort, the projected-tetrahedra mapper's cell order,
// without OpenGL (no window is made), on a 5x5x5 grid of cubes cut into six
// tetrahedra each (Kuhn: convex, conforming):
// - Build() finds every interior face: 3 n^2 (n-1) cube faces, two triangles
//   each, plus six inside each cube;
// - Sort() (MPVO) emits every cell once and, for every face two cells share,
//   the one on the far side of the face's plane first (checked here from the
//   cells' own points, not from the sort's faces), with no cell forced by a
//   cycle, for eyes outside the grid, a parallel view and an eye inside;
// - the two face-matching paths agree: point ids up to 2^21 are sorted as one
//   packed 64-bit key, larger ones by the three-id comparison. The same mesh
//   with every id moved past 2^21 (the same points, so the same planes) must
//   give the same faces and, for every view, the same order, cell for cell.
#include "PiecewiseTestSupport.h"

#include "vtkPiecewiseVisibilitySort.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <iostream>
#include <map>
#include <vector>

namespace
{
using Cells = std::vector<std::array<std::int64_t, 4>>;

struct Grid
{
  std::vector<double> Points;
  Cells Tetra;
};

Grid KuhnGrid(int n)
{
  Grid g;
  const int np = n + 1;
  auto id = [np](int i, int j, int k) { return static_cast<std::int64_t>((k * np + j) * np + i); };
  for (int k = 0; k < np; ++k)
  {
    for (int j = 0; j < np; ++j)
    {
      for (int i = 0; i < np; ++i)
      {
        g.Points.insert(g.Points.end(), { double(i), double(j), double(k) });
      }
    }
  }
  // The six paths from corner (0,0,0) to (1,1,1), one axis at a time.
  const int axes[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        for (const auto& path : axes)
        {
          int c[3] = { i, j, k };
          std::array<std::int64_t, 4> t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[path[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          g.Tetra.push_back(t);
        }
      }
    }
  }
  return g;
}

/// Every pair of cells sharing a face, and the far side's cell first for the
/// eye (or direction): checked against the order's positions.
int CheckOrder(const Grid& g, const std::vector<std::uint32_t>& order, const double eye[3],
  const double direction[3], bool parallel)
{
  const std::size_t n = g.Tetra.size();
  std::vector<std::size_t> position(n, n);
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    if (order[i] >= n || position[order[i]] != n)
    {
      PiecewiseTest::Fail() << "the order is not a permutation of the cells";
      return 0;
    }
    position[order[i]] = i;
  }
  if (order.size() != n)
  {
    PiecewiseTest::Fail() << "the order has " << order.size() << " cells, expected " << n;
    return 0;
  }
  std::map<std::array<std::int64_t, 3>, std::vector<std::pair<std::size_t, int>>> faces;
  for (std::size_t c = 0; c < n; ++c)
  {
    for (int v = 0; v < 4; ++v)
    {
      std::array<std::int64_t, 3> key;
      for (int k = 0, m = 0; k < 4; ++k)
      {
        if (k != v)
        {
          key[m++] = g.Tetra[c][k];
        }
      }
      std::sort(key.begin(), key.end());
      faces[key].emplace_back(c, v);
    }
  }
  const double* p = g.Points.data();
  int shared = 0;
  for (const auto& f : faces)
  {
    if (f.second.size() != 2)
    {
      continue;
    }
    ++shared;
    const double* a = p + 3 * f.first[0];
    const double* b = p + 3 * f.first[1];
    const double* c = p + 3 * f.first[2];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double nrm[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
      u[0] * w[1] - u[1] * w[0] };
    auto side = [&](const double* x) {
      return nrm[0] * (x[0] - a[0]) + nrm[1] * (x[1] - a[1]) + nrm[2] * (x[2] - a[2]);
    };
    const std::size_t c0 = f.second[0].first;
    const double* opposite0 = p + 3 * g.Tetra[c0][f.second[0].second];
    // The eye's side of the plane, relative to cell 0's side.
    const double eyeSide = parallel
      ? -(nrm[0] * direction[0] + nrm[1] * direction[1] + nrm[2] * direction[2])
      : side(eye);
    const double cellSide = side(opposite0);
    if (eyeSide == 0.0)
    {
      continue; // the face seen edge-on: no constraint
    }
    const std::size_t near = (eyeSide > 0.0) == (cellSide > 0.0) ? c0 : f.second[1].first;
    const std::size_t far = near == c0 ? f.second[1].first : c0;
    if (!(position[far] < position[near]))
    {
      PiecewiseTest::Fail() << "cell " << near << " is drawn before cell " << far
                            << ", which lies behind it across a shared face";
      return shared;
    }
  }
  return shared;
}
} // namespace

int TestPiecewiseVisibilitySort(int, char*[])
{
  const int n = 5;
  const Grid grid = KuhnGrid(n);
  // The same cells with every point id past the packed keys' 21 bits.
  const std::int64_t shift = (std::int64_t(1) << 21) + 7;
  Grid moved;
  moved.Points.assign(3 * (grid.Points.size() / 3 + shift), 0.0);
  std::copy(grid.Points.begin(), grid.Points.end(), moved.Points.begin() + 3 * shift);
  moved.Tetra = grid.Tetra;
  for (auto& t : moved.Tetra)
  {
    for (auto& v : t)
    {
      v += shift;
    }
  }

  vtkPiecewiseVisibilitySort packed, wide;
  packed.Build(grid.Tetra, grid.Points.data());
  wide.Build(moved.Tetra, moved.Points.data());
  const std::int64_t expectedFaces = 2 * 3 * n * n * (n - 1) + 6 * n * n * n;
  PiecewiseTest::Check(packed.GetNumberOfInteriorFaces() == expectedFaces,
    "interior faces, packed keys: " + std::to_string(packed.GetNumberOfInteriorFaces()) +
      ", expected " + std::to_string(expectedFaces));
  PiecewiseTest::Check(wide.GetNumberOfInteriorFaces() == expectedFaces,
    "interior faces, three-id keys: " + std::to_string(wide.GetNumberOfInteriorFaces()) +
      ", expected " + std::to_string(expectedFaces));

  struct View
  {
    double Eye[3], Direction[3];
    bool Parallel;
    const char* Name;
  };
  const View views[] = {
    { { -7.0, 2.3, 11.0 }, { 0, 0, 0 }, false, "perspective, outside" },
    { { 12.0, -3.0, -4.5 }, { 0, 0, 0 }, false, "perspective, another side" },
    { { 0, 0, 0 }, { 0.3, -0.5, 0.81 }, true, "parallel" },
    { { 2.4, 2.6, 2.45 }, { 0, 0, 0 }, false, "perspective, inside" },
  };
  for (const View& v : views)
  {
    std::vector<std::uint32_t> a, b;
    packed.Sort(v.Eye, v.Direction, v.Parallel, true, a);
    const std::int64_t forced = packed.GetNumberOfForcedCells();
    wide.Sort(v.Eye, v.Direction, v.Parallel, true, b);
    // The moved mesh's eye is the same point: its points are the grid's.
    PiecewiseTest::Check(forced == 0,
      std::string(v.Name) + ": " + std::to_string(forced) + " cells forced by a cycle");
    const int shared = CheckOrder(grid, a, v.Eye, v.Direction, v.Parallel);
    PiecewiseTest::Check(shared == expectedFaces,
      std::string(v.Name) + ": " + std::to_string(shared) + " shared faces checked");
    PiecewiseTest::Check(a == b,
      std::string(v.Name) + ": the three-id path's order differs from the packed keys'");
    std::cout << v.Name << ": " << a.size() << " cells, " << shared
              << " shared faces in order, both key paths identical: " << (a == b ? "yes" : "no")
              << "\n";
  }
  return PiecewiseTest::Result();
}
