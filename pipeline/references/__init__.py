"""Reference rigs: reading and writing them, finding them, choosing one, making new ones.

- :mod:`~facerig.references.package` -- a reference package directory (manifest + rig file)
  and the :class:`~facerig.references.package.Reference` it holds;
- :mod:`~facerig.references.registry` -- every reference the plugins ship or
  ``$FACERIG_REFERENCE_PATH`` lists, by name (``load_reference``) or chosen (``auto``);
- :mod:`~facerig.references.selection` -- the depth signature of a face and the nearest
  reference;
- :mod:`~facerig.references.authoring` and :mod:`~facerig.references.falloff` -- skin weights
  for a mesh and its feature points (``facerig references author``);
- :mod:`~facerig.references.rig_import` -- a skinned glTF or UsdSkel rig as a reference
  (``facerig references add``).

May import :mod:`facerig.method`, :mod:`facerig.skinning` and the base modules; never the rig,
the outputs or the command line.
"""
