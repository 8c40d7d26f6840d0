// Shared helpers of the C++ tests: a failure counter with messages and a
// counter of VTK events (errors and warnings are observed rather than
// printed, since ctest fails a test whose output has "ERROR: ").
#ifndef PiecewiseTestUtilities_h
#define PiecewiseTestUtilities_h

#include "vtkCommand.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace PiecewiseTest
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

/// Record a failure (with its message) when `ok` is false.
inline bool Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAIL: " << what << "\n";
    ++Failures();
  }
  return ok;
}

/// The test's exit code.
inline int Result()
{
  if (Failures())
  {
    std::cerr << Failures() << " failure(s)\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

/// The directory of the optional real datasets: $PIECEWISE_DATA_DIR, else the
/// value after --data-dir (ctest passes ../shared/data), else empty.
inline std::string DataDirectory(int argc, char* argv[])
{
  if (const char* env = std::getenv("PIECEWISE_DATA_DIR"))
  {
    return env;
  }
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "--data-dir")
    {
      return argv[i + 1];
    }
  }
  return std::string();
}

/// Counts the events it observes (vtkCommand::ErrorEvent, WarningEvent, ...).
class EventCounter : public vtkCommand
{
public:
  static EventCounter* New() { return new EventCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};
} // namespace PiecewiseTest

#endif
