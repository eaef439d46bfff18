"""Plant pinning (hhtsim.edit.plants.pin_shifts_m) on synthetic feet of known heights."""

from __future__ import annotations

import numpy as np
import pytest

from hhtsim.edit.plants import Leg, pin_shifts_m

FPS = 30.0
LEG = Leg(hip=0, knee=1, ankle=2, toe=None, points=(2,))


def _feet(sole_m: np.ndarray) -> np.ndarray:
    """(T, 3, 3) hip, knee and ankle points of one leg whose ankle (the foot's only point)
    walks along x at the given height."""
    T = len(sole_m)
    P = np.zeros((T, 3, 3))
    P[:, 2, 0] = np.linspace(0.0, 1.0, T)
    P[:, 2, 2] = sole_m
    P[:, 1] = P[:, 2] + [0.0, 0.0, 0.45]
    P[:, 0] = P[:, 2] + [0.0, 0.0, 0.9]
    return P


@pytest.mark.parametrize("clearance", [False, True])
def test_swinging_feet_are_lifted_to_the_references_height_only_when_asked(clearance):
    T = 60
    plants = np.zeros(T, dtype=bool)
    plants[:15] = plants[45:] = True
    swing = np.sin(np.linspace(0.0, np.pi, 30)) * 0.12   # the reference lifts 12 cm
    ref = np.zeros(T)
    ref[15:45] = swing
    low = ref * 0.25                                     # the result barely lifts (3 cm)
    shifts = pin_shifts_m(_feet(ref), {"left": LEG}, _feet(low), {"left": LEG}, {"left": plants}, FPS,
                          floor_ref_m=0.0, floor_m=0.0, swing_clearance=clearance)["left"]
    lifted = low + shifts[:, 2]
    mid = slice(20, 40)
    if clearance:
        np.testing.assert_allclose(lifted[mid], ref[mid], atol=1e-9)   # as high as the reference
    else:
        np.testing.assert_allclose(lifted[mid], low[mid], atol=1e-9)   # left where it was
    assert np.all(lifted >= -1e-9)                                     # never into the floor
    # never lowered: a foot higher than the reference stays where it is
    high = pin_shifts_m(_feet(ref), {"left": LEG}, _feet(ref * 2.0), {"left": LEG}, {"left": plants}, FPS,
                        floor_ref_m=0.0, floor_m=0.0, swing_clearance=True)["left"]
    np.testing.assert_allclose(high[mid, 2], 0.0, atol=1e-9)
