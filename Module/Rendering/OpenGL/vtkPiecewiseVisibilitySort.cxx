#include "vtkPiecewiseVisibilitySort.h"

#include <algorithm>
#include <numeric>
#include <queue>
#include <utility>

namespace
{
// Local vertices of the face opposite each vertex of a tetrahedron.
constexpr int FaceVertices[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };

struct FaceRecord
{
  std::array<std::int64_t, 3> Key; // sorted point ids
  std::uint32_t Cell;
  std::uint8_t Local; // index of the opposite vertex
};
} // namespace

//------------------------------------------------------------------------------
void vtkPiecewiseVisibilitySort::Build(
  const std::vector<std::array<std::int64_t, 4>>& cells, const double* points)
{
  const std::size_t n = cells.size();
  this->Faces.clear();
  this->CellFaces.assign(n, { { -1, -1, -1, -1 } });
  this->Centroids.resize(n);

  std::vector<FaceRecord> records;
  records.reserve(4 * n);
  std::int64_t maxId = 0;
  for (std::size_t c = 0; c < n; ++c)
  {
    std::array<double, 3> centroid = { { 0.0, 0.0, 0.0 } };
    for (int v = 0; v < 4; ++v)
    {
      for (int k = 0; k < 3; ++k)
      {
        centroid[k] += 0.25 * points[3 * cells[c][v] + k];
      }
    }
    this->Centroids[c] = centroid;
    for (int f = 0; f < 4; ++f)
    {
      FaceRecord r;
      for (int k = 0; k < 3; ++k)
      {
        r.Key[k] = cells[c][FaceVertices[f][k]];
      }
      std::sort(r.Key.begin(), r.Key.end());
      maxId = std::max(maxId, r.Key[2]);
      r.Cell = static_cast<std::uint32_t>(c);
      r.Local = static_cast<std::uint8_t>(f);
      records.push_back(r);
    }
  }
  // Equal faces side by side: the records in order of (face, record), so
  // that a face's first record is its lowest cell's. Where the point ids fit
  // in 21 bits (two million points) a face is one 64-bit key, and sorting
  // those (16-byte pairs, one integer compare) takes a fraction of the
  // three-id records' time (disk_out_ref: 342 M instructions before).
  std::vector<std::uint32_t> order(records.size());
  if (maxId < (std::int64_t(1) << 21))
  {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> packed(records.size());
    for (std::size_t i = 0; i < records.size(); ++i)
    {
      const auto& k = records[i].Key;
      packed[i] = { (std::uint64_t(k[0]) << 42) | (std::uint64_t(k[1]) << 21) | std::uint64_t(k[2]),
        static_cast<std::uint32_t>(i) };
    }
    std::sort(packed.begin(), packed.end());
    for (std::size_t i = 0; i < packed.size(); ++i)
    {
      order[i] = packed[i].second;
    }
  }
  else
  {
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&records](std::uint32_t a, std::uint32_t b) {
      return records[a].Key < records[b].Key || (records[a].Key == records[b].Key && a < b);
    });
  }

  for (std::size_t i = 0; i + 1 < order.size();)
  {
    std::size_t j = i + 1;
    while (j < order.size() && records[order[j]].Key == records[order[i]].Key)
    {
      ++j;
    }
    if (j - i >= 2)
    {
      const FaceRecord& ra = records[order[i]];
      const FaceRecord& rb = records[order[i + 1]];
      Face face;
      face.A = ra.Cell;
      face.B = rb.Cell;
      const double* p0 = points + 3 * ra.Key[0];
      const double* p1 = points + 3 * ra.Key[1];
      const double* p2 = points + 3 * ra.Key[2];
      const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
      const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
      face.N[0] = e1[1] * e2[2] - e1[2] * e2[1];
      face.N[1] = e1[2] * e2[0] - e1[0] * e2[2];
      face.N[2] = e1[0] * e2[1] - e1[1] * e2[0];
      face.D = -(face.N[0] * p0[0] + face.N[1] * p0[1] + face.N[2] * p0[2]);
      // Orient the normal from A into B: A's opposite vertex on the negative side.
      const double* q = points + 3 * cells[ra.Cell][ra.Local];
      if (face.N[0] * q[0] + face.N[1] * q[1] + face.N[2] * q[2] + face.D > 0.0)
      {
        for (double& x : face.N)
        {
          x = -x;
        }
        face.D = -face.D;
      }
      const auto index = static_cast<std::int32_t>(this->Faces.size());
      this->CellFaces[ra.Cell][ra.Local] = index;
      this->CellFaces[rb.Cell][rb.Local] = index;
      this->Faces.push_back(face);
    }
    i = j;
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseVisibilitySort::Sort(const double eye[3], const double direction[3],
  bool parallel, bool mpvo, std::vector<std::uint32_t>& order)
{
  const std::size_t n = this->Centroids.size();
  order.clear();
  order.reserve(n);
  this->ForcedCells = 0;

  // Larger key = farther from the eye.
  this->Key.resize(n);
  for (std::size_t c = 0; c < n; ++c)
  {
    const auto& p = this->Centroids[c];
    if (parallel)
    {
      this->Key[c] = p[0] * direction[0] + p[1] * direction[1] + p[2] * direction[2];
    }
    else
    {
      const double d[3] = { p[0] - eye[0], p[1] - eye[1], p[2] - eye[2] };
      this->Key[c] = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    }
  }
  const std::vector<double>& key = this->Key;
  // All cells by decreasing distance: the cell-centre order, and MPVO's
  // fallback on a cycle (sorted only then).
  auto byDistance = [this, &key, n]() {
    this->ByDistance.resize(n);
    std::iota(this->ByDistance.begin(), this->ByDistance.end(), 0u);
    std::sort(this->ByDistance.begin(), this->ByDistance.end(),
      [&key](std::uint32_t a, std::uint32_t b) { return key[a] > key[b]; });
  };
  if (!mpvo)
  {
    byDistance();
    order = this->ByDistance;
    return;
  }

  // Orient every interior face: the cell on the side away from the eye first.
  const std::size_t nf = this->Faces.size();
  this->FaceFront.assign(nf, 0);
  this->Waiting.assign(n, 0);
  for (std::size_t f = 0; f < nf; ++f)
  {
    const Face& face = this->Faces[f];
    const double side = parallel
      ? -(face.N[0] * direction[0] + face.N[1] * direction[1] + face.N[2] * direction[2])
      : face.N[0] * eye[0] + face.N[1] * eye[1] + face.N[2] * eye[2] + face.D;
    if (side > 0.0) // the eye is on B's side: A is behind
    {
      this->FaceFront[f] = 1;
      ++this->Waiting[face.B];
    }
    else if (side < 0.0)
    {
      this->FaceFront[f] = 2;
      ++this->Waiting[face.A];
    }
  }

  // Kahn's topological sort; ready cells leave farthest first.
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry> ready;
  for (std::size_t c = 0; c < n; ++c)
  {
    if (this->Waiting[c] == 0)
    {
      ready.emplace(key[c], static_cast<std::uint32_t>(c));
    }
  }
  this->Emitted.assign(n, 0);
  std::size_t next = 0; // into ByDistance, for the fallback
  while (order.size() < n)
  {
    std::uint32_t c;
    if (!ready.empty())
    {
      c = ready.top().second;
      ready.pop();
      if (this->Emitted[c])
      {
        continue; // forced earlier, released now
      }
    }
    else
    {
      // A cycle: emit the farthest cell not yet emitted.
      if (this->ForcedCells == 0)
      {
        byDistance();
      }
      while (this->Emitted[this->ByDistance[next]])
      {
        ++next;
      }
      c = this->ByDistance[next];
      ++this->ForcedCells;
    }
    this->Emitted[c] = 1;
    order.push_back(c);
    for (const std::int32_t f : this->CellFaces[c])
    {
      if (f < 0)
      {
        continue;
      }
      const Face& face = this->Faces[f];
      const std::uint8_t front = this->FaceFront[f];
      std::uint32_t other;
      if (front == 1 && face.A == c)
      {
        other = face.B;
      }
      else if (front == 2 && face.B == c)
      {
        other = face.A;
      }
      else
      {
        continue;
      }
      if (--this->Waiting[other] == 0 && !this->Emitted[other])
      {
        ready.emplace(key[other], other);
      }
    }
  }
}
