// Validate glTF 2.0 files with the Khronos glTF-Validator and print its JSON report.
//
//   node validate.mjs NODE_MODULES FILE [FILE...]
//
// Prints one JSON array: the validator's report of each file (external .bin resources are
// read from beside the .gltf). Exit code 0 when every file could be read, 2 otherwise.
import { createRequire } from "node:module";
import { readFile } from "node:fs/promises";
import path from "node:path";

const [nodeModules, ...files] = process.argv.slice(2);
if (!nodeModules || files.length === 0) {
  console.error("usage: node validate.mjs NODE_MODULES FILE [FILE...]");
  process.exit(2);
}
const require = createRequire(path.join(path.resolve(nodeModules), "noop.js"));
const validator = require("gltf-validator");

const reports = [];
let status = 0;
for (const file of files) {
  try {
    const data = new Uint8Array(await readFile(file));
    const report = await validator.validateBytes(data, {
      uri: path.basename(file),
      maxIssues: 1000,
      externalResourceFunction: (uri) =>
        readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
    reports.push(report);
  } catch (err) {
    reports.push({ uri: file, error: String(err) });
    status = 2;
  }
}
// exitCode, not exit(): a piped stdout is written asynchronously and exit() would cut it
process.stdout.write(JSON.stringify(reports) + "\n");
process.exitCode = status;
