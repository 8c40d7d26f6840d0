"""Piecewise: piecewise integrators of the volume rendering integral for VTK.

    import piecewise
    mapper.SetRayIntegrator(piecewise.vtkPiecewiseLinearIntegrator())
"""
# VTK's own wrapped modules must be loaded first so that the base classes
# (vtkUnstructuredGridVolumeRayIntegrator, ...) are known to Python.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkIOImage  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401
import vtkmodules.vtkRenderingVolume  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the projected-tetrahedra mapper's backend)

from .PiecewiseIntegration import *  # noqa: F401,F403
from .PiecewiseIOOpenEXR import *  # noqa: F401,F403
from .PiecewiseRenderingOpenGL import *  # noqa: F401,F403

__version__ = "@PROJECT_VERSION@"


def float_image_to_numpy(source):
    """The float RGBA image of `source` as an H x W x 4 numpy array, top row
    first (as image libraries and matplotlib expect), premultiplied linear
    RGBA, a copy.

    `source` is a vtkPiecewiseProjectedTetrahedraMapper (its GetFloatImage()
    after a render), a vtkPiecewiseRayCastImageFilter (its output, updated
    here) or a vtkImageData with a 4-component "RGBA" (or active) float
    array. Raises ValueError when there is no image (nothing rendered yet).
    """
    import numpy  # only this helper needs it (Debian: python3-numpy)
    from vtkmodules.util.numpy_support import vtk_to_numpy

    image = source
    if hasattr(source, "GetFloatImage"):
        image = source.GetFloatImage()
    elif hasattr(source, "GetOutput") and hasattr(source, "Update"):
        source.Update()
        image = source.GetOutput()
    data = image.GetPointData() if image is not None else None
    rgba = data.GetArray("RGBA") if data is not None else None
    if rgba is None and data is not None:
        rgba = data.GetScalars()
    width, height, _ = image.GetDimensions() if image is not None else (0, 0, 0)
    if rgba is None or rgba.GetNumberOfComponents() != 4 or width * height == 0:
        raise ValueError("no float RGBA image: render first (an empty input, a refused "
                         "input or a transparent volume draws nothing)")
    # VTK's row 0 is the bottom of the image.
    return numpy.array(vtk_to_numpy(rgba).reshape(height, width, 4)[::-1])
