"""Render a mesh (post.vtk by default) with ParaView's "Piecewise Volume" representation.

Run by pvbatch (serial or under mpirun) or by pvpython connected to a
pvserver; writes, for each PiecewiseMode, OUT/<mode>-<tag>.png, and
OUT/scene-<tag>.json: the camera, background, colour and opacity maps as
ParaView set them, for CheckPiecewiseParaView.py to rebuild the same scene
in plain VTK and compare.

  pvbatch PiecewiseParaViewRender.py --plugin P --data post.vtk --out DIR --tag np1
        [--server HOST:PORT] [--integrator NAME] [--preset NAME] [--array NAME] [--fit]
"""
import argparse
import json
import os

from paraview.simple import (Connect, ColorBy, CreateRenderView, GetColorTransferFunction,
                             GetOpacityTransferFunction, LegacyVTKReader, LoadPlugin, Render,
                             SaveScreenshot, Show)
from paraview import servermanager

MODES = ["Projected tetrahedra", "Ray cast"]
SIZE = [300, 300]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--tag", required=True)
    parser.add_argument("--server")
    parser.add_argument("--integrator", default="Adaptive")
    parser.add_argument("--preset", help="apply this ParaView preset instead of the default map")
    parser.add_argument("--array", default="Pressure", help="point array to colour by")
    parser.add_argument("--fit", action="store_true",
                        help="frame the data from the same direction (default: post.vtk's fixed camera)")
    args = parser.parse_args()

    if args.server:
        host, port = args.server.rsplit(":", 1)
        Connect(host, int(port))
        LoadPlugin(args.plugin, remote=True)
    LoadPlugin(args.plugin, remote=False, ns=globals())
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()

    reader = LegacyVTKReader(FileNames=[args.data])
    view = CreateRenderView()
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    # An explicit background (the palette's would otherwise win over
    # view.Background, which then no longer says what is drawn).
    view.UseColorPaletteForBackground = 0
    view.Background = [0.32, 0.34, 0.43]
    display = Show(reader, view)
    ColorBy(display, ("POINTS", args.array))
    display.RescaleTransferFunctionToDataRange(True, False)
    lut = GetColorTransferFunction(args.array)
    if args.preset:
        lut.ApplyPreset(args.preset, True)
    display.SetRepresentationType("Piecewise Volume")
    display.PiecewiseIntegrator = args.integrator
    Render(view)
    view.CameraPosition = [6.0, -9.0, 5.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.5]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0
    if args.fit:
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.ResetCamera(False)

    os.makedirs(args.out, exist_ok=True)
    for mode in MODES:
        display.PiecewiseMode = mode
        # ParaView 5.11 under MPI draws the first frame after a camera change
        # with the previous camera on the other ranks: render once more.
        Render(view)
        Render(view)
        SaveScreenshot(os.path.join(args.out, "%s-%s.png" % (mode.replace(" ", "_"), args.tag)),
                       view, ImageResolution=SIZE)

    # ParaView's own "Volume" (its "Projected tetra" mapper) on the same
    # camera: what its compositing alone does between rank counts.
    display.SetRepresentationType("Volume")
    Render(view)
    Render(view)
    SaveScreenshot(os.path.join(args.out, "stock-%s.png" % args.tag), view, ImageResolution=SIZE)
    display.SetRepresentationType("Piecewise Volume")

    camera = view.GetActiveCamera()
    opacity = GetOpacityTransferFunction(args.array)
    scene = {
        "ranks": ranks,
        "size": SIZE,
        "background": list(view.Background),
        "camera": {
            "position": list(camera.GetPosition()),
            "focal_point": list(camera.GetFocalPoint()),
            "view_up": list(camera.GetViewUp()),
            "view_angle": camera.GetViewAngle(),
            "clipping_range": list(camera.GetClippingRange()),
        },
        "array": args.array,
        "unit_distance": display.ScalarOpacityUnitDistance,
        "integrator": args.integrator,
        "lut": {
            "rgb_points": list(lut.RGBPoints),
            # (str() of an enumeration property is quoted)
            "color_space": str(lut.ColorSpace).strip("'\""),
            "discretize": int(lut.Discretize),
            "number_of_table_values": int(lut.NumberOfTableValues),
            "use_log_scale": int(lut.UseLogScale),
            "use_below_range_color": int(lut.UseBelowRangeColor),
            "use_above_range_color": int(lut.UseAboveRangeColor),
            "below_range_color": list(lut.BelowRangeColor),
            "above_range_color": list(lut.AboveRangeColor),
        },
        "opacity_points": list(opacity.Points),
    }
    with open(os.path.join(args.out, "scene-%s.json" % args.tag), "w") as f:
        json.dump(scene, f, indent=1)
    print("rendered %d modes on %d rank(s) into %s" % (len(MODES), ranks, args.out))


if __name__ == "__main__":
    # No sys.exit: pvbatch 5.11 exits 1 with a GLX error if the script ends by
    # SystemExit while views are alive. A failure raises instead.
    main()
