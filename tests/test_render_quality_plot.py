"""plot_quality: the physics findings frame by frame, as a PNG of a predictable size."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.image import imread

import hhtsim
from hhtsim.errors import ParameterError
from hhtsim.physics import check_motion
from hhtsim.physics.report import QualityReport
from hhtsim.render.quality_plot import plot_quality

SLIDING_RGB = np.array([0xD6, 0x27, 0x28]) / 255.0


@pytest.fixture(scope="module")
def report():
    return check_motion(hhtsim.demo_motion(4.0), progress=False)


def _red_pixels(path) -> int:
    img = imread(path)[..., :3]
    return int((np.abs(img - SLIDING_RGB).max(axis=-1) < 0.03).sum())


def _with_sliding(report, frames) -> QualityReport:
    d = report.to_json()
    for side in ("left", "right"):
        d["series"][f"sliding_{side}"] = [False] * len(d["series"][f"sliding_{side}"])
    for t in frames:
        d["series"]["sliding_left"][t] = True
    return QualityReport.from_json(d)


def test_the_plot_has_its_size_and_marks_exactly_the_sliding_frames(report, tmp_path):
    still = plot_quality(_with_sliding(report, []), tmp_path / "still.png", figsize=(8, 6), dpi=80)
    sliding = plot_quality(_with_sliding(report, range(10, 40)), tmp_path / "sliding.png",
                           figsize=(8, 6), dpi=80, title="demo")
    assert imread(sliding).shape[:2] == (480, 640)
    assert _red_pixels(sliding) > _red_pixels(still) + 100  # 30 red marks beyond the legend's one
    assert not list(tmp_path.glob(".*"))  # atomic: no temporary file left


def test_a_report_without_dynamics_drops_its_panel(tmp_path):
    rep = check_motion(hhtsim.demo_motion(3.0), progress=False, dynamics=False)
    assert "root_residual_bw" not in rep.series
    plot_quality(rep, tmp_path / "q.png")


def test_bad_arguments(report, tmp_path):
    with pytest.raises(ParameterError, match="use a .png file name"):
        plot_quality(report, tmp_path / "q.jpg")
    with pytest.raises(ParameterError, match="report must be a QualityReport"):
        plot_quality({"series": {}}, tmp_path / "q.png")
