"""Skeletons, skin weights and animation, independent of any file format.

- :mod:`~facerig.skinning.skeleton` -- joints, rest and bind matrices, linear blend skinning,
  joint animation tracks;
- :mod:`~facerig.skinning.weights` -- skin weights as a sparse matrix or as fixed-size
  influences;
- :mod:`~facerig.skinning.animation` -- reading and writing animation track files.

May import the base modules only (:mod:`facerig.errors`, :mod:`facerig.conventions`,
:mod:`facerig.io`).
"""
