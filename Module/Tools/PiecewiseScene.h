/**
 * @file   PiecewiseScene.h
 * @brief  Datasets and default views for the tools and tests (not installed).
 *
 * One place to read a scene file (.vtk, .vtu, .ex2) with a named point or
 * cell array, and to give any dataset the project's default view: the
 * transfer functions of vtkPiecewiseSceneSource::ConfigureProperty stretched
 * over the array's range with unit distance diagonal/10, and a 30-degree
 * camera looking at the centre from (1.2, 0.7, 0.9) diagonals away.
 *
 * Also the observer of VTK's error and warning events the tools and tests
 * share (MessageCounter). It is header-only, so that the stability atlas
 * (library PiecewiseToolsAtlas, which does not link this one) uses the same
 * class as the tests.
 */
#ifndef PiecewiseScene_h
#define PiecewiseScene_h

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkCamera;
class vtkDataSet;
class vtkStringOutputWindow;
class vtkVolumeProperty;

namespace PiecewiseScene
{
struct Scene
{
  vtkSmartPointer<vtkDataSet> Data;
  std::string Description;
  int Association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  double Range[2] = { 0.0, 1.0 };
};

/**
 * Read `path` (.vtk legacy, .vtu, .ex2/.exo/.e/.g Exodus first block) and make
 * `array` (a point array, else a cell array, one component) its active
 * scalars. On failure returns false with a one-line `error`; `messages`, if
 * given, is the output window VTK's own messages were redirected to (its
 * first new line is quoted in the error).
 */
bool Load(const std::string& path, const std::string& array, vtkStringOutputWindow* messages,
  Scene& scene, std::string& error);

/// The default transfer functions and camera for `scene`; false for an empty box.
bool DefaultView(const Scene& scene, vtkVolumeProperty* property, vtkCamera* camera);

/// Lower-case copy, suffix test, first VTK message line (used by the tools).
std::string Lower(std::string s);
bool EndsWith(const std::string& s, const std::string& suffix);
std::string FirstLine(const std::string& text);

/**
 * Counts the events it observes and keeps the first one's message: errors
 * and warnings are observed rather than printed (ctest fails a test whose
 * output has "ERROR: "). Observe one kind per counter with AddObserver, or
 * both of an object with Watch.
 */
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
  /// Observe `object`'s ErrorEvents and WarningEvents.
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  int Count = 0;
  std::string First;
};
} // namespace PiecewiseScene

#endif
