"""report.html: says why each blend failed, filters, pages and fits the screen, in a real
browser (headless Chromium through chromedriver; skipped with the reason where missing)."""

from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

from hhtsim.batch.report import EMBED_MAX_ROWS, page_data, render_report, write_report

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMEDRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
#: A realistic metric set: the gated metrics of the quality summary.
METRICS = ("skating_mm_per_contact_frame", "slide_speed_median_m_s", "slide_speed_long_plants_m_s",
           "slide_speed_stance_m_s", "slide_speed_window_p95_m_s", "plant_slide_max_mm", "skate_ratio",
           "floor_sink_mm", "floor_lift_mm", "ground_penetration_max_mm", "ground_penetration_mean_mm",
           "floating_mean_mm", "self_penetration_max_mm", "self_penetration_frame_ratio",
           "self_penetration_severity_arm_chest_head", "self_penetration_severity_limbs", "pfc",
           "root_residual_bw_p95", "root_residual_torque_bw_m_p95", "support_violation_ratio")
LONG_NAME = "exaggerate_fast_primitives__inputs.dance.file=perfume-aachan.bvh__operations[0].gain=0.25"


def _png(path: Path, colour) -> str:
    img = np.zeros((60, 80, 3), np.uint8)
    img[...] = colour
    img[20:40, 30:50] = 255 - np.asarray(colour, np.uint8)
    path.parent.mkdir(parents=True, exist_ok=True)
    iio.imwrite(path, img)
    return str(path)


def _row(name, status, penalty, metrics, failures=(), outputs=None, error=None, **extra):
    row = {"schema": "hhtsim.batch-row", "version": 2, "scenario": name, "status": status,
           "verdict": None if status == "error" else status, "penalty": penalty,
           "params": {"operations[0].gain": extra.pop("gain", None)}, "metrics": metrics,
           "failures": list(failures) or (None if status == "error" else []),
           "error": error, "outputs": outputs or {}, "timings_s": {"blend": 1.0, "check": 0.5},
           "wall_s": 1.7, "worker": "tcp://127.0.0.1:4000", "incidents": []}
    row.update(extra)
    return row


@pytest.fixture
def batch_dir(tmp_path):
    rows = []
    spec = [("gain=0.5", "pass", 0.48, 0.02, 3.0, ()),
            ("gain=1", "fail", 0.23, 0.11, 4.0, ({"metric": "skate_ratio", "value": 0.11, "limit": 0.05,
                                                 "gate": "absolute"},)),
            (LONG_NAME, "pass", 0.3, 0.005, 1.0, ()),
            ("gain=2", "fail", 10.0, 0.30, 40.0, ({"metric": "skate_ratio", "value": 0.3, "limit": 0.05,
                                                  "gate": "absolute"},
                                                 {"metric": "ground_penetration_max_mm", "value": 40.0,
                                                  "limit": 25.0, "gate": "relative"}))]
    for i, (name, status, penalty, skate, pen_mm, failures) in enumerate(spec):
        d = tmp_path / "scenarios" / name
        outs = {"thumbnail": os.path.relpath(_png(d / "thumbnail.png", (40 * i, 90, 200)), tmp_path),
                "spectrum": os.path.relpath(_png(d / "spectrum.png", (200, 40 * i, 90)), tmp_path),
                "video": f"scenarios/{name}/preview.mp4", "findings": f"scenarios/{name}/quality.png",
                "quality": f"scenarios/{name}/quality.json", "result": f"scenarios/{name}/result.json"}
        metrics = dict.fromkeys(METRICS, 0.01)
        metrics.update(skate_ratio=skate, ground_penetration_max_mm=pen_mm)
        rows.append(_row(name, status, penalty, metrics, failures, outs, gain=0.5 * (i + 1),
                         blend_verdict="fail" if i == 0 else status, repaired=i == 0, blend_penalty=penalty + 1))
    rows.append(_row("broken <b>", "error", None, None, outputs={"result": "scenarios/broken/result.json"},
                     error={"stage": "load", "kind": "ScenarioError",
                            "message": "x.toml: unknown key 'gian' </script><script>alert(1)</script>"},
                     gain=3.0))
    path = write_report(tmp_path / "report.html", rows, out_dir=tmp_path, n_total=8, interrupted=True)
    return path, rows


def _page_json(text: str) -> dict:
    m = re.search(r'<script type="application/json" id="rows">(.*?)</script>', text, re.S)
    return json.loads(m.group(1))


def test_report_rows_are_one_json_document_that_says_why(batch_dir):
    path, rows = batch_dir
    text = path.read_text()
    assert "<script>alert(1)" not in text and text.count("</script>") == 2  # the message cannot close the blob
    doc = _page_json(text)
    by_name = {r["name"]: r for r in doc["rows"]}
    assert [r["name"] for r in doc["rows"]] == [r["scenario"] for r in rows]
    assert by_name["gain=1"]["failures"] == [["skate_ratio", 0.11, 0.05, "skate_ratio 0.11 > 0.05"]]
    assert by_name["gain=2"]["failures"][1][3] == "ground_penetration_max_mm 40 > 25 (relative gate)"
    assert by_name["broken <b>"]["error"].startswith("load: ScenarioError: x.toml: unknown key 'gian'")
    assert dict(doc["metrics"])["skate_ratio"] == "fraction" and dict(doc["metrics"])["pfc"] == "1e-4 m^2/frame^2"
    # few rows: the pictures are embedded, links stay relative (the folder can move)
    assert by_name["gain=1"]["img"]["thumbnail"].startswith("data:image/png;base64,")
    assert by_name["gain=1"]["href"] == {"preview": "scenarios/gain=1/preview.mp4",
                                         "spectrum": "scenarios/gain=1/spectrum.png",
                                         "findings": "scenarios/gain=1/quality.png",
                                         "quality": "scenarios/gain=1/quality.json"}
    assert "interrupted: 5 of 8 finished" in text
    assert "<link" not in text and "@import" not in text
    linked = page_data(rows, out_dir=path.parent, embed=False)["rows"][1]["img"]
    assert linked == {"thumbnail": "scenarios/gain=1/thumbnail.png", "spectrum": "scenarios/gain=1/spectrum.png"}
    assert _page_json(render_report([], out_dir=path.parent))["rows"] == []
    assert "interrupted" not in render_report(rows, out_dir=path.parent)


def _have_browser() -> str | None:
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (pip install -e '.[test]')"
    for exe in (CHROMIUM, CHROMEDRIVER):
        if not os.access(exe, os.X_OK):
            return f"{exe} not found: install the Debian packages chromium chromium-driver (make system-test)"
    return None


@pytest.fixture(scope="module")
def browser():
    reason = _have_browser()
    if reason:
        pytest.skip(reason)
    os.environ.setdefault("SE_AVOID_STATS", "true")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    profile = tempfile.mkdtemp(prefix="hhtsim-chromium-")
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for a in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
              "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
              f"--user-data-dir={profile}", "--window-size=1280,900", "--hide-scrollbars"):
        opts.add_argument(a)
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def _order(driver) -> list[str]:
    return driver.execute_script(
        "return Array.from(document.querySelectorAll('#results tbody tr.row')).map(tr => tr.dataset.scenario);")


def _click(driver, css):
    driver.execute_script("document.querySelector(arguments[0]).click();", css)


def _header(driver, field):
    _click(driver, f'#results th[data-sort="{field}"]')


def _viewport(driver, width, height, mobile=False):
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": mobile})


def test_report_in_headless_chromium_says_why_filters_sorts_and_fits(batch_dir, browser, tmp_path):
    from selenium.webdriver.common.by import By

    path, rows = batch_dir
    _viewport(browser, 1280, 900)
    browser.get(path.resolve().as_uri())
    assert browser.title == "hhtsim batch report"
    names = [r["scenario"] for r in rows]
    assert _order(browser) == names
    status = {tr.get_attribute("data-scenario"): tr.find_element(By.CSS_SELECTOR, "td.status").text
              for tr in browser.find_elements(By.CSS_SELECTOR, "#results tbody tr.row")}
    assert "skate_ratio 0.11 > 0.05" in status["gain=1"]  # the failing metric, its value and limit, as text
    assert "ground_penetration_max_mm 40 > 25 (relative gate)" in status["gain=2"]
    assert "unknown key 'gian' </script><script>alert(1)</script>" in status["broken <b>"]
    assert status["gain=0.5"] == "pass"
    assert "interrupted: 5 of 8 finished" in browser.find_element(By.ID, "interrupted").text
    # the embedded pictures decode; the thumbnail links to the full preview, then findings, quality
    sizes = browser.execute_script(
        "return Array.from(document.images).map(i => [i.complete, i.naturalWidth, i.naturalHeight]);")
    assert len(sizes) == 4 and all(s == [True, 80, 60] for s in sizes)
    hrefs = [a.get_attribute("href") for a in browser.find_elements(By.CSS_SELECTOR, 'tr[data-scenario="gain=1"] td.preview a')]
    assert [h.rsplit("/", 1)[-1] for h in hrefs] == ["preview.mp4", "quality.png", "quality.json"]
    # fits 1280 px: no sideways scrolling (the long name and the reasons wrap)
    assert browser.execute_script("return document.documentElement.scrollWidth;") <= 1280

    # status filter: unticking "pass" hides the passing rows
    _click(browser, '#status-filter input[value="pass"]')
    assert _order(browser) == ["gain=1", "gain=2", "broken <b>"]
    _click(browser, '#status-filter input[value="error"]')
    assert _order(browser) == ["gain=1", "gain=2"]
    assert browser.find_element(By.ID, "shown").text == "2 of 5 rows shown"
    _click(browser, '#status-filter input[value="pass"]')
    _click(browser, '#status-filter input[value="error"]')
    # text filter: over names, parameters, reasons and errors
    box = browser.find_element(By.ID, "text-filter")
    box.send_keys("ground_penetration")
    assert _order(browser) == ["gain=2"]
    box.clear()
    box.send_keys("gian")
    assert _order(browser) == ["broken <b>"]
    browser.execute_script("var b = document.getElementById('text-filter'); b.value = '';"
                           "b.dispatchEvent(new Event('input'));")
    assert _order(browser) == names

    # sorting: by header, reversed by a second click, empty cells last
    by_penalty = sorted(names[:4], key=lambda n: next(r["penalty"] for r in rows if r["scenario"] == n))
    _header(browser, "penalty")
    assert _order(browser) == by_penalty + ["broken <b>"]
    _header(browser, "penalty")
    assert _order(browser) == by_penalty[::-1] + ["broken <b>"]
    # by a metric from the menu: its column appears, the failing cells highlighted
    index = [m for m, _ in page_data(rows, out_dir=path.parent)["metrics"]].index("skate_ratio")
    browser.execute_script("var s = document.getElementById('sort'); s.value = arguments[0];"
                           "s.dispatchEvent(new Event('change'));", f"m:{index}")
    assert _order(browser) == [LONG_NAME, "gain=0.5", "gain=1", "gain=2", "broken <b>"]
    assert browser.find_element(By.ID, "sort-column").text == "skate_ratio"
    over = browser.execute_script(
        "return Array.from(document.querySelectorAll('#results tbody td.over')).map(td => td.closest('tr').dataset.scenario);")
    assert over == ["gain=1", "gain=2"]
    # details: every metric, the failing ones highlighted with their limit
    _click(browser, 'tr[data-scenario="gain=2"] button.toggle')
    highlighted = [e.text for e in browser.find_elements(By.CSS_SELECTOR, "tr.details div.metrics .over")]
    assert highlighted == ["skate_ratio: 0.3 fraction > 0.05", "ground_penetration_max_mm: 40 mm > 25"]
    assert len(browser.find_elements(By.CSS_SELECTOR, "tr.details div.metrics div")) == len(METRICS)
    assert browser.execute_script("return document.documentElement.scrollWidth;") <= 1280  # expanded too
    shot = tmp_path / "shot.png"
    assert browser.save_screenshot(str(shot))
    img = iio.imread(shot)[..., :3].astype(int)
    assert (img.min(axis=2) < 230).mean() > 0.01 and len(np.unique(img.reshape(-1, 3), axis=0)) > 20

    # a phone: the rows become cards at the phone's own width (not a zoomed-out table)
    _viewport(browser, 390, 844, mobile=True)
    browser.get(path.resolve().as_uri())
    assert browser.execute_script("return document.documentElement.scrollWidth;") <= 390
    assert browser.execute_script("return window.innerWidth;") == 390
    assert browser.execute_script(
        "return getComputedStyle(document.querySelector('#results thead')).display;") == "none"
    size = browser.execute_script("return parseFloat(getComputedStyle(document.querySelector('td.status')).fontSize);")
    assert size >= 14
    _viewport(browser, 1280, 900)


def _synthetic_batch(root: Path, n: int) -> list[dict]:
    """``n`` rows of a sweep (a third failing, a few errors), a thumbnail and a spectrum file
    each, as a batch of that size leaves them."""
    rng = np.random.default_rng(7)
    thumb = Path(_png(root / "t.png", (30, 90, 200))).read_bytes()
    rows = []
    for i in range(n):
        name = f"exaggerate_fast_primitives__gain={i / 100:.2f}__seed={i % 7}"
        d = root / "scenarios" / name
        d.mkdir(parents=True)
        (d / "thumbnail.png").write_bytes(thumb)
        (d / "spectrum.png").write_bytes(thumb)
        outs = {k: f"scenarios/{name}/{f}" for k, f in (("thumbnail", "thumbnail.png"), ("spectrum", "spectrum.png"),
                                                         ("quality", "quality.json"), ("blend_bvh", "blend.bvh"),
                                                         ("result", "result.json"))}
        if i % 97 == 5:
            rows.append(_row(name, "error", None, None, outputs={"result": outs["result"]}, gain=i / 100,
                             error={"stage": "decompose", "kind": "ConvergenceError", "message": "no IMF after 1 sift"}))
            continue
        metrics = {m: float(rng.uniform(0, 1)) for m in METRICS}
        failures = [{"metric": "skate_ratio", "value": metrics["skate_ratio"], "limit": 0.66, "gate": "absolute"}] \
            if metrics["skate_ratio"] > 0.66 else []
        rows.append(_row(name, "fail" if failures else "pass", float(rng.uniform(0, 3)), metrics, failures, outs,
                         gain=i / 100, blend_verdict="pass", repaired=False, blend_penalty=1.0,
                         cache={"hits": 1, "misses": 0, "recomputed_corrupt": 0, "keys": ["ab" * 32]}))
    return rows


def test_a_1000_row_report_is_small_and_interactive_at_once(browser, tmp_path):
    from selenium.webdriver.common.by import By

    n = 1000
    rows = _synthetic_batch(tmp_path, n)
    path = write_report(tmp_path / "report.html", rows, out_dir=tmp_path)
    size_mb = path.stat().st_size / 1e6
    assert n > EMBED_MAX_ROWS and "data:image/png" not in path.read_text()  # the pictures are the files
    assert size_mb < 5, f"{size_mb:.2f} MB of HTML for {n} rows"
    _viewport(browser, 1280, 900)
    browser.get(path.resolve().as_uri())
    ready_ms = float(browser.find_element(By.TAG_NAME, "html").get_attribute("data-ready"))
    print(f"\n{n}-row report: {size_mb:.2f} MB of HTML, first page drawn {ready_ms:.0f} ms after navigation")
    assert ready_ms < 2000, f"the first page was drawn {ready_ms:.0f} ms after navigation"
    assert len(_order(browser)) == 100
    assert browser.find_element(By.ID, "page").text == f"rows 1-100 of {n}"
    n_fail = sum(r["status"] == "fail" for r in rows)
    _click(browser, '#status-filter input[value="pass"]')
    _click(browser, '#status-filter input[value="error"]')
    assert browser.find_element(By.ID, "shown").text == f"{n_fail} of {n} rows shown"
    _click(browser, "#next")
    page2 = _order(browser)
    assert page2 and all(next(r for r in rows if r["scenario"] == s)["status"] == "fail" for s in page2)
    img = browser.find_element(By.CSS_SELECTOR, "td.preview img")
    assert img.get_attribute("src").endswith("/thumbnail.png")
    assert browser.execute_script("return document.documentElement.scrollWidth;") <= 1280
