"""Small rigged faces for the exporter tests, built without the registration pipeline.

A sphere stands in for a face: the root joint sits at its centre and one joint per standard
feature point on its front half; smooth weights fall off with distance from each joint (the
eight largest kept, normalised).
"""

from __future__ import annotations

import numpy as np
import trimesh

from facerig.conventions import FP_NAMES
from facerig.mesh import FaceMesh
from facerig.references.package import sparse_top_k, star_skeleton
from facerig.result import LandmarkPairs, RigResult


def empty_landmarks() -> LandmarkPairs:
    z2, z3 = np.zeros((0, 2)), np.zeros((0, 3))
    return LandmarkPairs(z2, z2, z3, z3, np.zeros(0, dtype=np.int32))


def make_rig(
    subdivisions: int = 3,
    radius: float = 10.0,
    center=(0.5, 2.0, -1.0),
    up: str = "+y",
    parts: bool = False,
    uv: bool = True,
    k: int = 8,
    meters_per_unit: float | None = 0.01,
    seed: int = 0,
    hierarchy: str = "star",
) -> RigResult:
    """A rigged sphere (``subdivisions=3``: 642 vertices) with 21 joints.

    ``hierarchy="star"`` parents every FP joint to the root; ``"tree"`` makes a deeper tree
    (each FP joint's parent is an earlier joint), to exercise the composition of local poses.
    """
    sphere = trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius)
    v = np.asarray(sphere.vertices, dtype=np.float64)
    tris = np.asarray(sphere.faces, dtype=np.int64)
    rng = np.random.default_rng(seed)
    # FP joints on the front (+z) cap, spread by a golden-angle spiral
    n = len(FP_NAMES)
    i = np.arange(n) + 0.5
    polar = np.arccos(1 - i / n * 0.9)  # within ~85 degrees of +z
    az = np.pi * (3 - np.sqrt(5)) * i
    dirs = np.column_stack([np.sin(polar) * np.cos(az), np.sin(polar) * np.sin(az), np.cos(polar)])
    fps = dirs * radius
    skeleton = star_skeleton(np.zeros(3), dict(zip(FP_NAMES, fps)))
    dist = np.linalg.norm(v[:, None, :] - fps[None, :, :], axis=2)
    dense = np.exp(-((dist / (0.35 * radius)) ** 2))
    dense = np.column_stack([np.full(len(v), 0.05), dense])  # the root holds the back
    weights = sparse_top_k(dense, k)
    if up == "+z":  # the same head lying in a Z-up frame: (x, y, z) -> (x, -z, y)
        rot = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], dtype=np.float64)
    else:
        rot = np.eye(3)
    c = np.asarray(center, dtype=np.float64)
    v = v @ rot.T + c
    joints = skeleton.positions @ rot.T + c
    normals = np.asarray(sphere.vertex_normals) @ rot.T
    uvs = None
    if uv:
        d = (v - c) @ rot  # sphere frame
        uvs = np.column_stack(
            [
                0.5 + np.arctan2(d[:, 0], d[:, 2]) / (2 * np.pi),
                0.5 + np.arcsin(np.clip(d[:, 1] / radius, -1, 1)) / np.pi,
            ]
        )
    part_of_triangle, part_names = None, ("mesh",)
    if parts:
        centers = (v[tris].mean(1) - c) @ rot
        part_of_triangle = (centers[:, 1] < -0.5 * radius).astype(np.int32)  # a "neck" part below
        part_names = ("skin", "neck")
    mesh = FaceMesh(
        v,
        tris,
        part_of_triangle=part_of_triangle,
        part_names=part_names,
        uv=uvs,
        normals=normals,
        up_axis="Z" if up == "+z" else "Y",
        meters_per_unit=meters_per_unit,
        source="<test sphere>",
    )
    parents = skeleton.parents
    if hierarchy == "tree":
        parents = (-1, 0) + tuple(int(p) for p in rng.integers(0, np.arange(2, n + 1)))
    return RigResult(
        mesh=mesh,
        reference_name="test-sphere",
        feature_points={name: fps[j] for j, name in enumerate(FP_NAMES)},
        joint_names=skeleton.names,
        joint_parents=parents,
        joint_positions=joints,
        weights=weights,
        landmarks=empty_landmarks(),
        up=up,
        facing="-y" if up == "+z" else "+z",
    )


_AXES = {"+x": (1, 0, 0), "-x": (-1, 0, 0), "+y": (0, 1, 0), "-y": (0, -1, 0), "+z": (0, 0, 1), "-z": (0, 0, -1)}


def gltf_frame(up: str, facing: str, meters_per_unit: float) -> np.ndarray:
    """The ``(4, 4)`` map from a rig's file coordinates to glTF's, from the glTF specification's
    own terms and not from the exporter: a model's up is +Y, its front +Z, units are metres,
    and the map is a rotation (right-handed to right-handed) times the unit scale.
    """
    u, f = (np.asarray(_AXES[a], dtype=np.float64) for a in (up, facing))
    source = np.column_stack([np.cross(u, f), u, f])  # the file's (side, up, front)
    rotation = np.eye(3) @ np.linalg.inv(source)  # ... onto glTF's (+X, +Y, +Z)
    m = np.eye(4)
    m[:3, :3] = rotation * meters_per_unit
    return m
