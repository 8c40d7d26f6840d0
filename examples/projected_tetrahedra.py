"""Render a tetrahedral mesh with vtkPiecewiseProjectedTetrahedraMapper.

The mapper draws on the GPU (or Mesa's llvmpipe) with the kernel of the
integrator given, keeps the float image of the last render, and that image
goes straight into vtkOpenEXRWriter; it is compared here with the exact
float image of vtkPiecewiseRayCastImageFilter for the same camera.

    /usr/bin/python3 examples/projected_tetrahedra.py [--integrator NAME]
        [--file MESH --array NAME] [--size N] [--output image.exr]

NAME is Homogeneous, Linear (the default), PartialPre or Pre. Without
--file the generated scene (vtkPiecewiseSceneSource) is drawn; a file is
read by VTK's legacy or XML readers (or Exodus II for .ex2/.exo) and
tetrahedralised. Exit status 0 when the two images agree within 1e-3 per
channel on all but 0.1 % of the pixels.
"""
import argparse
import sys

import piecewise
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkIOExodus import vtkExodusIIReader
from vtkmodules.vtkIOLegacy import vtkDataSetReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkRenderingCore import (
    vtkColorTransferFunction,
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

INTEGRATORS = {
    "Homogeneous": piecewise.vtkPiecewiseHomogeneousIntegrator,
    "Linear": piecewise.vtkPiecewiseLinearIntegrator,
    "PartialPre": piecewise.vtkPiecewisePartialPreIntegrator,
    "Pre": piecewise.vtkPiecewisePreIntegrator,
}


def load(path, array):
    """The mesh of `path` with `array` as its active point scalars, tetrahedralised."""
    if path.endswith((".ex2", ".exo", ".e")):
        reader = vtkExodusIIReader()
        reader.SetFileName(path)
        reader.UpdateInformation()
        reader.SetPointResultArrayStatus(array, 1)
        reader.Update()
        # Every block of the multiblock output into one grid.
        merge = vtkAppendFilter()
        merge.MergePointsOn()
        blocks = reader.GetOutput().NewIterator()
        blocks.InitTraversal()
        while not blocks.IsDoneWithTraversal():
            merge.AddInputData(blocks.GetCurrentDataObject())
            blocks.GoToNextItem()
        merge.Update()
        data = merge.GetOutput()
    elif path.endswith(".vtu"):
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(path)
        reader.Update()
        data = reader.GetOutput()
    else:
        reader = vtkDataSetReader()
        reader.SetFileName(path)
        reader.ReadAllScalarsOn()
        reader.Update()
        data = reader.GetOutput()
    if data is None or data.GetPointData().GetArray(array) is None:
        sys.exit("%s has no point array %r" % (path, array))
    data.GetPointData().SetActiveScalars(array)
    tetra = vtkDataSetTriangleFilter()
    tetra.SetInputData(data)
    tetra.TetrahedraOnlyOn()
    tetra.Update()
    return tetra.GetOutput()


def default_property(mesh):
    """Four colour and opacity nodes over the scalar range, one tenth of the
    mesh's diagonal as the unit distance."""
    lo, hi = mesh.GetPointData().GetScalars().GetRange()
    color, opacity = vtkColorTransferFunction(), vtkPiecewiseFunction()
    nodes = [(0.1, 0.2, 0.9, 0.0), (0.2, 0.9, 0.3, 0.3), (0.9, 0.8, 0.1, 0.6), (1.0, 0.2, 0.1, 0.9)]
    for i, (r, g, b, a) in enumerate(nodes):
        x = lo + (hi - lo) * i / (len(nodes) - 1.0)
        color.AddRGBPoint(x, r, g, b)
        opacity.AddPoint(x, a)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(mesh.GetLength() / 10.0)
    return prop


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--integrator", default="Linear", choices=sorted(INTEGRATORS))
    parser.add_argument("--file")
    parser.add_argument("--array")
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--output", help="write the mapper's float image as OpenEXR")
    args = parser.parse_args()

    if args.file:
        if not args.array:
            parser.error("--file needs --array")
        mesh = load(args.file, args.array)
        prop = default_property(mesh)
    else:
        source = piecewise.vtkPiecewiseSceneSource()
        source.Update()
        mesh = source.GetOutput()
        prop = vtkVolumeProperty()
        piecewise.vtkPiecewiseSceneSource.ConfigureProperty(prop)

    mapper = piecewise.vtkPiecewiseProjectedTetrahedraMapper()
    mapper.SetInputData(mesh)
    mapper.SetRayIntegrator(INTEGRATORS[args.integrator]())
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(args.size, args.size)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    camera.Azimuth(30)
    camera.Elevation(20)
    renderer.ResetCameraClippingRange()
    window.Render()
    image = mapper.GetFloatImage()
    if image.GetNumberOfPoints() != args.size * args.size:
        sys.exit("the mapper drew nothing (see the errors above)")
    print("%s: kernel %d, %d tetrahedra, %d slabs, sort %.2f ms"
          % (args.integrator, mapper.GetKernel(), mapper.GetNumberOfTetrahedra(),
             mapper.GetNumberOfSlabs(), 1e3 * mapper.GetLastSortTime()))

    if args.output:
        writer = piecewise.vtkOpenEXRWriter()
        writer.SetInputData(image)
        writer.SetFileName(args.output)
        writer.Write()
        print("wrote", args.output)

    # The same camera through the exact float ray caster.
    exact = piecewise.vtkPiecewiseRayCastImageFilter()
    exact.SetInputData(mesh)
    exact.SetVolumeProperty(prop)
    exact.SetCamera(camera)
    exact.SetImageSize(args.size, args.size)
    exact.SetRayIntegrator(INTEGRATORS[args.integrator]())
    exact.Update()
    a = image.GetPointData().GetScalars()
    b = exact.GetOutput().GetPointData().GetArray("RGBA")
    worst, off = 0.0, 0
    for i in range(a.GetNumberOfTuples()):
        d = max(abs(x - y) for x, y in zip(a.GetTuple4(i), b.GetTuple4(i)))
        worst = max(worst, d)
        off += d > 1e-3
    print("against vtkPiecewiseRayCastImageFilter: max %.3g, %d pixels above 1e-3" % (worst, off))
    return 0 if off <= 0.001 * a.GetNumberOfTuples() else 1


if __name__ == "__main__":
    sys.exit(main())
