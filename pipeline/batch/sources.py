"""The assets of a batch: the SRC files, folders and manifests of ``facerig batch`` as a list.

- A mesh file (any suffix :func:`facerig.load_mesh` reads) is one asset; its root is its folder.
- A folder is searched recursively for every such suffix (hidden files and folders, and
  anything inside the batch's own output folder, are left out); its root is the folder.
- A manifest is a ``.txt`` file of paths, one a line (blank lines and ``#`` comments skipped),
  or a ``.json`` list whose items are a path or an object ``{"path": ..., "reference": ...,
  "<method option>": value, ...}`` that sets that asset's reference and options. Paths are
  relative to the manifest's folder; the root of its assets is the deepest folder that holds
  the manifest and all of them.

Each asset's ``source`` is its path relative to its root, and its outputs go to the same
relative folder under the batch's output folder.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from facerig.errors import InputError

MANIFEST_SUFFIXES = (".txt", ".json")
#: The method options a JSON manifest may set per asset, and the JSON types they take.
OPTION_TYPES = {
    "resolution": int,
    "facing": str,
    "up": str,
    "max_influences": int,
    "framing": str,
    "projection": str,
    "weight_method": str,
    "sequence": str,
    "rbf_smoothing": (int, float),
    "fp_transfer": str,
    "shapes": (str, list),
    "shape_method": str,
    "refine": bool,
    "min_confidence": (int, float),
}


@dataclass(frozen=True)
class Asset:
    """One mesh file of a batch.

    Attributes
    ----------
    path : Path
        The mesh file (absolute).
    root : Path
        The folder ``source`` is relative to (absolute).
    source : str
        The path relative to ``root`` (``/`` separated).
    reference : str or None
        The reference this asset asks for (a JSON manifest's ``reference``), else None: the
        batch's.
    options : tuple of (name, value)
        Method options this asset sets (a JSON manifest's), sorted by name.
    """

    path: Path
    root: Path
    source: str
    reference: str | None = None
    options: tuple = ()

    @property
    def folder(self) -> str:
        """The folder of ``source`` (``""`` at the root)."""
        parent = Path(self.source).parent.as_posix()
        return "" if parent == "." else parent

    def out_dir(self, dst: str | os.PathLike) -> Path:
        """Where this asset's outputs go under the batch's output folder ``dst``."""
        return Path(dst) / self.folder


def mesh_suffixes() -> tuple[str, ...]:
    """The suffixes :func:`facerig.load_mesh` reads (lower case, with the dot)."""
    from facerig.method.load import LOADERS

    return tuple(sorted(LOADERS))


def _inside(path: Path, folder: Path | None) -> bool:
    return folder is not None and (path == folder or folder in path.parents)


def _folder_assets(folder: Path, dst: Path | None) -> list[Asset]:
    suffixes = mesh_suffixes()
    found = []
    for dirpath, dirnames, filenames in os.walk(folder):
        here = Path(dirpath)
        dirnames[:] = sorted(d for d in dirnames if not d.startswith(".") and not _inside(here / d, dst))
        for name in filenames:
            path = here / name
            if name.startswith(".") or Path(name).suffix.lower() not in suffixes or _inside(path, dst):
                continue
            found.append(Asset(path, folder, path.relative_to(folder).as_posix()))
    return sorted(found, key=lambda a: a.source)


def _check_entry_options(entry: dict, where: str, path: Path) -> tuple:
    from facerig.ingest import check_rig_options

    unknown = sorted(set(entry) - {"path", "reference"} - set(OPTION_TYPES))
    if unknown:
        known = ", ".join(["path", "reference", *OPTION_TYPES])
        raise InputError(f"{where}: unknown option {unknown[0]!r} (known: {known})", path)
    options = []
    for name, value in sorted(entry.items()):
        if name in ("path", "reference"):
            continue
        kind = OPTION_TYPES[name]
        if kind is bool and not isinstance(value, bool):
            raise InputError(f"{where}: option {name!r} must be true or false, not {value!r}", path)
        if kind is not bool and (isinstance(value, bool) or not isinstance(value, kind)):
            what = {int: "whole number", str: "string", (str, list): "name or a list of names"}.get(kind, "number")
            raise InputError(f"{where}: option {name!r} must be a {what}, not {value!r}", path)
        options.append((name, tuple(value) if isinstance(value, list) else value))
    try:
        check_rig_options(dict(options))
    except InputError as exc:
        raise InputError(f"{where}: {exc.problem}", path) from None
    return tuple(options)


def _json_entries(path: Path) -> list[tuple[str, str | None, tuple]]:
    from facerig.io.schemas import read_json

    doc = read_json(path, "manifest")
    if not isinstance(doc, list):
        raise InputError('a JSON manifest is a list of paths or of {"path": ...} objects', path)
    entries = []
    for i, item in enumerate(doc, 1):
        where = f"entry {i}"
        if isinstance(item, str):
            item = {"path": item}
        if not isinstance(item, dict) or not isinstance(item.get("path"), str) or not item["path"].strip():
            raise InputError(f'{where}: expected a path or an object with a "path"', path)
        reference = item.get("reference")
        if reference is not None and not (isinstance(reference, str) and reference.strip()):
            raise InputError(f'{where}: "reference" must be a name, a package path or auto', path)
        entries.append((item["path"], reference, _check_entry_options(item, where, path)))
    return entries


def _text_entries(path: Path) -> list[tuple[str, None, tuple]]:
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except UnicodeDecodeError:
        raise InputError("the manifest is not UTF-8 text", path) from None
    except OSError as exc:
        raise InputError(f"cannot read the manifest ({exc.strerror or exc})", path) from None
    return [(line.strip(), None, ()) for line in lines if line.strip() and not line.strip().startswith("#")]


def _manifest_assets(path: Path) -> list[Asset]:
    entries = _json_entries(path) if path.suffix.lower() == ".json" else _text_entries(path)
    files = [(Path(os.path.abspath(path.parent / Path(p).expanduser())), ref, opts) for p, ref, opts in entries]
    suffixes = mesh_suffixes()
    for f, _, _ in files:
        if f.suffix.lower() not in suffixes:
            raise InputError(f"lists {f}, which is not a mesh file (known: {', '.join(suffixes)})", path)
    root = Path(os.path.commonpath([str(path.parent), *(str(f.parent) for f, _, _ in files)]))
    return [Asset(f, root, f.relative_to(root).as_posix(), ref, opts) for f, ref, opts in files]


def _source_assets(src: Path, dst: Path | None) -> list[Asset]:
    if src.is_dir():
        return _folder_assets(src, dst)
    if not src.exists():
        raise InputError("not found", src)
    suffix = src.suffix.lower()
    if suffix in mesh_suffixes():
        return [Asset(src, src.parent, src.name)]
    if suffix in MANIFEST_SUFFIXES:
        return _manifest_assets(src)
    raise InputError(
        f"not a mesh file ({', '.join(mesh_suffixes())}), a folder, or a manifest ({', '.join(MANIFEST_SUFFIXES)})",
        src,
    )


def check_collisions(assets: list[Asset]) -> None:
    """Raise :class:`InputError` when two assets would write the same output files."""
    seen: dict[tuple[str, str], Asset] = {}
    for a in assets:
        key = (a.folder, Path(a.source).stem)
        if key in seen:
            where = "/".join(filter(None, key))
            raise InputError(
                f"{seen[key].path} and {a.path} would both be written as {where}.*: rename one, or rig them in "
                "separate batches"
            )
        seen[key] = a


def collect_assets(sources, dst: str | os.PathLike | None = None) -> list[Asset]:
    """Every asset of ``sources`` (files, folders, manifests), each file once, in order.

    Parameters
    ----------
    sources : iterable of path-like
    dst : path-like, optional
        The batch's output folder, never searched for assets.

    Raises
    ------
    InputError
        A source that does not exist or is of no known kind, a malformed manifest, no asset
        at all, or two assets that would write the same outputs.
    """
    dst = Path(os.path.abspath(dst)) if dst is not None else None
    assets: dict[Path, Asset] = {}
    sources = [Path(os.path.abspath(Path(s).expanduser())) for s in sources]
    if not sources:
        raise InputError("no sources given: name mesh files, folders or manifests")
    for src in sources:
        for asset in _source_assets(src, dst):
            assets.setdefault(asset.path, asset)
    if not assets:
        raise InputError(f"no mesh files ({', '.join(mesh_suffixes())}) found in {', '.join(str(s) for s in sources)}")
    found = list(assets.values())
    check_collisions(found)
    return found
