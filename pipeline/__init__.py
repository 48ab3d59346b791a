"""facerig: rig a face mesh automatically by transfer from a rigged reference face.

The method, one module per step, data flowing one way (:mod:`facerig.method`)::

    load -> orient -> depth (+ framing) -> descriptors -> watershed -> register -> transfer

then :mod:`facerig.outputs` (export, preview, validate).

>>> from facerig import rig_face, load_mesh, load_reference   # doctest: +SKIP
>>> result = rig_face(load_mesh("face.obj"), load_reference("human"))  # doctest: +SKIP
>>> result.feature_points["nose_tip"]                           # doctest: +SKIP

Importing the package is cheap: the names below load their modules (and numpy, scipy,
trimesh, pxr ...) on first use.

facerig never prints: its messages go to the logger ``logging.getLogger("facerig")`` (modules
log to its children, such as ``facerig.cli.main``), which has a ``NullHandler``; add a handler
to see them.
"""

from __future__ import annotations

import importlib
import logging
import sys
import types

from facerig._version import __version__

# the library logs, the application decides what to show (the CLI: stderr, see facerig.cli)
logging.getLogger("facerig").addHandler(logging.NullHandler())

#: public name -> the module that defines it
_EXPORTS = {
    "FacerigError": "facerig.errors",
    "InputError": "facerig.errors",
    "FaceMesh": "facerig.mesh",
    "Reference": "facerig.references.package",
    "load_reference": "facerig.references.registry",
    "save_reference": "facerig.references.package",
    "LandmarkPairs": "facerig.result",
    "RigResult": "facerig.result",
    "RigOptions": "facerig.options",
    "rig_face": "facerig.rig",
    "load_mesh": "facerig.method.load",
    "ingest": "facerig.ingest",
    "IngestResult": "facerig.ingest",
    "animate_file": "facerig.animate",
}

__all__ = sorted(_EXPORTS) + ["__version__"]


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'facerig' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__():
    return __all__


class _Package(types.ModuleType):
    """``facerig`` itself: importing the submodule ``facerig.ingest`` (which Python binds as an
    attribute of the package) leaves ``facerig.ingest`` the function of that name."""

    def __setattr__(self, name, value):
        if isinstance(value, types.ModuleType) and _EXPORTS.get(name) == value.__name__ == f"facerig.{name}":
            value = getattr(value, name)
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
