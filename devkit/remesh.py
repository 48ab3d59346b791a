"""Re-meshing: the same surface with another topology and density.

The accuracy harness needs targets whose vertices share nothing with the reference's: a
method that rigs a re-meshed copy of the reference cannot lean on vertex indices, only on the
shape. :func:`remesh` resamples each part of a mesh with isotropic explicit remeshing (MeshLab's
split / collapse / flip / relax loop, through pymeshlab) at the edge length that gives the
requested triangle count, then trims the count with quadric edge-collapse decimation.
:func:`crop` keeps a subset of the triangles (a face-only cut of a whole head, say).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from facerig.mesh import FaceMesh

#: A part never gets fewer triangles than this (small closed shells such as eyeballs would
#: otherwise collapse into a few degenerate triangles).
MIN_PART_TRIANGLES = 120

#: The remeshing aims at this much above the count (then decimates to it); a result more than
#: this much below the count is remeshed again, finer.
COUNT_TOLERANCE = 0.05


#: Every parameter of MeshLab's isotropic explicit remeshing, at MeshLab's defaults. pymeshlab
#: keeps the value a parameter had in the previous call of a filter when a later call leaves it
#: out, so a call that names only some of them depends on what ran before in the process; every
#: call here names them all (:func:`isotropic_remeshing`, :func:`quadric_decimation`).
ISOTROPIC_DEFAULTS = dict(
    iterations=10,
    adaptive=False,
    selectedonly=False,
    featuredeg=30.0,
    checksurfdist=True,
    splitflag=True,
    collapseflag=True,
    swapflag=True,
    smoothflag=True,
    reprojectflag=True,
)
QUADRIC_DEFAULTS = dict(
    targetperc=0.0,
    qualitythr=0.3,
    preserveboundary=False,
    boundaryweight=1.0,
    preservenormal=False,
    preservetopology=False,
    optimalplacement=True,
    planarquadric=False,
    planarweight=0.001,
    qualityweight=False,
    autoclean=True,
    selected=False,
)


def _apply_filter(ms, name: str, defaults: dict, options: dict, **required) -> None:
    """Call pymeshlab filter ``name`` with ``required``, ``options`` and, for every other
    parameter, its entry in ``defaults``."""
    unknown = set(options) - set(defaults)
    if unknown:
        raise TypeError(f"unknown {name} options {sorted(unknown)}")
    getattr(ms, name)(**required, **{**defaults, **options})


def isotropic_remeshing(ms, targetlen, maxsurfdist, **options) -> None:
    """Run MeshLab's isotropic explicit remeshing on ``ms``'s current mesh with every parameter
    given (``targetlen`` and ``maxsurfdist`` as pymeshlab values, the rest from
    :data:`ISOTROPIC_DEFAULTS` unless overridden), so that the result never depends on earlier
    calls."""
    _apply_filter(
        ms,
        "meshing_isotropic_explicit_remeshing",
        ISOTROPIC_DEFAULTS,
        options,
        targetlen=targetlen,
        maxsurfdist=maxsurfdist,
    )


def quadric_decimation(ms, targetfacenum: int, **options) -> None:
    """Quadric edge-collapse decimation of ``ms``'s current mesh with every parameter given
    (see :func:`isotropic_remeshing`)."""
    _apply_filter(
        ms, "meshing_decimation_quadric_edge_collapse", QUADRIC_DEFAULTS, options, targetfacenum=int(targetfacenum)
    )


def _equilateral_edge(area: float, n_triangles: int) -> float:
    """Edge length of ``n_triangles`` equilateral triangles that tile ``area``."""
    return float(np.sqrt(4.0 * area / (np.sqrt(3.0) * max(n_triangles, 1))))


def _remesh_part(vertices: np.ndarray, triangles: np.ndarray, target: int, iterations: int):
    """Isotropically remesh one part to about ``target`` triangles (boundaries kept)."""
    import pymeshlab

    area = float(
        np.linalg.norm(
            np.cross(
                vertices[triangles[:, 1]] - vertices[triangles[:, 0]],
                vertices[triangles[:, 2]] - vertices[triangles[:, 0]],
            ),
            axis=1,
        ).sum()
        / 2
    )
    # aim a little finer than needed, then decimate down to the exact count
    edge = _equilateral_edge(area, int(target * (1 + 2 * COUNT_TOLERANCE)))
    for _attempt in range(3):
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(vertex_matrix=vertices, face_matrix=triangles.astype(np.int32)))
        # Boundary edges are creases for the VCG remesher: boundary vertices only slide along
        # the boundary, so an open face keeps its outline.
        isotropic_remeshing(
            ms,
            pymeshlab.PureValue(edge),
            pymeshlab.PureValue(edge * 0.25),
            iterations=iterations,
            featuredeg=45.0,
            checksurfdist=True,
        )
        n = ms.current_mesh().face_number()
        if n >= target * (1 - COUNT_TOLERANCE):
            break
        # too coarse (collapses near creases): refine the edge length and try again
        edge *= float(np.sqrt(max(n, 1) / target)) * 0.97
    if n > target:
        quadric_decimation(
            ms,
            int(target),
            preserveboundary=True,
            boundaryweight=2.0,
            preservenormal=True,
            preservetopology=True,
            optimalplacement=True,
            qualitythr=0.5,
            autoclean=True,
        )
    ms.meshing_remove_unreferenced_vertices()
    out = ms.current_mesh()
    if out.face_number() == 0:
        raise ValueError("remeshing left no triangle (degenerate part?)")
    return np.asarray(out.vertex_matrix(), dtype=np.float64), np.asarray(out.face_matrix(), dtype=np.int64)


def _triangle_areas(mesh: FaceMesh) -> np.ndarray:
    tri = mesh.vertices[mesh.triangles]
    return np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1) / 2


def _seam_groups(mesh: FaceMesh, parts: np.ndarray) -> list[list[int]]:
    """Parts joined by shared seam vertices, grouped (each group is remeshed as one surface)."""
    present = np.unique(parts)
    index = np.searchsorted(present, parts)
    # vertex x part incidence -> part x part adjacency through shared vertices
    inc = sp.csr_matrix(
        (np.ones(mesh.n_triangles * 3), (mesh.triangles.ravel(), np.repeat(index, 3))),
        shape=(mesh.n_vertices, len(present)),
    )
    inc.data[:] = 1.0
    n_groups, label = connected_components((inc.T @ inc) > 0, directed=False)
    return [[int(p) for p in present[label == k]] for k in range(n_groups)]


def remesh(mesh: FaceMesh, target_triangles: int, seed: int = 0, iterations: int = 8) -> FaceMesh:
    """Resample ``mesh`` into a new triangulation of about ``target_triangles`` triangles.

    Each part is remeshed on its own; parts joined by shared seam vertices (a face and the back
    of the head) are remeshed together as one surface, so that no crack opens along the seam,
    and each new triangle takes the part of the nearest old one. The total is shared among these
    groups by surface area, with at least :data:`MIN_PART_TRIANGLES` a group. Vertices and
    triangles are finally shuffled with ``seed``, so no index of the result refers to the
    input's numbering.

    Parameters
    ----------
    mesh : FaceMesh
        The surface to resample; open boundaries are kept.
    target_triangles : int
        Wanted triangle count of the whole result (reached within about 15 %).
    seed : int
        Seed of the vertex and triangle order of the result.
    iterations : int
        Iterations of the isotropic remeshing loop.

    Returns
    -------
    FaceMesh
        A new mesh with the same part names, no UVs and no normals.

    Notes
    -----
    Deterministic: the same mesh, count and seed give the same arrays.
    """
    target_triangles = int(target_triangles)
    if target_triangles < 4:
        raise ValueError("target_triangles must be at least 4")
    parts = np.zeros(mesh.n_triangles, np.int32) if mesh.part_of_triangle is None else mesh.part_of_triangle
    groups = _seam_groups(mesh, parts)
    areas = _triangle_areas(mesh)
    group_area = np.array([areas[np.isin(parts, g)].sum() for g in groups])
    share = np.maximum(np.round(target_triangles * group_area / group_area.sum()), MIN_PART_TRIANGLES).astype(int)

    all_v, all_t, all_p, offset = [], [], [], 0
    for g, n in zip(groups, share):
        selected = np.isin(parts, g)
        sub, _keep = mesh.submesh(selected)
        v, t = _remesh_part(sub.vertices, sub.triangles, int(n), iterations)
        if len(g) == 1:
            label = np.full(len(t), g[0], np.int32)
        else:  # each new triangle takes the part of the nearest old triangle
            old_centres = sub.vertices[sub.triangles].mean(1)
            _, nearest = cKDTree(old_centres).query(v[t].mean(1))
            label = parts[selected][nearest]
        all_v.append(v)
        all_t.append(t + offset)
        all_p.append(label)
        offset += len(v)
    vertices = np.concatenate(all_v)
    triangles = np.concatenate(all_t)
    part_of_triangle = np.concatenate(all_p)

    rng = np.random.default_rng(seed)
    vperm = rng.permutation(len(vertices))  # new position -> old index
    inverse = np.empty_like(vperm)
    inverse[vperm] = np.arange(len(vperm))
    tperm = rng.permutation(len(triangles))
    triangles = inverse[triangles[tperm]]
    # rotate the corners of each triangle (keeps the winding, changes the first corner)
    shift = rng.integers(0, 3, len(triangles))
    cols = (np.arange(3)[None, :] + shift[:, None]) % 3
    triangles = np.take_along_axis(triangles, cols, axis=1)

    return replace(
        mesh,
        vertices=vertices[vperm],
        triangles=triangles,
        part_of_triangle=None if mesh.part_of_triangle is None else part_of_triangle[tperm],
        uv=None,
        normals=None,
        metadata={**mesh.metadata, "remeshed": {"target_triangles": target_triangles, "seed": int(seed)}},
    )


def crop(mesh: FaceMesh, keep_triangles_mask: np.ndarray) -> FaceMesh:
    """The mesh of the kept triangles only (unused vertices dropped, parts kept).

    Parameters
    ----------
    mesh : FaceMesh
    keep_triangles_mask : (T,) bool
        True for each triangle to keep.
    """
    mask = np.asarray(keep_triangles_mask, dtype=bool)
    if mask.shape != (mesh.n_triangles,):
        raise ValueError(f"mask has shape {mask.shape}, expected ({mesh.n_triangles},)")
    if not mask.any():
        raise ValueError("crop keeps no triangle")
    sub, _keep = mesh.submesh(mask)
    return sub
