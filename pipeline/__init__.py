"""facerig: rig a face mesh automatically by transfer from a rigged reference face.

The method (one module per step, data flowing one way)::

    load -> orient -> depth -> descriptors/watershed -> register -> transfer -> export

>>> from pipeline import rig_face, load_mesh, load_reference   # doctest: +SKIP
>>> result = rig_face(load_mesh("face.obj"), load_reference("references/human"))  # doctest: +SKIP
>>> result.feature_points["nose_tip"]                           # doctest: +SKIP
"""

from __future__ import annotations

__version__ = "0.1.0"

from .errors import FacerigError, InputError
from .mesh import FaceMesh
from .reference import Reference, load_reference, save_reference
from .result import LandmarkPairs, RigResult

__all__ = [
    "FacerigError",
    "InputError",
    "FaceMesh",
    "Reference",
    "load_reference",
    "save_reference",
    "LandmarkPairs",
    "RigResult",
    "__version__",
]


def __getattr__(name):  # lazy: importing the package stays cheap
    if name == "rig_face":
        from .rig import rig_face

        return rig_face
    if name == "load_mesh":
        from .load import load_mesh

        return load_mesh
    raise AttributeError(name)
