"""``hhtsim blend SCENARIO --check --repair --render``: the Fig. 2 pipeline end to end.

Every output file is written and every command accepts what another wrote (the blend BVH is
checked on the humanoid the blend wrote), on the shared salsa base and on a normalised rig (a
rig in no known length unit, whose metres per unit come from its skeleton) made here.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

import hhtsim
from hhtsim.io.jsonio import loads_strict

from conftest import DATA_DIR, HAVE_DATA, MISSING_DATA_REASON

REPO = Path(__file__).resolve().parents[1]
FIG2 = REPO / "scenarios" / "perfume_upper_on_salsa_steps.toml"
OUTPUTS = ("blend.bvh", "blend.json", "humanoid.xml", "quality.json", "quality.png", "repaired.bvh",
           "repaired_quality.json", "preview.mp4", "contact_sheet.png", "contact_sheet_stacked.png",
           "spectrum.png")


def _short_fig2(folder: Path, salsa_s: float, perfume_s: float) -> Path:
    """The shipped Fig. 2 scenario with shorter spans (the suite's time), nothing else changed."""
    text = FIG2.read_text()
    text, n = re.subn(r"max_duration_s = 10\.0", f"max_duration_s = {salsa_s}", text)
    text, m = re.subn(r"max_duration_s = 14\.0", f"max_duration_s = {perfume_s}", text)
    assert n == m == 1, "the shipped Fig. 2 scenario changed: update this test"
    # the arm pass is tested on the whole Fig. 2 (tests/test_physics_contacts_pass.py); here the
    # pipeline's steps, in the suite's time
    text, k = re.subn(r"separate_arms = true", "separate_arms = false", text)
    assert k == 1, "the shipped Fig. 2 scenario changed: update this test"
    out = folder / FIG2.name
    out.write_text(text)
    return out


def _run(scenario: Path, data: Path, out: Path, cache: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "hhtsim", "blend", str(scenario), "--data", str(data), "-o", str(out),
         "--cache", str(cache), "--check", "--repair", "--render", "--render-size", "160x120", "-q"],
        capture_output=True, text=True, cwd=REPO, check=False, env={**os.environ, "HHTSIM_PROGRESS": "off"},
    )


def _assert_pipeline(proc, out: Path) -> None:
    assert proc.returncode in (0, 1), proc.stderr
    assert "Traceback" not in proc.stderr and "error" not in proc.stderr, proc.stderr
    for name in OUTPUTS:
        f = out / name
        assert f.is_file() and f.stat().st_size > 0, f"{name} missing; wrote {sorted(os.listdir(out))}"
    assert not [p for p in os.listdir(out) if p.startswith(".")], "a temporary file was left"
    quality = loads_strict((out / "quality.json").read_text())
    assert quality["format"] == "hhtsim.quality"
    # what blend wrote reads back with the unit it was made in, and checks on its own humanoid
    blend = hhtsim.read_bvh(out / "blend.bvh")
    made = loads_strict((out / "blend.json").read_text())
    assert blend.n_frames == made["output"]["n_frames"]
    check = subprocess.run(
        [sys.executable, "-m", "hhtsim", "check", str(out / "blend.bvh"), "--model", str(out / "humanoid.xml")],
        capture_output=True, text=True, cwd=REPO, check=False,
    )
    assert check.returncode in (0, 1), check.stderr
    check = subprocess.run(
        [sys.executable, "-m", "hhtsim", "check", str(out / "repaired.bvh"), "--model", str(out / "humanoid.xml")],
        capture_output=True, text=True, cwd=REPO, check=False,
    )
    assert check.returncode in (0, 1), check.stderr


@pytest.mark.skipif(not HAVE_DATA, reason=MISSING_DATA_REASON)
def test_fig2_check_repair_render_on_shared_data(tmp_path, blend_cache_dir):
    scenario = _short_fig2(tmp_path, 3.0, 4.5)
    out = tmp_path / "fig2"
    _assert_pipeline(_run(scenario, DATA_DIR, out, blend_cache_dir), out)


def _normalised(motion: hhtsim.Motion, height_units: float = 1.2) -> hhtsim.Motion:
    """The same dance in units that are no known length unit (about ``height_units`` tall)."""
    sk = motion.skeleton
    k = height_units / (1.7 / sk.length_unit_m)
    values = motion.values.copy()
    cols = sk.position_columns[sk.has_position].ravel()
    values[:, cols] *= k
    sk2 = replace(sk, offsets=sk.offsets * k, end_site_offsets=sk.end_site_offsets * k)
    return hhtsim.Motion(sk2, values, motion.fps)


def test_fig2_scenario_on_other_dances_with_a_normalised_base(tmp_path, blend_cache_dir):
    """The shipped Fig. 2 file on built-in dances saved under its names, the base on a rig of no
    known unit: the blend, its repair and its check on the written humanoid all agree."""
    from hhtsim.motion.demo import demo_motion
    from hhtsim.motion.units import detect_length_unit

    data = tmp_path / "data"
    (data / "cmu").mkdir(parents=True)
    (data / "perfume").mkdir()
    base = _normalised(demo_motion(6.0, bpm=150, fps=30, seed=4))
    hhtsim.write_bvh(base, data / "cmu" / "60_01_scaled.bvh")
    hhtsim.write_bvh(demo_motion(8.0, bpm=120, fps=40, seed=5), data / "perfume" / "aachan.bvh")
    read = hhtsim.read_bvh(data / "cmu" / "60_01_scaled.bvh")
    assert detect_length_unit(read).unit == "normalised"
    out = tmp_path / "fig2"
    _assert_pipeline(_run(_short_fig2(tmp_path, 4.0, 5.0), data, out, blend_cache_dir), out)
    blend = hhtsim.read_bvh(out / "blend.bvh")
    assert blend.skeleton.length_unit_m == pytest.approx(read.skeleton.length_unit_m, rel=1e-12)
    shutil.rmtree(out)
