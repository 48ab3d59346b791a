"""OBJ (with its MTL), PLY, OFF and STL into a :class:`~facerig.io.scene.Scene`.

OBJ is read here, line by line, so that nothing it says is lost: every object (``o``, or ``g``
when the file has no ``o``) becomes a node, every ``usemtl`` run a primitive with its material,
texture coordinates and normals are kept per face corner (a vertex per distinct corner), vertex
colours (``v x y z r g b``) too; the MTL file's colours and texture maps become materials whose
images are the files' bytes. PLY, OFF and STL go through trimesh (colours, normals and texture
coordinates kept; an STL's triangle soup is welded, as STL has no shared vertices), after a
look at their headers: a file shorter than its header says is reported as cut short.

Files beside the asset only: an ``mtllib``, ``map_Kd`` or ``TextureFile`` that is absolute or
leads outside the asset's folder is an error; one that is missing is a note in the report.
"""

from __future__ import annotations

import re
import struct
from pathlib import Path

import numpy as np

from facerig.errors import InputError
from facerig.io.scene import (
    Geometry,
    Image,
    Material,
    Node,
    Primitive,
    Scene,
    SceneMesh,
    TextureRef,
    check_positions,
)


def decode_text(data: bytes, path: Path, what: str) -> str:
    """``data`` as UTF-8 text (a BOM allowed); binary data or other encodings are errors."""
    if b"\0" in data[:4096]:
        raise InputError(f"holds binary data, not {what} text", path)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise InputError(f"is not UTF-8 text (byte {exc.start}, line {line})", path) from None


# -- OBJ ----------------------------------------------------------------------------------------
def _tokens(strs: list[str]) -> tuple[str, np.ndarray, np.ndarray, np.ndarray]:
    """The strings joined by newlines, how many whitespace-separated tokens each has, and the
    bytes of the joined text with the byte offset where each token starts."""
    joined = "\n".join(strs)
    b = np.frombuffer(joined.encode("utf-8"), np.uint8)
    ws = (b == 32) | ((b >= 9) & (b <= 13))
    starts = np.flatnonzero(~ws & np.concatenate([[True], ws[:-1]]))
    line = np.searchsorted(np.flatnonzero(b == 10), starts)
    sizes = np.bincount(line, minlength=len(strs)) if len(strs) else np.zeros(0, np.int64)
    return joined, sizes, b, starts


def _parse_numbers(text: str, count: int) -> np.ndarray | None:
    """``count`` numbers from whitespace-separated text, or None when a token is not a number."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # numpy warns (or raises) and stops at the first bad token
        try:
            values = np.fromstring(text, sep=" ") if count else np.zeros(0)
        except ValueError:
            return None
    return values if len(values) == count else None


def _rows(values: np.ndarray, sizes: np.ndarray) -> np.ndarray:
    """Numbers of rows of ``sizes`` values as one matrix (short rows padded with zeros)."""
    width = int(sizes.max(initial=0))
    if (sizes == width).all():
        return values.reshape(len(sizes), width)
    out = np.zeros((len(sizes), width))
    starts = np.cumsum(sizes) - sizes
    row = np.repeat(np.arange(len(sizes)), sizes)
    out[row, np.arange(len(values)) - starts[row]] = values
    return out


def _floats(strs: list[str], n_min: int, what: str, path: Path, lines: list[int]) -> np.ndarray:
    """Rows of at least ``n_min`` numbers each, as a float64 matrix."""
    text, sizes, _, _ = _tokens(strs)
    short = np.flatnonzero(sizes < n_min)
    if len(short):
        raise InputError(f"cannot read the mesh: line {lines[short[0]]}: '{what}' needs {n_min} numbers", path)
    values = _parse_numbers(text, int(sizes.sum()))
    if values is None:
        for k, s in enumerate(strs):
            try:
                [float(x) for x in s.split()]
            except ValueError:
                raise InputError(
                    f"cannot read the mesh: line {lines[k]}: '{what}' has a value that is not a number", path
                ) from None
        raise InputError(f"cannot read the mesh: '{what}' has a value that is not a number", path)
    return _rows(values, sizes)


def _classify(lines: list[str]) -> dict[str, list[int]]:
    """The line numbers (0-based) of each known statement, and of the others (``"other"``),
    found from the first characters of every line at once."""
    heads = np.array([line[:7] for line in lines]) if lines else np.zeros(0, "<U7")
    two = heads.astype("<U2")
    out = {k: np.flatnonzero(two == k).tolist() for k in ("v ", "f ", "o ", "g ", "s ")}
    out["vt "] = np.flatnonzero(heads.astype("<U3") == "vt ").tolist()
    out["vn "] = np.flatnonzero(heads.astype("<U3") == "vn ").tolist()
    out["usemtl "] = np.flatnonzero(heads == "usemtl ").tolist()
    out["mtllib "] = np.flatnonzero(heads == "mtllib ").tolist()
    known = np.zeros(len(lines), bool)
    for rows in out.values():
        known[rows] = True
    known |= (heads == "") | (heads.astype("<U1") == "#")
    out["other"] = np.flatnonzero(~known).tolist()
    return out


def _trailing_comment(text: str) -> bool:
    """Whether a ``#`` follows something else on its line (comments usually start a line)."""
    i = text.find("#")
    while i >= 0:
        if text[text.rfind("\n", 0, i) + 1 : i].strip():
            return True
        i = text.find("#", i + 1)
    return False


class _ObjParse:
    """The statements of an OBJ file, found with list comprehensions over its lines (C-speed
    string methods), the order-dependent ones (objects, materials, negative indices) by
    searching the line numbers."""

    def __init__(self, text: str, path: Path):
        self.path = path
        lines = text.splitlines()
        if "\t" in text or re.search(r"(?m)^[ \t]", text) or _trailing_comment(text):
            lines = [" ".join(line.split("#", 1)[0].split()) for line in lines]
        at = _classify(lines)
        self.v = [lines[i][2:] for i in at["v "]]
        self.vt = [lines[i][3:] for i in at["vt "]]
        self.vn = [lines[i][3:] for i in at["vn "]]
        self.v_lines, self.vt_lines, self.vn_lines = ([i + 1 for i in at[k]] for k in ("v ", "vt ", "vn "))
        faces = np.asarray(at["f "], dtype=np.int64)
        self.face_text, self.face_sizes, self.face_bytes, self.face_starts = _tokens([lines[i][2:] for i in at["f "]])
        self.face_line = faces + 1
        short = np.flatnonzero(self.face_sizes < 3)
        if len(short):
            raise InputError(
                f"cannot read the mesh: line {self.face_line[short[0]]}: a face needs at least 3 vertices", path
            )
        self.face_counts = np.stack(
            [np.searchsorted(np.asarray(at[k], dtype=np.int64), faces) for k in ("v ", "vt ", "vn ")], axis=1
        ).reshape(-1, 3)
        starts = at["o "] if at["o "] else at["g "]
        names = [lines[i][2:].strip() or f"object{n}" for n, i in enumerate(starts)]
        obj = np.searchsorted(np.asarray(starts, dtype=np.int64), faces, side="right") - 1
        if (obj < 0).any():  # faces before the first object: an object named after the file
            names.insert(0, path.stem)
            obj += 1
        self.objects = names
        self.face_obj = obj
        uses = at["usemtl "]
        used = [lines[i][7:].strip() for i in uses]
        self.materials = list(dict.fromkeys(used))
        run = np.searchsorted(np.asarray(uses, dtype=np.int64), faces, side="right") - 1
        mat_of_use = np.array([self.materials.index(n) for n in used] + [-1], dtype=np.int64)
        self.face_mat = mat_of_use[run]  # run -1 picks the trailing -1: no material
        self.mtllibs = [w for i in at["mtllib "] for w in lines[i][7:].split()]
        self.skipped: dict[str, int] = {}
        #: ``(line number, text)`` of the first line that is no statement read, or None.
        self.first_other = (at["other"][0] + 1, lines[at["other"][0]]) if at["other"] else None
        for i in at["other"]:
            words = lines[i].split(None, 1)
            key = words[0] if words else repr(lines[i][:8])  # a line of control characters
            self.skipped[key] = self.skipped.get(key, 0) + 1

    def corners(self) -> tuple[np.ndarray, ...]:
        """Per triangle corner: v, vt, vn (0-based, -1 absent); per triangle: object, material
        (polygons fanned from their first vertex, as every OBJ reader does)."""
        from facerig.io.usd import fan_triangles

        sizes = self.face_sizes
        ids = self._indices()  # (corners, 3): v, vt, vn as written
        defined = np.repeat(self.face_counts, sizes, axis=0)
        out = np.empty_like(ids)
        for k, what in enumerate(("vertex", "texture coordinate", "normal")):
            i, d = ids[:, k], defined[:, k]
            resolved = np.where(i > 0, i - 1, d + i)
            absent = i == 0
            bad = (resolved < 0) | (resolved >= d)
            bad = bad & ~absent if k else bad | absent
            if bad.any():
                c = int(np.flatnonzero(bad)[0])
                line = self.face_line[int(np.searchsorted(np.cumsum(sizes), c, side="right"))]
                raise InputError(
                    f"line {line}: a face refers to {what} {int(i[c])}, but {int(d[c])} are defined before it",
                    self.path,
                )
            out[:, k] = np.where(absent, -1, resolved)
        tris = fan_triangles(sizes, np.arange(int(sizes.sum())))
        tri_face = np.repeat(np.arange(len(sizes)), sizes - 2)
        corners = out[tris.ravel()]
        return corners[:, 0], corners[:, 1], corners[:, 2], self.face_obj[tri_face], self.face_mat[tri_face]

    def _indices(self) -> np.ndarray:
        """``(corners, 3)`` int64 of the faces' ``v/vt/vn`` tokens (0 where a field is empty)."""
        text, b = self.face_text, self.face_bytes
        n = int(self.face_sizes.sum())
        token_of_slash = np.searchsorted(self.face_starts, np.flatnonzero(b == ord("/")), side="right") - 1
        slashes = np.bincount(token_of_slash, minlength=n) if n else np.zeros(0, np.int64)
        fields = int(slashes[0]) + 1 if n else 1
        values = None
        if n and (slashes == fields - 1).all() and fields <= 3:
            values = _parse_numbers(text.replace("//", "/0/").replace("/", " "), n * fields)
        if values is None or not np.array_equal(values, np.round(values)) or np.abs(values).max(initial=0) > 2**52:
            return self._slow_indices()
        ids = np.zeros((n, 3), np.int64)
        ids[:, :fields] = values.reshape(n, fields).astype(np.int64)
        return ids

    def _slow_indices(self) -> np.ndarray:
        """:meth:`_indices` one token at a time: for files that mix the forms (``v`` and
        ``v/vt``), and to name the line of a token that is none of them."""
        ends = np.cumsum(self.face_sizes)
        ids = []
        for c, tok in enumerate(self.face_text.split()):
            fields = tok.split("/")
            if len(fields) > 3 or not fields[0] or not all(re.fullmatch(r"-?[0-9]{0,15}", x) for x in fields):
                line = self.face_line[int(np.searchsorted(ends, c, side="right"))]
                raise InputError(
                    f"cannot read the mesh: line {line}: '{tok}' is not a face vertex (v, v/vt, v//vn or v/vt/vn)",
                    self.path,
                )
            ids.append([int(x) if x else 0 for x in fields] + [0] * (3 - len(fields)))
        return np.asarray(ids, dtype=np.int64).reshape(-1, 3)


def _mtl_texture(tokens: list[str], folder_file: Path, images: list[Image], notes: list[str]) -> TextureRef | None:
    """The image of a ``map_*`` statement (options such as ``-s 1 1 1`` skipped: the file name
    is the last word)."""
    from facerig.io.gltf import resolve_uri

    if not tokens:
        return None
    name = tokens[-1]
    target = resolve_uri(name, folder_file, f"texture map '{name}'")
    if not target.is_file():
        notes.append(f"texture {name} (named by {folder_file.name}) not found: not carried")
        return None
    for i, im in enumerate(images):
        if im.path == target:
            return TextureRef(i)
    data = target.read_bytes()
    from facerig.io.scene.gltf import _sniff

    images.append(Image(target.stem, data, _sniff(data), target))
    return TextureRef(len(images) - 1)


def _read_mtl(path: Path, images: list[Image], notes: list[str]) -> dict[str, Material]:
    text = decode_text(path.read_bytes(), path, "MTL")
    out: dict[str, dict] = {}
    current = None
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        key, *tokens = line.split()
        if key == "newmtl":
            current = out.setdefault(" ".join(tokens), {})
            continue
        if current is None:
            continue
        try:
            values = [float(x) for x in tokens] if key in ("Kd", "Ke", "d", "Tr", "Ns", "Pr", "Pm") else None
        except ValueError:
            raise InputError(f"'{key}' has a value that is not a number", path) from None
        if key == "Kd" and len(values) >= 3:
            current["kd"] = values[:3]
        elif key == "Ke" and len(values) >= 3:
            current["emissive"] = tuple(values[:3])
        elif key == "d" and values:
            current["alpha"] = values[0]
        elif key == "Tr" and values:
            current["alpha"] = 1.0 - values[0]
        elif key == "Ns" and values:
            current.setdefault("roughness", float(np.sqrt(2.0 / (max(values[0], 0.0) + 2.0))))
        elif key == "Pr" and values:
            current["roughness"] = values[0]
        elif key == "Pm" and values:
            current["metallic"] = values[0]
        elif key == "map_Kd":
            current["base_color_texture"] = _mtl_texture(tokens, path, images, notes)
        elif key in ("map_Bump", "map_bump", "bump", "norm"):
            current["normal_texture"] = _mtl_texture(tokens, path, images, notes)
        elif key == "map_Ke":
            current["emissive_texture"] = _mtl_texture(tokens, path, images, notes)
    materials = {}
    for name, m in out.items():
        kd = m.get("kd", [1.0, 1.0, 1.0])
        alpha = float(np.clip(m.get("alpha", 1.0), 0, 1))
        materials[name] = Material(
            name=name,
            base_color=(*map(float, np.clip(kd, 0, 1)), alpha),
            metallic=float(np.clip(m.get("metallic", 0.0), 0, 1)),
            roughness=float(np.clip(m.get("roughness", 1.0), 0, 1)),
            emissive=tuple(float(x) for x in np.clip(m.get("emissive", (0.0, 0.0, 0.0)), 0, 1)),
            base_color_texture=m.get("base_color_texture"),
            normal_texture=m.get("normal_texture"),
            emissive_texture=m.get("emissive_texture"),
            alpha_mode="BLEND" if alpha < 1.0 else "OPAQUE",
        )
    return materials


def read_obj(path: Path) -> Scene:
    """Read an OBJ file and the MTL files it names (see the module's docstring)."""
    from facerig.io.gltf import resolve_uri

    parsed = _ObjParse(decode_text(path.read_bytes(), path, "OBJ"), path)
    notes = [f"{n} '{k}' statements of the OBJ not read" for k, n in sorted(parsed.skipped.items())]
    if not len(parsed.face_sizes) and not parsed.v and parsed.first_other is not None:
        line, text = parsed.first_other
        text = text if len(text) <= 40 else text[:37] + "..."
        raise InputError(
            f"not an OBJ file: it holds no vertex and no face, and line {line} ({text!r}) is no OBJ line", path
        )
    if not len(parsed.face_sizes):
        raise InputError(
            "the mesh is empty (no faces)" if parsed.v else "the mesh is empty (no vertices, no faces)", path
        )
    v = _floats(parsed.v, 3, "v", path, parsed.v_lines)
    vt = _floats(parsed.vt, 2, "vt", path, parsed.vt_lines)[:, :2] if parsed.vt else np.zeros((0, 2))
    vn = _floats(parsed.vn, 3, "vn", path, parsed.vn_lines)[:, :3] if parsed.vn else np.zeros((0, 3))
    colors = v[:, 3:6] if v.shape[1] >= 6 else None  # "v x y z r g b", the common extension
    positions = check_positions(v[:, :3], "the mesh ", path)
    images: list[Image] = []
    library: dict[str, Material] = {}
    for lib in parsed.mtllibs:
        target = resolve_uri(lib, path, f"mtllib {lib}")
        if target.is_file():
            library.update(_read_mtl(target, images, notes))
        else:
            notes.append(f"mtllib {lib} not found: the OBJ's materials are not carried")
    materials = [library.get(n) or Material(n, metallic=0.0) for n in parsed.materials]
    cv, ct, cn, tobj, tmat = parsed.corners()
    unused = len(positions) - len(np.unique(cv))
    if unused:
        notes.append(f"{unused} vertices of the OBJ that no face uses: not carried (an OBJ object is its faces)")
    nodes, meshes = [], []
    for o, name in enumerate(parsed.objects):
        sel = tobj == o
        if not sel.any():
            continue
        corner = np.repeat(sel, 3)
        g_v, g_t, g_n = cv[corner], ct[corner], cn[corner]
        use_t = bool(len(vt)) and (g_t >= 0).all()
        use_n = bool(len(vn)) and (g_n >= 0).all()
        if len(vt) and (g_t >= 0).any() and not use_t:
            notes.append(f"object {name}: some faces have texture coordinates and some not: not carried")
        nt, nn = len(vt) + 1, len(vn) + 1  # one int64 key per distinct (v, vt, vn) corner
        key = g_v * (nt * nn) + ((g_t + 1) * nn if use_t else 0) + ((g_n + 1) if use_n else 0)
        ukey, inverse = np.unique(key, return_inverse=True)
        uniq = np.stack([ukey // (nt * nn), (ukey // nn) % nt - 1, ukey % nn - 1], axis=1)
        inverse = inverse.reshape(-1, 3)
        geom = Geometry(
            positions[uniq[:, 0]],
            vn[uniq[:, 2]] if use_n else None,
            (vt[uniq[:, 1]],) if use_t else (),
            None if colors is None else np.column_stack([colors[uniq[:, 0]], np.ones(len(uniq))]),
        )
        prims = []
        for m in np.unique(tmat[sel]):
            tris = inverse[tmat[sel] == m]
            label = parsed.materials[m] if m >= 0 else "default"
            prims.append(Primitive(0, tris, int(m) if m >= 0 else None, name=label))
        meshes.append(SceneMesh(name, (geom,), tuple(prims)))
        nodes.append(Node(name, mesh=len(meshes) - 1, key=name))
    return Scene(tuple(nodes), tuple(meshes), tuple(materials), tuple(images), "obj", path, notes=tuple(notes))


# -- PLY, OFF, STL ------------------------------------------------------------------------------
_PLY_SIZES = {
    "char": 1, "uchar": 1, "int8": 1, "uint8": 1, "short": 2, "ushort": 2, "int16": 2, "uint16": 2,
    "int": 4, "uint": 4, "int32": 4, "uint32": 4, "float": 4, "float32": 4, "double": 8, "float64": 8,
}  # fmt: skip


def check_ply_header(data: bytes, path: Path) -> dict:
    """The PLY header's format and element counts; a file shorter than they need is an error."""
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise InputError("not a PLY file (no 'ply' ... 'end_header' header)", path)
    header = decode_text(data[:end], path, "PLY header").split("\n")
    body = data[end + len(b"end_header") :].lstrip(b"\r").lstrip(b"\n")
    fmt, elements, textures = None, [], []
    for line in header[1:]:
        words = line.split()
        if not words:
            continue
        if words[0] == "format" and len(words) >= 2:
            fmt = words[1]
        elif words[0] == "element" and len(words) == 3:
            try:
                count = int(words[2])
            except ValueError:
                raise InputError(f"the PLY header has an element count that is not a number: {line}", path) from None
            if count < 0:
                raise InputError(f"the PLY header has a negative element count: {line}", path)
            elements.append({"name": words[1], "count": count, "props": []})
        elif words[0] == "property" and elements:
            elements[-1]["props"].append(words[1:])
        elif words[0] == "comment" and len(words) >= 3 and words[1] in ("TextureFile", "texturefile"):
            textures.append(" ".join(words[2:]))
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise InputError(f"unknown PLY format '{fmt}'", path)
    if fmt == "ascii":
        needed = sum(e["count"] for e in elements)
        lines = body.count(b"\n") + (0 if body.endswith(b"\n") or not body else 1)
        if lines < needed:
            raise InputError(f"the PLY is cut short: its header declares {needed} lines of data, it has {lines}", path)
    else:
        least = 0
        for e in elements:
            size = 0
            for p in e["props"]:
                if p[0] == "list" and len(p) >= 4:  # at least the count and 3 indices
                    size += _PLY_SIZES.get(p[1], 1) + 3 * _PLY_SIZES.get(p[2], 4)
                elif p and p[0] in _PLY_SIZES:
                    size += _PLY_SIZES[p[0]]
                else:
                    raise InputError(f"the PLY header has an unknown property type: {' '.join(p)}", path)
            least += size * e["count"]
        if len(body) < least:
            raise InputError(
                f"the PLY is cut short: its header needs at least {least} bytes of data, it has {len(body)}", path
            )
    return {"format": fmt, "elements": elements, "textures": textures}


def check_off_header(text: str, path: Path) -> None:
    lines = [line.split("#", 1)[0].split() for line in text.splitlines()]
    lines = [w for w in lines if w]
    if not lines or not lines[0][0].upper().endswith("OFF"):
        raise InputError("not an OFF file (no 'OFF' header)", path)
    counts = lines[0][1:] if len(lines[0]) > 1 else (lines[1] if len(lines) > 1 else [])
    try:
        nv, nf = int(counts[0]), int(counts[1])
    except (IndexError, ValueError):
        raise InputError("the OFF header has no vertex and face counts", path) from None
    body = len(lines) - (1 if len(lines[0]) > 1 else 2)
    if nv < 0 or nf < 0 or body < nv + nf:
        raise InputError(f"the OFF is cut short: it declares {nv} vertices and {nf} faces, it has {body} lines", path)


def check_stl(data: bytes, path: Path) -> None:
    if data[:5].lower() == b"solid" and b"facet" in data[:1024]:
        text = decode_text(data, path, "STL")
        if "endsolid" not in text[-1024:]:
            raise InputError("the ASCII STL is cut short (no 'endsolid')", path)
        return
    if len(data) < 84:
        raise InputError(f"not an STL file: {len(data)} bytes, less than the 84 of a binary STL header", path)
    (n,) = struct.unpack_from("<I", data, 80)
    if n == 0:
        raise InputError("the mesh is empty (the STL holds no triangles)", path)
    if len(data) < 84 + 50 * n:
        raise InputError(
            f"the STL is cut short: it declares {n} triangles ({84 + 50 * n} bytes), it has {len(data)}", path
        )


def _trimesh_load(path: Path, file_type: str):
    import trimesh

    try:
        loaded = trimesh.load(str(path), file_type=file_type, process=False, maintain_order=True)
    except InputError:
        raise
    except Exception:
        raise InputError(
            f"cannot read the {file_type.upper()} file: it is damaged or not {file_type.upper()}", path
        ) from None
    if isinstance(loaded, trimesh.Scene):
        geoms = [g for g in loaded.geometry.values() if isinstance(g, trimesh.Trimesh)]
        if len(geoms) != 1:
            raise InputError(f"the {file_type.upper()} file holds {len(geoms)} meshes, expected one", path)
        loaded = geoms[0]
    if not isinstance(loaded, trimesh.Trimesh):
        raise InputError(f"the file holds no triangle mesh (found {type(loaded).__name__})", path)
    return loaded


def _geometry_of(mesh) -> Geometry:
    visual = getattr(mesh, "visual", None)
    n = len(mesh.vertices)
    normals = np.asarray(mesh.vertex_normals, dtype=np.float64) if "vertex_normals" in mesh._cache.cache else None
    uvs = ()
    uv = getattr(visual, "uv", None)
    if uv is not None and len(uv) == n:
        uvs = (np.asarray(uv, dtype=np.float64),)
    colors = None
    if getattr(visual, "kind", None) == "vertex":
        colors = np.asarray(visual.vertex_colors, dtype=np.float64) / 255.0
    return Geometry(np.asarray(mesh.vertices, dtype=np.float64), normals, uvs, colors)


def _checked(mesh, path: Path):
    check_positions(np.asarray(mesh.vertices, dtype=np.float64), "the mesh ", path)
    return mesh


def _single(path: Path, fmt: str, mesh, images=(), notes=()) -> Scene:
    geom = _geometry_of(mesh)
    materials = ()
    material = None
    if images:
        materials = (Material(path.stem, metallic=0.0, base_color_texture=TextureRef(0)),)
        material = 0
    prim = Primitive(0, np.asarray(mesh.faces, dtype=np.int64).reshape(-1, 3), material, name=path.stem)
    return Scene(
        (Node(path.stem, mesh=0, key=path.stem),),
        (SceneMesh(path.stem, (geom,), (prim,)),),
        materials,
        tuple(images),
        fmt,
        path,
        notes=tuple(notes),
    )


def read_ply(path: Path) -> Scene:
    from facerig.io.gltf import resolve_uri
    from facerig.io.scene.gltf import _sniff

    header = check_ply_header(path.read_bytes(), path)
    mesh = _checked(_trimesh_load(path, "ply"), path)
    images, notes = [], []
    for name in header["textures"][:1]:
        target = resolve_uri(name, path, f"TextureFile {name}")
        if target.is_file():
            data = target.read_bytes()
            images.append(Image(target.stem, data, _sniff(data), target))
        else:
            notes.append(f"texture {name} not found: not carried")
    return _single(path, "ply", mesh, images, notes)


def read_off(path: Path) -> Scene:
    check_off_header(decode_text(path.read_bytes(), path, "OFF"), path)
    return _single(path, "off", _checked(_trimesh_load(path, "off"), path))


def read_stl(path: Path) -> Scene:
    check_stl(path.read_bytes(), path)
    mesh = _checked(_trimesh_load(path, "stl"), path)
    mesh.merge_vertices(merge_tex=True, merge_norm=True)  # STL stores each triangle's own corners
    return _single(path, "stl", mesh)
