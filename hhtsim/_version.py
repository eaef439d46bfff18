"""The package version, and a digest of the code behind cached results (a leaf module, so every
layer may read it)."""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path

__version__ = "0.3.1"

_PACKAGE = Path(__file__).resolve().parent


@functools.lru_cache(maxsize=None)
def source_digest(*subpackages: str) -> str:
    """sha256 (16 hex digits) of the source files of hhtsim's ``subpackages`` (e.g. "hht").

    Cache keys carry it beside ``__version__``, so a cached result is recomputed when the code
    that made it changes, also between releases (an editable install, a development checkout).
    """
    h = hashlib.sha256()
    for name in sorted(subpackages):
        for path in sorted((_PACKAGE / name).rglob("*.py")):
            h.update(path.relative_to(_PACKAGE).as_posix().encode())
            h.update(path.read_bytes())
    return h.hexdigest()[:16]
