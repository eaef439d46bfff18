"""``report.html``: one page over a batch's rows, readable from disk with no server.

Each row says why: the status with every failing metric as ``metric value > limit`` (the
metric highlighted among all of them in the row's details) or the error's stage, kind and
message. A status filter, a text filter, sorting by any column or metric, and pages of
:data:`~hhtsim.batch.report_page.PAGE_ROWS` rows are done by the page's own script
(:mod:`hhtsim.batch.report_page`) over one JSON document of all rows, so the page stays small
and quick at 10,000 rows. The thumbnail links to the full preview (the video, else the
picture), beside links to the findings plot and ``quality.json``.

Up to :data:`EMBED_MAX_ROWS` rows the thumbnails and spectra are embedded (``data:`` PNGs:
the page can be mailed alone); above, they are the files beside the page, linked relatively
(the folder can still be moved as a whole). An interrupted batch's page says so at the top.
"""

from __future__ import annotations

import base64
import html
import json
import math
import os
import time
from collections.abc import Iterable, Mapping
from pathlib import Path

from .._version import __version__
from ..io.atomic import atomic_write_text
from ..io.jsonio import to_jsonable
from .report_page import CSS, PAGE_ROWS, SCRIPT
from .results import counts, describe_error, describe_failure, stage_seconds
from .schema import metric_unit

__all__ = ["EMBED_MAX_ROWS", "IMAGE_OUTPUTS", "page_data", "render_report", "write_report"]

#: Outputs shown as pictures; other outputs become links.
IMAGE_OUTPUTS = ("thumbnail", "spectrum")
#: Above this many rows pictures are linked files, not embedded (1,000 embedded rows made 78 MB).
EMBED_MAX_ROWS = 200
_LINK_LABELS = {"video": "video", "findings": "findings plot", "result": "row JSON", "quality": "quality.json",
                "blend_bvh": "BVH", "repaired_bvh": "repaired BVH", "blend_json": "blend JSON",
                "blend_quality": "blend quality.json", "repair": "repair JSON"}


def _esc(x) -> str:
    return html.escape(str(x), quote=True)


def _number(v):
    return v if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) else None


def _href(path: str) -> str:
    return Path(path).as_posix()


def _image_src(out: Path, rel: str, embed: bool) -> str | None:
    if not embed:
        return _href(rel)
    try:
        data = (out / rel).read_bytes()
    except OSError:
        return None
    return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


def _columns(rows: list[Mapping], field: str) -> list[str]:
    return list(dict.fromkeys(k for r in rows for k in (r.get(field) or {})))


def _page_row(r: Mapping, out: Path, params: list[str], metrics: list[str], embed: bool) -> dict:
    outs = dict(r.get("outputs") or {})
    cache = r.get("cache") or {}
    timings = r.get("timings_s") or {}
    preview = outs.get("video") or outs.get("thumbnail")  # the full preview, else the picture itself
    hits = [f"{k.replace('_', ' ')} {cache[k]}" for k in ("hits", "misses", "recomputed_corrupt")
            if cache.get(k) is not None]
    return {
        "name": r["scenario"], "status": r.get("status", "error"), "penalty": _number(r.get("penalty")),
        "blend_verdict": r.get("blend_verdict"), "blend_penalty": _number(r.get("blend_penalty")),
        "repaired": r.get("repaired"),
        "failures": [[f.get("metric"), _number(f.get("value")), _number(f.get("limit")), describe_failure(f)]
                     for f in r.get("failures") or ()],
        "error": describe_error(r) or None,
        "incidents": [f"{i.get('kind')}: {i.get('message')}" for i in r.get("incidents") or ()],
        "params": [(r.get("params") or {}).get(k) for k in params],
        "m": [_number((r.get("metrics") or {}).get(k)) for k in metrics],
        "wall_s": _number(r.get("wall_s")), "stage_s": round(stage_seconds(r), 3),
        "stages": ", ".join(f"{k} {v:.2f} s" for k, v in timings.items() if _number(v) is not None),
        "worker": r.get("worker"), "cache": ", ".join(hits) or None,
        "img": {k: _image_src(out, outs[k], embed) for k in IMAGE_OUTPUTS if k in outs},
        "href": {"preview": _href(preview) if preview else None,
                 **{k: _href(outs[k]) if k in outs else None for k in ("spectrum", "findings", "quality")}},
        "links": [[_LINK_LABELS.get(k, k), _href(v)] for k, v in outs.items() if k not in IMAGE_OUTPUTS],
    }


def page_data(rows: Iterable[Mapping], *, out_dir: str | os.PathLike, embed: bool | None = None) -> dict:
    """The JSON document the page's script renders: metric names and units, parameter
    names, and per row its fields with metrics and parameters as lists in that order.
    ``embed``: pictures as ``data:`` URIs (default: up to :data:`EMBED_MAX_ROWS` rows)."""
    rows = list(rows)
    embed = len(rows) <= EMBED_MAX_ROWS if embed is None else embed
    out = Path(out_dir)
    params = _columns(rows, "params")
    metrics = [m for m in _columns(rows, "metrics") if m != "penalty"]
    return {"metrics": [[m, metric_unit(m)] for m in metrics], "params": params, "page_rows": PAGE_ROWS,
            "rows": [_page_row(r, out, params, metrics, embed) for r in rows]}


def _script_json(doc) -> str:
    """JSON safe inside ``<script>``: no ``</script>`` or ``<!--`` can close or open anything."""
    text = json.dumps(to_jsonable(doc), separators=(",", ":"), allow_nan=False, ensure_ascii=False)
    return text.replace("<", "\\u003c").replace("\u2028", "\\u2028").replace("\u2029", "\\u2029")


def render_report(rows: Iterable[Mapping], *, out_dir: str | os.PathLike, title: str = "hhtsim batch report",
                  cluster=None, generated_at: str | None = None, n_total: int | None = None,
                  interrupted: bool = False, embed: bool | None = None) -> str:
    """The HTML text of the report (see the module docstring).

    Parameters
    ----------
    rows : iterable of Mapping
        Result rows (:mod:`hhtsim.batch.results`); output paths relative to ``out_dir``.
    out_dir : path
        The batch folder (the page goes there): embedded pictures are read from here.
    cluster : ClusterInfo, optional
        Described in the page header.
    n_total : int, optional
        Scenarios in the batch; with fewer rows, or ``interrupted``, the page says how many
        of them finished.
    embed : bool, optional
        Embed the pictures (default: up to :data:`EMBED_MAX_ROWS` rows).
    """
    rows = list(rows)
    c = counts(rows)
    total = len(rows) if n_total is None else n_total
    when = generated_at or time.strftime("%Y-%m-%d %H:%M:%S %Z")
    where = f" on {_esc(cluster.describe())}" if cluster is not None else ""
    banner = ""
    if interrupted or len(rows) < total:
        why = "interrupted" if interrupted else "incomplete"
        banner = (f'<p class="banner" id="interrupted">{why}: {len(rows)} of {total} finished; '
                  "rerun the batch with --resume to finish the rest</p>")
    summary = (f'<span class="pass">{c["pass"]} pass</span>, <span class="fail">{c["fail"]} fail</span>, '
               f'<span class="error">{c["error"]} error</span> of {total} scenarios')
    boxes = "".join(f'<label><input type="checkbox" value="{s}" checked> <span class="{s}">{s}</span> ({c[s]})</label> '
                    for s in ("pass", "fail", "error"))
    head = ('<th>preview</th><th data-sort="name">scenario</th><th data-sort="status">status: why</th>'
            '<th data-sort="penalty">penalty</th><th data-sort="blend_penalty">blend before repair</th>'
            '<th data-sort="wall_s">time (s)</th><th id="sort-column" hidden></th><th></th>')
    return (
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
        f"<title>{_esc(title)}</title><style>{CSS}</style></head><body>"
        f"<h1>{_esc(title)}</h1>{banner}<p class=\"meta\" id=\"counts\">{summary}</p>"
        f"<p class=\"meta\">hhtsim {_esc(__version__)}, {_esc(when)}{where}. Every row also in "
        "<a href=\"summary.csv\">summary.csv</a> and <a href=\"results.jsonl\">results.jsonl</a>.</p>"
        "<div class=\"controls\">"
        f"<fieldset id=\"status-filter\"><legend>status</legend>{boxes}</fieldset>"
        "<label>filter <input type=\"search\" id=\"text-filter\" placeholder=\"name, parameter, metric, error\">"
        "</label><label>sort by <select id=\"sort\"><option value=\"\">batch order</option>"
        "<option value=\"name\">scenario</option><option value=\"status\">status</option>"
        "<option value=\"penalty\">penalty</option><option value=\"blend_penalty\">blend penalty</option>"
        "<option value=\"wall_s\">time</option></select></label>"
        "<button type=\"button\" id=\"sort-dir\">ascending</button><span id=\"shown\"></span></div>"
        "<noscript><p class=\"banner\">This page draws its rows with JavaScript; summary.csv holds them too."
        "</p></noscript>"
        f"<table class=\"results\" id=\"results\"><thead><tr>{head}</tr></thead><tbody></tbody></table>"
        "<nav class=\"pager\"><button type=\"button\" id=\"prev\">&#8249; previous</button><span id=\"page\"></span>"
        "<button type=\"button\" id=\"next\">next &#8250;</button></nav>"
        f"<script type=\"application/json\" id=\"rows\">{_script_json(page_data(rows, out_dir=out_dir, embed=embed))}"
        f"</script><script>{SCRIPT}</script></body></html>\n"
    )


def write_report(path: str | os.PathLike, rows: Iterable[Mapping], *, out_dir: str | os.PathLike,
                 cluster=None, title: str = "hhtsim batch report", n_total: int | None = None,
                 interrupted: bool = False, embed: bool | None = None) -> Path:
    """Write :func:`render_report` atomically to ``path``."""
    return atomic_write_text(path, render_report(rows, out_dir=out_dir, cluster=cluster, title=title,
                                                 n_total=n_total, interrupted=interrupted, embed=embed))
