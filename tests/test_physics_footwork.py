"""Skating figures of the feet (hhtsim.physics.footwork.skating_summary) on slides of known size."""

from __future__ import annotations

import numpy as np
import pytest

from hhtsim.physics.footwork import STANCE_WINDOW_S, plants, skating_summary

FPS = 30.0


def _walk(n_steps=6, stance=15, swing=10, shuffle=4, shuffle_m_per_frame=0.02):
    """One foot: plants of ``stance`` still frames, the first ``shuffle`` of them a low swing
    moving forward (the foot counts as down while it slides in), then ``swing`` frames in the air."""
    slips, contact = [], []
    for _ in range(n_steps):
        for k in range(stance):
            slips.append([shuffle_m_per_frame if k < shuffle else 0.0, 0.0])
            contact.append(True)
        for _ in range(swing):
            slips.append([0.0, 0.0])
            contact.append(False)
    slips = np.array(slips)
    slips[0] = 0.0
    return slips, np.array(contact)


def test_a_low_swing_is_no_stance_slide():
    slips, contact = _walk()
    f = skating_summary({"left": slips}, {"left": contact}, FPS)
    assert f.slide_speed_median_m_s > 0.1   # the net slide over the plant counts the shuffle
    assert f.slide_speed_stance_m_s == pytest.approx(0.0, abs=1e-12)  # its still core does not
    assert f.n_plants == len(plants(contact))


@pytest.mark.parametrize("drift_m_s", [0.06, 0.09])
def test_a_drift_moves_every_stance_core(drift_m_s):
    slips, contact = _walk()
    drift = np.where(contact[:, None], [0.0, drift_m_s / FPS], 0.0)
    drift[0] = 0.0
    f = skating_summary({"left": slips + drift}, {"left": contact}, FPS)
    assert f.slide_speed_stance_m_s == pytest.approx(drift_m_s, rel=1e-9)


def test_plants_shorter_than_the_stance_window_have_no_core():
    n = max(2, round(STANCE_WINDOW_S * FPS))
    contact = np.array(([True] * n + [False] * 5) * 3)
    slips = np.zeros((len(contact), 2))
    slips[1:, 0] = 0.01
    f = skating_summary({"right": slips}, {"right": contact}, FPS)
    assert f.slide_speed_stance_m_s == 0.0
    assert f.per_contact_frame_mm == pytest.approx(10.0)
