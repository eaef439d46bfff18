"""``report.html``: one self-contained page over a batch's rows.

Everything the page shows is inside the file: CSS and the sorting script inline, thumbnails
and Hilbert spectra embedded as ``data:`` PNGs. Links to videos and to the per-scenario JSON
are relative (``scenarios/<name>/result.json``), so the page works opened from disk, with no
server, and keeps working when the whole folder is moved. Clicking a column header sorts the
rows by it (numbers numerically, empty cells last); clicking again reverses.
"""

from __future__ import annotations

import base64
import html
import math
import os
import time
from collections.abc import Iterable, Mapping
from pathlib import Path

from .._version import __version__
from ..io.atomic import atomic_write_text
from .results import counts

__all__ = ["IMAGE_OUTPUTS", "render_report", "write_report"]

#: Outputs shown as embedded pictures, in this column order; other outputs become links.
IMAGE_OUTPUTS = ("thumbnail", "spectrum")
_LINK_LABELS = {"video": "video", "findings": "findings plot", "result": "JSON", "quality": "quality",
                "blend_bvh": "BVH", "repaired_bvh": "repaired BVH", "blend_json": "blend JSON"}

_CSS = """
body{font:14px/1.4 system-ui,sans-serif;margin:1.5em;color:#222;background:#fff}
h1{font-size:1.4em;margin:0 0 .3em}
p.meta{color:#555;margin:.2em 0}
span.pass{color:#17702e;font-weight:600}span.fail{color:#b35900;font-weight:600}
span.error{color:#b00020;font-weight:600}
table.results{border-collapse:collapse;margin-top:1em}
table.results th,table.results td{border:1px solid #ccc;padding:4px 6px;vertical-align:middle}
table.results th{background:#f0f0f0;position:sticky;top:0;cursor:pointer;user-select:none;max-width:9em;
  font-size:.9em}
table.results th[aria-sort=ascending]::after{content:" \\25B2"}
table.results th[aria-sort=descending]::after{content:" \\25BC"}
table.results td.num{text-align:right;font-variant-numeric:tabular-nums}
tr.status-pass td.status{background:#e6f4ea}tr.status-fail td.status{background:#fff0e0}
tr.status-error td.status{background:#fde7ea}
td.err{color:#b00020;max-width:30em}
img{display:block;max-width:240px;height:auto}
"""

_JS = """
(function () {
  function cellValue(row, i) { return row.cells[i].getAttribute("data-value"); }
  function sortBy(th) {
    var table = th.closest("table"), body = table.tBodies[0];
    var i = Array.prototype.indexOf.call(th.parentNode.children, th);
    var asc = th.getAttribute("aria-sort") !== "ascending";
    var numeric = th.getAttribute("data-type") === "number";
    Array.prototype.forEach.call(table.tHead.rows[0].cells, function (h) { h.removeAttribute("aria-sort"); });
    th.setAttribute("aria-sort", asc ? "ascending" : "descending");
    var rows = Array.prototype.slice.call(body.rows);
    rows.sort(function (a, b) {
      var x = cellValue(a, i), y = cellValue(b, i);
      if (x === "" || x === null) return (y === "" || y === null) ? 0 : 1;  // empty cells last
      if (y === "" || y === null) return -1;
      var c = numeric ? parseFloat(x) - parseFloat(y) : x.localeCompare(y, undefined, {numeric: true});
      return asc ? c : -c;
    });
    rows.forEach(function (r) { body.appendChild(r); });
  }
  Array.prototype.forEach.call(document.querySelectorAll("table.results th[data-type]"), function (th) {
    th.addEventListener("click", function () { sortBy(th); });
  });
})();
"""


def _esc(x) -> str:
    return html.escape(str(x), quote=True)


def _label(name: str) -> str:
    """A column name that may wrap after ``_``, ``.`` and ``]`` (long metric names)."""
    return "".join(_esc(ch) + ("<wbr>" if ch in "_.]" else "") for ch in name)


def _fmt(v) -> str:
    if isinstance(v, bool) or v is None:
        return "" if v is None else str(v).lower()
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            return ""
        return f"{v:.4g}"
    return str(v)


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _embed_png(path: Path) -> str:
    try:
        data = path.read_bytes()
    except OSError:
        return '<td data-value="">missing</td>'
    b64 = base64.b64encode(data).decode("ascii")
    return f'<td data-value=""><img alt="{_esc(path.name)}" src="data:image/png;base64,{b64}"></td>'


def _cell(value, *, numeric: bool) -> str:
    dv = repr(float(value)) if numeric and _is_number(value) else ("" if value is None else str(value))
    cls = ' class="num"' if numeric else ""
    return f'<td{cls} data-value="{_esc(dv)}">{_esc(_fmt(value))}</td>'


def _columns(rows: list[Mapping], field: str) -> list[str]:
    return list(dict.fromkeys(k for r in rows for k in (r.get(field) or {})))


def _numeric_column(rows, field, key) -> bool:
    vals = [(r.get(field) or {}).get(key) for r in rows]
    vals = [v for v in vals if v is not None]
    return bool(vals) and all(_is_number(v) for v in vals)


def render_report(rows: Iterable[Mapping], *, out_dir: str | os.PathLike, title: str = "hhtsim batch report",
                  cluster=None, generated_at: str | None = None) -> str:
    """The HTML text of the report (see the module docstring).

    Parameters
    ----------
    rows : iterable of Mapping
        Result rows (:mod:`hhtsim.batch.results`); output paths relative to ``out_dir``.
    out_dir : path
        The batch folder: images are read from here and embedded.
    cluster : ClusterInfo, optional
        Described in the page header.
    """
    rows = list(rows)
    out = Path(out_dir)
    c = counts(rows)
    params = _columns(rows, "params")
    metrics = [m for m in _columns(rows, "metrics") if m != "penalty"]
    images = [k for k in IMAGE_OUTPUTS if any(k in (r.get("outputs") or {}) for r in rows)]
    param_num = {k: _numeric_column(rows, "params", k) for k in params}
    metric_num = {k: _numeric_column(rows, "metrics", k) for k in metrics}

    head = ['<th data-type="text">scenario</th>', '<th data-type="text">status</th>',
            '<th data-type="number">penalty</th>']
    head += [f"<th>{_esc(k)}</th>" for k in images]
    head += [f'<th data-type="{"number" if param_num[k] else "text"}">{_label(k)}</th>' for k in params]
    head += [f'<th data-type="{"number" if metric_num[k] else "text"}">{_label(k)}</th>' for k in metrics]
    head += ['<th data-type="number">time (s)</th>', "<th>files</th>", '<th data-type="text">error</th>']

    body = []
    for r in rows:
        status = r.get("status", "error")
        outs = r.get("outputs") or {}
        err = r.get("error") or {}
        cells = [_cell(r["scenario"], numeric=False),
                 f'<td class="status" data-value="{_esc(status)}"><span class="{_esc(status)}">{_esc(status)}</span></td>',
                 _cell(r.get("penalty"), numeric=True)]
        cells += [_embed_png(out / outs[k]) if k in outs else '<td data-value=""></td>' for k in images]
        cells += [_cell((r.get("params") or {}).get(k), numeric=param_num[k]) for k in params]
        cells += [_cell((r.get("metrics") or {}).get(k), numeric=metric_num[k]) for k in metrics]
        cells.append(_cell(round(sum((r.get("timings_s") or {}).values()), 3), numeric=True))
        links = [f'<a href="{_esc(Path(v).as_posix())}">{_esc(_LINK_LABELS.get(k, k))}</a>'
                 for k, v in outs.items() if k not in IMAGE_OUTPUTS]
        cells.append(f"<td>{' '.join(links)}</td>")
        msg = f"{err.get('stage')}: {err.get('message')}" if err else ""
        cells.append(f'<td class="err" data-value="{_esc(msg)}">{_esc(msg)}</td>')
        body.append(f'<tr class="status-{_esc(status)}" data-scenario="{_esc(r["scenario"])}">{"".join(cells)}</tr>')

    when = generated_at or time.strftime("%Y-%m-%d %H:%M:%S %Z")
    where = f" on {_esc(cluster.describe())}" if cluster is not None else ""
    summary = (f'<span class="pass">{c["pass"]} pass</span>, <span class="fail">{c["fail"]} fail</span>, '
               f'<span class="error">{c["error"]} error</span> of {len(rows)} scenarios')
    return (
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
        f"<meta name=\"viewport\" content=\"width=device-width\"><title>{_esc(title)}</title>"
        f"<style>{_CSS}</style></head><body>"
        f"<h1>{_esc(title)}</h1><p class=\"meta\" id=\"counts\">{summary}</p>"
        f"<p class=\"meta\">hhtsim {_esc(__version__)}, {_esc(when)}{where}. "
        "Click a column header to sort; click again to reverse.</p>"
        f"<table class=\"results\" id=\"results\"><thead><tr>{''.join(head)}</tr></thead>"
        f"<tbody>{''.join(body)}</tbody></table>"
        f"<script>{_JS}</script></body></html>\n"
    )


def write_report(path: str | os.PathLike, rows: Iterable[Mapping], *, out_dir: str | os.PathLike,
                 cluster=None, title: str = "hhtsim batch report") -> Path:
    """Write :func:`render_report` atomically to ``path``."""
    return atomic_write_text(path, render_report(rows, out_dir=out_dir, cluster=cluster, title=title))
