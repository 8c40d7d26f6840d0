// Tests vtkOpenEXRReader on files vtkOpenEXRWriter did not make, and both on
// bad input: a hand-made uncompressed scanline file (the reader's row order
// and data window, independently of the writer), junk files (missing, empty,
// text, magic only, truncated, damaged), and the writer's errors (no file
// name, no input, a missing directory, a reserved attribute name, no arrays).

#include "OpenEXRTestHelpers.h"

#include "vtkErrorCode.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cstdint>
#include <cstring>
#include <string>

namespace
{
using namespace OpenEXRTest;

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
} // namespace

//------------------------------------------------------------------------------
int TestOpenEXRFiles(int, char*[])
{
  TestHandMadeFile();
  TestJunk();
  TestWriterErrors();
  RemoveTemporaryFiles();
  return PiecewiseTest::Result();
}
