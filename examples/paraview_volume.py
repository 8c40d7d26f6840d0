"""ParaView's "Piecewise Volume" representation, from pvbatch.

Renders a real mesh (by default disk_out_ref.ex2, coloured by Temp with
ParaView's default colour map) with each Piecewise mode and with ParaView's
own "Volume" representation, and writes one PNG each:

  pvbatch examples/paraview_volume.py \\
      --plugin <prefix>/lib/paraview-5.11/plugins/PiecewiseVolume/PiecewiseVolume.so \\
      --data Testing/Data/disk_out_ref.ex2 --array Temp --out images

(or with PV_PLUGIN_PATH=<prefix>/lib/paraview-5.11/plugins/PiecewiseVolume and
no --plugin: ParaView then finds the plugin itself). Under MPI
(mpirun -np 4 pvbatch ...) each rank draws its piece and ParaView composites
them in visibility order.
"""
import argparse
import os

from paraview.simple import (ColorBy, CreateRenderView, LoadDistributedPlugin, LoadPlugin,
                             OpenDataFile, Render, SaveScreenshot, Show)

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", help="PiecewiseVolume.so (default: found on PV_PLUGIN_PATH)")
parser.add_argument("--data", required=True)
parser.add_argument("--array", default="Temp")
parser.add_argument("--out", default=".")
args = parser.parse_args()

if args.plugin:
    LoadPlugin(args.plugin, remote=False, ns=globals())
else:
    LoadDistributedPlugin("PiecewiseVolume", remote=False, ns=globals())

source = OpenDataFile(args.data)
view = CreateRenderView()
view.ViewSize = [400, 400]
view.OrientationAxesVisibility = 0
display = Show(source, view)
ColorBy(display, ("POINTS", args.array))
display.RescaleTransferFunctionToDataRange(True, False)
display.SetRepresentationType("Piecewise Volume")
Render(view)
# A view direction, then ParaView frames the data.
view.CameraPosition = [1.0, -3.0, 1.5]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera(False)

os.makedirs(args.out, exist_ok=True)
written = []
for mode in ["Projected tetrahedra", "Ray cast"]:
    display.PiecewiseMode = mode
    display.PiecewiseIntegrator = "Adaptive"
    Render(view)
    Render(view)  # (ParaView 5.11 under MPI: the first frame after a change is stale)
    name = os.path.join(args.out, "piecewise-%s.png" % mode.lower().replace(" ", "-"))
    SaveScreenshot(name, view, ImageResolution=[400, 400])
    written.append(name)
display.SetRepresentationType("Volume")
Render(view)
Render(view)
name = os.path.join(args.out, "paraview-volume.png")
SaveScreenshot(name, view, ImageResolution=[400, 400])
written.append(name)

for name in written:
    if not os.path.getsize(name):
        raise RuntimeError("empty image " + name)
print("wrote %d images: %s" % (len(written), ", ".join(written)))
