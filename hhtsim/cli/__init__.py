"""The ``hhtsim`` command line (also ``python -m hhtsim``).

The only package that reads argv or exits. Every error hhtsim knows about is printed as one
line on stderr with exit status 2; no traceback reaches the user. Each command lives in a
module of its own with a ``register(subparsers)`` function; this module wires them together.
"""

from __future__ import annotations

import contextlib
import importlib
import os
import sys

from .. import _progress
from .._version import __version__
from ..errors import HHTSimError
from . import _common
from ._common import Parser, UsageError, one_line_warnings

__all__ = ["main", "build_parser"]

#: Command modules, in the order ``hhtsim --help`` lists them.
COMMAND_MODULES = ("analysis", "batch", "blend", "demo", "physics", "render", "simulate")


def build_parser() -> Parser:
    p = Parser(prog="hhtsim",
               description="Dance motion analysis and synthesis with the Hilbert-Huang transform.")
    p.add_argument("--version", action="version", version=f"hhtsim {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True
    for name in COMMAND_MODULES:
        importlib.import_module(f"{__name__}.{name}").register(sub)
    return p


def main(argv=None) -> int:
    """Run the CLI; returns the exit status (0 ok, 1 a quality gate failed, 2 bad input)."""
    mark = _common.made_folders_mark()
    with _common.watch_interrupts():
        status = _main(argv)
    if status >= 2:  # an error or Ctrl-C: no empty output folder left behind
        _common.remove_made_folders(mark)
    return status


def _main(argv) -> int:
    try:
        args = build_parser().parse_args(argv)  # building it imports every command module
        _common.raise_if_interrupted()
        # a command's --quiet ends with it; warnings are one "hhtsim: warning: ..." line each
        with _progress.scoped(), one_line_warnings():
            if getattr(args, "quiet", False):
                _progress.set_enabled(False)
            return int(args.func(args) or 0)
    except UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except HHTSimError as exc:
        print(f"hhtsim: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into `head`: not an error
        sys.stderr.close()
        return 0
    except OSError as exc:
        where = f"{exc.filename}: " if getattr(exc, "filename", None) else ""
        print(f"hhtsim: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("hhtsim: interrupted", file=sys.stderr)
        return 130


def _entry() -> None:
    status = main()
    if status == 130:
        # Python ends itself by SIGINT (status -2, not 130) after a KeyboardInterrupt raised in
        # code a C extension ran while importing, even one main() caught; exit as intended
        with contextlib.suppress(OSError, ValueError):
            sys.stdout.flush()
            sys.stderr.flush()
        os._exit(130)
    sys.exit(status)
