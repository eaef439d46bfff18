"""The static parts of ``report.html``: its style sheet and the script that renders the rows.

The page's rows are one JSON document (``<script type="application/json" id="rows">``, made by
:func:`hhtsim.batch.report.page_data`); the script shows them a page at a time (:data:`PAGE_ROWS`),
so 10,000 rows cost the browser no more than 100: it filters by status and by text, sorts by
any column or metric, and expands a row's details (every metric, the limits it broke
highlighted, the spectrum, the files, incidents and timings). Below 760 px the rows become
cards. When the first page is drawn it sets ``data-ready`` (ms since navigation) on ``<html>``.
"""

from __future__ import annotations

__all__ = ["CSS", "PAGE_ROWS", "SCRIPT"]

PAGE_ROWS = 100

CSS = """
*{box-sizing:border-box}
body{font:14px/1.4 system-ui,sans-serif;margin:1em 1.5em;color:#222;background:#fff}
h1{font-size:1.4em;margin:0 0 .3em}
p.meta{color:#555;margin:.2em 0}
p.banner{background:#fff4d6;border:1px solid #e0b84c;padding:.4em .7em;font-weight:600;margin:.5em 0}
.pass{color:#17702e}.fail{color:#b35900}.error{color:#b00020}
span.badge{font-weight:700}
div.controls{display:flex;flex-wrap:wrap;gap:.5em 1.2em;align-items:center;margin:.8em 0}
div.controls fieldset{border:1px solid #ccc;padding:.1em .6em;margin:0}
div.controls input[type=search]{min-width:16em;padding:.25em}
table.results{border-collapse:collapse;width:100%;table-layout:auto}
table.results th,table.results td{border-bottom:1px solid #ddd;padding:4px 6px;vertical-align:top;text-align:left}
table.results th{background:#f0f0f0;position:sticky;top:0;font-size:.9em;white-space:nowrap}
table.results th[data-sort]{cursor:pointer;user-select:none}
table.results th[aria-sort=ascending]::after{content:" \\25B2"}
table.results th[aria-sort=descending]::after{content:" \\25BC"}
td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
td.name{overflow-wrap:anywhere;max-width:22em}
td.name small{display:block;color:#555}
td.status{max-width:30em;overflow-wrap:anywhere}
tr.status-pass td.status{background:#eef8f0}tr.status-fail td.status{background:#fff3e6}
tr.status-error td.status{background:#fdecee}
ul.reasons{margin:.2em 0 0;padding-left:1.1em}
ul.reasons li.over,p.errtext{color:#8a2c00}
p.errtext{margin:.2em 0 0;color:#b00020}
td.preview img{display:block;width:120px;height:auto;border:1px solid #ccc}
td.preview a.small{font-size:.85em;margin-right:.4em}
tr.details td{background:#fafafa}
div.metrics{display:grid;grid-template-columns:repeat(auto-fill,minmax(17em,1fr));gap:2px 1em;margin:.3em 0}
div.metrics div{overflow-wrap:anywhere}
div.metrics .over,td.over{background:#ffd9c2;color:#7a2000;font-weight:600}
div.extra{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}
div.extra img{max-width:320px;height:auto}
nav.pager{margin:.8em 0;display:flex;gap:1em;align-items:center}
button{font:inherit}
@media (max-width:760px){
  body{margin:.6em}
  table.results thead{display:none}
  table.results,table.results tbody,table.results tr,table.results td{display:block;width:100%;max-width:none}
  table.results tr.row{border:1px solid #ccc;border-radius:6px;margin:.6em 0;padding:.3em}
  table.results td{border:0;padding:2px 4px}
  table.results td[data-label]::before{content:attr(data-label) ": ";color:#555;font-size:.9em}
  td.preview img{width:100%;max-width:240px}
  div.controls input[type=search]{min-width:0;width:100%}
}
"""

SCRIPT = r"""
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("rows").textContent);
  var rows = data.rows, metrics = data.metrics, params = data.params;
  var PAGE = data.page_rows;
  var state = {sort: null, asc: true, page: 0, text: "", statuses: {pass: true, fail: true, error: true}, open: {}};
  var tbody = document.querySelector("#results tbody");
  var extraTh = document.getElementById("sort-column");

  function esc(s) {
    return String(s).replace(/[&<>"']/g, function (c) {
      return {"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;"}[c];
    });
  }
  function fmt(v) {
    if (v === null || v === undefined) return "";
    if (typeof v === "number") return Math.abs(v) >= 1e4 || (v !== 0 && Math.abs(v) < 1e-3) ? v.toPrecision(4) : String(+v.toPrecision(4));
    if (typeof v === "boolean") return v ? "yes" : "no";
    return String(v);
  }
  rows.forEach(function (r, i) {
    r.index = i;
    r.failed = {};
    r.failures.forEach(function (f) { r.failed[f[0]] = f; });
    r.search = [r.name, r.status, params.map(function (p, j) { return p + "=" + fmt(r.params[j]); }).join(" "),
                r.failures.map(function (f) { return f[3]; }).join(" "), r.error || "", r.incidents.join(" ")]
               .join(" ").toLowerCase();
  });

  function key(r, field) {
    if (field === null) return r.index;
    if (field.charAt(1) === ":") {
      var j = +field.slice(2);
      return field.charAt(0) === "m" ? r.m[j] : r.params[j];
    }
    return r[field];
  }
  function compare(a, b) {
    var x = key(a, state.sort), y = key(b, state.sort);
    var ex = x === null || x === undefined || x === "", ey = y === null || y === undefined || y === "";
    if (ex || ey) return ex && ey ? a.index - b.index : (ex ? 1 : -1);  // empty cells last
    var c = (typeof x === "number" && typeof y === "number") ? x - y
      : String(x).localeCompare(String(y), undefined, {numeric: true});
    if (c === 0) c = a.index - b.index;
    return state.asc ? c : -c;
  }
  function visible() {
    var t = state.text, out = rows.filter(function (r) {
      return state.statuses[r.status] && (!t || r.search.indexOf(t) >= 0);
    });
    if (state.sort !== null) out.sort(compare);
    return out;
  }
  function link(href, label, cls) {
    return href ? '<a' + (cls ? ' class="' + cls + '"' : "") + ' href="' + esc(href) + '">' + esc(label) + "</a>" : "";
  }
  function statusCell(r) {
    var h = '<span class="badge ' + esc(r.status) + '">' + esc(r.status) + "</span>";
    if (r.failures.length) {
      h += '<ul class="reasons">' + r.failures.map(function (f) {
        return '<li class="over">' + esc(f[3]) + "</li>"; }).join("") + "</ul>";
    }
    if (r.error) h += '<p class="errtext">' + esc(r.error) + "</p>";
    if (r.incidents.length) h += '<p class="meta">' + r.incidents.length + " incident(s): see details</p>";
    return h;
  }
  function sortColumn(r) {
    if (state.sort === null || state.sort.charAt(1) !== ":") return "";
    var v = key(r, state.sort), j = +state.sort.slice(2);
    var over = state.sort.charAt(0) === "m" && r.failed[metrics[j][0]];
    return '<td class="num' + (over ? ' over' : "") + '" data-label="' + esc(extraTh.textContent) + '">' + esc(fmt(v)) + "</td>";
  }
  function details(r) {
    var h = '<div class="metrics">' + metrics.map(function (m, j) {
      if (r.m[j] === null || r.m[j] === undefined) return "";
      var f = r.failed[m[0]];
      return '<div' + (f ? ' class="over" title="' + esc(f[3]) + '"' : "") + ">" + esc(m[0]) + ": <b>" +
        esc(fmt(r.m[j])) + "</b> " + esc(m[1] === "1" ? "" : m[1]) + (f ? " &gt; " + esc(fmt(f[2])) : "") + "</div>";
    }).join("") + "</div>";
    h += '<div class="extra">';
    if (r.img.spectrum) h += '<a href="' + esc(r.href.spectrum) + '"><img loading="lazy" alt="Hilbert spectrum" src="' + esc(r.img.spectrum) + '"></a>';
    h += "<div><p>" + r.links.map(function (l) { return link(l[1], l[0]); }).join(" · ") + "</p>";
    if (r.blend_verdict) h += "<p>blend before repair: " + esc(r.blend_verdict) + ", penalty " + esc(fmt(r.blend_penalty)) + (r.repaired ? "; repaired" : "") + "</p>";
    if (r.cache) h += "<p>cache: " + esc(r.cache) + "</p>";
    if (r.incidents.length) h += '<ul class="reasons">' + r.incidents.map(function (i) { return '<li class="over">' + esc(i) + "</li>"; }).join("") + "</ul>";
    h += "<p>worker " + esc(r.worker || "?") + "; stages: " + esc(r.stages || "none") + "</p></div></div>";
    return h;
  }
  function rowHtml(r) {
    var n = document.querySelectorAll("#results thead th").length;
    var pv = '<td class="preview" data-label="preview">';
    if (r.img.thumbnail) pv += '<a href="' + esc(r.href.preview) + '"><img loading="lazy" alt="preview of ' + esc(r.name) + '" src="' + esc(r.img.thumbnail) + '"></a>';
    pv += link(r.href.findings, "findings", "small") + link(r.href.quality, "quality.json", "small") + "</td>";
    var ps = params.map(function (p, j) { return r.params[j] === null ? "" : esc(p) + " = " + esc(fmt(r.params[j])); })
      .filter(Boolean).join(", ");
    var h = '<tr class="row status-' + esc(r.status) + '" data-scenario="' + esc(r.name) + '">' + pv +
      '<td class="name" data-label="scenario">' + esc(r.name) + (ps ? "<small>" + ps + "</small>" : "") + "</td>" +
      '<td class="status" data-label="status">' + statusCell(r) + "</td>" +
      '<td class="num" data-label="penalty">' + esc(fmt(r.penalty)) + "</td>" +
      '<td data-label="blend before repair">' + esc(r.blend_verdict ? r.blend_verdict + (r.repaired ? ", repaired" : "") : "") + "</td>" +
      '<td class="num" data-label="time (s)" title="stages ' + esc(fmt(r.stage_s)) + ' s">' + esc(fmt(r.wall_s)) + "</td>" +
      sortColumn(r) +
      '<td><button type="button" class="toggle" aria-expanded="' + (state.open[r.index] ? "true" : "false") +
      '" data-index="' + r.index + '">details</button></td></tr>';
    if (state.open[r.index]) h += '<tr class="details"><td colspan="' + n + '">' + details(r) + "</td></tr>";
    return h;
  }
  function render() {
    var list = visible();
    var pages = Math.max(1, Math.ceil(list.length / PAGE));
    state.page = Math.min(state.page, pages - 1);
    var start = state.page * PAGE, part = list.slice(start, start + PAGE);
    var metricSort = state.sort !== null && state.sort.charAt(1) === ":";
    extraTh.hidden = !metricSort;
    if (metricSort) {
      var j = +state.sort.slice(2);
      extraTh.textContent = state.sort.charAt(0) === "m" ? metrics[j][0] : params[j];
    }
    tbody.innerHTML = part.map(rowHtml).join("");
    document.getElementById("shown").textContent = list.length + " of " + rows.length + " rows shown";
    document.getElementById("page").textContent = list.length ? "rows " + (start + 1) + "-" + (start + part.length) + " of " + list.length : "no rows";
    document.getElementById("prev").disabled = state.page === 0;
    document.getElementById("next").disabled = state.page >= pages - 1;
    Array.prototype.forEach.call(document.querySelectorAll("#results th[data-sort]"), function (th) {
      if (th.getAttribute("data-sort") === state.sort) th.setAttribute("aria-sort", state.asc ? "ascending" : "descending");
      else th.removeAttribute("aria-sort");
    });
    document.getElementById("sort").value = state.sort === null ? "" : state.sort;
    document.getElementById("sort-dir").textContent = state.asc ? "ascending" : "descending";
  }
  function sortBy(field) {
    if (state.sort === field) state.asc = !state.asc; else { state.sort = field; state.asc = true; }
    state.page = 0;
    render();
  }

  var sel = document.getElementById("sort");
  metrics.forEach(function (m, j) { sel.add(new Option("metric: " + m[0], "m:" + j)); });
  params.forEach(function (p, j) { sel.add(new Option("parameter: " + p, "p:" + j)); });
  sel.addEventListener("change", function () { state.sort = sel.value || null; state.asc = true; state.page = 0; render(); });
  document.getElementById("sort-dir").addEventListener("click", function () { state.asc = !state.asc; render(); });
  Array.prototype.forEach.call(document.querySelectorAll("#results th[data-sort]"), function (th) {
    th.addEventListener("click", function () { sortBy(th.getAttribute("data-sort")); });
  });
  Array.prototype.forEach.call(document.querySelectorAll("#status-filter input"), function (box) {
    box.addEventListener("change", function () { state.statuses[box.value] = box.checked; state.page = 0; render(); });
  });
  document.getElementById("text-filter").addEventListener("input", function (e) {
    state.text = e.target.value.trim().toLowerCase(); state.page = 0; render();
  });
  document.getElementById("prev").addEventListener("click", function () { state.page -= 1; render(); });
  document.getElementById("next").addEventListener("click", function () { state.page += 1; render(); });
  tbody.addEventListener("click", function (e) {
    var b = e.target.closest("button.toggle");
    if (!b) return;
    var i = +b.getAttribute("data-index");
    state.open[i] = !state.open[i];
    render();
  });
  render();
  document.documentElement.setAttribute("data-ready", String(Math.round(performance.now())));
})();
"""
