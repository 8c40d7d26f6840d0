"""Frame times of the ray-cast paths of the frame-speed issue, in one run.

  PYTHONPATH=build/lib/python3/site-packages xvfb-run -a \\
      /usr/bin/python3 Documentation/profile/frame_ratios.py Testing/Data [SIZE] [FRAMES]

For post.vtk and disk_out_ref.ex2 (tetrahedralised), on one camera, the
median of FRAMES frames after a warm-up frame (the first frame is printed
apart, mesh preparation included):
  VTK's ray-cast mapper with Bunyk's function and VTK's homogeneous integrator,
  the same mapper with Bunyk's function and Piecewise's Adaptive integrator,
  the same mapper with vtkPiecewiseRayCastFunction and Adaptive,
  vtkPiecewiseRayCastImageFilter with Adaptive;
ratios against the first.
"""
import os
import statistics
import sys
import time

from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkIOExodus import vtkExodusIIReader
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkVolumeProperty
from vtkmodules.vtkRenderingVolume import (vtkUnstructuredGridBunykRayCastFunction,
                                           vtkUnstructuredGridHomogeneousRayIntegrator,
                                           vtkUnstructuredGridVolumeRayCastMapper)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (the ray-cast image display)
import piecewise

data_dir = sys.argv[1]
size = int(sys.argv[2]) if len(sys.argv) > 2 else 512
frames = int(sys.argv[3]) if len(sys.argv) > 3 else 5


def load(name):
    if name.endswith(".vtk"):
        reader = vtkUnstructuredGridReader()
        reader.SetFileName(os.path.join(data_dir, name))
        reader.ReadAllScalarsOn()
        reader.Update()
        grid, array = reader.GetOutput(), "Pressure"
    else:
        reader = vtkExodusIIReader()
        reader.SetFileName(os.path.join(data_dir, name))
        reader.UpdateInformation()
        reader.SetPointResultArrayStatus("Temp", 1)
        reader.Update()
        merge = vtkAppendFilter()
        merge.AddInputData(reader.GetOutput().GetBlock(0).GetBlock(0))
        split = vtkDataSetTriangleFilter()
        split.SetInputConnection(merge.GetOutputPort())
        split.Update()
        grid, array = split.GetOutput(), "Temp"
    grid.GetPointData().SetActiveScalars(array)
    return grid


def timed(render):
    t0 = time.perf_counter()
    render()
    first = time.perf_counter() - t0
    times = []
    for _ in range(frames):
        t0 = time.perf_counter()
        render(True)
        times.append(time.perf_counter() - t0)
    return first, statistics.median(times)


for name in ["post.vtk", "disk_out_ref.ex2"]:
    grid = load(name)
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    b = grid.GetBounds()
    extent = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    prop = vtkVolumeProperty()
    piecewise.vtkPiecewiseSceneSource.ConfigureProperty(prop, lo, hi, 0.05 * extent)

    window = vtkRenderWindow()
    window.SetSize(size, size)
    window.SetMultiSamples(0)
    renderer = vtkRenderer()
    window.AddRenderer(renderer)
    volume = vtkVolume()
    volume.SetProperty(prop)
    renderer.AddVolume(volume)
    camera = renderer.GetActiveCamera()
    c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    camera.SetFocalPoint(c)
    camera.SetPosition(c[0] + extent, c[1] - 1.5 * extent, c[2] + 0.8 * extent)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCameraClippingRange()

    rows = []
    for label, function, integrator in [
            ("RC mapper, Bunyk + VTK Homogeneous", vtkUnstructuredGridBunykRayCastFunction,
             vtkUnstructuredGridHomogeneousRayIntegrator),
            ("RC mapper, Bunyk + Piecewise Adaptive", vtkUnstructuredGridBunykRayCastFunction,
             piecewise.vtkPiecewiseAdaptiveIntegrator),
            ("RC mapper, Piecewise function + Adaptive", piecewise.vtkPiecewiseRayCastFunction,
             piecewise.vtkPiecewiseAdaptiveIntegrator)]:
        mapper = vtkUnstructuredGridVolumeRayCastMapper()
        mapper.SetInputData(grid)
        mapper.SetRayCastFunction(function())
        mapper.SetRayIntegrator(integrator())
        mapper.AutoAdjustSampleDistancesOff()
        mapper.SetImageSampleDistance(1.0)
        volume.SetMapper(mapper)

        def render(again=False, mapper=mapper):
            if again:
                camera.Azimuth(1.0)
                renderer.ResetCameraClippingRange()
            window.Render()
        rows.append((label, timed(render)))

    image_filter = piecewise.vtkPiecewiseRayCastImageFilter()
    image_filter.SetInputData(grid)
    image_filter.SetVolumeProperty(prop)
    image_filter.SetCamera(camera)
    image_filter.SetImageSize(size, size)
    image_filter.SetRayIntegrator(piecewise.vtkPiecewiseAdaptiveIntegrator())

    def render_filter(again=False):
        if again:
            camera.Azimuth(1.0)
        image_filter.Modified()
        image_filter.Update()
    rows.append(("vtkPiecewiseRayCastImageFilter + Adaptive", timed(render_filter)))

    base = rows[0][1][1]
    print("%s (%d tets), %dx%d, median of %d frames" % (name, grid.GetNumberOfCells(), size, size,
                                                         frames))
    for label, (first, frame) in rows:
        print("  %-44s first %7.1f ms  frame %7.1f ms  %5.2fx" % (label, 1e3 * first, 1e3 * frame,
                                                                  frame / base))
