"""Review pages: a rig in the browser.

:func:`write_review` writes one self-contained HTML page per rig (``facerig review``,
``facerig rig --review``): the rigged face in a WebGL viewer (three.js bundled in, no network),
its feature points as labelled handles that pose the rig when dragged, each joint's weights as
a heat map, sliders for its blendshapes, a player for its animations, the report as tables and
the registration's depth images and watershed segmentations. :func:`write_batch_index` writes
the sortable index of a batch, linking to each asset's page.
"""

from facerig.outputs.review.batch import review_page_name, write_batch_index
from facerig.outputs.review.page import (
    RigFile,
    check_page_path,
    read_report,
    read_rig_file,
    result_glb,
    review_page,
    write_review,
)

__all__ = [
    "RigFile",
    "check_page_path",
    "read_report",
    "read_rig_file",
    "result_glb",
    "review_page",
    "review_page_name",
    "write_batch_index",
    "write_review",
]
