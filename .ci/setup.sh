#!/usr/bin/env bash
# Install everything the test suite needs: the package itself (non-editable, as a user
# would), its test extras, and the outside clients and data that some tests use.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m pip install --quiet --upgrade pip
python3 -m pip install --quiet ".[test]"
# always the wheel of this very tree, even when the same version is installed already
python3 -m pip install --quiet --no-deps --force-reinstall .
for extra in .ci/anny.sh .ci/clients.sh; do
  if [ -f "$extra" ]; then bash "$extra"; fi
done
