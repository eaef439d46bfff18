"""Ctrl-C while the command line loads: ``python -m hhtsim`` and the ``hhtsim`` script import the
package before any of the CLI's own handling runs, so an interrupt there (a cold start compiling
bytecode takes a second) would end in a traceback. ``hhtsim/__init__.py`` calls
:func:`interrupted_while_loading` from its ``except KeyboardInterrupt``."""

from __future__ import annotations

import os
import sys

__all__ = ["interrupted_while_loading"]


def interrupted_while_loading() -> None:
    """When hhtsim runs as the command line: its one line and exit status 130, as ``main()``
    ends a Ctrl-C. A program that imports hhtsim gets its KeyboardInterrupt back (returns)."""
    if sys.argv[:1] == ["-m"] or os.path.basename(sys.argv[0]) == "hhtsim":
        print("hhtsim: interrupted", file=sys.stderr)
        os._exit(130)
