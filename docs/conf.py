"""Sphinx configuration of the hhtsim documentation (``make docs``: docs/_build/html).

The API reference is generated from the numpydoc docstrings (autosummary, recursive), the
command-line reference from the argument parser itself (``_ext/hhtsim_cli.py``), and the
example gallery by running the scripts of ``docs/examples/`` on built-in data (sphinx-gallery).
Warnings are errors (``-W`` in the Makefile).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).parent / "_ext"))
os.environ.setdefault("HHTSIM_PROGRESS", "off")  # no progress lines in the gallery's output
os.environ.setdefault("MPLBACKEND", "Agg")

import hhtsim  # noqa: E402

project = "hhtsim"
author = "the hhtsim developers"
copyright = "2026, the hhtsim developers"
release = version = hhtsim.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "myst_parser",
    "sphinx_gallery.gen_gallery",
    "hhtsim_cli",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "generated", "Thumbs.db", ".DS_Store", "**/*.py", "**/*.md5", "**/*.zip",
                    "auto_examples/*.ipynb"]
templates_path = ["_templates"]
root_doc = "index"

# API: one page per module, from the docstrings
autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "undoc-members": True, "member-order": "bysource"}
autodoc_typehints = "none"          # numpydoc's Parameters sections say the types
autodoc_mock_imports: list[str] = []
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_validation_checks: set[str] = set()
numpydoc_xref_param_type = False

myst_heading_anchors = 3

sphinx_gallery_conf = {
    "examples_dirs": str(Path(__file__).parent / "examples"),
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "download_all_examples": False,
    "remove_config_comments": True,
    "matplotlib_animations": False,
    "image_scrapers": ("matplotlib",),
    "abort_on_example_error": True,
    "within_subsection_order": "FileNameSortKey",
}

html_theme = "alabaster"
html_title = f"hhtsim {release}"
html_static_path: list[str] = []
html_theme_options = {
    "description": "Physics-validated dance motion synthesis with the Hilbert-Huang transform",
    "fixed_sidebar": True,
    "page_width": "1240px",
    "body_max_width": "none",
}
suppress_warnings = ["config.cache"]


def _write_top_level_table() -> None:
    """docs/_toplevel.inc: the ``hhtsim`` top-level names, each linked where it is documented
    (its layer's module), from the package's own lazy-export table."""
    lines = [".. autosummary::", ""]
    for name in sorted(hhtsim._WHERE, key=str.lower):
        lines.append(f"   ~{hhtsim._WHERE[name]}.{name}")
    lines += ["", "Errors (:mod:`hhtsim.errors`): " + ", ".join(
        f":class:`~hhtsim.errors.{n}`" for n in ("HHTSimError", "ParameterError", "BVHError",
                                                  "ScenarioError", "ConvergenceError")), ""]
    (Path(__file__).parent / "_toplevel.inc").write_text("\n".join(lines))


_write_top_level_table()


def _write_api_pages() -> None:
    """docs/api/: one page per package (its docstring and its modules) and per module
    (automodule, which imports the module by its name: autosummary's recursion resolves
    ``hhtsim.beats.segment`` through the package, where the name is the function, and lost the
    modules whose names are also functions of their package). Private modules are left out."""
    import importlib
    import pkgutil

    out = Path(__file__).parent / "api"
    out.mkdir(exist_ok=True)
    pages = []
    for pkg in ("errors", "motion", "io", "hht", "beats", "edit", "physics", "render", "analysis", "batch"):
        name = f"hhtsim.{pkg}"
        module = importlib.import_module(name)
        head = f"{name}\n{'=' * len(name)}\n\n.. automodule:: {name}\n"
        pages.append(name)
        if not hasattr(module, "__path__"):
            (out / f"{name}.rst").write_text(head)
            continue
        subs = sorted(i.name for i in pkgutil.iter_modules(module.__path__) if not i.name.startswith("_"))
        for sub in subs:
            full = f"{name}.{sub}"
            (out / f"{full}.rst").write_text(f"{full}\n{'=' * len(full)}\n\n.. automodule:: {full}\n")
        toc = "".join(f"   {name}.{sub}\n" for sub in subs)
        (out / f"{name}.rst").write_text(head + "   :no-members:\n\n.. toctree::\n   :maxdepth: 1\n\n" + toc)
    (Path(__file__).parent / "_packages.inc").write_text(
        ".. toctree::\n   :maxdepth: 1\n\n" + "".join(f"   api/{p}\n" for p in pages))


_write_api_pages()


def _check_coverage(app, exception) -> None:
    """Warn (an error under ``-W``) for a public name no page documents, and for a gallery
    example whose figure is not in the built pages (issue 21's acceptance, checked every build)."""
    if exception is not None or app.builder.name != "html":
        return
    import importlib
    import pkgutil

    from sphinx.util import logging

    log = logging.getLogger("hhtsim.docs")
    documented = set(app.env.get_domain("py").objects)
    for info in pkgutil.walk_packages(hhtsim.__path__, "hhtsim."):
        if ".cli" in info.name or info.name.endswith("__main__") or any(
                part.startswith("_") for part in info.name.split(".")):
            continue
        module = importlib.import_module(info.name)
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name, None)
            if getattr(obj, "__module__", None) != info.name or not callable(obj):
                continue  # re-exported (documented where it is defined) or data
            if f"{info.name}.{name}" not in documented:
                log.warning(f"{info.name}.{name} is public but no page documents it")
    images = Path(app.outdir) / "_images"
    for script in sorted((Path(__file__).parent / "examples").glob("plot_*.py")):
        if not list(images.glob(f"sphx_glr_{script.stem}_0*.png")):
            log.warning(f"the gallery example {script.name} has no figure in the built pages")


def setup(app):
    app.connect("build-finished", _check_coverage)
