"""The GUI state of Documentation/images/paraview-gui.png (run by take.sh)."""
import os
from paraview.simple import (ColorBy, GetActiveViewOrCreate, LegacyVTKReader, LoadPlugin, Render,
                             SetActiveSource, Show)

LoadPlugin(os.environ["PIECEWISE_PLUGIN"], remote=False, ns=globals())
reader = LegacyVTKReader(registrationName="post.vtk", FileNames=[os.environ["PIECEWISE_DATA"]])
view = GetActiveViewOrCreate("RenderView")
display = Show(reader, view)
ColorBy(display, ("POINTS", "Pressure"))
display.RescaleTransferFunctionToDataRange(True, False)
display.SetRepresentationType("Piecewise Volume")
display.PiecewiseMode = "Ray cast"
view.OrientationAxesVisibility = 0
view.CameraPosition = [6.0, -9.0, 5.0]
view.CameraFocalPoint = [0.0, 0.0, 0.5]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera(False)
SetActiveSource(reader)
Render(view)
