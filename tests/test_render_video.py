"""Outputs: MP4s that decode with the expected frames and size, contact sheets, comparisons,
thumbnails, ghosts; written atomically."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from hhtsim.errors import ParameterError
from hhtsim.motion.demo import demo_motion
from hhtsim.render import video

SIZE = (128, 96)


@pytest.fixture(scope="module")
def motion():
    return demo_motion(1.0, fps=30.0)


@pytest.fixture(scope="module")
def clip(motion):
    return video.prepare_clip(motion, progress=False)


def _decode(path):
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    w, h = meta["size"]
    frames = [np.frombuffer(f, np.uint8).reshape(h, w, 3) for f in reader]
    return meta, frames


def test_mp4_decodes_with_the_expected_frames_and_size(clip, tmp_path):
    out = video.render_video(clip, tmp_path / "a.mp4", size=SIZE, progress=False)
    meta, frames = _decode(out)
    assert tuple(meta["size"]) == SIZE
    assert meta["fps"] == pytest.approx(30.0)
    assert len(frames) == clip.n_frames
    assert all(f.std() > 10 for f in frames), "blank frames"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.mp4"], "temporary files left"


def test_fps_and_time_range_choose_the_frames(clip, tmp_path):
    out = video.render_video(clip, tmp_path / "b.mp4", size=SIZE, fps=12, start_s=0.25,
                             end_s=0.75, captions=False, progress=False)
    meta, frames = _decode(out)
    assert meta["fps"] == pytest.approx(12.0)
    assert len(frames) == 6  # 0.5 s at 12 fps
    times, fps = video._schedule(clip, 12, 0.25, 0.75)
    assert fps == 12 and times[0] == 0.25 and [video._frame_at(clip, t) for t in times][:2] == [8, 10]


def test_the_picture_changes_as_the_dancer_moves(clip):
    a, b = list(video.render_frames(clip, size=SIZE, captions=False, end_s=1.0))[::15][:2]
    assert np.abs(a.astype(int) - b.astype(int)).mean() > 0.5


def test_contact_sheet_has_six_labelled_shots_in_a_row(clip, tmp_path):
    out = video.render_contact_sheet(clip, tmp_path / "sheet.png", size=(60, 80), progress=False)
    img = np.asarray(Image.open(out))
    gap = 4
    assert img.shape == (80, 6 * 60 + 5 * gap, 3)
    shots = [img[:, k * (60 + gap): k * (60 + gap) + 60] for k in range(6)]
    assert all(s.std() > 10 for s in shots)
    assert np.all(img[:, 60:60 + gap] == 255), "white gaps between shots"
    frames = video._shot_frames(clip, 6, None, None)
    assert frames[0] == 0 and frames[-1] == clip.n_frames - 1 and len(frames) == 6


def test_stacked_sheet_shows_each_motion_in_its_row_at_the_same_times(motion, tmp_path):
    """source | blend | base, one row each, the columns one instant; a shorter motion holds
    its last frame; wrong labels are refused and leave no file."""
    still = motion.replace(values=np.repeat(motion.values[:1], motion.n_frames, axis=0))
    shorter = demo_motion(0.5, fps=30.0, bpm=90.0)
    out = video.render_stacked_sheet([motion, still, shorter], ["source", "result", "base"],
                                     tmp_path / "stack.png", n_shots=4, size=(60, 80), progress=False)
    img = np.asarray(Image.open(out))
    gap = 4
    assert img.shape == (3 * 80 + 2 * gap, 4 * 60 + 3 * gap, 3)
    rows = [img[r * (80 + gap): r * (80 + gap) + 80] for r in range(3)]
    shot = [[row[:, k * (60 + gap): k * (60 + gap) + 60].astype(int) for k in range(4)] for row in rows]
    # the moving dance changes along its row; the still one does not
    assert np.abs(shot[0][0] - shot[0][3]).mean() > 1.0
    assert np.abs(shot[1][0][:60] - shot[1][3][:60]).mean() < np.abs(shot[0][0][:60] - shot[0][3][:60]).mean()
    with pytest.raises(ParameterError, match="labels"):
        video.render_stacked_sheet([motion], ["a", "b"], tmp_path / "bad.png", progress=False)
    assert not (tmp_path / "bad.png").exists()


def test_thumbnail_and_comparison(motion, clip, tmp_path):
    thumb = video.render_thumbnail(clip, tmp_path / "t.png", size=(64, 48))
    assert Image.open(thumb).size == (64, 48)
    slower = demo_motion(0.5, fps=30.0, bpm=90.0)
    out = video.render_comparison([clip, slower], ["blend", "other"], tmp_path / "c.mp4",
                                  size=(160, 60), progress=False)
    meta, frames = _decode(out)
    assert tuple(meta["size"]) == (160, 60)
    assert len(frames) == clip.n_frames  # the longer clip sets the length
    left, right = frames[-1][:, :80], frames[-1][:, 80:]
    assert left.std() > 10 and right.std() > 10


def test_ghost_is_drawn_translucent_blue(clip):
    ghost = demo_motion(1.0, fps=30.0, bpm=80.0, seed=3)
    gclip = video.prepare_clip(ghost, progress=False)
    (plain,) = list(video.render_frames(clip, size=SIZE, captions=False, end_s=1 / 30))
    (with_ghost,) = list(video.render_frames(clip, ghost=gclip, size=SIZE, captions=False,
                                             end_s=1 / 30))
    diff = with_ghost.astype(int) - plain.astype(int)
    changed = np.abs(diff).sum(axis=2) > 20
    assert changed.mean() > 0.01
    assert diff[changed][:, 2].mean() > diff[changed][:, 0].mean(), "the ghost tints blue"


def test_bad_requests_are_clear_and_leave_no_file(clip, tmp_path):
    with pytest.raises(ParameterError, match="even width"):
        video.render_video(clip, tmp_path / "odd.mp4", size=(127, 96), progress=False)
    with pytest.raises(ParameterError, match="unknown view 'sky'"):
        video.render_video(clip, tmp_path / "v.mp4", size=SIZE, view="sky", progress=False)
    with pytest.raises(ParameterError, match="past the end"):
        video.render_video(clip, tmp_path / "s.mp4", size=SIZE, start_s=5.0, progress=False)
    with pytest.raises(ParameterError, match="ending in .mp4"):
        video.render_video(clip, tmp_path / "x.avi", size=SIZE, progress=False)
    with pytest.raises(ParameterError, match="size=0x96"):
        video.render_contact_sheet(clip, tmp_path / "z.png", size=(0, 96), progress=False)
    with pytest.raises(ParameterError, match="unknown backend"):
        video.render_thumbnail(clip, tmp_path / "b.png", backend="vulkan")
    assert list(tmp_path.iterdir()) == []


def test_memory_stays_bounded_whatever_the_length(clip):
    """Frames are made one at a time: 10 more frames keep no more Python memory."""
    import itertools
    import tracemalloc

    w, h = 160, 120
    frame = w * h * 3
    frames = video.render_frames(clip, size=(w, h), end_s=0.5)
    next(frames), next(frames)  # backend built, programs compiled
    tracemalloc.start()
    for _ in itertools.islice(frames, 3):
        pass
    held3, peak3 = tracemalloc.get_traced_memory()
    tracemalloc.reset_peak()
    n = 3 + sum(1 for _ in frames)
    held13, peak13 = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert n == 13
    assert held13 - held3 < 2 * frame, (held3, held13)  # 10 frames kept would be 580 kB
    assert peak13 < peak3 + 2 * frame, (peak3, peak13)


def test_follow_camera_follows_the_pelvis_not_a_placeholder_root():
    """A Bandai rig's joint_Root stays at the origin while the dancer walks away from it: the
    followed root is the pelvis."""
    from conftest import real_bvh

    import hhtsim

    m = hhtsim.drop_rest_frame(hhtsim.read_bvh(real_bvh("bandai/dataset-1_walk_normal_001.bvh")))
    c = video.prepare_clip(m, progress=False)
    assert np.ptp(c.root_xyz[:, :2], axis=0).max() > 1.0  # the walk travels metres
