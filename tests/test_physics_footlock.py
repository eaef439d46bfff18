"""Issue 18's footskate cleanup: the drift is fitted first (the body ends where the drift-free
dance does), feet are held in position and orientation in their plants and released by a
critically damped spring, the result is no rougher than the input, bones keep their lengths,
and a clean clip is left alone."""

from __future__ import annotations

import numpy as np
import pytest
from physics_clips import clip
from scipy.spatial.transform import Rotation

from hhtsim.errors import ParameterError
from hhtsim.motion.ik import leg_ik, spring_blend, spring_tail
from hhtsim.physics.anatomy import anatomy
from hhtsim.physics.artefacts import drift_root, shift_floor
from hhtsim.physics.change import joint_world_positions
from hhtsim.physics.footlock import (PIVOT_SPAN_DEG, RELEASE_HALFLIFE_S, drift_correction, flat_feet,
                                     plant_offsets, runs)
from hhtsim.physics.repair import FOOT_METRIC_PREFIXES, repair

WALK = "bandai/dataset-1_walk_normal_001.bvh"


# ------------------------------------------------------------------------------------------
# pieces on synthetic arrays


def test_drift_correction_walks_a_drift_back_and_holds_still_in_flight():
    T, fps = 120, 30.0
    plant = np.zeros(T, bool)
    plant[5:50] = plant[60:110] = True  # a flight at 50..59
    step = np.array([0.004, -0.002])
    slips = np.zeros((T, 2))
    slips[plant] = step  # the body drifts while the foot is down
    true = np.cumsum(np.where(plant[:, None], step, 0.0), axis=0)
    c = drift_correction({"left": slips}, {"left": plant}, fps, touching=True)
    assert c[0] == pytest.approx([0.0, 0.0], abs=1e-6)
    assert np.abs(c + true).max() < 0.03 * np.abs(true).max()  # smoothed over DRIFT_SMOOTH_S
    assert np.abs(c[-1] + true[-1]).max() < 1e-3
    # no plant: no correction; bad arguments are refused
    assert not drift_correction({"left": slips}, {"left": np.zeros(T, bool)}, fps).any()
    with pytest.raises(ParameterError, match="smooth_s"):
        drift_correction({"left": slips}, {"left": plant}, fps, smooth_s=-1.0)


def test_drift_correction_leaves_a_fast_slip_to_the_foot():
    T, fps = 60, 30.0
    plant = np.ones(T, bool)
    slips = np.zeros((T, 2))
    slips[1:, 0] = 0.003  # a 3 mm/frame drift...
    slips[30, 0] = 0.08   # ...and one 8 cm stamp of the foot's own
    c = drift_correction({"left": slips}, {"left": plant}, fps, max_slip_m=0.02)
    assert c[-1, 0] == pytest.approx(-0.003 * (T - 1), abs=0.004)  # the stamp is not walked back
    c_all = drift_correction({"left": slips}, {"left": plant}, fps)
    assert c_all[-1, 0] < c[-1, 0] - 0.05


def test_the_robust_drift_fit_keeps_only_the_slip_all_plants_share():
    # a 2 mm/frame drift of the body, and the dance's own slides: 4 bursts of 10 frames in
    # which one foot glides 8 mm/frame in changing directions (no source to tell them apart)
    T, fps = 600, 30.0
    plant = {"left": np.ones(T, bool), "right": np.ones(T, bool)}
    drift = np.array([0.002, 0.0])
    slips = {side: np.tile(drift, (T, 1)) for side in plant}
    for k, start in enumerate((50, 200, 350, 500)):
        ang = 1.3 * k
        slips["left" if k % 2 else "right"][start:start + 10] += 0.008 * np.array([np.cos(ang), np.sin(ang)])
    true_end = -drift * (T - 1)
    robust = drift_correction(slips, plant, fps, robust=True)
    plain = drift_correction(slips, plant, fps)
    assert np.linalg.norm(robust[-1] - true_end) < 0.01                         # within 1 cm
    assert np.linalg.norm(plain[-1] - true_end) > 3 * np.linalg.norm(robust[-1] - true_end)


def test_flat_feet_are_heel_and_toes_level():
    T = 10
    local = np.tile([[[-0.05, 0.0, -0.06], [0.10, 0.0, -0.06], [0.15, 0.0, -0.06]]], (T, 1, 1))  # heel, ball, toes
    bottoms = np.full((T, 3), 0.004)  # level, 4 mm above the floor (a rig's sole need not be at 0)
    bottoms[6:, 0] += 0.03            # the heel up: a toe-off, rolling on the ball and toes
    bottoms[8:, 1] += 0.01
    plants = np.ones(T, bool)
    plants[0] = False
    flat = flat_feet(local, bottoms, plants, 0.01)
    np.testing.assert_array_equal(flat, [False, True, True, True, True, True, False, False, False, False])
    with pytest.raises(ParameterError, match="tolerance_m"):
        flat_feet(local, bottoms, plants, 0.0)


def test_plant_offsets_hold_a_flat_foot_exactly_and_let_it_roll_after():
    T = 40
    yaw = Rotation.from_euler("z", np.radians(1.5) * np.arange(T)[:, None])  # a flat foot swivelling 1.5 deg/frame
    R = yaw.as_matrix()
    p = np.tile([0.0, 0.0, 0.08], (T, 1))
    local = np.tile([[[0.0, -0.05, -0.06], [0.0, 0.15, -0.06]]], (T, 1, 1))
    radii = np.array([0.02, 0.02])
    plants = np.zeros(T, bool)
    plants[5:30] = True
    flat = np.zeros(T, bool)
    flat[5:22] = True  # then the heel rises
    _shift, turn, locked = plant_offsets(R, p, local, radii, plants, 0.0, 30.0, 3.0, flat=flat)
    R_out = Rotation.from_rotvec(turn) * yaw
    steps = np.degrees((R_out[1:] * R_out[:-1].inv()).magnitude())
    assert locked[6:22].all() and not locked[22:].any() and not locked[:6].any()
    assert steps[5:21].max() < 1e-9  # frames 5..21: one orientation, the swivel taken out
    # after the flat run the foot goes back to the input's orientation (the spring's release)
    lag = np.degrees((R_out * yaw.inv()).magnitude())
    assert lag[-1] < 0.05 * lag[21]


def test_spring_blend_keeps_position_and_velocity_at_the_edges():
    T = 60
    active = np.zeros(T, bool)
    active[20:30] = True
    values = np.zeros((T, 1))
    values[20:30, 0] = 0.5 + 0.01 * np.arange(10)  # an offset still changing at the edges
    out = spring_blend(values, active, halflife_frames=3.0)[:, 0]
    np.testing.assert_array_equal(out[20:30], values[20:30, 0])
    # the first difference continues across both edges (C1), and the tails die out
    d = np.diff(out)
    assert abs(d[29] - d[28]) < 0.2 * abs(out[29]) and abs(d[19] - d[20]) < 0.2 * abs(out[20])
    assert abs(out[-1]) < 1e-3 * out[29] and abs(out[0]) < 1e-3 * out[20]
    # the exponential halves every half-life: with no initial rate x(k) = e^-yk (1 + y k) x0
    tail = spring_tail(np.array([1.0]), np.array([0.0]), 8, 4.0)[:, 0]
    y = 2 * np.log(2) / 4.0
    assert tail[3] == pytest.approx(np.exp(-4 * y) * (1 + 4 * y))
    with pytest.raises(ParameterError, match="halflife"):
        spring_tail(np.zeros(1), np.zeros(1), 3, 0.0)


def test_spring_blend_meets_the_next_run_exactly():
    active = np.zeros(30, bool)
    active[5:10] = active[14:20] = True
    values = np.zeros((30, 2))
    values[5:10] = [1.0, -1.0]
    values[14:20] = [-2.0, 0.5]
    out = spring_blend(values, active, halflife_frames=2.0)
    np.testing.assert_array_equal(out[active], values[active])
    assert np.all(np.isfinite(out))


def _rolling_foot(T=40, wobble_deg=0.5, roll_from=25, roll_deg_per_frame=3.0):
    """World orientations of a foot flat with a wobble, then rolling about x."""
    ang = np.radians(wobble_deg) * np.sin(np.arange(T) * 1.3)
    ang[roll_from:] += np.radians(roll_deg_per_frame) * np.arange(1, T - roll_from + 1)
    return Rotation.from_rotvec(np.c_[ang, np.zeros(T), np.zeros(T)]).as_matrix()


def test_plant_offsets_lock_a_flat_foot_and_follow_a_roll_within_the_play():
    T = 40
    R = _rolling_foot(T)
    p = np.tile([0.0, 0.0, 0.08], (T, 1))
    p[:, 0] += 0.002 * np.arange(T)  # the foot slides 2 mm per frame
    local = np.tile([[[0.0, -0.05, -0.06], [0.0, 0.15, -0.06]]], (T, 1, 1))  # heel, toe
    radii = np.array([0.02, 0.02])
    plants = np.zeros(T, bool)
    plants[2:35] = True
    shift, turn, locked = plant_offsets(R, p, local, radii, plants, 0.0, 30.0, 3.0)
    R_out = Rotation.from_rotvec(turn) * Rotation.from_matrix(R)
    steps = np.degrees((R_out[1:] * R_out[:-1].inv()).magnitude())
    assert locked[3:25].all() and not locked[:2].any()
    assert steps[np.flatnonzero(locked[1:])].max() < 1e-9  # held still where flat
    lag = np.degrees((R_out * Rotation.from_matrix(R).inv()).magnitude())
    assert lag[plants].max() <= PIVOT_SPAN_DEG + 1e-9  # the roll followed, at most the play behind
    # the point stood on does not slide while locked, and the soles are on the floor
    ankle = p + shift
    world = np.einsum("tab,tkb->tka", R_out.as_matrix(), local) + ankle[:, None]
    assert np.abs(np.diff(world[3:25, 0, :2], axis=0)).max() < 1e-9
    np.testing.assert_allclose((world[plants, :, 2] - radii).min(axis=1), 0.0, atol=1e-12)
    with pytest.raises(ParameterError, match="pivot_deg"):
        plant_offsets(R, p, local, radii, plants, 0.0, 30.0, 3.0, pivot_deg=-1.0)


def test_runs():
    assert runs(np.array([0, 1, 1, 0, 1], bool)) == [(1, 3), (4, 5)]
    assert runs(np.zeros(3, bool)) == []


# ------------------------------------------------------------------------------------------
# the repair on a real walk with injected artefacts (measured on the output's FK)


@pytest.fixture(scope="module")
def walk():
    c = clip(WALK)
    return c.motion.replace(skeleton=c.humanoid.skeleton), c.humanoid


@pytest.fixture(scope="module")
def repaired(walk):
    """Each artefact repaired as asked (the drift walked back and the floor restored are all it
    takes) and with the plants held too (``only_failing=False``, what ``--always`` does: the
    holds' own figures)."""
    clean, body = walk
    out = {}
    for name, damaged in (("drift", drift_root(clean, 4.0, humanoid=body)),
                          ("lowered", shift_floor(clean, -0.05))):
        for held in (False, True):
            fixed, info = repair(damaged, body, sources=[clean], progress=False, dynamics=False,
                                 only_failing=not held)
            out[name + ("_held" if held else "")] = (damaged, fixed, info)
    return out


def test_a_drift_or_a_lowering_is_repaired_by_the_root_alone(walk, repaired):
    clean, _body = walk
    for name in ("drift", "lowered"):
        _damaged, fixed, info = repaired[name]
        assert "no plant held" in info["footskate"] and not info["plants"]
        body_joints = _under_root(clean.skeleton)  # (a static world root above may carry the drift)
        moved = np.linalg.norm(joint_world_positions(fixed)[1][:, body_joints]
                               - joint_world_positions(clean)[1][:, body_joints], axis=2)
        assert moved.max() < 0.02  # the clean dance back, within the floor level's reading


def _under_root(sk) -> list[int]:
    """Joints at or below the body's moving root."""
    root = sk.moving_roots[-1]

    def under(j):
        while j >= 0 and j != root:
            j = int(sk.parents[j])
        return j == root

    return [j for j in range(sk.n_joints) if under(j)]


def _foot_failures(report):
    return [f["metric"] for f in report.failures if f["metric"].startswith(FOOT_METRIC_PREFIXES)]


@pytest.mark.parametrize("name", ["drift", "lowered", "drift_held", "lowered_held"])
def test_the_artefact_is_removed_by_the_gates_measure(repaired, name):
    _damaged, _fixed, info = repaired[name]
    assert _foot_failures(info["before_report"])  # the artefact is there...
    assert not _foot_failures(info["report"])      # ...and gone


@pytest.mark.parametrize("name", ["drift", "lowered", "drift_held", "lowered_held"])
def test_the_body_ends_where_the_clean_dance_does(walk, repaired, name):
    clean, _body = walk
    _damaged, fixed, _info = repaired[name]
    root = clean.skeleton.moving_roots[-1]
    end = joint_world_positions(fixed)[1][-1, root] - joint_world_positions(clean)[1][-1, root]
    assert np.linalg.norm(end) <= 0.05


@pytest.mark.parametrize("name", ["drift", "lowered", "drift_held", "lowered_held"])
def test_no_rougher_than_the_input_and_bones_exact(repaired, name):
    damaged, fixed, info = repaired[name]
    s = info["smoothness"]
    assert s["acceleration_m_s2"]["ratio"] <= 1.2 and s["knee_speed_deg_s"]["ratio"] <= 1.2
    sk = damaged.skeleton
    kids = [j for j in range(sk.n_joints) if sk.parents[j] >= 0 and j not in sk.moving_roots]
    par = [int(sk.parents[j]) for j in kids]

    def bones(m):
        p = joint_world_positions(m)[1]
        return np.linalg.norm(p[:, kids] - p[:, par], axis=2)

    np.testing.assert_allclose(bones(fixed), bones(damaged), atol=1e-9)


def test_locked_feet_do_not_turn(repaired):
    _damaged, fixed, info = repaired["drift_held"]
    R = joint_world_positions(fixed)[0]
    n = 0
    for side, leg in anatomy(fixed.skeleton).legs.items():
        for a, b in info["locked"][side]:
            Ra, Rb = R[a - 1:b - 1, leg.ankle], R[a:b, leg.ankle]
            cos = (np.einsum("tab,tab->t", Ra, Rb) - 1.0) / 2.0
            assert np.degrees(np.arccos(np.clip(cos, -1, 1))).max() <= 0.2
            n += b - a
    assert n >= 20  # some steps of the walk's plants are locked


def test_a_clean_clip_with_itself_as_source_is_left_alone(walk):
    clean, body = walk
    fixed, _info = repair(clean, body, sources=[clean], progress=False, dynamics=False)
    moved = np.linalg.norm(joint_world_positions(fixed)[1] - joint_world_positions(clean)[1], axis=2)
    assert moved.max() <= 1e-3


def test_a_drift_the_relative_gate_passes_is_walked_back_against_the_source(walk):
    clean, body = walk
    drifted = drift_root(clean, 0.25, humanoid=body)  # 5 cm by the end: under the gate's notice
    fixed, info = repair(drifted, body, sources=[clean], progress=False, dynamics=False)
    assert info["footskate"].startswith("left alone") and "walked back" in info["footskate"]
    root = clean.skeleton.moving_roots[-1]
    P_fixed, P_drift, P_clean = (joint_world_positions(m)[1] for m in (fixed, drifted, clean))
    assert np.linalg.norm(P_drift[-1, root] - P_clean[-1, root]) > 0.04
    assert np.linalg.norm(P_fixed[-1, root] - P_clean[-1, root]) < 0.005
    # the root only: every joint of the body keeps its place relative to it
    body_joints = _under_root(clean.skeleton)
    rel = lambda P: P[:, body_joints] - P[:, root:root + 1]  # noqa: E731
    np.testing.assert_allclose(rel(P_fixed), rel(P_drift), atol=1e-9)


def test_a_clean_clip_the_gate_passes_is_left_alone_without_sources(walk):
    clean, body = walk
    fixed, info = repair(clean, body, progress=False, dynamics=False)
    assert info["footskate"].startswith("left alone") and info["self_penetration"].startswith("left alone")
    moved = np.linalg.norm(joint_world_positions(fixed)[1] - joint_world_positions(clean)[1], axis=2)
    assert moved.max() <= 1e-3


def test_standing_feet_turn_less_after_the_repair_measured_on_the_output(repaired):
    _damaged, _fixed, info = repaired["drift_held"]
    turns = info["plant_turns"]

    def share(k):
        f = turns[k].values()
        return sum(x["plant_steps_over_0_2_deg"] for x in f) / max(sum(x["plant_steps"] for x in f), 1)

    # the input's flat feet swivel (its drift and capture jitter), the repair's stand still
    # but where a lock is released at a toe-off (issue 18 asks for none: see its note)
    assert share("before") > 0.3 and share("after") < 0.5 * share("before")


def test_leg_ik_turns_the_foot_rigidly(walk):
    clean, _body = walk
    m = clean.with_values(clean.values[:20])
    an = anatomy(m.skeleton)
    legs = {s: (leg.hip, leg.knee, leg.ankle, leg.toe) for s, leg in an.legs.items()}
    turn = np.tile([0.0, 0.0, np.radians(10.0)], (20, 1))  # 10 degrees about the vertical
    out = leg_ik(m, legs, {s: np.zeros((20, 3)) for s in legs}, {"left": turn})
    R0, p0 = joint_world_positions(m)
    R1, p1 = joint_world_positions(out)
    ankle = an.legs["left"].ankle
    rel = np.einsum("tba,tbc->tac", R0[:, ankle], R1[:, ankle])
    # the world turn premultiplies: R1 = Rz(10) R0
    np.testing.assert_allclose(R1[:, ankle], Rotation.from_rotvec(turn).as_matrix() @ R0[:, ankle], atol=1e-9)
    assert np.degrees(Rotation.from_matrix(rel).magnitude()).min() > 9.0
    np.testing.assert_allclose(p1[:, ankle], p0[:, ankle], atol=1e-9)  # the ankle stays
    right = an.legs["right"].ankle
    np.testing.assert_allclose(R1[:, right], R0[:, right], atol=1e-12)


def test_the_smoothness_guard_keeps_the_smoothest_release(walk, repaired, monkeypatch):
    import hhtsim.physics.cleanup as R

    clean, body = walk
    damaged, _fixed, info = repaired["drift_held"]
    monkeypatch.setattr(R, "SMOOTH_LIMIT", 0.0)  # never smooth enough: every half-life is tried
    _fixed2, info2 = repair(damaged, body, sources=[clean], progress=False, dynamics=False, only_failing=False)
    g1, g2 = info["footlock"], info2["footlock"]
    assert g2["rough_ratio"] <= g1["rough_ratio"] + 1e-12
    assert min(abs(g2["release_halflife_s"] - f * RELEASE_HALFLIFE_S) for f in R.HALFLIFE_FACTORS) < 1e-12
