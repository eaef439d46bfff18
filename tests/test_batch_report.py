"""report.html: self-contained, and sortable in a real browser (headless Chromium)."""

from __future__ import annotations

import os
import re
import shutil
import tempfile
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

from hhtsim.batch.report import render_report, write_report

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMEDRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"


def _png(path: Path, colour) -> str:
    img = np.zeros((60, 80, 3), np.uint8)
    img[...] = colour
    img[20:40, 30:50] = 255 - np.asarray(colour, np.uint8)
    path.parent.mkdir(parents=True, exist_ok=True)
    iio.imwrite(path, img)
    return str(path)


@pytest.fixture
def batch_dir(tmp_path):
    rows = []
    spec = [("gain=0.5", "pass", 0.8, 0.02, 3.0), ("gain=1", "fail", 2.5, 0.11, 12.0),
            ("gain=1.5", "pass", 0.3, 0.005, 1.0), ("gain=2", "fail", 10.0, 0.30, 40.0)]
    for i, (name, status, penalty, skate, pen_mm) in enumerate(spec):
        d = tmp_path / "scenarios" / name
        outs = {"thumbnail": os.path.relpath(_png(d / "thumbnail.png", (40 * i, 90, 200)), tmp_path),
                "spectrum": os.path.relpath(_png(d / "spectrum.png", (200, 40 * i, 90)), tmp_path),
                "video": f"scenarios/{name}/preview.mp4", "result": f"scenarios/{name}/result.json"}
        rows.append({"scenario": name, "status": status, "verdict": status, "penalty": penalty,
                     "params": {"operations[0].gain": float(name.split("=")[1])},
                     "metrics": {"skate_ratio": skate, "ground_penetration_max_mm": pen_mm},
                     "error": None, "outputs": outs, "timings_s": {"blend": 1.0 + i}})
    rows.append({"scenario": "broken <b>", "status": "error", "verdict": None, "penalty": None,
                 "params": {"operations[0].gain": 3.0}, "metrics": {},
                 "error": {"stage": "load", "kind": "ScenarioError",
                           "message": "x.toml: unknown key 'gian' <script>alert(1)</script>"},
                 "outputs": {"result": "scenarios/broken/result.json"}, "timings_s": {}})
    path = write_report(tmp_path / "report.html", rows, out_dir=tmp_path)
    return path, rows


def test_report_is_one_self_contained_file(batch_dir):
    path, _ = batch_dir
    text = path.read_text()
    assert "<script>alert(1)</script>" not in text and "&lt;script&gt;alert(1)" in text
    assert "broken &lt;b&gt;" in text
    srcs = re.findall(r'src="([^"]*)"', text)
    assert len(srcs) == 8 and all(s.startswith("data:image/png;base64,") for s in srcs)
    hrefs = re.findall(r'href="([^"]*)"', text)
    assert "scenarios/gain=1/preview.mp4" in hrefs and "scenarios/gain=1/result.json" in hrefs
    assert not any(re.match(r"^[a-z]+:|^/", h) for h in hrefs)  # relative: works from disk, movable
    assert "<link" not in text and "@import" not in text  # no external style sheets
    for col in ("penalty", "operations[0].gain", "skate_ratio", "ground_penetration_max_mm"):
        assert f">{col}</th>" in text.replace("<wbr>", "")
    assert render_report([], out_dir=path.parent).count("<tr") == 1  # header only


def _have_browser() -> str | None:
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (pip install -e '.[test]')"
    for exe in (CHROMIUM, CHROMEDRIVER):
        if not os.access(exe, os.X_OK):
            return f"{exe} not found: install the Debian packages chromium chromium-driver (make system)"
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
              f"--user-data-dir={profile}", "--window-size=1400,900"):
        opts.add_argument(a)
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def _order(driver) -> list[str]:
    from selenium.webdriver.common.by import By

    return [tr.get_attribute("data-scenario") for tr in driver.find_elements(By.CSS_SELECTOR, "#results tbody tr")]


def _header(driver, text):
    from selenium.webdriver.common.by import By

    return next(th for th in driver.find_elements(By.CSS_SELECTOR, "#results thead th") if th.text.strip(" ▲▼") == text)


def test_report_in_headless_chromium_loads_shows_and_sorts(batch_dir, browser, tmp_path):
    path, rows = batch_dir
    browser.get(path.resolve().as_uri())
    assert browser.title == "hhtsim batch report"
    # the embedded pictures decode in the browser
    sizes = browser.execute_script(
        "return Array.from(document.images).map(i => [i.complete, i.naturalWidth, i.naturalHeight]);")
    assert len(sizes) == 8 and all(s == [True, 80, 60] for s in sizes)
    shot = tmp_path / "shot.png"
    assert browser.save_screenshot(str(shot))
    img = iio.imread(shot)[..., :3].astype(int)
    assert img.shape[0] > 100 and img.shape[1] > 100
    not_white = (img.min(axis=2) < 230).mean()
    assert not_white > 0.01, f"screenshot is blank ({not_white:.4f} of pixels not white)"
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 20  # text, table, pictures

    names = [r["scenario"] for r in rows]
    assert _order(browser) == names
    by_penalty = sorted(names[:4], key=lambda n: next(r["penalty"] for r in rows if r["scenario"] == n))
    _header(browser, "penalty").click()
    assert _order(browser) == by_penalty + ["broken <b>"]  # empty cells last
    assert _header(browser, "penalty").get_attribute("aria-sort") == "ascending"
    _header(browser, "penalty").click()
    assert _order(browser) == by_penalty[::-1] + ["broken <b>"]
    _header(browser, "skate_ratio").click()
    assert _order(browser) == ["gain=1.5", "gain=0.5", "gain=1", "gain=2", "broken <b>"]
    _header(browser, "ground_penetration_max_mm").click()
    _header(browser, "ground_penetration_max_mm").click()
    assert _order(browser) == ["gain=2", "gain=1", "gain=0.5", "gain=1.5", "broken <b>"]
    _header(browser, "scenario").click()  # text column, numeric-aware
    assert _order(browser) == ["broken <b>", "gain=0.5", "gain=1", "gain=1.5", "gain=2"]
    _header(browser, "status").click()
    assert _order(browser)[0] == "broken <b>" and _order(browser)[-2:] in (["gain=0.5", "gain=1.5"],
                                                                           ["gain=1.5", "gain=0.5"])
