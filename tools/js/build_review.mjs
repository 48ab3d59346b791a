// Build the three.js bundle of facerig's review page: one minified script with three's core,
// OrbitControls and GLTFLoader, exposed as the global `FacerigThree`, and three's licence beside it.
//
//   node tools/js/build_review.mjs [NODE_MODULES] [OUT_DIR]
//
// NODE_MODULES defaults to $FACERIG_NODE_MODULES, else .tools/node/node_modules of the checkout
// (bash .ci/clients.sh installs the versions pinned by tools/js/package-lock.json there); OUT_DIR
// defaults to pipeline/outputs/review, where the bundle ships as package data. The output depends
// only on the pinned versions: rebuilding gives identical bytes (tests/test_review.py checks it).
import { readFile, writeFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, "..", "..");
const nm = path.resolve(process.argv[2] || process.env.FACERIG_NODE_MODULES || path.join(repo, ".tools", "node", "node_modules"));
const outDir = path.resolve(process.argv[3] || path.join(repo, "pipeline", "outputs", "review"));

const version = async (name) => JSON.parse(await readFile(path.join(nm, name, "package.json"), "utf8")).version;
const esbuild = await import(pathToFileURL(path.join(nm, "esbuild", "lib", "main.js")).href);
const three = await version("three");

const entry = `
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
export { THREE, OrbitControls, GLTFLoader };
`;
const result = await esbuild.build({
  stdin: { contents: entry, resolveDir: nm, sourcefile: "facerig-review-entry.js" },
  nodePaths: [nm],
  bundle: true,
  minify: true,
  format: "iife",
  globalName: "FacerigThree",
  target: "es2020",
  legalComments: "none",
  charset: "utf8",
  write: false,
  logLevel: "error",
  banner: {
    js:
      `/* three.js ${three} (npm "three", MIT licence: see three.LICENSE beside this file) with OrbitControls and ` +
      `GLTFLoader, bundled for facerig's review page by tools/js/build_review.mjs with esbuild ${esbuild.version} */`,
  },
});
const bundle = path.join(outDir, "three.bundle.js");
await writeFile(bundle, result.outputFiles[0].text);
await writeFile(path.join(outDir, "three.LICENSE"), await readFile(path.join(nm, "three", "LICENSE"), "utf8"));
console.log(`wrote ${path.relative(process.cwd(), bundle)} (${result.outputFiles[0].contents.length} bytes, three ${three}, esbuild ${esbuild.version})`);
