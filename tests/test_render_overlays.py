"""Overlays from a real quality report: feet red exactly in the sliding frames, contact green,
self-penetration and floor marks where the report puts them, captions with the findings."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from hhtsim.errors import ParameterError
from hhtsim.motion.demo import demo_motion
from hhtsim.physics.check import check_motion
from hhtsim.physics.mjcf import build_model
from hhtsim.render import video
from hhtsim.render.overlays import PALETTE, overlay_track

SLIDE = np.arange(15, 27)   # frames in which the root (and both planted feet) slides
SINK = np.arange(33, 38)    # frames in which the body is 3 cm lower: feet in the floor


@pytest.fixture(scope="module")
def checked():
    """A still stance that slides sideways, then sinks into the floor, checked on the
    humanoid of the unedited stance."""
    mo = demo_motion(1.5, fps=30.0)
    still = mo.with_values(np.repeat(mo.values[:1], mo.n_frames, axis=0))
    body = build_model(still.skeleton, reference=still)
    v = still.values.copy()
    xc, yc = still.skeleton.position_columns[0][:2]
    shift = np.zeros(mo.n_frames)
    shift[SLIDE] = np.arange(1, SLIDE.size + 1) * 0.8  # 0.8 cm per frame: 0.24 m/s
    shift[SLIDE[-1] + 1:] = shift[SLIDE[-1]]
    v[:, xc] += shift
    v[SINK, yc] -= 3.0
    motion = still.with_values(v)
    report = check_motion(motion, body, progress=False, dynamics=False)
    clip = video.prepare_clip(motion, humanoid=body, report=report, progress=False)
    return motion, body, report, clip


def test_the_report_marks_the_sliding_frames(checked):
    _, _, report, _ = checked  # the premise of the colour tests below
    for side in ("left", "right"):
        assert np.array_equal(np.flatnonzero(report.series[f"sliding_{side}"]), SLIDE)


def test_feet_take_the_report_state_in_exactly_its_frames(checked):
    _, body, report, clip = checked
    tr, geo = clip.overlay, clip.geometry
    red = np.array(PALETTE["sliding"])
    green = np.array(PALETTE["contact"])
    for side in ("left", "right"):
        feet = geo.index_of(body.foot_geoms[side])
        assert feet.size == len(body.foot_geoms[side])
        sliding = report.series[f"sliding_{side}"]
        contact = report.series[f"contact_{side}"]
        for t in range(tr.n_frames):
            rgba = tr.rgba(t)[feet]
            assert np.all(rgba == red) == bool(sliding[t]), t
            if contact[t] and not sliding[t]:
                assert np.all(rgba == green), t
    others = np.setdiff1d(np.arange(len(geo.geoms)),
                          geo.index_of([*body.foot_geoms["left"], *body.foot_geoms["right"]]))
    assert not np.any(tr.codes[:, others] == 2), "only feet are ever red"


def test_a_foot_is_red_in_the_picture_exactly_when_sliding(checked):
    *_, clip = checked
    frames = video.render_frames(clip, size=(160, 120), view="front", captions=False)
    red = []
    for img in frames:
        r, g, b = (img[..., k].astype(int) for k in range(3))
        red.append(int(np.count_nonzero((r > 140) & (g < 70) & (b < 70))))
    red = np.array(red)
    sliding = np.zeros(clip.n_frames, bool)
    sliding[SLIDE] = True
    assert red[sliding].min() >= 20, red
    assert red[~sliding].max() == 0, red


def test_self_penetration_events_highlight_their_geoms_for_their_frames(checked):
    motion, body, report, clip = checked
    geoms = ["LeftHand:hand", "Chest>Neck"]
    event = {"bodies": ["LeftHand", "Chest"], "frames": [4, 8], "max_depth_mm": 12.0, "geoms": geoms}
    rep = dataclasses.replace(report, self_penetration_events=(event,))
    from hhtsim.physics.replay import replay

    tr = overlay_track(rep, body, clip.geometry, replay(motion, body, progress=False))
    idx = clip.geometry.index_of(geoms)
    assert idx.size == 2
    hit = np.any(tr.codes == 3, axis=1)
    assert np.array_equal(np.flatnonzero(hit), np.arange(4, 9))
    assert np.all(tr.codes[4:9][:, idx] == 3)
    assert "LeftHand/Chest intersect 12 mm" in tr.findings[6]
    # without a geoms list the bodies' geoms are found from the joint names
    event.pop("geoms")
    tr2 = overlay_track(dataclasses.replace(report, self_penetration_events=(event,)), body,
                        clip.geometry, replay(motion, body, progress=False))
    assert set(np.flatnonzero(tr2.codes[6] == 3)) >= set(idx)


def test_ground_penetration_is_marked_under_the_body(checked):
    _, _, report, clip = checked
    deep = np.flatnonzero(report.series["ground_penetration_mm"] > 5.0)
    assert np.array_equal(deep, SINK)
    tr = clip.overlay
    assert np.array_equal(tr.mark_frames, SINK)
    assert np.all(tr.mark_depth_mm > 20)
    for t in SINK:
        (m,) = tr.markers(t)
        feet_xy = clip.xpos[t][:, :2]
        assert np.min(np.linalg.norm(feet_xy - np.array(m.pos[:2]), axis=1)) < 0.15
        assert m.pos[2] == clip.geometry.floor_height_m
    assert tr.markers(int(SINK[0]) - 1) == ()


def test_captions_name_time_frame_penalty_and_findings(checked):
    *_, report, clip = checked
    lines = video._caption_lines(clip, 20, 20 / clip.fps)
    assert lines[0].split()[:2] == ["0.67", "s"] and f"frame 21/{clip.n_frames}" in lines[0]
    assert f"penalty {report.penalty:.3g} {report.verdict.upper()}" in lines[0]
    assert "L foot sliding" in lines[1] and "R foot sliding" in lines[1]
    assert "mm into the floor" in video._caption_lines(clip, 35, 35 / clip.fps)[1]
    assert video._caption_lines(clip, 2, 2 / clip.fps)[1] == ""


def test_a_report_of_another_motion_is_refused(checked):
    motion, body, report, _ = checked
    other = motion.with_values(motion.values + 0.5)
    with pytest.raises(ParameterError, match="another motion"):
        video.prepare_clip(other, humanoid=body, report=report, progress=False)
