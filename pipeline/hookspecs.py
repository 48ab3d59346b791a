"""Hook specifications: what a facerig plugin may provide.

A plugin is a module (or any object) whose functions carry :data:`hookimpl` and match these
names. Built-in plugins live in the ``plugins`` package and are registered through the same
entry points a third-party package uses::

    [project.entry-points."facerig.exporters"]
    my_format = "my_package.my_module"

Entry-point groups: ``facerig.references``, ``facerig.descriptors``, ``facerig.exporters``,
``facerig.weights``. The group only says where a plugin was found; any plugin may implement any
hook.
"""

from __future__ import annotations

import pluggy

hookspec = pluggy.HookspecMarker("facerig")
hookimpl = pluggy.HookimplMarker("facerig")


@hookspec
def facerig_descriptors():
    """Return a dict ``{name: function}`` of depth-image descriptors.

    A descriptor is ``f(depth, mask, scale) -> image``: ``depth`` is the frontal depth image
    (distance from the viewer, so protrusions are small), ``mask`` the face pixels, ``scale``
    the face size in pixels (radii are fractions of it). The result is segmented by watershed,
    so its minima should be the regions worth matching.
    """


@hookspec
def facerig_exporters():
    """Return a list of exporters: objects with ``name``, ``suffixes`` (tuple such as
    ``(".glb", ".gltf")``) and ``write(result, path, **options)`` which writes a
    :class:`facerig.rig.RigResult` to ``path`` (atomically)."""


@hookspec
def facerig_references():
    """Return a list of reference package directories (``pathlib.Path``) this plugin ships."""


@hookspec
def facerig_weight_methods():
    """Return a dict ``{name: function}`` of weight-transfer methods.

    ``f(reference_weights, triangles, barycentric, **options) -> (V, J) dense weights`` where
    ``triangles`` are the reference triangles each target vertex landed in and
    ``barycentric`` its coordinates there.
    """
