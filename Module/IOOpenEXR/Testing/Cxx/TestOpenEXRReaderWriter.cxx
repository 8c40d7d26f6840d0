// Tests vtkOpenEXRWriter and vtkOpenEXRReader on images the writer makes:
// float and half round trips (values, dimensions, row order), channel naming
// and type conversion, header attributes (integrator, camera, strings) and
// exrheader's view of a written file, a 3-D input, and a render window saved
// through vtkWindowToImageFilter. The reader's own handling of files it did
// not write, and errors, are TestOpenEXRFiles.

#include "OpenEXRTestHelpers.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include <sys/wait.h>

namespace
{
using namespace OpenEXRTest;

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
  TestVolumeInput();
  // Last, after a clean-up: without a display it aborts.
  RemoveTemporaryFiles();
  TestRenderWindow();
  RemoveTemporaryFiles();
  return PiecewiseTest::Result();
}
