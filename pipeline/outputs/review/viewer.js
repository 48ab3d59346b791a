// facerig review page: the rigged face in a WebGL viewer (three.js, bundled as FacerigThree).
//
// The GLB under review is loaded by three's GLTFLoader; the skin is applied on the CPU with
// every influence the file holds (JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1 ...), after the morph
// targets, as glTF defines linear blend skinning:
//   v' = sum_k w_k * (jointWorld[j_k] * inverseBind[j_k]) * (v + sum_m weight_m * delta_m)
// so the page deforms the mesh exactly as the exported skin says, also beyond three's four
// influences. Sets data-ready on <body> once the model is drawn; window.facerig is a small API
// for tests and users' scripts.
(() => {
  "use strict";
  const { THREE, OrbitControls, GLTFLoader } = FacerigThree;
  const $ = (id) => document.getElementById(id);
  const data = JSON.parse($("facerig-data").textContent);
  const api = (window.facerig = { ready: false, data });
  const t0 = performance.now();

  function el(tag, attrs = {}, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) {
      if (k === "class") e.className = v;
      else if (k === "text") e.textContent = v;
      else e.setAttribute(k, v);
    }
    for (const c of children) e.append(c);
    return e;
  }

  function fail(err) {
    const msg = (err && (err.message || err.toString())) || "unknown error";
    document.body.dataset.error = msg;
    $("status").textContent = "This rig could not be shown: " + msg;
    $("status").className = "error";
    throw err instanceof Error ? err : new Error(msg);
  }

  function decodeBase64(text) {
    const clean = text.trim();
    if (Uint8Array.fromBase64) return Uint8Array.fromBase64(clean).buffer;
    const bin = atob(clean);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out.buffer;
  }

  // -- colours ---------------------------------------------------------------------------
  const linear = (rgb) => new THREE.Color().setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace);
  function rampFn(stops) {
    const pos = stops.map((s) => s[0]);
    const cols = stops.map((s) => linear(s[1]));
    return (x, out) => {
      x = Math.min(Math.max(x, pos[0]), pos[pos.length - 1]);
      let i = 1;
      while (i < pos.length - 1 && x > pos[i]) i++;
      const t = (x - pos[i - 1]) / (pos[i] - pos[i - 1] || 1);
      out[0] = cols[i - 1].r + (cols[i].r - cols[i - 1].r) * t;
      out[1] = cols[i - 1].g + (cols[i].g - cols[i - 1].g) * t;
      out[2] = cols[i - 1].b + (cols[i].b - cols[i - 1].b) * t;
      return out;
    };
  }
  const heat = rampFn(data.heat_stops);
  const confRamp = rampFn(data.confidence_stops);
  const cssGradient = (stops) =>
    "linear-gradient(to right, " + stops.map(([p, c]) => `rgb(${c.map((v) => Math.round(255 * v)).join(",")}) ${100 * p}%`).join(", ") + ")";
  const css = (rgb) => `rgb(${rgb.map((v) => Math.round(255 * v)).join(",")})`;

  // -- scene -----------------------------------------------------------------------------
  const view = $("view");
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setClearColor(0x2a2e35, 1);
  view.prepend(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(30, 1, 0.001, 1000);
  scene.add(camera);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x303038, 0.9));
  const keyLight = new THREE.DirectionalLight(0xffffff, 1.5);
  keyLight.position.set(0.4, 0.6, 1);
  camera.add(keyLight);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;
  let dirty = true;
  const invalidate = () => (dirty = true);
  // the camera stands off by at most this many times the diagonal of the feature points' box: the
  // skinned mesh's diagonal is 1.9 to 2.5 times it on a head alone (the demo face, the shared heads:
  // framed as before) and 7.2 times on a whole character (the shared ogre body)
  const FACE_VIEW = 3;
  controls.addEventListener("change", () => { invalidate(); occlusionDue = true; });

  function resize() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    occlusionDue = true;
    invalidate();
  }
  window.addEventListener("resize", resize);

  // -- the rig ---------------------------------------------------------------------------
  let file = null, gltf = null, bones = [], boneInverses = [], rest = [], deformers = [], renderMeshes = [], skinnedMeshes = [];
  let diag = 1, colorMode = { kind: "all" };
  const skinMats = [];

  function attributeArray(attr, n, type) {
    const out = new type(n * attr.itemSize);
    for (let i = 0; i < n; i++) for (let c = 0; c < attr.itemSize; c++) out[i * attr.itemSize + c] = attr.getComponent(i, c);
    return out;
  }

  // The skin is read from the file itself: GLTFLoader renormalises WEIGHTS_0 on its own, which
  // is right for three's four influences but not for a file with JOINTS_1/WEIGHTS_1.
  const COMPONENTS = { 5120: Int8Array, 5121: Uint8Array, 5122: Int16Array, 5123: Uint16Array, 5125: Uint32Array, 5126: Float32Array };
  const WIDTH = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT4: 16 };
  function glbChunks(buffer) {
    const dv = new DataView(buffer);
    let json = null, bin = null;
    for (let off = 12; off + 8 <= dv.byteLength;) {
      const len = dv.getUint32(off, true), type = dv.getUint32(off + 4, true);
      if (type === 0x4e4f534a) json = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, off + 8, len)));
      else if (type === 0x004e4942) bin = new Uint8Array(buffer, off + 8, len);
      off += 8 + len;
    }
    return { json, bin };
  }
  function readAccessor(file, index) {
    const acc = file.json.accessors[index];
    const view = file.json.bufferViews[acc.bufferView];
    const T = COMPONENTS[acc.componentType], width = WIDTH[acc.type];
    const stride = view.byteStride || T.BYTES_PER_ELEMENT * width;
    const start = file.bin.byteOffset + (view.byteOffset || 0) + (acc.byteOffset || 0);
    const dv = new DataView(file.bin.buffer);
    const get = { 5120: "getInt8", 5121: "getUint8", 5122: "getInt16", 5123: "getUint16", 5125: "getUint32", 5126: "getFloat32" }[acc.componentType];
    const scale = acc.normalized ? { 5121: 1 / 255, 5123: 1 / 65535, 5120: 1 / 127, 5122: 1 / 32767 }[acc.componentType] : 1;
    const out = new Float64Array(acc.count * width);
    for (let i = 0; i < acc.count; i++)
      for (let c = 0; c < width; c++) out[i * width + c] = dv[get](start + i * stride + c * T.BYTES_PER_ELEMENT, true) * scale;
    return out;
  }

  function makeDeformer(geom, mesh) {
    const a = geom.attributes, n = a.position.count;
    const assoc = gltf.parser.associations.get(mesh);
    const prim = file.json.meshes[assoc.meshes].primitives[assoc.primitives || 0];
    const sets = [];
    for (let s = 0; prim.attributes["JOINTS_" + s] !== undefined && prim.attributes["WEIGHTS_" + s] !== undefined; s++)
      sets.push([readAccessor(file, prim.attributes["JOINTS_" + s]), readAccessor(file, prim.attributes["WEIGHTS_" + s])]);
    const K = 4 * sets.length;
    const idx = new Uint32Array(n * K), wt = new Float32Array(n * K);
    for (let i = 0; i < n; i++)
      for (let s = 0; s < sets.length; s++)
        for (let c = 0; c < 4; c++) { idx[i * K + 4 * s + c] = sets[s][0][4 * i + c]; wt[i * K + 4 * s + c] = sets[s][1][4 * i + c]; }
    const restP = attributeArray(a.position, n, Float32Array);
    let restN = a.normal ? attributeArray(a.normal, n, Float32Array) : null;
    if (!restN) { const g = new THREE.BufferGeometry(); g.setAttribute("position", new THREE.BufferAttribute(restP.slice(), 3)); g.setIndex(geom.index); g.computeVertexNormals(); restN = g.attributes.normal.array.slice(); }
    const morphP = (geom.morphAttributes.position || []).map((m) => attributeArray(m, n, Float32Array));
    const morphN = (geom.morphAttributes.normal || []).map((m) => attributeArray(m, n, Float32Array));
    const pos = new THREE.BufferAttribute(restP.slice(), 3).setUsage(THREE.DynamicDrawUsage);
    const nrm = new THREE.BufferAttribute(restN.slice(), 3).setUsage(THREE.DynamicDrawUsage);
    const col = new THREE.BufferAttribute(new Float32Array(n * 3).fill(0.7), 3);
    return { n, K, idx, wt, restP, restN, morphP, morphN, relative: geom.morphTargetsRelative !== false, pos, nrm, col, source: mesh, meshes: [] };
  }

  function skin() {
    for (let j = 0; j < bones.length; j++) {
      const m = new THREE.Matrix4().multiplyMatrices(bones[j].matrixWorld, boneInverses[j]);
      skinMats.length = bones.length;
      skinMats[j] = m.elements;
    }
    for (const d of deformers) {
      const infl = d.source.morphTargetInfluences || [];
      const P = d.pos.array, N = d.nrm.array, K = d.K;
      const morphs = [];
      for (let m = 0; m < d.morphP.length; m++) if (infl[m]) morphs.push(m);
      for (let i = 0; i < d.n; i++) {
        let x = d.restP[3 * i], y = d.restP[3 * i + 1], z = d.restP[3 * i + 2];
        let nx = d.restN[3 * i], ny = d.restN[3 * i + 1], nz = d.restN[3 * i + 2];
        for (const m of morphs) {
          const f = infl[m], D = d.morphP[m];
          if (d.relative) { x += f * D[3 * i]; y += f * D[3 * i + 1]; z += f * D[3 * i + 2]; }
          const DN = d.morphN[m];
          if (DN) { nx += f * DN[3 * i]; ny += f * DN[3 * i + 1]; nz += f * DN[3 * i + 2]; }
        }
        let px = 0, py = 0, pz = 0, qx = 0, qy = 0, qz = 0;
        for (let k = 0; k < K; k++) {
          const w = d.wt[i * K + k];
          if (w === 0) continue;
          const e = skinMats[d.idx[i * K + k]];
          px += w * (e[0] * x + e[4] * y + e[8] * z + e[12]);
          py += w * (e[1] * x + e[5] * y + e[9] * z + e[13]);
          pz += w * (e[2] * x + e[6] * y + e[10] * z + e[14]);
          qx += w * (e[0] * nx + e[4] * ny + e[8] * nz);
          qy += w * (e[1] * nx + e[5] * ny + e[9] * nz);
          qz += w * (e[2] * nx + e[6] * ny + e[10] * nz);
        }
        P[3 * i] = px; P[3 * i + 1] = py; P[3 * i + 2] = pz;
        const l = Math.hypot(qx, qy, qz) || 1;
        N[3 * i] = qx / l; N[3 * i + 1] = qy / l; N[3 * i + 2] = qz / l;
      }
      d.pos.needsUpdate = true;
      d.nrm.needsUpdate = true;
    }
    for (const m of renderMeshes) m.geometry.computeBoundingSphere();
    occlusionDue = true;
    invalidate();
  }

  function updatePose() {
    gltf.scene.updateMatrixWorld(true);
    skin();
  }

  function paint() {
    const out = [0, 0, 0];
    const jointCols = data.joints.map((j) => linear(j.color));
    for (const d of deformers) {
      const C = d.col.array, K = d.K;
      for (let i = 0; i < d.n; i++) {
        let r = 0, g = 0, b = 0;
        if (colorMode.kind === "all") {
          for (let k = 0; k < K; k++) {
            const w = d.wt[i * K + k];
            if (!w) continue;
            const c = jointCols[d.idx[i * K + k]] || jointCols[0];
            r += w * c.r; g += w * c.g; b += w * c.b;
          }
        } else if (colorMode.kind === "joint") {
          let w = 0;
          for (let k = 0; k < K; k++) if (d.idx[i * K + k] === colorMode.index) w += d.wt[i * K + k];
          heat(w, out); r = out[0]; g = out[1]; b = out[2];
        } else { r = g = b = 0.55; }
        C[3 * i] = r; C[3 * i + 1] = g; C[3 * i + 2] = b;
      }
      d.col.needsUpdate = true;
    }
    drawLegend();
    invalidate();
  }

  // -- feature point handles -------------------------------------------------------------
  const handles = [];
  const labelsBox = $("labels");
  function buildHandles() {
    const radius = 0.0075 * diag;
    const geo = new THREE.SphereGeometry(radius, 16, 12);
    const byName = Object.fromEntries(bones.map((b) => [b.name, b]));
    const fps = data.feature_points.length
      ? data.feature_points
      : bones.filter((b) => b.name !== "root").map((b) => ({ name: b.name, joint: true, position: null, confidence: null }));
    for (const fp of fps) {
      const bone = fp.joint ? byName[fp.name] : null;
      let vertex = -1;
      if (!bone && fp.position && deformers.length) {
        const d = deformers[0], [x, y, z] = fp.position;
        let best = Infinity;
        for (let i = 0; i < d.n; i++) {
          const e = (d.restP[3 * i] - x) ** 2 + (d.restP[3 * i + 1] - y) ** 2 + (d.restP[3 * i + 2] - z) ** 2;
          if (e < best) { best = e; vertex = i; }
        }
      }
      if (!bone && vertex < 0) continue;
      const c = [0, 0, 0];
      if (fp.confidence !== null && fp.confidence !== undefined) confRamp(fp.confidence, c);
      const color = fp.confidence !== null && fp.confidence !== undefined ? new THREE.Color(c[0], c[1], c[2]) : linear(data.neutral_point_color);
      const mesh = new THREE.Mesh(geo, new THREE.MeshBasicMaterial({ color }));
      mesh.renderOrder = 2;
      scene.add(mesh);
      const label = el("div", { class: "fp-label", "data-name": fp.name, text: fp.name });
      if (fp.confidence !== null && fp.confidence !== undefined) label.title = `confidence ${fp.confidence.toFixed(2)}`;
      labelsBox.append(label);
      const h = { name: fp.name, bone, vertex, mesh, label, visible: true, confidence: fp.confidence, draggable: !!bone };
      mesh.userData.handle = h;
      handles.push(h);
    }
  }

  function handlePosition(h, out) {
    if (h.bone) return out.setFromMatrixPosition(h.bone.matrixWorld);
    const P = deformers[0].pos.array;
    return out.set(P[3 * h.vertex], P[3 * h.vertex + 1], P[3 * h.vertex + 2]);
  }

  const tmpV = new THREE.Vector3(), tmpW = new THREE.Vector3();
  function placeHandles() {
    const w = view.clientWidth, h = view.clientHeight;
    camera.updateMatrixWorld(); // the controls moved it since the last render
    const middle = (tmpV.copy(controls.target).project(camera).x + 1) / 2 * w;
    for (const hd of handles) {
      handlePosition(hd, hd.mesh.position);
      tmpV.copy(hd.mesh.position).project(camera);
      hd.screen = [(tmpV.x + 1) / 2 * w, (1 - tmpV.y) / 2 * h];
      // labels point away from the middle of the face, so left and right do not collide
      const left = hd.screen[0] < middle;
      hd.label.style.transform = `translate(${Math.round(hd.screen[0] + (left ? -8 : 8))}px, ${Math.round(hd.screen[1])}px) translate(${left ? "-100%" : "0"}, -50%)`;
    }
  }

  // a handle is hidden when the surface lies between it and the camera
  const raycaster = new THREE.Raycaster();
  let occlusionDue = true, lastOcclusion = 0;
  function updateOcclusion() {
    const tol = 0.025 * diag; // a point on a grazing slope is not hidden by its own neighbours
    for (const h of handles) {
      tmpW.copy(h.mesh.position);
      const dir = tmpV.copy(tmpW).sub(camera.position);
      const dist = dir.length();
      raycaster.set(camera.position, dir.normalize());
      raycaster.near = 0;
      raycaster.far = Math.max(dist - tol, 0);
      const hidden = raycaster.intersectObjects(renderMeshes, false).length > 0;
      h.visible = !hidden;
      h.mesh.visible = !hidden;
      h.label.classList.toggle("hidden", hidden);
    }
    occlusionDue = false;
    lastOcclusion = performance.now();
  }

  // -- dragging a handle poses its joint -------------------------------------------------
  const pointer = new THREE.Vector2();
  let drag = null;
  function pointerRay(ev) {
    const r = renderer.domElement.getBoundingClientRect();
    pointer.set(((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
    raycaster.near = 0;
    raycaster.far = Infinity;
    raycaster.setFromCamera(pointer, camera);
  }
  renderer.domElement.addEventListener("pointerdown", (ev) => {
    if (ev.button !== 0) return;
    pointerRay(ev);
    const pickable = handles.filter((h) => h.visible && h.draggable).map((h) => h.mesh);
    const hit = raycaster.intersectObjects(pickable, false)[0];
    if (!hit) return;
    const h = hit.object.userData.handle;
    const normal = new THREE.Vector3();
    camera.getWorldDirection(normal);
    const origin = h.mesh.position.clone();
    drag = { h, plane: new THREE.Plane().setFromNormalAndCoplanarPoint(normal, origin), offset: origin.sub(hit.point) };
    if (player.playing) player.pause();
    controls.enabled = false;
    renderer.domElement.setPointerCapture(ev.pointerId);
    ev.preventDefault();
    ev.stopImmediatePropagation();
  }, { capture: true });
  renderer.domElement.addEventListener("pointermove", (ev) => {
    if (!drag) return;
    pointerRay(ev);
    const p = new THREE.Vector3();
    if (!raycaster.ray.intersectPlane(drag.plane, p)) return;
    p.add(drag.offset);
    const bone = drag.h.bone;
    bone.parent.updateMatrixWorld(true);
    bone.position.copy(bone.parent.worldToLocal(p));
    updatePose();
  });
  const endDrag = (ev) => {
    if (!drag) return;
    drag = null;
    controls.enabled = true;
    if (renderer.domElement.hasPointerCapture(ev.pointerId)) renderer.domElement.releasePointerCapture(ev.pointerId);
    occlusionDue = true;
  };
  renderer.domElement.addEventListener("pointerup", endDrag);
  renderer.domElement.addEventListener("pointercancel", endDrag);

  function restPose() {
    bones.forEach((b, j) => { b.position.copy(rest[j][0]); b.quaternion.copy(rest[j][1]); b.scale.copy(rest[j][2]); });
    if (player.action) player.stop();
    updatePose();
  }
  $("reset-pose").addEventListener("click", restPose);

  // -- side panel: joints, blendshapes, animations ---------------------------------------
  function jointList() {
    const box = $("joints");
    const add = (label, mode, color) => {
      const b = el("button", { class: "joint", type: "button", "data-joint": mode.kind === "joint" ? mode.name : mode.kind });
      b.append(el("span", { class: "swatch", style: color ? `background:${color}` : "background:transparent;border-color:transparent" }), el("span", { text: label }));
      b.addEventListener("click", () => selectJoint(mode.kind === "joint" ? mode.name : mode.kind));
      box.append(b);
    };
    add("all joints", { kind: "all" }, "conic-gradient(#e6194b, #3cb44b, #ffe119, #4363d8, #e6194b)");
    add("shading only", { kind: "plain" }, "#8c8c8c");
    data.joints.forEach((j) => add(j.name, { kind: "joint", name: j.name }, css(j.color)));
  }

  function selectJoint(name) {
    const index = data.joints.findIndex((j) => j.name === name);
    if (name === "all" || name === "plain") colorMode = { kind: name };
    else if (index >= 0) colorMode = { kind: "joint", name, index };
    else throw new Error(`no joint named ${name}`);
    for (const b of document.querySelectorAll(".joint")) b.classList.toggle("selected", b.dataset.joint === name);
    paint();
  }

  function drawLegend() {
    const box = $("legend");
    box.replaceChildren();
    if (colorMode.kind === "joint") {
      box.append(el("div", { text: `weights of ${colorMode.name}` }), el("div", { class: "bar", style: `background:${cssGradient(data.heat_stops)}` }));
      box.append(el("div", { class: "ends" }, el("span", { text: "0" }), el("span", { text: "0.5" }), el("span", { text: "1" })));
    } else if (colorMode.kind === "all") {
      box.append(el("div", { text: "all joints: each joint's colour (list on the right), blended by its weight; root grey" }));
    } else {
      box.append(el("div", { text: "shading only" }));
    }
    if (data.confidence) {
      box.append(el("div", { text: "feature points: confidence" }), el("div", { class: "bar", style: `background:${cssGradient(data.confidence_stops)}` }));
      box.append(el("div", { class: "ends" }, el("span", { text: "0" }), el("span", { text: "1" })));
    } else {
      box.append(el("div", { text: "feature points: no per-point confidence in this rig (all one colour)" }));
    }
  }

  let morphNames = [];
  function morphSliders() {
    const box = $("morphs");
    const src = skinnedMeshes.find((m) => m.morphTargetInfluences && m.morphTargetInfluences.length);
    if (!src) { box.append(el("div", { class: "none", text: "none in this rig" })); return; }
    const dict = src.morphTargetDictionary || {};
    morphNames = src.morphTargetInfluences.map((_, i) => Object.keys(dict).find((k) => dict[k] === i) || `target ${i}`);
    morphNames.forEach((name, i) => {
      const input = el("input", { type: "range", min: "0", max: "1", step: "0.01", value: "0", "data-morph": name });
      const out = el("output", { text: "0.00" });
      input.addEventListener("input", () => { setMorph(i, parseFloat(input.value)); out.textContent = parseFloat(input.value).toFixed(2); });
      box.append(el("div", { class: "row" }, el("label", { text: name, title: name }), input, out));
    });
  }
  function setMorph(i, value) {
    for (const m of skinnedMeshes) if (m.morphTargetInfluences && i < m.morphTargetInfluences.length) m.morphTargetInfluences[i] = value;
    skin();
  }

  const player = { mixer: null, action: null, clip: null, playing: false, last: 0 };
  player.select = (k) => {
    player.stop();
    player.clip = gltf.animations[k];
    player.action = player.mixer.clipAction(player.clip);
    $("anim-time").max = String(player.clip.duration);
  };
  player.ensure = () => { if (!player.action) player.select(Number($("anim-clip").value || 0)); player.action.play(); };
  player.play = () => { player.ensure(); player.action.paused = false; player.playing = true; player.last = performance.now(); $("anim-play").textContent = "pause"; invalidate(); };
  player.pause = () => { player.playing = false; if (player.action) player.action.paused = true; $("anim-play").textContent = "play"; };
  player.stop = () => { player.pause(); if (player.action) player.action.stop(); player.action = null; };
  player.setTime = (t) => {
    player.ensure();
    player.action.paused = true;
    player.playing = false;
    $("anim-play").textContent = "play";
    player.action.time = Math.min(Math.max(t, 0), player.clip.duration);
    player.mixer.update(0); // a paused action still applies its pose at its own time
    showTime();
    updatePose();
  };
  function showTime() {
    const t = player.action ? player.action.time : 0;
    $("anim-time").value = String(t);
    $("anim-clock").textContent = `${t.toFixed(2)} s`;
  }
  function animationPlayer() {
    const box = $("animations");
    if (!gltf.animations.length) { box.append(el("div", { class: "none", text: "none in this rig" })); return; }
    player.mixer = new THREE.AnimationMixer(gltf.scene);
    const select = el("select", { id: "anim-clip" });
    gltf.animations.forEach((a, k) => select.append(el("option", { value: String(k), text: `${a.name || "animation " + k} (${a.duration.toFixed(2)} s)` })));
    select.addEventListener("change", () => { player.select(Number(select.value)); restPose(); });
    const play = el("button", { class: "act", id: "anim-play", type: "button", text: "play" });
    play.addEventListener("click", () => (player.playing ? player.pause() : player.play()));
    const time = el("input", { type: "range", id: "anim-time", min: "0", max: String(gltf.animations[0].duration), step: "0.001", value: "0" });
    time.addEventListener("input", () => player.setTime(parseFloat(time.value)));
    box.append(el("div", { class: "row" }, select), el("div", { class: "row" }, play, time, el("output", { id: "anim-clock", text: "0.00 s" })));
  }

  // -- report and registration -----------------------------------------------------------
  const fmt = (v) => (typeof v === "number" ? (Number.isInteger(v) ? String(v) : v.toPrecision(4)) : v === null || v === undefined ? "-" : typeof v === "object" ? JSON.stringify(v) : String(v));
  function table(rows, head, cls) {
    const t = el("table", cls ? { class: cls } : {});
    if (head) t.append(el("tr", {}, ...head.map((h) => el("th", { text: h }))));
    for (const r of rows) t.append(el("tr", {}, ...r.map((v) => el("td", { class: typeof v === "number" ? "num" : "", text: fmt(v) }))));
    return t;
  }
  function keyValues(obj) { return table(Object.entries(obj || {}).map(([k, v]) => [k, v]), null, "kv"); }
  function objectsTable(list) {
    const keys = [...new Set(list.flatMap((o) => Object.keys(o)))];
    return table(list.map((o) => keys.map((k) => o[k])), keys);
  }

  function card(box, title, ...content) { box.append(el("div", { class: "card" }, el("h2", { text: title }), ...content)); }

  function reportSection() {
    const box = el("div", { class: "cards" });
    $("report").append(el("h2", { class: "big", text: "Report" }), box);
    const r = data.report;
    if (!r) { box.append(el("div", { class: "none", text: "no report given (facerig review RIG --report REPORT.json)" })); return; }
    const shown = new Set(["confidence", "pose", "feature_point_confidence"]);
    const take = (k) => { shown.add(k); return r[k]; };
    const t = take("target") || {}, ref = take("reference") || {};
    const conf = r.confidence;
    const overall = conf === undefined ? "not in this report" : typeof conf === "object" && conf !== null ? conf.overall : conf;
    const lm = take("landmarks") || {};
    const warnings = take("warnings") || [];
    card(box, "Summary", table([
      ["target", t.path], ["vertices, triangles", `${t.vertices}, ${t.triangles}`], ["facing, up", `${t.facing}, ${t.up}`],
      ["reference", `${ref.name || "-"} (${ref.kind || "-"})`], ["reference path", ref.path],
      ["confidence", overall], ["pose found", r.pose === undefined ? "not in this report" : r.pose],
      ["landmarks", lm.count], ["landmarks on both surfaces", lm.on_surface], ["warnings", warnings.length], ["facerig", take("facerig_version")],
    ], null, "kv"));
    card(box, "Warnings", warnings.length ? el("ul", {}, ...warnings.map((w) => el("li", { class: "warn", text: w }))) : el("div", { class: "none", text: "none" }));
    const cands = take("reference_candidates") || [];
    card(box, "Reference candidates", cands.length ? objectsTable(cands) : el("div", { class: "none", text: "the reference was given, not chosen" }));
    if (lm.per_step && lm.per_step.length) card(box, "Registration steps", objectsTable(lm.per_step));
    const fps = take("feature_points") || {};
    const fpc = conf && typeof conf === "object" ? conf.feature_points || {} : r.feature_point_confidence || {};
    card(box, "Feature points", table(Object.entries(fps).map(([n, p]) => [n, p.map((x) => x.toPrecision(5)).join(", "), fpc[n] === undefined ? "-" : fpc[n]]), ["name", "position (target units)", "confidence"]));
    card(box, "Weights", keyValues(take("weights")));
    const q = take("quality") || {};
    const fr = q.framing || {};
    card(box, "Quality", table([["framing (reference, target)", `${fr.reference}, ${fr.target}`], ...Object.entries(q).filter(([k]) => k !== "framing").map(([k, v]) => [k, v])], null, "kv"),
      ...(fr.target_hypotheses && fr.target_hypotheses.length ? [el("div", { class: "dim", text: "target framing hypotheses" }), objectsTable(fr.target_hypotheses)] : []));
    card(box, "Timings (s)", keyValues(take("timings")));
    card(box, "Options", keyValues(take("options")));
    const rest = Object.fromEntries(Object.entries(r).filter(([k]) => !shown.has(k)));
    if (Object.keys(rest).length) card(box, "Other fields", el("details", {}, el("summary", { text: Object.keys(rest).join(", ") }), el("pre", { text: JSON.stringify(rest, null, 1) })));
  }

  function registrationSection() {
    const box = $("registration");
    box.append(el("h2", { class: "big", text: "Registration: depth images and watershed segmentations" }));
    if (!data.pictures.length) {
      box.append(el("div", { class: "none", text: "not available (they are made from the rig report and the target mesh: give --report)" }));
      return;
    }
    const steps = ((data.report || {}).landmarks || {}).per_step || [];
    const grid = el("div", { class: "pictures" });
    const groups = new Map();
    for (const p of data.pictures) { const k = p.step || "depth"; if (!groups.has(k)) groups.set(k, []); groups.get(k).push(p); }
    for (const [step, pics] of groups) {
      const s = steps.find((x) => x.step === step);
      const caption = step === "depth" ? "depth images (near is bright)" : s ? `${step}: ${s.matched} basins matched, ${s.added} landmarks added` : step;
      grid.append(el("div", { class: "pair" }, el("div", { class: "caption", text: caption }),
        el("div", { class: "faces" }, ...pics.map((p) => el("figure", {}, el("img", { src: p.src, alt: p.title }), el("figcaption", { text: p.title }))))));
    }
    box.append(grid);
  }

  // -- loop ------------------------------------------------------------------------------
  let firstFrame = null;
  function frame(now) {
    requestAnimationFrame(frame);
    if (player.playing && player.action) {
      player.mixer.update((now - player.last) / 1000);
      player.last = now;
      showTime();
      gltf.scene.updateMatrixWorld(true);
      skin();
    }
    const occlude = occlusionDue && !drag && (firstFrame === null || now - lastOcclusion > 120);
    if (!dirty && !occlude) return;
    dirty = false;
    placeHandles();
    if (occlude) updateOcclusion();
    renderer.render(scene, camera);
    if (firstFrame === null && gltf) {
      firstFrame = performance.now();
      // milliseconds since navigation start: viewer started, GLB parsed, first frame, ready
      api.timings = { script_ms: t0, parse_ms: loaded, first_frame_ms: firstFrame };
      requestAnimationFrame(() => {
        api.timings.ready_ms = performance.now();
        api.ready = true;
        document.body.dataset.ready = "true";
      });
    }
  }

  let loaded = 0;
  function onLoad(result) {
    gltf = result;
    loaded = performance.now();
    scene.add(gltf.scene);
    gltf.scene.updateMatrixWorld(true);
    gltf.scene.traverse((o) => { if (o.isMesh) { if (o.isSkinnedMesh) skinnedMeshes.push(o); o.visible = false; } });
    if (!skinnedMeshes.length) fail(new Error("the file has no skinned mesh"));
    const skeleton = skinnedMeshes[0].skeleton;
    bones = skeleton.bones;
    boneInverses = skeleton.boneInverses;
    rest = bones.map((b) => [b.position.clone(), b.quaternion.clone(), b.scale.clone()]);
    const byAttr = new Map();
    const material = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.75, metalness: 0.0, side: THREE.DoubleSide });
    for (const sm of skinnedMeshes) {
      const key = sm.geometry.attributes.position;
      if (!byAttr.has(key)) { const d = makeDeformer(sm.geometry, sm); byAttr.set(key, d); deformers.push(d); }
      const d = byAttr.get(key);
      const g = new THREE.BufferGeometry();
      g.setIndex(sm.geometry.index);
      g.setAttribute("position", d.pos);
      g.setAttribute("normal", d.nrm);
      g.setAttribute("color", d.col);
      const m = new THREE.Mesh(g, material);
      m.frustumCulled = false;
      scene.add(m);
      renderMeshes.push(m);
      d.meshes.push(m);
    }
    updatePose();
    const box = new THREE.Box3();
    renderMeshes.forEach((m) => { m.geometry.computeBoundingBox(); box.union(m.geometry.boundingBox); });
    const center = box.getCenter(new THREE.Vector3());
    diag = box.getSize(new THREE.Vector3()).length() || 1;
    const front = new THREE.Vector3(...data.front).normalize();
    camera.up.set(...data.up);
    camera.position.copy(center).addScaledVector(front, 1.9 * diag);
    camera.near = diag / 100;
    camera.far = diag * 100;
    controls.target.copy(center);
    controls.update();
    controls.saveState();
    buildHandles();
    if (handles.length) {
      // look at the face: the middle of its feature points, from where it looks, and from as far
      // as the face needs: a whole character's body does not push the camera away from its head
      const mid = new THREE.Vector3();
      const spread = new THREE.Box3();
      handles.forEach((h) => { const p = handlePosition(h, tmpW); mid.add(p); spread.expandByPoint(p); });
      mid.divideScalar(handles.length);
      const reach = Math.min(diag, FACE_VIEW * spread.getSize(new THREE.Vector3()).length());
      camera.position.copy(mid).addScaledVector(front, 1.9 * reach);
      handles.forEach((h) => h.mesh.scale.setScalar(reach / diag)); // handles and occlusion sized by the face
      diag = reach;
      controls.target.copy(mid);
      controls.update();
      controls.saveState();
    }
    jointList();
    morphSliders();
    animationPlayer();
    selectJoint("all");
    $("status").remove();
    resize();
    requestAnimationFrame(frame);
  }

  // the window.facerig API (tests, users' scripts); positions are in the glTF's frame (metres, +Y up)
  Object.assign(api, {
    joints: () => data.joints.map((j) => j.name),
    selectJoint,
    featurePoints: () => {
      const r = renderer.domElement.getBoundingClientRect();
      return handles.map((h) => ({ name: h.name, x: r.left + h.screen[0], y: r.top + h.screen[1], visible: h.visible, draggable: h.draggable, confidence: h.confidence }));
    },
    vertices: (k = 0) => Array.from(deformers[k].pos.array),
    restVertices: (k = 0) => Array.from(deformers[k].restP),
    pose: () => Object.fromEntries(bones.map((b) => [b.name, { translation: b.position.toArray(), rotation: b.quaternion.toArray(), scale: b.scale.toArray() }])),
    restPose,
    resetView: () => { controls.reset(); occlusionDue = true; invalidate(); },
    morphTargets: () => morphNames.slice(),
    setMorph: (name, v) => setMorph(morphNames.indexOf(name), v),
    animations: () => (gltf ? gltf.animations.map((a) => ({ name: a.name, duration: a.duration })) : []),
    setTime: (t) => player.setTime(t),
    play: () => player.play(),
    pause: () => player.pause(),
    render: () => { invalidate(); },
  });

  $("title").textContent = data.title;
  $("subtitle").textContent = `facerig ${data.facerig_version} review`;
  reportSection();
  registrationSection();
  try {
    const buffer = decodeBase64($("facerig-glb").textContent);
    file = glbChunks(buffer);
    new GLTFLoader().parse(buffer, "", onLoad, fail);
  } catch (err) {
    fail(err);
  }
})();
