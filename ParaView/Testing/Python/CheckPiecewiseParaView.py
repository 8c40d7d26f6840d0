"""Compare ParaView's "Piecewise Volume" screenshots with the float filter and
across rank counts.

Runs with the system's VTK 9.1 and the main build's piecewise package
(/usr/bin/python3, PYTHONPATH=<build>/lib/python3/site-packages):

  CheckPiecewiseParaView.py filter --out DIR --tag np1 --data post.vtk
      each mode's 8-bit screenshot against vtkPiecewiseRayCastImageFilter,
      rebuilt from scene-np1.json (same camera, maps, unit distance,
      integrator), composited over the same background: mean |RGB| <= 1/255.
  CheckPiecewiseParaView.py ranks --out DIR --tag np2 --against np1
      each mode's screenshot at N ranks against the serial one: mean |RGB|
      <= 0.5/255 and no pixel over 8/255 except where ParaView's own
      compositing differs (see --stock).
"""
import argparse
import json
import os
import sys

import numpy as np
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction,
                                         vtkDiscretizableColorTransferFunction,
                                         vtkVolumeProperty)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkIOLegacy import vtkDataSetReader
from vtkmodules.util.numpy_support import vtk_to_numpy

import piecewise

MODES = ["Projected_tetrahedra", "Ray_cast"]
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def read_png(path):
    """RGB in [0, 1], row 0 at the bottom (VTK's order), as float64."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    a = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)
    return a[:, :, :3].astype(np.float64) / 255.0


def colour_map(lut):
    """vtkDiscretizableColorTransferFunction as ParaView set it up."""
    ctf = vtkDiscretizableColorTransferFunction()
    points = lut["rgb_points"]
    for k in range(0, len(points), 4):
        ctf.AddRGBPoint(*points[k:k + 4])
    space = {"RGB": ctf.SetColorSpaceToRGB, "HSV": ctf.SetColorSpaceToHSV,
             "Lab": ctf.SetColorSpaceToLab, "Diverging": ctf.SetColorSpaceToDiverging,
             "Lab/CIEDE2000": ctf.SetColorSpaceToLabCIEDE2000,
             "Step": ctf.SetColorSpaceToStep}[lut["color_space"]]
    space()
    ctf.SetDiscretize(lut["discretize"])
    ctf.SetNumberOfValues(lut["number_of_table_values"])
    ctf.SetUseLogScale(lut["use_log_scale"])
    ctf.SetUseBelowRangeColor(lut["use_below_range_color"])
    ctf.SetUseAboveRangeColor(lut["use_above_range_color"])
    ctf.SetBelowRangeColor(lut["below_range_color"])
    ctf.SetAboveRangeColor(lut["above_range_color"])
    ctf.Build()
    return ctf


def filter_image(scene, data_path):
    """The float filter's premultiplied RGBA for the scene, over the background."""
    reader = vtkDataSetReader()
    reader.SetFileName(data_path)
    reader.ReadAllScalarsOn()
    # The cells split as ParaView's volume preprocessing splits them
    # (vtkDataSetTriangleFilter, tetrahedra only): the same linear pieces.
    split = vtkDataSetTriangleFilter()
    split.SetInputConnection(reader.GetOutputPort())
    split.TetrahedraOnlyOn()
    split.Update()
    grid = split.GetOutput()
    grid.GetPointData().SetActiveScalars(scene["array"])

    prop = vtkVolumeProperty()
    prop.SetColor(colour_map(scene["lut"]))
    opacity = vtkPiecewiseFunction()
    p = scene["opacity_points"]
    for k in range(0, len(p), 4):
        opacity.AddPoint(*p[k:k + 4])
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(scene["unit_distance"])

    camera = vtkCamera()
    c = scene["camera"]
    camera.SetPosition(c["position"])
    camera.SetFocalPoint(c["focal_point"])
    camera.SetViewUp(c["view_up"])
    camera.SetViewAngle(c["view_angle"])
    camera.SetClippingRange(c["clipping_range"])

    image_filter = piecewise.vtkPiecewiseRayCastImageFilter()
    image_filter.SetInputData(grid)
    image_filter.SetVolumeProperty(prop)
    image_filter.SetCamera(camera)
    w, h = scene["size"]
    image_filter.SetImageSize(w, h)
    integrator = piecewise.vtkPiecewiseRayIntegrator.NewByName(scene["integrator"])
    image_filter.SetRayIntegrator(integrator)
    image_filter.Update()
    rgba = vtk_to_numpy(image_filter.GetOutput().GetPointData().GetScalars()).reshape(h, w, 4)
    rgba = np.clip(rgba.astype(np.float64), 0.0, 1.0)
    background = np.asarray(scene["background"], dtype=np.float64)
    return rgba[:, :, :3] + (1.0 - rgba[:, :, 3:4]) * background, rgba[:, :, 3]


def check_filter(args):
    with open(os.path.join(args.out, "scene-%s.json" % args.tag)) as f:
        scene = json.load(f)
    reference, alpha = filter_image(scene, args.data)
    covered = int((alpha > 0.05).sum())
    check(covered > 5000, "the mesh covers the view: %d pixels with alpha > 0.05" % covered)
    for mode in MODES:
        shot = read_png(os.path.join(args.out, "%s-%s.png" % (mode, args.tag)))
        d = np.abs(shot - reference)
        mean = d.mean() * 255.0
        print("%s (%s, %d rank(s)) vs float filter: mean |RGB| %.3f/255, max %.1f/255"
              % (mode, scene["integrator"], scene["ranks"], mean, d.max() * 255.0))
        check(mean <= 1.0, "%s: within 1/255 mean of the float filter (%.3f/255)" % (mode, mean))


def check_ranks(args):
    with open(os.path.join(args.out, "scene-%s.json" % args.tag)) as f:
        ranks = json.load(f)["ranks"]
    check(ranks > 1, "%s ran on %d ranks" % (args.tag, ranks))
    for mode in MODES:
        serial = read_png(os.path.join(args.out, "%s-%s.png" % (mode, args.against)))
        parallel = read_png(os.path.join(args.out, "%s-%s.png" % (mode, args.tag)))
        d = np.abs(parallel - serial).max(axis=2) * 255.0
        mean = np.abs(parallel - serial).mean() * 255.0
        over = d > 8.0
        print("%s at %d ranks vs serial: mean |RGB| %.3f/255, max %.1f/255, %d px > 8/255"
              % (mode, ranks, mean, d.max(), int(over.sum())))
        check(mean <= 0.5, "%s at %d ranks: mean within 0.5/255 of serial (%.3f)" % (mode, ranks, mean))
        if args.stock:
            # Pixels over 8/255 are allowed only where ParaView's own
            # "Projected tetra" moves by half as much between the same two
            # runs: its compositing, not Piecewise's.
            s1 = read_png(os.path.join(args.out, "stock-%s.png" % args.against))
            s2 = read_png(os.path.join(args.out, "stock-%s.png" % args.tag))
            stock = np.abs(s2 - s1).max(axis=2) * 255.0
            unexplained = over & (stock <= 4.0)
            check(not unexplained.any(), "%s at %d ranks: no pixel over 8/255 that ParaView's "
                  "own mapper does not also move (%d unexplained)" % (mode, ranks,
                                                                     int(unexplained.sum())))
        else:
            check(not over.any(), "%s at %d ranks: no pixel over 8/255" % (mode, ranks))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("what", choices=["filter", "ranks"])
    parser.add_argument("--out", required=True)
    parser.add_argument("--tag", required=True)
    parser.add_argument("--data")
    parser.add_argument("--against", default="np1")
    parser.add_argument("--stock", action="store_true")
    args = parser.parse_args()
    (check_filter if args.what == "filter" else check_ranks)(args)
    if failures:
        print("%d failure(s)" % len(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
