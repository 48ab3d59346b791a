"""Small rigged faces for the exporter tests, built without the registration pipeline.

A sphere stands in for a face: the root joint sits at its centre and one joint per standard
feature point on its front half; smooth weights fall off with distance from each joint (the
eight largest kept, normalised).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pygltflib
import trimesh

from facerig.conventions import FP_NAMES
from facerig.mesh import FaceMesh
from facerig.method.depth import WINDOW_HALF_SIZE, DepthImage, Framing
from facerig.method.orient import orientation
from facerig.method.shapes import ExpressionShapes
from facerig.result import LandmarkPairs, RigResult
from facerig.skinning.skeleton import star_skeleton
from facerig.skinning.weights import sparse_top_k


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


# -- skinned files written by hand, for the import tests -------------------------------------
#: Joints of :func:`sphere_rig_arrays` that have no standard name.
EXTRA = ("cheek_puff_l", "cheek_puff_r")


def sphere_rig_arrays(seed=0, names=None):
    """A sphere 'head' with joints at 20 FP-like places plus two extras, 4 random weights each."""
    rng = np.random.default_rng(seed)
    s = trimesh.creation.icosphere(3)
    v = np.asarray(s.vertices, dtype=np.float32)
    t = np.asarray(s.faces, dtype=np.uint32)
    names = list(names or ("root", *FP_NAMES, *EXTRA))
    front = v[v[:, 2] > 0.3]
    pos = np.vstack([[0, 0, 0], front[rng.choice(len(front), len(names) - 1, replace=False)] * 0.97]).astype(np.float32)
    joints = np.stack([rng.choice(len(names), 4, replace=False) for _ in range(len(v))]).astype(np.uint16)
    w = rng.random((len(v), 4)).astype(np.float32) + 0.05
    w /= w.sum(axis=1, keepdims=True)
    return v, t, names, pos, joints, w


def write_skinned_glb(path, v, t, names, pos, joints, w, split=False):
    """A skinned GLB written by hand with pygltflib (the layout a simple exporter writes)."""
    blobs, views, accessors = [], [], []

    def add(arr, target, comp, typ, minmax=False):
        data = np.ascontiguousarray(arr).tobytes()
        offset = sum(len(b) for b in blobs)
        blobs.append(data + b"\0" * (-len(data) % 4))
        views.append(pygltflib.BufferView(buffer=0, byteOffset=offset, byteLength=len(data), target=target))
        acc = pygltflib.Accessor(bufferView=len(views) - 1, componentType=comp, count=len(arr), type=typ)
        if minmax:
            acc.min, acc.max = arr.min(0).tolist(), arr.max(0).tolist()
        accessors.append(acc)
        return len(accessors) - 1

    a_pos = add(v, pygltflib.ARRAY_BUFFER, pygltflib.FLOAT, pygltflib.VEC3, True)
    half = len(t) // 2 if split else len(t)
    a_idx = add(t[:half].ravel(), pygltflib.ELEMENT_ARRAY_BUFFER, pygltflib.UNSIGNED_INT, pygltflib.SCALAR)
    a_idx2 = (
        add(t[half:].ravel(), pygltflib.ELEMENT_ARRAY_BUFFER, pygltflib.UNSIGNED_INT, pygltflib.SCALAR)
        if split
        else None
    )
    a_j = add(joints, pygltflib.ARRAY_BUFFER, pygltflib.UNSIGNED_SHORT, pygltflib.VEC4)
    a_w = add(w, pygltflib.ARRAY_BUFFER, pygltflib.FLOAT, pygltflib.VEC4)
    ibm = np.tile(np.eye(4, dtype=np.float32), (len(names), 1, 1))
    ibm[:, :3, 3] = -pos
    a_ibm = add(ibm.transpose(0, 2, 1).reshape(len(names), 16), None, pygltflib.FLOAT, pygltflib.MAT4)
    # joint nodes: root at 0, every other joint its child, translations relative to the root
    nodes = [pygltflib.Node(name=names[0], translation=pos[0].tolist(), children=list(range(1, len(names))))]
    nodes += [pygltflib.Node(name=n, translation=(pos[i] - pos[0]).tolist()) for i, n in enumerate(names) if i]
    mesh_node = len(nodes)
    nodes.append(pygltflib.Node(name="head", mesh=0, skin=0))
    attrs = dict(POSITION=a_pos, JOINTS_0=a_j, WEIGHTS_0=a_w)
    prims = [pygltflib.Primitive(attributes=pygltflib.Attributes(**attrs), indices=a_idx)]
    if split:  # a second primitive (another part) on the same vertices, as exporters write parts
        prims.append(pygltflib.Primitive(attributes=pygltflib.Attributes(**attrs), indices=a_idx2))
    gltf = pygltflib.GLTF2(
        scene=0,
        scenes=[pygltflib.Scene(nodes=[0, mesh_node])],
        nodes=nodes,
        meshes=[pygltflib.Mesh(primitives=prims)],
        skins=[pygltflib.Skin(joints=list(range(len(names))), inverseBindMatrices=a_ibm, skeleton=0)],
        accessors=accessors,
        bufferViews=views,
        buffers=[pygltflib.Buffer(byteLength=sum(len(b) for b in blobs))],
    )
    gltf.set_binary_blob(b"".join(blobs))
    gltf.save_binary(str(path))


#: The shapes of :func:`shaped_rig`.
SHAPES = ("jawOpen", "eyeBlinkLeft", "mouthSmileLeft")


def shaped_rig(inbetween: bool = False) -> RigResult:
    """A small rig with three named shapes (jawOpen with an inbetween at 0.5 if asked)."""
    rig = make_rig()
    v = rig.mesh.vertices
    rng = np.random.default_rng(3)
    low = np.where((v[:, 1] < v[:, 1].mean())[:, None], [0.0, -1.0, 0.3], 0.0)
    left = np.where((v[:, 0] > v[:, 0].mean())[:, None], rng.normal(scale=0.3, size=v.shape), 0.0)
    wide = 0.05 * (v - v.mean(axis=0)) * [1.0, 0.0, 0.0]
    deltas = np.stack([low, left, wide])
    extra = {}
    if inbetween:  # half way, the jaw has moved less than half and sideways
        extra = dict(inbetweens=(("jawOpen", 0.5),), inbetween_deltas=(0.3 * low + [0.2, 0, 0] * (low != 0))[None])
    return dataclasses.replace(rig, shapes=ExpressionShapes(SHAPES, deltas, "test", **extra))


def check_points_moved(out, carried: dict, truth: dict, moved, reference, width: float, before: float, after: float):
    """Assert that the rig ``out`` (a :class:`facerig.method.rig_transfer.TransferredRig`) moved the feature
    points ``moved`` from farther than ``before`` of ``width`` from ``truth`` (where
    ``carried`` had them) to nearer than ``after``, that each of their joints sits at its
    point, and that every other feature point stayed where ``carried`` had it."""
    for n in moved:
        was = np.linalg.norm(carried[n] - truth[n]) / width
        now = np.linalg.norm(out.feature_points[n] - truth[n]) / width
        assert was > before and now < after, (n, was, now)
        j = reference.joint_names.index(n)
        np.testing.assert_array_equal(out.joint_positions[j], out.feature_points[n])
    for n in truth:
        if n not in moved:
            np.testing.assert_array_equal(out.feature_points[n], carried[n])


def height_field(height, n: int = 200) -> DepthImage:
    """A frontal image of the surface ``z = height(x, y)`` over the window of face width W = 1
    (canonical coordinates, the face looking down +z), with its mesh: what the rules after the
    registration (:mod:`facerig.method.rules`) read, without a registration."""
    t = (np.arange(n) + 0.5) / n * 2.0 * WINDOW_HALF_SIZE - WINDOW_HALF_SIZE
    x, y = t[None, :].repeat(n, axis=0), t[::-1, None].repeat(n, axis=1)
    points = np.stack([x, y, height(x, y)], axis=-1)
    index = np.arange(n * n).reshape(n, n)
    a, b, c, d = index[:-1, :-1], index[:-1, 1:], index[1:, :-1], index[1:, 1:]
    triangles = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3), np.stack([b, c, d], -1).reshape(-1, 3)])
    mesh = FaceMesh(points.reshape(-1, 3), triangles)
    framing = Framing((0.0, 0.0), WINDOW_HALF_SIZE, 1.0, n)
    mask = np.ones((n, n), bool)
    return DepthImage(-points[..., 2], mask, np.zeros((n, n), np.int64), points, framing, orientation(), mesh)


def carried_on_front(image, point: np.ndarray, turn: float) -> np.ndarray:
    """The point of the horizontal section of ``image``'s mesh through ``point``, nearer the
    midline and in front of it, whose surface is turned nearest ``turn`` degrees from the view:
    on the face's front, not its side (a point the registration carried too far in)."""
    c = image.orientation.to_canonical(point.reshape(1, 3))[0]
    mesh = image.mesh_c
    segments, faces = trimesh.intersections.mesh_plane(
        trimesh.Trimesh(mesh.vertices, mesh.triangles, process=False), [0.0, 1.0, 0.0], c, return_faces=True
    )
    side = np.sign(c[0])
    n = mesh.triangle_normals[faces]
    turned = np.degrees(np.arctan2(side * n[:, 0], n[:, 2]))
    mid = segments.mean(axis=1)
    ahead = (mid[:, 2] > c[2]) & (side * (c[0] - mid[:, 0]) >= 0) & (n[:, 2] > 0)
    k = np.flatnonzero(ahead)[np.argmin(np.abs(turned[ahead] - turn))]
    return image.orientation.from_canonical(mid[k].reshape(1, 3))[0]
