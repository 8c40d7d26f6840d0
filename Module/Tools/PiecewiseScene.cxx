// Scene files and default views shared by piecewise-bench,
// piecewise-bench-integrators and the tests (see PiecewiseScene.h).
#include "PiecewiseScene.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkExodusIIReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkStringOutputWindow.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace PiecewiseScene
{
std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string FirstLine(const std::string& text)
{
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
  {
    // VTK messages: "ERROR: In file, line N\nvtkClass (0x...): message"; keep the message.
    if (!line.empty() && line.compare(0, 6, "ERROR:") && line.compare(0, 8, "Warning:"))
    {
      const size_t colon = line.find("): ");
      return colon == std::string::npos ? line : line.substr(colon + 3);
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
// Silences file descriptor 2 while alive: the Exodus and NetCDF libraries
// print their complaints about unreadable files straight to stderr.
class SilentStderr
{
public:
  SilentStderr()
  {
    std::fflush(stderr);
    std::cerr.flush();
    this->Saved = dup(2);
    const int null = open("/dev/null", O_WRONLY);
    if (this->Saved >= 0 && null >= 0)
    {
      dup2(null, 2);
    }
    if (null >= 0)
    {
      close(null);
    }
  }
  ~SilentStderr()
  {
    std::fflush(stderr);
    std::cerr.flush();
    if (this->Saved >= 0)
    {
      dup2(this->Saved, 2);
      close(this->Saved);
    }
  }
  SilentStderr(const SilentStderr&) = delete;
  SilentStderr& operator=(const SilentStderr&) = delete;

private:
  int Saved = -1;
};


bool Load(const std::string& path, const std::string& array, vtkStringOutputWindow* messages,
  Scene& scene, std::string& error)
{
  struct stat st;
  if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
  {
    error = "scene file '" + path + "' not found";
    return false;
  }
  if (!std::ifstream(path).good())
  {
    error = "scene file '" + path + "' cannot be opened";
    return false;
  }
  const std::string lower = Lower(path);
  vtkSmartPointer<vtkDataSet> data;
  const size_t before = messages ? messages->GetOutput().size() : 0;
  std::string kind;
  SilentStderr silent;
  if (EndsWith(lower, ".ex2") || EndsWith(lower, ".exo") || EndsWith(lower, ".e") ||
    EndsWith(lower, ".g"))
  {
    kind = "an Exodus II file";
    vtkNew<vtkExodusIIReader> reader;
    if (reader->CanReadFile(path.c_str()))
    {
      reader->SetFileName(path.c_str());
      reader->UpdateInformation();
      reader->SetAllArrayStatus(vtkExodusIIReader::NODAL, 1);
      reader->SetAllArrayStatus(vtkExodusIIReader::ELEM_BLOCK, 1);
      reader->Update();
      auto* mb = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
      if (mb)
      {
        vtkSmartPointer<vtkCompositeDataIterator> it;
        it.TakeReference(mb->NewIterator());
        for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
        {
          data = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
          if (data)
          {
            break;
          }
        }
      }
    }
  }
  else if (EndsWith(lower, ".vtu"))
  {
    kind = "a VTK XML unstructured grid";
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    if (reader->CanReadFile(path.c_str()))
    {
      reader->SetFileName(path.c_str());
      reader->Update();
      data = reader->GetOutput();
    }
  }
  else if (EndsWith(lower, ".vtk"))
  {
    kind = "a legacy VTK dataset";
    vtkNew<vtkDataSetReader> reader;
    reader->SetFileName(path.c_str());
    if (reader->OpenVTKFile() && reader->ReadHeader())
    {
      reader->CloseVTKFile();
      reader->ReadAllScalarsOn();
      reader->Update();
      data = reader->GetOutput();
    }
    else
    {
      reader->CloseVTKFile();
    }
  }
  else
  {
    error = "scene file '" + path + "': unsupported extension (use .vtk, .vtu or .ex2)";
    return false;
  }
  const std::string vtkMessage = messages ? FirstLine(messages->GetOutput().substr(before)) : std::string();
  if (!data || data->GetNumberOfPoints() == 0 || data->GetNumberOfCells() == 0)
  {
    error = "cannot read '" + path + "' as " + kind +
      (vtkMessage.empty() ? std::string(" (no cells read)") : ": " + vtkMessage);
    return false;
  }
  if (data->GetMaxCellSize() < 4)
  {
    error = "'" + path + "' has no 3-D cells to render";
    return false;
  }
  vtkDataArray* values = data->GetPointData()->GetArray(array.c_str());
  scene.Association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  if (!values)
  {
    values = data->GetCellData()->GetArray(array.c_str());
    scene.Association = vtkDataObject::FIELD_ASSOCIATION_CELLS;
  }
  if (!values)
  {
    std::string names;
    for (vtkDataSetAttributes* attributes :
      { static_cast<vtkDataSetAttributes*>(data->GetPointData()),
        static_cast<vtkDataSetAttributes*>(data->GetCellData()) })
    {
      for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
      {
        if (attributes->GetArray(i) && attributes->GetArrayName(i))
        {
          names += std::string(names.empty() ? "" : ", ") + attributes->GetArrayName(i);
        }
      }
    }
    error = "'" + path + "' has no point or cell array '" + array + "' (arrays: " +
      (names.empty() ? std::string("none") : names) + ")";
    return false;
  }
  if (values->GetNumberOfComponents() != 1)
  {
    error = "array '" + array + "' of '" + path + "' has " +
      std::to_string(values->GetNumberOfComponents()) + " components; a scalar array is needed";
    return false;
  }
  values->GetRange(scene.Range, 0);
  if (!(std::isfinite(scene.Range[0]) && std::isfinite(scene.Range[1])))
  {
    error = "array '" + array + "' of '" + path + "' has no finite values";
    return false;
  }
  if (scene.Association == vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    data->GetPointData()->SetActiveScalars(array.c_str());
  }
  else
  {
    data->GetCellData()->SetActiveScalars(array.c_str());
  }
  scene.Data = data;
  const size_t slash = path.find_last_of('/');
  scene.Description = (slash == std::string::npos ? path : path.substr(slash + 1)) + " (" +
    (scene.Association == vtkDataObject::FIELD_ASSOCIATION_POINTS ? "point" : "cell") +
    " array " + array + ")";
  return true;
}


//------------------------------------------------------------------------------
bool DefaultView(const Scene& scene, vtkVolumeProperty* property, vtkCamera* camera)
{
  double b[6];
  scene.Data->GetBounds(b);
  const double center[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
  if (!(diag > 0.0))
  {
    return false;
  }
  vtkPiecewiseSceneSource::ConfigureProperty(property, scene.Range[0], scene.Range[1], diag / 10.0);
  camera->SetFocalPoint(center[0], center[1], center[2]);
  camera->SetPosition(center[0] + 1.2 * diag, center[1] + 0.7 * diag, center[2] + 0.9 * diag);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(0.01 * diag, 10.0 * diag);
  return true;
}
} // namespace PiecewiseScene
