/**
 * @file   vtkOpenEXRInternals.cxx
 * @brief  What the OpenEXR reader and writer share (vtkOpenEXRInternals.h).
 */
#include "vtkOpenEXRInternals.h"

#include <exception>

namespace vtkOpenEXRInternals
{
//------------------------------------------------------------------------------
std::string CurrentExceptionMessage()
{
  try
  {
    throw;
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
  catch (...)
  {
    return "unknown exception";
  }
}
} // namespace vtkOpenEXRInternals
