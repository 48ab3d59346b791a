"""The review page and the batch index, opened from file:// in a real headless Chromium with the
network blocked (devkit.browser), and the three.js bundle they carry."""

import json
import re
import subprocess
from io import BytesIO
from pathlib import Path

import numpy as np
import pygltflib
import pytest
from PIL import Image

from devkit.browser import open_page
from devkit.clients import REPO, node_modules, require
from devkit.procedural import procedural_head, procedural_reference
from devkit.rigs import make_rig
from facerig.conventions import FP_NAMES
from facerig.errors import InputError
from facerig.outputs.export import export_rig
from facerig.outputs.review import review_page_name, write_batch_index, write_review
from facerig.outputs.review.page import HERE
from facerig.rig import rig_face
from facerig.skinning.skeleton import JointAnimation, global_from_local, linear_blend_skinning, trs_matrices

MORPH = "puff"


@pytest.fixture(scope="module")
def browser():
    from devkit.browser import browser as launch

    with launch() as b:
        yield b


# -- the bundle -----------------------------------------------------------------------------
def _lock_version(name):
    lock = json.loads((REPO / "tools" / "js" / "package-lock.json").read_text())
    return lock["packages"][f"node_modules/{name}"]["version"]


def test_the_bundle_is_the_one_of_the_pinned_versions():
    head = (HERE / "three.bundle.js").read_text(encoding="utf-8")[:400]
    assert f"three.js {_lock_version('three')} " in head and f"esbuild {_lock_version('esbuild')} " in head
    assert "MIT" in (HERE / "three.LICENSE").read_text()


def test_the_bundle_rebuilds_byte_for_byte(tmp_path):
    nm = node_modules()
    require((nm / "esbuild").is_dir(), "npm package esbuild not installed (.ci/clients.sh)")
    proc = subprocess.run(
        ["node", str(REPO / "tools" / "js" / "build_review.mjs"), str(nm), str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    for name in ("three.bundle.js", "three.LICENSE"):
        assert (tmp_path / name).read_bytes() == (HERE / name).read_bytes(), (
            f"{name}: run node tools/js/build_review.mjs"
        )


# -- rigs to review -------------------------------------------------------------------------
def _add_morph_target(path: Path, name: str) -> np.ndarray:
    """Give every primitive of a GLB one morph target (a bulge along +z, glTF frame); returns the deltas."""
    doc = pygltflib.GLTF2().load(str(path))
    blob = bytearray(doc.binary_blob())
    prim = doc.meshes[0].primitives[0]
    acc = doc.accessors[prim.attributes.POSITION]
    view = doc.bufferViews[acc.bufferView]
    pos = np.frombuffer(bytes(blob), np.float32, acc.count * 3, (view.byteOffset or 0) + (acc.byteOffset or 0))
    pos = pos.reshape(-1, 3).astype(np.float64)
    lo, hi = pos.min(0), pos.max(0)
    delta = np.zeros_like(pos)
    delta[:, 2] = 0.25 * (hi[2] - lo[2]) * np.clip((pos[:, 2] - lo[2]) / (hi[2] - lo[2]), 0, 1) ** 2
    data = delta.astype(np.float32).tobytes()
    blob.extend(b"\0" * (-len(blob) % 4))
    doc.bufferViews.append(pygltflib.BufferView(buffer=0, byteOffset=len(blob), byteLength=len(data)))
    blob.extend(data)
    d32 = delta.astype(np.float32)
    doc.accessors.append(
        pygltflib.Accessor(
            bufferView=len(doc.bufferViews) - 1,
            componentType=pygltflib.FLOAT,
            count=len(delta),
            type="VEC3",
            min=d32.min(0).tolist(),
            max=d32.max(0).tolist(),
        )
    )
    for p in doc.meshes[0].primitives:
        p.targets = [{"POSITION": len(doc.accessors) - 1}]
    doc.meshes[0].weights = [0.0]
    doc.meshes[0].extras = {**(doc.meshes[0].extras or {}), "targetNames": [name]}
    doc.buffers[0].byteLength = len(blob)
    doc.set_binary_blob(bytes(blob))
    doc.save_binary(str(path))
    return delta


@pytest.fixture(scope="module")
def sphere(tmp_path_factory):
    """A rigged sphere (8 influences) with a joint animation and a morph target, and its page."""
    d = tmp_path_factory.mktemp("sphere")
    rig = make_rig(subdivisions=3)
    times = np.linspace(0.0, 1.0, 5)
    wave = np.sin(np.pi * times)[:, None] * np.array([0.0, 1.5, 2.0])
    anim = JointAnimation.from_offsets(rig, times, {"nose_tip": wave, "chin": -wave})
    (glb,) = export_rig(rig, d / "sphere.glb", animation=anim)
    delta = _add_morph_target(glb, MORPH)
    page = write_review(glb, d / "sphere.review.html", report=rig.report())
    return {"rig": rig, "glb": glb, "page": page, "delta": delta, "animation": anim, "dir": d}


@pytest.fixture(scope="module")
def sphere_page(browser, sphere):
    page, log = open_page(browser, sphere["page"].as_uri())
    yield page, log
    page.context.close()


def _canvas(page) -> np.ndarray:
    return np.asarray(Image.open(BytesIO(page.locator("canvas").screenshot())).convert("RGB"), dtype=np.float64)


def _changed(a, b) -> float:
    return float((np.abs(a - b).sum(axis=2) > 30).mean())


def _gltf_skin(path):
    """Rest positions, influences, inverse binds and joint parents of a GLB, read with pygltflib."""
    doc = pygltflib.GLTF2().load(str(path))
    blob = doc.binary_blob()

    def acc(i):
        a = doc.accessors[i]
        v = doc.bufferViews[a.bufferView]
        dt = {5121: np.uint8, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}[a.componentType]
        n = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[a.type]
        return np.frombuffer(blob, dt, a.count * n, (v.byteOffset or 0) + (a.byteOffset or 0)).reshape(a.count, n)

    attrs = doc.meshes[0].primitives[0].attributes
    idx = np.hstack([acc(attrs.JOINTS_0), acc(attrs.JOINTS_1)]).astype(np.int64)
    w = np.hstack([acc(attrs.WEIGHTS_0), acc(attrs.WEIGHTS_1)]).astype(np.float64)
    skin = doc.skins[0]
    ibm = acc(skin.inverseBindMatrices).reshape(-1, 4, 4).transpose(0, 2, 1).astype(np.float64)
    node_of = {n: j for j, n in enumerate(skin.joints)}
    parents = [-1] * len(skin.joints)
    for n, node in enumerate(doc.nodes):
        for c in node.children or []:
            if c in node_of and n in node_of:
                parents[node_of[c]] = node_of[n]
    names = [doc.nodes[n].name for n in skin.joints]
    return acc(attrs.POSITION).astype(np.float64), idx, w, ibm, parents, names


def _predicted(path, pose: dict) -> np.ndarray:
    """facerig's linear blend skinning of the GLB for the page's local joint transforms."""
    rest, idx, w, ibm, parents, names = _gltf_skin(path)
    t = np.array([pose[n]["translation"] for n in names])
    q = np.array([pose[n]["rotation"] for n in names])
    s = np.array([pose[n]["scale"] for n in names])
    world = global_from_local(trs_matrices(t, q, s), parents)
    return linear_blend_skinning(rest, idx, w, world @ ibm)


# -- the page -------------------------------------------------------------------------------
def test_the_page_loads_offline_and_draws_the_rig(sphere_page, sphere):
    page, log = sphere_page
    assert log.problems() == []  # no console or page error, no request outside the file
    assert page.evaluate("document.body.dataset.ready") == "true"
    pic = _canvas(page)
    background = pic[2, 2]
    assert (np.abs(pic - background).sum(axis=2) > 30).mean() > 0.05  # the rig covers the canvas
    assert pic.std(axis=(0, 1)).max() > 10
    labels = page.eval_on_selector_all(".fp-label", "els => els.map(e => e.dataset.name)")
    assert sorted(labels) == sorted(FP_NAMES)
    html = sphere["page"].read_text()
    assert not re.search(r"""(src|href)=["']?(https?:)?//""", html)  # nothing to fetch


def test_clicking_a_joint_paints_its_weights(sphere_page):
    page, _ = sphere_page
    before = _canvas(page)
    page.click('.joint[data-joint="nose_tip"]')
    page.wait_for_timeout(100)
    after = _canvas(page)
    assert _changed(before, after) > 0.02
    assert "weights of nose_tip" in page.inner_text("#legend")
    page.click('.joint[data-joint="all"]')


def test_dragging_a_handle_poses_the_rig_as_the_exported_skin_says(sphere_page, sphere):
    page, _ = sphere_page
    page.evaluate("window.facerig.restPose()")
    page.wait_for_timeout(200)
    handles = [h for h in page.evaluate("window.facerig.featurePoints()") if h["visible"] and h["draggable"]]
    box = page.locator("canvas").bounding_box()
    mid = np.array([box["x"] + box["width"] / 2, box["y"] + box["height"] / 2])
    h = min(handles, key=lambda h: np.hypot(h["x"] - mid[0], h["y"] - mid[1]))
    rest_pose = page.evaluate("window.facerig.pose()")
    page.mouse.move(h["x"], h["y"])
    page.mouse.down()
    for k in range(1, 6):
        page.mouse.move(h["x"] + 12 * k, h["y"] - 8 * k)
    page.mouse.up()
    pose = page.evaluate("window.facerig.pose()")
    moved = np.subtract(pose[h["name"]]["translation"], rest_pose[h["name"]]["translation"])
    got = np.array(page.evaluate("window.facerig.vertices()")).reshape(-1, 3)
    want = _predicted(sphere["glb"], pose)
    diag = np.linalg.norm(np.ptp(want, axis=0))
    assert np.linalg.norm(moved) > 0.05 * diag  # the joint followed the mouse
    assert np.abs(got - want).max() < 1e-5 * diag
    rest = np.array(page.evaluate("window.facerig.restVertices()")).reshape(-1, 3)
    assert np.abs(got - rest).max() > 0.02 * diag
    page.evaluate("window.facerig.restPose()")


def test_handles_and_labels_follow_the_view(sphere_page):
    page, _ = sphere_page
    box = page.locator("canvas").bounding_box()
    x, y = box["x"] + 40, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    for k in range(1, 6):
        page.mouse.move(x + 25 * k, y + 10 * k)  # orbit
    page.mouse.up()
    page.wait_for_timeout(200)
    pic = _canvas(page)
    handles = [h for h in page.evaluate("window.facerig.featurePoints()") if h["visible"]]
    assert 0 < len(handles) < 20  # the far side is hidden
    for h in handles:  # each handle is drawn where the API (and its label) says
        r, c = int(round(h["y"] - box["y"])), int(round(h["x"] - box["x"]))
        patch = pic[max(r - 2, 0) : r + 3, max(c - 2, 0) : c + 3]
        assert patch.min(axis=2).max() > 200, h["name"]  # the neutral, near-white handle colour
    page.evaluate("window.facerig.resetView()")


def _on_a_body(rig, scale: float = 8.0):
    """``rig`` with a box ``scale`` times its size below it, held by the root alone: a whole
    character whose head alone is rigged."""
    import dataclasses

    import scipy.sparse as sp
    import trimesh

    from facerig.mesh import FaceMesh

    size = np.ptp(rig.mesh.vertices, axis=0).max()
    box = trimesh.creation.box(extents=(scale * size * 0.5, scale * size, scale * size * 0.3))
    top = rig.mesh.vertices[:, 1].min()
    body = np.asarray(box.vertices) + [rig.mesh.vertices[:, 0].mean(), top - scale * size / 2, 0.0]
    n = rig.mesh.n_vertices
    mesh = FaceMesh(
        np.vstack([rig.mesh.vertices, body]),
        np.vstack([rig.mesh.triangles, np.asarray(box.faces) + n]),
        meters_per_unit=rig.mesh.meters_per_unit,
        source="<test sphere on a body>",
    )
    rows = np.arange(len(body))
    root = sp.csr_matrix((np.ones(len(body)), (rows, np.zeros_like(rows))), (len(body), rig.n_joints))
    weights = sp.vstack([rig.weights, root.astype(rig.weights.dtype)]).tocsr()
    return dataclasses.replace(rig, mesh=mesh, weights=weights)


def _face_height(page) -> float:
    """How much of the view's height the feature points span."""
    ys = [h["y"] for h in page.evaluate("window.facerig.featurePoints()")]
    return (max(ys) - min(ys)) / page.locator("canvas").bounding_box()["height"]


def test_a_whole_character_is_framed_on_its_face(browser, sphere_page, tmp_path):
    # the camera stood off by the whole mesh's size: a character's face was a few labels piled
    # in the middle of its body, to be zoomed in on by hand
    body = _on_a_body(make_rig(subdivisions=3))
    (glb,) = export_rig(body, tmp_path / "character.glb")
    page, log = open_page(browser, write_review(glb, tmp_path / "character.review.html").as_uri())
    assert log.problems() == []
    alone = _face_height(sphere_page[0])  # the sphere's feature points spread over most of it
    assert 0.3 < alone < 0.8
    # framed from three times the feature points' spread: 0.43 of the sphere alone (0.17 before)
    assert _face_height(page) > 0.35 * alone, (_face_height(page), alone)
    page.context.close()


def test_a_blendshape_slider_changes_the_picture(sphere_page, sphere):
    page, _ = sphere_page
    page.evaluate("window.facerig.restPose()")
    assert page.evaluate("window.facerig.morphTargets()") == [MORPH]
    before = _canvas(page)
    slider = page.locator(f'input[data-morph="{MORPH}"]')
    box = slider.bounding_box()
    page.mouse.click(box["x"] + box["width"] - 2, box["y"] + box["height"] / 2)  # the slider's far end
    value = float(slider.input_value())
    assert value > 0.9
    page.wait_for_timeout(100)
    assert _changed(before, _canvas(page)) > 0.01
    got = np.array(page.evaluate("window.facerig.vertices()")).reshape(-1, 3)
    rest = np.array(page.evaluate("window.facerig.restVertices()")).reshape(-1, 3)
    np.testing.assert_allclose(got - rest, value * sphere["delta"], atol=1e-6)  # at rest, the shape alone
    page.evaluate(f"window.facerig.setMorph('{MORPH}', 0)")


def test_the_player_plays_the_rig_animation(sphere_page, sphere):
    page, _ = sphere_page
    page.evaluate("window.facerig.restPose()")
    (clip,) = page.evaluate("window.facerig.animations()")
    assert clip["duration"] == pytest.approx(1.0)
    before = _canvas(page)
    page.click("#anim-play")
    page.wait_for_timeout(400)
    page.click("#anim-play")  # pause
    t = float(page.locator("#anim-time").input_value())
    assert 0 < t <= 1.0  # it played
    # at a sample time the joints are where the animation puts them, and the skin follows
    page.evaluate("window.facerig.setTime(0.5)")
    page.wait_for_timeout(100)
    assert _changed(before, _canvas(page)) > 0.005
    pose = page.evaluate("window.facerig.pose()")
    anim = sphere["animation"]
    k = list(anim.joint_names).index("nose_tip")
    want_t = anim.translations[2, k] * 0.01  # the rig is in centimetres, glTF in metres
    np.testing.assert_allclose(pose["nose_tip"]["translation"], want_t, atol=1e-6)
    got = np.array(page.evaluate("window.facerig.vertices()")).reshape(-1, 3)
    want = _predicted(sphere["glb"], pose)
    assert np.abs(got - want).max() < 1e-5 * np.linalg.norm(np.ptp(want, axis=0))
    page.evaluate("window.facerig.restPose()")


def test_a_real_rig_page_shows_the_report_and_the_registration(browser, tmp_path):
    ref = procedural_reference(None, "human", subdivisions=4)
    target, _ = procedural_head(5, "human", subdivisions=4)
    result = rig_face(target, ref, resolution=160)
    path = write_review(result, tmp_path / "face.review.html", reference=ref)
    page, log = open_page(browser, path.as_uri())
    assert log.problems() == []
    steps = result.report()["landmarks"]["per_step"]
    images = page.eval_on_selector_all("#registration img", "els => els.map(e => e.alt)")
    assert len(images) == 2 + 2 * len(steps)  # both depth images, both segmentations of every step
    for s in steps:  # the pictures are the registration's own segmentations: the same basin counts
        assert f"reference {s['step']}: {s['source_basins']} basins" in images
        assert f"target {s['step']}: {s['target_basins']} basins" in images
    text = page.inner_text("#report")
    for field in ("pose found", "landmarks", "Warnings", "Timings", "Reference candidates"):
        assert field.lower() in text.lower()
    assert all(n in text for n in FP_NAMES)
    page.context.close()


def test_write_review_takes_the_report_file_and_the_reference_name(tmp_path, sphere):
    # as `facerig review --report FILE` does: a path was an AttributeError ('str' object has no
    # attribute 'get'), from the registration pictures
    report = tmp_path / "sphere.report.json"
    report.write_text(json.dumps(sphere["rig"].report()))
    page = write_review(sphere["glb"], tmp_path / "p.html", report=report, reference="human")
    data = json.loads(re.search(r'id="facerig-data"[^>]*>(.*?)</script>', page.read_text(), re.S).group(1))
    assert data["report"] == json.loads(report.read_text())
    with pytest.raises(InputError, match="missing.json: file not found"):
        write_review(sphere["glb"], tmp_path / "p.html", report=tmp_path / "missing.json")
    with pytest.raises(InputError, match="unknown reference 'nobody'"):
        write_review(sphere["glb"], tmp_path / "p.html", report=report, reference="nobody")


def test_review_and_rig_review_on_the_command_line(tmp_path, sphere):
    from facerig.cli.main import main

    out = tmp_path / "p.html"
    assert main(["review", str(sphere["glb"]), "--out", str(tmp_path / "p.txt")]) == 2
    assert main(["review", str(tmp_path / "missing.glb"), "--out", str(out)]) == 2
    assert not out.exists()
    (usd,) = export_rig(sphere["rig"], tmp_path / "sphere.usda", animation=sphere["animation"])
    assert main(["-q", "review", str(usd), "--out", str(out)]) == 0
    text = out.read_text()
    assert text.startswith("<!DOCTYPE html>") and len(text) > 500_000  # three.js inside
    assert main(["rig", str(tmp_path / "t.obj"), "--review", str(tmp_path / "r.png")]) == 2


# -- the batch index ------------------------------------------------------------------------
def test_the_batch_index_sorts_and_links_to_each_page(browser, tmp_path, sphere):
    dst = tmp_path / "batch"
    for stem, sub in (("anna", "a"), ("bert", "b/c")):
        (dst / sub).mkdir(parents=True)
        (dst / sub / f"{stem}.glb").write_bytes(sphere["glb"].read_bytes())
        write_review(sphere["glb"], dst / sub / f"{stem}.review.html", pictures=False, title=stem)
    Image.new("RGB", (32, 32), (200, 40, 40)).save(dst / "a" / "anna.png")
    summary = {
        "assets": [
            {"source": "a/anna.obj", "status": "ok", "error": None, "reference": "human", "confidence": 0.42,
             "warnings": ["only 9 landmarks on the surface"], "outputs": ["a/anna.glb"], "seconds": 1.5,
             "thumbnail": "a/anna.png"},
            {"source": "b/c/bert.obj", "status": "skipped", "error": None, "reference": "cartoon",
             "confidence": 0.91, "warnings": [], "outputs": ["b/c/bert.glb"], "seconds": 0.0},
            {"source": "d/dora.obj", "status": "failed", "error": "d/dora.obj: the file holds no triangles",
             "reference": None, "confidence": None, "warnings": [], "outputs": [], "seconds": 0.1},
        ]
    }  # fmt: skip
    assert review_page_name(summary["assets"][1]) == "b/c/bert.review.html"
    index = write_batch_index(summary, dst / "index.html")
    page, log = open_page(browser, index.as_uri())
    assert log.problems() == []
    rows = lambda: page.eval_on_selector_all("#assets tbody tr", "rs => rs.map(r => r.dataset.source)")  # noqa: E731
    assert rows() == ["a/anna.obj", "b/c/bert.obj", "d/dora.obj"]
    page.click('th[data-key="confidence"]')
    assert rows() == ["a/anna.obj", "b/c/bert.obj", "d/dora.obj"]
    page.click('th[data-key="confidence"]')
    assert rows() == ["b/c/bert.obj", "a/anna.obj", "d/dora.obj"]  # descending; no confidence last
    assert "the file holds no triangles" in page.inner_text("#assets")
    assert page.locator("img.thumb").count() == 1
    links = page.eval_on_selector_all("a.review", "as => as.map(a => a.getAttribute('href'))")
    assert sorted(links) == ["a/anna.review.html", "b/c/bert.review.html"]
    page.click('a.review:text("b/c/bert.obj")')
    page.wait_for_selector("body[data-ready]", state="attached", timeout=60000)
    assert page.url.endswith("/b/c/bert.review.html") and page.inner_text("#title") == "bert"
    assert log.problems() == []
    page.context.close()
