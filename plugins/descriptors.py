"""Built-in descriptors plugin: the paper's preprocessing filters."""

from facerig.method.descriptors import BUILTIN_DESCRIPTORS
from facerig.hookspecs import hookimpl


@hookimpl
def facerig_descriptors():
    return dict(BUILTIN_DESCRIPTORS)
