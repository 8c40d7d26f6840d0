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
