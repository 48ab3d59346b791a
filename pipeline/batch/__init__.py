"""Batch rigging that resumes: ``facerig batch`` as a library.

- :mod:`facerig.batch.sources`: SRC files, folders and manifests as a list of assets;
- :mod:`facerig.io.hashing` (with :func:`facerig.ingest.asset_record`): the content hash of an
  asset's inputs, and the stamp written beside its outputs, that let a rerun skip what did not
  change;
- :mod:`facerig.batch.schedulers`: where the assets are rigged (this process, local processes,
  a Dask cluster);
- :mod:`facerig.batch.summary`: ``summary.json`` and its table;
- :mod:`facerig.batch.runner`: :func:`run_batch`, all of it together.

>>> from facerig.batch import run_batch                                  # doctest: +SKIP
>>> summary = run_batch(["scans/"], "rigged/", formats="glb", workers=2)  # doctest: +SKIP
>>> summary["counts"]                                                    # doctest: +SKIP
{'total': 20, 'ok': 19, 'skipped': 0, 'failed': 1}
"""

from __future__ import annotations

import importlib

_EXPORTS = {
    "run_batch": "facerig.batch.runner",
    "Progress": "facerig.batch.runner",
    "Asset": "facerig.batch.sources",
    "collect_assets": "facerig.batch.sources",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'facerig.batch' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__():
    return __all__
