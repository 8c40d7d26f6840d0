/**
 * @file    OpenEXRTestHelpers.h
 * @brief   What the OpenEXR reader and writer tests share: observed readers
 *          and writers, temporary files, test images, writes and reads.
 */
#ifndef OpenEXRTestHelpers_h
#define OpenEXRTestHelpers_h

#include "PiecewiseTestSupport.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkOpenEXRReader.h"
#include "vtkOpenEXRWriter.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>

class vtkFloatArray;
class vtkImageData;

namespace OpenEXRTest
{
// PiecewiseTest::Fail with a message composed by streaming.
#define EXPECT(condition, message)                                                                 \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      PiecewiseTest::Fail() << message;                                                            \
    }                                                                                              \
  } while (false)

//------------------------------------------------------------------------------
// A new reader or writer whose errors and warnings are counted apart (the
// first message of each kept), so that expected errors are not printed
// (ctest fails on "ERROR: ").
template <class T>
struct Observed
{
  vtkNew<T> Object;
  vtkNew<PiecewiseTest::EventCounter> Errors, Warnings;
  Observed()
  {
    this->Object->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Object->AddObserver(vtkCommand::WarningEvent, this->Warnings);
  }
  Observed(const Observed&) = delete;
  void operator=(const Observed&) = delete;
  T* operator->() { return this->Object; }
  operator T*() { return this->Object; }
  /// True without errors; else a failure: `what`, then the first error.
  bool NoErrors(const std::string& what)
  {
    EXPECT(this->Errors->Count == 0, what << this->Errors->First);
    return this->Errors->Count == 0;
  }
};
using Reader = Observed<vtkOpenEXRReader>;
using Writer = Observed<vtkOpenEXRWriter>;

/// A temporary file path, unique per process (ctest runs tests in parallel),
/// removed by RemoveTemporaryFiles().
std::string TemporaryPath(const std::string& tag);
void RemoveTemporaryFiles();
bool FileExists(const std::string& path);
std::string ReadAll(const std::string& path);
void WriteAll(const std::string& path, const std::string& bytes);

/// Test values. Float: any finite float, including signed zeros, denormals
/// and values beyond the half range. Half: values a half represents to 11 bits.
float FloatValue(vtkIdType i, int c);
float HalfValue(vtkIdType i, int c);
/// "RGBA" (active scalars) and "error" on a w x h x d image, with distinct
/// bottom-left and top-left corners.
vtkSmartPointer<vtkImageData> MakeImage(int w, int h, int d, bool half);
vtkFloatArray* GetFloatArray(vtkImageData* image, const char* name);

/// Writes `image` (null: no input) to `path` (empty: no file name).
void RunWriter(Writer& writer, vtkImageData* image, const std::string& path);
/// A write that must succeed (half: as half floats).
bool Write(vtkImageData* image, const std::string& path, bool half, Writer& writer);
/// A write that must fail with an error (`what`: no error): the error code.
unsigned long WriteFails(
  Writer& writer, vtkImageData* image, const std::string& path, const std::string& what);
/// Reads `path` (Update) with `reader`: errors are a failure named `what`.
vtkImageData* Read(Reader& reader, const std::string& path, const std::string& what);
} // namespace OpenEXRTest

#endif
