/**
 * @file   vtkOpenEXRInternals.h
 * @brief  What the OpenEXR reader and writer share (private, not installed).
 */
#ifndef vtkOpenEXRInternals_h
#define vtkOpenEXRInternals_h

#include <string>

namespace vtkOpenEXRInternals
{
/// The message of the exception being handled: OpenEXR throws Iex::BaseExc
/// (a std::exception), but nothing may leave the reader or writer.
std::string CurrentExceptionMessage();
} // namespace vtkOpenEXRInternals

#endif
// VTK-HeaderTest-Exclude: vtkOpenEXRInternals.h
