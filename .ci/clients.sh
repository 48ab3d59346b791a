#!/usr/bin/env bash
# Install the external clients the exporter tests run, into folders git ignores:
#   .tools/node/node_modules   gltf-validator + three, esbuild to build the review page's bundle
#                              (pinned by tools/js/package-lock.json)
#   .tools/bpy-venv            Blender as a Python module (bpy 5.0.x, for Python 3.11)
# Both are reused when already present and current. Run from anywhere; idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

# -- npm packages ---------------------------------------------------------------------------
NODE_DIR="$ROOT/.tools/node"
mkdir -p "$NODE_DIR"
if ! cmp -s tools/js/package-lock.json "$NODE_DIR/package-lock.json" \
   || [ ! -d "$NODE_DIR/node_modules/gltf-validator" ] || [ ! -d "$NODE_DIR/node_modules/three" ] \
   || [ ! -d "$NODE_DIR/node_modules/esbuild" ]; then
  cp tools/js/package.json tools/js/package-lock.json "$NODE_DIR/"
  (cd "$NODE_DIR" && npm ci --no-audit --no-fund --loglevel=error)
fi
echo "clients: npm packages in $NODE_DIR/node_modules ($(ls "$NODE_DIR/node_modules" | tr '\n' ' '))"

# -- bpy in its own virtual environment (it pins its own numpy) -----------------------------
BPY_VENV="$ROOT/.tools/bpy-venv"
BPY_SPEC="${FACERIG_BPY_SPEC:-bpy==5.0.*}"
PY="${PYTHON:-python3}"
if ! "$BPY_VENV/bin/python" -c "import bpy" >/dev/null 2>&1; then
  rm -rf "$BPY_VENV"
  "$PY" -m venv "$BPY_VENV"
  "$BPY_VENV/bin/python" -m pip install --quiet --upgrade pip
  "$BPY_VENV/bin/python" -m pip install --quiet "$BPY_SPEC"
fi
echo "clients: bpy $("$BPY_VENV/bin/python" -c 'import bpy; print(bpy.app.version_string)' 2>/dev/null | tail -1) in $BPY_VENV"
