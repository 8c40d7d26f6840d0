// The stability atlas sweep, shared by TestPiecewiseStabilityAtlas (which
// asserts the Piecewise outcomes) and piecewise-atlas (which writes
// Documentation/stability.md and the chart).
//
// Every integrator (seven Piecewise ones, VTK's four) meets every regime:
// per-segment regimes (optical depth from 0 to 1e6, bad lengths, bad scalars,
// odd transfer functions, unit distances, data layouts) driven through
// Integrate() with vtkDoubleArray lengths, and mesh regimes rendered with
// vtkPiecewiseRayCastImageFilter. vtkPiecewiseReferenceIntegrator is the
// ground truth of both.
//
// Every (regime, integrator) runs in a forked child process: a crash is
// recorded ("crash SIGSEGV") with the ray it happened on, and the child is
// restarted after that ray, so the sweep itself never dies. Each Piecewise
// outcome is then checked against the integrator's documented bound or the
// defined answer to bad input (Documentation/optical-model.md,
// integrators.md, adaptive.md); a violated expectation (a crash included)
// becomes a line of Atlas::Failures. VTK's integrators are only reported.
//
// Error measure of one ray (or pixel) x against the reference r:
//   alpha: |x_a - r_a| / r_a;  colour: per channel |x_c - r_c| / r_c, where a
//   channel whose reference is 0 is measured relative to r_a instead; when the
//   reference is transparent (r_a = 0) the absolute values count.
// The table shows the largest of the two over the regime's rays.
#ifndef PiecewiseAtlasSweep_h
#define PiecewiseAtlasSweep_h

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseHomogeneousIntegrator.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewisePartialPreIntegrator.h"
#include "vtkPiecewisePreIntegrator.h"
#include "vtkPiecewiseQuadratureIntegrator.h"
#include "vtkPiecewiseRayCastFunction.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPiecewiseReferenceIntegrator.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringOutputWindow.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridHomogeneousRayIntegrator.h"
#include "vtkUnstructuredGridLinearRayIntegrator.h"
#include "vtkUnstructuredGridPartialPreIntegration.h"
#include "vtkUnstructuredGridPreIntegration.h"
#include "vtkUnstructuredGridVolumeMapper.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkUnstructuredGridVolumeZSweepMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <ostream>
#include <random>
#include <signal.h>
#include <sstream>
#include <string>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace PiecewiseAtlas
{
//------------------------------------------------------------------------------
// Small helpers.
inline std::string Sci(double v, int digits = 1)
{
  if (std::isnan(v))
  {
    return "NaN";
  }
  if (std::isinf(v))
  {
    return v > 0 ? "inf" : "-inf";
  }
  if (v == 0.0)
  {
    return "0";
  }
  std::ostringstream os;
  os << std::scientific << std::setprecision(digits) << v;
  return os.str();
}

inline std::string SignalName(int s)
{
  switch (s)
  {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGABRT:
      return "SIGABRT";
    case SIGILL:
      return "SIGILL";
    case SIGALRM:
      return "timeout";
    default:
      return "signal " + std::to_string(s);
  }
}

/// Counts the events it observes and keeps the first message.
class MessageCounter : public vtkCommand
{
public:
  static MessageCounter* New() { return new MessageCounter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    if (this->Count++ == 0 && data)
    {
      this->First = static_cast<const char*>(data);
    }
  }
  int Count = 0;
  std::string First;
};

/// A volume mapper that renders nothing: gives VTK's integrators the mapper
/// (and the bounds) they read in Initialize without any rendering back end.
class vtkAtlasNullMapper : public vtkUnstructuredGridVolumeMapper
{
public:
  static vtkAtlasNullMapper* New()
  {
    auto* o = new vtkAtlasNullMapper;
    o->InitializeObjectBase();
    return o;
  }
  vtkTypeMacro(vtkAtlasNullMapper, vtkUnstructuredGridVolumeMapper);
  void Render(vtkRenderer*, vtkVolume*) override {}
};

/// Forwards to another integrator, initialising it with a volume that has a
/// mapper on the mesh (vtkPiecewiseRayCastImageFilter's internal volume has
/// none, on which VTK's pre-integration dereferences a null pointer).
class vtkAtlasMappedIntegrator : public vtkUnstructuredGridVolumeRayIntegrator
{
public:
  static vtkAtlasMappedIntegrator* New()
  {
    auto* o = new vtkAtlasMappedIntegrator;
    o->InitializeObjectBase();
    return o;
  }
  vtkTypeMacro(vtkAtlasMappedIntegrator, vtkUnstructuredGridVolumeRayIntegrator);
  void Initialize(vtkVolume* volume, vtkDataArray* scalars) override
  {
    this->Volume->SetProperty(volume ? volume->GetProperty() : nullptr);
    this->Inner->Initialize(this->Volume, scalars);
  }
  void Integrate(vtkDoubleArray* l, vtkDataArray* n, vtkDataArray* f, float c[4]) override
  {
    this->Inner->Integrate(l, n, f, c);
  }
  vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> Inner;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkAtlasNullMapper> Mapper;

protected:
  vtkAtlasMappedIntegrator() { this->Volume->SetMapper(this->Mapper); }
};

//------------------------------------------------------------------------------
// The integrators.
enum BoundKind
{
  EXACT,       // relative 1e-6 against the reference (alpha and every channel)
  HOMOGENEOUS, // alpha 1e-6; colour sum_i T_i (t_i/12) alpha_i |dL_i| (exact for constant pieces)
  PARTIAL,     // alpha 1e-6; colour 1e-4 of the light (alpha_ref * L_max)
  ADAPTIVE,    // absolute Tolerance (1/1024) in every channel
  SANE,        // finite, non-negative, alpha in [0, 1]; error reported
  TRUTH,       // the reference itself
  REPORT       // VTK: nothing asserted
};

struct Integrator
{
  std::string Name;
  bool Vtk;
  BoundKind Bound;
  std::string BoundText;
  std::function<vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>(int model)> Make;
};

template <typename T>
vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> MakePiecewise(int model)
{
  auto i = vtkSmartPointer<T>::New();
  i->SetOpacityModel(model);
  return i;
}

inline std::vector<Integrator> Integrators()
{
  using P = vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>;
  return {
    { "Homogeneous", false, HOMOGENEOUS, "(t/12)·α·|ΔL| per piece",
      MakePiecewise<vtkPiecewiseHomogeneousIntegrator> },
    { "Linear", false, EXACT, "relative 1e-6", MakePiecewise<vtkPiecewiseLinearIntegrator> },
    { "PartialPre", false, PARTIAL, "1e-4 of α·L_max",
      MakePiecewise<vtkPiecewisePartialPreIntegrator> },
    { "Pre", false, SANE, "sane; error reported", MakePiecewise<vtkPiecewisePreIntegrator> },
    { "Quadrature4", false, SANE, "sane; error reported",
      [](int model) {
        auto q = vtkSmartPointer<vtkPiecewiseQuadratureIntegrator>::New();
        q->SetOpacityModel(model);
        q->SetNumberOfSamples(4);
        return P(q);
      } },
    { "Adaptive1024", false, ADAPTIVE, "absolute 1/1024",
      [](int model) {
        auto a = vtkSmartPointer<vtkPiecewiseAdaptiveIntegrator>::New();
        a->SetOpacityModel(model);
        a->SetTolerance(1.0 / 1024);
        return P(a);
      } },
    { "Reference", false, TRUTH, "ground truth",
      MakePiecewise<vtkPiecewiseReferenceIntegrator> },
    { "VTK Homogeneous", true, REPORT, "reported",
      [](int) { return P(vtkSmartPointer<vtkUnstructuredGridHomogeneousRayIntegrator>::New()); } },
    { "VTK Linear", true, REPORT, "reported",
      [](int) { return P(vtkSmartPointer<vtkUnstructuredGridLinearRayIntegrator>::New()); } },
    { "VTK PartialPre", true, REPORT, "reported",
      [](int) { return P(vtkSmartPointer<vtkUnstructuredGridPartialPreIntegration>::New()); } },
    { "VTK Pre", true, REPORT, "reported",
      [](int) { return P(vtkSmartPointer<vtkUnstructuredGridPreIntegration>::New()); } },
  };
}

//------------------------------------------------------------------------------
// Segments, rays and an analytic piecewise-linear transfer function (for the
// bounds of the homogeneous and partial pre-integration kernels).
struct Segment
{
  double Length;
  double Front[4];
  double Back[4];
};
using Ray = std::vector<Segment>;

inline Segment Seg(double length, double front, double back)
{
  return Segment{ length, { front, 0, 0, 0 }, { back, 0, 0, 0 } };
}

struct LinearTF
{
  std::vector<double> CX;
  std::vector<std::array<double, 3>> C;
  std::vector<double> OX, O;
  double Unit = 1.0;
  bool Clamp = true;

  void Apply(vtkVolumeProperty* p, int component = 0) const
  {
    vtkNew<vtkColorTransferFunction> color;
    for (size_t i = 0; i < CX.size(); ++i)
    {
      color->AddRGBPoint(CX[i], C[i][0], C[i][1], C[i][2]);
    }
    vtkNew<vtkPiecewiseFunction> opacity;
    for (size_t i = 0; i < OX.size(); ++i)
    {
      opacity->AddPoint(OX[i], O[i]);
    }
    color->SetClamping(this->Clamp);
    opacity->SetClamping(this->Clamp);
    p->SetColor(component, color);
    p->SetScalarOpacity(component, opacity);
    p->SetScalarOpacityUnitDistance(component, this->Unit);
  }
  static double Interp(const std::vector<double>& x, const double* v, int stride, double s,
    bool clamp)
  {
    const size_t n = x.size();
    if (n == 0)
    {
      return 0.0;
    }
    if (s < x[0])
    {
      return clamp ? v[0] : 0.0;
    }
    if (s >= x[n - 1])
    {
      return (clamp || s == x[n - 1]) ? v[(n - 1) * stride] : 0.0;
    }
    const size_t j = std::upper_bound(x.begin(), x.end(), s) - x.begin(); // x[j-1] <= s < x[j]
    const double u = (s - x[j - 1]) / (x[j] - x[j - 1]);
    return v[(j - 1) * stride] + u * (v[j * stride] - v[(j - 1) * stride]);
  }
  /// The value at s; `side` < 0 takes the limit from below, > 0 from above
  /// (the functions jump at the range ends when clamping is off).
  std::array<double, 4> At(double s, int side = 0) const
  {
    const double e = side ? std::abs(s) * 1e-15 + 1e-300 : 0.0;
    const double x = side < 0 ? s - e : s + e;
    std::array<double, 4> r;
    for (int c = 0; c < 3; ++c)
    {
      r[c] = std::max(0.0, Interp(CX, C.empty() ? nullptr : &C[0][c], 3, x, Clamp));
    }
    const double o = Interp(OX, O.empty() ? nullptr : O.data(), 1, x, Clamp);
    r[3] = std::min(1.0, std::max(0.0, o)) / Unit;
    return r;
  }
  double Lmax() const
  {
    double m = 0.0;
    for (const auto& c : C)
    {
      m = std::max({ m, c[0], c[1], c[2] });
    }
    return m;
  }
  /// Over one ray: hb[c] = sum_i T_i (t_i/12) alpha_i |L_b,c - L_f,c| (the
  /// homogeneous kernel's bound), light = sum_i T_i alpha_i.
  void Bounds(const Ray& ray, double hb[3], double& light) const
  {
    hb[0] = hb[1] = hb[2] = 0.0;
    light = 0.0;
    double T = 1.0;
    for (const Segment& g : ray)
    {
      const double sf = g.Front[0], sb = g.Back[0];
      if (!(g.Length > 0.0 && g.Length < HUGE_VAL) || !std::isfinite(sf) || !std::isfinite(sb))
      {
        continue;
      }
      std::vector<double> u = { 0.0, 1.0 };
      if (sf != sb)
      {
        for (const std::vector<double>* xs : { &CX, &OX })
        {
          for (double x : *xs)
          {
            const double w = (x - sf) / (sb - sf);
            if (w > 0.0 && w < 1.0)
            {
              u.push_back(w);
            }
          }
        }
      }
      std::sort(u.begin(), u.end());
      for (size_t k = 0; k + 1 < u.size(); ++k)
      {
        const double l = g.Length * (u[k + 1] - u[k]);
        if (!(l > 0.0))
        {
          continue;
        }
        // Piece ends, from the inside of the piece (jumps at unclamped ends).
        const int dir = sb > sf ? 1 : (sb < sf ? -1 : 0);
        const auto f = At(sf + u[k] * (sb - sf), dir), b = At(sf + u[k + 1] * (sb - sf), -dir);
        const double t = 0.5 * (f[3] + b[3]) * l;
        const double a = -std::expm1(-t);
        for (int c = 0; c < 3; ++c)
        {
          hb[c] += T * (std::isfinite(t) ? t / 12.0 : HUGE_VAL) * a * std::abs(b[c] - f[c]);
        }
        light += T * a;
        T *= std::exp(-t);
      }
    }
  }
};

//------------------------------------------------------------------------------
// A per-segment regime.
struct SegmentCase
{
  std::string Group, Name, Defined;
  std::function<void(vtkVolumeProperty*)> Property;
  std::shared_ptr<LinearTF> Analytic; // for the homogeneous/partial bounds; null: none
  double Lmax = 1.0;
  int ScalarType = VTK_DOUBLE;
  int Components = 1;
  int OpacityModel = vtkPiecewiseRayIntegrator::EXTINCTION;
  std::vector<Ray> Rays;
  // Defined answers, asserted for the Piecewise integrators:
  bool ExpectTransparent = false; // every ray exactly 0
  bool ExpectInvalid = false;     // IsValid() false after Initialize
  int ExpectErrors = 0;           // ErrorEvents over Initialize + all rays
  int ExpectWarnings = 0;         // WarningEvents over Initialize + all rays
  bool CompareToReference = true;
  bool VtkComparable = true; // false: VTK has no such model (sanity only)
  // A twin regime whose results must be the same, ray by ray, per integrator.
  std::shared_ptr<SegmentCase> Twin;
  double TwinTolerance = 1e-6; // absolute, plus the same relative
  std::string TwinText;
  bool ChartOnly = false; // the tau*l sweeps of the chart: not a table row
};

/// The Initialize() scalars: every tuple the rays use (a mapper passes the
/// whole data set's scalars, so VTK's tables cover all of them).
inline vtkSmartPointer<vtkDataArray> CaseScalars(const SegmentCase& c, const std::vector<Ray>& rays)
{
  vtkSmartPointer<vtkDataArray> a;
  a.TakeReference(vtkDataArray::CreateDataArray(c.ScalarType));
  a->SetNumberOfComponents(c.Components);
  vtkIdType n = 0;
  for (const Ray& r : rays)
  {
    n += 2 * static_cast<vtkIdType>(r.size());
  }
  a->SetNumberOfTuples(std::max<vtkIdType>(n, 1));
  vtkIdType t = 0;
  for (int k = 0; k < c.Components; ++k)
  {
    a->SetComponent(0, k, 0.0);
  }
  for (const Ray& r : rays)
  {
    for (const Segment& g : r)
    {
      for (int k = 0; k < c.Components; ++k)
      {
        a->SetComponent(t, k, g.Front[k]);
        a->SetComponent(t + 1, k, g.Back[k]);
      }
      t += 2;
    }
  }
  return a;
}

inline std::array<float, 4> IntegrateRay(vtkUnstructuredGridVolumeRayIntegrator* integrator,
  const SegmentCase& c, const Ray& ray)
{
  std::array<float, 4> rgba = { 0, 0, 0, 0 };
  if (ray.empty())
  {
    return rgba;
  }
  vtkNew<vtkDoubleArray> lengths;
  vtkSmartPointer<vtkDataArray> nearA, farA;
  nearA.TakeReference(vtkDataArray::CreateDataArray(c.ScalarType));
  farA.TakeReference(vtkDataArray::CreateDataArray(c.ScalarType));
  nearA->SetNumberOfComponents(c.Components);
  farA->SetNumberOfComponents(c.Components);
  nearA->SetNumberOfTuples(static_cast<vtkIdType>(ray.size()));
  farA->SetNumberOfTuples(static_cast<vtkIdType>(ray.size()));
  for (size_t i = 0; i < ray.size(); ++i)
  {
    lengths->InsertNextValue(ray[i].Length);
    for (int k = 0; k < c.Components; ++k)
    {
      nearA->SetComponent(static_cast<vtkIdType>(i), k, ray[i].Front[k]);
      farA->SetComponent(static_cast<vtkIdType>(i), k, ray[i].Back[k]);
    }
  }
  integrator->Integrate(lengths, nearA, farA, rgba.data());
  return rgba;
}

//------------------------------------------------------------------------------
// The outcome of one integrator on one regime (or mesh).
struct Outcome
{
  std::vector<std::array<float, 4>> Colors; // per ray (or pixel)
  std::vector<int> Status;                  // 0 ok, >0 crash signal, -1 not run
  int Errors = 0, Warnings = 0, Stray = 0;  // events observed; messages printed by others
  int FilterErrors = 0;
  std::string FirstMessage;
  bool Valid = true; // Piecewise: IsValid() after Initialize
  int CrashSignal = 0;
  int CrashCount = 0;
  bool CrashInInitialize = false;
  std::vector<std::array<float, 4>> TwinColors;
};

/// The child -> parent record.
struct Record
{
  int32_t Kind; // 1 initialized, 2 ray/pixel, 3 done
  int32_t Index;
  float Rgba[4];
  int32_t Errors, Warnings, Stray, FilterErrors, Valid;
  char Message[160];
};

using Emit = std::function<void(const Record&)>;

inline Record MakeRecord(int kind, int index, const float* rgba, const MessageCounter* e,
  const MessageCounter* w, vtkStringOutputWindow* stray, const MessageCounter* fe = nullptr)
{
  Record r;
  std::memset(&r, 0, sizeof(r));
  r.Kind = kind;
  r.Index = index;
  if (rgba)
  {
    std::copy(rgba, rgba + 4, r.Rgba);
  }
  r.Errors = e ? e->Count : 0;
  r.Warnings = w ? w->Count : 0;
  r.FilterErrors = fe ? fe->Count : 0;
  std::string message = e && !e->First.empty() ? e->First : (w ? w->First : std::string());
  if (stray)
  {
    const std::string s = stray->GetOutput();
    r.Stray = s.empty() ? 0 : 1;
    if (message.empty())
    {
      message = s;
    }
  }
  if (message.empty() && fe)
  {
    message = fe->First;
  }
  // Keep the message itself ("vtkClass (0x...): text"), one line.
  const size_t colon = message.find("): ");
  if (colon != std::string::npos)
  {
    message = message.substr(colon + 3);
  }
  const size_t nl = message.find('\n');
  if (nl != std::string::npos)
  {
    message = message.substr(0, nl);
  }
  std::strncpy(r.Message, message.c_str(), sizeof(r.Message) - 1);
  return r;
}

/// Runs `body` in a forked child that reports through `emit`; returns 0 when
/// the child finished, its signal when it died (SIGALRM: timeout), -2 when
/// fork failed.
inline int RunInChild(const std::function<void(const Emit&)>& body, std::vector<Record>& records,
  int timeoutSeconds)
{
  int fd[2];
  if (pipe(fd) != 0)
  {
    return -2;
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0)
  {
    close(fd[0]);
    close(fd[1]);
    return -2;
  }
  if (pid == 0)
  {
    close(fd[0]);
    // Default signal dispositions: the test driver's stack-trace handlers
    // would turn a segfault into an abort and print to the test's output.
    for (int s : { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM })
    {
      signal(s, SIG_DFL);
    }
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0)
    {
      dup2(null, 1);
      dup2(null, 2);
    }
    alarm(static_cast<unsigned>(timeoutSeconds));
    // The parent's thread pool does not exist in the child.
    vtkSMPTools::SetBackend("Sequential");
    vtkNew<vtkStringOutputWindow> window;
    vtkOutputWindow::SetInstance(window);
    const int out = fd[1];
    body([out](const Record& r) {
      const char* p = reinterpret_cast<const char*>(&r);
      size_t left = sizeof(r);
      while (left > 0)
      {
        const ssize_t w = write(out, p, left);
        if (w <= 0)
        {
          _exit(3);
        }
        p += w;
        left -= static_cast<size_t>(w);
      }
    });
    Record done;
    std::memset(&done, 0, sizeof(done));
    done.Kind = 3;
    const ssize_t ignored = write(out, &done, sizeof(done));
    (void)ignored;
    _exit(0);
  }
  close(fd[1]);
  std::vector<char> buffer;
  char chunk[8192];
  for (;;)
  {
    const ssize_t n = read(fd[0], chunk, sizeof(chunk));
    if (n > 0)
    {
      buffer.insert(buffer.end(), chunk, chunk + n);
      continue;
    }
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    break;
  }
  close(fd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  for (size_t off = 0; off + sizeof(Record) <= buffer.size(); off += sizeof(Record))
  {
    Record r;
    std::memcpy(&r, buffer.data() + off, sizeof(r));
    records.push_back(r);
  }
  if (WIFSIGNALED(status))
  {
    return WTERMSIG(status);
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
  {
    return SIGABRT;
  }
  return 0;
}

//------------------------------------------------------------------------------
/// A tetrahedral grid for VTK's integrators' mappers (their Initialize reads
/// the volume's bounds): the cube [-1, 1]^3 in six tetrahedra.
inline vtkUnstructuredGrid* SmallGrid()
{
  static vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (!grid)
  {
    vtkNew<vtkPiecewiseSceneSource> source;
    source->SetResolution(1);
    source->Update();
    grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->DeepCopy(source->GetOutput());
  }
  return grid;
}

/// Initialize once, then integrate rays [first, end) (and the twin, in
/// process only), reporting each ray.
inline void RunSegmentBody(const SegmentCase& c, const Integrator& info, size_t first,
  bool withTwin, const Emit& emit, vtkStringOutputWindow* stray)
{
  vtkNew<vtkVolumeProperty> property;
  c.Property(property);
  vtkNew<vtkAtlasNullMapper> mapper;
  mapper->SetInputData(SmallGrid());
  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);
  volume->SetMapper(mapper);
  auto integrator = info.Make(c.OpacityModel);
  vtkNew<MessageCounter> errors, warnings;
  integrator->AddObserver(vtkCommand::ErrorEvent, errors);
  integrator->AddObserver(vtkCommand::WarningEvent, warnings);
  if (auto* pre = vtkUnstructuredGridPreIntegration::SafeDownCast(integrator))
  {
    // Its inner integrator reports through its own object.
    if (pre->GetIntegrator())
    {
      pre->GetIntegrator()->AddObserver(vtkCommand::ErrorEvent, errors);
      pre->GetIntegrator()->AddObserver(vtkCommand::WarningEvent, warnings);
    }
  }
  auto scalars = CaseScalars(c, c.Rays);
  integrator->Initialize(volume, scalars);
  int valid = 1;
  if (auto* pw = vtkPiecewiseRayIntegrator::SafeDownCast(integrator))
  {
    valid = pw->IsValid();
  }
  Record init = MakeRecord(1, -1, nullptr, errors, warnings, stray);
  init.Valid = valid;
  emit(init);
  for (size_t i = first; i < c.Rays.size(); ++i)
  {
    const auto rgba = IntegrateRay(integrator, c, c.Rays[i]);
    emit(MakeRecord(2, static_cast<int>(i), rgba.data(), errors, warnings, stray));
  }
  if (withTwin && c.Twin)
  {
    // The defined answer: a fresh integrator of the same kind on the twin
    // (its own messages are not counted).
    vtkNew<vtkVolumeProperty> tp;
    c.Twin->Property(tp);
    vtkNew<vtkVolume> tv;
    tv->SetProperty(tp);
    tv->SetMapper(mapper);
    auto twin = info.Make(c.Twin->OpacityModel);
    vtkNew<MessageCounter> te;
    twin->AddObserver(vtkCommand::ErrorEvent, te);
    twin->AddObserver(vtkCommand::WarningEvent, te);
    twin->Initialize(tv, CaseScalars(*c.Twin, c.Twin->Rays));
    for (size_t i = 0; i < c.Twin->Rays.size(); ++i)
    {
      const auto rgba = IntegrateRay(twin, *c.Twin, c.Twin->Rays[i]);
      Record r = MakeRecord(4, static_cast<int>(i), rgba.data(), nullptr, nullptr, nullptr);
      emit(r);
    }
  }
}

/// Collects records into an outcome; returns the index after the last ray seen.
inline size_t Collect(const std::vector<Record>& records, Outcome& o, bool& initialized)
{
  size_t next = 0;
  for (const Record& r : records)
  {
    if (r.Kind == 1)
    {
      initialized = true;
      o.Valid = r.Valid != 0;
    }
    if (r.Kind == 1 || r.Kind == 2)
    {
      o.Errors = std::max(o.Errors, r.Errors);
      o.Warnings = std::max(o.Warnings, r.Warnings);
      o.Stray = std::max(o.Stray, r.Stray);
      o.FilterErrors = std::max(o.FilterErrors, r.FilterErrors);
      if (o.FirstMessage.empty() && r.Message[0])
      {
        o.FirstMessage = r.Message;
      }
    }
    if (r.Kind == 4 && r.Index >= 0)
    {
      o.TwinColors.resize(std::max(o.TwinColors.size(), static_cast<size_t>(r.Index) + 1));
      o.TwinColors[r.Index] = { r.Rgba[0], r.Rgba[1], r.Rgba[2], r.Rgba[3] };
    }
    if (r.Kind == 2 && r.Index >= 0 && static_cast<size_t>(r.Index) < o.Colors.size())
    {
      o.Colors[r.Index] = { r.Rgba[0], r.Rgba[1], r.Rgba[2], r.Rgba[3] };
      o.Status[r.Index] = 0;
      next = static_cast<size_t>(r.Index) + 1;
    }
  }
  return next;
}

inline Outcome RunSegmentCase(const SegmentCase& c, const Integrator& info, int timeout)
{
  Outcome o;
  o.Colors.assign(c.Rays.size(), { 0, 0, 0, 0 });
  o.Status.assign(c.Rays.size(), -1);
  // Every integrator runs in children, restarted after a crash: VTK's to
  // report what they do, Piecewise's so that a crash is a failed check
  // rather than the end of the sweep.
  size_t first = 0;
  int restarts = 0;
  while (first < c.Rays.size() || (c.Rays.empty() && restarts == 0))
  {
    std::vector<Record> records;
    const int sig = RunInChild(
      [&](const Emit& emit) {
        RunSegmentBody(c, info, first, !info.Vtk, emit,
          vtkStringOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance()));
      },
      records, timeout);
    bool initialized = false;
    const size_t next = std::max(first, Collect(records, o, initialized));
    ++restarts;
    if (sig == 0)
    {
      break;
    }
    o.CrashSignal = o.CrashSignal ? o.CrashSignal : sig;
    if (!initialized)
    {
      o.CrashInInitialize = true;
      for (size_t i = first; i < c.Rays.size(); ++i)
      {
        o.Status[i] = sig;
        ++o.CrashCount;
      }
      break;
    }
    if (next < c.Rays.size())
    {
      o.Status[next] = sig;
      ++o.CrashCount;
    }
    first = next + 1;
    if (restarts > 64)
    {
      break;
    }
  }
  return o;
}

//------------------------------------------------------------------------------
// Errors and checks.
struct RayError
{
  double Alpha = 0.0, Color = 0.0;
};

inline RayError Relative(const std::array<float, 4>& x, const std::array<float, 4>& r)
{
  RayError e;
  const double ra = r[3];
  e.Alpha = ra > 0.0 ? std::abs(double(x[3]) - ra) / ra : std::abs(double(x[3]));
  for (int c = 0; c < 3; ++c)
  {
    const double d = std::abs(double(x[c]) - double(r[c]));
    const double den = r[c] > 0.0f ? double(r[c]) : (ra > 0.0 ? ra : 1.0);
    e.Color = std::max(e.Color, d / den);
  }
  if (!std::isfinite(e.Alpha) || std::isnan(e.Color))
  {
    e.Alpha = std::isnan(e.Alpha) ? NAN : e.Alpha;
  }
  return e;
}

struct Flags
{
  int NaN = 0, Inf = 0, Negative = 0, AlphaAbove1 = 0;
  double Lowest = 0.0;
  bool Any() const { return NaN || Inf || Negative || AlphaAbove1; }
};

inline void Inspect(const std::array<float, 4>& x, Flags& f)
{
  bool nan = false, inf = false, neg = false;
  for (float v : x)
  {
    nan = nan || std::isnan(v);
    inf = inf || std::isinf(v);
    if (v < 0.0f)
    {
      neg = true;
      f.Lowest = std::min(f.Lowest, double(v));
    }
  }
  f.NaN += nan;
  f.Inf += inf;
  f.Negative += neg;
  f.AlphaAbove1 += x[3] > 1.0f;
}

/// One table cell and the Piecewise expectations that failed.
struct Cell
{
  std::string Text;
  std::vector<std::string> Failures;
  double MaxError = 0.0;
};

/// Bound check of one ray/pixel for a Piecewise integrator.
/// hb: the homogeneous bound per channel (nullptr: none known), light:
/// sum T_i alpha_i (or the reference alpha), exactPieces: constant pieces.
inline std::string CheckBound(BoundKind kind, const std::array<float, 4>& x,
  const std::array<float, 4>& r, const double* hb, double lightAlpha, double lmax,
  bool exactPieces)
{
  std::ostringstream why;
  const double ra = r[3];
  auto alphaOk = [&](double rel) {
    return std::abs(double(x[3]) - ra) <= rel * ra + 1e-30;
  };
  switch (kind)
  {
    case EXACT:
    case HOMOGENEOUS:
    case PARTIAL:
    {
      if (!alphaOk(1e-6))
      {
        why << "alpha " << x[3] << " vs reference " << r[3];
        break;
      }
      for (int c = 0; c < 3; ++c)
      {
        const double d = std::abs(double(x[c]) - double(r[c]));
        const double slack = 1e-6 * double(r[c]) + 1e-12 * ra + 1e-37;
        double allowed = slack;
        if (kind == HOMOGENEOUS && !exactPieces)
        {
          if (!hb)
          {
            continue; // no analytic bound: sanity only
          }
          allowed += hb[c];
        }
        else if (kind == PARTIAL)
        {
          allowed += 1e-4 * lightAlpha * lmax;
        }
        if (!(d <= allowed))
        {
          why << "channel " << c << ": " << x[c] << " vs reference " << r[c] << " (allowed "
              << Sci(allowed, 2) << ")";
          break;
        }
      }
      break;
    }
    case ADAPTIVE:
      for (int c = 0; c < 4; ++c)
      {
        if (!(std::abs(double(x[c]) - double(r[c])) <= 1.0 / 1024))
        {
          why << "channel " << c << ": " << x[c] << " vs reference " << r[c] << " (allowed 1/1024)";
          break;
        }
      }
      break;
    default:
      break;
  }
  return why.str();
}

inline bool IsZero(const std::array<float, 4>& x)
{
  return x[0] == 0.0f && x[1] == 0.0f && x[2] == 0.0f && x[3] == 0.0f;
}

inline bool Close(const std::array<float, 4>& a, const std::array<float, 4>& b, double tol)
{
  for (int c = 0; c < 4; ++c)
  {
    if (!(std::abs(double(a[c]) - double(b[c])) <= tol + tol * std::abs(double(b[c]))))
    {
      return false;
    }
  }
  return true;
}

/// The cell text: the error (or "transparent"), then what went wrong.
inline std::string Describe(const Outcome& o, const Flags& f, double maxError, int compared,
  bool allZero, bool refZero, bool comparable, int total)
{
  std::vector<std::string> parts;
  if (o.CrashSignal && o.CrashInInitialize)
  {
    return "crash " + SignalName(o.CrashSignal) + " in Initialize";
  }
  if (allZero && total > 0)
  {
    parts.push_back(refZero ? "transparent" : "transparent (reference is not)");
  }
  else if (!comparable)
  {
    parts.push_back("n/a (no such model)");
  }
  else if (compared > 0 && !std::isnan(maxError))
  {
    parts.push_back(Sci(maxError));
  }
  if (f.NaN)
  {
    parts.push_back(f.NaN == total ? "NaN" : "NaN " + std::to_string(f.NaN) + "/" + std::to_string(total));
  }
  if (f.Inf)
  {
    parts.push_back("inf");
  }
  if (f.Negative)
  {
    parts.push_back("negative (" + Sci(f.Lowest, 1) + ")");
  }
  if (f.AlphaAbove1)
  {
    parts.push_back("alpha>1");
  }
  if (o.CrashSignal)
  {
    parts.push_back((o.CrashSignal == SIGALRM ? "" : "crash ") + SignalName(o.CrashSignal) +
      (o.CrashCount < total ? " " + std::to_string(o.CrashCount) + "/" + std::to_string(total) : ""));
  }
  if (o.Errors)
  {
    parts.push_back(std::to_string(o.Errors) + (o.Errors == 1 ? " error" : " errors"));
  }
  if (o.FilterErrors)
  {
    parts.push_back(std::to_string(o.FilterErrors) + " filter error");
  }
  if (o.Warnings)
  {
    parts.push_back(std::to_string(o.Warnings) + (o.Warnings == 1 ? " warning" : " warnings"));
  }
  if (o.Stray)
  {
    parts.push_back("printed message");
  }
  std::string text;
  for (size_t i = 0; i < parts.size(); ++i)
  {
    const bool message = parts[i].find("error") != std::string::npos ||
      parts[i].find("warning") != std::string::npos || parts[i] == "printed message";
    text += (i ? (message ? " + " : ", ") : "") + parts[i];
  }
  return text.empty() ? "-" : text;
}

inline Cell Evaluate(const SegmentCase& c, const Integrator& info, const Outcome& o,
  const Outcome& ref)
{
  Cell cell;
  Flags f;
  double worst = 0.0;
  int compared = 0;
  bool allZero = true, refZero = true;
  const int n = static_cast<int>(c.Rays.size());
  std::vector<std::string>& fail = cell.Failures;
  const std::string where = c.Group + " / " + c.Name + " / " + info.Name;
  for (int i = 0; i < n; ++i)
  {
    if (o.Status[i] != 0)
    {
      continue;
    }
    refZero = refZero && IsZero(ref.Colors[i]);
    const auto& x = o.Colors[i];
    Inspect(x, f);
    allZero = allZero && IsZero(x);
    if (c.CompareToReference && (c.VtkComparable || !info.Vtk) && ref.Status[i] == 0)
    {
      const RayError e = Relative(x, ref.Colors[i]);
      const double m = std::max(e.Alpha, e.Color);
      worst = std::isnan(m) || std::isnan(worst) ? NAN : std::max(worst, m);
      ++compared;
    }
  }
  cell.MaxError = worst;
  cell.Text = Describe(o, f, worst, compared, allZero, refZero, c.VtkComparable || !info.Vtk, n);
  if (info.Bound == TRUTH && cell.Text.compare(0, 1, "0") == 0)
  {
    cell.Text = "truth" + cell.Text.substr(1);
  }
  if (info.Vtk)
  {
    return cell;
  }
  // Piecewise: assert.
  if (f.Any())
  {
    fail.push_back(where + ": non-finite, negative or alpha > 1 output");
  }
  if (o.Stray)
  {
    fail.push_back(where + ": a message was printed instead of reported as an event: " +
      o.FirstMessage);
  }
  if (o.Errors != c.ExpectErrors)
  {
    fail.push_back(where + ": " + std::to_string(o.Errors) + " error events, expected " +
      std::to_string(c.ExpectErrors) + (o.FirstMessage.empty() ? "" : " (" + o.FirstMessage + ")"));
  }
  if (o.Warnings != c.ExpectWarnings)
  {
    fail.push_back(where + ": " + std::to_string(o.Warnings) + " warning events, expected " +
      std::to_string(c.ExpectWarnings));
  }
  if (c.ExpectInvalid == o.Valid)
  {
    fail.push_back(where + (c.ExpectInvalid ? ": valid after a bad Initialize" : ": invalid after Initialize"));
  }
  if (o.CrashSignal)
  {
    fail.push_back(where + ": crash " + SignalName(o.CrashSignal) +
      (o.CrashInInitialize ? " in Initialize" : " on " + std::to_string(o.CrashCount) + " of " +
        std::to_string(n) + " rays"));
  }
  int opaque = 0, twinBad = 0, boundBad = 0;
  std::string firstOpaque, firstTwin, firstBound;
  for (int i = 0; i < n; ++i)
  {
    if (o.Status[i] != 0)
    {
      continue;
    }
    const auto& x = o.Colors[i];
    if (c.ExpectTransparent && !IsZero(x) && !opaque++)
    {
      firstOpaque = "ray " + std::to_string(i);
    }
    if (c.Twin && i < static_cast<int>(o.TwinColors.size()) &&
      !Close(x, o.TwinColors[i], c.TwinTolerance) && !twinBad++)
    {
      std::ostringstream os;
      os << "ray " << i << ": (" << x[0] << ", " << x[1] << ", " << x[2] << ", " << x[3]
         << ") instead of (" << o.TwinColors[i][0] << ", " << o.TwinColors[i][1] << ", "
         << o.TwinColors[i][2] << ", " << o.TwinColors[i][3] << ")";
      firstTwin = os.str();
    }
    if (c.CompareToReference && ref.Status[i] == 0)
    {
      double hb[3], light = 0.0;
      const double* hbp = nullptr;
      if (c.Analytic)
      {
        c.Analytic->Bounds(c.Rays[i], hb, light);
        hbp = hb;
      }
      light = std::max(light, double(ref.Colors[i][3]));
      const std::string why =
        CheckBound(info.Bound, x, ref.Colors[i], hbp, light, c.Lmax, false);
      if (!why.empty() && !boundBad++)
      {
        firstBound = "ray " + std::to_string(i) + ": " + why;
      }
    }
  }
  auto of = [n](int k) { return std::to_string(k) + " of " + std::to_string(n) + " rays"; };
  if (opaque)
  {
    fail.push_back(where + ": " + of(opaque) + " not transparent; first " + firstOpaque);
  }
  if (twinBad)
  {
    fail.push_back(where + ": " + of(twinBad) + " differ from the defined answer (" + c.TwinText +
      "); first " + firstTwin);
  }
  if (boundBad)
  {
    fail.push_back(where + ": " + of(boundBad) + " outside the bound (" + info.BoundText +
      "); first " + firstBound);
  }
  if (!fail.empty())
  {
    cell.Text = "**FAIL** " + cell.Text;
  }
  return cell;
}

//------------------------------------------------------------------------------
// The per-segment regimes.
inline std::shared_ptr<LinearTF> Ramp(double o0, double o1)
{
  auto tf = std::make_shared<LinearTF>();
  tf->CX = { 0.0, 1.0 };
  tf->C = { { 0.0, 1.0, 0.5 }, { 1.0, 0.0, 0.5 } };
  tf->OX = { 0.0, 1.0 };
  tf->O = { o0, o1 };
  return tf;
}

/// Colour R 0-1-0, G 1-0-1, B 1/2 over nodes 0, 1, 2; opacity 1, 1/2, 1/2:
/// s 0->1 has tau_f = 2 tau_b, 1->0 tau_b = 2 tau_f, 1->2 equal ends.
inline std::shared_ptr<LinearTF> Ramp3()
{
  auto tf = std::make_shared<LinearTF>();
  tf->CX = { 0.0, 1.0, 2.0 };
  tf->C = { { 0.0, 1.0, 0.5 }, { 1.0, 0.0, 0.5 }, { 0.0, 1.0, 0.5 } };
  tf->OX = { 0.0, 1.0, 2.0 };
  tf->O = { 1.0, 0.5, 0.5 };
  return tf;
}

/// Colour and opacity nodes that do not line up, with a narrow spike.
inline std::shared_ptr<LinearTF> Mixed()
{
  auto tf = std::make_shared<LinearTF>();
  tf->CX = { 0.0, 0.35, 0.8, 1.0 };
  tf->C = { { 0.1, 0.2, 0.9 }, { 0.0, 0.9, 0.4 }, { 1.0, 0.8, 0.0 }, { 0.9, 0.0, 0.1 } };
  tf->OX = { 0.05, 0.5, 0.6, 0.61, 0.62, 0.95 };
  tf->O = { 0.0, 0.4, 0.05, 1.0, 0.05, 0.7 };
  tf->Unit = 0.25;
  return tf;
}

inline std::function<void(vtkVolumeProperty*)> ApplyTF(std::shared_ptr<LinearTF> tf)
{
  return [tf](vtkVolumeProperty* p) { tf->Apply(p); };
}

/// Random chains: n segments, lengths log-uniform in [1e-lo, 10^hi], scalars
/// uniform in [a, b] per component, constant segments now and then.
inline std::vector<Ray> Chains(int rays, int maxSegments, double lo, double hi, int components,
  const double* a, const double* b, unsigned seed, bool integers = false)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<Ray> out;
  auto draw = [&](int k) {
    const double v = a[k] + (b[k] - a[k]) * u01(rng);
    return integers ? std::round(v) : v;
  };
  for (int r = 0; r < rays; ++r)
  {
    Ray ray;
    const int n = 1 + r % maxSegments;
    double s[4];
    for (int k = 0; k < components; ++k)
    {
      s[k] = draw(k);
    }
    for (int i = 0; i < n; ++i)
    {
      Segment g;
      g.Length = std::pow(10.0, lo + (hi - lo) * u01(rng));
      for (int k = 0; k < 4; ++k)
      {
        g.Front[k] = g.Back[k] = 0.0;
      }
      const bool constant = r % 5 == 0;
      for (int k = 0; k < components; ++k)
      {
        g.Front[k] = s[k];
        g.Back[k] = constant ? s[k] : draw(k);
        s[k] = g.Back[k];
      }
      ray.push_back(g);
    }
    out.push_back(ray);
  }
  return out;
}

/// Optical-depth rays on Ramp3 for front depths x: 0->1, 1->0 and 1->2.
inline std::vector<Ray> DepthRays(const std::vector<double>& xs)
{
  std::vector<Ray> rays;
  for (double x : xs)
  {
    rays.push_back({ Seg(x / 1.0, 0.0, 1.0) }); // tau_f = 1, tau_b = 1/2
    rays.push_back({ Seg(x / 0.5, 1.0, 0.0) }); // tau_f = 1/2, tau_b = 1
    rays.push_back({ Seg(x / 0.5, 1.0, 2.0) }); // equal ends, 1/2
  }
  return rays;
}

inline std::vector<double> Decades(double lo, double hi, int perDecade = 1)
{
  std::vector<double> v;
  const int n = static_cast<int>(std::lround((std::log10(hi) - std::log10(lo)) * perDecade));
  for (int i = 0; i <= n; ++i)
  {
    v.push_back(lo * std::pow(10.0, double(i) / perDecade));
  }
  return v;
}

/// A transfer function whose opacity (or colour) leaves [0, 1], and its
/// clamped equivalent with nodes where the clamping bends it.
inline std::shared_ptr<LinearTF> ClampedCopy(const LinearTF& raw)
{
  auto out = std::make_shared<LinearTF>(raw);
  auto clampSeries = [](std::vector<double>& x, std::vector<std::vector<double>>& values,
                       double lo, double hi) {
    // values[k][i]: channel k at node i; insert nodes where any channel crosses lo or hi.
    std::vector<double> nx;
    std::vector<std::vector<double>> nv(values.size());
    for (size_t i = 0; i < x.size(); ++i)
    {
      if (i > 0)
      {
        std::vector<double> cuts;
        for (const auto& ch : values)
        {
          for (double level : { lo, hi })
          {
            const double a = ch[i - 1] - level, b = ch[i] - level;
            if ((a < 0 && b > 0) || (a > 0 && b < 0))
            {
              cuts.push_back(x[i - 1] + (x[i] - x[i - 1]) * a / (a - b));
            }
          }
        }
        std::sort(cuts.begin(), cuts.end());
        for (double cx : cuts)
        {
          const double u = (cx - x[i - 1]) / (x[i] - x[i - 1]);
          nx.push_back(cx);
          for (size_t k = 0; k < values.size(); ++k)
          {
            nv[k].push_back(values[k][i - 1] + u * (values[k][i] - values[k][i - 1]));
          }
        }
      }
      nx.push_back(x[i]);
      for (size_t k = 0; k < values.size(); ++k)
      {
        nv[k].push_back(values[k][i]);
      }
    }
    for (auto& ch : nv)
    {
      for (double& v : ch)
      {
        v = std::min(hi, std::max(lo, v));
      }
    }
    x = nx;
    values = nv;
  };
  std::vector<std::vector<double>> o = { out->O };
  clampSeries(out->OX, o, 0.0, 1.0);
  out->O = o[0];
  std::vector<std::vector<double>> c(3);
  for (const auto& rgb : out->C)
  {
    for (int k = 0; k < 3; ++k)
    {
      c[k].push_back(rgb[k]);
    }
  }
  clampSeries(out->CX, c, 0.0, 1e30);
  out->C.clear();
  for (size_t i = 0; i < out->CX.size(); ++i)
  {
    out->C.push_back({ c[0][i], c[1][i], c[2][i] });
  }
  return out;
}

inline std::vector<SegmentCase> SegmentCases(int chartPerDecade)
{
  std::vector<SegmentCase> cases;
  auto add = [&](SegmentCase c) -> SegmentCase& {
    cases.push_back(std::move(c));
    return cases.back();
  };
  const double zero[4] = { 0, 0, 0, 0 }, one[4] = { 1, 1, 1, 1 };
  const double wideLo[4] = { -0.2, -0.2, -0.2, -0.2 }, wideHi[4] = { 1.2, 1.2, 1.2, 1.2 };

  // Optical depth.
  const std::string depth = "Optical depth τℓ (one segment, L_R 0→1, L_G 1→0, L_B ½)";
  auto ramp3 = Ramp3();
  struct Band
  {
    const char* Name;
    double Lo, Hi;
  };
  for (const Band& b : { Band{ "τℓ 1e-12 – 1e-4 (thin), τ_f:τ_b = 2:1, 1:2, 1:1", 1e-12, 1e-4 },
         Band{ "τℓ 1e-3 – 10, 2:1, 1:2, 1:1", 1e-3, 10 },
         Band{ "τℓ 30 – 1e3, 2:1, 1:2, 1:1", 30, 1e3 },
         Band{ "τℓ 1e4 – 1e6 (opaque), 2:1, 1:2, 1:1", 1e4, 1e6 } })
  {
    SegmentCase c;
    c.Group = depth;
    c.Name = b.Name;
    c.Defined = "bound vs reference";
    c.Property = ApplyTF(ramp3);
    c.Analytic = ramp3;
    std::vector<double> xs = Decades(b.Lo, b.Hi, 2);
    if (b.Lo == 30)
    {
      xs = { 30, 100, 300, 1000 };
    }
    c.Rays = DepthRays(xs);
    add(c);
  }
  {
    // tau_f ~ tau_b: opacity 0.5, 0.5(1 + 1e-12), 0.5(1 + 1e-12)(1 + 1e-6).
    auto near = std::make_shared<LinearTF>(*ramp3);
    near->O = { 0.5, 0.5 * (1 + 1e-12), 0.5 * (1 + 1e-12) * (1 + 1e-6) };
    SegmentCase c;
    c.Group = depth;
    c.Name = "τ_f ≈ τ_b (ratio 1 ± 1e-12, 1 ± 1e-6), τℓ 1e-6 – 1e6";
    c.Defined = "bound vs reference";
    c.Property = ApplyTF(near);
    c.Analytic = near;
    for (double x : { 1e-6, 1e-3, 1.0, 10.0, 1e3, 1e6 })
    {
      for (auto fb : { std::make_pair(0.0, 1.0), std::make_pair(1.0, 0.0), std::make_pair(1.0, 2.0),
             std::make_pair(2.0, 1.0) })
      {
        c.Rays.push_back({ Seg(x / 0.5, fb.first, fb.second) });
      }
    }
    add(c);
  }
  {
    auto tf = Ramp(0.0, 1.0);
    SegmentCase c;
    c.Group = depth;
    c.Name = "τ = 0 at one end, τℓ 1e-12 – 1e6 at the other";
    c.Defined = "bound vs reference";
    c.Property = ApplyTF(tf);
    c.Analytic = tf;
    for (double x : Decades(1e-12, 1e6, 1))
    {
      c.Rays.push_back({ Seg(x, 0.0, 1.0) });
      c.Rays.push_back({ Seg(x, 1.0, 0.0) });
    }
    add(c);
  }
  {
    // R: 0,0 on 0->1; G: 0,1; B: 1,0; and (1,1) on 2->3.
    auto tf = std::make_shared<LinearTF>();
    tf->CX = { 0, 1, 2, 3 };
    tf->C = { { 0, 0, 1 }, { 0, 1, 0 }, { 1, 1, 1 }, { 1, 1, 1 } };
    tf->OX = { 0, 3 };
    tf->O = { 0.3, 0.9 };
    SegmentCase c;
    c.Group = depth;
    c.Name = "luminance (L_f, L_b) ∈ {0,1}², τℓ 1e-6 – 1e3";
    c.Defined = "bound vs reference";
    c.Property = ApplyTF(tf);
    c.Analytic = tf;
    for (double x : Decades(1e-6, 1e3, 1))
    {
      c.Rays.push_back({ Seg(x, 0.0, 1.0) });
      c.Rays.push_back({ Seg(x, 1.0, 0.0) });
      c.Rays.push_back({ Seg(x, 2.0, 3.0) });
    }
    add(c);
  }
  {
    auto tf = Mixed();
    SegmentCase c;
    c.Group = depth;
    c.Name = "chains of 1–12 segments, lengths 1e-6 – 2, scalars −0.2 – 1.2";
    c.Defined = "bound vs reference";
    c.Property = ApplyTF(tf);
    c.Analytic = tf;
    c.Rays = Chains(60, 12, -6, std::log10(2.0), 1, wideLo, wideHi, 7);
    add(c);
  }

  // Lengths: [A, bad, B] must equal [A, B].
  const std::string lengths = "Segment lengths (ray A, bad segment, B; scalars in range)";
  {
    auto tf = Mixed();
    const Segment A = Seg(0.3, 0.2, 0.55), B = Seg(0.25, 0.55, 0.9);
    struct Bad
    {
      const char* Name;
      double L;
    };
    for (const Bad& bad : { Bad{ "ℓ = 0", 0.0 }, Bad{ "ℓ = 1e-320 (denormal)", 1e-320 },
           Bad{ "ℓ = −0.5", -0.5 }, Bad{ "ℓ = NaN", std::nan("") }, Bad{ "ℓ = +∞", HUGE_VAL } })
    {
      SegmentCase c;
      c.Group = lengths;
      c.Name = bad.Name;
      c.Defined = "contributes nothing: = [A, B], no message";
      c.Property = ApplyTF(tf);
      c.Analytic = tf;
      c.Rays = { { A, Seg(bad.L, 0.4, 0.7), B }, { Seg(bad.L, 0.6, 0.6) }, { A, Seg(bad.L, 0.62, 0.6) } };
      auto twin = std::make_shared<SegmentCase>(c);
      twin->Rays = { { A, B }, {}, { A } };
      c.Twin = twin;
      c.TwinText = "the bad segment contributes nothing";
      if (std::isnan(bad.L) || std::isinf(bad.L) || bad.L < 0)
      {
        c.CompareToReference = true;
      }
      add(c);
    }
    SegmentCase c;
    c.Group = lengths;
    c.Name = "ℓ = 1e30 (huge)";
    c.Defined = "opaque; bound vs reference";
    c.Property = ApplyTF(tf);
    c.Analytic = tf;
    c.Rays = { { A, Seg(1e30, 0.4, 0.7), B }, { Seg(1e30, 0.6, 0.6) }, { Seg(1e30, 0.0, 1.0) },
      { Seg(1e30, 0.01, 0.02) } };
    add(c);
  }

  // Scalars.
  const std::string scalars = "Scalars";
  {
    auto tf = Mixed();
    SegmentCase c;
    c.Group = scalars;
    c.Name = "out of range, clamped (2→3, −1→−2, −0.5→1.5, 1.5→0.3)";
    c.Defined = "end values (2→3 ≡ 1→1, −1→−2 ≡ 0→0); bound";
    c.Property = ApplyTF(tf);
    c.Analytic = tf;
    c.Rays = { { Seg(0.7, 2.0, 3.0) }, { Seg(0.7, -1.0, -2.0) }, { Seg(0.7, -0.5, 1.5) },
      { Seg(0.7, 1.5, 0.3) } };
    auto twin = std::make_shared<SegmentCase>(c);
    twin->Rays = { { Seg(0.7, 1.0, 1.0) }, { Seg(0.7, 0.0, 0.0) }, c.Rays[2], c.Rays[3] };
    c.Twin = twin;
    c.TwinText = "clamped to the end node";
    add(c);
    auto off = std::make_shared<LinearTF>(*tf);
    off->Clamp = false;
    SegmentCase d = c;
    d.Name = "out of range, clamping off";
    d.Defined = "zero outside the range; bound";
    d.Property = ApplyTF(off);
    d.Analytic = off;
    auto twin2 = std::make_shared<SegmentCase>(d);
    twin2->Twin = nullptr;
    twin2->Rays = { {}, {}, d.Rays[2], d.Rays[3] };
    d.Twin = twin2;
    d.TwinText = "transparent outside the range";
    add(d);

    const Segment A = Seg(0.3, 0.2, 0.55), B = Seg(0.25, 0.55, 0.9);
    const double nan = std::nan("");
    SegmentCase e;
    e.Group = scalars;
    e.Name = "NaN at the front, the back, both";
    e.Defined = "segment transparent, 1 warning per Initialize";
    e.Property = ApplyTF(tf);
    e.Analytic = tf;
    e.Rays = { { A, Seg(0.2, nan, 0.5), B }, { A, Seg(0.2, 0.5, nan), B }, { A, Seg(0.2, nan, nan), B } };
    e.ExpectWarnings = 1;
    auto twin3 = std::make_shared<SegmentCase>(e);
    twin3->Rays = { { A, B }, { A, B }, { A, B } };
    e.Twin = twin3;
    e.TwinText = "NaN segments are transparent";
    add(e);

    SegmentCase g;
    g.Group = scalars;
    g.Name = "±∞ at one end (+∞→0.3, 0.3→−∞, −∞→0.5)";
    g.Defined = "the infinite end's value over the segment";
    g.Property = ApplyTF(tf);
    g.Analytic = nullptr;
    g.Rays = { { A, Seg(0.2, HUGE_VAL, 0.3), B }, { A, Seg(0.2, 0.3, -HUGE_VAL), B },
      { A, Seg(0.2, -HUGE_VAL, 0.5), B } };
    auto twin4 = std::make_shared<SegmentCase>(g);
    twin4->Rays = { { A, Seg(0.2, 1.0, 1.0), B }, { A, Seg(0.2, 0.0, 0.0), B },
      { A, Seg(0.2, 0.0, 0.0), B } };
    g.Twin = twin4;
    g.TwinText = "an infinite end dominates";
    add(g);

    SegmentCase h;
    h.Group = scalars;
    h.Name = "+∞ → −∞ (opposite infinities)";
    h.Defined = "like NaN: transparent, 1 warning";
    h.Property = ApplyTF(tf);
    h.Rays = { { A, Seg(0.2, HUGE_VAL, -HUGE_VAL), B }, { A, Seg(0.2, -HUGE_VAL, HUGE_VAL), B } };
    h.ExpectWarnings = 1;
    auto twin5 = std::make_shared<SegmentCase>(h);
    twin5->Rays = { { A, B }, { A, B } };
    h.Twin = twin5;
    h.TwinText = "opposite infinities are transparent";
    add(h);
  }

  // Transfer functions.
  const std::string tfs = "Transfer functions";
  const std::vector<Ray> mixedRays = Chains(12, 6, -3, 0, 1, wideLo, wideHi, 11);
  {
    SegmentCase c;
    c.Group = tfs;
    c.Name = "empty (no colour and no opacity nodes)";
    c.Defined = "transparent + 1 error per Initialize";
    c.Property = [](vtkVolumeProperty* p) {
      vtkNew<vtkColorTransferFunction> color;
      vtkNew<vtkPiecewiseFunction> opacity;
      p->SetColor(color);
      p->SetScalarOpacity(opacity);
    };
    c.Rays = mixedRays;
    c.ExpectTransparent = c.ExpectInvalid = true;
    c.ExpectErrors = 1;
    c.CompareToReference = false;
    add(c);
    SegmentCase d = c;
    d.Name = "empty opacity function (colour present)";
    d.Property = [](vtkVolumeProperty* p) {
      Mixed()->Apply(p);
      vtkNew<vtkPiecewiseFunction> opacity;
      p->SetScalarOpacity(opacity);
    };
    add(d);
  }
  {
    auto tf = std::make_shared<LinearTF>();
    tf->CX = { 0.5 };
    tf->C = { { 0.2, 0.6, 1.0 } };
    tf->OX = { 0.5 };
    tf->O = { 0.7 };
    SegmentCase c;
    c.Group = tfs;
    c.Name = "single node (colour and opacity)";
    c.Defined = "constant; bound vs reference";
    c.Property = ApplyTF(tf);
    c.Analytic = tf;
    c.Rays = mixedRays;
    add(c);
  }
  {
    auto tf = Mixed();
    tf->O.assign(tf->O.size(), 0.0);
    SegmentCase c;
    c.Group = tfs;
    c.Name = "all-zero opacity (τ = 0 everywhere)";
    c.Defined = "transparent, no message";
    c.Property = ApplyTF(tf);
    c.Analytic = tf;
    c.Rays = mixedRays;
    c.ExpectTransparent = true;
    add(c);
  }
  {
    auto tf = std::make_shared<LinearTF>();
    for (int i = 0; i < 200; ++i)
    {
      const double x = i / 199.0;
      tf->CX.push_back(x);
      tf->C.push_back({ 0.5 + 0.5 * std::sin(37.0 * x), 0.5 + 0.5 * std::cos(23.0 * x),
        (i % 7) / 6.0 });
      tf->OX.push_back(x + 0.5 / 199.0 * (i % 2));
      tf->O.push_back(0.5 + 0.5 * std::sin(53.0 * x + 1.0) * ((i % 3) ? 1.0 : 0.2));
    }
    tf->Unit = 0.1;
    SegmentCase c;
    c.Group = tfs;
    c.Name = "200 colour + 200 opacity nodes, not aligned";
    c.Defined = "bound vs reference";
    c.Property = ApplyTF(tf);
    c.Analytic = tf;
    c.Rays = Chains(30, 6, -4, 0, 1, wideLo, wideHi, 13);
    add(c);
  }
  {
    auto raw = Mixed();
    raw->O = { -0.5, 3.0, 0.05, 1.0, -0.3, 0.7 };
    SegmentCase c;
    c.Group = tfs;
    c.Name = "opacity values 3 and −0.5 (outside [0, 1])";
    c.Defined = "clamped into [0, 1] (≡ clamped function); bound";
    c.Property = ApplyTF(raw);
    // Which pieces the model integrates here is the open question (see the
    // twin), so no analytic homogeneous bound.
    c.Analytic = nullptr;
    c.Rays = mixedRays;
    auto twin = std::make_shared<SegmentCase>(c);
    twin->Property = ApplyTF(ClampedCopy(*raw)); // VTK's evaluation, clamped
    c.Twin = twin;
    c.TwinTolerance = 1e-5;
    c.TwinText = "opacity clamped into [0, 1]";
    add(c);
    auto neg = Mixed();
    neg->C = { { -0.5, 0.2, 0.9 }, { 0.0, 0.9, -0.4 }, { 1.0, -0.8, 0.0 }, { 0.9, 0.0, 0.1 } };
    SegmentCase d = c;
    d.Name = "negative colour values (−0.4 … −0.8)";
    d.Defined = "clamped to 0 (≡ clamped function); bound";
    d.Property = ApplyTF(neg);
    d.Analytic = nullptr;
    auto twin2 = std::make_shared<SegmentCase>(d);
    twin2->Property = ApplyTF(ClampedCopy(*neg));
    twin2->Twin = nullptr;
    d.Twin = twin2;
    d.TwinText = "negative colour clamped to 0";
    add(d);
  }
  for (double unit : { 0.0, -1.0 })
  {
    auto tf = std::make_shared<LinearTF>(*Mixed());
    tf->Unit = unit;
    SegmentCase c;
    c.Group = tfs;
    c.Name = unit == 0.0 ? "unit distance 0" : "unit distance −1";
    c.Defined = "transparent + 1 error per Initialize";
    c.Property = ApplyTF(tf);
    c.Rays = mixedRays;
    c.ExpectTransparent = c.ExpectInvalid = true;
    c.ExpectErrors = 1;
    c.CompareToReference = false;
    add(c);
  }
  {
    auto tf = std::make_shared<LinearTF>(*Mixed());
    tf->Unit = 1e-12;
    SegmentCase c;
    c.Group = tfs;
    c.Name = "unit distance 1e-12 (τ up to 1e12)";
    c.Defined = "bound vs reference";
    c.Property = ApplyTF(tf);
    c.Analytic = tf;
    c.Rays = mixedRays;
    add(c);
  }
  {
    auto tf = std::make_shared<LinearTF>();
    tf->CX = { 0.0, 1.0 };
    tf->C = { { 1.0, 0.2, 0.0 }, { 0.0, 0.6, 1.0 } };
    tf->OX = { 0.0, 0.5, 1.0 };
    tf->O = { 0.2, 1.0, 0.3 };
    SegmentCase c;
    c.Group = tfs;
    c.Name = "opacity 1 under the per-unit-distance model (τ = ∞)";
    c.Defined = "τ capped at 1e30: opaque there; bound vs reference";
    c.Property = ApplyTF(tf);
    c.OpacityModel = vtkPiecewiseRayIntegrator::OPACITY_PER_UNIT_DISTANCE;
    c.VtkComparable = false;
    c.Rays = { { Seg(0.3, 0.0, 1.0) }, { Seg(0.3, 0.5, 0.5) }, { Seg(0.3, 0.1, 0.4) },
      { Seg(1e-9, 0.45, 0.55) }, { Seg(0.2, 0.0, 0.2), Seg(0.2, 0.2, 0.5), Seg(0.2, 0.5, 0.9) } };
    add(c);
  }

  // Data layouts.
  const std::string layouts = "Scalar types and components";
  {
    auto tf = std::make_shared<LinearTF>(*Mixed());
    for (double& x : tf->CX)
    {
      x *= 255.0;
    }
    for (double& x : tf->OX)
    {
      x = std::round(x * 255.0);
    }
    tf->OX[3] = tf->OX[2] + 1; // the spike one step wide
    tf->OX[4] = tf->OX[2] + 2;
    const double lo[1] = { 0 }, hi[1] = { 255 };
    SegmentCase c;
    c.Group = layouts;
    c.Name = "unsigned char scalars";
    c.Defined = "≡ the same values in double; bound";
    c.Property = ApplyTF(tf);
    c.Analytic = tf;
    c.ScalarType = VTK_UNSIGNED_CHAR;
    c.Rays = Chains(30, 6, -3, 0, 1, lo, hi, 17, true);
    auto twin = std::make_shared<SegmentCase>(c);
    twin->ScalarType = VTK_DOUBLE;
    c.Twin = twin;
    c.TwinText = "unsigned char equals double";
    add(c);
    auto tf16 = std::make_shared<LinearTF>(*Mixed());
    for (double& x : tf16->CX)
    {
      x *= 4095.0;
    }
    for (double& x : tf16->OX)
    {
      x = std::round(x * 4095.0);
    }
    const double hi16[1] = { 4095 };
    SegmentCase d = c;
    d.Name = "unsigned short scalars (0 – 4095)";
    d.Property = ApplyTF(tf16);
    d.Analytic = tf16;
    d.ScalarType = VTK_UNSIGNED_SHORT;
    d.Rays = Chains(30, 6, -3, 0, 1, lo, hi16, 19, true);
    auto twin2 = std::make_shared<SegmentCase>(d);
    twin2->Twin = nullptr;
    twin2->ScalarType = VTK_DOUBLE;
    d.Twin = twin2;
    d.TwinText = "unsigned short equals double";
    add(d);
  }
  {
    SegmentCase c;
    c.Group = layouts;
    c.Name = "dependent, 2 components (colour of 0, opacity of 1)";
    c.Defined = "bound vs reference";
    c.Property = [](vtkVolumeProperty* p) {
      Mixed()->Apply(p);
      p->IndependentComponentsOff();
    };
    c.Components = 2;
    c.Rays = Chains(30, 6, -3, 0, 2, wideLo, wideHi, 23);
    c.Lmax = 1.0;
    add(c);
    SegmentCase d = c;
    d.Name = "dependent, 4 components, unsigned char RGBA";
    d.Property = [](vtkVolumeProperty* p) {
      vtkNew<vtkPiecewiseFunction> o;
      o->AddPoint(0, 0.0);
      o->AddPoint(100, 0.8);
      o->AddPoint(255, 0.3);
      p->SetScalarOpacity(o);
      p->SetScalarOpacityUnitDistance(0.5);
      p->IndependentComponentsOff();
    };
    d.Components = 4;
    d.ScalarType = VTK_UNSIGNED_CHAR;
    const double lo4[4] = { 0, 0, 0, 0 }, hi4[4] = { 255, 255, 255, 255 };
    d.Rays = Chains(30, 6, -3, 0, 4, lo4, hi4, 29, true);
    add(d);
    SegmentCase e = d;
    e.Name = "dependent, 4 components, double RGBA";
    e.Property = [](vtkVolumeProperty* p) {
      vtkNew<vtkPiecewiseFunction> o;
      o->AddPoint(0, 0.0);
      o->AddPoint(0.4, 0.8);
      o->AddPoint(1, 0.3);
      p->SetScalarOpacity(o);
      p->SetScalarOpacityUnitDistance(0.5);
      p->IndependentComponentsOff();
    };
    e.ScalarType = VTK_DOUBLE;
    e.Rays = Chains(30, 6, -3, 0, 4, zero, one, 31);
    add(e);
  }
  for (int nc = 2; nc <= 4; ++nc)
  {
    SegmentCase c;
    c.Group = layouts;
    c.Name = "independent, " + std::to_string(nc) + " components";
    c.Defined = "bound vs reference";
    c.Property = [nc](vtkVolumeProperty* p) {
      for (int k = 0; k < nc; ++k)
      {
        auto tf = Mixed();
        for (double& x : tf->OX)
        {
          x = std::min(1.0, x + 0.1 * k);
        }
        std::sort(tf->OX.begin(), tf->OX.end());
        tf->OX.erase(std::unique(tf->OX.begin(), tf->OX.end()), tf->OX.end());
        tf->O.resize(tf->OX.size());
        std::rotate(tf->C.begin(), tf->C.begin() + k % 4, tf->C.end());
        tf->Unit = 0.25 * (1 + k);
        tf->Apply(p, k);
        p->SetComponentWeight(k, 1.0 - 0.2 * k);
      }
    };
    c.Components = nc;
    c.Rays = Chains(30, 6, -3, 0, nc, wideLo, wideHi, 37 + nc);
    add(c);
  }

  // The chart's sweeps: equal ends (1->2) and 2:1 (0->1) on Ramp3.
  for (int k = 0; k < 2; ++k)
  {
    SegmentCase c;
    c.Group = "chart";
    c.Name = k == 0 ? "equal ends" : "2:1";
    c.Property = ApplyTF(ramp3);
    c.Analytic = ramp3;
    c.ChartOnly = true;
    for (double x : Decades(1e-12, 1e6, chartPerDecade))
    {
      c.Rays.push_back({ k == 0 ? Seg(x / 0.5, 1.0, 2.0) : Seg(x, 0.0, 1.0) });
    }
    add(c);
  }
  (void)zero;
  (void)one;
  return cases;
}

//------------------------------------------------------------------------------
// Mesh regimes through vtkPiecewiseRayCastImageFilter.
struct Box
{
  double Lo[3], Hi[3];
};

struct MeshCase
{
  std::string Name, Defined;
  vtkSmartPointer<vtkUnstructuredGrid> Data;
  std::function<void(vtkVolumeProperty*)> Property;
  double Lmax = 1.0;
  bool Parallel = true;
  double Position[3], Focal[3], Up[3];
  double Scale = 1.0, Angle = 40.0;
  int Size = 16;
  bool ExpectZero = false;
  int ExpectFilterErrors = 0;
  bool ConstantPieces = false; // point scalars constant or cell scalars: every kernel exact
  std::vector<Box> Boxes;      // constant opacity: alpha = 1 - exp(-Tau * chord)
  double Tau = 0.0;
  vtkSmartPointer<vtkUnstructuredGrid> Twin; // image must be the same
  std::string TwinText;
};

inline vtkSmartPointer<vtkUnstructuredGrid> SceneGrid(int n, bool cells, bool constant)
{
  vtkNew<vtkPiecewiseSceneSource> scene;
  scene->SetResolution(n);
  scene->SetCellScalars(cells);
  scene->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->DeepCopy(scene->GetOutput());
  if (constant)
  {
    vtkNew<vtkDoubleArray> field;
    field->SetName("Field");
    field->SetNumberOfTuples(cells ? grid->GetNumberOfCells() : grid->GetNumberOfPoints());
    field->FillValue(0.5);
    if (cells)
    {
      grid->GetCellData()->SetScalars(field);
    }
    else
    {
      grid->GetPointData()->SetScalars(field);
    }
  }
  return grid;
}

inline void ConstantProperty(vtkVolumeProperty* p)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.8);
  opacity->AddPoint(1.0, 0.8);
  p->SetColor(color);
  p->SetScalarOpacity(opacity);
  p->SetScalarOpacityUnitDistance(1.0);
}

/// A copy of `grid` keeping the cells for which keep(centroid) is true.
inline vtkSmartPointer<vtkUnstructuredGrid> Filtered(
  vtkUnstructuredGrid* grid, const std::function<bool(const double*)>& keep)
{
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->SetPoints(grid->GetPoints());
  out->GetPointData()->ShallowCopy(grid->GetPointData());
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    grid->GetCellPoints(c, npts, ids);
    double m[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < npts; ++k)
    {
      double p[3];
      grid->GetPoint(ids[k], p);
      for (int d = 0; d < 3; ++d)
      {
        m[d] += p[d] / npts;
      }
    }
    if (keep(m))
    {
      out->InsertNextCell(grid->GetCellType(c), npts, ids);
    }
  }
  return out;
}

inline std::vector<MeshCase> MeshCases()
{
  std::vector<MeshCase> cases;
  const double tau = 0.8;
  const Box cube = { { -1, -1, -1 }, { 1, 1, 1 } };
  auto setCamera = [](MeshCase& m, bool parallel, std::array<double, 3> pos,
                     std::array<double, 3> fp, std::array<double, 3> up, double scale) {
    m.Parallel = parallel;
    std::copy(pos.begin(), pos.end(), m.Position);
    std::copy(fp.begin(), fp.end(), m.Focal);
    std::copy(up.begin(), up.end(), m.Up);
    m.Scale = scale;
  };
  {
    // 7 x 7 pixels, scale 0.875: pixel centres at multiples of 0.25 in x and
    // y, half of them on grid lines (edges; vertices where both are).
    MeshCase m;
    m.Name = "rays through vertices and edges (4³ grid, rays along grid lines)";
    m.Defined = "α = 1 − e^(−τ·chord) exactly; bound";
    m.Data = SceneGrid(4, false, true);
    m.Property = ConstantProperty;
    setCamera(m, true, { 0, 0, 5 }, { 0, 0, 0 }, { 0, 1, 0 }, 0.875);
    m.Size = 7;
    m.ConstantPieces = true;
    m.Boxes = { cube };
    m.Tau = tau;
    cases.push_back(m);

    // The same grid as a cell soup: every tetrahedron has its own 4 points.
    MeshCase d = m;
    d.Name = "duplicate points (every cell its own coincident copies), rays along grid lines";
    d.Defined = "= the shared-point mesh; α exact";
    auto soup = vtkSmartPointer<vtkUnstructuredGrid>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkDoubleArray> field;
    field->SetName("Field");
    for (vtkIdType c = 0; c < m.Data->GetNumberOfCells(); ++c)
    {
      vtkIdType npts;
      const vtkIdType* ids;
      m.Data->GetCellPoints(c, npts, ids);
      std::vector<vtkIdType> mine;
      for (vtkIdType k = 0; k < npts; ++k)
      {
        mine.push_back(points->InsertNextPoint(m.Data->GetPoint(ids[k])));
        field->InsertNextValue(0.5);
      }
      soup->InsertNextCell(VTK_TETRA, npts, mine.data());
    }
    soup->SetPoints(points);
    soup->GetPointData()->SetScalars(field);
    d.Data = soup;
    d.Twin = m.Data;
    d.TwinText = "duplicated points change nothing";
    cases.push_back(d);
  }
  {
    MeshCase m;
    m.Name = "camera inside the mesh (eye in a cell, perspective)";
    m.Defined = "from the eye: α exact; bound";
    m.Data = SceneGrid(4, false, true);
    m.Property = ConstantProperty;
    setCamera(m, false, { 0.1, 0.2, 0.05 }, { 1.0, 0.6, 0.3 }, { 0, 0, 1 }, 1.0);
    m.Angle = 70;
    m.Size = 12;
    m.ConstantPieces = true;
    m.Boxes = { cube };
    m.Tau = tau;
    cases.push_back(m);
    MeshCase v = m;
    v.Name = "camera at a mesh vertex (0, 0, 0)";
    setCamera(v, false, { 0, 0, 0 }, { 0.7, -0.4, 0.5 }, { 0, 0, 1 }, 1.0);
    cases.push_back(v);
  }
  {
    MeshCase m;
    m.Name = "non-convex (L-shaped) mesh, rays in, out and in again";
    m.Defined = "α = 1 − e^(−τ·Σ chords); bound";
    m.Data = Filtered(SceneGrid(4, false, true), [](const double* c) { return !(c[0] > 0 && c[1] > 0); });
    m.Property = ConstantProperty;
    setCamera(m, true, { 3, -3, 0.7 }, { 0, 0, 0 }, { 0, 0, 1 }, 1.5);
    m.ConstantPieces = true;
    m.Boxes = { { { -1, -1, -1 }, { 0, 0, 1 } }, { { 0, -1, -1 }, { 1, 0, 1 } },
      { { -1, 0, -1 }, { 0, 1, 1 } } };
    m.Tau = tau;
    cases.push_back(m);
  }
  {
    MeshCase m;
    m.Name = "degenerate (zero-volume) tetrahedra added: coplanar, repeated point, collinear";
    m.Defined = "contribute nothing: = the mesh without them";
    auto base = SceneGrid(2, false, true);
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->DeepCopy(base);
    // Points of the 2^3 grid: index i + 3 j + 9 k at (-1 + i, -1 + j, -1 + k).
    auto id = [](int i, int j, int k) { return vtkIdType(i + 3 * j + 9 * k); };
    const vtkIdType coplanar[4] = { id(0, 0, 1), id(1, 0, 1), id(0, 1, 1), id(1, 1, 1) };
    const vtkIdType repeated[4] = { id(0, 0, 0), id(0, 0, 0), id(2, 1, 1), id(1, 2, 2) };
    const vtkIdType collinear[4] = { id(0, 0, 0), id(1, 1, 1), id(2, 2, 2), id(1, 1, 1) };
    const vtkIdType face[4] = { id(0, 0, 0), id(2, 0, 0), id(0, 2, 0), id(2, 2, 0) };
    for (const vtkIdType* c : { coplanar, repeated, collinear, face })
    {
      grid->InsertNextCell(VTK_TETRA, 4, c);
    }
    m.Data = grid;
    m.Twin = base;
    m.TwinText = "degenerate cells contribute nothing";
    m.Property = ConstantProperty;
    setCamera(m, true, { 2.2, 1.3, 3.1 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.4);
    m.ConstantPieces = true;
    m.Boxes = { cube };
    m.Tau = tau;
    cases.push_back(m);
  }
  {
    MeshCase m;
    m.Name = "inverted (negative orientation) tetrahedra, every other cell";
    m.Defined = "= the consistently oriented mesh";
    auto base = SceneGrid(3, false, false);
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->SetPoints(base->GetPoints());
    grid->GetPointData()->ShallowCopy(base->GetPointData());
    for (vtkIdType c = 0; c < base->GetNumberOfCells(); ++c)
    {
      vtkIdType npts;
      const vtkIdType* ids;
      base->GetCellPoints(c, npts, ids);
      vtkIdType flipped[4] = { ids[1], ids[0], ids[2], ids[3] };
      grid->InsertNextCell(VTK_TETRA, 4, c % 2 ? flipped : ids);
    }
    m.Data = grid;
    m.Twin = base;
    m.TwinText = "orientation does not matter";
    m.Property = [](vtkVolumeProperty* p) { vtkPiecewiseSceneSource::ConfigureProperty(p); };
    setCamera(m, false, { 3.0, 2.0, 4.0 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.0);
    m.Angle = 35;
    cases.push_back(m);
  }
  {
    MeshCase m;
    m.Name = "slivers (flat tetrahedra, heights 1e-3, 1e-6, 1e-9)";
    m.Defined = "bound vs reference";
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkDoubleArray> field;
    field->SetName("Field");
    double x0 = -1.5;
    for (double h : { 1e-3, 1e-6, 1e-9 })
    {
      const double p[4][3] = { { x0, -0.5, 0 }, { x0 + 1, 0.5, 0 }, { x0 + 1, -0.5, h },
        { x0, 0.5, h } };
      vtkIdType ids[4];
      for (int k = 0; k < 4; ++k)
      {
        ids[k] = points->InsertNextPoint(p[k]);
        field->InsertNextValue(0.15 + 0.25 * k);
      }
      grid->InsertNextCell(VTK_TETRA, 4, ids);
      x0 += 1.05;
    }
    grid->SetPoints(points);
    grid->GetPointData()->SetScalars(field);
    m.Data = grid;
    m.Property = [](vtkVolumeProperty* p) {
      Mixed()->Apply(p);
      p->SetScalarOpacityUnitDistance(1e-4);
    };
    setCamera(m, true, { 0.3, -0.4, 3 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.0);
    cases.push_back(m);
    MeshCase g = m;
    g.Name = "sliver of height 1e-3 seen edge-on (rays at 7e-5 rad to its plane)";
    setCamera(g, true, { -1.0, -3.0, 0.0006 }, { -1.0, 0.0, 0.0004 }, { 0, 0, 1 }, 0.001);
    cases.push_back(g);
  }
  {
    MeshCase m;
    m.Name = "empty input (no points, no cells)";
    m.Defined = "all-zero image, no message";
    m.Data = vtkSmartPointer<vtkUnstructuredGrid>::New();
    m.Data->SetPoints(vtkSmartPointer<vtkPoints>::New());
    m.Property = ConstantProperty;
    setCamera(m, true, { 0, 0, 5 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.0);
    m.Size = 8;
    m.ExpectZero = true;
    cases.push_back(m);
    MeshCase n = m;
    n.Name = "no scalars";
    n.Defined = "all-zero image + 1 filter error";
    n.Data = SceneGrid(2, false, true);
    n.Data->GetPointData()->Initialize();
    n.ExpectFilterErrors = 1;
    cases.push_back(n);
  }
  {
    MeshCase m;
    m.Name = "cell scalars only (scene field at the centroids)";
    m.Defined = "constant pieces: every Piecewise kernel within 1e-6";
    m.Data = SceneGrid(3, true, false);
    m.Property = [](vtkVolumeProperty* p) { vtkPiecewiseSceneSource::ConfigureProperty(p); };
    setCamera(m, false, { 3.0, 2.0, 4.0 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.0);
    m.Angle = 35;
    m.ConstantPieces = true;
    cases.push_back(m);
    MeshCase p = m;
    p.Name = "point scalars (scene field, default transfer functions)";
    p.Defined = "bound vs reference";
    p.Data = SceneGrid(3, false, false);
    p.ConstantPieces = false;
    cases.push_back(p);
  }
  return cases;
}

/// The ray of pixel (i, j), as vtkPiecewiseRayCastImageFilter defines it.
inline void PixelRay(const MeshCase& m, int i, int j, double o[3], double d[3])
{
  auto sub = [](const double* a, const double* b, double* r) {
    for (int c = 0; c < 3; ++c)
    {
      r[c] = a[c] - b[c];
    }
  };
  auto cross = [](const double* a, const double* b, double* r) {
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
  };
  auto normalize = [](double* a) {
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (int c = 0; c < 3; ++c)
    {
      a[c] /= n;
    }
  };
  double dop[3], right[3], up2[3];
  sub(m.Focal, m.Position, dop);
  normalize(dop);
  // VTK orthogonalises the view up against the direction of projection.
  cross(dop, m.Up, right);
  normalize(right);
  cross(right, dop, up2);
  const double xn = 2.0 * (i + 0.5) / m.Size - 1.0, yn = 2.0 * (j + 0.5) / m.Size - 1.0;
  if (m.Parallel)
  {
    for (int c = 0; c < 3; ++c)
    {
      o[c] = m.Position[c] + xn * m.Scale * right[c] + yn * m.Scale * up2[c];
      d[c] = dop[c];
    }
  }
  else
  {
    const double t = std::tan(m.Angle * M_PI / 360.0);
    for (int c = 0; c < 3; ++c)
    {
      o[c] = m.Position[c];
      d[c] = dop[c] + t * (xn * right[c] + yn * up2[c]);
    }
    normalize(d);
  }
}

inline double Chord(const double o[3], const double d[3], const Box& b)
{
  double t0 = 0.0, t1 = 1e300;
  for (int c = 0; c < 3; ++c)
  {
    if (d[c] == 0.0)
    {
      if (o[c] < b.Lo[c] || o[c] > b.Hi[c])
      {
        return 0.0;
      }
      continue;
    }
    double a = (b.Lo[c] - o[c]) / d[c], e = (b.Hi[c] - o[c]) / d[c];
    if (a > e)
    {
      std::swap(a, e);
    }
    t0 = std::max(t0, a);
    t1 = std::min(t1, e);
  }
  return std::max(0.0, t1 - t0);
}

inline void RenderMeshBody(const MeshCase& m, vtkUnstructuredGrid* data, const Integrator& info,
  const Emit& emit, vtkStringOutputWindow* stray)
{
  vtkNew<vtkVolumeProperty> property;
  m.Property(property);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(m.Position);
  camera->SetFocalPoint(m.Focal);
  camera->SetViewUp(m.Up);
  camera->SetParallelProjection(m.Parallel);
  camera->SetParallelScale(m.Scale);
  camera->SetViewAngle(m.Angle);
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetInputData(data);
  filter->SetCamera(camera);
  filter->SetVolumeProperty(property);
  filter->SetImageSize(m.Size, m.Size);
  vtkNew<MessageCounter> errors, warnings, filterErrors;
  auto integrator = info.Make(vtkPiecewiseRayIntegrator::EXTINCTION);
  integrator->AddObserver(vtkCommand::ErrorEvent, errors);
  integrator->AddObserver(vtkCommand::WarningEvent, warnings);
  filter->AddObserver(vtkCommand::ErrorEvent, filterErrors);
  filter->AddObserver(vtkCommand::WarningEvent, filterErrors);
  if (info.Vtk)
  {
    vtkNew<vtkAtlasMappedIntegrator> mapped;
    mapped->Inner = integrator;
    mapped->Mapper->SetInputData(data);
    filter->SetRayIntegrator(mapped);
  }
  else
  {
    filter->SetRayIntegrator(integrator);
  }
  emit(MakeRecord(1, -1, nullptr, errors, warnings, stray, filterErrors));
  filter->Update();
  vtkFloatArray* rgba =
    vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("RGBA"));
  const int n = m.Size * m.Size;
  for (int p = 0; p < n; ++p)
  {
    float px[4] = { 0, 0, 0, 0 };
    if (rgba && rgba->GetNumberOfTuples() == n && rgba->GetNumberOfComponents() == 4)
    {
      rgba->GetTypedTuple(p, px);
    }
    emit(MakeRecord(2, p, px, errors, warnings, stray, filterErrors));
  }
}

/// Runs a body that emits one record per pixel of the case's image in a child.
inline Outcome RunPixels(const MeshCase& m,
  const std::function<void(const Emit&, vtkStringOutputWindow*)>& body, int timeout)
{
  Outcome o;
  const int n = m.Size * m.Size;
  o.Colors.assign(n, { 0, 0, 0, 0 });
  o.Status.assign(n, -1);
  std::vector<Record> records;
  const int sig = RunInChild(
    [&](const Emit& emit) {
      body(emit, vtkStringOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance()));
    },
    records, timeout);
  bool initialized = false;
  Collect(records, o, initialized);
  if (sig)
  {
    o.CrashSignal = sig;
    o.CrashCount = n;
    for (int p = 0; p < n; ++p)
    {
      o.Status[p] = o.Status[p] != 0 ? sig : 0;
    }
  }
  return o;
}

inline Outcome RunMesh(const MeshCase& m, vtkUnstructuredGrid* data, const Integrator& info,
  int timeout)
{
  return RunPixels(m,
    [&](const Emit& emit, vtkStringOutputWindow* stray) {
      RenderMeshBody(m, data, info, emit, stray);
    },
    timeout);
}

/// alpha = 1 - exp(-Tau * chord) of pixel p's ray through the case's boxes.
inline double AnalyticAlpha(const MeshCase& m, int p, double& chord)
{
  double o3[3], d3[3];
  PixelRay(m, p % m.Size, p / m.Size, o3, d3);
  chord = 0.0;
  for (const Box& b : m.Boxes)
  {
    chord += Chord(o3, d3, b);
  }
  return -std::expm1(-m.Tau * chord);
}

/// Pixels that broke one expectation: how many, and the first.
struct Tally
{
  int Count = 0;
  std::string First;
  void Add(const std::string& what)
  {
    if (!this->Count++)
    {
      this->First = what;
    }
  }
  void Report(std::vector<std::string>& fail, const std::string& where, const std::string& what) const
  {
    if (this->Count)
    {
      fail.push_back(where + ": " + std::to_string(this->Count) + " " + what +
        (this->First.empty() ? "" : "; first " + this->First));
    }
  }
};

inline std::string PixelName(const MeshCase& m, int p)
{
  return "pixel (" + std::to_string(p % m.Size) + ", " + std::to_string(p / m.Size) + ")";
}

/// The failures every asserted outcome is checked for: a crash (unless
/// excused), insane pixels, printed messages (unless excused) and the
/// integrator's errors and warnings (warnings unless excused).
inline void CommonFailures(const std::string& where, const Outcome& o, const Flags& f,
  bool crashExcused, bool printExcused, bool warningExcused, std::vector<std::string>& fail)
{
  if (o.CrashSignal && !crashExcused)
  {
    fail.push_back(where + ": crash " + SignalName(o.CrashSignal));
  }
  if (f.Any())
  {
    fail.push_back(where + ": non-finite, negative or alpha > 1 pixels");
  }
  if (o.Stray && !printExcused)
  {
    fail.push_back(where + ": a message was printed: " + o.FirstMessage);
  }
  if (o.Errors || (o.Warnings && !warningExcused))
  {
    fail.push_back(where + ": integrator reported " + std::to_string(o.Errors) + " errors, " +
      std::to_string(o.Warnings) + " warnings (" + o.FirstMessage + ")");
  }
}

inline Cell EvaluateMesh(const MeshCase& m, const Integrator& info, const Outcome& o,
  const Outcome& ref, const Outcome* twin)
{
  Cell cell;
  Flags f;
  double worst = 0.0;
  int compared = 0;
  bool allZero = true, refZero = true;
  const int n = m.Size * m.Size;
  Tally outside, twinDiff, analyticBad;
  for (int p = 0; p < n; ++p)
  {
    if (o.Status[p] != 0)
    {
      continue;
    }
    refZero = refZero && IsZero(ref.Colors[p]);
    const auto& x = o.Colors[p];
    Inspect(x, f);
    allZero = allZero && IsZero(x);
    if (ref.Status[p] == 0)
    {
      const RayError e = Relative(x, ref.Colors[p]);
      const double v = std::max(e.Alpha, e.Color);
      worst = std::isnan(v) || std::isnan(worst) ? NAN : std::max(worst, v);
      ++compared;
    }
    if (info.Vtk)
    {
      continue;
    }
    if (m.ExpectZero && !IsZero(x))
    {
      outside.Add(PixelName(m, p) + " is not transparent");
    }
    const BoundKind kind =
      (info.Bound == HOMOGENEOUS && m.ConstantPieces) ? EXACT : info.Bound;
    const std::string why = CheckBound(kind, x, ref.Colors[p], nullptr, ref.Colors[p][3], m.Lmax,
      m.ConstantPieces);
    if (!why.empty())
    {
      outside.Add(PixelName(m, p) + ": " + why);
    }
    if (twin && twin->Status[p] == 0 && !Close(x, twin->Colors[p], 1e-6))
    {
      twinDiff.Add(PixelName(m, p));
    }
    if (!m.Boxes.empty())
    {
      double chord;
      const double expected = AnalyticAlpha(m, p, chord);
      const double tol = info.Bound == ADAPTIVE ? 1.0 / 1024 : 1e-5 * expected + 1e-7;
      if (!(std::abs(double(x[3]) - expected) <= tol))
      {
        std::ostringstream os;
        os << PixelName(m, p) << ": alpha " << x[3] << ", expected " << expected << " (chord "
           << chord << ")";
        analyticBad.Add(os.str());
      }
    }
  }
  cell.MaxError = worst;
  cell.Text = Describe(o, f, worst, compared, allZero, refZero, true, n);
  if (info.Bound == TRUTH && cell.Text.compare(0, 1, "0") == 0)
  {
    cell.Text = "truth" + cell.Text.substr(1);
  }
  if (info.Vtk)
  {
    return cell;
  }
  const std::string where = "mesh / " + m.Name + " / " + info.Name;
  std::vector<std::string>& fail = cell.Failures;
  CommonFailures(where, o, f, false, false, false, fail);
  if (o.FilterErrors != m.ExpectFilterErrors)
  {
    fail.push_back(where + ": " + std::to_string(o.FilterErrors) + " filter errors, expected " +
      std::to_string(m.ExpectFilterErrors));
  }
  outside.Report(fail, where, "pixels outside the bound or not zero");
  twinDiff.Report(fail, where, "pixels differ from the defined answer (" + m.TwinText + ")");
  analyticBad.Report(fail, where, "pixels with alpha off the analytic chord");
  if (!fail.empty())
  {
    cell.Text = "**FAIL** " + cell.Text;
  }
  return cell;
}

//------------------------------------------------------------------------------
// The mesh regimes through VTK's mappers: vtkUnstructuredGridVolumeRayCastMapper
// with vtkPiecewiseRayCastFunction or VTK's Bunyk function, and
// vtkUnstructuredGridVolumeZSweepMapper. Each child process opens its own
// (off-screen) render window; the mapper's own image is read, not the window,
// so no texture filtering or blending stands between the rays and the pixels.

/// Pixel (i, j) of a mapper's RGBA image (row 0 at the bottom, rows of
/// memory[0] pixels, `inUse` of them valid), scaled to [0, 1].
template <typename T>
bool MapperPixel(const T* image, const int inUse[2], const int memory[2], int i, int j,
  float scale, float rgba[4])
{
  if (!image || i >= inUse[0] || j >= inUse[1])
  {
    return false;
  }
  const T* p = image + 4 * (j * memory[0] + i);
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = p[c] * scale;
  }
  return true;
}

/// The ray-cast mapper with its 8-bit image exposed.
class vtkAtlasRayCastMapper : public vtkUnstructuredGridVolumeRayCastMapper
{
public:
  static vtkAtlasRayCastMapper* New()
  {
    auto* o = new vtkAtlasRayCastMapper;
    o->InitializeObjectBase();
    return o;
  }
  vtkTypeMacro(vtkAtlasRayCastMapper, vtkUnstructuredGridVolumeRayCastMapper);
  /// RGBA of pixel (i, j), row 0 at the bottom, in [0, 1] (premultiplied).
  bool Pixel(int i, int j, float rgba[4]) const
  {
    return MapperPixel(
      this->Image, this->ImageInUseSize, this->ImageMemorySize, i, j, 1.0f / 255.0f, rgba);
  }
};

/// ZSweep with its float image exposed (it composites in float, then rounds).
class vtkAtlasZSweepMapper : public vtkUnstructuredGridVolumeZSweepMapper
{
public:
  static vtkAtlasZSweepMapper* New()
  {
    auto* o = new vtkAtlasZSweepMapper;
    o->InitializeObjectBase();
    return o;
  }
  vtkTypeMacro(vtkAtlasZSweepMapper, vtkUnstructuredGridVolumeZSweepMapper);
  bool Pixel(int i, int j, float rgba[4]) const
  {
    return MapperPixel(
      this->RealRGBAImage, this->ImageInUseSize, this->ImageMemorySize, i, j, 1.0f, rgba);
  }
};

enum FrontEndKind
{
  RAY_CAST_PIECEWISE, // vtkUnstructuredGridVolumeRayCastMapper + vtkPiecewiseRayCastFunction
  RAY_CAST_BUNYK,     // vtkUnstructuredGridVolumeRayCastMapper + its default Bunyk function
  ZSWEEP              // vtkUnstructuredGridVolumeZSweepMapper
};

/// A column of the mapper table: a front end and an integrator.
struct FrontEnd
{
  std::string Name;
  FrontEndKind Kind;
  bool VtkIntegrator; // VTK's linear integrator (reported) or Piecewise's (asserted)
};

/// Piecewise's exact linear integrator in each front end (any difference to
/// the reference is the front end's), and VTK's linear integrator in VTK's
/// two front ends for comparison.
inline std::vector<FrontEnd> FrontEnds()
{
  return {
    { "ray cast + Piecewise function, Linear", RAY_CAST_PIECEWISE, false },
    { "ray cast (Bunyk), Linear", RAY_CAST_BUNYK, false },
    { "ZSweep, Linear", ZSWEEP, false },
    { "ray cast (Bunyk), VTK Linear", RAY_CAST_BUNYK, true },
    { "ZSweep, VTK Linear", ZSWEEP, true },
  };
}

/// The mapper's camera for a mesh case, such that its rays are the filter's
/// (which casts pixel i of a W-pixel image at normalised viewport coordinate
/// (i + 0.5) / W). vtkPiecewiseRayCastFunction casts where the ray-cast
/// mapper displays texel i, i / (W - 1) (the first and last rays on the
/// viewport's edges), and ZSweep rasterises at the same places: a view narrowed
/// by (W - 1) / W. VTK's Bunyk function casts at i / W, half a pixel from
/// where the texel is displayed: the window centre moves by half a pixel
/// (1 / W in normalised device coordinates). Both were measured: on the 4³
/// grid with rays along grid lines any other choice moves a column of pixels
/// off the cube's faces.
inline void MapperCamera(const MeshCase& m, FrontEndKind kind, vtkCamera* camera)
{
  const double k = kind == RAY_CAST_BUNYK ? 1.0 : (m.Size - 1.0) / m.Size;
  camera->SetPosition(m.Position);
  camera->SetFocalPoint(m.Focal);
  camera->SetViewUp(m.Up);
  camera->SetParallelProjection(m.Parallel);
  camera->SetParallelScale(m.Scale * k);
  camera->SetViewAngle(360.0 / M_PI * std::atan(k * std::tan(m.Angle * M_PI / 360.0)));
  if (kind == RAY_CAST_BUNYK)
  {
    camera->SetWindowCenter(1.0 / m.Size, 1.0 / m.Size);
  }
  // Rays start at the near plane: 1e-6 of the distance misses at most that
  // much of the path when the eye is inside the mesh.
  const double d = camera->GetDistance();
  camera->SetClippingRange(1e-6 * d, 1e3 * d);
}

inline void RenderMapperBody(const MeshCase& m, vtkUnstructuredGrid* data, const FrontEnd& fe,
  const Emit& emit, vtkStringOutputWindow* stray)
{
  vtkNew<vtkVolumeProperty> property;
  m.Property(property);
  vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> integrator;
  if (fe.VtkIntegrator)
  {
    integrator = vtkSmartPointer<vtkUnstructuredGridLinearRayIntegrator>::New();
  }
  else
  {
    integrator = MakePiecewise<vtkPiecewiseLinearIntegrator>(vtkPiecewiseRayIntegrator::EXTINCTION);
  }
  vtkNew<MessageCounter> errors, warnings, mapperErrors;
  integrator->AddObserver(vtkCommand::ErrorEvent, errors);
  integrator->AddObserver(vtkCommand::WarningEvent, warnings);

  vtkNew<vtkAtlasRayCastMapper> rayCast;
  vtkNew<vtkAtlasZSweepMapper> zsweep;
  vtkUnstructuredGridVolumeMapper* mapper = nullptr;
  if (fe.Kind == ZSWEEP)
  {
    zsweep->SetRayIntegrator(integrator);
    zsweep->SetAutoAdjustSampleDistances(0);
    zsweep->SetImageSampleDistance(1.0f);
    mapper = zsweep;
  }
  else
  {
    if (fe.Kind == RAY_CAST_PIECEWISE)
    {
      vtkNew<vtkPiecewiseRayCastFunction> function;
      rayCast->SetRayCastFunction(function);
    }
    rayCast->SetRayIntegrator(integrator);
    rayCast->SetAutoAdjustSampleDistances(0);
    rayCast->SetImageSampleDistance(1.0f);
    rayCast->SetNumberOfThreads(1);
    mapper = rayCast;
  }
  mapper->SetInputData(data);
  mapper->AddObserver(vtkCommand::ErrorEvent, mapperErrors);
  mapper->AddObserver(vtkCommand::WarningEvent, mapperErrors);

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->AddVolume(volume);
  MapperCamera(m, fe.Kind, renderer->GetActiveCamera());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(m.Size, m.Size);
  window->AddRenderer(renderer);
  emit(MakeRecord(1, -1, nullptr, errors, warnings, stray, mapperErrors));
  window->Render();
  for (int p = 0; p < m.Size * m.Size; ++p)
  {
    float px[4] = { 0, 0, 0, 0 };
    const int i = p % m.Size, j = p / m.Size;
    if (!(fe.Kind == ZSWEEP ? zsweep->Pixel(i, j, px) : rayCast->Pixel(i, j, px)))
    {
      std::fill(px, px + 4, 0.0f); // nothing rendered (e.g. no scalars)
    }
    emit(MakeRecord(2, p, px, errors, warnings, stray, mapperErrors));
  }
}

inline Outcome RunMapper(const MeshCase& m, vtkUnstructuredGrid* data, const FrontEnd& fe,
  int timeout)
{
  return RunPixels(m,
    [&](const Emit& emit, vtkStringOutputWindow* stray) {
      RenderMapperBody(m, data, fe, emit, stray);
    },
    timeout);
}

/// Largest absolute difference over the channels, in 1/255.
inline double Absolute255(const std::array<float, 4>& a, const std::array<float, 4>& b)
{
  double d = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    const double e = std::abs(double(a[c]) - double(b[c]));
    d = std::isnan(e) || std::isnan(d) ? NAN : std::max(d, e);
  }
  return 255.0 * d;
}

/// One cell of the mapper table. Asserted for the Piecewise integrator in
/// every front end: no error from the integrator, finite non-negative pixels
/// with alpha in [0, 1], a transparent image where the answer is
/// transparent, and mapper errors exactly where VTK's mapper refuses the
/// input (no scalars, no cells). With the Piecewise front end besides: no
/// crash, no warning, no printed message, every pixel within 1/255 (the
/// 8-bit image's rounding) of the reference and of the analytic chord, and
/// the twin mesh's image identical. In VTK's front ends (their traversal is
/// theirs) the integrator may warn only of the NaN scalars the front end hands
/// it (the defined answer: those segments are transparent), their printed
/// messages and errors are reported, and a crash counts against Piecewise
/// only when the same front end survives the case with VTK's integrator
/// (withVtkIntegrator). VTK's integrator is only reported.
inline Cell EvaluateMapper(const MeshCase& m, const FrontEnd& fe, const Outcome& o,
  const Outcome& ref, const Outcome* twin, const Outcome* withVtkIntegrator)
{
  Cell cell;
  Flags f;
  double worst = 0.0, sum = 0.0;
  int compared = 0;
  Tally beyond, analyticBad, twinDiff, notZero;
  bool allZero = true, refZero = true;
  const int n = m.Size * m.Size;
  const bool exact = fe.Kind == RAY_CAST_PIECEWISE && !fe.VtkIntegrator;
  const double bound = 1.0 + 1e-3; // in 1/255: the rounding to 8 bits, with float slack
  for (int p = 0; p < n; ++p)
  {
    if (o.Status[p] != 0)
    {
      continue;
    }
    const auto& x = o.Colors[p];
    Inspect(x, f);
    allZero = allZero && IsZero(x);
    refZero = refZero && IsZero(ref.Colors[p]);
    if (m.ExpectZero && !IsZero(x))
    {
      notZero.Add(PixelName(m, p));
    }
    if (ref.Status[p] != 0)
    {
      continue;
    }
    const double e = Absolute255(x, ref.Colors[p]);
    worst = std::isnan(e) || std::isnan(worst) ? NAN : std::max(worst, e);
    sum += e;
    ++compared;
    if (!exact)
    {
      continue;
    }
    if (!(e <= bound))
    {
      beyond.Add(PixelName(m, p) + ": " + std::to_string(e) + "/255 from the reference");
    }
    if (twin && twin->Status[p] == 0 && Absolute255(x, twin->Colors[p]) != 0.0)
    {
      twinDiff.Add(PixelName(m, p));
    }
    if (!m.Boxes.empty())
    {
      double chord;
      const double expected = AnalyticAlpha(m, p, chord);
      if (!(255.0 * std::abs(double(x[3]) - expected) <= bound))
      {
        std::ostringstream os;
        os << PixelName(m, p) << ": alpha " << x[3] << ", expected " << expected << " (chord "
           << chord << ")";
        analyticBad.Add(os.str());
      }
    }
  }
  cell.MaxError = worst;
  {
    Outcome shown = o;
    shown.FilterErrors = 0; // the mapper's errors are named below
    std::string text = Describe(shown, f, 0.0, 0, allZero, refZero, true, n);
    if (!(allZero && n > 0) && compared > 0)
    {
      std::ostringstream os;
      os << std::setprecision(2) << "max " << worst << ", mean " << sum / compared << " (/255)";
      text = (text == "-" || text.empty()) ? os.str() : os.str() + ", " + text;
    }
    if (o.FilterErrors)
    {
      text += " + " + std::to_string(o.FilterErrors) + " mapper error" +
        (o.FilterErrors == 1 ? "" : "s");
    }
    cell.Text = text;
  }
  if (fe.VtkIntegrator)
  {
    return cell;
  }
  const std::string where = "mapper / " + m.Name + " / " + fe.Name;
  std::vector<std::string>& fail = cell.Failures;
  const bool vtkFrontEnd = fe.Kind != RAY_CAST_PIECEWISE;
  const bool survivesWithVtk = withVtkIntegrator && !withVtkIntegrator->CrashSignal;
  const bool nanWarning = o.Errors == 0 && o.FirstMessage.find("NaN scalars") != std::string::npos;
  CommonFailures(where, o, f, vtkFrontEnd && !survivesWithVtk, vtkFrontEnd,
    vtkFrontEnd && nanWarning, fail);
  const bool refused = m.ExpectFilterErrors > 0 || m.Data->GetNumberOfCells() == 0;
  if ((o.FilterErrors > 0) != refused && !(vtkFrontEnd && o.CrashSignal))
  {
    fail.push_back(where + ": " + std::to_string(o.FilterErrors) + " mapper errors, expected " +
      (refused ? "VTK's refusal" : "none"));
  }
  if (refused && !allZero)
  {
    notZero.Add("");
  }
  notZero.Report(fail, where, "pixels not transparent");
  beyond.Report(fail, where, "pixels beyond 1/255 of the reference");
  twinDiff.Report(fail, where, "pixels differ from the defined answer (" + m.TwinText + ")");
  analyticBad.Report(fail, where, "pixels with alpha off the analytic chord by more than 1/255");
  if (!fail.empty())
  {
    cell.Text = "**FAIL** " + cell.Text;
  }
  return cell;
}

//------------------------------------------------------------------------------
// The whole sweep.
struct Options
{
  int ChartPointsPerDecade = 4;
  int TimeoutSeconds = 120;
  std::ostream* Progress = nullptr; // one line per regime
  bool Mappers = true;              // the mesh regimes through VTK's mappers (need a display)
};

struct Row
{
  std::string Group, Name, Defined;
  std::vector<std::string> Cells;
};

struct Series
{
  std::string Name;
  bool Vtk = false;
  std::vector<double> X, AlphaError, ColorError;
  std::vector<int> Failed; // 1: NaN/inf output, 2: crash
};

struct Atlas
{
  std::vector<Integrator> Columns;
  std::vector<Row> Rows;
  std::vector<std::string> Failures;
  std::vector<std::string> Messages; // distinct messages seen (integrator: text)
  std::vector<Series> Chart[2];      // [0] equal ends, [1] 2:1
  std::vector<FrontEnd> MapperColumns;
  std::vector<Row> MapperRows; // the mesh regimes through VTK's mappers
  std::string MapperNote;      // why the mapper regimes did not run, if they did not
  double Seconds = 0.0;
};

inline void NoteMessage(Atlas& atlas, const std::string& who, const std::string& message)
{
  if (message.empty())
  {
    return;
  }
  const std::string line = who + ": " + message;
  if (std::find(atlas.Messages.begin(), atlas.Messages.end(), line) == atlas.Messages.end())
  {
    atlas.Messages.push_back(line);
  }
}

inline Atlas Run(const Options& options)
{
  const auto t0 = std::chrono::steady_clock::now();
  Atlas atlas;
  atlas.Columns = Integrators();
  const size_t ni = atlas.Columns.size();
  size_t refIndex = 0;
  for (size_t k = 0; k < ni; ++k)
  {
    if (atlas.Columns[k].Bound == TRUTH)
    {
      refIndex = k;
    }
  }
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  for (const SegmentCase& c : SegmentCases(options.ChartPointsPerDecade))
  {
    std::vector<Outcome> outcomes(ni);
    outcomes[refIndex] = RunSegmentCase(c, atlas.Columns[refIndex], options.TimeoutSeconds);
    for (size_t k = 0; k < ni; ++k)
    {
      if (k != refIndex)
      {
        outcomes[k] = RunSegmentCase(c, atlas.Columns[k], options.TimeoutSeconds);
      }
    }
    Row row{ c.Group, c.Name, c.Defined, {} };
    for (size_t k = 0; k < ni; ++k)
    {
      Cell cell = Evaluate(c, atlas.Columns[k], outcomes[k], outcomes[refIndex]);
      row.Cells.push_back(cell.Text);
      atlas.Failures.insert(atlas.Failures.end(), cell.Failures.begin(), cell.Failures.end());
      NoteMessage(atlas, atlas.Columns[k].Name, outcomes[k].FirstMessage);
    }
    if (c.ChartOnly)
    {
      const int which = c.Name == "equal ends" ? 0 : 1;
      for (size_t k = 0; k < ni; ++k)
      {
        if (k == refIndex)
        {
          continue;
        }
        Series s;
        s.Name = atlas.Columns[k].Name;
        s.Vtk = atlas.Columns[k].Vtk;
        for (size_t r = 0; r < c.Rays.size(); ++r)
        {
          const Segment& g = c.Rays[r][0];
          s.X.push_back(g.Length * (which == 0 ? 0.5 : 1.0)); // tau_f * l
          const auto& x = outcomes[k].Colors[r];
          const RayError e = Relative(x, outcomes[refIndex].Colors[r]);
          int failed = outcomes[k].Status[r] != 0 ? 2 : 0;
          for (float v : x)
          {
            failed = failed ? failed : (std::isfinite(v) ? 0 : 1);
          }
          s.Failed.push_back(failed);
          s.AlphaError.push_back(e.Alpha);
          s.ColorError.push_back(e.Color);
        }
        atlas.Chart[which].push_back(s);
      }
    }
    else
    {
      atlas.Rows.push_back(row);
    }
    if (options.Progress)
    {
      *options.Progress << "[" << std::fixed << std::setprecision(1) << elapsed() << " s] "
                        << c.Group << " / " << c.Name << "\n"
                        << std::flush;
    }
  }

  // The mappers need a display (xvfb-run in the tests).
  const char* display = std::getenv("DISPLAY");
  const bool mappers = options.Mappers && display && *display;
  if (mappers)
  {
    atlas.MapperColumns = FrontEnds();
  }
  else
  {
    atlas.MapperNote = options.Mappers
      ? "not run: no X display (DISPLAY is unset; run under xvfb-run)"
      : "not run: disabled";
  }
  for (const MeshCase& m : MeshCases())
  {
    std::vector<Outcome> outcomes(ni), twins(ni);
    outcomes[refIndex] = RunMesh(m, m.Data, atlas.Columns[refIndex], options.TimeoutSeconds);
    Row row{ "Meshes (vtkPiecewiseRayCastImageFilter)", m.Name, m.Defined, {} };
    for (size_t k = 0; k < ni; ++k)
    {
      if (k != refIndex)
      {
        outcomes[k] = RunMesh(m, m.Data, atlas.Columns[k], options.TimeoutSeconds);
      }
      if (m.Twin && !atlas.Columns[k].Vtk)
      {
        twins[k] = RunMesh(m, m.Twin, atlas.Columns[k], options.TimeoutSeconds);
      }
    }
    for (size_t k = 0; k < ni; ++k)
    {
      Cell cell = EvaluateMesh(m, atlas.Columns[k], outcomes[k], outcomes[refIndex],
        m.Twin && !atlas.Columns[k].Vtk ? &twins[k] : nullptr);
      row.Cells.push_back(cell.Text);
      atlas.Failures.insert(atlas.Failures.end(), cell.Failures.begin(), cell.Failures.end());
      NoteMessage(atlas, atlas.Columns[k].Name, outcomes[k].FirstMessage);
    }
    atlas.Rows.push_back(row);

    // The same case through the mappers, against the filter's reference.
    // A 16-pixel render takes well under a second: a longer one is a hang.
    Row mapperRow{ "Meshes (VTK's mappers)", m.Name, m.Defined, {} };
    const int mapperTimeout = std::min(options.TimeoutSeconds, 10);
    const size_t nf = atlas.MapperColumns.size();
    std::vector<Outcome> runs(nf);
    for (size_t k = 0; k < nf; ++k)
    {
      runs[k] = RunMapper(m, m.Data, atlas.MapperColumns[k], mapperTimeout);
    }
    for (size_t k = 0; k < nf; ++k)
    {
      const FrontEnd& fe = atlas.MapperColumns[k];
      Outcome twin;
      const bool withTwin = m.Twin && fe.Kind == RAY_CAST_PIECEWISE && !fe.VtkIntegrator;
      if (withTwin)
      {
        twin = RunMapper(m, m.Twin, fe, mapperTimeout);
      }
      const Outcome* withVtk = nullptr;
      for (size_t v = 0; v < nf; ++v)
      {
        const FrontEnd& other = atlas.MapperColumns[v];
        withVtk = other.Kind == fe.Kind && other.VtkIntegrator ? &runs[v] : withVtk;
      }
      Cell cell = EvaluateMapper(m, fe, runs[k], outcomes[refIndex], withTwin ? &twin : nullptr,
        fe.VtkIntegrator ? nullptr : withVtk);
      mapperRow.Cells.push_back(cell.Text);
      atlas.Failures.insert(atlas.Failures.end(), cell.Failures.begin(), cell.Failures.end());
      NoteMessage(atlas, fe.Name, runs[k].FirstMessage);
    }
    if (mappers)
    {
      atlas.MapperRows.push_back(mapperRow);
    }
    if (options.Progress)
    {
      *options.Progress << "[" << std::fixed << std::setprecision(1) << elapsed() << " s] mesh / "
                        << m.Name << "\n"
                        << std::flush;
    }
  }
  atlas.Seconds = elapsed();
  return atlas;
}

/// Text without the patterns ctest treats as failures ("ERROR: ", "ERR|").
inline std::string Printable(std::string s)
{
  for (const char* bad : { "ERROR", "ERR|" })
  {
    for (size_t p = s.find(bad); p != std::string::npos; p = s.find(bad, p + 1))
    {
      s[p + 1] = 'r';
      s[p + 2] = 'r';
    }
  }
  return s;
}
} // namespace PiecewiseAtlas

#endif
