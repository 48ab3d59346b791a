"""The project's own exception types.

Every error that a user can fix (a bad file, a missing reference, an option out of range) is an
:class:`InputError` whose message names the file and the problem on one line; the CLI prints it
and exits with code 2, as for a :class:`PluginError` (a third-party plugin's function failed).
Anything else is a bug and exits with code 1.
"""

from __future__ import annotations

import os


class FacerigError(Exception):
    """Base class of every error raised on purpose by facerig: the message names the file (when
    there is one) and the problem, on one line.

    Parameters
    ----------
    problem : str
        What is wrong, in a few words.
    path : str or os.PathLike, optional
        The file or directory the problem is about.
    """

    def __init__(self, problem: str, path: str | os.PathLike | None = None):
        self.problem = " ".join(str(problem).split())  # always one line
        self.path = None if path is None else os.fspath(path)
        super().__init__(f"{self.path}: {self.problem}" if self.path else self.problem)


class InputError(FacerigError):
    """Bad input: the message names the file (when there is one) and the problem (parameters as
    for :class:`FacerigError`)."""


class PluginError(FacerigError):
    """A third-party plugin's function failed or returned what it should not: the message names
    the plugin and, when there is one, the file; the CLI prints it and exits with code 2.

    Not an :class:`InputError`: the method takes an input error met while registering one view
    for a view that sees nothing, and would hide a broken plugin behind "no face found".

    Parameters
    ----------
    problem : str
        What went wrong, naming the plugin.
    path : str or os.PathLike, optional
        The file being written or read.
    """
