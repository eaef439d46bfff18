"""The architecture: a module imports only from layers below its own (DESIGN.md section 1)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "hhtsim"
LAYER = {  # lowest first; equal numbers may import each other
    "errors": 0, "_arrays": 0, "_validate": 0, "_limits": 0, "_headless": 0, "_version": 0, "_progress": 0, "_lazy": 0,
    "motion": 1, "io": 2, "hht": 3, "beats": 4, "edit": 4, "physics": 5, "render": 6,
    "analysis": 7, "batch": 8, "cli": 9, "__main__": 9, "__init__": 10,
}
MODULES = sorted(p for p in PKG.rglob("*.py"))


def _layer_of(parts: list[str]) -> str:
    return parts[0] if parts else "__init__"


def _hhtsim_imports(path: Path):
    """(target, imported names, line) of every hhtsim import in a module, at any depth of its
    code; ``target`` is the dotted module path after ``hhtsim`` (relative imports resolved
    against the module's package), as a list."""
    rel = path.relative_to(PKG).with_suffix("").parts
    package = list(rel[:-1])
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            names = [a.name for a in node.names]
            if node.level:  # relative: resolve against this module's package
                base = package[: len(package) - (node.level - 1)] if node.level > 1 else package
                yield base + (node.module.split(".") if node.module else []), names, node.lineno
            elif node.module and node.module.split(".")[0] == "hhtsim":
                yield node.module.split(".")[1:], names, node.lineno
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "hhtsim":
                    yield a.name.split(".")[1:], [], node.lineno


def _imports(path: Path) -> list[tuple[str, int]]:
    """(top-level hhtsim subpackage, line) of every hhtsim import in a module."""
    # "from . import x" in the top package imports the subpackage x
    return [(_layer_of(target or names[:1]), line) for target, names, line in _hhtsim_imports(path)]


@pytest.mark.parametrize("path", MODULES, ids=[p.relative_to(PKG).as_posix() for p in MODULES])
def test_imports_go_down_the_layers(path):
    rel = path.relative_to(PKG).with_suffix("").parts
    own = rel[0] if len(rel) > 1 else rel[0]
    for target, line in _imports(path):
        assert target in LAYER, f"{path.name}:{line} imports unknown layer {target}"
        assert LAYER[target] <= LAYER[own], f"{path.relative_to(PKG)}:{line} ({own}) imports {target}"


@pytest.mark.parametrize("path", sorted((PKG / "hht").glob("*.py")), ids=lambda p: p.name)
def test_hht_knows_nothing_of_skeletons(path):
    for target, line in _imports(path):
        assert target != "motion", f"hht/{path.name}:{line} imports hhtsim.motion"


def test_only_the_cli_reads_argv_or_exits():
    for path in MODULES:
        if path.relative_to(PKG).parts[0] in ("cli", "__main__.py"):
            continue
        text = path.read_text()
        assert "sys.argv" not in text and "sys.exit" not in text and "exit(" not in text.replace("_exit(", ""), path


def test_import_hhtsim_is_light():
    """The top-level names load on first use: importing hhtsim pulls in no heavy library."""
    import subprocess
    import sys

    code = ("import sys, hhtsim; heavy = [m for m in ('scipy.signal', 'numba', 'librosa', "
            "'matplotlib', 'mujoco') if m in sys.modules]; print(heavy); "
            "assert hhtsim.read_bvh.__module__ == 'hhtsim.io.bvh'; assert 'read_bvh' in dir(hhtsim)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_every_top_level_name_resolves():
    import hhtsim

    for name in hhtsim.__all__:
        assert getattr(hhtsim, name) is not None, name
    for pkg in ("physics", "render"):
        mod = getattr(hhtsim, pkg)
        for name in mod.__all__:
            assert getattr(mod, name) is not None, f"hhtsim.{pkg}.{name}"
    with pytest.raises(AttributeError, match="has no attribute 'nope'"):
        hhtsim.nope  # noqa: B018


def test_the_command_line_starts_light():
    """Building the parser of every command loads no heavy library (`hhtsim --version` in
    about 0.15 s): each command imports its work when it runs."""
    import subprocess
    import sys

    code = ("import sys, hhtsim.cli; hhtsim.cli.build_parser(); heavy = [m for m in ('scipy', "
            "'numba', 'librosa', 'matplotlib', 'mujoco', 'dask', 'distributed', 'pyrender', "
            "'trimesh') if m in sys.modules]; print(heavy)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def _module_name(path: Path) -> str:
    rel = path.relative_to(PKG.parent).with_suffix("").parts
    return ".".join(rel[:-1] if rel[-1] == "__init__" else rel)


def _module_imports(path: Path, modules: dict) -> set[str]:
    """hhtsim modules (not packages) a module imports, at any depth of its code (an import
    inside a function is an edge too: it runs whenever the function does)."""
    name = _module_name(path)
    out = set()
    for target, names, _ in _hhtsim_imports(path):
        target = ".".join(["hhtsim", *target])
        found = [f"{target}.{n}" for n in names if f"{target}.{n}" in modules]
        out.update(found or ([target] if target in modules else []))
    # a package's __init__ only re-exports: importing through it is not a dependency on it
    return {m for m in out if m != name and modules[m].name != "__init__.py"}


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iterative)."""
    index, low, on, stack, out, counter = {}, {}, set(), [], [], [0]
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = counter[0]
                    counter[0] += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))
    return out


def test_no_import_circle():
    """No two modules import each other, directly or through others (issue 21: mjcf <-> replay
    and metrics <-> published were such circles)."""
    modules = {_module_name(p): p for p in MODULES}
    graph = {name: _module_imports(path, modules) for name, path in modules.items()}
    assert _cycles(graph) == []
    # the check itself finds a circle
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


#: Every module is held to one job (issue 21); a module past this many lines holds several:
#: split it along its jobs.
MAX_MODULE_LINES = 600
SPLIT_MODULES = MODULES


@pytest.mark.parametrize("path", SPLIT_MODULES, ids=[p.relative_to(PKG).as_posix() for p in SPLIT_MODULES])
def test_no_module_holds_several_jobs(path):
    n = len(path.read_text().splitlines())
    assert n <= MAX_MODULE_LINES, f"{path.relative_to(PKG)} has {n} lines (at most {MAX_MODULE_LINES}): split it"


@pytest.mark.parametrize("path", SPLIT_MODULES, ids=[p.relative_to(PKG).as_posix() for p in SPLIT_MODULES])
def test_every_module_says_what_it_holds(path):
    assert ast.get_docstring(ast.parse(path.read_text())), f"{path.relative_to(PKG)} has no module docstring"
