"""Strict JSON: the one writer for every JSON file hhtsim makes.

Browsers (``JSON.parse``) and other strict readers reject the bare ``NaN`` and ``Infinity``
that Python's ``json`` writes by default, so missing or non-finite numbers are written as
``null``. NumPy scalars and arrays, tuples, sets, paths and mappings are converted to plain
JSON types. Files are written atomically.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping
from pathlib import Path, PurePath

import numpy as np

from .atomic import atomic_write_text

__all__ = ["to_jsonable", "dumps", "write_json", "loads_strict", "read_json"]


def to_jsonable(obj):
    """``obj`` with only dict, list, str, int, float (finite), bool and None inside."""
    if obj is None or isinstance(obj, (bool, str)):
        return obj
    if isinstance(obj, (int, np.integer)) and not isinstance(obj, np.bool_):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        v = float(obj)
        return v if math.isfinite(v) else None
    if isinstance(obj, np.bool_):
        return bool(obj)
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, Mapping):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, set, frozenset)):
        items = sorted(obj, key=str) if isinstance(obj, (set, frozenset)) else obj
        return [to_jsonable(v) for v in items]
    if isinstance(obj, PurePath):
        return str(obj)
    if hasattr(obj, "to_json"):
        return to_jsonable(obj.to_json())
    if hasattr(obj, "to_dict"):
        return to_jsonable(obj.to_dict())
    raise TypeError(f"cannot write {type(obj).__name__} as JSON")


def dumps(obj, *, indent: int | None = 2) -> str:
    """Strict JSON text of ``obj`` (non-finite numbers as ``null``)."""
    return json.dumps(to_jsonable(obj), indent=indent, allow_nan=False)


def write_json(path: str | os.PathLike, obj, *, indent: int | None = 2) -> Path:
    """Write ``obj`` as strict JSON to ``path`` atomically (temporary file, then rename)."""
    return atomic_write_text(path, dumps(obj, indent=indent) + "\n")


def _reject_constant(name: str):
    raise ValueError(f"non-standard JSON constant {name}")


def loads_strict(text: str):
    """Parse JSON as a strict reader would: ``NaN``/``Infinity`` raise ValueError."""
    return json.loads(text, parse_constant=_reject_constant)


def read_json(path: str | os.PathLike):
    """Read a JSON file strictly (see :func:`loads_strict`)."""
    return loads_strict(Path(path).read_text(encoding="utf-8"))
