#include "vtkOpenEXRReader.h"
#include "vtkOpenEXRInternals.h"

#include "vtkCamera.h"
#include "vtkDataObject.h"
#include "vtkErrorCode.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <ImathBox.h>
#include <ImathVec.h>
#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfStringAttribute.h>
#include <ImfVecAttribute.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <fstream>
#include <map>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using vtkOpenEXRInternals::CurrentExceptionMessage;

// 0 if fname cannot be opened, 1 if it is not OpenEXR, 2 if it is.
int ProbeFile(const char* fname)
{
  std::ifstream in(fname, std::ios::in | std::ios::binary);
  if (!in)
  {
    return 0;
  }
  unsigned char magic[4] = { 0, 0, 0, 0 };
  in.read(reinterpret_cast<char*>(magic), 4);
  const bool exr = in.gcount() == 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 &&
    magic[3] == 0x01;
  return exr ? 2 : 1;
}

bool FindVector(const Imf::Header& header, const char* name, double out[3])
{
  if (const auto* d = header.findTypedAttribute<Imf::V3dAttribute>(name))
  {
    const Imath::V3d& v = d->value();
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
    return true;
  }
  if (const auto* f = header.findTypedAttribute<Imf::V3fAttribute>(name))
  {
    const Imath::V3f& v = f->value();
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
    return true;
  }
  return false;
}

bool FindScalar(const Imf::Header& header, const char* name, double& out)
{
  if (const auto* d = header.findTypedAttribute<Imf::DoubleAttribute>(name))
  {
    out = d->value();
    return true;
  }
  if (const auto* f = header.findTypedAttribute<Imf::FloatAttribute>(name))
  {
    out = f->value();
    return true;
  }
  if (const auto* i = header.findTypedAttribute<Imf::IntAttribute>(name))
  {
    out = i->value();
    return true;
  }
  return false;
}

bool IsColourChannel(const std::string& name)
{
  return name == "R" || name == "G" || name == "B" || name == "A";
}

// A float array of n tuples whose allocation failure is an exception we
// report, not an error message printed by the array itself.
vtkSmartPointer<vtkFloatArray> NewFloatArray(const char* name, int components, vtkIdType n)
{
  const size_t count = static_cast<size_t>(n) * static_cast<size_t>(components);
  float* values = new (std::nothrow) float[count];
  if (!values)
  {
    throw std::bad_alloc();
  }
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetArray(
    values, static_cast<vtkIdType>(count), 0, vtkAbstractArray::VTK_DATA_ARRAY_DELETE);
  return array;
}

// VTK row 0 is the bottom: reverse the rows read top down.
void FlipRows(float* values, vtkIdType rowLength, vtkIdType rows)
{
  for (vtkIdType r = 0; r < rows / 2; ++r)
  {
    float* top = values + r * rowLength;
    std::swap_ranges(top, top + rowLength, values + (rows - 1 - r) * rowLength);
  }
}
} // namespace

//------------------------------------------------------------------------------
class vtkOpenEXRReader::vtkInternals
{
public:
  void Reset()
  {
    this->Valid = false;
    this->Width = 0;
    this->Height = 0;
    this->HasRGBA = false;
    this->StringAttributes.clear();
    this->Channels.clear();
    this->Usable.clear();
    this->HasCameraVectors = false;
    this->HasViewAngle = false;
    this->HasParallelProjection = false;
    this->HasParallelScale = false;
  }

  bool Valid = false;
  int Width = 0;
  int Height = 0;
  bool HasRGBA = false;
  std::map<std::string, std::string> StringAttributes;
  std::vector<std::string> Channels; // all, in file order
  std::vector<std::string> Usable;   // not subsampled
  bool HasCameraVectors = false;
  double Position[3] = { 0, 0, 0 };
  double FocalPoint[3] = { 0, 0, 0 };
  double ViewUp[3] = { 0, 0, 0 };
  bool HasViewAngle = false;
  double ViewAngle = 0;
  bool HasParallelProjection = false;
  double ParallelProjection = 0;
  bool HasParallelScale = false;
  double ParallelScale = 0;
};

vtkStandardNewMacro(vtkOpenEXRReader);

//------------------------------------------------------------------------------
vtkOpenEXRReader::vtkOpenEXRReader()
  : Internals(new vtkInternals)
{
  this->DataScalarType = VTK_FLOAT;
  this->NumberOfScalarComponents = 4;
  this->FileDimensionality = 2;
}

//------------------------------------------------------------------------------
vtkOpenEXRReader::~vtkOpenEXRReader()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
int vtkOpenEXRReader::CanReadFile(const char* fname)
{
  return (fname && ProbeFile(fname) == 2) ? 3 : 0;
}

//------------------------------------------------------------------------------
const char* vtkOpenEXRReader::GetStringAttribute(const char* name)
{
  if (!name)
  {
    return "";
  }
  auto it = this->Internals->StringAttributes.find(name);
  return it == this->Internals->StringAttributes.end() ? "" : it->second.c_str();
}

//------------------------------------------------------------------------------
int vtkOpenEXRReader::GetNumberOfStringAttributes()
{
  return static_cast<int>(this->Internals->StringAttributes.size());
}

//------------------------------------------------------------------------------
const char* vtkOpenEXRReader::GetStringAttributeName(int index)
{
  if (index < 0 || index >= this->GetNumberOfStringAttributes())
  {
    return nullptr;
  }
  auto it = this->Internals->StringAttributes.begin();
  std::advance(it, index);
  return it->first.c_str();
}

//------------------------------------------------------------------------------
int vtkOpenEXRReader::GetNumberOfChannels()
{
  return static_cast<int>(this->Internals->Channels.size());
}

//------------------------------------------------------------------------------
const char* vtkOpenEXRReader::GetChannelName(int index)
{
  if (index < 0 || index >= this->GetNumberOfChannels())
  {
    return nullptr;
  }
  return this->Internals->Channels[index].c_str();
}

//------------------------------------------------------------------------------
bool vtkOpenEXRReader::HasCamera()
{
  return this->Internals->HasCameraVectors;
}

//------------------------------------------------------------------------------
bool vtkOpenEXRReader::GetCamera(vtkCamera* camera)
{
  const vtkInternals& in = *this->Internals;
  if (!camera || !in.HasCameraVectors)
  {
    return false;
  }
  camera->SetPosition(in.Position);
  camera->SetFocalPoint(in.FocalPoint);
  camera->SetViewUp(in.ViewUp);
  if (in.HasViewAngle)
  {
    camera->SetViewAngle(in.ViewAngle);
  }
  if (in.HasParallelProjection)
  {
    camera->SetParallelProjection(in.ParallelProjection != 0 ? 1 : 0);
  }
  if (in.HasParallelScale)
  {
    camera->SetParallelScale(in.ParallelScale);
  }
  return true;
}

//------------------------------------------------------------------------------
// Always returns 1: a bad file gives an empty whole extent, reported here
// (so observers of the reader see it) rather than by the executive.
int vtkOpenEXRReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkInternals& in = *this->Internals;
  in.Reset();

  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
  }
  else
  {
    const int probe = ProbeFile(this->FileName);
    if (probe == 0)
    {
      vtkErrorMacro(<< "Cannot open " << this->FileName);
      this->SetErrorCode(vtkErrorCode::FileNotFoundError);
    }
    else if (probe == 1)
    {
      vtkErrorMacro(<< this->FileName << " is not an OpenEXR file (no magic number).");
      this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    }
    else
    {
      try
      {
        Imf::InputFile file(this->FileName);
        const Imf::Header& header = file.header();
        const Imath::Box2i& window = header.dataWindow();
        const int64_t width = int64_t(window.max.x) - window.min.x + 1;
        const int64_t height = int64_t(window.max.y) - window.min.y + 1;
        // vtkIdType point ids and int extents must hold the image.
        if (width < 1 || height < 1 || width * height > (int64_t(1) << 31))
        {
          throw std::runtime_error("unsupported data window size");
        }
        in.Width = static_cast<int>(width);
        in.Height = static_cast<int>(height);

        for (auto it = header.channels().begin(); it != header.channels().end(); ++it)
        {
          in.Channels.emplace_back(it.name());
          if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
          {
            vtkWarningMacro(<< "Channel " << it.name() << " is subsampled: skipped.");
            continue;
          }
          in.Usable.emplace_back(it.name());
          const std::string name = it.name();
          if (name == "R" || name == "G" || name == "B")
          {
            in.HasRGBA = true;
          }
        }

        for (auto it = header.begin(); it != header.end(); ++it)
        {
          if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
          {
            in.StringAttributes[it.name()] = s->value();
          }
        }
        in.HasCameraVectors = FindVector(header, "piecewise:cameraPosition", in.Position) &&
          FindVector(header, "piecewise:cameraFocalPoint", in.FocalPoint) &&
          FindVector(header, "piecewise:cameraViewUp", in.ViewUp);
        in.HasViewAngle = FindScalar(header, "piecewise:cameraViewAngle", in.ViewAngle);
        in.HasParallelProjection =
          FindScalar(header, "piecewise:cameraParallelProjection", in.ParallelProjection);
        in.HasParallelScale = FindScalar(header, "piecewise:cameraParallelScale", in.ParallelScale);
        in.Valid = true;
      }
      catch (...)
      {
        in.Reset();
        vtkErrorMacro(<< "Cannot read the OpenEXR header of " << this->FileName << ": "
                      << CurrentExceptionMessage());
        this->SetErrorCode(vtkErrorCode::FileFormatError);
      }
    }
  }

  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  if (in.Valid)
  {
    extent[1] = in.Width - 1;
    extent[3] = in.Height - 1;
    extent[5] = 0;
  }
  std::copy(extent, extent + 6, this->DataExtent);
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  std::copy(origin, origin + 3, this->DataOrigin);
  std::copy(spacing, spacing + 3, this->DataSpacing);
  this->DataScalarType = VTK_FLOAT;
  this->NumberOfScalarComponents = (in.HasRGBA || !in.Valid) ? 4 : 1;

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, this->NumberOfScalarComponents);
  return 1;
}

//------------------------------------------------------------------------------
// Replaces vtkImageAlgorithm's, which would clear the error code set by
// RequestInformation and turn a reported error into a pipeline failure
// (printed by the executive, not seen by observers of the reader).
int vtkOpenEXRReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!output)
  {
    return 1;
  }
  output->Initialize();
  output->SetExtent(0, -1, 0, -1, 0, -1);
  vtkInternals& in = *this->Internals;
  if (!in.Valid)
  {
    // Already reported by RequestInformation.
    return 1;
  }

  try
  {
    Imf::InputFile file(this->FileName);
    const Imath::Box2i& window = file.header().dataWindow();
    if (window.max.x - window.min.x + 1 != in.Width || window.max.y - window.min.y + 1 != in.Height)
    {
      throw std::runtime_error("the data window changed since the header was read");
    }
    const vtkIdType width = in.Width;
    const vtkIdType height = in.Height;
    const vtkIdType n = width * height;

    Imf::FrameBuffer frameBuffer;
    vtkSmartPointer<vtkFloatArray> rgba;
    if (in.HasRGBA)
    {
      rgba = NewFloatArray("RGBA", 4, n);
      // Channels absent from the file keep these values.
      float* values = rgba->GetPointer(0);
      for (vtkIdType i = 0; i < n; ++i)
      {
        values[4 * i] = values[4 * i + 1] = values[4 * i + 2] = 0.0f;
        values[4 * i + 3] = 1.0f;
      }
      static const char* const names[4] = { "R", "G", "B", "A" };
      for (int c = 0; c < 4; ++c)
      {
        if (std::find(in.Usable.begin(), in.Usable.end(), names[c]) != in.Usable.end())
        {
          frameBuffer.insert(names[c],
            Imf::Slice::Make(Imf::FLOAT, values + c, window, 4 * sizeof(float),
              4 * sizeof(float) * static_cast<size_t>(width)));
        }
      }
    }
    std::vector<vtkSmartPointer<vtkFloatArray>> others;
    for (const std::string& name : in.Usable)
    {
      if (in.HasRGBA && IsColourChannel(name))
      {
        continue;
      }
      others.push_back(NewFloatArray(name.c_str(), 1, n));
      frameBuffer.insert(name,
        Imf::Slice::Make(Imf::FLOAT, others.back()->GetPointer(0), window, sizeof(float),
          sizeof(float) * static_cast<size_t>(width)));
    }

    file.setFrameBuffer(frameBuffer);
    file.readPixels(window.min.y, window.max.y);

    output->SetExtent(0, in.Width - 1, 0, in.Height - 1, 0, 0);
    output->SetOrigin(0.0, 0.0, 0.0);
    output->SetSpacing(1.0, 1.0, 1.0);
    vtkPointData* pd = output->GetPointData();
    if (rgba)
    {
      FlipRows(rgba->GetPointer(0), 4 * width, height);
      pd->SetScalars(rgba);
    }
    for (const auto& array : others)
    {
      FlipRows(array->GetPointer(0), width, height);
      if (pd->GetScalars())
      {
        pd->AddArray(array);
      }
      else
      {
        pd->SetScalars(array);
      }
    }
  }
  catch (...)
  {
    output->Initialize();
    output->SetExtent(0, -1, 0, -1, 0, -1);
    vtkErrorMacro(<< "Cannot read the pixels of " << this->FileName << ": "
                  << CurrentExceptionMessage());
    this->SetErrorCode(vtkErrorCode::FileFormatError);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkOpenEXRReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const vtkInternals& in = *this->Internals;
  os << indent << "Valid: " << (in.Valid ? "yes" : "no") << "\n";
  os << indent << "Size: " << in.Width << " x " << in.Height << "\n";
  os << indent << "Channels:";
  for (const std::string& name : in.Channels)
  {
    os << " " << name;
  }
  os << "\n";
  os << indent << "StringAttributes: " << in.StringAttributes.size() << "\n";
  for (const auto& attribute : in.StringAttributes)
  {
    os << indent.GetNextIndent() << attribute.first << " = " << attribute.second << "\n";
  }
  os << indent << "HasCamera: " << (in.HasCameraVectors ? "yes" : "no") << "\n";
}
