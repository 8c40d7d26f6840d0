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
#include <string>  // For the prefix

// `report` is vtkErrorMacro or vtkWarningMacro, `kind` the message's prefix.
#define vtkPiecewiseReportMacro(report, kind, x)                                                   \
  do                                                                                               \
  {                                                                                                \
    std::ostringstream piecewiseMessage;                                                           \
    piecewiseMessage << "" x;                                                                      \
    this->LastMessage = std::string(kind ": ") + piecewiseMessage.str();                           \
    report(<< piecewiseMessage.str());                                                             \
  } while (false)
#define vtkPiecewiseErrorMacro(x) vtkPiecewiseReportMacro(vtkErrorMacro, "error", x)
#define vtkPiecewiseWarningMacro(x) vtkPiecewiseReportMacro(vtkWarningMacro, "warning", x)

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseMessages.h
