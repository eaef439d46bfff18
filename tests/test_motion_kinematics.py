"""Forward kinematics: hand-computed positions on the fixture, bvhio on every real file."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

import hhtsim
from hhtsim import ParameterError, forward_kinematics, read_bvh
from hhtsim.motion.kinematics import (
    Y_UP_TO_Z_UP,
    global_transforms,
    local_rotations,
    local_translations,
)
from hhtsim.motion.units import skeleton_height

from conftest import real_bvh, real_bvh_params

bvhio = pytest.importorskip("bvhio")

N_SAMPLE_FRAMES = 20

# Hand-computed world positions of tests/fixtures/tiny.bvh in FILE axes and units (cm, Y up).
# Rx, Ry, Rz by +90 deg map: Rx: y->z, z->-y;  Ry: z->x, x->-z;  Rz: x->y, y->-x.
# BVH intrinsic order: a joint with channels "Zrotation Xrotation Yrotation" has R = Rz Rx Ry.
#   Hips OFFSET (0, 90, 0) + additive position channels, Chest OFFSET (0, 10, 0),
#   Arm OFFSET (20, 0, 0), End Site OFFSET (0, 0, 5).
TINY_FILE_POSITIONS = np.array(
    [
        # frame 0: rest pose
        [[0, 90, 0], [0, 100, 0], [20, 100, 0], [20, 100, 5]],
        # frame 1: Hips at (10, 0, -5) + OFFSET, Hips Rz90; Arm Rx90.
        #   Chest = (10,90,-5) + Rz(0,10,0) = (0,90,-5); Arm = Chest + Rz(20,0,0) = (0,110,-5)
        #   End = Arm + Rz Rx (0,0,5) = Arm + Rz(0,-5,0) = Arm + (5,0,0)
        [[10, 90, -5], [0, 90, -5], [0, 110, -5], [5, 110, -5]],
        # frame 2: Chest YXZ = (90, 90, 0): R = Ry Rx.
        #   Arm = (0,100,0) + Ry Rx (20,0,0) = + Ry(20,0,0) = + (0,0,-20)
        #   End = Arm + Ry Rx (0,0,5) = + Ry(0,-5,0) = + (0,-5,0)
        [[0, 90, 0], [0, 100, 0], [0, 100, -20], [0, 95, -20]],
        # frame 3: Hips ZXY = (90, 90, 0): R = Rz Rx; Arm XYZ = (0, 90, 90): R = Ry Rz.
        #   Chest = (0,90,0) + Rz Rx (0,10,0) = + Rz(0,0,10) = + (0,0,10)
        #   Arm = Chest + Rz Rx (20,0,0) = + Rz(20,0,0) = + (0,20,0)
        #   End = Arm + Rz Rx Ry Rz (0,0,5) = Rz Rx Ry(0,0,5) = Rz Rx(5,0,0) = Rz(5,0,0) = (0,5,0)
        [[0, 90, 0], [0, 90, 10], [0, 110, 10], [0, 115, 10]],
    ],
    dtype=float,
)


def _file_to_world_m(p_file_cm: np.ndarray) -> np.ndarray:
    """(x, y, z) cm, Y up -> (x, -z, y) m, Z up (written out, not via hhtsim's matrix)."""
    x, y, z = np.moveaxis(p_file_cm, -1, 0)
    return np.stack([x, -z, y], axis=-1) * 0.01


@pytest.fixture(scope="module")
def tiny(tiny_bvh):
    return read_bvh(tiny_bvh, length_unit_m=0.01)


def test_tiny_fk_exact(tiny):
    pos = forward_kinematics(tiny)
    assert pos.shape == (4, 3, 3)
    np.testing.assert_allclose(pos, _file_to_world_m(TINY_FILE_POSITIONS[:, :3]), rtol=0, atol=1e-9)


def test_tiny_fk_end_sites_exact(tiny):
    pos = forward_kinematics(tiny, end_sites=True)
    assert pos.shape == (4, 4, 3)
    assert tiny.skeleton.end_site_names == ("Arm_End",)
    np.testing.assert_allclose(pos, _file_to_world_m(TINY_FILE_POSITIONS), rtol=0, atol=1e-9)
    np.testing.assert_array_equal(pos[:, :3], forward_kinematics(tiny))


def test_tiny_fk_explicit_numbers(tiny):
    """A few entries spelled out in metres, Z up, so a reader can check them at a glance."""
    pos = forward_kinematics(tiny, end_sites=True)
    np.testing.assert_allclose(pos[0, 3], [0.20, -0.05, 1.00], atol=1e-9)  # End Site, rest
    np.testing.assert_allclose(pos[1, 0], [0.10, 0.05, 0.90], atol=1e-9)  # root moved
    np.testing.assert_allclose(pos[1, 3], [0.05, 0.05, 1.10], atol=1e-9)
    np.testing.assert_allclose(pos[2, 2], [0.00, 0.20, 1.00], atol=1e-9)  # Ry Rx, not Rx Ry
    np.testing.assert_allclose(pos[3, 3], [0.00, -0.10, 1.15], atol=1e-9)


def test_tiny_global_transforms_in_file_frame(tiny):
    R, p = global_transforms(tiny)
    assert R.shape == (4, 3, 3, 3) and p.shape == (4, 3, 3)
    np.testing.assert_allclose(p, TINY_FILE_POSITIONS[:, :3], rtol=0, atol=1e-9)
    Rz = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]])
    Rx = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0.0]])
    Ry = np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0.0]])
    np.testing.assert_allclose(R[1, 2], Rz @ Rx, atol=1e-12)
    np.testing.assert_allclose(R[2, 1], Ry @ Rx, atol=1e-12)
    np.testing.assert_allclose(R[3, 2], Rz @ Rx @ Ry @ Rz, atol=1e-12)
    np.testing.assert_allclose(local_rotations(tiny)[3, 0], Rz @ Rx, atol=1e-12)


def test_tiny_units_scale_fk(tiny_bvh):
    cm = forward_kinematics(read_bvh(tiny_bvh, length_unit_m=0.01))
    one = forward_kinematics(read_bvh(tiny_bvh, length_unit_m=1.0))
    np.testing.assert_allclose(one, cm * 100.0, atol=1e-9)
    np.testing.assert_allclose(one[1, 0], [10, 5, 90], atol=1e-9)


def test_tiny_z_up_file_is_not_turned(tiny_bvh):
    m = read_bvh(tiny_bvh, length_unit_m=0.01, up_axis="Z")
    assert m.skeleton.up_axis == "Z"
    np.testing.assert_allclose(
        forward_kinematics(m, end_sites=True), TINY_FILE_POSITIONS * 0.01, atol=1e-9
    )


def test_tiny_position_channel_modes(tiny_bvh):
    add = read_bvh(tiny_bvh, length_unit_m=1.0, position_channels="add")
    rep = read_bvh(tiny_bvh, length_unit_m=1.0, position_channels="replace")
    assert rep.skeleton.position_replaces_offset.tolist() == [True, False, False]
    assert add.skeleton.position_replaces_offset.tolist() == [False, False, False]
    _, p_add = global_transforms(add)
    _, p_rep = global_transforms(rep)
    np.testing.assert_allclose(p_add, TINY_FILE_POSITIONS[:, :3], atol=1e-9)
    # replace: the root sits at its channels alone; the whole body moves down by the OFFSET
    np.testing.assert_allclose(p_rep, TINY_FILE_POSITIONS[:, :3] - [0, 90, 0], atol=1e-9)
    np.testing.assert_allclose(local_translations(rep)[1, 0], [10, 0, -5], atol=0)
    np.testing.assert_allclose(local_translations(add)[1, 0], [10, 90, -5], atol=0)


def test_fk_does_not_mutate_and_rejects_non_motion(tiny):
    before = tiny.values.copy()
    forward_kinematics(tiny, end_sites=True)
    np.testing.assert_array_equal(tiny.values, before)
    with pytest.raises(ParameterError, match=r"forward_kinematics needs a Motion, got ndarray"):
        forward_kinematics(np.zeros((2, 12)))


def test_y_up_to_z_up_matrix():
    # +90 degrees about X, and (x, y, z) -> (x, -z, y)
    np.testing.assert_array_equal(Y_UP_TO_Z_UP @ [1.0, 2.0, 3.0], [1.0, -3.0, 2.0])
    np.testing.assert_allclose(np.linalg.det(Y_UP_TO_Z_UP), 1.0)


# --------------------------------------------------------------------------------------------
# Real files against bvhio
# --------------------------------------------------------------------------------------------


def _subset_text(text: str, idx: np.ndarray) -> str:
    """The same BVH with only frames ``idx``, cut from the raw text (hhtsim not involved)."""
    lines = text.splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.strip() == "MOTION")
    body = [ln for ln in lines[k + 3:] if ln.strip()]
    return "\n".join(lines[: k + 1] + [f"Frames: {len(idx)}", lines[k + 2]] + [body[i] for i in idx]) + "\n"


def _sample_idx(n_frames: int) -> np.ndarray:
    return np.unique(np.linspace(0, n_frames - 1, N_SAMPLE_FRAMES).round().astype(int))


@lru_cache(maxsize=None)
def _read(path: Path, mode: str = "auto") -> hhtsim.Motion:
    return read_bvh(path, position_channels=mode)


def _bvhio_world_positions(path: Path, idx: np.ndarray, tmp_path: Path) -> tuple[list[str], np.ndarray]:
    sub = tmp_path / f"sub_{path.name}"
    sub.write_text(_subset_text(path.read_bytes().decode("latin-1"), idx))
    root = bvhio.readAsHierarchy(str(sub))
    joints = [j for j, _, _ in root.layout()]
    out = np.empty((len(idx), len(joints), 3))
    for k in range(len(idx)):
        root.loadPose(k)
        for jj, joint in enumerate(joints):
            out[k, jj] = list(joint.PositionWorld)
    return [j.Name for j in joints], out


@pytest.mark.parametrize("path", real_bvh_params())
def test_fk_matches_bvhio(path, tmp_path):
    """hhtsim's file-frame positions equal bvhio's world positions on sampled frames.

    bvhio starts every joint's translation at OFFSET and lets each position channel
    *overwrite* its component (``_deserializeMotion``), i.e. position channels always replace
    OFFSET. So it is compared with hhtsim read with ``position_channels="replace"``. bvhio
    computes in float32 (PyGLM vec3/quat), hence the tolerance of 1e-6 x body height.
    """
    m = _read(path, "replace")
    idx = _sample_idx(m.n_frames)
    names, ref = _bvhio_world_positions(path, idx, tmp_path)
    assert names == list(m.skeleton.joint_names)
    _, p = global_transforms(m.with_values(m.values[idx]))
    height = skeleton_height(m)
    assert height > 0
    err = np.abs(p - ref).max()
    assert err <= 1e-6 * height, f"max |hhtsim - bvhio| = {err:.3g} file units (height {height:.4g})"
    # and forward_kinematics is that, in metres with Z up
    fk = forward_kinematics(m.with_values(m.values[idx]))
    want = ref * m.skeleton.length_unit_m
    want = np.stack([want[..., 0], -want[..., 2], want[..., 1]], axis=-1)
    assert np.abs(fk - want).max() <= 1e-6 * height * m.skeleton.length_unit_m


@pytest.mark.parametrize("path", real_bvh_params())
def test_auto_position_mode_only_differs_from_bvhio_by_root_offset(path):
    """Where auto chooses "add" on a root (the common convention) bvhio, which always
    replaces, misses exactly the root OFFSET: every joint is shifted by it."""
    auto = _read(path)
    rep = _read(path, "replace")
    sk = auto.skeleton
    idx = _sample_idx(auto.n_frames)
    _, p_auto = global_transforms(auto.with_values(auto.values[idx]))
    _, p_rep = global_transforms(rep.with_values(rep.values[idx]))
    shift = np.zeros(3)
    for j in np.flatnonzero(sk.has_position & ~sk.position_replaces_offset):
        assert sk.parents[j] < 0, f"additive position channels on non-root joint {sk.joint_names[j]}"
        shift = sk.offsets[j]
    np.testing.assert_allclose(p_auto - p_rep, np.broadcast_to(shift, p_auto.shape), atol=1e-9)


def test_iclone_005_02_root_offset_is_added():
    path = real_bvh("cmu/005_02.bvh")
    m = _read(path)
    sk = m.skeleton
    root = sk.roots[0]
    assert sk.joint_names[root] == "CC_Base_Hip"
    assert sk.offsets[root][1] == pytest.approx(105.2, abs=0.1)
    assert not sk.position_replaces_offset[root]
    pos = forward_kinematics(m)
    hip_z = pos[:, root, 2]
    assert 0.85 < np.median(hip_z) < 1.15  # hips about a metre up
    low = pos[..., 2].min(axis=1)
    assert -0.05 < np.median(low) < 0.15  # lowest joint near the floor
    # replacing instead would sink the body a metre into the floor
    assert np.median(forward_kinematics(_read(path, "replace"))[..., 2].min(axis=1)) < -0.8


BANDAI = real_bvh_params("bandai/*.bvh")


@pytest.mark.parametrize("path", BANDAI)
def test_bandai_auto_replaces_offsets(path):
    m = _read(path)
    sk = m.skeleton
    assert sk.has_position.all()  # 6 channels on every joint
    non_root = sk.parents >= 0
    assert sk.position_replaces_offset[non_root].all()
    # the channels of non-root joints equal their OFFSET: auto == replace, add doubles bones
    rep = _read(path, "replace")
    np.testing.assert_array_equal(forward_kinematics(m), forward_kinematics(rep))


@pytest.mark.parametrize("path", BANDAI)
def test_bandai_bones_not_doubled_and_feet_on_floor(path):
    m = _read(path)
    sk = m.skeleton
    assert sk.length_unit_m == 0.01
    _, p = global_transforms(m)
    for j in np.flatnonzero(sk.parents >= 1):  # bones below the moving root (Hips)
        bone = np.linalg.norm(p[:, j] - p[:, sk.parents[j]], axis=-1)
        np.testing.assert_allclose(bone, np.linalg.norm(sk.offsets[j]), rtol=1e-6)
    pos = forward_kinematics(m, end_sites=True)
    names = sk.joint_names + sk.end_site_names
    feet = [i for i, n in enumerate(names) if n.startswith(("Foot_", "Toes_"))]
    assert len(feet) >= 4
    foot_z = pos[:, feet, 2]
    assert 0.0 <= foot_z.min() < 0.08  # joint centres a few cm above the sole
    assert np.median(foot_z.min(axis=1)) < 0.08
    head = pos[:, names.index("Head"), 2]
    assert 1.2 < np.median(head) < 1.8

    # the wrong convention doubles every bone: the head ends up near 2.7 m
    add = read_bvh(path, position_channels="add", length_unit_m=0.01)
    head_add = forward_kinematics(add)[:, names.index("Head"), 2]
    assert np.median(head_add) > 2.2


@pytest.mark.parametrize("path", real_bvh_params())
def test_real_fk_invariants(path):
    m = _read(path)
    sk = m.skeleton
    idx = _sample_idx(m.n_frames)
    mm = m.with_values(m.values[idx])
    R, p = global_transforms(mm)
    # world rotations are rotations
    eye = np.broadcast_to(np.eye(3), R.shape)
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), eye, atol=1e-9)
    # a joint without position channels keeps its OFFSET length to its parent in every frame
    for j in np.flatnonzero((sk.parents >= 0) & ~sk.has_position):
        bone = np.linalg.norm(p[:, j] - p[:, sk.parents[j]], axis=-1)
        np.testing.assert_allclose(bone, np.linalg.norm(sk.offsets[j]), rtol=1e-9, atol=1e-9)
    # forward_kinematics == file positions in metres, turned to Z up
    fk = forward_kinematics(mm, end_sites=True)
    J = sk.n_joints
    assert fk.shape == (len(idx), J + sk.end_site_parents.size, 3)
    want = p * sk.length_unit_m
    if sk.up_axis == "Y":
        want = np.stack([want[..., 0], -want[..., 2], want[..., 1]], axis=-1)
    np.testing.assert_allclose(fk[:, :J], want, rtol=0, atol=1e-12 * max(1.0, np.abs(want).max()))
    # End Sites hang at their OFFSET length from their joint
    es = fk[:, J:] - fk[:, sk.end_site_parents]
    np.testing.assert_allclose(
        np.linalg.norm(es, axis=-1),
        np.broadcast_to(np.linalg.norm(sk.end_site_offsets, axis=-1) * sk.length_unit_m, es.shape[:2]),
        rtol=1e-9, atol=1e-12,
    )
