"""What every ``facerig`` command shares: the parser class (global options, help layout, axis
values), argument types and the summary printer."""

from __future__ import annotations

import argparse
import re
import sys

#: Options whose value is an axis: ``--facing -z`` is read as ``--facing=-z``.
AXIS_OPTIONS = ("--facing", "--up")
_AXIS = re.compile(r"[+-][xyz]", re.IGNORECASE)
AXIS_HELP = "+x, -x, +y, -y, +z or -z (a negative axis may follow as its own word: --facing -z)"


def join_axis_values(argv: list[str]) -> list[str]:
    """``argv`` with every ``--facing -z`` / ``--up -y`` written ``--facing=-z``.

    argparse takes a word that starts with ``-`` for an option, so ``--facing -z`` would fail
    with "expected one argument". Only a value of the form ``[+-][xyz]`` right after one of
    :data:`AXIS_OPTIONS` is joined; nothing after ``--`` changes.
    """
    out: list[str] = []
    i = 0
    while i < len(argv):
        word = argv[i]
        if word == "--":
            return out + argv[i:]
        if word in AXIS_OPTIONS and i + 1 < len(argv) and _AXIS.fullmatch(argv[i + 1]):
            out.append(f"{word}={argv[i + 1]}")
            i += 2
        else:
            out.append(word)
            i += 1
    return out


def positive_int(text: str) -> int:
    """argparse type: a whole number of at least 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, not {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value


def unit_float(text: str) -> float:
    """argparse type: a number from 0 to 1."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number from 0 to 1, not {text!r}") from None
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"must be from 0 to 1, not {text}")
    return value


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """argparse's help, with "(default: ...)" after every option that has a default value
    (flags, and options whose default is "not given", have none to show)."""

    def _get_help_string(self, action):
        if action.nargs == 0 or action.default is None:
            return action.help
        return super()._get_help_string(action)


class CommandParser(argparse.ArgumentParser):
    """The parser of ``facerig`` and of each of its commands.

    It shows defaults in ``--help``, reads ``--facing -z`` (:func:`join_axis_values`) and takes
    the global options ``--debug``, ``-q``, ``-v`` before or after the command: the top-level
    parser (``top=True``) gives them their defaults, a command's parser sets them only when
    given (so after the command they override what came before it). The parsers that
    ``add_subparsers`` makes are ``CommandParser``\\ s too.
    """

    def __init__(self, *args, top: bool = False, **kwargs):
        kwargs.setdefault("formatter_class", HelpFormatter)
        if not top:
            kwargs.setdefault("epilog", "Global options (see `facerig --help`): --debug, -q/--quiet, -v/--verbose.")
        super().__init__(*args, **kwargs)
        if top:
            _add_global_options(self)
        else:
            _accept_global_options(self)

    def parse_known_args(self, args=None, namespace=None):
        args = join_axis_values(sys.argv[1:] if args is None else list(args))
        return super().parse_known_args(args, namespace)

    def error(self, message: str):
        """Exit 2 with one line, as every other bad input does (argparse's own prints the usage
        first, a dozen lines for ``facerig rig``); the line says where the usage is."""
        self.exit(2, f"{self.prog}: error: {message} (`{self.prog} --help` lists the options)\n")


def _add_global_options(parser: argparse.ArgumentParser) -> None:
    """``--debug``, ``-q``, ``-v`` with their defaults and help (the top-level parser)."""
    g = parser.add_argument_group("global options")
    g.add_argument("--debug", action="store_true", help="on an error, print the full traceback")
    loudness = g.add_mutually_exclusive_group()
    loudness.add_argument(
        "-q",
        "--quiet",
        action="store_true",
        help="no summary, no warnings: only errors (and a listing or report asked for)",
    )
    loudness.add_argument(
        "-v",
        "--verbose",
        action="count",
        default=0,
        help="also print on stderr what is being done (-v), and details for debugging (-vv)",
    )


def _accept_global_options(parser: argparse.ArgumentParser) -> None:
    """The same options on a command's parser: unset unless given, and not in its help."""
    hidden = dict(default=argparse.SUPPRESS, help=argparse.SUPPRESS)
    parser.add_argument("--debug", action="store_true", **hidden)
    parser.add_argument("-q", "--quiet", action="store_true", **hidden)
    parser.add_argument("-v", "--verbose", action="count", **hidden)


def say(args: argparse.Namespace, *lines: str) -> None:
    """Print a command's summary on stdout, unless ``--quiet`` (a parser without the global
    options counts as not quiet)."""
    if not getattr(args, "quiet", False):
        for line in lines:
            print(line)
