#include "vtkPiecewiseRayIntegrator.h"

#include "vtkPiecewiseMessages.h"
#include "vtkPiecewiseRayIntegratorImpl.h"
#include "vtkAbstractVolumeMapper.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseHomogeneousIntegrator.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewisePartialPreIntegrator.h"
#include "vtkPiecewisePreIntegrator.h"
#include "vtkPiecewiseQuadratureIntegrator.h"
#include "vtkPiecewiseReferenceIntegrator.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <string>

//------------------------------------------------------------------------------
vtkPiecewiseRayIntegrator::vtkPiecewiseRayIntegrator()
  : OpacityModel(EXTINCTION)
  , TransferFunctionTolerance(1e-6)
  , Valid(false)
  , DataLayout(SINGLE)
  , NumberOfComponents(0)
  , ComponentWeights{ 1.0, 1.0, 1.0, 1.0 }
  , ColorScale(1.0)
  , NaNWarned(false)
  , ModelKey(0)
  , ModelScalarType(-1)
  , ModelComponents(-1)
{
}

//------------------------------------------------------------------------------
vtkPiecewiseRayIntegrator::~vtkPiecewiseRayIntegrator() = default;

//------------------------------------------------------------------------------
namespace
{
struct Named
{
  const char* Name;
  const char* Label; // as user interfaces (ParaView's property) show it
  vtkPiecewiseRayIntegrator* (*Make)();
  const char* Bound; // at the defaults; Documentation/integrators.md derives them
};
template <typename T>
vtkPiecewiseRayIntegrator* Make()
{
  return T::New();
}
// The one list of the Piecewise integrators: tests, the fuzzer, the tools,
// the atlas, Python and ParaView's property all read it.
const Named Integrators[] = {
  { "Adaptive", "Adaptive", Make<vtkPiecewiseAdaptiveIntegrator>,
    "every pixel within Tolerance (default 1/1024)" },
  { "Homogeneous", "Homogeneous", Make<vtkPiecewiseHomogeneousIntegrator>,
    "(t/12)*alpha*|L_b - L_f| per piece (t: optical depth)" },
  { "Linear", "Linear", Make<vtkPiecewiseLinearIntegrator>, "relative 1e-12 per piece" },
  { "PartialPre", "Partial pre-integration", Make<vtkPiecewisePartialPreIntegrator>,
    "1.7e-4 * alpha*|L_b - L_f| per piece (Psi table, 512 x 128)" },
  { "Pre", "Pre-integration", Make<vtkPiecewisePreIntegrator>,
    "second order in the table's scalar spacing (measured, GetTableError); "
    "every pixel within TableTolerance when set" },
  { "Quadrature", "Quadrature", Make<vtkPiecewiseQuadratureIntegrator>,
    "O(l^2/N^2) where the transfer function is smooth, O(1/N) per node crossed" },
  { "Reference", "Reference", Make<vtkPiecewiseReferenceIntegrator>,
    "relative Tolerance per weight (default 1e-12)" },
};
} // namespace

vtkPiecewiseRayIntegrator* vtkPiecewiseRayIntegrator::NewByName(const char* name)
{
  const std::string n = name ? name : "";
  for (const Named& i : Integrators)
  {
    if (n == i.Name || n == i.Label || n == std::string("vtkPiecewise") + i.Name + "Integrator")
    {
      return i.Make();
    }
  }
  return nullptr;
}

int vtkPiecewiseRayIntegrator::GetNumberOfIntegratorNames()
{
  return static_cast<int>(sizeof(Integrators) / sizeof(Integrators[0]));
}

const char* vtkPiecewiseRayIntegrator::GetIntegratorName(int i)
{
  return i >= 0 && i < GetNumberOfIntegratorNames() ? Integrators[i].Name : nullptr;
}

const char* vtkPiecewiseRayIntegrator::GetIntegratorLabel(int i)
{
  return i >= 0 && i < GetNumberOfIntegratorNames() ? Integrators[i].Label : nullptr;
}

const char* vtkPiecewiseRayIntegrator::GetIntegratorBound(int i)
{
  return i >= 0 && i < GetNumberOfIntegratorNames() ? Integrators[i].Bound : nullptr;
}

//------------------------------------------------------------------------------
const vtkPiecewiseTransferFunction* vtkPiecewiseRayIntegrator::GetTransferFunctionModel(int c) const
{
  return (c >= 0 && c < static_cast<int>(this->Functions.size())) ? &this->Functions[c] : nullptr;
}

//------------------------------------------------------------------------------
void vtkPiecewiseRayIntegrator::Describe(vtkPiecewiseIntegratorDescription& d) const
{
  d = vtkPiecewiseIntegratorDescription();
  d.DataLayout = this->DataLayout;
  d.NumberOfComponents = this->NumberOfComponents;
  d.ColorScale = this->ColorScale;
  d.KernelIsOwn = this->GetKernelIsOwn();
  const vtkPiecewiseTransferFunction* opacity =
    this->Valid ? this->GetTransferFunctionModel(this->DataLayout == DEPENDENT_LA ? 1 : 0) : nullptr;
  const vtkPiecewiseTransferFunction* color =
    this->DataLayout == DEPENDENT_LA && opacity ? this->GetTransferFunctionModel(0) : nullptr;
  // An empty model adds nothing to any ray: nothing for a mapper to draw.
  if (!opacity || opacity->GetNumberOfBreakpoints() == 0 ||
    (this->DataLayout == DEPENDENT_LA && (!color || color->GetNumberOfBreakpoints() == 0)))
  {
    return;
  }
  d.OpacityModel = opacity;
  d.ColorModel = color;
  d.Kernel = this->GetKernel();
  if (this->HasSteps)
  {
    d.StepColors = &this->StepColors;
    d.StepRange[0] = this->StepRange[0];
    d.StepRange[1] = this->StepRange[1];
    d.StepOpacityModel = &this->StepOpacity;
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseRayIntegrator::WarnNaN()
{
  if (!this->NaNWarned.exchange(true))
  {
    vtkPiecewiseWarningMacro("NaN scalars: the segments that have them are left transparent "
                    "(reported once per Initialize).");
  }
}

//------------------------------------------------------------------------------
bool vtkPiecewiseRayIntegrator::InitializeKernel(vtkVolume*, bool)
{
  return true;
}

//------------------------------------------------------------------------------
void vtkPiecewiseRayIntegrator::Initialize(vtkVolume* volume, vtkDataArray* scalars)
{
  this->NaNWarned = false;
  vtkVolumeProperty* property = volume ? volume->GetProperty() : nullptr;
  if (!property || !scalars)
  {
    this->LastMessage.clear();
    vtkPiecewiseErrorMacro(<< (!volume ? "No volume" : (!property ? "The volume has no property" : "No scalars"))
                  << ": nothing will be rendered.");
    this->Valid = false;
    this->ModelKey = 0;
    return;
  }

  // Rebuild only when something the model depends on changed.
  const int nc = scalars->GetNumberOfComponents();
  vtkMTimeType key = std::max(property->GetMTime(), this->GetMTime());
  for (int c = 0; c < std::min(std::max(nc, 1), 4); ++c)
  {
    // The property's getters create default functions when none is set;
    // ask only for the ones that will be used.
    vtkObject* color = property->GetColorChannels(c) == 1
      ? static_cast<vtkObject*>(property->GetGrayTransferFunction(c))
      : static_cast<vtkObject*>(property->GetRGBTransferFunction(c));
    key = std::max(key, color->GetMTime());
    key = std::max(key, property->GetScalarOpacity(c)->GetMTime());
  }
  bool changed = !this->Valid || key != this->ModelKey || nc != this->ModelComponents ||
    scalars->GetDataType() != this->ModelScalarType;
  if (changed)
  {
    this->Valid = this->BuildModel(volume, scalars);
    this->ModelKey = this->Valid ? key : 0;
    this->ModelComponents = nc;
    this->ModelScalarType = scalars->GetDataType();
  }
  if (this->Valid)
  {
    this->Valid = this->InitializeKernel(volume, changed);
    if (!this->Valid)
    {
      this->ModelKey = 0;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkPiecewiseRayIntegrator::BuildModel(vtkVolume* volume, vtkDataArray* scalars)
{
  this->LastMessage.clear();
  vtkVolumeProperty* property = volume->GetProperty();
  const int nc = scalars->GetNumberOfComponents();
  if (nc < 1 || nc > 4)
  {
    vtkPiecewiseErrorMacro("Scalars with " << nc << " components: 1 to 4 are supported.");
    return false;
  }
  this->NumberOfComponents = nc;
  this->ColorScale = 1.0;
  if (nc == 1)
  {
    this->DataLayout = SINGLE;
  }
  else if (property->GetIndependentComponents())
  {
    this->DataLayout = INDEPENDENT;
  }
  else if (nc == 2)
  {
    this->DataLayout = DEPENDENT_LA;
  }
  else if (nc == 4)
  {
    this->DataLayout = DEPENDENT_RGBA;
    const int t = scalars->GetDataType();
    if (t != VTK_FLOAT && t != VTK_DOUBLE)
    {
      this->ColorScale = 1.0 / scalars->GetDataTypeMax();
    }
  }
  else
  {
    vtkPiecewiseErrorMacro("Dependent components need 2 (luminance, alpha) or 4 (RGB, alpha) "
                  "components, not "
      << nc << ".");
    return false;
  }

  // Which (colour from, opacity from) property component each model uses.
  struct Use
  {
    int Color, Opacity;
  };
  std::vector<Use> uses;
  switch (this->DataLayout)
  {
    case SINGLE:
      uses.push_back({ 0, 0 });
      break;
    case INDEPENDENT:
      for (int c = 0; c < nc; ++c)
      {
        uses.push_back({ c, c });
        this->ComponentWeights[c] = std::max(0.0, property->GetComponentWeight(c));
      }
      break;
    case DEPENDENT_LA:
      uses.push_back({ 0, -1 });
      uses.push_back({ -1, 0 });
      break;
    default:
      uses.push_back({ -1, 0 });
      break;
  }

  this->Functions.assign(uses.size(), vtkPiecewiseTransferFunction());
  for (size_t k = 0; k < uses.size(); ++k)
  {
    const int cc = uses[k].Color, oc = uses[k].Opacity;
    vtkColorTransferFunction* color = nullptr;
    vtkPiecewiseFunction* gray = nullptr;
    vtkPiecewiseFunction* opacity = nullptr;
    if (cc >= 0)
    {
      if (property->GetColorChannels(cc) == 1)
      {
        gray = property->GetGrayTransferFunction(cc);
      }
      else
      {
        color = property->GetRGBTransferFunction(cc);
      }
      if ((!color || color->GetSize() == 0) && (!gray || gray->GetSize() == 0))
      {
        vtkPiecewiseErrorMacro("The colour transfer function of component "
          << cc << " is missing or empty: nothing will be rendered.");
        return false;
      }
    }
    const int unitComponent = oc >= 0 ? oc : 0;
    if (oc >= 0)
    {
      opacity = property->GetScalarOpacity(oc);
      if (!opacity || opacity->GetSize() == 0)
      {
        vtkPiecewiseErrorMacro("The scalar opacity function of component "
          << oc << " is missing or empty: nothing will be rendered.");
        return false;
      }
    }
    std::string error;
    if (!this->Functions[k].Build(color, gray, opacity,
          property->GetScalarOpacityUnitDistance(unitComponent), this->OpacityModel,
          this->GetBuildTolerance(), &error))
    {
      vtkPiecewiseErrorMacro("Component " << unitComponent << ": " << error
                                 << ": nothing will be rendered.");
      return false;
    }
    if (!this->Functions[k].IsWithinTolerance())
    {
      vtkPiecewiseWarningMacro("Component "
        << unitComponent << ": the transfer functions could not be followed within "
        << this->GetBuildTolerance() << " by "
        << vtkPiecewiseTransferFunction::GetRefinementBudget(this->GetBuildTolerance())
        << " breakpoints (not continuous, or rough at that scale); the model is coarser there.");
    }
  }

  // A discretized colour map of one component: its steps, and the opacity
  // modelled alone, for a mapper that walks the steps per fragment
  // (Describe()); built here once per change of the property.
  this->HasSteps = false;
  this->StepColors.clear();
  if (this->DataLayout == SINGLE && property->GetColorChannels(0) == 3 &&
    vtkPiecewiseTransferFunction::GetColorSteps(
      property->GetRGBTransferFunction(0), this->StepRange, this->StepColors))
  {
    std::string error;
    this->HasSteps = this->StepOpacity.Build(nullptr, nullptr, property->GetScalarOpacity(0),
      property->GetScalarOpacityUnitDistance(0), this->OpacityModel,
      this->TransferFunctionTolerance, &error);
    if (!this->HasSteps)
    {
      this->StepColors.clear(); // the full model, which did build, serves
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPiecewiseRayIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpacityModel: "
     << (this->OpacityModel == EXTINCTION ? "Extinction" : "OpacityPerUnitDistance") << "\n";
  os << indent << "TransferFunctionTolerance: " << this->TransferFunctionTolerance << "\n";
  os << indent << "Valid: " << this->Valid << "\n";
  os << indent << "Components: " << this->NumberOfComponents << "\n";
  for (size_t k = 0; k < this->Functions.size(); ++k)
  {
    os << indent << "Model " << k << ": " << this->Functions[k].GetNumberOfBreakpoints()
       << " breakpoints\n";
  }
}

//------------------------------------------------------------------------------
double vtkPiecewiseRayIntegrator::GetLongestCellChord(vtkVolume* volume)
{
  vtkAbstractVolumeMapper* mapper =
    volume ? vtkAbstractVolumeMapper::SafeDownCast(volume->GetMapper()) : nullptr;
  vtkDataSet* data = mapper ? mapper->GetDataSetInput() : nullptr;
  if (!data || data->GetNumberOfCells() == 0)
  {
    return 0.0;
  }
  if (data != this->ChordDataSet || data->GetMTime() != this->ChordDataSetTime)
  {
    // Image cells are all alike; other data sets need the full scan.
    const vtkIdType n = vtkImageData::SafeDownCast(data) ? 1 : data->GetNumberOfCells();
    double longest = 0.0;
    double b[6];
    for (vtkIdType i = 0; i < n; ++i)
    {
      data->GetCellBounds(i, b);
      const double dx = b[1] - b[0], dy = b[3] - b[2], dz = b[5] - b[4];
      longest = std::max(longest, dx * dx + dy * dy + dz * dz);
    }
    this->ChordDataSet = data;
    this->ChordDataSetTime = data->GetMTime();
    this->LongestChord = std::sqrt(longest);
  }
  return this->LongestChord < HUGE_VAL ? this->LongestChord : 0.0;
}

//------------------------------------------------------------------------------
double vtkPiecewiseRayIntegrator::GetModelMaximumLuminance() const
{
  double lmax = 0.0;
  for (const auto& f : this->Functions)
  {
    lmax = std::max(lmax, f.GetMaximumLuminance());
  }
  return lmax;
}

//------------------------------------------------------------------------------
double vtkPiecewiseRayIntegrator::GetMaximumOpticalDepth(vtkVolume* volume)
{
  double tauMax = 0.0;
  for (const auto& f : this->Functions)
  {
    tauMax = std::max(tauMax, f.GetMaximumTau());
  }
  const double chord = this->GetLongestCellChord(volume);
  return chord > 0.0 ? tauMax * chord : HUGE_VAL;
}

//------------------------------------------------------------------------------
double vtkPiecewiseRayIntegrator::GetStopAlpha() const
{
  return vtkPiecewiseDetail::OpaqueAlpha;
}

//------------------------------------------------------------------------------
bool vtkPiecewiseRayIntegrator::IsClear(double lo, double hi) const
{
  // One component: Integrate() reads Functions[0] alone and cuts its
  // segments into that model's pieces, which add nothing where tau = 0.
  return this->Valid && this->DataLayout == SINGLE && this->NumberOfComponents == 1 &&
    !this->Functions.empty() && this->Functions[0].IsClear(lo, hi);
}
