"""One error hierarchy for hhtsim.

Every error raised on bad input derives from :class:`HHTSimError`; messages name the value
(file, line, parameter) and say how to fix it. The CLI turns these into one line and exit 2.
"""

from __future__ import annotations

__all__ = [
    "HHTSimError",
    "ParameterError",
    "BVHError",
    "ConvergenceError",
    "ConvergenceWarning",
    "ScenarioError",
    "DependencyError",
]


class HHTSimError(Exception):
    """Base class of every error hhtsim raises on purpose."""


class ParameterError(HHTSimError, ValueError):
    """A parameter has a value that cannot be used; the message names it and the valid range."""


class BVHError(HHTSimError, ValueError):
    """A BVH file cannot be read; carries the file and (where known) the 1-based line.

    Parameters
    ----------
    message : str
        What was found and what was expected.
    path : str or os.PathLike, optional
        The file being read or written.
    line : int, optional
        1-based line number in that file.
    """

    def __init__(self, message: str, path=None, line: int | None = None):
        self.path = None if path is None else str(path)
        self.line = line
        self.reason = message
        where = self.path or "<bvh>"
        if line is not None:
            where = f"{where}:{line}"
        super().__init__(f"{where}: {message}")


class ConvergenceError(HHTSimError, RuntimeError):
    """An iterative algorithm did not converge and the caller asked for that to be an error."""


class ConvergenceWarning(RuntimeWarning):
    """An iterative algorithm stopped at its iteration limit; the result is kept and flagged."""


class ScenarioError(HHTSimError, ValueError):
    """A blend scenario (TOML) is invalid; the message names the file and key."""


class DependencyError(HHTSimError, ImportError):
    """An optional heavy dependency is missing; the message gives the install command."""
