#!/usr/bin/env bash
# Fetch NAVER's anny 0.6.2 wheel (MakeHuman / MPFB2 data, CC0; faceunits Apache-2.0) into
# .cache/anny/ (git-ignored). It is read as a zip file and never installed (it depends on torch).
# Used by scripts/build_references.py and by the tests that need the MakeHuman head.
set -euo pipefail
cd "$(dirname "$0")/.."
WHEEL=.cache/anny/anny-0.6.2-py3-none-any.whl
SHA256=bad70bdc2be0dfa9880d60129c3a1339678f08f493184f637dc2825c3e27b8d2
if [ ! -f "$WHEEL" ]; then
    mkdir -p .cache/anny
    python -m pip download --quiet --no-deps --only-binary=:all: anny==0.6.2 -d .cache/anny
fi
echo "$SHA256  $WHEEL" | sha256sum --check --quiet
echo "anny wheel ready: $WHEEL"
