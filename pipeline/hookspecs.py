"""Hook specifications: what a facerig plugin may provide.

A plugin is a module (or any object) whose functions carry :data:`hookimpl` and are named like
the hooks below; it implements any of them. A third-party package declares its plugin modules as
entry points of the one group ``facerig``::

    [project.entry-points.facerig]
    my_format = "my_package.my_plugin"

Precedence, the same for every hook (descriptor names, weight-method names, exporter suffixes,
reference names): the built-in plugins come first, then the third-party plugins sorted by
distribution name and then entry-point name. A later implementation of the same name overrides
an earlier one, so a third-party plugin overrides a built-in; every override is a warning that
names both plugins (see :mod:`facerig.pluginmanager`). A plugin that fails to import, whose hook
raises or returns the wrong type is reported by name and skipped.

The values the hooks return have the types below: :data:`Descriptor`, :data:`WeightMethod` and
:class:`Exporter`.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np
import pluggy

if TYPE_CHECKING:
    from facerig.result import RigResult

hookspec = pluggy.HookspecMarker("facerig")
hookimpl = pluggy.HookimplMarker("facerig")

Descriptor = Callable[[np.ndarray, np.ndarray, float, float], np.ndarray]
"""A depth-image descriptor, called as ``descriptor(depth, mask, face_scale_px, radius)``.

Parameters
----------
depth : (H, W) float ndarray
    The frontal depth image: distance from the viewer, so protrusions are small.
mask : (H, W) bool ndarray
    The face pixels.
face_scale_px : float
    The face size in pixels.
radius : float
    The step's radius, as a fraction of ``face_scale_px`` (``"gaussian:0.1"`` gives 0.1).

Returns
-------
(H, W) float ndarray
    The descriptor image. It is segmented by watershed, so its minima should be the regions
    worth matching; pixels outside ``mask`` are ignored.
"""

WeightMethod = Callable[[np.ndarray, np.ndarray, np.ndarray, np.ndarray], np.ndarray]
"""A weight-transfer method, called as ``method(reference_weights, corners, barycentric, distances)``.

Each target vertex, sent back through the 3D RBF, landed on a triangle of the reference.

Parameters
----------
reference_weights : (V_ref, J) float64 ndarray
    The reference's dense skin weights.
corners : (V, 3) int ndarray
    The three reference vertices of the triangle each target vertex landed on.
barycentric : (V, 3) float ndarray
    The barycentric coordinates of the landing point in that triangle.
distances : (V, 3) float ndarray
    The distances from the landing point to the three corners.

Returns
-------
(V, J) float ndarray
    The target's dense weights; they are pruned to the strongest influences and renormalised
    afterwards.
"""


@runtime_checkable
class Exporter(Protocol):
    """A file format a rig can be written to, chosen by the output's suffix.

    Attributes
    ----------
    name : str
        The format's name (``"gltf"``).
    suffixes : tuple of str
        The lower-case file suffixes it writes, dot included (``(".glb", ".gltf")``).

    An exporter that writes more than the file it is given (a ``.gltf`` and its ``.bin``) may
    also define ``files(path) -> list[Path]``, the files writing ``path`` makes, so that a run
    checks all of their names before it starts. One that writes the whole asset back may define
    ``losses(asset, path) -> list[str]`` (what the format cannot carry: warned and listed in the
    report's ``not_carried``) and ``changes(asset, path) -> list[str]`` (what it must change in
    the asset's structure: the report's ``changed``).
    """

    name: str
    suffixes: tuple[str, ...]

    def write(self, result: RigResult, path: Path, **options: Any) -> list[Path] | None:
        """Write ``result`` to ``path``, every file through :func:`facerig.io.atomic.atomic_write`.

        ``atomic_write`` writes to a hidden temporary beside the file and renames it; inside a
        run's :class:`facerig.io.atomic.Transaction` the renames wait until every output of
        the run is written, so a failure or Ctrl-C anywhere leaves no partial set.

        Parameters
        ----------
        result : RigResult
            The rig to write.
        path : Path
            The output file; its suffix is one of :attr:`suffixes`.
        **options
            The keywords :func:`facerig.outputs.export.export_rig` was given, already checked:
            ``max_influences`` (int or None: all stored), ``animation``
            (:class:`facerig.skinning.skeleton.JointAnimation` or None), ``shape_animation``
            (:class:`facerig.skinning.animation.ShapeAnimation` or None: the weights of the
            rig's shapes over time), ``meters_per_unit`` (float or None: the mesh's own unit,
            else centimetres), ``name`` (str or None: the asset root's name), and ``asset``
            (the :class:`facerig.io.scene.Asset` the rig's mesh was read from, to write the
            whole asset back; given only when ``write`` takes it or ``**options``).

        Returns
        -------
        list of Path or None
            Every file written; None means ``[path]``.
        """


@hookspec
def facerig_descriptors() -> dict[str, Descriptor]:
    """Depth-image descriptors, by the name a descriptor sequence uses (``"gaussian"``).

    Returns
    -------
    dict of str to Descriptor
    """


@hookspec
def facerig_weight_methods() -> dict[str, WeightMethod]:
    """Weight-transfer methods, by the name ``rig_face(weight_method=...)`` uses.

    Returns
    -------
    dict of str to WeightMethod
    """


@hookspec
def facerig_exporters() -> list[Exporter]:
    """Exporters; each claims the suffixes it lists.

    Returns
    -------
    list of Exporter
    """


@hookspec
def facerig_references() -> list[Path]:
    """Reference package directories this plugin ships (each holds a ``reference.json``).

    Returns
    -------
    list of Path
        The package's name is the one its manifest declares.
    """
