"""The target's head and its pose against the reference, for a rig (paper, §2: the face seen
frontally, looking down +z with +y up).

:func:`target_head` finds the part to rig (:func:`facerig.method.locate.locate_head`);
:func:`target_pose` judges the file's own up-axis and facing conventions
(:mod:`facerig.method.convention`) and searches the pose (:func:`facerig.method.pose.find_pose`),
each frame scored by a quick registration (:func:`facerig.method.hypotheses.pose_scorer`), on a
scan's proxy (:func:`pose_mesh`). Both are remembered for the same target, reference and
options (:func:`head_pose`): choosing a reference finds them before the rig does, and the rig
reuses them. :func:`posed_target` is the head turned into its pose.
"""

from __future__ import annotations

import functools
import weakref
from collections import OrderedDict
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from facerig.mesh import FaceMesh
from facerig.method.convention import authored_up_axis, body_facing, file_frame, remembered_scores
from facerig.method.hypotheses import pose_scorer
from facerig.method.locate import HeadRegion, locate_head
from facerig.method.orient import orientation
from facerig.method.pose import CHEAP_RESOLUTION, REFINE_RESOLUTION, Pose, find_pose, symmetry_planes
from facerig.method.proxy import SCAN_PROXY_ABOVE, proxy_of
from facerig.options import RigOptions
from facerig.pluginmanager import get_registry
from facerig.references.cache import mesh_digest, reference_depth

if TYPE_CHECKING:
    from facerig.references.package import Reference


_REF_DIGEST: weakref.WeakKeyDictionary[Reference, str] = weakref.WeakKeyDictionary()


def _reference_pose_key(reference: Reference) -> str:
    """What a target's pose depends on in ``reference``: its mesh, axes, depth parts and
    feature points (two objects read from the same package give the same key)."""
    key = _REF_DIGEST.get(reference)
    if key is None:
        fps = sorted((n, tuple(float(x) for x in p)) for n, p in reference.feature_points.items())
        extra = repr((reference.facing, reference.up, tuple(reference.depth_parts), fps))
        key = _REF_DIGEST[reference] = mesh_digest(reference.mesh) + extra
    return key


#: The head regions and poses found lately, by target, reference and the options they depend
#: on: choosing a reference (``auto``) finds the target's pose before the rig does, and the
#: rig reuses it instead of searching again. A few entries: a batch rigs one target at a time.
_FOUND: OrderedDict = OrderedDict()
FOUND_KEPT = 4


def _remembered(key: tuple, compute):
    hit = _FOUND.get(key)
    if hit is None:
        hit = _FOUND[key] = compute()
        while len(_FOUND) > FOUND_KEPT:
            _FOUND.popitem(last=False)
    else:
        try:
            _FOUND.move_to_end(key)
        except KeyError:  # dropped meanwhile by another thread's rig
            pass
    return hit


def target_head(target: FaceMesh, options: RigOptions, digest: str | None = None) -> HeadRegion:
    """The part of ``target`` to rig (:func:`facerig.method.locate.locate_head`; the whole mesh
    without ``options.locate``), remembered for the same mesh (``digest``: its
    :func:`facerig.references.cache.mesh_digest`, when known)."""
    if not options.locate:
        return HeadRegion(np.ones(target.n_triangles, bool), "whole")
    return _remembered(("head", digest or mesh_digest(target)), lambda: locate_head(target))


def head_pose(
    target: FaceMesh,
    head: HeadRegion,
    face: FaceMesh,
    reference: Reference,
    options: RigOptions,
    descriptors: dict,
    digest: str | None = None,
) -> Pose:
    """:func:`target_pose` of ``face``, the mesh of ``head`` in ``target``, remembered for the
    same target, reference and the options the search depends on (it is deterministic: the
    same pose)."""
    pose_options = (options.locate, options.auto_pose, options.given_axes, tuple(options.depth_parts))
    pose_options += (options.register_options, tuple(options.sequence))
    key = ("pose", digest or mesh_digest(target), _reference_pose_key(reference), pose_options)
    key += (tuple(sorted(descriptors.items())),)
    planes = head.planes if head.is_whole else None
    body = None if head.up is None else (target, head.triangles)
    return _remembered(
        key, lambda: target_pose(pose_mesh(face), reference, options, descriptors, planes, head.up, body)
    )


def pose_mesh(face: FaceMesh) -> FaceMesh:
    """The mesh the pose is searched on: ``face``, or above
    :data:`facerig.method.proxy.SCAN_PROXY_ABOVE` triangles its proxy
    (:func:`facerig.method.proxy.proxy_of`): the search renders dozens of low-resolution views
    (40 to 160 pixels), which a 40k-triangle proxy fills as the scan does, with a ray-casting
    structure and rotated copies of a proxy's size."""
    if face.n_triangles <= SCAN_PROXY_ABOVE:
        return face
    return proxy_of(face).mesh


def _authored_judge(reference: Reference) -> Reference:
    """The reference :func:`facerig.method.convention.authored_frame` judges a target's up-axis
    convention against: the built-in human, whatever reference rigs it (the convention is the
    file's, and the choice of a reference, ``auto``, poses the target against the human first).
    Against the cartoon the shared ogre head turned Z up registered 0.02 better in its Z-up
    frame, against the human 0.19: with the cartoon's judgement it was seen from its crown and
    refused, where the reference choice had posed it right."""
    return reference if reference.name == "human" else _builtin_human()


@functools.lru_cache(maxsize=1)
def _builtin_human() -> Reference:
    """The built-in human, read once a process: :func:`_authored_judge` asks for it on every
    head alone rigged from another reference (a batch of cartoon heads read it 0.15-0.2 s a
    rig, and its depth images again with it)."""
    from facerig.references.registry import load_reference

    return load_reference("human")


def target_pose(
    target: FaceMesh,
    reference: Reference,
    options: RigOptions,
    descriptors: dict,
    planes=None,
    up=None,
    body=None,
) -> Pose:
    """The target's pose: searched with ``"auto"`` axes, else the given (or the file's) axes,
    checked against the search (:func:`facerig.method.pose.find_pose`). ``planes``: the
    target's symmetry planes when already known; ``up``: the up of the body the head was cut
    from (:attr:`facerig.method.locate.HeadRegion.up`); ``body``: that character and the head's
    triangles in it, ``(mesh, triangles)``, which say which way it faces
    (:func:`facerig.method.convention.body_facing`)."""
    mesh = target.restricted_to(options.depth_parts)
    images = (
        reference_depth(reference, CHEAP_RESOLUTION, "face"),
        reference_depth(reference, REFINE_RESOLUTION, "face"),
    )
    ref_orient = orientation(reference.facing, reference.up)

    given = None
    if not options.auto_pose:
        given = orientation(*options.given_axes, target.up_axis).rotation
    if mesh is not target or not planes:
        planes = symmetry_planes(mesh)
    default = orientation(None, None, authored_up_axis(target.up_axis, up)).rotation
    if given is None and up is None:  # a head alone: its file's convention is judged (a body's up says it)
        judge = _authored_judge(reference)
        scorer = remembered_scores(pose_scorer(mesh, judge, options, descriptors, with_concave=True))
        coarse = reference_depth(judge, CHEAP_RESOLUTION, "face")
        default = file_frame(mesh, target.up_axis, planes[0], coarse, scorer)
    elif given is None and body is not None:
        default = body_facing(default, planes[0], body[0], body[1], mesh)
    score = pose_scorer(mesh, reference, options, descriptors, default)
    pose, _ = find_pose(mesh, images, score, ref_orient, given=given, planes=planes, default=default, up=up)
    return pose


def posed_target(target: FaceMesh, options: RigOptions | None = None, reference: Reference | None = None) -> FaceMesh:
    """The target's head turned into its pose (face towards +z, +y up), for what compares
    faces in the canonical frame (the automatic choice of a reference). The pose is found
    against ``reference`` (default: the built-in ``human``)."""
    from facerig.references.registry import load_reference

    options = options or RigOptions()
    reference = reference or load_reference("human")
    digest = mesh_digest(target)
    head = target_head(target, options, digest)
    face = head.mesh(target)
    pose = head_pose(target, head, face, reference, options, get_registry().descriptors(), digest)
    return replace(face, vertices=pose.orientation.to_canonical(face.vertices), normals=None, up_axis="Y")
