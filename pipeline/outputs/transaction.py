"""All-or-nothing output for the ingest hook: :class:`StagedOutputs` is
:class:`facerig.io.atomic.Transaction` (one implementation), under the name the ingest and batch
code and their users know.

>>> with StagedOutputs() as stage:                      # doctest: +SKIP
...     export_rig(result, stage.path("out/head.glb"))
...     atomic_write_text(stage.path("out/head.report.json"), text)
...     stage.commit()                                   # every file renamed into place
"""

from __future__ import annotations

from facerig.io.atomic import STAGING_PREFIX, Transaction, remove_stale_staging

StagedOutputs = Transaction

__all__ = ["STAGING_PREFIX", "StagedOutputs", "Transaction", "remove_stale_staging"]
