"""Frame of vtkPiecewiseRayCastImageFilter on a real mesh, for profiling.

  PYTHONPATH=build/lib/python3/site-packages perf record -F 999 -g \
      /usr/bin/python3 Documentation/profile/profile_filter.py Testing/Data/post.vtk 512 4 [Integrator]
  perf report --no-children --sort symbol

NAME may be 'generated' (vtkPiecewiseSceneSource and its own property, as
frame_ratios.py). Renders once (mesh preparation, untimed), then REPS frames with the camera
turned by 1 degree each; prints ms per frame and ns per segment.
"""
import sys, time
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
from vtkmodules.vtkIOExodus import vtkExodusIIReader
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkRenderingCore import vtkCamera, vtkVolumeProperty
import piecewise
name, size, reps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
integ = sys.argv[4] if len(sys.argv) > 4 else "Adaptive"
if name == 'generated':
    src = piecewise.vtkPiecewiseSceneSource(); src.Update(); grid = src.GetOutput()
elif name.endswith('.vtk'):
    r = vtkUnstructuredGridReader(); r.SetFileName(name); r.ReadAllScalarsOn(); r.Update()
    grid = r.GetOutput(); grid.GetPointData().SetActiveScalars('Pressure')
else:
    r = vtkExodusIIReader(); r.SetFileName(name); r.UpdateInformation(); r.SetPointResultArrayStatus('Temp', 1); r.Update()
    a = vtkAppendFilter(); a.AddInputData(r.GetOutput().GetBlock(0).GetBlock(0)); a.Update()
    t = vtkDataSetTriangleFilter(); t.SetInputConnection(a.GetOutputPort()); t.Update()
    grid = t.GetOutput(); grid.GetPointData().SetActiveScalars('Temp')
prop = vtkVolumeProperty()
rg = grid.GetPointData().GetScalars().GetRange(); bb = grid.GetBounds()
if name == 'generated':
    piecewise.vtkPiecewiseSceneSource.ConfigureProperty(prop)
else:
    piecewise.vtkPiecewiseSceneSource.ConfigureProperty(prop, rg[0], rg[1], 0.05 * max(bb[1]-bb[0], bb[3]-bb[2], bb[5]-bb[4]))
b = grid.GetBounds(); c = [(b[0]+b[1])/2, (b[2]+b[3])/2, (b[4]+b[5])/2]
cam = vtkCamera(); cam.SetFocalPoint(c); d = max(b[1]-b[0], b[3]-b[2], b[5]-b[4])
cam.SetPosition(c[0]+d, c[1]-1.5*d, c[2]+0.8*d); cam.SetViewUp(0,0,1)
f = piecewise.vtkPiecewiseRayCastImageFilter(); f.SetInputData(grid); f.SetVolumeProperty(prop); f.SetCamera(cam); f.SetImageSize(size, size)
f.SetRayIntegrator(piecewise.vtkPiecewiseRayIntegrator.NewByName(integ))
f.Update()
t0 = time.perf_counter()
for k in range(reps):
    cam.Azimuth(1); f.Modified(); f.Update()
dt = (time.perf_counter() - t0) / reps
print("%s %d^2 %s: %.1f ms/frame, %d segments, %.1f ns/segment, %d tets" % (name.split('/')[-1], size, integ, dt*1e3, f.GetNumberOfSegments(), dt*1e9/f.GetNumberOfSegments(), f.GetNumberOfTetrahedra()))
