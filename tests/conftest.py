"""Fixtures shared by several test modules."""

import os
from pathlib import Path

import pytest

from devkit.clients import ict_model_file
from devkit.datasets import ict_model

REPO = Path(__file__).resolve().parents[1]

# the Node packages .ci/clients.sh installs into the checkout, unless the caller chose others
_NODE_MODULES = REPO / ".tools" / "node" / "node_modules"
if "FACERIG_NODE_MODULES" not in os.environ and _NODE_MODULES.is_dir():
    os.environ["FACERIG_NODE_MODULES"] = str(_NODE_MODULES)


@pytest.fixture(scope="session")
def model():
    """The ICT Face Model arrays (../shared beside the checkout, or $FACERIG_SHARED)."""
    return ict_model(ict_model_file())
