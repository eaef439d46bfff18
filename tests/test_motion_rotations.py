"""Rotation conventions: Euler order semantics, quaternion continuity, log/exp, Euler repair."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import hhtsim
from hhtsim import ParameterError
from hhtsim.motion.rotations import (
    euler_to_matrix,
    euler_to_quat,
    geodesic_deg,
    matrix_to_euler,
    quat_conjugate,
    quat_continuous,
    quat_exp,
    quat_log,
    quat_mean,
    quat_multiply,
    quat_to_euler,
    repair_euler,
    slerp_quats,
)

from conftest import real_bvh_params

ORDERS = ["".join(p) for p in itertools.permutations("XYZ")]
HYP = settings(max_examples=60, deadline=None, derandomize=True)


def Rx(deg):
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Ry(deg):
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(deg):
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


AXIS_MATRIX = {"X": Rx, "Y": Ry, "Z": Rz}


def explicit_bvh_matrix(angles, order):
    """BVH semantics: channels applied intrinsically in file order, R = R_1 @ R_2 @ R_3."""
    R = np.eye(3)
    for axis, a in zip(order, angles):
        R = R @ AXIS_MATRIX[axis](a)
    return R


def quat_matrix(q):
    """Rotation matrix of a scalar-last unit quaternion (x, y, z, w), written out."""
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


angle = st.floats(-720.0, 720.0, allow_nan=False)
euler3 = st.tuples(angle, angle, angle)
# away from gimbal lock and from the +-180 seam, Euler angles round-trip exactly
canonical = st.tuples(
    st.floats(-179.0, 179.0), st.floats(-89.0, 89.0), st.floats(-179.0, 179.0)
)


# --------------------------------------------------------------------------------------------
# Euler conventions
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("order", ORDERS)
@HYP
@given(e=euler3)
def test_euler_matrix_is_intrinsic_in_channel_order(order, e):
    np.testing.assert_allclose(euler_to_matrix(np.array(e), order), explicit_bvh_matrix(e, order), atol=1e-12)


@pytest.mark.parametrize("order", ORDERS)
def test_euler_order_matters(order):
    e = np.array([30.0, 40.0, 50.0])
    R = euler_to_matrix(e, order)
    reversed_ = np.eye(3)
    for axis, a in zip(order, e):
        reversed_ = AXIS_MATRIX[axis](a) @ reversed_  # extrinsic: the wrong convention
    assert np.abs(R - reversed_).max() > 0.1
    np.testing.assert_allclose(R, explicit_bvh_matrix(e, order), atol=1e-12)


def test_single_axis_right_handed():
    np.testing.assert_allclose(euler_to_matrix([90, 0, 0], "ZXY") @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(euler_to_matrix([0, 90, 0], "ZXY") @ [0, 1, 0], [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(euler_to_matrix([0, 0, 90], "ZXY") @ [0, 0, 1], [1, 0, 0], atol=1e-15)


@pytest.mark.parametrize("order", ORDERS)
@HYP
@given(e=euler3)
def test_euler_quat_consistent_scalar_last(order, e):
    q = euler_to_quat(np.array(e), order)
    assert q.shape == (4,)
    assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(quat_matrix(q), explicit_bvh_matrix(e, order), atol=1e-12)


@pytest.mark.parametrize("order", ORDERS)
@HYP
@given(e=euler3)
def test_euler_quat_euler_same_rotation(order, e):
    e = np.array(e)
    back = quat_to_euler(euler_to_quat(e, order), order)
    np.testing.assert_allclose(euler_to_matrix(back, order), euler_to_matrix(e, order), atol=1e-9)
    back_m = matrix_to_euler(euler_to_matrix(e, order), order)
    np.testing.assert_allclose(euler_to_matrix(back_m, order), euler_to_matrix(e, order), atol=1e-9)


@pytest.mark.parametrize("order", ORDERS)
@HYP
@given(e=canonical)
def test_euler_round_trip_exact_in_canonical_range(order, e):
    e = np.array(e)
    np.testing.assert_allclose(quat_to_euler(euler_to_quat(e, order), order), e, atol=1e-7)
    np.testing.assert_allclose(matrix_to_euler(euler_to_matrix(e, order), order), e, atol=1e-7)


@pytest.mark.parametrize("order", ORDERS)
def test_vectorised_over_leading_axes(order, rng):
    e = rng.uniform(-180, 180, size=(5, 4, 3))
    R = euler_to_matrix(e, order)
    q = euler_to_quat(e, order)
    assert R.shape == (5, 4, 3, 3) and q.shape == (5, 4, 4)
    np.testing.assert_allclose(R[2, 3], explicit_bvh_matrix(e[2, 3], order), atol=1e-12)
    assert quat_to_euler(q, order).shape == (5, 4, 3)
    assert matrix_to_euler(R, order).shape == (5, 4, 3)


@pytest.mark.parametrize("bad", ["XYX", "ZX", "xyz", "ABC", "XYZW"])
def test_bad_order(bad):
    with pytest.raises(ParameterError, match=r"must be a permutation of 'XYZ'"):
        euler_to_matrix(np.zeros(3), bad)


def test_gimbal_lock_still_exact():
    e = np.array([[30.0, 90.0, 10.0], [-20.0, -90.0, 45.0]])
    for order in ORDERS:
        back = quat_to_euler(euler_to_quat(e, order), order)
        np.testing.assert_allclose(euler_to_matrix(back, order), euler_to_matrix(e, order), atol=1e-9)


# --------------------------------------------------------------------------------------------
# Quaternions
# --------------------------------------------------------------------------------------------


def _random_quats(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def test_quat_multiply_matches_matrices(rng):
    a, b = _random_quats(rng, 20), _random_quats(rng, 20)
    ab = quat_multiply(a, b)
    for k in range(20):
        np.testing.assert_allclose(quat_matrix(ab[k]), quat_matrix(a[k]) @ quat_matrix(b[k]), atol=1e-12)
    np.testing.assert_allclose(quat_multiply(a, quat_conjugate(a)), np.tile([0, 0, 0, 1.0], (20, 1)), atol=1e-12)


def _smooth_track(rng, T=200, J=3):
    """(T, J, 4) a smooth rotation track (random axes turning several full turns)."""
    axis = rng.normal(size=(J, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    theta = np.linspace(0, 5 * np.pi, T)[:, None] * rng.uniform(0.5, 1.0, size=J)
    rv = theta[..., None] * axis
    return quat_exp(rv), rv


def test_quat_continuous_removes_sign_flips(rng):
    q, _ = _smooth_track(rng)
    flips = np.where(rng.random(q.shape[:2]) < 0.4, -1.0, 1.0)
    flips[0] = 1.0
    noisy = q * flips[..., None]
    assert np.any(np.sum(noisy[1:] * noisy[:-1], axis=-1) < 0)
    fixed = quat_continuous(noisy)
    np.testing.assert_allclose(fixed, q, atol=1e-12)
    assert np.all(np.sum(fixed[1:] * fixed[:-1], axis=-1) > 0)
    # the same rotations: only signs changed
    np.testing.assert_allclose(np.abs(fixed), np.abs(noisy), atol=0)


def test_quat_continuous_keeps_first_sample_and_axis_argument(rng):
    q, _ = _smooth_track(rng, T=50, J=2)
    flips = np.where(rng.random(q.shape[:2]) < 0.5, -1.0, 1.0)
    noisy = q * flips[..., None]
    fixed = quat_continuous(noisy)
    np.testing.assert_array_equal(fixed[0], noisy[0])
    # time on axis 1 instead of 0
    fixed_t1 = quat_continuous(np.swapaxes(noisy, 0, 1), axis=1)
    np.testing.assert_allclose(np.swapaxes(fixed_t1, 0, 1), fixed, atol=0)
    before = noisy.copy()
    quat_continuous(noisy)
    np.testing.assert_array_equal(noisy, before)  # input not mutated


@HYP
@given(rv=arrays(np.float64, (8, 3), elements=st.floats(-3.6, 3.6)))
def test_quat_log_exp_inverse(rv):
    """log(exp(r)) == r for |r| < 2 pi, angles above pi included."""
    norms = np.linalg.norm(rv, axis=-1)
    rv = rv[(norms < 2 * np.pi - 1e-3)]
    q = quat_exp(rv)
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1.0, atol=1e-12)
    np.testing.assert_allclose(quat_log(q), rv, atol=1e-9)
    np.testing.assert_allclose(quat_exp(quat_log(q)), q, atol=1e-12)


def test_quat_log_continuous_past_pi(rng):
    q, rv = _smooth_track(rng, T=400, J=1)
    # keep one turn (angles 0 .. 2 pi) where the rotation vector is continuous
    keep = np.linalg.norm(rv[:, 0], axis=-1) < 2 * np.pi - 1e-3
    q, rv = q[keep], rv[keep]
    assert np.linalg.norm(rv, axis=-1).max() > 1.5 * np.pi
    scrambled = q * np.where(rng.random(q.shape[:2]) < 0.5, -1.0, 1.0)[..., None]
    scrambled[0] = q[0]
    log = quat_log(quat_continuous(scrambled))
    np.testing.assert_allclose(log, rv, atol=1e-9)
    assert np.abs(np.diff(log, axis=0)).max() < 0.1  # no jump at pi


def test_quat_log_matches_scipy_for_w_positive(rng):
    from scipy.spatial.transform import Rotation

    q = _random_quats(rng, 100)
    q[q[:, 3] < 0] *= -1
    np.testing.assert_allclose(quat_log(q), Rotation.from_quat(q).as_rotvec(), atol=1e-12)


def test_quat_log_exp_near_identity():
    rv = np.array([[1e-13, 0, 0], [0, -3e-10, 2e-10], [0, 0, 0]])
    np.testing.assert_allclose(quat_log(quat_exp(rv)), rv, atol=1e-20, rtol=1e-9)
    np.testing.assert_allclose(quat_exp(np.zeros(3)), [0, 0, 0, 1], atol=0)


def test_geodesic_and_mean(rng):
    a = euler_to_quat([0.0, 0.0, 0.0], "XYZ")
    b = euler_to_quat([0.0, 0.0, 30.0], "XYZ")
    assert geodesic_deg(a, b) == pytest.approx(30.0, abs=1e-9)
    assert geodesic_deg(a, -b) == pytest.approx(30.0, abs=1e-9)  # sign-invariant
    qs = euler_to_quat(np.array([[0, 0, 20.0], [0, 0, -20.0]]), "XYZ")
    qs[1] *= -1
    assert geodesic_deg(quat_mean(qs), a) == pytest.approx(0.0, abs=1e-6)


def test_slerp_hits_samples_and_midpoint():
    q = euler_to_quat(np.array([[0, 0, 0.0], [0, 0, 90.0], [0, 0, 180.0]]), "XYZ")[:, None]
    q[1] *= -1  # a sign flip must not matter
    t = np.array([0.0, 1.0, 2.0])
    out = slerp_quats(q, t, np.array([0.0, 0.5, 1.0, 1.5, 2.0]))
    want = euler_to_quat(np.array([[0, 0, a] for a in (0, 45, 90, 135, 180.0)]), "XYZ")[:, None]
    np.testing.assert_allclose(geodesic_deg(out, want), 0.0, atol=1e-6)


# --------------------------------------------------------------------------------------------
# Euler repair
# --------------------------------------------------------------------------------------------


def _wrap(e):
    return (e + 180.0) % 360.0 - 180.0


def _twin(e):
    return e * np.array([1.0, -1.0, 1.0]) + 180.0  # (a + 180, 180 - b, c + 180)


@pytest.mark.parametrize("order", ORDERS)
def test_repair_euler_removes_wraps_and_twin_flips(order, rng):
    T = 300
    t = np.linspace(0, 1, T)
    smooth = np.stack(
        [-100 + 400 * t, 60 * np.sin(2 * np.pi * 1.5 * t), 170 + 200 * np.sin(2 * np.pi * t)], axis=-1
    )
    assert np.abs(np.diff(smooth, axis=0)).max() < 10.0
    corrupted = _wrap(smooth)
    twin_frames = rng.random(T) < 0.3
    twin_frames[0] = False
    corrupted[twin_frames] = _wrap(_twin(corrupted[twin_frames]))
    corrupted += 360.0 * rng.integers(-2, 3, size=(T, 3)) * (rng.random((T, 3)) < 0.2)
    corrupted[0] = smooth[0]
    # the corruption changes angles (big jumps), not rotations
    assert np.abs(np.diff(corrupted, axis=0)).max() > 170.0
    np.testing.assert_allclose(euler_to_matrix(corrupted, order), euler_to_matrix(smooth, order), atol=1e-9)

    before = corrupted.copy()
    fixed = repair_euler(corrupted)
    np.testing.assert_array_equal(corrupted, before)  # input not mutated
    # every frame is the same rotation as the input frame
    np.testing.assert_allclose(euler_to_matrix(fixed, order), euler_to_matrix(corrupted, order), atol=1e-9)
    # and the sequence is the smooth one again: no 360 wraps, no twin flips
    np.testing.assert_allclose(fixed, smooth, atol=1e-9)
    assert np.abs(np.diff(fixed, axis=0)).max() < 10.0


def test_repair_euler_many_joints(rng):
    T, J = 120, 4
    t = np.linspace(0, 1, T)[:, None]
    smooth = np.stack(
        [
            300 * t * rng.uniform(-1, 1, J),
            50 * np.sin(2 * np.pi * t * rng.uniform(0.5, 2, J)),
            -250 * t * rng.uniform(-1, 1, J) + 120,
        ],
        axis=-1,
    )
    corrupted = _wrap(smooth)
    mask = rng.random((T, J)) < 0.25
    mask[0] = False
    corrupted[mask] = _wrap(_twin(corrupted[mask]))
    corrupted[0] = smooth[0]
    fixed = repair_euler(corrupted)
    assert fixed.shape == (T, J, 3)
    np.testing.assert_allclose(euler_to_matrix(fixed, "ZXY"), euler_to_matrix(corrupted, "ZXY"), atol=1e-9)
    np.testing.assert_allclose(fixed, smooth, atol=1e-9)


@pytest.mark.parametrize("path", real_bvh_params())
def test_repair_euler_on_real_files(path):
    """Same rotation in every frame; no frame-to-frame step of more than 180 degrees left
    (the raw files hold +-360 wraps and twin flips: Perfume, Bandai, 131_01, salsa)."""
    m = hhtsim.read_bvh(path)
    sk = m.skeleton
    joints = np.flatnonzero(sk.has_rotation)
    e = np.stack([m.values[:, sk.rotation_columns[j]] for j in joints], axis=1)
    fixed = repair_euler(e)
    assert fixed.shape == e.shape
    for k, j in enumerate(joints):
        order = sk.rotation_orders[j]
        np.testing.assert_allclose(
            euler_to_matrix(fixed[:, k], order), euler_to_matrix(e[:, k], order), atol=1e-9
        )
    np.testing.assert_array_equal(fixed[0], e[0])
    # frame 0 of Perfume / salsa is a T-pose far from frame 1: judge steps after it
    step = np.abs(np.diff(fixed[1:], axis=0)).max(axis=-1)
    assert step.max() < 180.0, f"{(step >= 180).sum()} steps of >= 180 degrees remain"


def test_repair_euler_short_input():
    one = np.array([[10.0, 20.0, 30.0]])
    np.testing.assert_array_equal(repair_euler(one), one)
    assert repair_euler(one) is not one
