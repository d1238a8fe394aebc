"""The ``magloc`` command: a table of sub-commands and one error boundary.

Each sub-command lives in its own module ``magloc.cli.<name>`` that provides
``add_arguments(parser)`` and ``run(args) -> int``; its docstring's first line is the help text. A
command that is another's variant shares its module (``module:name``: ``add_<name>_arguments``,
``run_<name>`` and ``<NAME>_DOC`` there): `magloc view` is `replay --view` or `run --view`.
Data goes to stdout, logs and progress to stderr.
"""

from __future__ import annotations

import argparse
import importlib
import re
import shlex
import sys

from magloc import __version__
from magloc.errors import MaglocError

__all__ = ["Parser", "build_parser", "main"]

_PROG = "magloc"

# name -> module; the module is imported only when its command runs (or for --help).
_COMMANDS = {
    "import": "magloc.cli.importer",
    "decode": "magloc.cli.decode",
    "solve": "magloc.cli.solve",
    "crlb": "magloc.cli.crlb",
    "calibrate": "magloc.cli.calibrate",
    "simulate": "magloc.cli.simulate",
    "study": "magloc.cli.study",
    "vboard": "magloc.cli.vboard",
    "flash": "magloc.cli.flash",
    "run": "magloc.cli.run",
    "record": "magloc.cli.record",
    "replay": "magloc.cli.replay",
    "demo": "magloc.cli.demo",
    "view": "magloc.cli.replay:view",
}


# One number (-45, -.5, -1e-3) or a comma-separated list of them (-60,60,-80,80,10,100).
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_NEGATIVE_VALUES = re.compile(rf"^-(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?:,\s*{_NUMBER})*$")


class Parser(argparse.ArgumentParser):
    """An ArgumentParser that takes ``--at -45,-60,0`` as written.

    argparse treats an argument starting with ``-`` as an option unless it looks like a negative
    number, and its test knows only single numbers: ``--workspace -60,60,...`` stopped with "expected
    one argument". No magloc option is spelled like a number, so a negative number or a list of
    numbers is always a value. Sub-parsers are made of this class too (argparse uses the parent's).
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = _NEGATIVE_VALUES


def _load(name: str):
    """(docstring, add_arguments, run) of command ``name``, or None where its module is not installed."""
    module, _, variant = _COMMANDS[name].partition(":")
    try:
        mod = importlib.import_module(module)
    except ModuleNotFoundError as exc:
        if exc.name == module:
            return None
        raise
    if variant:
        return (
            getattr(mod, f"{variant.upper()}_DOC"),
            getattr(mod, f"add_{variant}_arguments"),
            getattr(mod, f"run_{variant}"),
        )
    return mod.__doc__, mod.add_arguments, mod.run


class _Version(argparse.Action):
    """``--version``: the version and the one-frame fit kernel in use, looked up only when asked (the
    lookup imports numpy, which ``magloc --help`` does not need)."""

    def __call__(self, parser, namespace, values, option_string=None):
        from magloc.localize.fit.lm_frame import kernel_status

        print(f"{_PROG} {__version__}\nfit kernel: {kernel_status()}")
        parser.exit()


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog=_PROG,
        description=(
            "Track a small permanent magnet with an MLX90393 sensor array. "
            "Units at this edge: positions in mm, fields in µT, angles in degrees."
        ),
    )
    parser.add_argument(
        "--version", action=_Version, nargs=0, help="show the version and the fit kernel in use (compiled or numpy)"
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in _COMMANDS:
        command = _load(name)
        if command is None:
            continue
        doc, add_arguments, run = command
        doc = (doc or "").strip()
        summary = doc.splitlines()[0] if doc else name
        p = sub.add_parser(
            name,
            help=summary,
            description=doc,
            formatter_class=argparse.RawDescriptionHelpFormatter,
        )
        add_arguments(p)
        p.set_defaults(_run=run)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parser.parse_args(argv)
    args.command_line = shlex.join([_PROG, *argv])  # as typed, for reports that say how they were made
    if getattr(args, "_run", None) is None:
        parser.print_help(sys.stderr)
        return 2
    try:
        return int(args._run(args) or 0)
    except MaglocError as exc:
        print(f"{_PROG}: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{_PROG}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # stdout closed early (e.g. `magloc decode x | head`): not an error for the user.
        sys.stdout = None  # type: ignore[assignment]  # no flush of the closed pipe at exit
        return 0


if __name__ == "__main__":
    sys.exit(main())
