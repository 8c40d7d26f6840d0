"""Frame times of the ray-cast paths of the frame-speed issue, in one run.

  PYTHONPATH=build/lib/python3/site-packages xvfb-run -a -s "-noreset -screen 0 1024x1024x24" \\
      /usr/bin/python3 Documentation/profile/frame_ratios.py Testing/Data [SIZE] [FRAMES]

(-noreset: each scene's windows close before the next scene's open, and an
Xvfb that resets when its last client leaves can refuse the next one.)

For the generated scene (vtkPiecewiseSceneSource, 24 576 tetrahedra, its own
transfer functions), post.vtk and disk_out_ref.ex2 (tetrahedralised), from one camera position
turning by 1 degree a frame, FRAMES rounds after a first frame (printed
apart, mesh preparation included; each window has rendered once without the
volume before, so that its context's creation is not counted); each round renders one frame of every path
in turn, so that the machine's changing speed affects all paths alike, and the
ratio printed is the median of the rounds' ratios:
  VTK's ray-cast mapper with Bunyk's function and VTK's homogeneous integrator,
  the same mapper with Bunyk's function and Piecewise's Adaptive integrator,
  the same mapper with vtkPiecewiseRayCastFunction and Adaptive,
  vtkPiecewiseRayCastImageFilter with Adaptive;
ratios against the first; then the filter's frame on one thread and on all
of them, alternating, and the speed-up.
"""
import os
import statistics
import sys
import time

from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkIOExodus import vtkExodusIIReader
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
from vtkmodules.vtkRenderingCore import vtkCamera, vtkRenderer, vtkRenderWindow, vtkVolume, vtkVolumeProperty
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
    if name == "generated":
        source = piecewise.vtkPiecewiseSceneSource()
        source.Update()
        return source.GetOutput()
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


for name in ["generated", "post.vtk", "disk_out_ref.ex2"]:
    grid = load(name)
    lo, hi = grid.GetPointData().GetScalars().GetRange()
    b = grid.GetBounds()
    extent = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    prop = vtkVolumeProperty()
    if name == "generated":
        piecewise.vtkPiecewiseSceneSource.ConfigureProperty(prop)
    else:
        piecewise.vtkPiecewiseSceneSource.ConfigureProperty(prop, lo, hi, 0.05 * extent)

    def place(camera):
        camera.SetFocalPoint(c)
        camera.SetPosition(c[0] + extent, c[1] - 1.5 * extent, c[2] + 0.8 * extent)
        camera.SetViewUp(0, 0, 1)

    c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    paths = []  # (label, render(again)), each with its own camera
    for label, function, integrator in [
            ("RC mapper, Bunyk + VTK Homogeneous", vtkUnstructuredGridBunykRayCastFunction,
             vtkUnstructuredGridHomogeneousRayIntegrator),
            ("RC mapper, Bunyk + Piecewise Adaptive", vtkUnstructuredGridBunykRayCastFunction,
             piecewise.vtkPiecewiseAdaptiveIntegrator),
            ("RC mapper, Piecewise function + Adaptive", piecewise.vtkPiecewiseRayCastFunction,
             piecewise.vtkPiecewiseAdaptiveIntegrator)]:
        window = vtkRenderWindow()
        window.SetSize(size, size)
        window.SetMultiSamples(0)
        renderer = vtkRenderer()
        window.AddRenderer(renderer)
        mapper = vtkUnstructuredGridVolumeRayCastMapper()
        mapper.SetInputData(grid)
        mapper.SetRayCastFunction(function())
        mapper.SetRayIntegrator(integrator())
        mapper.AutoAdjustSampleDistancesOff()
        mapper.SetImageSampleDistance(1.0)
        volume = vtkVolume()
        volume.SetProperty(prop)
        volume.SetMapper(mapper)
        renderer.AddVolume(volume)
        place(renderer.GetActiveCamera())
        renderer.ResetCameraClippingRange()
        # The window's own first render (its context, the driver's set-up)
        # without the volume: what it costs depends on how many windows the
        # process has opened, not on the path.
        volume.VisibilityOff()
        window.Render()
        volume.VisibilityOn()

        def render(again, window=window, renderer=renderer):
            if again:
                renderer.GetActiveCamera().Azimuth(1.0)
                renderer.ResetCameraClippingRange()
            window.Render()
        paths.append((label, render))

    camera = vtkCamera()
    place(camera)
    image_filter = piecewise.vtkPiecewiseRayCastImageFilter()
    image_filter.SetInputData(grid)
    image_filter.SetVolumeProperty(prop)
    image_filter.SetCamera(camera)
    image_filter.SetImageSize(size, size)
    image_filter.SetRayIntegrator(piecewise.vtkPiecewiseAdaptiveIntegrator())

    def render_filter(again):
        if again:
            camera.Azimuth(1.0)
        image_filter.Modified()
        image_filter.Update()
    paths.append(("vtkPiecewiseRayCastImageFilter + Adaptive", render_filter))

    def timed(render, again):
        t0 = time.perf_counter()
        render(again)
        return time.perf_counter() - t0

    firsts = [timed(render, False) for _, render in paths]
    rounds = [[timed(render, True) for _, render in paths] for _ in range(frames)]
    print("%s (%d tets), %dx%d, %d rounds" % (name, grid.GetNumberOfCells(), size, size, frames))
    for p, (label, _) in enumerate(paths):
        frame = statistics.median(r[p] for r in rounds)
        ratio = statistics.median(r[p] / r[0] for r in rounds)
        print("  %-44s first %7.1f ms  frame %7.1f ms  %5.2fx" % (label, 1e3 * firsts[p],
                                                                  1e3 * frame, ratio))
    # The filter on one thread and on all of them, alternating frame by frame.
    threads = vtkSMPTools.GetEstimatedNumberOfThreads()
    pairs = []
    for _ in range(frames):
        pair = []
        for n in (1, threads):
            vtkSMPTools.Initialize(n)
            pair.append(timed(render_filter, True))
        pairs.append(pair)
    vtkSMPTools.Initialize(threads)
    print("  filter on 1 and %d threads: %.1f and %.1f ms, %.2fx" % (
        threads, 1e3 * statistics.median(p[0] for p in pairs),
        1e3 * statistics.median(p[1] for p in pairs),
        statistics.median(p[0] / p[1] for p in pairs)))
