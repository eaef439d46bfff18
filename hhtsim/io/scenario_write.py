"""Writing a blend scenario: a TOML-shaped dict or a :class:`Scenario` -> TOML text and file.

:func:`scenario_toml` formats the text (it reads back to the same scenario);
:func:`write_scenario` writes it atomically.
"""

from __future__ import annotations

import math
import os
import tomllib
from collections.abc import Mapping
from pathlib import Path

from ..errors import ScenarioError
from .atomic import atomic_write_text
from .scenario_parse import scenario_from_dict
from .scenario_schema import _thaw
from .scenario_specs import Scenario


def _toml_key(k: str) -> str:
    import re

    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else _toml_str(k)


def _toml_str(s: str) -> str:
    out = s.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n").replace("\t", "\\t")
    return f'"{out}"'


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ScenarioError(f"cannot write {v} in a scenario (TOML numbers must be finite here)")
        return repr(v)
    if isinstance(v, str):
        return _toml_str(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, Mapping):
        return "{" + ", ".join(f"{_toml_key(str(k))} = {_toml_value(x)}" for k, x in v.items()) + "}"
    if isinstance(v, os.PathLike):
        return _toml_str(os.fspath(v))
    if hasattr(v, "item"):  # numpy scalars
        return _toml_value(v.item())
    raise ScenarioError(f"cannot write {type(v).__name__} {v!r} in a scenario")


def scenario_toml(d: Mapping) -> str:
    """TOML text of a scenario dict (``Scenario.to_dict()`` shape); ``tomllib`` reads it back equal.

    Top-level scalars first, then one table per input (sub-tables such as ``beats`` and
    ``joint_map`` inline), ``[align]``, ``[decomposition]``, ``[[operations]]``, ``[output]``
    and ``[check]`` (nested tables of ``[check]`` as sub-tables).
    """
    d = _thaw(d)
    lines: list[str] = []
    for k, v in d.items():
        if not isinstance(v, (Mapping, list)) or (isinstance(v, list) and k != "operations"):
            lines.append(f"{_toml_key(k)} = {_toml_value(v)}")

    def table(name: str, t: Mapping) -> None:
        scalars = {k: v for k, v in t.items() if not (isinstance(v, Mapping) and name == "check")}
        lines.append("")
        lines.append(f"[{name}]")
        for k, v in scalars.items():
            lines.append(f"{_toml_key(str(k))} = {_toml_value(v)}")
        for k, v in t.items():
            if isinstance(v, Mapping) and name == "check":
                table(f"{name}.{_toml_key(str(k))}", v)

    for name, spec in d.get("inputs", {}).items():
        table(f"inputs.{_toml_key(str(name))}", spec)
    for key in ("align", "decomposition"):
        if key in d:
            table(key, d[key])
    for op in d.get("operations", []):
        lines.append("")
        lines.append("[[operations]]")
        for k, v in op.items():
            lines.append(f"{_toml_key(str(k))} = {_toml_value(v)}")
    for key in ("output", "check"):
        if key in d:
            table(key, d[key])
    return "\n".join(lines).lstrip("\n") + "\n"


def write_scenario(scenario: Scenario | Mapping, path: str | os.PathLike) -> Path:
    """Write a scenario (or its dict) as TOML atomically; the text is validated first."""
    d = scenario.to_dict() if isinstance(scenario, Scenario) else scenario
    text = scenario_toml(d)
    scenario_from_dict(tomllib.loads(text), base_dir=Path(path).parent, source=str(path))
    return atomic_write_text(path, text)
