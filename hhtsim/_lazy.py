"""Names that load on first use (PEP 562), shared by the packages that export them lazily
(imports nothing from hhtsim), so ``import hhtsim`` and the command line start fast."""

from __future__ import annotations

import importlib
from collections.abc import Mapping

__all__ = ["lazy_exports"]


def lazy_exports(package: str, where: Mapping[str, str], namespace: dict, submodules=()):
    """``__getattr__`` and ``__dir__`` for a package whose names live in submodules.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    where : mapping name -> module
        Each exported name and the module it lives in (absolute, or relative to ``package``
        when it starts with a dot).
    namespace : dict
        The package's ``globals()``: a loaded name is cached there.
    submodules : iterable of str
        Subpackages that load on attribute access (``hhtsim.physics``).
    """
    submodules = tuple(submodules)

    def __getattr__(name: str):
        if name in submodules:
            value = importlib.import_module(f"{package}.{name}")
        elif name in where:
            value = getattr(importlib.import_module(where[name], package), name)
        else:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        namespace[name] = value
        return value

    def __dir__():
        return sorted(set(namespace) | set(where) | set(submodules))

    return __getattr__, __dir__
