/**
 * @class   vtkOpenEXRWriter
 * @brief   Write the point-data arrays of a 2-D vtkImageData as an OpenEXR file.
 *
 * One scanline OpenEXR file (one part, no tiles) is written per Write(), to
 * FileName (FilePrefix / FilePattern and WriteToMemory are not supported).
 * Its data window and display window are (0, 0) - (W - 1, H - 1), whatever
 * the input's extent, origin and spacing. A 3-D input has its first slice
 * (lowest z) written, with a warning given once per writer.
 *
 * Channels, in the pixel type chosen with SetDataType() (float by default):
 * - the colour array becomes channels R, G, B, A (4 components) or R, G, B
 *   (3 components). It is the first of: a 4-component array named "RGBA";
 *   the active scalars if they have 3 or 4 components; the first
 *   3-component array;
 * - every single-component array becomes one channel named after the array
 *   ("error", "Y", ...);
 * - every other array becomes channels "<name>.0", "<name>.1", ...
 * Unnamed arrays are called "Array<index>". A channel whose name is already
 * taken, and arrays that are not numeric (vtkStringArray, ...), are skipped
 * with a warning. Any numeric type is converted to float (then to half when
 * requested); unsigned char arrays are divided by 255 unless
 * ScaleUnsignedChar is off, so 8-bit colours land in [0, 1] as EXR expects.
 *
 * Rows: VTK images have row 0 at the bottom, EXR scanlines go from the top
 * down, so rows are flipped on writing and the file looks right in EXR
 * viewers; vtkOpenEXRReader flips them back.
 *
 * Header attributes: "piecewise:integrator" (string) from IntegratorName;
 * from Camera, "piecewise:cameraPosition", "piecewise:cameraFocalPoint",
 * "piecewise:cameraViewUp" (v3d), "piecewise:cameraViewAngle" (double, in
 * degrees), "piecewise:cameraParallelProjection" (int) and
 * "piecewise:cameraParallelScale" (double); and any string attribute added
 * with AddStringAttribute().
 *
 * Saving a render window: vtkWindowToImageFilter in VTK 9.1 only gives
 * unsigned char pixels (no float buffer option), so
 * @code
 * vtkNew<vtkWindowToImageFilter> grab;
 * grab->SetInput(renderWindow);
 * grab->SetInputBufferTypeToRGBA();
 * grab->ReadFrontBufferOff();
 * vtkNew<vtkOpenEXRWriter> writer;
 * writer->SetInputConnection(grab->GetOutputPort());
 * writer->SetFileName("frame.exr");
 * writer->Write();
 * @endcode
 * writes its 4-component unsigned char scalars as R, G, B, A in [0, 1]
 * (8 bits of precision, display-encoded, not linear HDR values).
 *
 * Errors (no file name, no or empty input, a file that cannot be created,
 * an OpenEXR exception) are reported with vtkErrorMacro and GetErrorCode()
 * (vtkErrorCode values); nothing is thrown. A file that fails after being
 * created is removed rather than left half written.
 *
 * @sa vtkOpenEXRReader vtkWindowToImageFilter vtkImageWriter
 */

#ifndef vtkOpenEXRWriter_h
#define vtkOpenEXRWriter_h

#include "PiecewiseIOOpenEXRModule.h" // For export macro
#include "vtkImageWriter.h"

class vtkCamera;

class PIECEWISEIOOPENEXR_EXPORT vtkOpenEXRWriter : public vtkImageWriter
{
public:
  static vtkOpenEXRWriter* New();
  vtkTypeMacro(vtkOpenEXRWriter, vtkImageWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// EXR pixel types (the values of Imf::PixelType).
  enum PixelTypes
  {
    Half = 1,
    Float = 2
  };

  /// EXR compressions offered (the values of Imf::Compression; all lossless).
  enum Compressions
  {
    NoCompression = 0,
    ZipCompression = 3,
    PizCompression = 4
  };

  ///@{
  /**
   * Pixel type of every channel: Float (32 bits, default) or Half (16 bits).
   */
  vtkSetClampMacro(DataType, int, Half, Float);
  vtkGetMacro(DataType, int);
  void SetDataTypeToFloat() { this->SetDataType(Float); }
  void SetDataTypeToHalf() { this->SetDataType(Half); }
  ///@}

  ///@{
  /**
   * Compression: NoCompression, ZipCompression (default) or PizCompression.
   * Other values are replaced by ZipCompression.
   */
  virtual void SetCompression(int);
  vtkGetMacro(Compression, int);
  void SetCompressionToNone() { this->SetCompression(NoCompression); }
  void SetCompressionToZip() { this->SetCompression(ZipCompression); }
  void SetCompressionToPiz() { this->SetCompression(PizCompression); }
  ///@}

  ///@{
  /**
   * Whether unsigned char arrays are divided by 255 (8-bit colour to
   * [0, 1]). Default on; other integer types are always written as is.
   */
  vtkSetMacro(ScaleUnsignedChar, vtkTypeBool);
  vtkGetMacro(ScaleUnsignedChar, vtkTypeBool);
  vtkBooleanMacro(ScaleUnsignedChar, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Written as the string attribute "piecewise:integrator". Default nullptr
   * (no attribute).
   */
  vtkSetStringMacro(IntegratorName);
  vtkGetStringMacro(IntegratorName);
  ///@}

  ///@{
  /**
   * Camera whose position, focal point, view up, view angle, projection and
   * parallel scale are written as "piecewise:camera*" attributes; read when
   * Write() is called. Default nullptr (no camera attributes).
   */
  virtual void SetCamera(vtkCamera*);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /**
   * Extra string attributes for the header. Adding a name twice replaces
   * the value; nullptr or empty names are ignored (a nullptr value is
   * stored as ""). A name used by a standard attribute of another type
   * ("channels", ...) makes Write() fail. None by default.
   */
  void AddStringAttribute(const char* name, const char* value);
  void ClearStringAttributes();
  int GetNumberOfStringAttributes();
  ///@}

  /**
   * Write the file. Always writes, even if nothing changed; check
   * GetErrorCode() afterwards (vtkErrorCode::NoError on success).
   */
  void Write() override;

protected:
  vtkOpenEXRWriter();
  ~vtkOpenEXRWriter() override;

  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int DataType;
  int Compression;
  vtkTypeBool ScaleUnsignedChar;
  char* IntegratorName;
  vtkCamera* Camera;

private:
  vtkOpenEXRWriter(const vtkOpenEXRWriter&) = delete;
  void operator=(const vtkOpenEXRWriter&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
  bool WarnedAboutSlices = false;
};

#endif
