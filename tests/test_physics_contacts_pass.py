"""The collision-aware arm pass (hhtsim.physics.contacts_pass.separate_limbs) and the repair
relative to sources: only the contacts a motion adds over its sources are treated."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import DATA_DIR, HAVE_DATA, MISSING_DATA_REASON

import hhtsim
from hhtsim.errors import ParameterError
from hhtsim.physics import artefacts as A
from hhtsim.physics import build_model
from hhtsim.physics.contacts_pass import (
    angular_speed_acc,
    joint_change_deg,
    separate_limbs,
    smooth_changes,
)
from hhtsim.physics.repair import repair

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def clean():
    m = hhtsim.demo_motion(seconds=4.0)
    return m, build_model(m.skeleton, reference=m)


@pytest.fixture(scope="module")
def injected(clean):
    """The right hand 4 cm into the chest for 0.5 s (an added contact) on a source whose left
    hand rests 2 cm in the chest for 1 s earlier (a contact the source has)."""
    m, body = clean
    source = A.hand_into_chest(m, 0.02, 1.0, start_s=0.5, side="left", humanoid=body)
    blend = A.hand_into_chest(source, 0.04, 0.5, start_s=2.8, side="right", humanoid=body)
    fixed, info = separate_limbs(blend, body, sources=[source])
    return source, blend, fixed, info


def _arm_channels(sk, side):
    prefix = "Left" if side == "left" else "Right"
    return [c for c, n in enumerate(sk.channel_names)
            if n.split("/")[0] in {f"{prefix}Shoulder", f"{prefix}Arm", f"{prefix}ForeArm", f"{prefix}Hand"}]


def test_added_hand_in_chest_is_removed(injected):
    source, blend, fixed, info = injected
    assert info["added_severity_before"] > 0.5
    # the gate's limit on added severity is 0.15 ratio-s; the pass gets it far below
    assert info["added_severity_after"] < 0.1 * info["added_severity_before"]
    assert info["added_severity_after"] < 0.08
    assert all(e["sides"] == ["right"] for e in info["events"])
    changed = np.flatnonzero(np.abs(fixed.values - blend.values).max(axis=0) > 0)
    assert set(changed) <= set(_arm_channels(blend.skeleton, "right"))  # the offending arm only
    assert info["arm_change_max_deg"] > 1.0
    assert {"max_change_deg", "rms_change_deg", "max_speed_deg_s", "max_acc_deg_s2"} <= set(
        info["joints"]["RightArm"])


def test_the_sources_contact_is_kept(injected, clean):
    source, blend, fixed, info = injected
    _, body = clean
    left = _arm_channels(blend.skeleton, "left")
    np.testing.assert_array_equal(fixed.values[:, left], blend.values[:, left])
    from hhtsim.physics.contacts_pass import _table

    kept, _ = _table(fixed, body).column(("Chest", "LeftHand"))
    had, _ = _table(source, body).column(("Chest", "LeftHand"))
    assert had.max() > 0.015  # the source's hand is ~2 cm in the chest
    np.testing.assert_allclose(kept, had, atol=1e-9)  # and stays there


def test_changes_fade_in_and_out_without_a_jump(injected):
    source, blend, fixed, info = injected
    change = joint_change_deg(blend, fixed, [blend.skeleton.index("RightArm")])[:, 0]
    moved = np.flatnonzero(change > 0)
    assert moved.size and moved[0] > 0 and moved[-1] < blend.n_frames - 1
    # away from the event the arm is untouched; at the fade's ends the change is tiny
    assert change[: moved[0]].max(initial=0.0) == 0.0
    assert change[moved[0]] < 0.5 and change[moved[-1]] < 0.5
    assert np.abs(np.diff(change)).max() < 0.25 * change.max() + 1e-9


def test_a_clean_clip_with_itself_as_source_is_unchanged(clean):
    m, body = clean
    fixed, info = separate_limbs(m, body, sources=[m])
    assert info["events"] == [] and info["arm_change_max_deg"] == 0.0
    np.testing.assert_array_equal(fixed.values, m.values)
    repaired, rinfo = repair(m, body, sources=[m], dynamics=False, progress=False)
    joints = [j for j in range(m.skeleton.n_joints) if m.skeleton.has_rotation[j]]
    assert joint_change_deg(m, repaired, joints).max() == 0.0
    np.testing.assert_array_equal(repaired.values, m.values)
    assert rinfo["footskate"].startswith("left alone")


def test_without_sources_deep_events_are_treated(clean):
    m, body = clean
    blend = A.hand_into_chest(m, 0.04, 0.5, start_s=2.8, side="right", humanoid=body)
    fixed, info = separate_limbs(blend, body)
    assert info["events"] and "added_severity_before" not in info
    from hhtsim.physics.contacts_pass import _table
    from hhtsim.physics.selfpen import penetration_events

    def worst(x):
        ev = [e for e in penetration_events(_table(x, body), tolerance_m=0.005)
              if "RightHand" in e["bodies"] and "Chest" in e["bodies"]]
        return max((e["severity"] for e in ev), default=0.0)

    assert worst(fixed) < 0.2 * worst(blend)


def test_sources_must_be_on_the_motions_frames(clean):
    m, body = clean
    short = m.with_values(m.values[:-5])
    with pytest.raises(ParameterError, match="frames"):
        separate_limbs(m, body, sources=[short])


def test_smooth_changes_is_clamped_and_follows_weighted_targets():
    x = np.zeros((40, 2))
    x[15:25] = [10.0, -5.0]
    w = np.zeros(40)
    w[15:25] = 1.0
    y = smooth_changes(x, w, stiffness=3.0 ** 4)
    assert np.abs(y[:2]).max() < 1e-6 and np.abs(y[-2:]).max() < 1e-6
    assert np.abs(y[18:22] - x[18:22]).max() < 2.0
    assert np.abs(np.diff(y, 2, axis=0)).max() < 3.0  # no jump in speed


def test_angular_speed_of_a_steady_turn():
    m = hhtsim.demo_motion(seconds=0.5, noise_deg=0.0)
    sk = m.skeleton
    values = np.zeros((m.n_frames, sk.n_channels))
    values[:, sk.channel_names.index("LeftArm/Zrotation")] = 90.0 * m.times_s  # 90 deg/s
    speed, acc = angular_speed_acc(m.with_values(values), [sk.index("LeftArm")])
    np.testing.assert_allclose(speed, 90.0, atol=1e-6)
    np.testing.assert_allclose(acc, 0.0, atol=1e-3)


def _hands_on_hips():
    from conftest import DATA_DIR

    path = DATA_DIR / "perfume" / "C_test.bvh"
    if not path.is_file():
        pytest.skip(f"{path} is absent (shared data; set HHTSIM_SHARED_DATA)")
    return path


def test_natural_hands_on_hips_are_not_treated_even_lowered():
    """Issue 18: a clip lowered 5 cm with its original as source keeps its hands on its hips
    (Perfume C_test, frames 1070-1277: the left hand on the hip for 5 s)."""
    motion = hhtsim.drop_rest_frame(hhtsim.read_bvh(_hands_on_hips()))
    part = motion.with_values(motion.values[1070:1278])
    body = build_model(motion.skeleton, reference=motion)
    sk = part.skeleton
    values = part.values.copy()
    up = 1  # Perfume is Y-up
    values[:, sk.position_columns[sk.moving_roots[0]][up]] -= 0.05 / sk.length_unit_m
    lowered = part.with_values(values)
    fixed, info = separate_limbs(lowered, body, sources=[part])
    assert info["events"] == [] and info["frames_changed"] == 0
    np.testing.assert_array_equal(fixed.values, lowered.values)


def test_a_change_at_the_clips_end_is_not_faded_out_to_nothing():
    """A segment that runs into the clip's last frame is free there: the change reaches it
    (before, both ends were held at 0, and an event in the last frames stayed)."""
    import numpy as np

    from hhtsim.physics.contacts_pass import smooth_changes

    N = 40
    x = np.zeros((N, 1))
    w = np.zeros(N)
    x[-8:, 0], w[-8:] = 10.0, 1.0
    held = smooth_changes(x, w, stiffness=30.0)
    free = smooth_changes(x, w, stiffness=30.0, clamp_end=False)
    assert abs(held[-1, 0]) < 1e-6 and free[-1, 0] > 9.0
    assert np.abs(free[:2, 0]).max() < 1e-6                      # the start still fades in from 0
    assert np.abs(np.diff(free[:, 0], 2)).max() < 3.0            # no kink
    one = np.zeros(N)
    one[-1] = 1.0                                                # one weighted frame, both ends free
    assert np.isfinite(smooth_changes(x, one, 30.0, clamp_start=False, clamp_end=False)).all()


@pytest.mark.skipif(not HAVE_DATA, reason=MISSING_DATA_REASON)
def test_fig2_blend_arms_leave_the_body_where_the_dances_had_no_contact(blend_cache_dir):
    """Issue 17's acceptance on the shipped Fig. 2 (10 s, ``[output] separate_arms = true``):
    the forearm through the thigh and the hand in the buttock are added over the dances (1.46
    ratio-s, 86 mm deep). The blend run_blend returns with the physics pass has, by the gate's
    own check of the output against the aligned dances, no added event past 0.05 ratio-s (3
    optimisation passes left a hand 42 mm in a thigh: 0.09)."""
    from hhtsim.edit.blend import run_blend
    from hhtsim.physics.check import check_motion, humanoid_for_blend
    from hhtsim.physics.contacts_pass import blend_arm_pass
    from hhtsim.physics.thresholds import Thresholds

    path = REPO / "scenarios" / "perfume_upper_on_salsa_steps.toml"
    seen = {}

    def recording_pass(motion, sources, reference, progress):
        seen["before"] = motion  # the blend as the operations left it
        return blend_arm_pass(motion, sources, reference, progress)

    r = run_blend(path, data_root=DATA_DIR, cache_dir=blend_cache_dir, progress=False,
                  arm_pass=recording_pass)
    plain = seen["before"]
    info = r.report["output"]["arm_pass"]
    assert info["events_treated"] > 10 and info["arm_change_rms_deg"] < 5.0
    assert info["added_severity_before"] > 1.0
    body = humanoid_for_blend(r)
    after = check_motion(r.motion, body, Thresholds(relative=True), sources=list(r.sources.values()),
                         progress=False)
    assert after.summary["self_penetration_added_severity"] < 0.05
    assert after.summary["self_penetration_added_max_mm"] < 25.0
    assert "self_penetration_added_severity" not in {f["metric"] for f in after.failures}
    # only arm channels moved, and the arms still carry Perfume's (fidelity on the output)
    sk = r.motion.skeleton
    changed = {sk.channel_names[c].split("/")[0]
               for c in np.flatnonzero(np.abs(r.motion.values - plain.values).max(axis=0) > 0)}
    assert changed and all(n[0] in "lr" and n[1:] in {"Collar", "Shldr", "ForeArm", "Hand"} for n in changed)
    assert r.fidelity["operations"][0]["end_effector_corr_source"] > 0.9
