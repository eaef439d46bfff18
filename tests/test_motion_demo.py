"""The built-in demo dance."""

from __future__ import annotations

import numpy as np
import pytest

import hhtsim
from hhtsim import ParameterError


def test_demo_is_deterministic_and_seeded():
    a = hhtsim.demo_motion(seconds=2.0, seed=3)
    b = hhtsim.demo_motion(seconds=2.0, seed=3)
    c = hhtsim.demo_motion(seconds=2.0, seed=4)
    np.testing.assert_array_equal(a.values, b.values)
    assert np.abs(a.values - c.values).max() > 0.1
    assert a.n_frames == 121 and a.fps == 60.0


def test_demo_stands_on_the_floor_and_has_human_size():
    m = hhtsim.demo_motion(seconds=6.0)
    p = hhtsim.forward_kinematics(m, end_sites=True)
    lowest = p[..., 2].min(axis=1)
    assert np.abs(np.median(lowest)) < 0.01  # feet on the floor (within 1 cm)
    assert lowest.min() > -0.02
    top = p[..., 2].max(axis=1)
    assert 1.55 < np.median(top) < 1.8


def test_demo_bounces_at_its_tempo():
    bpm = 100.0
    m = hhtsim.demo_motion(seconds=12.0, bpm=bpm, noise_deg=0.0)
    hip_height = hhtsim.forward_kinematics(m)[:, 0, 2]
    spec = np.abs(np.fft.rfft(hip_height - hip_height.mean()))
    freqs = np.fft.rfftfreq(hip_height.size, 1.0 / m.fps)
    assert freqs[np.argmax(spec)] == pytest.approx(bpm / 60.0, rel=0.03)


def test_demo_round_trips_through_bvh(tmp_path):
    m = hhtsim.demo_motion(seconds=1.0)
    path = hhtsim.write_bvh(m, tmp_path / "demo.bvh")
    back = hhtsim.read_bvh(path)
    assert back.skeleton.joint_names == m.skeleton.joint_names
    assert back.skeleton.length_unit_m == 0.01
    np.testing.assert_allclose(back.values, m.values, rtol=1e-9, atol=1e-8)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"seconds": 0}, r"seconds=0 must be > 0"),
        ({"bpm": 10}, r"bpm=10 must be within 30..240"),
        ({"fps": -1}, r"fps=-1 must be > 0"),
        ({"noise_deg": -0.5}, r"noise_deg=-0.5 must be >= 0"),
    ],
)
def test_demo_rejects_bad_parameters(kwargs, message):
    with pytest.raises(ParameterError, match=message):
        hhtsim.demo_motion(**kwargs)
