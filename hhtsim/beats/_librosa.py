"""librosa, imported with its compiled (numba) code cached in a user cache folder.

librosa compiles its beat tracker with numba. Most of its kernels ask numba to cache the
machine code beside the source (``site-packages/librosa/__pycache__``); where that folder is
not writable numba falls back to ``~/.cache/numba``, and one gufunc of the tracker
(``librosa.beat.__beat_local_score``) is never cached at all, so every process compiled it
again. hhtsim imports librosa with numba's cache folder set to a user folder it owns and with
that gufunc cached too (it is a pure function of its arguments). Measured on this machine
(``hhtsim analyze`` of a 6 s clip, cold = empty cache folder): see the README's speed notes.

The folder is ``$HHTSIM_CACHE_DIR/numba``, else ``$XDG_CACHE_HOME/hhtsim/numba``, else
``~/.cache/hhtsim/numba``. ``NUMBA_CACHE_DIR`` set by the user wins; a folder that cannot be
made leaves numba's own choice. hhtsim's own kernels are unaffected (cached beside their
source as before).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

__all__ = ["librosa_module", "numba_cache_dir"]


def numba_cache_dir() -> Path:
    """Where librosa's compiled code is cached (see the module notes)."""
    base = os.environ.get("HHTSIM_CACHE_DIR")
    if base:
        return Path(base).expanduser() / "numba"
    xdg = os.environ.get("XDG_CACHE_HOME")
    root = Path(xdg).expanduser() if xdg else Path.home() / ".cache"
    return root / "hhtsim" / "numba"


def librosa_module():
    """``import librosa`` (with ``librosa.beat`` and ``librosa.onset``), cached as above."""
    if "librosa.beat" in sys.modules or os.environ.get("NUMBA_CACHE_DIR"):
        import librosa
        import librosa.beat  # noqa: F401
        import librosa.onset  # noqa: F401

        return librosa
    import numba

    folder = numba_cache_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        usable = os.access(folder, os.W_OK | os.X_OK)
    except OSError:
        usable = False
    original_gufunc, original_dir = numba.guvectorize, numba.config.CACHE_DIR

    def caching_guvectorize(*args, **kwargs):
        if kwargs.get("cache") is False:
            kwargs["cache"] = True
        return original_gufunc(*args, **kwargs)

    if usable:
        numba.config.CACHE_DIR = str(folder)
        numba.guvectorize = caching_guvectorize
    try:
        import librosa
        import librosa.beat  # noqa: F401
        import librosa.onset  # noqa: F401
    finally:
        numba.guvectorize = original_gufunc
        numba.config.CACHE_DIR = original_dir
    return librosa
