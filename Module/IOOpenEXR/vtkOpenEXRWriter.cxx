#include "vtkOpenEXRWriter.h"
#include "vtkOpenEXRInternals.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <ImathBox.h>
#include <ImathVec.h>
#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfVecAttribute.h>
#include <half.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{
using vtkOpenEXRInternals::CurrentExceptionMessage;

// One EXR channel: where its values come from.
struct ChannelSource
{
  std::string Name;
  vtkDataArray* Array;
  int Component;
};

// Copy one component of the first z slice into a top-to-bottom buffer.
template <typename T>
void FillChannel(const ChannelSource& source, const int extent[6], bool scale, T* out)
{
  const vtkIdType nx = extent[1] - extent[0] + 1;
  const vtkIdType ny = extent[3] - extent[2] + 1;
  for (vtkIdType row = 0; row < ny; ++row)
  {
    // EXR row 0 is the top, i.e. the last VTK row.
    const vtkIdType first = (ny - 1 - row) * nx;
    T* line = out + row * nx;
    for (vtkIdType i = 0; i < nx; ++i)
    {
      double value = source.Array->GetComponent(first + i, source.Component);
      if (scale)
      {
        value /= 255.0;
      }
      line[i] = T(static_cast<float>(value));
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
class vtkOpenEXRWriter::vtkInternals
{
public:
  // Insertion order is kept so headers are reproducible.
  std::vector<std::pair<std::string, std::string>> StringAttributes;
};

vtkStandardNewMacro(vtkOpenEXRWriter);
vtkCxxSetObjectMacro(vtkOpenEXRWriter, Camera, vtkCamera);

//------------------------------------------------------------------------------
vtkOpenEXRWriter::vtkOpenEXRWriter()
  : DataType(Float)
  , Compression(ZipCompression)
  , ScaleUnsignedChar(1)
  , IntegratorName(nullptr)
  , Camera(nullptr)
  , Internals(new vtkInternals)
{
  this->FileDimensionality = 2;
}

//------------------------------------------------------------------------------
vtkOpenEXRWriter::~vtkOpenEXRWriter()
{
  this->SetIntegratorName(nullptr);
  this->SetCamera(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkOpenEXRWriter::SetCompression(int compression)
{
  if (compression != NoCompression && compression != PizCompression)
  {
    compression = ZipCompression;
  }
  if (this->Compression != compression)
  {
    this->Compression = compression;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkOpenEXRWriter::AddStringAttribute(const char* name, const char* value)
{
  if (!name || !*name)
  {
    return;
  }
  const std::string text = value ? value : "";
  for (auto& attribute : this->Internals->StringAttributes)
  {
    if (attribute.first == name)
    {
      attribute.second = text;
      this->Modified();
      return;
    }
  }
  this->Internals->StringAttributes.emplace_back(name, text);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkOpenEXRWriter::ClearStringAttributes()
{
  if (!this->Internals->StringAttributes.empty())
  {
    this->Internals->StringAttributes.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkOpenEXRWriter::GetNumberOfStringAttributes()
{
  return static_cast<int>(this->Internals->StringAttributes.size());
}

//------------------------------------------------------------------------------
void vtkOpenEXRWriter::Write()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  // Checked here: the executive's own messages would not reach observers
  // of this writer.
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "Write: no FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    vtkErrorMacro(<< "Write: no input was set.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  // Always write, even if nothing changed.
  this->Modified();
  this->Update();
}

//------------------------------------------------------------------------------
int vtkOpenEXRWriter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!inInfo || !inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return 1;
  }
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  if (extent[5] > extent[4])
  {
    if (!this->WarnedAboutSlices)
    {
      vtkWarningMacro(<< "The input has " << (extent[5] - extent[4] + 1)
                      << " slices; only the first one is written.");
      this->WarnedAboutSlices = true;
    }
    extent[5] = extent[4];
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
// Always returns 1: failures are reported here with vtkErrorMacro (so that
// observers of the writer see them) rather than by the executive.
int vtkOpenEXRWriter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 1;
  }
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  if (!input)
  {
    vtkErrorMacro(<< "No input image.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return 1;
  }

  int dataExtent[6];
  input->GetExtent(dataExtent);
  if (dataExtent[1] < dataExtent[0] || dataExtent[3] < dataExtent[2] ||
    dataExtent[5] < dataExtent[4])
  {
    vtkErrorMacro(<< "The input image is empty: nothing written to " << this->FileName);
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return 1;
  }
  const int width = dataExtent[1] - dataExtent[0] + 1;
  const int height = dataExtent[3] - dataExtent[2] + 1;
  if (dataExtent[5] > dataExtent[4] && !this->WarnedAboutSlices)
  {
    vtkWarningMacro(<< "The input has " << (dataExtent[5] - dataExtent[4] + 1)
                    << " slices; only the first one is written.");
    this->WarnedAboutSlices = true;
  }

  // Decide the channels.
  vtkPointData* pd = input->GetPointData();
  const int numberOfArrays = pd->GetNumberOfArrays();
  vtkDataArray* colour = nullptr;
  for (int a = 0; a < numberOfArrays && !colour; ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (array && array->GetNumberOfComponents() == 4 && array->GetName() &&
      std::string(array->GetName()) == "RGBA")
    {
      colour = array;
    }
  }
  if (!colour)
  {
    vtkDataArray* scalars = pd->GetScalars();
    if (scalars && (scalars->GetNumberOfComponents() == 3 || scalars->GetNumberOfComponents() == 4))
    {
      colour = scalars;
    }
  }
  for (int a = 0; a < numberOfArrays && !colour; ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (array && array->GetNumberOfComponents() == 3)
    {
      colour = array;
    }
  }

  std::vector<ChannelSource> channels;
  std::set<std::string> used;
  auto addChannel = [&](const std::string& name, vtkDataArray* array, int component)
  {
    if (!used.insert(name).second)
    {
      vtkWarningMacro(<< "Channel name \"" << name << "\" is already used: skipped.");
      return;
    }
    channels.push_back(ChannelSource{ name, array, component });
  };
  if (colour)
  {
    static const char* const rgba[4] = { "R", "G", "B", "A" };
    for (int c = 0; c < colour->GetNumberOfComponents(); ++c)
    {
      addChannel(rgba[c], colour, c);
    }
  }
  const vtkIdType slicePoints = static_cast<vtkIdType>(width) * height;
  for (int a = 0; a < numberOfArrays; ++a)
  {
    vtkAbstractArray* abstractArray = pd->GetAbstractArray(a);
    vtkDataArray* array = vtkDataArray::SafeDownCast(abstractArray);
    if (array && array == colour)
    {
      continue;
    }
    std::string name = (abstractArray && abstractArray->GetName() && *abstractArray->GetName())
      ? abstractArray->GetName()
      : "Array" + std::to_string(a);
    if (!array)
    {
      vtkWarningMacro(<< "Array \"" << name << "\" is not numeric: skipped.");
      continue;
    }
    if (array->GetNumberOfTuples() < slicePoints)
    {
      vtkWarningMacro(<< "Array \"" << name << "\" has too few tuples: skipped.");
      continue;
    }
    const int nc = array->GetNumberOfComponents();
    if (nc == 1)
    {
      addChannel(name, array, 0);
    }
    else
    {
      for (int c = 0; c < nc; ++c)
      {
        addChannel(name + "." + std::to_string(c), array, c);
      }
    }
  }
  if (colour && colour->GetNumberOfTuples() < slicePoints)
  {
    vtkErrorMacro(<< "The colour array has too few tuples: nothing written.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return 1;
  }
  if (channels.empty())
  {
    vtkErrorMacro(<< "The input has no point-data arrays to write to " << this->FileName);
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return 1;
  }

  // Everything that can throw before the file exists is done first, so a
  // bad attribute never leaves a file behind.
  const Imf::PixelType pixelType = this->DataType == Half ? Imf::HALF : Imf::FLOAT;
  const size_t valueSize = pixelType == Imf::HALF ? sizeof(half) : sizeof(float);
  std::vector<std::vector<char>> buffers;
  Imf::FrameBuffer frameBuffer;
  std::unique_ptr<Imf::Header> header;
  try
  {
    const Imath::Box2i window(Imath::V2i(0, 0), Imath::V2i(width - 1, height - 1));
    header.reset(new Imf::Header(window, window, 1.0f, Imath::V2f(0.0f, 0.0f), 1.0f,
      Imf::INCREASING_Y, static_cast<Imf::Compression>(this->Compression)));

    if (this->IntegratorName)
    {
      header->insert(
        "piecewise:integrator", Imf::StringAttribute(std::string(this->IntegratorName)));
    }
    if (this->Camera)
    {
      const double* p = this->Camera->GetPosition();
      const double* f = this->Camera->GetFocalPoint();
      const double* u = this->Camera->GetViewUp();
      header->insert("piecewise:cameraPosition", Imf::V3dAttribute(Imath::V3d(p[0], p[1], p[2])));
      header->insert("piecewise:cameraFocalPoint", Imf::V3dAttribute(Imath::V3d(f[0], f[1], f[2])));
      header->insert("piecewise:cameraViewUp", Imf::V3dAttribute(Imath::V3d(u[0], u[1], u[2])));
      header->insert(
        "piecewise:cameraViewAngle", Imf::DoubleAttribute(this->Camera->GetViewAngle()));
      header->insert("piecewise:cameraParallelProjection",
        Imf::IntAttribute(this->Camera->GetParallelProjection() ? 1 : 0));
      header->insert(
        "piecewise:cameraParallelScale", Imf::DoubleAttribute(this->Camera->GetParallelScale()));
    }
    for (const auto& attribute : this->Internals->StringAttributes)
    {
      header->insert(attribute.first, Imf::StringAttribute(attribute.second));
    }

    // The arrays cover the input's extent: offset to its first z slice.
    int sliceExtent[6] = { dataExtent[0], dataExtent[1], dataExtent[2], dataExtent[3],
      dataExtent[4], dataExtent[4] };
    buffers.resize(channels.size());
    for (size_t c = 0; c < channels.size(); ++c)
    {
      const ChannelSource& source = channels[c];
      const bool scale =
        this->ScaleUnsignedChar && source.Array->GetDataType() == VTK_UNSIGNED_CHAR;
      buffers[c].resize(static_cast<size_t>(slicePoints) * valueSize);
      if (pixelType == Imf::HALF)
      {
        FillChannel(source, sliceExtent, scale, reinterpret_cast<half*>(buffers[c].data()));
      }
      else
      {
        FillChannel(source, sliceExtent, scale, reinterpret_cast<float*>(buffers[c].data()));
      }
      header->channels().insert(source.Name, Imf::Channel(pixelType));
      frameBuffer.insert(source.Name,
        Imf::Slice(
          pixelType, buffers[c].data(), valueSize, valueSize * static_cast<size_t>(width)));
    }
  }
  catch (...)
  {
    vtkErrorMacro(<< "Cannot build the OpenEXR header for " << this->FileName << ": "
                  << CurrentExceptionMessage());
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return 1;
  }

  std::unique_ptr<Imf::OutputFile> file;
  try
  {
    file.reset(new Imf::OutputFile(this->FileName, *header));
  }
  catch (...)
  {
    vtkErrorMacro(<< "Cannot create " << this->FileName << ": " << CurrentExceptionMessage());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 1;
  }
  try
  {
    file->setFrameBuffer(frameBuffer);
    file->writePixels(height);
    // Closing writes the line offset table.
    file.reset();
  }
  catch (...)
  {
    file.reset();
    std::remove(this->FileName);
    vtkErrorMacro(<< "Cannot write " << this->FileName << ": " << CurrentExceptionMessage());
    // What vtkImageWriter reports for a failed write (usually a full disk).
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return 1;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkOpenEXRWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DataType: " << (this->DataType == Half ? "Half" : "Float") << "\n";
  os << indent << "Compression: " << this->Compression << "\n";
  os << indent << "ScaleUnsignedChar: " << (this->ScaleUnsignedChar ? "On" : "Off") << "\n";
  os << indent << "IntegratorName: " << (this->IntegratorName ? this->IntegratorName : "(none)")
     << "\n";
  os << indent << "Camera: ";
  if (this->Camera)
  {
    os << this->Camera << "\n";
  }
  else
  {
    os << "(none)\n";
  }
  os << indent << "StringAttributes: " << this->Internals->StringAttributes.size() << "\n";
  for (const auto& attribute : this->Internals->StringAttributes)
  {
    os << indent.GetNextIndent() << attribute.first << " = " << attribute.second << "\n";
  }
}
