"""Built-in descriptors plugin: the paper's preprocessing filters."""

from pipeline.descriptors import BUILTIN_DESCRIPTORS
from pipeline.hookspecs import hookimpl


@hookimpl
def facerig_descriptors():
    return dict(BUILTIN_DESCRIPTORS)
