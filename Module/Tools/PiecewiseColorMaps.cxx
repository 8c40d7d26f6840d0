// The colour maps of the tools and tests (see PiecewiseColorMaps.h).
#include "PiecewiseColorMaps.h"

#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"
#include "vtk_jsoncpp.h"

#include <fstream>
#include <memory>
#include <sstream>

// ColorMapPresets.json, embedded by CMake (PiecewiseColorMapPresets.cxx).
extern const char* const PiecewiseColorMapPresetsJSON;

namespace PiecewiseColorMaps
{
namespace
{
struct Named
{
  const char* Name;
  const char* Preset;
};
// The built-in names and the presets they use ("paraview" and "vedo" are
// built from theirs below).
const Named Builtin[] = { { "paraview", "Cool to Warm" }, { "cool-to-warm", "Cool to Warm" },
  { "viridis", "Viridis (matplotlib)" }, { "inferno", "Inferno (matplotlib)" },
  { "cividis", "Cividis" }, { "blue-orange", "Blue Orange (divergent)" }, { "turbo", "Turbo" },
  { "jet", "Jet" }, { "rainbow-hsv", "Blue to Red Rainbow" },
  { "spectrum-step", "Spectrum Step" }, { "vedo", "Viridis (matplotlib)" } };

bool Parse(const std::string& text, Json::Value& root, std::string& error)
{
  // ParaView's own file has trailing commas.
  Json::CharReaderBuilder builder;
  builder["allowTrailingCommas"] = true;
  builder["collectComments"] = false;
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  std::string errors;
  if (!reader->parse(text.data(), text.data() + text.size(), &root, &errors) || !root.isArray())
  {
    error = "not a ParaView preset file (a JSON array of presets): " + errors;
    return false;
  }
  return true;
}

const Json::Value* Find(const Json::Value& root, const std::string& name)
{
  for (const Json::Value& p : root)
  {
    if (p.isObject() && p["RGBPoints"].isArray() && (name.empty() || p["Name"].asString() == name))
    {
      return &p;
    }
  }
  return nullptr;
}

const Json::Value& Presets()
{
  static const Json::Value root = [] {
    Json::Value r;
    std::string error;
    Parse(PiecewiseColorMapPresetsJSON, r, error);
    return r;
  }();
  return root;
}

/// The preset's nodes over [lo, hi] in `f`, in its colour space.
bool Fill(const Json::Value& preset, double lo, double hi, vtkColorTransferFunction* f,
  std::string& error)
{
  const Json::Value& points = preset["RGBPoints"];
  const Json::ArrayIndex n = points.size() / 4;
  if (n < 1 || points.size() % 4 != 0)
  {
    error = "preset '" + preset["Name"].asString() + "' has no RGBPoints quadruples";
    return false;
  }
  double x0 = points[0].asDouble(), x1 = x0;
  for (Json::ArrayIndex i = 0; i < n; ++i)
  {
    x0 = std::min(x0, points[4 * i].asDouble());
    x1 = std::max(x1, points[4 * i].asDouble());
  }
  f->RemoveAllPoints();
  for (Json::ArrayIndex i = 0; i < n; ++i)
  {
    const double t = x1 > x0 ? (points[4 * i].asDouble() - x0) / (x1 - x0) : 0.0;
    f->AddRGBPoint(lo + t * (hi - lo), points[4 * i + 1].asDouble(),
      points[4 * i + 2].asDouble(), points[4 * i + 3].asDouble());
  }
  // ParaView's names of the colour spaces (its "CIELAB" is Lab).
  const std::string space = preset["ColorSpace"].asString();
  if (space == "HSV")
  {
    f->SetColorSpaceToHSV();
  }
  else if (space == "Lab" || space == "CIELAB")
  {
    f->SetColorSpaceToLab();
  }
  else if (space == "Diverging")
  {
    f->SetColorSpaceToDiverging();
  }
  else if (space == "Lab/CIEDE2000")
  {
    f->SetColorSpaceToLabCIEDE2000();
  }
  else if (space == "Step")
  {
    f->SetColorSpaceToStep();
  }
  else
  {
    f->SetColorSpaceToRGB();
  }
  return true;
}
} // namespace

std::vector<std::string> Names()
{
  std::vector<std::string> names = { "default" };
  for (const Named& n : Builtin)
  {
    names.push_back(n.Name);
  }
  return names;
}

bool Apply(const std::string& name, double lo, double hi, vtkVolumeProperty* property,
  std::string& error)
{
  if (name.empty() || name == "default")
  {
    return true;
  }
  const size_t dot = name.rfind(".json");
  if (dot != std::string::npos)
  {
    // FILE.json[:NAME]
    const std::string path = name.substr(0, dot + 5);
    const std::string preset = dot + 5 < name.size() ? name.substr(dot + 6) : std::string();
    std::ifstream in(path);
    if (!in)
    {
      error = "cannot read the preset file " + path;
      return false;
    }
    std::stringstream text;
    text << in.rdbuf();
    Json::Value root;
    if (!Parse(text.str(), root, error))
    {
      error = path + ": " + error;
      return false;
    }
    const Json::Value* p = Find(root, preset);
    if (!p)
    {
      error = path + " has no preset '" + preset + "' with RGBPoints";
      return false;
    }
    vtkNew<vtkColorTransferFunction> f;
    if (!Fill(*p, lo, hi, f, error))
    {
      return false;
    }
    property->SetColor(f);
    return true;
  }
  for (const Named& n : Builtin)
  {
    if (name != n.Name)
    {
      continue;
    }
    const Json::Value* p = Find(Presets(), n.Preset);
    if (!p)
    {
      error = std::string("the embedded presets lack '") + n.Preset + "'";
      return false;
    }
    if (name == "paraview")
    {
      vtkNew<vtkDiscretizableColorTransferFunction> f;
      if (!Fill(*p, lo, hi, f, error))
      {
        return false;
      }
      f->DiscretizeOn();
      f->SetNumberOfValues(256);
      property->SetColor(f);
      vtkNew<vtkPiecewiseFunction> ramp;
      ramp->AddPoint(lo, 0.0);
      ramp->AddPoint(hi, 1.0);
      property->SetScalarOpacity(ramp);
      return true;
    }
    vtkNew<vtkColorTransferFunction> f;
    if (!Fill(*p, lo, hi, f, error))
    {
      return false;
    }
    if (name == "vedo")
    {
      // vedo samples a named map at 64 values and adds them as RGB nodes.
      vtkNew<vtkColorTransferFunction> sampled;
      for (int i = 0; i < 64; ++i)
      {
        const double x = lo + (hi - lo) * i / 63.0;
        double rgb[3];
        f->GetColor(x, rgb);
        sampled->AddRGBPoint(x, rgb[0], rgb[1], rgb[2]);
      }
      property->SetColor(sampled);
      return true;
    }
    property->SetColor(f);
    return true;
  }
  error = "unknown colour map '" + name + "' (one of:";
  for (const std::string& n : Names())
  {
    error += " " + n;
  }
  error += ", or FILE.json[:NAME])";
  return false;
}
} // namespace PiecewiseColorMaps
