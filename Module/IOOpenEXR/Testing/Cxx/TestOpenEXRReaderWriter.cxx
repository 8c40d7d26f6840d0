// Tests vtkOpenEXRWriter and vtkOpenEXRReader: float and half round trips
// (values, dimensions, row order), header attributes (integrator, camera,
// strings), an independent check of the reader's row order and data window
// handling on a hand-made file, exrheader's view of a written file, junk
// files, writer errors, a 3-D input, and a render window saved through
// vtkWindowToImageFilter.

#include "PiecewiseTestSupport.h"
#include "vtkOpenEXRReader.h"
#include "vtkOpenEXRWriter.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace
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

//------------------------------------------------------------------------------
// Temporary files, unique per process (ctest runs tests in parallel).
std::vector<std::string> TemporaryFiles;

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

//------------------------------------------------------------------------------
void TestRoundTrip(bool half)
{
  const char* label = half ? "half" : "float";
  const int w = 37;
  const int h = 23;
  vtkSmartPointer<vtkImageData> image = MakeImage(w, h, 1, half);
  const std::string path = TemporaryPath(std::string(label) + ".exr");
  Writer writer;
  if (!Write(image, path, half, writer))
  {
    return;
  }

  Reader reader;
  EXPECT(reader->CanReadFile(path.c_str()) == 3, label << ": CanReadFile of a written file");
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  int whole[6];
  reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  EXPECT(whole[0] == 0 && whole[1] == w - 1 && whole[2] == 0 && whole[3] == h - 1 &&
      whole[4] == 0 && whole[5] == 0,
    label << ": whole extent after UpdateInformation");
  vtkImageData* output = Read(reader, path, label + std::string(": reading reported: "));
  int dims[3];
  output->GetDimensions(dims);
  EXPECT(dims[0] == w && dims[1] == h && dims[2] == 1,
    label << ": dimensions " << dims[0] << " x " << dims[1] << " x " << dims[2]);
  vtkFloatArray* rgba = GetFloatArray(output, "RGBA");
  vtkFloatArray* error = GetFloatArray(output, "error");
  EXPECT(rgba && rgba->GetNumberOfComponents() == 4, label << ": no 4-component RGBA array");
  EXPECT(error && error->GetNumberOfComponents() == 1, label << ": no 1-component error array");
  EXPECT(output->GetPointData()->GetScalars() == rgba, label << ": RGBA is not the active scalars");
  EXPECT(output->GetPointData()->GetNumberOfArrays() == 2,
    label << ": " << output->GetPointData()->GetNumberOfArrays() << " arrays");
  EXPECT(reader->GetNumberOfChannels() == 5,
    label << ": " << reader->GetNumberOfChannels() << " channels instead of A, B, G, R, error");
  if (!rgba || !error || dims[0] != w || dims[1] != h)
  {
    return;
  }

  // Row order: the VTK image's bottom-left pixel stays the bottom-left.
  const float* bottomLeft = static_cast<float*>(output->GetScalarPointer(0, 0, 0));
  const float* topLeft = static_cast<float*>(output->GetScalarPointer(0, h - 1, 0));
  EXPECT(bottomLeft[0] == 1 && bottomLeft[1] == 2 && bottomLeft[2] == 3 && bottomLeft[3] == 4,
    label << ": bottom-left pixel moved");
  EXPECT(topLeft[0] == 5 && topLeft[1] == 6 && topLeft[2] == 7 && topLeft[3] == 8,
    label << ": top-left pixel moved");

  vtkFloatArray* inRGBA = GetFloatArray(image, "RGBA");
  vtkFloatArray* inError = GetFloatArray(image, "error");
  const vtkIdType n = image->GetNumberOfPoints();
  if (!half)
  {
    EXPECT(std::memcmp(rgba->GetPointer(0), inRGBA->GetPointer(0), sizeof(float) * 4 * n) == 0,
      "float: RGBA not bitwise equal");
    EXPECT(std::memcmp(error->GetPointer(0), inError->GetPointer(0), sizeof(float) * n) == 0,
      "float: error not bitwise equal");
    return;
  }
  const double tolerance = std::ldexp(1.0, -11);
  int bad = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 5; ++c)
    {
      const double expected = c < 4 ? inRGBA->GetTypedComponent(i, c) : inError->GetValue(i);
      const double actual = c < 4 ? rgba->GetTypedComponent(i, c) : error->GetValue(i);
      if (!(std::fabs(actual - expected) <= tolerance * std::fabs(expected) + 6e-8) && bad++ < 5)
      {
        PiecewiseTest::Check(false, "half: point " + std::to_string(i) + " component " + std::to_string(c) + ": " +
          std::to_string(actual) + " instead of " + std::to_string(expected));
      }
    }
  }
  EXPECT(bad == 0, "half: " << bad << " values outside half precision");
}

//------------------------------------------------------------------------------
// Channel naming and type conversion: a 3-component double array (active
// scalars) as R, G, B; a 2-component int array as "vec.0", "vec.1"; an
// unsigned char array "Y" scaled to [0, 1].
void TestChannelNaming()
{
  const int w = 4;
  const int h = 3;
  vtkNew<vtkImageData> image;
  image->SetExtent(0, w - 1, 0, h - 1, 0, 0);
  const vtkIdType n = w * h;
  vtkNew<vtkDoubleArray> colour;
  colour->SetName("colour");
  colour->SetNumberOfComponents(3);
  colour->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> vec;
  vec->SetName("vec");
  vec->SetNumberOfComponents(2);
  vec->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> y;
  y->SetName("Y");
  y->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      colour->SetTypedComponent(i, c, 0.25 * static_cast<double>(i) - c); // exact in float
    }
    vec->SetTypedComponent(i, 0, static_cast<int>(i) * 1000 - 5000);
    vec->SetTypedComponent(i, 1, -static_cast<int>(i));
    y->SetValue(i, static_cast<unsigned char>(i * 20));
  }
  image->GetPointData()->SetScalars(colour);
  image->GetPointData()->AddArray(vec);
  image->GetPointData()->AddArray(y);
  vtkNew<vtkStringArray> labels; // not numeric: skipped with a warning
  labels->SetName("labels");
  labels->SetNumberOfValues(n);
  image->GetPointData()->AddArray(labels);

  const std::string path = TemporaryPath("naming.exr");
  Writer writer;
  if (!Write(image, path, false, writer))
  {
    return;
  }
  Reader reader;
  vtkImageData* output = Read(reader, path, "naming: ");
  std::string channels;
  for (int c = 0; c < reader->GetNumberOfChannels(); ++c)
  {
    channels += std::string(c ? " " : "") + reader->GetChannelName(c);
  }
  EXPECT(channels == "B G R Y vec.0 vec.1", "naming: channels \"" << channels << "\"");
  vtkFloatArray* rgba = GetFloatArray(output, "RGBA");
  vtkFloatArray* vec0 = GetFloatArray(output, "vec.0");
  vtkFloatArray* vec1 = GetFloatArray(output, "vec.1");
  vtkFloatArray* luminance = GetFloatArray(output, "Y");
  EXPECT(rgba && vec0 && vec1 && luminance, "naming: arrays RGBA, vec.0, vec.1, Y expected");
  if (!rgba || !vec0 || !vec1 || !luminance || output->GetNumberOfPoints() != n)
  {
    return;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT(rgba->GetTypedComponent(i, c) == static_cast<float>(colour->GetTypedComponent(i, c)),
        "naming: RGB of point " << i);
    }
    EXPECT(rgba->GetTypedComponent(i, 3) == 1.0f, "naming: A of an RGB file is not 1");
    EXPECT(vec0->GetValue(i) == static_cast<float>(vec->GetTypedComponent(i, 0)) &&
        vec1->GetValue(i) == static_cast<float>(vec->GetTypedComponent(i, 1)),
      "naming: vec of point " << i);
    EXPECT(luminance->GetValue(i) == static_cast<float>(y->GetValue(i) / 255.0),
      "naming: Y of point " << i << " is " << luminance->GetValue(i));
  }
}

//------------------------------------------------------------------------------
void TestAttributes()
{
  vtkSmartPointer<vtkImageData> image = MakeImage(5, 4, 1, false);
  const std::string path = TemporaryPath("attributes.exr");
  vtkNew<vtkCamera> camera;
  camera->SetPosition(1.5, -2.25, 10.125);
  camera->SetFocalPoint(0.1, 0.2, 0.3);
  camera->SetViewUp(0.0, 0.6, 0.8);
  camera->SetViewAngle(35.5);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(3.25);
  Writer writer;
  writer->SetIntegratorName("vtkPiecewiseLinearIntegrator");
  writer->SetCamera(camera);
  writer->AddStringAttribute("piecewise:scene", "first");
  writer->AddStringAttribute("piecewise:scene", "tetrahedra");
  writer->AddStringAttribute("comments", "written by TestOpenEXRReaderWriter");
  EXPECT(writer->GetNumberOfStringAttributes() == 2, "AddStringAttribute did not replace");
  if (!Write(image, path, false, writer))
  {
    return;
  }

  Reader reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  reader.NoErrors("attributes: reading reported: ");
  EXPECT(std::string(reader->GetIntegratorName()) == "vtkPiecewiseLinearIntegrator",
    "integrator name: \"" << reader->GetIntegratorName() << "\"");
  EXPECT(std::string(reader->GetStringAttribute("piecewise:scene")) == "tetrahedra",
    "piecewise:scene: \"" << reader->GetStringAttribute("piecewise:scene") << "\"");
  EXPECT(
    std::string(reader->GetStringAttribute("comments")) == "written by TestOpenEXRReaderWriter",
    "comments attribute");
  EXPECT(std::string(reader->GetStringAttribute("no such attribute")).empty(),
    "an absent attribute is not \"\"");
  // At least ours (OpenEXR may add its own, such as "type").
  int ours = 0;
  for (int a = 0; a < reader->GetNumberOfStringAttributes(); ++a)
  {
    const std::string name = reader->GetStringAttributeName(a);
    ours += name == "comments" || name == "piecewise:integrator" || name == "piecewise:scene";
  }
  EXPECT(ours == 3, ours << " of the 3 string attributes listed");

  vtkNew<vtkCamera> read;
  EXPECT(reader->HasCamera(), "no camera in the header");
  EXPECT(reader->GetCamera(read), "GetCamera returned false");
  for (int k = 0; k < 3; ++k)
  {
    EXPECT(read->GetPosition()[k] == camera->GetPosition()[k], "camera position " << k);
    EXPECT(read->GetFocalPoint()[k] == camera->GetFocalPoint()[k], "camera focal point " << k);
    EXPECT(read->GetViewUp()[k] == camera->GetViewUp()[k], "camera view up " << k);
  }
  EXPECT(read->GetViewAngle() == 35.5, "camera view angle " << read->GetViewAngle());
  EXPECT(read->GetParallelProjection() == 1, "camera parallel projection");
  EXPECT(read->GetParallelScale() == 3.25, "camera parallel scale " << read->GetParallelScale());

  // A file without them: empty strings, no camera.
  const std::string plain = TemporaryPath("plain.exr");
  Writer plainWriter;
  if (Write(image, plain, false, plainWriter))
  {
    reader->SetFileName(plain.c_str());
    reader->UpdateInformation();
    EXPECT(std::string(reader->GetIntegratorName()).empty(), "integrator name of a plain file");
    EXPECT(!reader->HasCamera() && !reader->GetCamera(read), "camera of a plain file");
  }

  // exrheader (package openexr) must accept the file and see our attributes.
  if (!FileExists("/usr/bin/exrheader"))
  {
    std::cout << "exrheader not found: skipped that check" << std::endl;
    return;
  }
  const std::string listing = TemporaryPath("exrheader.txt");
  const std::string command = "/usr/bin/exrheader '" + path + "' > '" + listing + "' 2>&1";
  const int status = std::system(command.c_str());
  EXPECT(status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0,
    "exrheader failed (status " << status << ")");
  const std::string text = ReadAll(listing);
  for (const char* channel : { "R", "G", "B", "A" })
  {
    EXPECT(text.find(std::string(" ") + channel + ", 32-bit floating-point") != std::string::npos,
      "exrheader does not list a float channel " << channel << ":\n"
                                                 << text);
  }
  EXPECT(text.find("piecewise:integrator") != std::string::npos &&
      text.find("vtkPiecewiseLinearIntegrator") != std::string::npos,
    "exrheader does not show piecewise:integrator:\n"
      << text);
}

//------------------------------------------------------------------------------
// A minimal uncompressed scanline OpenEXR file, made byte by byte, so that
// the reader's row order and data window handling are checked
// independently of the writer.
void PutInt(std::string& s, int32_t v)
{
  const uint32_t u = static_cast<uint32_t>(v);
  for (int b = 0; b < 4; ++b)
  {
    s.push_back(static_cast<char>((u >> (8 * b)) & 0xff));
  }
}

void PutFloat(std::string& s, float v)
{
  uint32_t u;
  std::memcpy(&u, &v, 4);
  PutInt(s, static_cast<int32_t>(u));
}

void PutAttribute(std::string& s, const char* name, const char* type, const std::string& value)
{
  s += name;
  s.push_back('\0');
  s += type;
  s.push_back('\0');
  PutInt(s, static_cast<int32_t>(value.size()));
  s += value;
}

// Value of channel c (0 B, 1 G, 2 R, 3 Y) at file pixel (x, y).
float HandMadeValue(int c, int x, int y)
{
  return static_cast<float>(100 * c + 10 * y + x);
}

std::string HandMadeFile(int xMin, int yMin, int w, int h)
{
  const char* const channels[4] = { "B", "G", "R", "Y" }; // sorted, as EXR stores them
  std::string s;
  PutInt(s, 20000630); // magic 76 2f 31 01
  PutInt(s, 2);        // version 2, scanline
  std::string list;
  for (const char* name : channels)
  {
    list += name;
    list.push_back('\0');
    PutInt(list, 2); // FLOAT
    PutInt(list, 0); // pLinear and reserved bytes
    PutInt(list, 1); // xSampling
    PutInt(list, 1); // ySampling
  }
  list.push_back('\0');
  PutAttribute(s, "channels", "chlist", list);
  PutAttribute(s, "compression", "compression", std::string(1, '\0'));
  std::string box;
  PutInt(box, xMin);
  PutInt(box, yMin);
  PutInt(box, xMin + w - 1);
  PutInt(box, yMin + h - 1);
  PutAttribute(s, "dataWindow", "box2i", box);
  PutAttribute(s, "displayWindow", "box2i", box);
  PutAttribute(s, "lineOrder", "lineOrder", std::string(1, '\0'));
  std::string one;
  PutFloat(one, 1.0f);
  PutAttribute(s, "pixelAspectRatio", "float", one);
  std::string centre;
  PutFloat(centre, 0.0f);
  PutFloat(centre, 0.0f);
  PutAttribute(s, "screenWindowCenter", "v2f", centre);
  PutAttribute(s, "screenWindowWidth", "float", one);
  s.push_back('\0');
  // Offset table (one scanline per chunk), then the chunks.
  const size_t chunkSize = 8 + 4 * 4 * static_cast<size_t>(w);
  const size_t first = s.size() + 8 * static_cast<size_t>(h);
  for (int r = 0; r < h; ++r)
  {
    const uint64_t offset = first + r * chunkSize;
    PutInt(s, static_cast<int32_t>(offset & 0xffffffffu));
    PutInt(s, static_cast<int32_t>(offset >> 32));
  }
  for (int r = 0; r < h; ++r)
  {
    PutInt(s, yMin + r);
    PutInt(s, 4 * 4 * w);
    for (int c = 0; c < 4; ++c)
    {
      for (int x = 0; x < w; ++x)
      {
        PutFloat(s, HandMadeValue(c, x, r));
      }
    }
  }
  return s;
}

void TestHandMadeFile()
{
  const int w = 3;
  const int h = 2;
  const std::string path = TemporaryPath("handmade.exr");
  WriteAll(path, HandMadeFile(5, 7, w, h));
  Reader reader;
  vtkImageData* output = Read(reader, path, "hand-made file: ");
  int extent[6];
  output->GetExtent(extent);
  EXPECT(extent[0] == 0 && extent[1] == w - 1 && extent[2] == 0 && extent[3] == h - 1 &&
      extent[4] == 0 && extent[5] == 0,
    "hand-made file: extent " << extent[0] << " " << extent[1] << " " << extent[2] << " "
                              << extent[3] << " " << extent[4] << " " << extent[5]);
  double origin[3];
  output->GetOrigin(origin);
  EXPECT(origin[0] == 0 && origin[1] == 0 && origin[2] == 0, "hand-made file: origin not 0");
  vtkFloatArray* rgba = GetFloatArray(output, "RGBA");
  vtkFloatArray* y = GetFloatArray(output, "Y");
  EXPECT(rgba && rgba->GetNumberOfComponents() == 4, "hand-made file: no RGBA from R, G, B");
  EXPECT(y && y->GetNumberOfComponents() == 1, "hand-made file: no Y array");
  if (!rgba || !y || extent[1] != w - 1 || extent[3] != h - 1)
  {
    return;
  }
  for (int j = 0; j < h; ++j)
  {
    const int row = h - 1 - j; // file scanline 0 is the top
    for (int i = 0; i < w; ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * w + i;
      const float expected[5] = { HandMadeValue(2, i, row), HandMadeValue(1, i, row),
        HandMadeValue(0, i, row), 1.0f, HandMadeValue(3, i, row) };
      const float actual[5] = { rgba->GetTypedComponent(id, 0), rgba->GetTypedComponent(id, 1),
        rgba->GetTypedComponent(id, 2), rgba->GetTypedComponent(id, 3), y->GetValue(id) };
      for (int c = 0; c < 5; ++c)
      {
        EXPECT(actual[c] == expected[c],
          "hand-made file: pixel (" << i << ", " << j << ") value " << c << " is " << actual[c]
                                    << " instead of " << expected[c]);
      }
    }
  }
}

//------------------------------------------------------------------------------
void ExpectUnreadable(const std::string& path, const char* what, bool exrMagic)
{
  Reader reader;
  if (!exrMagic)
  {
    EXPECT(reader->CanReadFile(path.c_str()) == 0, what << ": CanReadFile is not 0");
  }
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  if (!exrMagic)
  {
    int whole[6];
    reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    EXPECT(whole[1] < whole[0] || whole[3] < whole[2] || whole[5] < whole[4],
      what << ": whole extent not empty");
  }
  reader->Update();
  EXPECT(reader.Errors->Count > 0, what << ": no error reported");
  EXPECT(reader->GetErrorCode() != vtkErrorCode::NoError, what << ": no error code");
  EXPECT(reader->GetOutput()->GetNumberOfPoints() == 0,
    what << ": " << reader->GetOutput()->GetNumberOfPoints() << " points");
  // Reading again must not crash or change the outcome.
  reader->Modified();
  reader->Update();
  EXPECT(reader->GetOutput()->GetNumberOfPoints() == 0, what << ": points on a second read");
}

void TestJunk()
{
  ExpectUnreadable(TemporaryPath("missing.exr"), "missing file", false);

  const std::string empty = TemporaryPath("empty.exr");
  WriteAll(empty, "");
  ExpectUnreadable(empty, "empty file", false);

  const std::string text = TemporaryPath("text.exr");
  WriteAll(text, "This is not an OpenEXR image, only some text renamed .exr.\n");
  ExpectUnreadable(text, "text file", false);

  const std::string magicOnly = TemporaryPath("magic.exr");
  WriteAll(magicOnly, std::string("\x76\x2f\x31\x01\x02\x00\x00\x00garbage garbage", 23));
  ExpectUnreadable(magicOnly, "magic number then garbage", true);

  // Truncated copies (first half) of a written file and of the hand-made one.
  vtkSmartPointer<vtkImageData> image = MakeImage(37, 23, 1, false);
  const std::string valid = TemporaryPath("valid.exr");
  Writer writer;
  if (Write(image, valid, false, writer))
  {
    const std::string bytes = ReadAll(valid);
    const std::string truncated = TemporaryPath("truncated.exr");
    WriteAll(truncated, bytes.substr(0, bytes.size() / 2));
    ExpectUnreadable(truncated, "truncated file", true);

    // Damaged compressed data: an error and no points, or an image of the
    // right size; never a crash.
    std::string damaged = bytes;
    for (size_t i = damaged.size() / 2; i < damaged.size(); i += 7)
    {
      damaged[i] = static_cast<char>(damaged[i] ^ 0x5a);
    }
    const std::string damagedPath = TemporaryPath("damaged.exr");
    WriteAll(damagedPath, damaged);
    Reader reader;
    reader->SetFileName(damagedPath.c_str());
    reader->Update();
    const vtkIdType points = reader->GetOutput()->GetNumberOfPoints();
    EXPECT(reader.Errors->Count > 0 ? points == 0 : points == 37 * 23,
      "damaged file: " << reader.Errors->Count << " errors and " << points << " points");
  }
  const std::string handMade = HandMadeFile(0, 0, 16, 16);
  const std::string truncatedHandMade = TemporaryPath("truncated-handmade.exr");
  WriteAll(truncatedHandMade, handMade.substr(0, handMade.size() / 2));
  ExpectUnreadable(truncatedHandMade, "truncated uncompressed file", true);

  // No file name at all.
  Reader reader;
  reader->Update();
  EXPECT(reader.Errors->Count > 0, "reader without a file name: no error");
  EXPECT(reader->GetOutput()->GetNumberOfPoints() == 0, "reader without a file name: points");
  EXPECT(reader->CanReadFile(nullptr) == 0, "CanReadFile(nullptr)");
  EXPECT(std::string(reader->GetFileExtensions()) == ".exr", "GetFileExtensions");
  EXPECT(reader->GetDescriptiveName() != nullptr, "GetDescriptiveName");
}

//------------------------------------------------------------------------------
void TestWriterErrors()
{
  vtkSmartPointer<vtkImageData> image = MakeImage(4, 4, 1, false);
  {
    Writer writer;
    const unsigned long code = WriteFails(writer, image, "", "writer without a file name");
    EXPECT(code == vtkErrorCode::NoFileNameError, "writer without a file name: error code " << code);
  }
  {
    Writer writer;
    const std::string path = TemporaryPath("no-input.exr");
    WriteFails(writer, nullptr, path, "writer without input");
    EXPECT(!FileExists(path), "writer without input: a file was created");
  }
  {
    // A directory that does not exist (root may write anywhere else).
    const std::string path = TemporaryPath("no-such-directory") + "/image.exr";
    Writer writer;
    const unsigned long code = WriteFails(writer, image, path, "writer into a missing directory");
    EXPECT(code == vtkErrorCode::CannotOpenFileError,
      "writer into a missing directory: error code " << code);
    EXPECT(!FileExists(path), "writer into a missing directory: a file exists");
  }
  {
    // An attribute clashing with a standard one fails before the file exists.
    const std::string path = TemporaryPath("clash.exr");
    Writer writer;
    writer->AddStringAttribute("channels", "not a channel list");
    WriteFails(writer, image, path, "attribute named channels");
    EXPECT(!FileExists(path), "attribute named channels: a file was left");
  }
  {
    // Nothing to write.
    vtkNew<vtkImageData> bare;
    bare->SetExtent(0, 3, 0, 3, 0, 0);
    const std::string path = TemporaryPath("bare.exr");
    Writer writer;
    WriteFails(writer, bare, path, "image without arrays");
    EXPECT(!FileExists(path), "image without arrays: a file was created");
  }
}

//------------------------------------------------------------------------------
// A 3-D input: the first slice is written, with one warning.
void TestVolumeInput()
{
  vtkSmartPointer<vtkImageData> volume = MakeImage(6, 5, 3, false);
  const std::string path = TemporaryPath("volume.exr");
  Writer writer;
  RunWriter(writer, volume, path);
  writer->Write();
  writer.NoErrors("3-D input: ");
  EXPECT(writer.Warnings->Count == 1,
    "3-D input: " << writer.Warnings->Count << " warnings instead of 1");

  Reader reader;
  vtkImageData* output = Read(reader, path, "3-D input: reading reported: ");
  int dims[3];
  output->GetDimensions(dims);
  EXPECT(dims[0] == 6 && dims[1] == 5 && dims[2] == 1, "3-D input: slice dimensions");
  vtkFloatArray* rgba = GetFloatArray(output, "RGBA");
  vtkFloatArray* inRGBA = GetFloatArray(volume, "RGBA");
  EXPECT(rgba && rgba->GetNumberOfTuples() == 30 &&
      std::memcmp(rgba->GetPointer(0), inRGBA->GetPointer(0), sizeof(float) * 4 * 30) == 0,
    "3-D input: the first slice was not written");
}

//------------------------------------------------------------------------------
// A render window's image through vtkWindowToImageFilter (unsigned char RGBA
// in VTK 9.1, written as floats in [0, 1]).
void TestRenderWindow()
{
  const double background[3] = { 0.2, 0.4, 0.6 };
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(background[0], background[1], background[2]);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(32, 32);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGBA();
  grab->ReadFrontBufferOff();
  const std::string path = TemporaryPath("window.exr");
  Writer writer;
  writer->SetInputConnection(grab->GetOutputPort());
  RunWriter(writer, nullptr, path);
  writer.NoErrors("render window: writing reported: ");

  Reader reader;
  vtkImageData* output = Read(reader, path, "render window: reading reported: ");
  int dims[3];
  output->GetDimensions(dims);
  EXPECT(dims[0] == 32 && dims[1] == 32, "render window: " << dims[0] << " x " << dims[1]);
  vtkFloatArray* rgba = GetFloatArray(output, "RGBA");
  EXPECT(rgba != nullptr, "render window: no RGBA");
  if (!rgba || dims[0] != 32 || dims[1] != 32)
  {
    return;
  }
  const int pixels[3][2] = { { 0, 0 }, { 16, 16 }, { 31, 31 } };
  for (const auto& p : pixels)
  {
    const vtkIdType id = static_cast<vtkIdType>(p[1]) * 32 + p[0];
    for (int c = 0; c < 3; ++c)
    {
      const double value = rgba->GetTypedComponent(id, c);
      EXPECT(std::fabs(value - background[c]) <= 1.0 / 255.0 + 1e-6,
        "render window: pixel (" << p[0] << ", " << p[1] << ") component " << c << " is " << value
                                 << " instead of " << background[c]);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
int TestOpenEXRReaderWriter(int, char*[])
{
  TestRoundTrip(false);
  TestRoundTrip(true);
  TestChannelNaming();
  TestAttributes();
  TestHandMadeFile();
  TestJunk();
  TestWriterErrors();
  TestVolumeInput();
  // Last, after a clean-up: without a display it aborts.
  RemoveTemporaryFiles();
  TestRenderWindow();
  RemoveTemporaryFiles();
  return PiecewiseTest::Result();
}
