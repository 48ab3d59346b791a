"""Reading and writing, shared by every step: atomic writes, npz arrays, JSON with schemas, the
glTF accessor reader, USD polygon triangulation, and where the packaged data lies.

Imports no other part of facerig but :mod:`facerig.errors`.
"""
