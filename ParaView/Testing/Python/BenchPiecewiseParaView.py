"""Per-frame times of the "Piecewise Volume" modes against ParaView's own
"Volume" representation (its "Projected tetra" mapper), in one run.

  [mpirun -np N] pvbatch BenchPiecewiseParaView.py --plugin PiecewiseVolume.so \\
      --data Testing/Data [--frames 10] [--size 512]

For each mesh (post.vtk, disk_out_ref.ex2) with ParaView's default colour
map: the first frame (data preparation included) and the mean of the next
--frames frames, the camera turning by 360/frames degrees between them.
Prints a table; ratios are against ParaView's "Volume" in the same run.
"""
import argparse
import os
import time

from paraview import servermanager
from paraview.simple import (ColorBy, CreateRenderView, Delete, GetActiveCamera, Hide,
                             LoadPlugin, OpenDataFile, Render, Show)

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True, help="Testing/Data")
parser.add_argument("--frames", type=int, default=10)
parser.add_argument("--size", type=int, default=512)
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()

CASES = [("post.vtk", "Pressure"), ("disk_out_ref.ex2", "Temp")]
PATHS = [("ParaView Volume (Projected tetra)", "Volume", None),
         ("Piecewise projected tetrahedra", "Piecewise Volume", "Projected tetrahedra"),
         ("Piecewise ray cast", "Piecewise Volume", "Ray cast")]


def measure(source, array, representation, mode):
    view = CreateRenderView()
    view.ViewSize = [args.size, args.size]
    view.OrientationAxesVisibility = 0
    display = Show(source, view)
    ColorBy(display, ("POINTS", array))
    display.RescaleTransferFunctionToDataRange(True, False)
    display.SetRepresentationType(representation)
    if mode:
        display.PiecewiseMode = mode
    view.CameraPosition = [1.0, -3.0, 1.5]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera(False)
    start = time.perf_counter()
    Render(view)
    first = time.perf_counter() - start
    camera = GetActiveCamera()
    start = time.perf_counter()
    for _ in range(args.frames):
        camera.Azimuth(360.0 / args.frames)
        Render(view)
    frame = (time.perf_counter() - start) / args.frames
    Hide(source, view)
    Delete(view)
    return first, frame


print("PiecewiseVolume in ParaView 5.11: %d rank(s), %dx%d, %d frames"
      % (ranks, args.size, args.size, args.frames))
print("%-18s %-36s %12s %10s %12s" % ("mesh", "path", "first (s)", "ms/frame", "vs ParaView"))
for name, array in CASES:
    source = OpenDataFile(os.path.join(args.data, name))
    times = [measure(source, array, rep, mode) for _, rep, mode in PATHS]
    for (label, _, _), (first, frame) in zip(PATHS, times):
        print("%-18s %-36s %12.2f %10.1f %11.2fx"
              % (name, label, first, 1000.0 * frame, frame / times[0][1]))
    Delete(source)
