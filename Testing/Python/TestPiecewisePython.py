"""The Python package: import, construct every class, render a tiny image.

Run by ctest with /usr/bin/python3 and the build's PYTHONPATH.
"""
import sys

import piecewise
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid  # noqa: F401
from vtkmodules.vtkRenderingCore import vtkVolume, vtkVolumeProperty
from vtkmodules.vtkRenderingVolume import (
    vtkUnstructuredGridVolumeRayCastMapper,
    vtkUnstructuredGridVolumeRayIntegrator,
)
from vtkmodules.vtkCommonCore import vtkDoubleArray
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (the mapper's display helper)

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what, file=sys.stderr)


integrators = [
    piecewise.vtkPiecewiseHomogeneousIntegrator,
    piecewise.vtkPiecewiseLinearIntegrator,
    piecewise.vtkPiecewisePartialPreIntegrator,
    piecewise.vtkPiecewisePreIntegrator,
    piecewise.vtkPiecewiseQuadratureIntegrator,
    piecewise.vtkPiecewiseReferenceIntegrator,
    piecewise.vtkPiecewiseAdaptiveIntegrator,
]
for cls in integrators:
    obj = cls()
    check(isinstance(obj, vtkUnstructuredGridVolumeRayIntegrator),
          cls.__name__ + " is a vtkUnstructuredGridVolumeRayIntegrator")
    check(obj.GetOpacityModel() == cls.EXTINCTION, "default opacity model is VTK's")
    obj.SetOpacityModelToOpacityPerUnitDistance()
    check(obj.GetOpacityModel() == cls.OPACITY_PER_UNIT_DISTANCE, "opacity model settable")

# The registry of names: every class, by its short and its class name.
names = [piecewise.vtkPiecewiseRayIntegrator.GetIntegratorName(i)
         for i in range(piecewise.vtkPiecewiseRayIntegrator.GetNumberOfIntegratorNames())]
check(sorted(names) == sorted(cls.__name__[len("vtkPiecewise"):-len("Integrator")]
                              for cls in integrators), "registry names %s" % names)
for name in names:
    made = piecewise.vtkPiecewiseRayIntegrator.NewByName(name)
    check(made is not None and made.GetClassName() == "vtkPiecewise%sIntegrator" % name,
          "NewByName(%r)" % name)
    check(made.GetReferenceCount() == 1, "NewByName's instance is owned by Python alone")
check(piecewise.vtkPiecewiseRayIntegrator.NewByName("vtkPiecewiseLinearIntegrator") is not None,
      "NewByName takes the class name")
check(piecewise.vtkPiecewiseRayIntegrator.NewByName("nosuch") is None, "unknown name: None")
# Labels (ParaView's PiecewiseIntegrator property) name the same classes.
for i, name in enumerate(names):
    label = piecewise.vtkPiecewiseRayIntegrator.GetIntegratorLabel(i)
    made = piecewise.vtkPiecewiseRayIntegrator.NewByName(label)
    check(made is not None and made.GetClassName() == "vtkPiecewise%sIntegrator" % name,
          "NewByName(label %r)" % label)
check(piecewise.vtkPiecewiseRayIntegrator.GetIntegratorLabel(len(names)) is None,
      "label past the end: None")
# Each states its bound and names a kernel a mapper can run (its own, or
# the exact one standing in).
for i, name in enumerate(names):
    bound = piecewise.vtkPiecewiseRayIntegrator.GetIntegratorBound(i)
    check(bound is not None and len(bound) > 10, "%s: documented bound %r" % (name, bound))
    made = piecewise.vtkPiecewiseRayIntegrator.NewByName(name)
    check(made.GetKernel() != made.KERNEL_NONE, "%s: a mapper kernel" % name)
    check(made.GetKernelIsOwn() == (name in ("Homogeneous", "Linear", "PartialPre", "Pre")),
          "%s: own kernel or the exact one standing in" % name)
check(piecewise.vtkPiecewiseRayIntegrator.GetIntegratorBound(-1) is None, "bound of -1: None")

# Drive one integrator by hand: a thick segment of constant scalar through
# the scene's transfer functions must give alpha = 1 - exp(-tau * l).
scene = piecewise.vtkPiecewiseSceneSource()
scene.SetResolution(2)
scene.Update()
check(scene.GetOutput().GetNumberOfCells() == 48, "2^3 hexahedra -> 48 tetrahedra")
prop = vtkVolumeProperty()
piecewise.vtkPiecewiseSceneSource.ConfigureProperty(prop)
vol = vtkVolume()
vol.SetProperty(prop)
mapper = vtkUnstructuredGridVolumeRayCastMapper()
vol.SetMapper(mapper)
integ = piecewise.vtkPiecewiseLinearIntegrator()
scalars = scene.GetOutput().GetPointData().GetScalars()
integ.Initialize(vol, scalars)
check(integ.IsValid(), "Initialize succeeds on the scene")

import math

lengths, near, far = vtkDoubleArray(), vtkDoubleArray(), vtkDoubleArray()
for arr, v in ((lengths, 0.3), (near, 0.45), (far, 0.45)):
    arr.InsertNextValue(v)
color = [0.0, 0.0, 0.0, 0.0]
integ.Integrate(lengths, near, far, color)
tau = prop.GetScalarOpacity().GetValue(0.45) / prop.GetScalarOpacityUnitDistance()
expected = 1.0 - math.exp(-tau * 0.3)
check(abs(color[3] - expected) < 1e-6, "alpha %g expected %g" % (color[3], expected))
rgb = prop.GetRGBTransferFunction().GetColor(0.45)
for c in range(3):
    check(abs(color[c] - rgb[c] * expected) < 1e-6, "premultiplied colour channel %d" % c)

# Full pre-integration with its resolutions chosen from a pixel tolerance
# (capped small to keep the test quick): the looked-up cells within half of it.
pre = piecewise.vtkPiecewisePreIntegrator()
pre.SetScalarResolution(64)
pre.SetLengthResolution(16)
pre.SetTableTolerance(1.0 / 256)
pre.Initialize(vol, scalars)
check(pre.IsValid(), "Pre with a TableTolerance initializes")
check(16 <= pre.GetTableScalarResolution() <= 64 and 4 <= pre.GetTableLengthResolution() <= 16,
      "resolutions chosen within the caps: %d x %d"
      % (pre.GetTableScalarResolution(), pre.GetTableLengthResolution()))
check(pre.GetTableError() <= 0.5 / 256, "measured error %g" % pre.GetTableError())
n, k = pre.GetTableScalarResolution(), pre.GetTableLengthResolution()
check(pre.GetTableMemory() == 4 * n * n * (1 + 3 * k) + (n - 1) * (n - 1),
      "memory reported with the exact-cell flags")
check(0.0 <= pre.GetExactShare() <= 1.0 and pre.GetNumberOfExactCells() >= 0, "exact share")

# A float render through the pipeline filter, from Python.
from vtkmodules.vtkRenderingCore import vtkCamera

camera = vtkCamera()
camera.SetPosition(3, 2, 4)
camera.SetFocalPoint(0, 0, 0)
render = piecewise.vtkPiecewiseRayCastImageFilter()
render.SetInputConnection(scene.GetOutputPort())
render.SetCamera(camera)
render.SetVolumeProperty(prop)
render.SetImageSize(24, 16)
render.SetRayIntegrator(piecewise.vtkPiecewisePartialPreIntegrator())
render.Update()
image = render.GetOutput()
check(image.GetDimensions() == (24, 16, 1), "image size %s" % (image.GetDimensions(),))
rgba = image.GetPointData().GetArray("RGBA")
check(rgba is not None and rgba.GetNumberOfComponents() == 4, "float RGBA array")
if rgba is not None:
    alpha = [rgba.GetComponent(i, 3) for i in range(rgba.GetNumberOfTuples())]
    check(max(alpha) > 0.05 and min(alpha) >= 0.0 and max(alpha) <= 1.0,
          "the scene is visible, alpha in [0, 1]")
    center = rgba.GetTuple4(8 * 24 + 12)
    check(center[3] > 0.05, "the centre pixel sees the volume")
check(render.GetNumberOfSegments() > 0, "segments counted")

# The float image through OpenEXR and back, with the header attributes.
import os
import tempfile

from vtkmodules.vtkRenderingVolume import vtkUnstructuredGridVolumeRayCastFunction

check(isinstance(piecewise.vtkPiecewiseRayCastFunction(), vtkUnstructuredGridVolumeRayCastFunction),
      "the ray-cast function is a vtkUnstructuredGridVolumeRayCastFunction")
path = os.path.join(tempfile.gettempdir(), "piecewise-python-%d.exr" % os.getpid())
writer = piecewise.vtkOpenEXRWriter()
writer.SetInputConnection(render.GetOutputPort())
writer.SetFileName(path)
writer.SetIntegratorName("PiecewisePartialPre")
writer.SetCamera(camera)
writer.Write()
reader = piecewise.vtkOpenEXRReader()
check(reader.CanReadFile(path) > 0, "the reader recognises the file")
reader.SetFileName(path)
reader.Update()
back = reader.GetOutput().GetPointData().GetArray("RGBA")
check(back is not None and back.GetNumberOfTuples() == 24 * 16, "EXR round trip size")
if back is not None and rgba is not None:
    check(all(back.GetComponent(i, c) == rgba.GetComponent(i, c)
              for i in range(back.GetNumberOfTuples()) for c in range(4)),
          "float EXR round trip is exact")
check(reader.GetIntegratorName() == "PiecewisePartialPre", "integrator name attribute")
os.remove(path)

# The projected-tetrahedra mapper from Python: its kernel choice (rendering
# is covered by the C++ baselines).
PT = piecewise.vtkPiecewiseProjectedTetrahedraMapper
check(PT.GetKernelFor(piecewise.vtkPiecewiseLinearIntegrator()) == PT.KERNEL_LINEAR,
      "PT mapper: the linear integrator's GPU kernel")
check(PT.GetKernelFor(piecewise.vtkPiecewisePartialPreIntegrator()) == PT.KERNEL_PSI_TABLE,
      "PT mapper: the partial pre-integrator's GPU kernel")
pt = PT()
check(pt.GetRayIntegrator() is not None
      and pt.GetRayIntegrator().GetClassName() == "vtkPiecewiseLinearIntegrator",
      "PT mapper: the documented default integrator before any render")
pt.SetRayIntegrator(piecewise.vtkPiecewiseHomogeneousIntegrator())
check(pt.GetRayIntegrator().GetClassName() == "vtkPiecewiseHomogeneousIntegrator",
      "PT mapper keeps its integrator")

# The float image as numpy, top row first, from the filter and the mapper;
# the mapper's image outlives its window.
import numpy
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow

array = piecewise.float_image_to_numpy(render)
check(array.shape == (16, 24, 4) and array.dtype == numpy.float32, "numpy H x W x 4 float32")
check(array[0, 5, 3] == rgba.GetComponent(15 * 24 + 5, 3)
      and array[15, 5, 3] == rgba.GetComponent(5, 3), "numpy rows top first")


def render_once(mapper, width, height):
    """Draw the scene with `mapper` in a new off-screen window, then close it."""
    mapper.SetInputConnection(scene.GetOutputPort())
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    window.Render()
    window.Finalize()  # closes the window: its framebuffers are released


render_once(pt, 40, 30)
shown = piecewise.float_image_to_numpy(pt)
check(shown.shape == (30, 40, 4) and shown[..., 3].max() > 0.05,
      "the mapper's float image after its window closed: %s, max alpha %g"
      % (shown.shape, shown[..., 3].max()))
# Messages stay readable when VTK's display of them is off (as vedo does).
from vtkmodules.vtkCommonCore import vtkObject
from vtkmodules.vtkRenderingVolume import vtkUnstructuredGridHomogeneousRayIntegrator

vtkObject.GlobalWarningDisplayOff()
silent = PT()
silent.SetRayIntegrator(vtkUnstructuredGridHomogeneousRayIntegrator())
render_once(silent, 20, 20)
check("error: " in silent.GetLastMessage() and "no GPU kernel" in silent.GetLastMessage(),
      "the mapper's refusal is readable with messages off: %r" % silent.GetLastMessage())
bad = vtkVolumeProperty()
bad.SetScalarOpacityUnitDistance(0.0)
piecewise.vtkPiecewiseSceneSource.ConfigureProperty(bad)
bad.SetScalarOpacityUnitDistance(0.0)
quiet = piecewise.vtkPiecewiseLinearIntegrator()
bad_volume = vtkVolume()
bad_volume.SetProperty(bad)
quiet.Initialize(bad_volume, scalars)
check(not quiet.IsValid() and "unit distance" in quiet.GetLastMessage(),
      "the integrator's error is readable with messages off: %r" % quiet.GetLastMessage())
vtkObject.GlobalWarningDisplayOn()

try:
    piecewise.float_image_to_numpy(PT())
    check(False, "an unrendered mapper has no image: ValueError")
except ValueError:
    pass

if failures:
    print(len(failures), "failure(s)", file=sys.stderr)
    sys.exit(1)
print("python: all checks passed")
