/**
 * @file    OpenEXRTestHelpers.cxx
 * @brief   The OpenEXR tests' shared helpers (OpenEXRTestHelpers.h).
 */
#include "OpenEXRTestHelpers.h"

#include "vtkErrorCode.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

#include <unistd.h>

namespace OpenEXRTest
{
namespace
{
std::vector<std::string> TemporaryFiles;
} // namespace


//------------------------------------------------------------------------------
std::string TemporaryPath(const std::string& tag)
{
  const char* dir = std::getenv("TMPDIR");
  std::string path = (dir && *dir) ? dir : "/tmp";
  path += "/piecewise-exr-" + std::to_string(static_cast<long>(getpid())) + "-" + tag;
  TemporaryFiles.push_back(path);
  return path;
}

void RemoveTemporaryFiles()
{
  for (const std::string& path : TemporaryFiles)
  {
    std::remove(path.c_str());
  }
  TemporaryFiles.clear();
}

bool FileExists(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return static_cast<bool>(in);
}

std::string ReadAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteAll(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

//------------------------------------------------------------------------------
// Test values. Float: any finite float, including signed zeros, denormals and
// values beyond the half range. Half: values a half represents to 11 bits.
float FloatValue(vtkIdType i, int c)
{
  switch ((i + 3 * c) % 8)
  {
    case 0:
      return 0.0f;
    case 1:
      return -0.0f;
    case 2:
      return -(static_cast<float>(i) * 0.37f + static_cast<float>(c));
    case 3:
      return 1.0e30f * static_cast<float>(c + 1);
    case 4:
      return 1.0e-40f * static_cast<float>(i % 5 + 1); // denormal
    case 5:
      return static_cast<float>(std::sin(0.1 * static_cast<double>(i) + c) * 1000.0);
    case 6:
      return 3.14159265f * static_cast<float>(i + 1);
    default:
      return -1.0e-20f / static_cast<float>(i + 1);
  }
}

float HalfValue(vtkIdType i, int c)
{
  switch ((i + c) % 6)
  {
    case 0:
      return 0.0f;
    case 1:
      return static_cast<float>(std::sin(0.13 * static_cast<double>(i) + c));
    case 2:
      return -static_cast<float>(i) * 1.37f - 0.5f;
    case 3:
      return 1.0e-6f * static_cast<float>(c + 1); // a subnormal half
    case 4:
      return 60000.0f - static_cast<float>(i % 100);
    default:
      return static_cast<float>(std::cos(0.7 * static_cast<double>(i))) * 1.0e-3f;
  }
}

// "RGBA" (active scalars) and "error" on a w x h x d image.
vtkSmartPointer<vtkImageData> MakeImage(int w, int h, int d, bool half)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(0, w - 1, 0, h - 1, 0, d - 1);
  const vtkIdType n = image->GetNumberOfPoints();
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> error;
  error->SetName("error");
  error->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      rgba->SetTypedComponent(i, c, half ? HalfValue(i, c) : FloatValue(i, c));
    }
    error->SetValue(i, half ? HalfValue(i + 7, 1) : FloatValue(i + 5, 2));
  }
  // Distinct corners: bottom-left is point 0, top-left is point (h - 1) * w.
  const float bottomLeft[4] = { 1, 2, 3, 4 };
  const float topLeft[4] = { 5, 6, 7, 8 };
  rgba->SetTypedTuple(0, bottomLeft);
  rgba->SetTypedTuple(static_cast<vtkIdType>(h - 1) * w, topLeft);
  image->GetPointData()->SetScalars(rgba);
  image->GetPointData()->AddArray(error);
  return image;
}

vtkFloatArray* GetFloatArray(vtkImageData* image, const char* name)
{
  return vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray(name));
}

// Writes `image` (null: no input) to `path` (empty: no file name).
void RunWriter(Writer& writer, vtkImageData* image, const std::string& path)
{
  if (image)
  {
    writer->SetInputData(image);
  }
  if (!path.empty())
  {
    writer->SetFileName(path.c_str());
  }
  writer->Write();
}

// A write that must succeed (half: as half floats).
bool Write(vtkImageData* image, const std::string& path, bool half, Writer& writer)
{
  if (half)
  {
    writer->SetDataTypeToHalf();
  }
  RunWriter(writer, image, path);
  EXPECT(writer->GetErrorCode() == vtkErrorCode::NoError, "writer error code for " << path);
  return writer.NoErrors("writing " + path + " reported: ");
}

// A write that must fail with an error (`what`: no error): the error code.
unsigned long WriteFails(
  Writer& writer, vtkImageData* image, const std::string& path, const std::string& what)
{
  RunWriter(writer, image, path);
  EXPECT(writer.Errors->Count > 0, what << ": no error");
  return writer->GetErrorCode();
}

// Reads `path` (Update) with `reader`: errors are a failure named `what`.
vtkImageData* Read(Reader& reader, const std::string& path, const std::string& what)
{
  reader->SetFileName(path.c_str());
  reader->Update();
  reader.NoErrors(what);
  return reader->GetOutput();
}

} // namespace OpenEXRTest
