"""Step 1b — repair: make a target mesh one the method can work on, and say what was done.

What is repaired (with trimesh, on a copy: the asset itself is written back as it was read):

* duplicate vertices: vertices at the same position with the same texture coordinates and
  normals (a seam's vertices differ in one of them and are left alone) are merged;
* triangles that use a vertex twice or have no area are left out;
* vertices no triangle uses are left out;
* inconsistent winding (neighbouring triangles facing opposite ways) is made consistent
  (:func:`trimesh.repair.fix_winding`).

The rig is made on the repaired mesh and carried back to the mesh as read
(:meth:`RepairedMesh.restore`): every vertex gets the weights of the repaired vertex it became,
and a vertex that was left out those of the nearest repaired vertex. Each repair is a
:class:`Repair` for the report (``repairs``) and a warning.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from facerig.mesh import FaceMesh, used_mask


@dataclass(frozen=True)
class Repair:
    """One repair: its kind, how many elements it touched, and a sentence for the report."""

    kind: str
    count: int
    message: str

    def as_dict(self) -> dict:
        return {"kind": self.kind, "count": self.count, "message": self.message}


@dataclass(frozen=True, eq=False)
class RepairedMesh:
    """The mesh the method is given, and how to carry its rig back.

    Attributes
    ----------
    original : FaceMesh
        The mesh as read.
    mesh : FaceMesh
        The repaired mesh (``original`` itself when nothing needed repairing).
    vertex_map : (V_original,) int64
        The vertex of ``mesh`` each vertex of ``original`` became (or, left out, the nearest).
    repairs : tuple of Repair
    """

    original: FaceMesh
    mesh: FaceMesh
    vertex_map: np.ndarray
    repairs: tuple[Repair, ...]

    def restore(self, result):
        """``result`` (a rig of :attr:`mesh`) as a rig of :attr:`original`."""
        if self.mesh is self.original:
            return result
        weights = result.weights[self.vertex_map].tocsr()
        shapes = getattr(result, "shapes", None)
        if shapes is not None:
            shapes = replace(
                shapes,
                deltas=shapes.deltas[:, self.vertex_map],
                inbetween_deltas=shapes.inbetween_deltas[:, self.vertex_map],
            )
        head = getattr(result, "head", None)
        if head is not None:  # the original's triangles whose corners are all in the head
            inside = head.vertices(self.mesh)[self.vertex_map]
            head = replace(head, triangles=inside[self.original.triangles].all(axis=1))
        return replace(result, mesh=self.original, weights=weights, shapes=shapes, head=head)


#: The odd multiplier of :func:`_row_hashes` (2^64 over the golden ratio).
_HASH_STEP = np.uint64(0x9E3779B97F4A7C15)


def _row_hashes(key: np.ndarray) -> np.ndarray:
    """(N,) a 64-bit hash of the bits of each row of the float64 ``key`` (N, C): equal rows
    hash alike (-0.0 counts as 0.0)."""
    bits = np.ascontiguousarray(key + 0.0).view(np.uint64)  # + 0.0: -0.0 is 0.0, as it compares
    h = np.zeros(len(key), np.uint64)
    for c in range(bits.shape[1]):
        h ^= bits[:, c]
        h *= _HASH_STEP
        h ^= h >> np.uint64(29)
    return h


def _duplicates(mesh: FaceMesh) -> tuple[np.ndarray, int]:
    """The representative of each vertex among those equal to it in position, UV and normal:
    the lowest index among them."""
    columns = [mesh.vertices]
    if mesh.uv is not None:
        columns.append(mesh.uv)
    if mesh.normals is not None:
        columns.append(mesh.normals)
    key = np.hstack(columns).astype(np.float64, copy=False)
    # equal rows are neighbours in a stable sort of the rows' hashes, the lowest index first;
    # where every pair of neighbours that hash alike is equal, the runs of one hash are the
    # groups (on a 1.5M-triangle scan 0.10 s against the lexsort's 0.35 s); a collision of
    # unequal rows (or a NaN) falls back on the lexsort
    hashes = _row_hashes(key)
    order = np.argsort(hashes, kind="stable")
    hashes = hashes[order]
    new = np.ones(len(key), bool)
    np.not_equal(hashes[1:], hashes[:-1], out=new[1:])
    alike = np.flatnonzero(~new[1:])
    if not np.all(key[order[alike]] == key[order[alike + 1]]):
        order, new = _sorted_groups(key)
    first = order[new]  # the lowest index of each group (the sorts are stable)
    rep = np.empty(len(key), np.int64)
    rep[order] = first[np.cumsum(new) - 1]
    return rep, int(mesh.n_vertices - len(first))


def _sorted_groups(key: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A stable sort of the rows of ``key`` (a lexsort of the columns) and where each run of
    equal rows starts in it: ``np.unique(key, axis=0, return_index=True,
    return_inverse=True)``'s answer by a pass over neighbours (on a 1.5M-triangle scan 0.45 s
    against 1.0 s)."""
    order = np.lexsort(key.T[::-1])
    ordered = key[order]
    new = np.ones(len(ordered), bool)
    np.any(ordered[1:] != ordered[:-1], axis=1, out=new[1:])
    return order, new


def winding_consistent(triangles: np.ndarray) -> bool:
    """Whether every edge two triangles share is run one way by one and the other way by the
    other (edges of one triangle or of three and more are not looked at):
    :attr:`trimesh.Trimesh.is_winding_consistent` of a mesh of at least one triangle, by one
    sort of the edges' keys instead of trimesh's grouping of edge rows (a third of the time
    on a scan)."""
    if not len(triangles):
        return False
    t = np.asarray(triangles, np.int64)
    u = t.ravel()
    v = t[:, [1, 2, 0]].ravel()
    n = int(t.max()) + 1
    # the unordered edge, and which way the triangle runs it, in one sortable key
    key = np.sort((np.minimum(u, v) * n + np.maximum(u, v)) * 2 + (u < v))
    edge = key >> 1
    same = edge[1:] == edge[:-1]
    # pairs (i, i + 1) of one edge that no third occurrence joins
    pair = same.copy()
    pair[1:] &= ~same[:-1]
    pair[:-1] &= ~same[1:]
    i = np.flatnonzero(pair)
    return bool(np.all(key[i + 1] - key[i] == 1))


def doubled_areas(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(T,) twice each triangle's area, ``|(b - a) x (c - a)|``: the same bits as
    ``np.linalg.norm(np.cross(...), axis=1)`` of the (T, 3, 3) corners, a coordinate at a time
    (on a 1.5M-triangle scan 0.08 s against 0.23 s)."""
    cols = np.ascontiguousarray(np.asarray(vertices, np.float64).T)
    x, y, z = (cols[c][triangles] for c in range(3))  # (T, 3) each
    ax, ay, az = x[:, 1] - x[:, 0], y[:, 1] - y[:, 0], z[:, 1] - z[:, 0]
    bx, by, bz = x[:, 2] - x[:, 0], y[:, 2] - y[:, 0], z[:, 2] - z[:, 0]
    cx, cy, cz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    return np.sqrt(cx * cx + cy * cy + cz * cz)


def repair_mesh(mesh: FaceMesh) -> RepairedMesh:
    """Repair ``mesh`` for the method (see the module's docstring)."""
    import trimesh

    repairs: list[Repair] = []
    rep, n_dup = _duplicates(mesh)
    tris = rep[mesh.triangles]
    if n_dup:
        repairs.append(Repair("duplicate_vertices", n_dup, f"{n_dup} duplicate vertices merged"))
    area = doubled_areas(mesh.vertices, tris)
    repeated = (tris[:, 0] == tris[:, 1]) | (tris[:, 1] == tris[:, 2]) | (tris[:, 0] == tris[:, 2])
    degenerate = repeated | (area <= 1e-12 * mesh.diagonal**2)
    if degenerate.any():
        n = int(degenerate.sum())
        repairs.append(Repair("degenerate_triangles", n, f"{n} triangles without area left out"))
    keep_tri = ~degenerate
    used = used_mask(mesh.n_vertices, tris[keep_tri])
    unreferenced = ~used_mask(mesh.n_vertices, mesh.triangles)
    if unreferenced.any():
        n = int(unreferenced.sum())
        repairs.append(Repair("unreferenced_vertices", n, f"{n} vertices no triangle uses left out"))
    kept = np.flatnonzero(used)
    remap = np.full(mesh.n_vertices, -1, np.int64)
    remap[kept] = np.arange(len(kept))
    new_tris = remap[tris[keep_tri]]
    part = None if mesh.part_of_triangle is None else mesh.part_of_triangle[keep_tri]
    if not winding_consistent(new_tris):
        fixed = trimesh.Trimesh(mesh.vertices[kept], new_tris, process=False, validate=False)
        before = fixed.faces.copy()
        trimesh.repair.fix_winding(fixed)
        flipped = int((fixed.faces != before).any(axis=1).sum())
        if flipped:
            message = f"{flipped} triangles turned to wind as their neighbours"
            repairs.append(Repair("inconsistent_winding", flipped, message))
            new_tris = np.asarray(fixed.faces)
    if not repairs:
        return RepairedMesh(mesh, mesh, np.arange(mesh.n_vertices), ())
    repaired = replace(
        mesh,
        vertices=mesh.vertices[kept],
        triangles=new_tris,
        part_of_triangle=part,
        uv=None if mesh.uv is None else mesh.uv[kept],
        normals=None if mesh.normals is None else mesh.normals[kept],
    )
    vertex_map = remap[rep]
    lost = vertex_map < 0
    if lost.any():  # left out: the nearest kept vertex
        from scipy.spatial import cKDTree

        vertex_map[lost] = cKDTree(repaired.vertices).query(mesh.vertices[lost])[1]
    return RepairedMesh(mesh, repaired, vertex_map, tuple(repairs))
