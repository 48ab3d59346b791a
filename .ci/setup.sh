#!/usr/bin/env bash
# Install everything the test suite needs: the package itself (non-editable, as a user
# would), its test extras, and the outside clients and data that some tests use.
set -euo pipefail
cd "$(dirname "$0")/.."
# Debian's chromium, which the review page tests drive through playwright (no browser download)
if ! command -v chromium >/dev/null 2>&1; then
  if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  else
    echo "setup: no chromium (apt-get install chromium as root): the review page tests cannot run" >&2
  fi
fi
python3 -m pip install --quiet --upgrade pip
# the versions the committed reference bytes were made with (see the file)
python3 -m pip install --quiet -c .ci/constraints.txt ".[test]"
# always the wheel of this very tree, even when the same version is installed already
python3 -m pip install --quiet --no-deps --force-reinstall .
for extra in .ci/anny.sh .ci/clients.sh; do
  if [ -f "$extra" ]; then bash "$extra"; fi
done
