/**
 * @file   vtkPiecewiseRayIntegratorImpl.h
 * @brief  The Integrate() loop of vtkPiecewiseRayIntegrator (private).
 *
 * Included by the .cxx of each integrator so that its kernel is inlined into
 * the loop rather than called through a virtual function.
 */

#ifndef vtkPiecewiseRayIntegratorImpl_h
#define vtkPiecewiseRayIntegratorImpl_h

#include "vtkPiecewiseCompositing.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseRayIntegrator.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkSetGet.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

namespace vtkPiecewiseDetail
{
/// Past this accumulated alpha nothing behind can change a float pixel.
constexpr double OpaqueAlpha = 1.0 - 1e-9;

/// Make one component's end scalars usable: an infinite end dominates the
/// whole segment (s(u) is infinite for every interior u); opposite infinities
/// have no meaning. Returns false for NaN-like input.
inline bool SanitizeScalars(double& sf, double& sb)
{
  if (std::isnan(sf) || std::isnan(sb))
  {
    return false;
  }
  const bool fi = std::isinf(sf), bi = std::isinf(sb);
  if (fi && bi && sf != sb)
  {
    return false;
  }
  // The largest finite scalar of that sign: beyond every breakpoint, where
  // the model is constant, and safe in arithmetic (inf * 0 would be NaN).
  const double end = std::copysign(DBL_MAX, fi ? sf : sb);
  if (fi || bi)
  {
    sf = sb = end;
  }
  return true;
}

/// NC > 0: the number of components known at compile time (1 is by far the
/// most common: one scalar, or the ZSweep mapper's reduction); 0: use nc.
template <int NC, typename T, typename SegmentFunction>
bool IntegrateTyped(SegmentFunction& segment, const double* lengths, vtkIdType n, const T* nearP,
  const T* farP, int ncRuntime, int stride, double stop, double acc[4])
{
  const int nc = NC > 0 ? NC : ncRuntime;
  bool sawNaN = false;
  double sf[4], sb[4];
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double length = lengths[i];
    if (!(length > 0.0) || !(length < HUGE_VAL))
    {
      continue; // non-positive, NaN and infinite lengths contribute nothing
    }
    bool finite = true;
    for (int c = 0; c < nc; ++c)
    {
      sf[c] = static_cast<double>(nearP[i * stride + c]);
      sb[c] = static_cast<double>(farP[i * stride + c]);
      finite = finite && std::abs(sf[c]) <= DBL_MAX && std::abs(sb[c]) <= DBL_MAX;
    }
    if (!finite) // rare: one predictable branch on the common path
    {
      bool ok = true;
      for (int c = 0; c < nc; ++c)
      {
        ok = SanitizeScalars(sf[c], sb[c]) && ok;
      }
      if (!ok)
      {
        sawNaN = true;
        continue;
      }
    }
    segment(length, sf, sb, nc, acc);
    if (acc[3] >= stop)
    {
      break;
    }
  }
  return sawNaN;
}
} // namespace vtkPiecewiseDetail

//------------------------------------------------------------------------------
template <typename SegmentFunction>
void vtkPiecewiseRayIntegrator::IntegrateWith(SegmentFunction& segment, vtkDoubleArray* lengths,
  vtkDataArray* nearScalars, vtkDataArray* farScalars, float color[4], double stopAlpha)
{
  if (!this->Valid || !lengths || !nearScalars || !farScalars)
  {
    return;
  }
  const vtkIdType n = std::min(lengths->GetNumberOfTuples(),
    std::min(nearScalars->GetNumberOfTuples(), farScalars->GetNumberOfTuples()));
  const int stride = nearScalars->GetNumberOfComponents();
  if (n <= 0 || stride != farScalars->GetNumberOfComponents())
  {
    return;
  }
  const int nc = std::min(stride, 4);
  double acc[4] = { color[0], color[1], color[2], color[3] };
  const double stop = std::min(stopAlpha, vtkPiecewiseDetail::OpaqueAlpha);
  if (acc[3] >= stop)
  {
    return;
  }
  bool sawNaN = false;
  if (nearScalars->GetDataType() == farScalars->GetDataType())
  {
    switch (nearScalars->GetDataType())
    {
      vtkTemplateMacro(
        const VTK_TT* nearP = static_cast<const VTK_TT*>(nearScalars->GetVoidPointer(0));
        const VTK_TT* farP = static_cast<const VTK_TT*>(farScalars->GetVoidPointer(0));
        sawNaN = nc == 1
          ? vtkPiecewiseDetail::IntegrateTyped<1>(
              segment, lengths->GetPointer(0), n, nearP, farP, 1, stride, stop, acc)
          : vtkPiecewiseDetail::IntegrateTyped<0>(
              segment, lengths->GetPointer(0), n, nearP, farP, nc, stride, stop, acc));
      default:
        return;
    }
  }
  else
  {
    // Mixed types (no VTK mapper does this): go through double copies.
    std::vector<double> nd(static_cast<size_t>(n) * stride), fd(nd.size());
    for (vtkIdType i = 0; i < n; ++i)
    {
      nearScalars->GetTuple(i, nd.data() + i * stride);
      farScalars->GetTuple(i, fd.data() + i * stride);
    }
    sawNaN = vtkPiecewiseDetail::IntegrateTyped<0>(
      segment, lengths->GetPointer(0), n, nd.data(), fd.data(), nc, stride, stop, acc);
  }
  if (sawNaN)
  {
    this->WarnNaN();
  }
  for (int c = 0; c < 4; ++c)
  {
    color[c] = static_cast<float>(acc[c]);
  }
}

//------------------------------------------------------------------------------
inline int vtkPiecewiseRayIntegrator::GetChannels(int nc, Channel channels[4]) const
{
  int nch = 0;
  switch (this->DataLayout)
  {
    case SINGLE:
      channels[nch++] = { &this->Functions[0], 0 };
      break;
    case INDEPENDENT:
      for (int c = 0; c < nc && c < static_cast<int>(this->Functions.size()); ++c)
      {
        channels[nch++] = { &this->Functions[c], c };
      }
      break;
    case DEPENDENT_LA:
      channels[nch++] = { &this->Functions[0], 0 };
      channels[nch++] = { &this->Functions[1], std::min(1, nc - 1) };
      break;
    default: // DEPENDENT_RGBA
      channels[nch++] = { &this->Functions[0], std::min(3, nc - 1) };
      break;
  }
  return nch;
}

//------------------------------------------------------------------------------
inline vtkPiecewiseTransferFunction::Value vtkPiecewiseRayIntegrator::Combine(
  const vtkPiecewiseTransferFunction::Value* perChannel, const double* s, int nc) const
{
  using Value = vtkPiecewiseTransferFunction::Value;
  Value out;
  if (this->DataLayout == INDEPENDENT && nc > 1)
  {
    // Emitting, absorbing species add up: tau = sum w tau_c, L = sum w tau_c L_c / tau.
    double tau = 0.0, emit[3] = { 0, 0, 0 }, plain[3] = { 0, 0, 0 }, wsum = 0.0;
    for (int k = 0; k < nc && k < static_cast<int>(this->Functions.size()); ++k)
    {
      const double w = this->ComponentWeights[k];
      const double wt = w * perChannel[k].Tau;
      tau += wt;
      wsum += w;
      for (int c = 0; c < 3; ++c)
      {
        emit[c] += wt * perChannel[k].L[c];
        plain[c] += w * perChannel[k].L[c];
      }
    }
    out.Tau = tau;
    for (int c = 0; c < 3; ++c)
    {
      out.L[c] = tau > 0.0 ? emit[c] / tau : (wsum > 0.0 ? plain[c] / wsum : 0.0);
    }
  }
  else if (this->DataLayout == DEPENDENT_LA && nc > 1)
  {
    out = perChannel[0];
    out.Tau = perChannel[1].Tau;
  }
  else if (this->DataLayout == DEPENDENT_RGBA && nc > 1)
  {
    out.Tau = perChannel[0].Tau;
    for (int c = 0; c < 3; ++c)
    {
      const double l = s[std::min(c, nc - 1)] * this->ColorScale;
      out.L[c] = l > 0.0 ? l : 0.0;
    }
  }
  else
  {
    out = perChannel[0];
  }
  // Piece ends recomputed from u can sit an ulp outside their interval;
  // never let the extrapolation go negative.
  out.Tau = out.Tau > 0.0 ? out.Tau : 0.0;
  for (int c = 0; c < 3; ++c)
  {
    out.L[c] = out.L[c] > 0.0 ? out.L[c] : 0.0;
  }
  return out;
}

//------------------------------------------------------------------------------
inline vtkPiecewiseTransferFunction::Value vtkPiecewiseRayIntegrator::EvaluatePoint(
  const double* s, int nc) const
{
  Channel channels[4];
  const int nch = this->GetChannels(nc, channels);
  vtkPiecewiseTransferFunction::Value perChannel[4];
  for (int k = 0; k < nch; ++k)
  {
    perChannel[k] = channels[k].F->Evaluate(s[channels[k].C]);
  }
  return this->Combine(perChannel, s, nc);
}

//------------------------------------------------------------------------------
template <typename PieceFunction>
VTK_PIECEWISE_ALWAYS_INLINE inline void vtkPiecewiseRayIntegrator::ForEachPiece(
  double length, const double* sf, const double* sb, int nc, PieceFunction&& piece) const
{
  vtkPiecewiseTransferFunction::Cursor cursor;
  this->ForEachPiece(length, sf, sb, nc, piece, cursor);
}

//------------------------------------------------------------------------------
template <typename PieceFunction>
VTK_PIECEWISE_ALWAYS_INLINE inline void vtkPiecewiseRayIntegrator::ForEachPiece(double length,
  const double* sf, const double* sb, int nc, PieceFunction&& piece,
  vtkPiecewiseTransferFunction::Cursor& cursor) const
{
  if (nc == 1 || this->DataLayout == SINGLE)
  {
    this->Functions[0].ForEachPiece(sf[0], sb[0], length, piece, cursor);
    return;
  }
  this->ForEachPieceMulti(length, sf, sb, nc, piece);
}

//------------------------------------------------------------------------------
template <typename PieceFunction>
void vtkPiecewiseRayIntegrator::ForEachPieceMulti(
  double length, const double* sf, const double* sb, int nc, PieceFunction&& piece) const
{
  using Value = vtkPiecewiseTransferFunction::Value;
  // Several models over different components: cut where any of them has a
  // breakpoint, then evaluate each on the interval that holds the piece.
  Channel channels[4];
  const int nch = this->GetChannels(nc, channels);
  thread_local std::vector<double> cuts;
  cuts.clear();
  cuts.push_back(0.0);
  for (int k = 0; k < nch; ++k)
  {
    channels[k].F->ForEachCrossing(
      sf[channels[k].C], sb[channels[k].C], [](double u) { cuts.push_back(u); });
  }
  cuts.push_back(1.0);
  std::sort(cuts.begin(), cuts.end());
  auto at = [&](int c, double u) { return sf[c] + u * (sb[c] - sf[c]); };
  for (size_t i = 0; i + 1 < cuts.size(); ++i)
  {
    const double u0 = cuts[i], u1 = cuts[i + 1];
    if (!(u1 > u0))
    {
      continue;
    }
    const double um = 0.5 * (u0 + u1);
    Value ends[2][4];
    for (int k = 0; k < nch; ++k)
    {
      const int c = channels[k].C;
      const int j = channels[k].F->Locate(at(c, um));
      ends[0][k] = channels[k].F->ValueIn(j, at(c, u0));
      ends[1][k] = channels[k].F->ValueIn(j, at(c, u1));
    }
    Value v[2];
    for (int e = 0; e < 2; ++e)
    {
      double s[4];
      for (int c = 0; c < nc; ++c)
      {
        s[c] = at(c, e ? u1 : u0);
      }
      v[e] = this->Combine(ends[e], s, nc);
    }
    piece((u1 - u0) * length, v[0], v[1]);
  }
}

//------------------------------------------------------------------------------
template <bool OneColour, typename PieceKernel>
void vtkPiecewiseRayIntegrator::IntegratePieces(const PieceKernel& kernel,
  vtkDoubleArray* lengths, vtkDataArray* nearScalars, vtkDataArray* farScalars, float color[4])
{
  using Value = vtkPiecewiseTransferFunction::Value;
  vtkPiecewiseTransferFunction::Cursor cursor; // this call's
  auto segment = [this, &kernel, &cursor](double length, const double* sf, const double* sb,
                   int nc, double acc[4]) VTK_PIECEWISE_ALWAYS_INLINE {
    this->ForEachPiece(
      length, sf, sb, nc,
      [&kernel, acc](double l, const Value& front, const Value& back) VTK_PIECEWISE_ALWAYS_INLINE {
        double rgba[4];
        if (OneColour && vtkPiecewiseKernels::OneColour(front, back))
        {
          vtkPiecewiseKernels::OneColourPiece(l, front, back, rgba);
        }
        else
        {
          kernel(l, front, back, rgba);
        }
        vtkPiecewiseCompositing::Under(acc, rgba);
      },
      cursor);
  };
  this->IntegrateWith(segment, lengths, nearScalars, farScalars, color);
}

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseRayIntegratorImpl.h
