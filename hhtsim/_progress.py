"""Progress reporting shared by every layer (imports nothing from hhtsim).

On a terminal this is a tqdm bar. When stderr is not a terminal (CI logs, pipes, files) a
carriage-return bar would leave hundreds of fragments, so each stage prints one line when it
ends instead: ``NA-MEMD IMF 3: 41 sift in 1.2 s``. ``HHTSIM_PROGRESS=0`` (or ``--quiet`` on the
command line, which calls :func:`set_enabled`) silences both; ``HHTSIM_PROGRESS=bar`` forces
the bar and ``HHTSIM_PROGRESS=lines`` the lines.
"""

from __future__ import annotations

import os
import sys
import time
from contextlib import contextmanager

__all__ = ["progress", "set_enabled", "enabled", "note", "scoped"]

_ENABLED: bool | None = None


def set_enabled(on: bool | None) -> None:
    """Turn all progress output on or off for this process (None: back to the default)."""
    global _ENABLED
    _ENABLED = on


@contextmanager
def scoped():
    """Restore the on/off setting on exit, so a command's ``--quiet`` does not outlive it
    (the CLI's ``main`` runs every command inside this)."""
    before = _ENABLED
    try:
        yield
    finally:
        set_enabled(before)


def enabled() -> bool:
    if _ENABLED is not None:
        return _ENABLED
    return os.environ.get("HHTSIM_PROGRESS", "").lower() not in ("0", "off", "no", "false")


def _style() -> str:
    forced = os.environ.get("HHTSIM_PROGRESS", "").lower()
    if forced in ("bar", "lines"):
        return forced
    try:
        return "bar" if sys.stderr.isatty() else "lines"
    except (AttributeError, ValueError):
        return "lines"


class _Lines:
    """The non-terminal stand-in for a tqdm bar: counts quietly, one line at ``close``."""

    def __init__(self, desc: str, total, unit: str):
        self.desc, self.total, self.unit = desc, total, unit
        self.n = 0
        self.postfix = ""
        self._t0 = time.perf_counter()
        self._closed = False

    def update(self, n: int = 1) -> None:
        self.n += n

    def set_postfix_str(self, s: str, refresh: bool = True) -> None:
        self.postfix = s

    def set_description(self, desc: str, refresh: bool = True) -> None:
        self.desc = desc

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        of = f"/{self.total}" if self.total is not None else ""
        tail = f", {self.postfix}" if self.postfix else ""
        print(f"{self.desc}: {self.n}{of} {self.unit} in {time.perf_counter() - self._t0:.1f} s{tail}",
              file=sys.stderr, flush=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __iter__(self):  # pragma: no cover - only bars wrap iterables
        raise TypeError("use progress(...).update() for line-style progress")


class _Null(_Lines):
    def close(self) -> None:
        self._closed = True


def progress(desc: str, *, total: int | None = None, unit: str = "it", show: bool = True,
             leave: bool = True):
    """A progress reporter with ``update(n)``, ``set_postfix_str(s)`` and ``close()``.

    Parameters
    ----------
    desc : str
        What is being done ("NA-MEMD IMF 3", "replay aachan.bvh").
    total : int, optional
        Number of steps, when known.
    unit : str
        Name of one step ("sift", "frame", "scenario").
    show : bool
        False gives a silent reporter (the caller's own ``progress=False``).
    leave : bool
        Keep the finished bar on a terminal.
    """
    if not (show and enabled()):
        return _Null(desc, total, unit)
    if _style() == "lines":
        return _Lines(desc, total, unit)
    from tqdm.auto import tqdm

    return tqdm(desc=desc, total=total, unit=unit, leave=leave, file=sys.stderr)


def note(message: str) -> None:
    """One progress line on stderr ("drawing figures ..."), unless progress is off."""
    if enabled():
        print(message, file=sys.stderr, flush=True)
