// Load a GLB with three.js's GLTFLoader, pose bones, and print the skinned vertices.
//
//   node three_pose.mjs NODE_MODULES FILE.glb POSE.json
//
// POSE.json: {"bones": {"<joint name>": {"translation": [x, y, z], "rotation": [x, y, z, w]}}}
// (local transforms replacing the bone's own), optionally "morphs": {"<target name>": influence}.
// Prints JSON: for each SkinnedMesh its name,
// bone count and names, rest positions and posed (skinned, world-space) positions.
import { readFile } from "node:fs/promises";
import path from "node:path";
import { pathToFileURL } from "node:url";

const [nodeModules, file, poseFile] = process.argv.slice(2);
if (!nodeModules || !file || !poseFile) {
  console.error("usage: node three_pose.mjs NODE_MODULES FILE.glb POSE.json");
  process.exit(2);
}
const nm = path.resolve(nodeModules);
const THREE = await import(pathToFileURL(path.join(nm, "three", "build", "three.module.js")).href);
const { GLTFLoader } = await import(pathToFileURL(path.join(nm, "three", "examples", "jsm", "loaders", "GLTFLoader.js")).href);

const data = await readFile(file);
const pose = JSON.parse(await readFile(poseFile, "utf8"));
const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));

const meshes = [];
gltf.scene.traverse((o) => { if (o.isSkinnedMesh) meshes.push(o); });

function skinned(mesh) {
  const n = mesh.geometry.attributes.position.count;
  const out = new Array(n);
  const v = new THREE.Vector3();
  for (let i = 0; i < n; i++) {
    mesh.getVertexPosition(i, v); // applies morphs and skinning (r163+)
    v.applyMatrix4(mesh.matrixWorld);
    out[i] = [v.x, v.y, v.z];
  }
  return out;
}

gltf.scene.updateMatrixWorld(true);
const rest = meshes.map((m) => skinned(m));
const posed = new Set();
for (const [name, t] of Object.entries(pose.bones || {})) {
  let found = false;
  for (const m of meshes) {
    for (const bone of m.skeleton.bones) {
      if (bone.name === name && !posed.has(bone)) {
        if (t.translation) bone.position.fromArray(t.translation);
        if (t.rotation) bone.quaternion.fromArray(t.rotation);
        posed.add(bone);
        found = true;
      }
    }
  }
  if (!found) { console.error(`no bone named ${name}`); process.exit(3); }
}
for (const [name, value] of Object.entries(pose.morphs || {})) {
  let found = false;
  for (const m of meshes) {
    const i = m.morphTargetDictionary ? m.morphTargetDictionary[name] : undefined;
    if (i !== undefined) { m.morphTargetInfluences[i] = value; found = true; }
  }
  if (!found) { console.error(`no morph target named ${name}`); process.exit(3); }
}
gltf.scene.updateMatrixWorld(true);
for (const m of meshes) m.skeleton.update();
const result = meshes.map((m, i) => ({
  name: m.name,
  bones: m.skeleton.bones.length,
  boneNames: m.skeleton.bones.map((b) => b.name),
  morphNames: Object.keys(m.morphTargetDictionary || {}),
  vertices: m.geometry.attributes.position.count,
  rest: rest[i],
  posed: skinned(m),
}));
process.stdout.write(JSON.stringify({ three: THREE.REVISION, meshes: result }) + "\n");
