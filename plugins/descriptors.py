"""Built-in descriptors plugin: the paper's preprocessing filters (:mod:`facerig.method.descriptors`)."""

from facerig.hookspecs import Descriptor, hookimpl
from facerig.method.descriptors import BUILTIN_DESCRIPTORS


@hookimpl
def facerig_descriptors() -> dict[str, Descriptor]:
    return dict(BUILTIN_DESCRIPTORS)
