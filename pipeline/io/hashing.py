"""Content hashes of an asset's inputs: what lets a rerun skip an asset that did not change.

An asset's *inputs record* holds the SHA-256 of the mesh file and of every file it references
(an OBJ's MTL files and their textures, a glTF's buffers and images, a USD layer's sublayers,
references, payloads and assets, a PLY's ``TextureFile``), and whatever else the caller says
the outputs depend on (:func:`facerig.ingest.asset_record` adds the reference packages, the
options, the formats and facerig's version); its ``hash`` is the SHA-256 of all that. A
referenced file that is missing counts as ``null``, so adding it later changes the hash.
:func:`package_digest` is the hash of a folder (a reference package).

After rigging, :func:`stage_stamp` writes the record and the SHA-256 of every file written as
``<stem>.facerig-hash``, the last file of the asset's transaction (so it is there only once
everything else is). :func:`stamp_is_current` is true when the stamp's hash is the inputs' hash
now and every output it lists is still there with the same content.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import struct
from pathlib import Path
from urllib.parse import unquote

from facerig.io.usd import load_pxr

log = logging.getLogger(__name__)

HASH_VERSION = 1
STAMP_VERSION = 1
_CHUNK = 1 << 20
_MTL_MAPS = ("bump", "disp", "decal", "refl", "norm")


def file_digest(path: str | os.PathLike) -> str:
    """The SHA-256 of a file's bytes, in hex."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while chunk := f.read(_CHUNK):
            h.update(chunk)
    return h.hexdigest()


def _text_lines(path: Path) -> list[str]:
    try:
        return path.read_bytes().decode("utf-8", errors="replace").splitlines()
    except OSError:
        return []


def _named_file(folder: Path, words: list[str]) -> Path:
    """The file the trailing words of a line name: the longest tail that exists (names may
    hold spaces, options come first), else the last word."""
    for i in range(len(words)):
        candidate = folder / " ".join(words[i:])
        if candidate.is_file():
            return candidate
    return folder / words[-1]


def _mtl_references(mtl: Path) -> list[Path]:
    out = []
    for line in _text_lines(mtl):
        words = line.split()
        if len(words) >= 2 and (words[0].lower().startswith("map_") or words[0].lower() in _MTL_MAPS):
            out.append(_named_file(mtl.parent, words[1:]))
    return out


def _obj_references(path: Path) -> list[Path]:
    out = []
    for line in _text_lines(path):
        words = line.split()
        if len(words) >= 2 and words[0] == "mtllib":
            whole = path.parent / " ".join(words[1:])
            libs = [whole] if whole.is_file() else [path.parent / w for w in words[1:]]
            for lib in libs:
                out.append(lib)
                out.extend(_mtl_references(lib) if lib.is_file() else [])
    return out


def _gltf_json(path: Path) -> dict:
    data = path.read_bytes()
    if path.suffix.lower() == ".glb":
        if len(data) < 20 or data[:4] != b"glTF":
            return {}
        length, kind = struct.unpack_from("<II", data, 12)
        if kind != 0x4E4F534A:  # "JSON"
            return {}
        data = data[20 : 20 + length]
    doc = json.loads(data.decode("utf-8"))
    return doc if isinstance(doc, dict) else {}


def _gltf_references(path: Path) -> list[Path]:
    try:
        doc = _gltf_json(path)
    except (OSError, ValueError, struct.error):
        return []  # unreadable: the loader says so
    uris = [item.get("uri") for key in ("buffers", "images") for item in doc.get(key, []) if isinstance(item, dict)]
    return [path.parent / unquote(u) for u in uris if isinstance(u, str) and u and not u.startswith("data:")]


def _usd_references(path: Path) -> list[Path]:
    if path.suffix.lower() == ".usdz":
        return []  # a package holds what it uses
    try:
        load_pxr()
        from pxr import Sdf, UsdUtils

        layers, assets, unresolved = UsdUtils.ComputeAllDependencies(Sdf.AssetPath(str(path)))
    except Exception:  # unreadable: the loader says so
        return []
    found = [Path(layer.realPath) for layer in layers if layer.realPath] + [Path(a) for a in assets]
    return [p for p in found if p.resolve() != path.resolve()] + [Path(u) for u in unresolved]


def _ply_references(path: Path) -> list[Path]:
    try:
        with open(path, "rb") as f:
            header = f.read(65536).split(b"end_header", 1)[0].decode("ascii", errors="replace")
    except OSError:
        return []
    return [
        _named_file(path.parent, line.split()[2:])
        for line in header.splitlines()
        if len(line.split()) >= 3 and line.split()[:2] == ["comment", "TextureFile"]
    ]


_REFERENCES = {
    ".obj": _obj_references,
    ".gltf": _gltf_references,
    ".glb": _gltf_references,
    ".usd": _usd_references,
    ".usda": _usd_references,
    ".usdc": _usd_references,
    ".usdz": _usd_references,
    ".ply": _ply_references,
}


def referenced_files(path: str | os.PathLike) -> list[Path]:
    """The files a mesh file refers to (they may not exist), each once, in the order named;
    none for a path that is no regular file (reading a FIFO or a device would block)."""
    path = Path(path)
    if not path.is_file():
        return []
    found = _REFERENCES.get(path.suffix.lower(), lambda p: [])(path)
    return list(dict.fromkeys(found))


def _relative(path: Path, folder: Path) -> str:
    return Path(os.path.relpath(path, folder)).as_posix()


def asset_files(path: str | os.PathLike) -> dict[str, str | None]:
    """``{name: sha256 or None}`` of the mesh file and every file it refers to, named
    relative to the mesh file's folder (``None``: the file is missing)."""
    path = Path(path)
    out = {}
    for p in [path, *referenced_files(path)]:
        out[_relative(p, path.parent)] = file_digest(p) if p.is_file() else None
    return out


_PACKAGES: dict[tuple, str] = {}


def package_digest(directory: str | os.PathLike) -> str:
    """The SHA-256 of a reference package: every file in it (not hidden), by relative name."""
    directory = Path(directory)
    every = (p for p in directory.rglob("*") if p.is_file())
    files = sorted(p for p in every if not any(s.startswith(".") for s in p.relative_to(directory).parts))
    key = (str(directory), tuple((str(p), p.stat().st_size, p.stat().st_mtime_ns) for p in files))
    if key not in _PACKAGES:
        h = hashlib.sha256()
        for p in files:
            h.update(f"{p.relative_to(directory).as_posix()}\0{file_digest(p)}\n".encode())
        _PACKAGES[key] = h.hexdigest()
    return _PACKAGES[key]


def _canonical(value) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=str)


def inputs_record(path, **depends_on) -> dict:
    """The inputs record of the asset ``path``: its files (:func:`asset_files`) and
    ``depends_on`` (JSON-ready values), with the ``hash`` of them all.

    Raises
    ------
    OSError
        When the mesh file cannot be read.
    """
    record = {"hash_version": HASH_VERSION, "files": asset_files(path), **json.loads(_canonical(depends_on))}
    record["hash"] = hashlib.sha256(_canonical(record).encode()).hexdigest()
    return record


def read_stamp(path: str | os.PathLike) -> dict | None:
    """The stamp at ``path``, or None when it is missing or unreadable."""
    try:
        stamp = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(stamp, dict) or stamp.get("stamp_version") != STAMP_VERSION:
        return None
    if not isinstance(stamp.get("outputs"), dict):
        return None
    return stamp


def stamp_is_current(path: str | os.PathLike, record: dict) -> bool:
    """True when the stamp at ``path`` is of these inputs and its outputs are as written."""
    stamp = read_stamp(path)
    if stamp is None or stamp.get("inputs") != record["hash"]:
        return False
    folder = Path(path).parent
    for name, digest in stamp["outputs"].items():
        target = folder / name
        if not target.is_file() or file_digest(target) != digest:
            log.info("%s changed since it was written: the asset is done again", target)
            return False
    return True


def stage_stamp(stage, path: str | os.PathLike, record: dict) -> None:
    """Write the stamp of ``record`` and of every file staged so far, as the last file of
    ``stage`` (a :class:`~facerig.outputs.transaction.StagedOutputs`)."""
    from facerig.io.atomic import atomic_write_text

    path = Path(path)
    outputs = {_relative(final, path.parent): file_digest(tmp) for tmp, final in stage.staged()}
    stamp = {"stamp_version": STAMP_VERSION, "inputs": record["hash"], "record": record, "outputs": outputs}
    atomic_write_text(stage.path(path), json.dumps(stamp, indent=1, sort_keys=True) + "\n")
