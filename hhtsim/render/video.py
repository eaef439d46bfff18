"""Preview outputs: MP4 videos, contact sheets, side-by-side comparisons, thumbnails.

A motion is replayed on its MuJoCo humanoid (:func:`hhtsim.physics.replay.replay`) and the
replay's geom poses are drawn (:mod:`.scene`, :mod:`.offscreen`), with the findings of a
quality report on top (:mod:`.overlays`). Frames are streamed one at a time to imageio-ffmpeg's
H.264 encoder, so memory stays bounded whatever the clip's length; every output is written to
a temporary file next to it and renamed when complete.
"""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._limits import MAX_FPS, MAX_SHOTS
from .._progress import progress as _progress
from .._validate import check_positive
from ..errors import ParameterError
from ..io.atomic import atomic_path
from ..motion.motion import Motion
from . import compose, offscreen
from .camera import VIEWS, camera_path, facing_direction
from .overlays import GHOST_RGBA, OverlayTrack, overlay_track, plain_track
from .scene import SceneGeometry, floor_extent, geom_poses, scene_geometry

__all__ = [
    "Clip",
    "check_size",
    "prepare_clip",
    "render_comparison",
    "render_contact_sheet",
    "render_frames",
    "render_stacked_sheet",
    "render_thumbnail",
    "render_video",
]

_FACING_S = 1.0  # the facing direction is read from the first second


@dataclass(frozen=True, eq=False)
class Clip:
    """A motion ready to draw.

    Attributes
    ----------
    motion : Motion
    humanoid : Humanoid
        The model it was replayed on.
    geometry : SceneGeometry
        The rendered geoms of ``humanoid.model()``.
    xpos : np.ndarray [shape=(n_frames, n_geoms, 3)]
        Replayed geom centres (columns of ``geometry.geoms``), metres.
    xmat : np.ndarray [shape=(n_frames, n_geoms, 3, 3)]
        Replayed geom rotations.
    root_xyz : np.ndarray [shape=(n_frames, 3)]
        The moving root's body position.
    facing : np.ndarray [shape=(3,)]
        Where the dancer faces at the start.
    overlay : OverlayTrack
        Colours, marks and findings per frame (the model's colours without a report).
    """

    motion: Motion
    humanoid: object
    geometry: SceneGeometry
    xpos: np.ndarray
    xmat: np.ndarray
    root_xyz: np.ndarray
    facing: np.ndarray
    overlay: OverlayTrack

    @property
    def fps(self) -> float:
        return float(self.motion.fps)

    @property
    def n_frames(self) -> int:
        return int(self.motion.n_frames)

    def radii(self) -> np.ndarray:
        return np.asarray(self.humanoid.model().geom_rbound)[self.geometry.geom_ids]

    def poses(self, frame: int) -> np.ndarray:
        return geom_poses(self.xpos[frame], self.xmat[frame])


def check_size(size, *, even: bool = False, what: str = "size") -> tuple[int, int]:
    """(width, height) in pixels, each ``MIN_SIZE_PX``..``MAX_SIZE_PX`` (16..4096; even for
    H.264 when ``even``)."""
    w, h = offscreen._check_size(size)
    if even and (w % 2 or h % 2):
        raise ParameterError(f"{what}={w}x{h}: an MP4 (H.264, yuv420p) needs an even width "
                             "and height")
    return w, h


def _check_options(view: str, backend: str) -> None:
    """Fail before any replay or encoder starts."""
    if view not in VIEWS:
        raise ParameterError(f"unknown view {view!r}; use one of {', '.join(VIEWS)}")
    if backend not in offscreen.BACKENDS:
        raise ParameterError(f"unknown backend {backend!r}; use one of {', '.join(offscreen.BACKENDS)}")


def _check_report(report, motion: Motion, what: str = "report") -> None:
    if report is None:
        return
    if not report.matches(motion):
        fp = getattr(report, "fingerprint", {}) or {}
        made = ""
        if isinstance(fp, dict) and "n_frames" in fp:
            made = f" ({fp.get('n_frames')} frames at {fp.get('fps')} fps)"
        raise ParameterError(
            f"the {what} was made for another motion{made}, not this one ({motion.n_frames} "
            f"frames at {motion.fps:g} fps); run `hhtsim check` on this file for its report")


def _humanoid_for(motion: Motion, humanoid=None):
    from ..physics.mjcf import build_model

    if humanoid is None:
        return build_model(motion.skeleton, reference=motion)
    humanoid.check_motion(motion)
    return humanoid


def prepare_clip(motion: Motion, *, humanoid=None, report=None, progress: bool = True) -> Clip:
    """Replay ``motion`` and gather what drawing it needs.

    Parameters
    ----------
    motion : Motion
    humanoid : Humanoid, optional
        The model to replay on (default: built for the motion's skeleton, fitted to it).
        Give the one the report was made with, so the overlays fit the geometry.
    report : QualityReport, optional
        Findings to draw; must be of this motion (``report.matches(motion)``).
    progress : bool
        Show the replay's progress.

    Returns
    -------
    Clip
    """
    from ..physics.replay import replay

    if not isinstance(motion, Motion):
        raise ParameterError(f"expected a Motion, got {type(motion).__name__}")
    _check_report(report, motion)
    hum = _humanoid_for(motion, humanoid)
    rep = replay(motion, hum, collisions=report is not None, progress=progress)
    geo = scene_geometry(hum.model())
    ids = geo.geom_ids
    sk = hum.skeleton
    from ..physics.anatomy import anatomy

    # the pelvis, not the file's first root: a placeholder root (Bandai's joint_Root) stays at
    # the origin while the dancer walks away from it
    root_body = int(hum.body_ids()[anatomy(sk).pelvis])
    parts = hum.geom_parts
    left = geo.index_of([g for g, p in parts.items() if str(p).startswith("left_")])
    right = geo.index_of([g for g, p in parts.items() if str(p).startswith("right_")])
    xpos = rep.geom_xpos[:, ids]
    head = slice(0, max(1, round(_FACING_S * motion.fps)))
    facing = (facing_direction(xpos[head][:, left].mean(axis=1), xpos[head][:, right].mean(axis=1))
              if left.size and right.size else np.array([0.0, -1.0, 0.0]))
    track = (plain_track(geo, motion.n_frames) if report is None
             else overlay_track(report, hum, geo, rep))
    return Clip(motion=motion, humanoid=hum, geometry=geo, xpos=xpos, xmat=rep.geom_xmat[:, ids],
                root_xyz=rep.body_xpos[:, root_body], facing=facing, overlay=track)


def _check_fps(fps) -> float | None:
    """None, or a frame rate in (0, MAX_FPS] Hz: every output frame is rendered, so 1e6 fps
    would be hours of work for a one-second clip."""
    if fps is None:
        return None
    f = check_positive("fps", fps, unit="Hz")
    if f > MAX_FPS:
        raise ParameterError(f"fps={fps:g} must be <= {MAX_FPS:g} Hz")
    return f


def _schedule(clip: Clip, fps_out: float | None, start_s, end_s):
    """Output times (s) and the source frame of each."""
    fps_out = clip.fps if fps_out is None else _check_fps(fps_out)
    dur = clip.n_frames / clip.fps
    start = 0.0 if start_s is None else float(start_s)
    end = dur if end_s is None else min(float(end_s), dur)
    if not np.isfinite(start) or start < 0:
        raise ParameterError(f"start={start_s} s must be >= 0")
    if not np.isfinite(end):
        raise ParameterError(f"end={end_s} s must be finite")
    if start >= dur:
        raise ParameterError(f"start={start:g} s is past the end of the clip ({dur:.2f} s)")
    if end_s is not None and not end > start:
        raise ParameterError(f"end={end_s} s must be after start={start:g} s")
    n = max(1, int(np.floor((end - start) * fps_out + 1e-9)))
    times = start + np.arange(n) / fps_out
    return times, fps_out


def _frame_at(clip: Clip, t_s: float) -> int:
    return int(np.clip(round(t_s * clip.fps), 0, clip.n_frames - 1))


def _camera(view: str, clips, size, times, fps: float):
    """One camera path over the output times (``fps`` apart), framed on every clip (ghosts
    included)."""
    idx = [np.array([_frame_at(c, t) for t in times]) for c in clips]
    pts = np.concatenate([c.xpos[i] for c, i in zip(clips, idx)], axis=1)
    rad = np.concatenate([c.radii() for c in clips])
    main = clips[0]
    return camera_path(view, pts, rad, main.root_xyz[idx[0]], fps=fps, aspect=size[0] / size[1],
                       facing=main.facing)


def _floor(clips):
    pts = np.concatenate([c.xpos[..., :2].reshape(-1, 2) for c in clips])
    centre, half = floor_extent(pts)
    return centre, half, clips[0].geometry.floor_height_m


def _caption_lines(clip: Clip, frame: int, t_s: float) -> list[str]:
    tr = clip.overlay
    top = f"{t_s:6.2f} s   frame {frame + 1}/{clip.n_frames}"
    if tr.header:
        top += f"   {tr.header}"
    return [top, tr.findings[frame]]


def _open(backend: str, clips, size, antialias: bool = True, profile: bool = False):
    return offscreen.open_backend(backend, models=[c.humanoid.xml for c in clips],
                                  geometries=[c.geometry for c in clips], size=size,
                                  floor=_floor(clips),
                                  samples=offscreen.DEFAULT_SAMPLES if antialias else 0,
                                  profile=profile)


def _spec(clip: Clip, frame: int, t_s: float, cam, k: int, ghost: Clip | None = None,
          actor: int = 0) -> offscreen.FrameSpec:
    """What the backend draws for output frame ``k`` (time ``t_s``) showing ``frame``."""
    actors = [offscreen.ActorPose(actor, clip.poses(frame), clip.overlay.rgba(frame))]
    if ghost is not None:
        g = _frame_at(ghost, t_s)
        actors.append(offscreen.ActorPose(
            actor + 1, ghost.poses(g), np.broadcast_to(GHOST_RGBA, (len(ghost.geometry.geoms), 4)),
            shadow=False))
    return offscreen.FrameSpec(actors=tuple(actors), eye=cam.eye[k], target=cam.target[k],
                               yfov_deg=cam.yfov_deg, markers=clip.overlay.markers(frame))


def render_frames(clip: Clip, *, ghost: Clip | None = None, size=(640, 480), fps=None,
                  start_s=None, end_s=None, view: str = "follow", backend: str = "pyrender",
                  captions: bool = True, antialias: bool = True, timings: dict | None = None):
    """Yield the pictures of a clip, one (height, width, 3) uint8 array per output frame.

    A generator: one frame is in memory at a time. The backend is released when it ends or is
    closed. Parameters as in :func:`render_video`; ``timings`` (a dict, pyrender only) gets
    the backend's phase times and "caption" (seconds, summed).
    """
    size = check_size(size)
    _check_options(view, backend)
    times, fps_out = _schedule(clip, fps, start_s, end_s)
    clips = [clip] + ([ghost] if ghost is not None else [])
    cam = _camera(view, clips, size, times, fps_out)
    be = _open(backend, clips, size, antialias, profile=timings is not None)
    spent = 0.0
    try:
        for k, t in enumerate(times):
            f = _frame_at(clip, t)
            img = be.render(_spec(clip, f, t, cam, k, ghost))
            t0 = time.perf_counter()
            img = compose.caption(img, _caption_lines(clip, f, t)) if captions else np.ascontiguousarray(img)
            spent += time.perf_counter() - t0
            yield img
    finally:
        be.close()
        if timings is not None:
            timings.update(getattr(be, "timings", {}), caption=spent)


def _write_mp4(frames, out_path: Path, size, fps: float, n_frames: int, show: bool) -> Path:
    import imageio_ffmpeg

    with atomic_path(out_path, suffix=".part.mp4") as tmp:
        writer = imageio_ffmpeg.write_frames(
            str(tmp), size, fps=float(fps), codec="libx264", pix_fmt_in="rgb24",
            pix_fmt_out="yuv420p", quality=None, macro_block_size=1, ffmpeg_log_level="error",
            output_params=["-preset", "veryfast", "-crf", "20", "-movflags", "+faststart"])
        try:
            writer.send(None)  # starts ffmpeg: an interrupt from here on kills it
            with _progress(f"render {out_path.name}", total=n_frames, unit="frame", show=show) as bar:
                for img in frames:
                    writer.send(img)
                    bar.update(1)
        except BaseException:
            # the partial video is discarded (atomic_path removes it): kill ffmpeg now instead
            # of waiting for it to encode what it buffered; imageio-ffmpeg kills only when a
            # KeyboardInterrupt is raised inside its generator, a plain close() waits
            frames.close()
            proc = getattr(writer.gi_frame, "f_locals", {}).get("p")  # its ffmpeg Popen
            try:
                writer.throw(KeyboardInterrupt)
            except KeyboardInterrupt:
                pass
            if proc is not None:  # reap the killed ffmpeg (else "subprocess is still running")
                with contextlib.suppress(Exception):
                    proc.wait(timeout=5)
            raise
        finally:
            frames.close()
            writer.close()
    return out_path


def _suffix(path, suffixes, what: str) -> Path:
    p = Path(path)
    if p.suffix.lower() not in suffixes:
        raise ParameterError(f"{what} {path}: use a name ending in {' or '.join(suffixes)}")
    return p


def _ghost_clip(ghost, humanoid, progress: bool):
    if ghost is None or isinstance(ghost, Clip):
        return ghost
    hum = None
    if humanoid is not None:
        try:
            humanoid.check_motion(ghost)
            hum = humanoid
        except ParameterError:
            hum = None
    return prepare_clip(ghost, humanoid=hum, progress=progress)


def render_video(motion, out_path, *, report=None, ghost=None, humanoid=None, size=(640, 480),
                 fps=None, start_s=None, end_s=None, view: str = "follow",
                 backend: str = "pyrender", captions: bool = True, antialias: bool = True,
                 progress: bool = True) -> Path:
    """Render a motion to an MP4 (H.264) file.

    Parameters
    ----------
    motion : Motion or Clip
        What to show (a :class:`Clip` skips the replay).
    out_path : str or Path
        ``.mp4`` file, written atomically.
    report : QualityReport, optional
        Findings to draw (feet, self-penetration, floor marks, caption); of this motion.
    ghost : Motion, optional
        The source motion, drawn as a translucent, non-colliding ghost.
    humanoid : Humanoid, optional
        The model to replay on (default: built for the motion's skeleton).
    size : (int, int)
        Width and height in pixels (even).
    fps : float, optional
        Output frame rate (default: the motion's); frames are the nearest replayed ones.
    start_s, end_s : float, optional
        Time range in seconds from the first frame (default: all).
    view : str
        "follow" (default), "fixed", "front", "side" or "top".
    backend : str
        "pyrender" (trimesh meshes, shadows) or "mujoco" (``mujoco.Renderer``, faster).
    captions : bool
        Time, frame, penalty and findings at the top of each frame.
    antialias : bool
        4x multisampling (pyrender); off is about twice as fast in software GL.
    progress : bool
        Progress of the replay and of the frames.

    Returns
    -------
    Path
    """
    out = _suffix(out_path, (".mp4",), "out_path")
    size = check_size(size, even=True)
    _check_options(view, backend)
    _check_fps(fps)  # before the replay
    clip = motion if isinstance(motion, Clip) else prepare_clip(
        motion, humanoid=humanoid, report=report, progress=progress)
    ghost_clip = _ghost_clip(ghost, clip.humanoid, progress)
    times, fps_out = _schedule(clip, fps, start_s, end_s)
    frames = render_frames(clip, ghost=ghost_clip, size=size, fps=fps_out, start_s=start_s,
                           end_s=end_s, view=view, backend=backend, captions=captions,
                           antialias=antialias)
    return _write_mp4(frames, out, size, fps_out, len(times), progress)


def _write_png(img: np.ndarray, out_path: Path) -> Path:
    from PIL import Image

    with atomic_path(out_path, suffix=".part.png") as tmp:
        Image.fromarray(np.ascontiguousarray(img)).save(tmp, format="PNG", optimize=True)
    return out_path


def _shot_frames(clip: Clip, n_shots: int, start_s, end_s) -> np.ndarray:
    times, _ = _schedule(clip, None, start_s, end_s)
    return np.unique(np.round(np.linspace(_frame_at(clip, times[0]), _frame_at(clip, times[-1]),
                                          n_shots)).astype(int))


def _still(clip: Clip, frames, *, size, view: str, backend: str, ghost: Clip | None = None,
           captions: bool = True):
    """Pictures of chosen frames of a clip (one shared camera framing all of them)."""
    times = np.asarray(frames, float) / clip.fps
    clips = [clip] + ([ghost] if ghost is not None else [])
    # shots far apart: a still camera on each would not follow, so smooth over nothing
    cam = _camera(view, clips, size, times, fps=1e-3 if len(times) > 1 else clip.fps)
    be = _open(backend, clips, size)
    out = []
    try:
        for k, f in enumerate(frames):
            img = be.render(_spec(clip, f, f / clip.fps, cam, k, ghost))
            out.append(compose.caption(img, [clip.overlay.findings[f]]) if captions
                       else np.ascontiguousarray(img))
    finally:
        be.close()
    return out


def render_contact_sheet(motion, out_png, *, n_shots: int = 6, report=None, ghost=None,
                         humanoid=None, size=(240, 320), start_s=None, end_s=None,
                         view: str = "follow", backend: str = "pyrender", columns=None,
                         progress: bool = True) -> Path:
    """A PNG of ``n_shots`` time shots of a motion, in a row (the paper's Fig. 1a).

    Shots are evenly spread over ``[start_s, end_s]`` and labelled with their time; ``size``
    is one shot's (width, height). Other parameters as in :func:`render_video`.
    """
    out = _suffix(out_png, (".png",), "out_png")
    if not (isinstance(n_shots, (int, np.integer)) and 1 <= n_shots <= MAX_SHOTS):
        raise ParameterError(f"n_shots={n_shots} must be an integer from 1 to {MAX_SHOTS}")
    size = check_size(size)
    _check_options(view, backend)
    clip = motion if isinstance(motion, Clip) else prepare_clip(
        motion, humanoid=humanoid, report=report, progress=progress)
    frames = _shot_frames(clip, int(n_shots), start_s, end_s)
    shots = _still(clip, frames, size=size, view=view, backend=backend,
                   ghost=_ghost_clip(ghost, clip.humanoid, progress))
    labels = [f"t = {f / clip.fps:.2f} s" for f in frames]
    return _write_png(compose.sheet(shots, labels, columns=columns), out)


def render_stacked_sheet(motions, labels, out_png, *, n_shots: int = 6, reports=None,
                         humanoid=None, size=(240, 320), start_s=None, end_s=None,
                         view: str = "follow", backend: str = "pyrender",
                         progress: bool = True) -> Path:
    """A PNG of motions one above the other, shot at the same times (source | blend | base).

    Parameters
    ----------
    motions : sequence of Motion or Clip
        1 to 6 motions on one clock (a blend and its dances aligned onto its frames); the
        shots are spread over the first one's span, a shorter motion shows its last frame.
    labels : sequence of str
        One per motion, written on each of its shots beside the time.
    n_shots : int
        Shots per row (1 to ``MAX_SHOTS``).
    reports : sequence of QualityReport or None, optional
        Overlays per motion.
    humanoid : Humanoid, optional
        One body for all (they share a skeleton); default built for the first motion.
    size : (int, int)
        One shot's (width, height) in pixels.

    Other parameters as in :func:`render_contact_sheet`. Each row has its own camera (a
    dance that travels stays in frame); the shots of one column are the same instant.
    """
    out = _suffix(out_png, (".png",), "out_png")
    motions = list(motions)
    if not 1 <= len(motions) <= 6:
        raise ParameterError(f"stack 1 to 6 motions, got {len(motions)}")
    labels = list(labels)
    if len(labels) != len(motions):
        raise ParameterError(f"{len(labels)} labels for {len(motions)} motions")
    if not (isinstance(n_shots, (int, np.integer)) and 1 <= n_shots <= MAX_SHOTS):
        raise ParameterError(f"n_shots={n_shots} must be an integer from 1 to {MAX_SHOTS}")
    reports = list(reports) if reports is not None else [None] * len(motions)
    size = check_size(size)
    _check_options(view, backend)
    clips = []
    for m, r in zip(motions, reports):
        clip = m if isinstance(m, Clip) else prepare_clip(m, humanoid=humanoid, report=r, progress=progress)
        humanoid = humanoid if humanoid is not None else clip.humanoid
        clips.append(clip)
    times = _shot_frames(clips[0], int(n_shots), start_s, end_s) / clips[0].fps
    shots, shot_labels = [], []
    for clip, label in zip(clips, labels):
        frames = np.minimum(np.round(times * clip.fps).astype(int), clip.n_frames - 1)
        shots += _still(clip, frames, size=size, view=view, backend=backend)
        shot_labels += [f"{label}, t = {t:.2f} s" for t in times]
    return _write_png(compose.sheet(shots, shot_labels, columns=len(times)), out)


def _worst_frame(clip: Clip) -> int:
    """The frame with the most findings drawn (the middle one when there are none)."""
    tr = clip.overlay
    score = np.count_nonzero(tr.codes >= 2, axis=1).astype(float)
    if tr.mark_frames.size:
        np.add.at(score, tr.mark_frames, 1.0)
    return int(np.argmax(score)) if score.max() > 0 else clip.n_frames // 2


def render_thumbnail(motion, out_png, *, size=(320, 240), report=None, humanoid=None,
                     frame: int | None = None, view: str = "follow",
                     backend: str = "pyrender", progress: bool = False) -> Path:
    """A small PNG of one frame for batch reports.

    ``frame`` defaults to the frame where the report shows the most findings (so the
    thumbnail shows the problem), else the middle of the clip.
    """
    out = _suffix(out_png, (".png",), "out_png")
    size = check_size(size)
    _check_options(view, backend)
    clip = motion if isinstance(motion, Clip) else prepare_clip(
        motion, humanoid=humanoid, report=report, progress=progress)
    f = _worst_frame(clip) if frame is None else int(frame)
    if not 0 <= f < clip.n_frames:
        raise ParameterError(f"frame={frame} must be in 0..{clip.n_frames - 1}")
    (img,) = _still(clip, [f], size=size, view=view, backend=backend, captions=False)
    return _write_png(img, out)


def render_comparison(motions, labels, out_mp4, *, reports=None, humanoids=None,
                      size=(1280, 480), fps=None, start_s=None, end_s=None, view: str = "follow",
                      backend: str = "pyrender", captions: bool = True, antialias: bool = True,
                      progress: bool = True) -> Path:
    """Motions side by side in one MP4 (e.g. original | blend | repaired).

    Every panel has the same camera (framed on all motions) so positions compare; ``size`` is
    the whole picture, split into equal panels. Times run together; a shorter motion holds its
    last frame. Other parameters as in :func:`render_video`.
    """
    out = _suffix(out_mp4, (".mp4",), "out_mp4")
    motions = list(motions)
    if not 1 <= len(motions) <= 6:
        raise ParameterError(f"compare 1 to 6 motions, got {len(motions)}")
    labels = list(labels) if labels is not None else [f"#{i + 1}" for i in range(len(motions))]
    if len(labels) != len(motions):
        raise ParameterError(f"{len(labels)} labels for {len(motions)} motions")
    reports = list(reports) if reports is not None else [None] * len(motions)
    humanoids = list(humanoids) if humanoids is not None else [None] * len(motions)
    w, h = check_size(size, even=True)
    _check_options(view, backend)
    _check_fps(fps)
    pw = (w // len(motions)) // 2 * 2
    panel = check_size((pw, h), even=True, what="panel size")
    clips = [m if isinstance(m, Clip) else prepare_clip(m, humanoid=hm, report=r, progress=progress)
             for m, r, hm in zip(motions, reports, humanoids)]
    longest = max(clips, key=lambda c: c.n_frames / c.fps)
    times, fps_out = _schedule(longest, fps if fps is not None else clips[0].fps, start_s, end_s)
    cam = _camera(view, clips, panel, times, fps_out)
    total = (pw * len(clips), h)

    def frames():
        be = _open(backend, clips, panel, antialias)
        try:
            for k, t in enumerate(times):
                pics = []
                for i, c in enumerate(clips):
                    f = _frame_at(c, t)
                    img = be.render(_spec(c, f, t, cam, k, actor=i))
                    pics.append(compose.caption(img, _caption_lines(c, f, t)) if captions else img)
                yield compose.side_by_side(pics, labels)
        finally:
            be.close()

    return _write_mp4(frames(), out, total, fps_out, len(times), progress)
