"""Built-in descriptors plugin: the paper's preprocessing filters."""

from facerig.hookspecs import hookimpl
from facerig.method.descriptors import BUILTIN_DESCRIPTORS


@hookimpl
def facerig_descriptors():
    return dict(BUILTIN_DESCRIPTORS)
