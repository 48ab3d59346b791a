"""The steps of the method, one module each, in the order the data flows (paper, sections 2-3).

1. :mod:`~facerig.method.load` -- a mesh file into a :class:`~facerig.mesh.FaceMesh`;
2. :mod:`~facerig.method.orient` -- the canonical frame (facing and up axes);
3. :mod:`~facerig.method.depth` -- the frontal orthographic depth image and its framing;
4. :mod:`~facerig.method.descriptors` and :mod:`~facerig.method.watershed` -- the filter
   sequence and the basins of each filtered image;
5. :mod:`~facerig.method.register` -- basins matched both ways through a growing 2D RBF warp:
   the landmark pairs;
6-7. :mod:`~facerig.method.transfer` -- the 3D RBF that carries the feature points, and the
   dense registration that carries the weights.

Beside them, what a rig needs from them against a reference: the target's pose and framing
told apart by a quick registration (:mod:`~facerig.method.hypotheses`,
:mod:`~facerig.method.headpose`, :mod:`~facerig.method.framing`), the left/right symmetry and
the warp's extra landmarks (:mod:`~facerig.method.symmetry`), the feature points and joints
carried and refined (:mod:`~facerig.method.rig_transfer`), the skin weights
(:mod:`~facerig.method.weight_transfer`) and the expression shapes (:mod:`~facerig.method.shape_transfer`).

A step imports from the steps before it (and from :mod:`facerig.io`, :mod:`facerig.mesh`,
:mod:`facerig.errors`), never from a later one; the modules a rig needs against a reference
come after what they read (the reference's depth image, the options, the result's types).
``tests/test_architecture.py`` checks it.
"""
