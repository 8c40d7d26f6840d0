/**
 * @file   vtkPiecewiseMessages.h
 * @brief  Errors and warnings that are also remembered (private).
 *
 * vtkObject::GlobalWarningDisplayOff() (vedo's Plotter calls it) silences
 * vtkErrorMacro and vtkWarningMacro entirely, events included. The
 * integrators and the mapper keep their last message in a LastMessage
 * string as well, readable with GetLastMessage() whatever the display.
 */
#ifndef vtkPiecewiseMessages_h
#define vtkPiecewiseMessages_h

#include "vtkSetGet.h"

#include <sstream> // For the message

#define vtkPiecewiseErrorMacro(x)                                                                  \
  do                                                                                               \
  {                                                                                                \
    std::ostringstream piecewiseMessage;                                                           \
    piecewiseMessage << "" x;                                                                      \
    this->LastMessage = "error: " + piecewiseMessage.str();                                        \
    vtkErrorMacro(<< piecewiseMessage.str());                                                     \
  } while (false)

#define vtkPiecewiseWarningMacro(x)                                                                \
  do                                                                                               \
  {                                                                                                \
    std::ostringstream piecewiseMessage;                                                           \
    piecewiseMessage << "" x;                                                                      \
    this->LastMessage = "warning: " + piecewiseMessage.str();                                      \
    vtkWarningMacro(<< piecewiseMessage.str());                                                   \
  } while (false)

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseMessages.h
