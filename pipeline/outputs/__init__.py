"""What a rig becomes: files, pictures, and checks of those files.

- :mod:`~facerig.outputs.export` -- writes a :class:`~facerig.result.RigResult` through the
  exporter plugins (:mod:`facerig.plugins.gltf`, :mod:`facerig.plugins.usd`), chosen by suffix;
- :mod:`~facerig.outputs.preview` -- the PNG preview;
- :mod:`~facerig.outputs.validate` -- ``facerig validate``: UsdValidation, the Khronos
  glTF-Validator and facerig's own skin checks.

May import everything before it; the command line imports it, never the other way round.
"""
