// piecewise-bench's command line (PiecewiseBenchOptions.h): parsing, usage
// text, validation, the chosen integrators and colour maps.
#include "PiecewiseBenchOptions.h"

#include "PiecewiseColorMaps.h"

#include "vtkNew.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace PiecewiseBench
{
namespace
{
int UsageError(const std::string& message)
{
  std::cerr << Program << ": " << message << "\n";
  Usage(std::cerr);
  return 2;
}

bool ParseInt(const char* text, int lo, int hi, int& value)
{
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (errno || end == text || *end || v < lo || v > hi)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

// The names of a comma-separated list, without surrounding blanks, the
// empty ones left out.
std::vector<std::string> SplitList(const std::string& list)
{
  std::vector<std::string> names;
  std::istringstream in(list);
  std::string name;
  while (std::getline(in, name, ','))
  {
    name.erase(0, name.find_first_not_of(" \t"));
    name.erase(name.find_last_not_of(" \t") + 1);
    if (!name.empty())
    {
      names.push_back(name);
    }
  }
  return names;
}

// The map without a preset file's directory: NAME of FILE.json:NAME, the
// file's base name without ".json" for FILE.json (split as
// PiecewiseColorMaps::Apply splits it).
std::string ShortName(const std::string& map)
{
  const size_t dot = map.rfind(".json");
  if (dot == std::string::npos)
  {
    return map;
  }
  if (dot + 6 < map.size())
  {
    return map.substr(dot + 6);
  }
  const std::string path = map.substr(0, dot);
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// A file-name part: characters other than [A-Za-z0-9_-] become '_'.
std::string Sanitize(const std::string& name)
{
  std::string s = name.empty() ? std::string("map") : name;
  for (char& c : s)
  {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
      c == '_' || c == '-';
    c = keep ? c : '_';
  }
  return s;
}

// Integrators: the reference first (it is the ground truth), then the list
// (default: all). Returns -1, or 2 for an unknown name.
int ChooseEntries(const std::string& list, std::vector<Entry>& entries)
{
  const std::vector<Entry> all = AllEntries();
  auto find = [&](const std::string& name) -> const Entry* {
    for (const Entry& e : all)
    {
      if (e.Name == name)
      {
        return &e;
      }
    }
    return nullptr;
  };
  entries.push_back(*find(ReferenceName));
  if (list.empty())
  {
    for (const Entry& e : all)
    {
      if (e.Name != ReferenceName)
      {
        entries.push_back(e);
      }
    }
    return -1;
  }
  for (const std::string& name : SplitList(list))
  {
    const Entry* e = find(name);
    if (!e)
    {
      std::string valid;
      for (const Entry& v : all)
      {
        valid += (valid.empty() ? "" : ", ") + v.Name;
      }
      std::cerr << Program << ": unknown integrator '" << name << "'; valid names: " << valid
                << "\n";
      return 2;
    }
    const bool duplicate = std::any_of(
      entries.begin(), entries.end(), [&](const Entry& x) { return x.Name == name; });
    if (!duplicate)
    {
      entries.push_back(*e);
    }
  }
  return -1;
}

// Colour maps, in order, each once; all checked now, so that a typo or an
// unreadable preset file costs no scene loading and no rendering. Then their
// labels (the short name, or the whole spec where two short names clash)
// and, with several maps, unique file-name prefixes. Returns -1, or 2.
int ChooseMaps(const std::string& list, std::vector<MapRun>& runs)
{
  for (const std::string& name : SplitList(list))
  {
    if (std::any_of(runs.begin(), runs.end(), [&](const MapRun& r) { return r.Map == name; }))
    {
      continue;
    }
    vtkNew<vtkVolumeProperty> scratch;
    std::string error;
    if (!PiecewiseColorMaps::Apply(name, 0.0, 1.0, scratch, error))
    {
      std::cerr << Program << ": --colormap: " << error << "\n";
      return 2;
    }
    MapRun run;
    run.Map = name;
    runs.push_back(run);
  }
  if (runs.empty())
  {
    runs.emplace_back();
    runs.back().Map = "default";
  }
  for (MapRun& run : runs)
  {
    run.Label = ShortName(run.Map);
    const int same = static_cast<int>(std::count_if(
      runs.begin(), runs.end(), [&](const MapRun& r) { return ShortName(r.Map) == run.Label; }));
    if (same > 1)
    {
      run.Label = run.Map;
    }
  }
  if (runs.size() > 1)
  {
    std::vector<std::string> stems;
    for (MapRun& run : runs)
    {
      const std::string base = Sanitize(ShortName(run.Map));
      std::string stem = base;
      for (int k = 2; std::find(stems.begin(), stems.end(), stem) != stems.end(); ++k)
      {
        stem = base + "_" + std::to_string(k);
      }
      stems.push_back(stem);
      run.Prefix = stem + "-";
    }
  }
  return -1;
}
} // namespace

//------------------------------------------------------------------------------
void Usage(std::ostream& os)
{
  os << "usage: " << Program
     << " --output DIR [--size N] [--scene FILE --array NAME] [--integrators LIST]"
        " [--colormap LIST] [--repeats K]\n"
        "  --output DIR       directory for results.csv, chart.png and the EXR images\n"
        "  --size N           image of N x N pixels (default 256)\n"
        "  --scene FILE       a .vtk, .vtu or .ex2 dataset (default: the generated scene)\n"
        "  --array NAME       its point array (else cell array) to render; needs --scene\n"
        "  --integrators LIST comma-separated names (default: all); "
     << ReferenceName
     << " is always rendered\n"
        "  --colormap LIST    comma-separated colour maps, one whole run each, in order\n"
        "                     (default: default, the scene's own transfer functions)\n"
        "  --repeats K        timed renders per integrator, median reported (default 5)\n"
        "integrators:";
  for (const Entry& e : AllEntries())
  {
    os << " " << e.Name;
  }
  os << "\ncolour maps:";
  for (const std::string& name : PiecewiseColorMaps::Names())
  {
    os << " " << name;
  }
  os << ",\n  or FILE.json[:NAME]: preset NAME of a ParaView preset file (without :NAME, its"
        " first)\n";
}

//------------------------------------------------------------------------------
int ParseCommandLine(int argc, char* argv[], Options& options)
{
  std::string list, mapList;
  bool haveArray = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      Usage(std::cout);
      return 0;
    }
    const bool hasValue = i + 1 < argc;
    if (arg == "--output" && hasValue)
    {
      options.Output = argv[++i];
    }
    else if (arg == "--size" && hasValue)
    {
      if (!ParseInt(argv[++i], 1, 16384, options.Size))
      {
        return UsageError(std::string("--size: expected an integer in [1, 16384], got '") +
          argv[i] + "'");
      }
    }
    else if (arg == "--repeats" && hasValue)
    {
      if (!ParseInt(argv[++i], 1, 1000, options.Repeats))
      {
        return UsageError(std::string("--repeats: expected an integer in [1, 1000], got '") +
          argv[i] + "'");
      }
    }
    else if (arg == "--scene" && hasValue)
    {
      options.SceneFile = argv[++i];
      options.HaveScene = true;
    }
    else if (arg == "--array" && hasValue)
    {
      options.ArrayName = argv[++i];
      haveArray = true;
    }
    else if (arg == "--integrators" && hasValue)
    {
      list = argv[++i];
    }
    else if (arg == "--colormap" && hasValue)
    {
      mapList = argv[++i];
    }
    else if (arg.compare(0, 2, "--") == 0 && !hasValue &&
      (arg == "--output" || arg == "--size" || arg == "--repeats" || arg == "--scene" ||
        arg == "--array" || arg == "--integrators" || arg == "--colormap"))
    {
      return UsageError(arg + " needs a value");
    }
    else
    {
      return UsageError("unknown argument '" + arg + "'");
    }
  }
  if (options.Output.empty())
  {
    return UsageError("--output DIR is required");
  }
  if (options.HaveScene != haveArray)
  {
    return UsageError(
      options.HaveScene ? "--scene needs --array NAME" : "--array needs --scene FILE");
  }
  if (options.HaveScene && (options.SceneFile.empty() || options.ArrayName.empty()))
  {
    return UsageError("--scene and --array need non-empty values");
  }
  const int entries = ChooseEntries(list, options.Entries);
  return entries >= 0 ? entries : ChooseMaps(mapList, options.Runs);
}
} // namespace PiecewiseBench
