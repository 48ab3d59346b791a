"""A pyblish extractor that rigs face assets: ``facerig.pyblish.ExtractFaceRig``.

Needs pyblish-base (``pip install "facerig[pyblish]"``). Register it with the publish pipeline
as any plugin::

    import pyblish.api, pyblish.util
    from facerig.pyblish import ExtractFaceRig

    pyblish.api.register_plugin(ExtractFaceRig)
    context = pyblish.util.publish()

It processes the instances of family ``face``: it rigs ``instance.data["path"]`` (a mesh file)
into ``instance.data["stagingDir"]`` (a new temporary folder when the instance has none) with
:func:`facerig.ingest`, adds one representation per output to
``instance.data["representations"]`` (``name`` and ``ext``: the format, ``files``: the file
name, or the list of names of a ``.gltf`` and its ``.bin``; ``stagingDir``) and the rig report
to ``instance.data["facerigReport"]``. A bad asset fails its instance: pyblish records the
error (one line naming the file) and the other instances publish.

Per studio or per instance: the class attributes ``reference``, ``formats`` and ``options``
(method options of :func:`facerig.rig_face`), or ``instance.data["facerigReference"]``,
``["facerigFormats"]`` and ``["facerigOptions"]``.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

try:
    import pyblish.api
except ImportError as exc:  # the extra is not installed
    raise ImportError("facerig.pyblish needs pyblish-base: pip install 'facerig[pyblish]'") from exc

from facerig.ingest import ingest


class FaceRigError(RuntimeError):
    """The asset of an instance could not be rigged (the message says why)."""


def _representations(outputs, staging_dir: Path) -> list[dict]:
    """One representation per format: a ``.gltf`` and its ``.bin`` are one representation."""
    by_format: dict[str, list[str]] = {}
    gltf = {Path(p).stem for p in outputs if Path(p).suffix.lower() == ".gltf"}
    for path in sorted(outputs, key=lambda p: Path(p).suffix.lower() == ".bin"):
        ext = Path(path).suffix.lstrip(".").lower()
        by_format.setdefault("gltf" if ext == "bin" and Path(path).stem in gltf else ext, []).append(Path(path).name)
    return [
        {"name": ext, "ext": ext, "files": names[0] if len(names) == 1 else names, "stagingDir": str(staging_dir)}
        for ext, names in by_format.items()
    ]


class ExtractFaceRig(pyblish.api.InstancePlugin):
    """Rig the face mesh of a ``face`` instance and add the rigged files as representations."""

    label = "Extract Face Rig"
    order = pyblish.api.ExtractorOrder
    families = ["face"]

    #: The reference rig: a registered name, a package directory, or "auto".
    reference = "auto"
    #: The output formats (suffixes).
    formats = ("glb", "usdc")
    #: Method options of :func:`facerig.rig_face` (``{"resolution": 384}``, ...).
    options: dict = {}

    def process(self, instance):
        data = instance.data
        path = data.get("path")
        if not path:
            raise FaceRigError(f"instance '{instance}' has no data['path']: the face mesh to rig")
        staging = data.get("stagingDir") or tempfile.mkdtemp(prefix="pyblish_tmp_")
        data["stagingDir"] = staging
        result = ingest(
            path,
            staging,
            reference=data.get("facerigReference", self.reference),
            formats=data.get("facerigFormats", self.formats),
            **{**self.options, **data.get("facerigOptions", {})},
        )
        data["facerigReport"] = result.report
        if not result.ok:
            raise FaceRigError(result.error)
        for warning in result.warnings:
            self.log.warning("%s: %s", path, warning)
        data.setdefault("representations", []).extend(_representations(result.outputs, Path(staging)))
        self.log.info("rigged %s from reference '%s' into %s", path, result.reference, staging)
