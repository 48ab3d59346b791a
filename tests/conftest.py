"""Fixtures shared by several test modules."""

import os
from pathlib import Path

import pytest

from devkit.datasets import ict_model, ict_model_path

REPO = Path(__file__).resolve().parents[1]

# the Node packages .ci/clients.sh installs into the checkout, unless the caller chose others
_NODE_MODULES = REPO / ".tools" / "node" / "node_modules"
if "FACERIG_NODE_MODULES" not in os.environ and _NODE_MODULES.is_dir():
    os.environ["FACERIG_NODE_MODULES"] = str(_NODE_MODULES)


@pytest.fixture(scope="session")
def model():
    """The ICT Face Model arrays (skips when the model is not beside the checkout)."""
    path = ict_model_path(__file__)  # ../shared beside the checkout, or $FACERIG_SHARED
    if not path.is_file():
        pytest.skip(f"ICT Face Model not available at {path} (set FACERIG_SHARED)")
    return ict_model(path)
