"""Fixtures shared by several test modules."""

import pytest

from pipeline.datasets import ict_model, ict_model_path


@pytest.fixture(scope="session")
def model():
    """The ICT Face Model arrays (skips when the model is not beside the checkout)."""
    path = ict_model_path(__file__)  # ../shared beside the checkout, or $FACERIG_SHARED
    if not path.is_file():
        pytest.skip(f"ICT Face Model not available at {path} (set FACERIG_SHARED)")
    return ict_model(path)
