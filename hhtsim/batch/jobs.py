"""The scenarios of a batch: files and folders given on the command line -> :class:`Job` s.

A folder contributes every ``*.toml`` below it (sorted). Names are the file stems; where stems
repeat, more of the path is used (``a/x.toml``, ``b/x.toml`` -> ``a--x``, ``b--x``), so each
scenario has its own output folder. A ``sweep.json`` written by ``hhtsim sweep`` beside the
files gives each file's parameter values, which become columns of the report.
"""

from __future__ import annotations

import hashlib
import os
import re
from collections.abc import Iterable
from pathlib import Path

from ..errors import HHTSimError
from ..io.jsonio import read_json
from .stages import Job

__all__ = ["SWEEP_MANIFEST", "find_scenarios", "make_jobs", "safe_name"]

SWEEP_MANIFEST = "sweep.json"
_UNSAFE = re.compile(r"[^A-Za-z0-9._=+,-]+")


def safe_name(text: str) -> str:
    """``text`` as a portable file name part (runs of other characters -> ``-``)."""
    s = _UNSAFE.sub("-", text).strip("-.")
    return s or "_"


def find_scenarios(paths: Iterable[str | os.PathLike], flag: str = "SCENARIO_OR_DIR") -> list[Path]:
    """Scenario files from files and folders, each once, in the given order.

    Raises
    ------
    HHTSimError
        A path that does not exist, a file that is not ``.toml``, or no scenario at all.
    """
    out: dict[Path, None] = {}
    paths = list(paths)
    for p in map(Path, paths):
        if p.is_dir():
            found = sorted(q for q in p.rglob("*.toml") if q.is_file())
            if not found:
                raise HHTSimError(f"{p}: no scenarios found (no *.toml file in this folder)")
            out.update(dict.fromkeys(q.resolve() for q in found))
        elif p.is_file():
            if p.suffix.lower() != ".toml":
                raise HHTSimError(f"{p}: not a scenario file (give .toml files or folders of them)")
            out[p.resolve()] = None
        else:
            raise HHTSimError(f"{p}: no such file or folder")
    if not out:
        raise HHTSimError(f"no scenarios found: give {flag} (.toml files or folders)")
    return list(out)


def _names(files: list[Path]) -> list[str]:
    """Shortest path suffixes (joined by ``--``) that tell the files apart."""
    depth = 1
    while True:
        names = ["--".join(f.with_suffix("").parts[-depth:]) for f in files]
        if len(set(names)) == len(names) or depth > max(len(f.parts) for f in files):
            return [safe_name(n) for n in names]
        depth += 1


def _sweep_params(folder: Path, cache: dict) -> dict:
    if folder not in cache:
        manifest = folder / SWEEP_MANIFEST
        params = {}
        if manifest.is_file():
            try:
                doc = read_json(manifest)
                params = {e["file"]: e["params"] for e in doc.get("scenarios", [])}
            except (ValueError, KeyError, TypeError, AttributeError) as exc:
                raise HHTSimError(f"{manifest}: not a sweep manifest ({exc}); remove or regenerate it") from None
        cache[folder] = params
    return cache[folder]


def make_jobs(files: list[Path], out_dir: str | os.PathLike) -> list[Job]:
    """A :class:`Job` per scenario file, outputs under ``out_dir/scenarios/<name>``."""
    root = Path(out_dir).resolve() / "scenarios"
    manifests: dict = {}
    jobs = []
    for f, name in zip(files, _names(files)):
        try:
            sha = hashlib.sha256(f.read_bytes()).hexdigest()
        except OSError as exc:
            raise HHTSimError(f"{f}: cannot read ({exc.strerror})") from None
        params = _sweep_params(f.parent, manifests).get(f.name, {})
        jobs.append(Job(name=name, path=str(f), sha256=sha, out_dir=str(root / name), params=params))
    return jobs
