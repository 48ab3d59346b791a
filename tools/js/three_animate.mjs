// Play a GLB's first animation with three.js's AnimationMixer and report what it does.
//
//   node three_animate.mjs NODE_MODULES FILE.glb TIMES.json
//
// TIMES.json: {"times": [t0, t1, ...], "vertices": true|false}. Prints JSON: the clip's name,
// duration and track names, and for each time the morph target influences of the first
// skinned mesh by name, each bone's local position and quaternion, and (with "vertices") the
// skinned, morphed world-space vertex positions.
import { readFile } from "node:fs/promises";
import path from "node:path";
import { pathToFileURL } from "node:url";

const [nodeModules, file, timesFile] = process.argv.slice(2);
if (!nodeModules || !file || !timesFile) {
  console.error("usage: node three_animate.mjs NODE_MODULES FILE.glb TIMES.json");
  process.exit(2);
}
const nm = path.resolve(nodeModules);
const THREE = await import(pathToFileURL(path.join(nm, "three", "build", "three.module.js")).href);
const { GLTFLoader } = await import(pathToFileURL(path.join(nm, "three", "examples", "jsm", "loaders", "GLTFLoader.js")).href);

const data = await readFile(file);
const spec = JSON.parse(await readFile(timesFile, "utf8"));
const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
if (!gltf.animations.length) { console.error("the file has no animation"); process.exit(3); }

const meshes = [];
gltf.scene.traverse((o) => { if (o.isSkinnedMesh) meshes.push(o); });
const mesh = meshes[0];
const clip = gltf.animations[0];
const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce); // the end of the clip is its last sample, not its first again
action.clampWhenFinished = true;
action.play();

function skinned(m) {
  const n = m.geometry.attributes.position.count;
  const out = new Array(n);
  const v = new THREE.Vector3();
  for (let i = 0; i < n; i++) {
    m.getVertexPosition(i, v); // applies morphs and skinning (r163+)
    v.applyMatrix4(m.matrixWorld);
    out[i] = [v.x, v.y, v.z];
  }
  return out;
}

const frames = [];
for (const t of spec.times) {
  mixer.setTime(t);
  gltf.scene.updateMatrixWorld(true);
  for (const m of meshes) m.skeleton.update();
  const influences = {};
  for (const [name, i] of Object.entries(mesh.morphTargetDictionary || {})) influences[name] = mesh.morphTargetInfluences[i];
  const bones = {};
  for (const b of mesh.skeleton.bones) bones[b.name] = { position: b.position.toArray(), quaternion: b.quaternion.toArray() };
  const frame = { time: t, influences, bones };
  if (spec.vertices) frame.vertices = skinned(mesh);
  frames.push(frame);
}
process.stdout.write(JSON.stringify({
  three: THREE.REVISION,
  clip: { name: clip.name, duration: clip.duration, tracks: clip.tracks.map((k) => k.name) },
  frames,
}) + "\n");
