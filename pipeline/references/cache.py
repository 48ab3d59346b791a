"""The reference's depth images and watershed basins, kept on disk between runs.

What the registration computes from the reference alone (its framed depth image at a
resolution, and the watershed basins of each descriptor of it) depends only on the reference's
mesh, axes, depth parts and nose tip, on the resolution and framing, and on the code that
computes it. A process computes it once (:func:`reference_depth` keeps it in
memory); each ``facerig rig`` is a new process, so the first one at a resolution also writes it
to the user cache folder, and the next ones read it back instead of ray casting and filtering
the reference again: the same arrays, so the same rig, byte for byte.

The folder is ``$FACERIG_CACHE_DIR``, else ``$XDG_CACHE_HOME/facerig``, else
``~/.cache/facerig`` (never inside the installed package); ``FACERIG_CACHE_DIR=off`` turns the
cache off. An entry's name is a digest of everything it depends on, the source files of the
modules that compute it included, so an edited reference, another resolution or another version
of the method never reads a stale entry. An unreadable entry is computed again and rewritten;
an unwritable folder only costs the time.
"""

from __future__ import annotations

import hashlib
import inspect
import logging
import os
import weakref
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from facerig.mesh import FaceMesh
from facerig.method.depth import DepthImage, Framing, canonical_mesh, frontal_depth
from facerig.method.orient import Orientation
from facerig.method.register import keep_segmentations
from facerig.method.watershed import Basins

if TYPE_CHECKING:
    from facerig.references.package import Reference

log = logging.getLogger(__name__)

CACHE_ENV = "FACERIG_CACHE_DIR"
#: Bump when what an entry holds changes shape.
FORMAT = 1


def cache_dir() -> Path | None:
    """The cache folder (``None``: the cache is off)."""
    env = os.environ.get(CACHE_ENV)
    if env is not None:
        return None if env.strip().lower() in ("", "off", "0", "none") else Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "facerig"


def mesh_digest(mesh: FaceMesh) -> str:
    """A digest of a mesh's vertices, triangles, parts, normals and axes (not its uv, units
    or source)."""
    h = hashlib.blake2b(digest_size=20)
    for a in (mesh.vertices, mesh.triangles, mesh.part_of_triangle, mesh.normals):
        if a is None:
            h.update(b"-")
            continue
        a = np.ascontiguousarray(a)
        h.update(f"{a.dtype.str}{a.shape}".encode())
        h.update(memoryview(a).cast("B"))
    h.update(repr((mesh.part_names, mesh.up_axis)).encode())
    return h.hexdigest()


_SOURCES: dict[str, str] = {}


def source_digest(*objects) -> str:
    """A digest of the source files that define ``objects`` (modules or functions)."""
    h = hashlib.sha256()
    for obj in objects:
        obj = inspect.unwrap(obj) if callable(obj) else obj  # a plugin's function, not its guard
        try:
            path = inspect.getsourcefile(obj)
        except TypeError:
            path = None
        if path is None:
            h.update(repr(obj).encode())
            continue
        if path not in _SOURCES:
            try:
                _SOURCES[path] = hashlib.sha256(Path(path).read_bytes()).hexdigest()
            except OSError:
                _SOURCES[path] = repr(os.stat(path)) if os.path.exists(path) else path
        h.update(_SOURCES[path].encode())
    return h.hexdigest()


def _method_modules():
    import facerig.mesh
    import facerig.method.depth
    import facerig.method.descriptors
    import facerig.method.orient
    import facerig.method.register
    import facerig.method.watershed

    return (
        facerig.mesh,
        facerig.method.orient,
        facerig.method.depth,
        facerig.method.descriptors,
        facerig.method.watershed,
        facerig.method.register,
    )


def image_key(reference, resolution: int, framing: str) -> str:
    """The name of a reference's depth image in the cache."""
    nose = reference.feature_points.get("nose_tip")
    nose = None if nose is None else [float(x) for x in np.asarray(nose, dtype=np.float64).ravel()]
    what = (FORMAT, int(resolution), framing, reference.facing, reference.up, tuple(reference.depth_parts), nose)
    h = hashlib.sha256(repr(what).encode())
    h.update(mesh_digest(reference.mesh).encode())
    h.update(source_digest(*_method_modules()).encode())
    return h.hexdigest()[:40]


class ImageStore:
    """The cache folder of one reference depth image: the image and its basins."""

    def __init__(self, folder: Path):
        self.folder = folder

    def _read(self, name: str) -> dict | None:
        path = self.folder / f"{name}.npz"
        if not path.is_file():
            return None
        try:
            with np.load(path, allow_pickle=False) as data:
                return {k: data[k] for k in data.files}
        except Exception as exc:  # a torn or foreign file: computed again
            log.debug("cache entry %s unreadable (%s): computed again", path, exc)
            return None

    def _write(self, name: str, arrays: dict) -> None:
        path = self.folder / f"{name}.npz"
        tmp = self.folder / f".{name}.{os.getpid()}.tmp.npz"
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            np.savez(tmp, **arrays)
            os.replace(tmp, path)
        except OSError as exc:
            log.debug("cannot write the cache entry %s (%s)", path, exc)
            try:
                tmp.unlink()
            except OSError:
                pass

    def basins(self, descriptor, step, min_distance: float) -> Basins | None:
        """The basins of ``descriptor`` at ``step`` kept for this image (``None``: none)."""
        key = basins_key(descriptor, step, min_distance)
        data = self._read(_basins_name(key))
        if data is None or str(data.get("key", "")) != key:
            return None
        return Basins(data["labels"], data["seeds"], data.get("offsets"))

    def put_basins(self, descriptor, step, min_distance: float, basins: Basins) -> None:
        key = basins_key(descriptor, step, min_distance)
        arrays = {"key": np.array(key), "labels": basins.labels, "seeds": basins.seeds}
        if basins.offsets is not None:
            arrays["offsets"] = basins.offsets
        self._write(_basins_name(key), arrays)


def _basins_name(key: str) -> str:
    return "basins-" + hashlib.sha256(key.encode()).hexdigest()[:24]


def basins_key(descriptor, step, min_distance: float) -> str:
    """What a segmentation of an image depends on besides the image: the step, the seed
    distance and the descriptor's code."""
    name = f"{getattr(descriptor, '__module__', '')}.{getattr(descriptor, '__qualname__', repr(descriptor))}"
    return f"{step.descriptor}:{float(step.radius)!r}:{float(min_distance)!r}:{name}:{source_digest(descriptor)}"


def _image_arrays(image: DepthImage) -> dict:
    fr, o = image.framing, image.orientation
    return {
        "depth": image.depth,
        "mask": image.mask,
        "triangle": image.triangle,
        "points": image.points,
        "center": np.asarray(fr.center, dtype=np.float64),
        "half_size": np.float64(fr.half_size),
        "z_top": np.float64(fr.z_top),
        "resolution": np.int64(fr.resolution),
        "nose_uv": np.asarray(fr.nose_uv, dtype=np.float64),
        "method": np.array(fr.method),
        "stretch": np.float64(fr.stretch),
        "width_from": np.array(fr.width_from),
        "facing": np.array(o.facing),
        "up": np.array(o.up),
        "rotation": o.rotation,
    }


def _image_from(data: dict, reference) -> DepthImage:
    o = Orientation(str(data["facing"]), str(data["up"]), data["rotation"])
    fr = Framing(
        tuple(float(x) for x in data["center"]),
        float(data["half_size"]),
        float(data["z_top"]),
        int(data["resolution"]),
        tuple(float(x) for x in data["nose_uv"]),
        str(data["method"]),
        float(data["stretch"]),
        str(data["width_from"]),
    )
    mesh_c = canonical_mesh(reference.mesh, o, reference.depth_parts)
    return DepthImage(data["depth"], data["mask"], data["triangle"], data["points"], fr, o, mesh_c)


def reference_image(reference, resolution: int, framing: str, compute) -> DepthImage:
    """The reference's depth image at ``resolution`` with ``framing``: read from the cache, or
    ``compute()``-d and written to it. Its basins are then read and written there too
    (:func:`facerig.method.register.keep_segmentations`)."""
    folder = cache_dir()
    if folder is None:
        return compute()
    store = ImageStore(folder / "reference-images" / image_key(reference, resolution, framing))
    data = store._read("image")
    image = None
    if data is not None:
        try:
            image = _image_from(data, reference)
        except (KeyError, ValueError, TypeError) as exc:
            log.debug("cache entry %s unusable (%s): computed again", store.folder, exc)
    if image is None:
        image = compute()
        store._write("image", _image_arrays(image))
    keep_segmentations(image, store)
    return image


_REF_DEPTH: weakref.WeakKeyDictionary[Reference, dict] = weakref.WeakKeyDictionary()


def reference_depth(reference: Reference, resolution: int, framing: str) -> DepthImage:
    """The reference's depth image (computed once per reference, resolution and framing).

    A reference knows its nose tip, so its face window is placed around it.
    """
    cache = _REF_DEPTH.setdefault(reference, {})
    key = (int(resolution), framing)
    if key not in cache:

        def compute():
            return frontal_depth(
                reference.mesh,
                resolution,
                reference.facing,
                reference.up,
                reference.depth_parts,
                framing=framing,
                nose_tip=reference.feature_points.get("nose_tip"),
            )

        cache[key] = reference_image(reference, int(resolution), framing, compute)
    return cache[key]
