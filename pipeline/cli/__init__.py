"""The ``facerig`` command line (``facerig --help``)."""

from facerig.cli.main import main

__all__ = ["main"]
