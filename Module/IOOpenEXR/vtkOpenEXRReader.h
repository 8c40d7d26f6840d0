/**
 * @class   vtkOpenEXRReader
 * @brief   Read an OpenEXR image into a 2-D vtkImageData of float arrays.
 *
 * Reads FileName (FilePrefix, FileNames and MemoryBuffer are not used):
 * the first part of a scanline OpenEXR file (tiled files are read at their
 * full-resolution level; deep files are rejected). Channels may be half,
 * float or uint; all are read as float.
 *
 * Output: vtkImageData with extent (0, W - 1, 0, H - 1, 0, 0), where W x H is
 * the file's data window, origin 0 and spacing 1: a data window that does
 * not start at (0, 0) is read in full and moved to the origin (its offset
 * is not kept; the display window is ignored). Row 0 is the bottom row, as
 * in every VTK image, so the top scanline of the file is the last row.
 * - Channels R, G, B, A give one 4-component float array "RGBA", the active
 *   scalars. It exists as soon as one of R, G, B does; a missing colour
 *   channel reads as 0 and a missing A as 1 (an RGB file gives RGBA).
 * - Every other channel ("error", "Y", "diffuse.R", ...) gives a float
 *   single-component array of the same name; without RGBA the first of
 *   them (in the file's alphabetical order) is the active scalars.
 * - Subsampled channels (x or y sampling other than 1) are skipped with a
 *   warning.
 *
 * Header values (valid after UpdateInformation() or Update()): every string
 * attribute (GetStringAttribute(), GetIntegratorName() for
 * "piecewise:integrator"), the channel names, and the camera written by
 * vtkOpenEXRWriter (GetCamera(), which accepts float or double attributes).
 *
 * A missing, empty, truncated, corrupt or non-OpenEXR file is reported with
 * vtkErrorMacro and GetErrorCode(); the whole extent is then empty, and the
 * output has no points. No exception leaves the reader.
 *
 * @sa vtkOpenEXRWriter vtkImageReader2
 */

#ifndef vtkOpenEXRReader_h
#define vtkOpenEXRReader_h

#include "PiecewiseIOOpenEXRModule.h" // For export macro
#include "vtkImageReader2.h"

class vtkCamera;

class PIECEWISEIOOPENEXR_EXPORT vtkOpenEXRReader : public vtkImageReader2
{
public:
  static vtkOpenEXRReader* New();
  vtkTypeMacro(vtkOpenEXRReader, vtkImageReader2);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * 3 if the file starts with the OpenEXR magic number (76 2f 31 01),
   * else 0. Never reports an error.
   */
  int CanReadFile(VTK_FILEPATH const char* fname) override;

  /// ".exr"
  const char* GetFileExtensions() override { return ".exr"; }

  /// "OpenEXR"
  const char* GetDescriptiveName() override { return "OpenEXR"; }

  /**
   * Value of the string attribute `name`, or "" if the header has none
   * (or no file was read). The pointer is valid until the next read.
   */
  const char* GetStringAttribute(const char* name);

  ///@{
  /// The header's string attributes, in alphabetical order of their names.
  int GetNumberOfStringAttributes();
  const char* GetStringAttributeName(int index);
  ///@}

  /// The "piecewise:integrator" attribute, "" if absent.
  const char* GetIntegratorName() { return this->GetStringAttribute("piecewise:integrator"); }

  ///@{
  /// The file's channels, in its (alphabetical) order; nullptr out of range.
  int GetNumberOfChannels();
  const char* GetChannelName(int index);
  ///@}

  /**
   * Whether the header holds a camera (at least "piecewise:cameraPosition",
   * "piecewise:cameraFocalPoint" and "piecewise:cameraViewUp").
   */
  bool HasCamera();

  /**
   * Set the position, focal point and view up of `camera`, and its view
   * angle, parallel projection and parallel scale when the header has them,
   * from the header's "piecewise:camera*" attributes. Returns false, leaving
   * the camera unchanged, if HasCamera() is false or `camera` is nullptr.
   */
  bool GetCamera(vtkCamera* camera);

protected:
  vtkOpenEXRReader();
  ~vtkOpenEXRReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkOpenEXRReader(const vtkOpenEXRReader&) = delete;
  void operator=(const vtkOpenEXRReader&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
