"""Speed of the offscreen previews at 640x480 (prints figures; not a test).

The Perfume model (``../shared/data/perfume/aachan.bvh``, its first ``SECONDS`` seconds; the
built-in demo dance when the data is absent) replayed on the humanoid ``hhtsim check`` uses.
In one run, for both backends, without overlays (model colours, no caption) and with them
(quality-report colours and floor marks, a ghost of ``kashiyuka.bvh``, captions):

1. render only: frames per second of :func:`hhtsim.render.video.render_frames` (GL, read-back,
   captions), and the process's CPU time per frame (all threads: llvmpipe rasterises on every
   core, so CPU time says more than wall time on a busy machine);
2. MP4: frames per second of :func:`hhtsim.render.video.render_video` end to end (the same
   plus H.264 encoding in imageio-ffmpeg's ffmpeg process);
3. the ratio pyrender / mujoco for each;
4. where a pyrender frame's time goes (numpy posing, pyrender + GL calls, rasteriser, resolve
   and read-back, caption, and H.264 encoding alone), with and without 4x multisampling;
5. the starting point: stock pyrender (one node per geom, pyrender's PBR shaders, forward pass
   and colour + depth read-back, 4x multisampling) on the same geoms and camera, in a process
   of its own (deleting a second pyrender renderer would end the EGL display of the first).

The replay and check run once, before timing. Usage: ``python benchmarks/bench_render.py
[SECONDS]`` (default 6).
"""

from __future__ import annotations

import os
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import hhtsim  # noqa: F401  (chooses the GL platform before anything imports OpenGL)

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(os.environ.get("HHTSIM_SHARED_DATA", ROOT.parent / "shared" / "data"))
SIZE = (640, 480)


def _cpu_s() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    c = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime + c.ru_utime + c.ru_stime


def _load(seconds: float):
    from hhtsim.cli._common import load_for_decomposition
    from hhtsim.motion.demo import demo_motion
    from hhtsim.motion.ops import trim

    main, ghost = DATA / "perfume" / "aachan.bvh", DATA / "perfume" / "kashiyuka.bvh"
    if main.is_file():
        m = trim(load_for_decomposition(main, keep_rest_frame=False), 0.0, seconds)
        g = trim(load_for_decomposition(ghost, keep_rest_frame=False), 0.0, seconds) if ghost.is_file() else None
        return f"Perfume aachan.bvh, first {seconds:g} s", m, g
    print(f"(shared data not found at {DATA}: using the built-in demo dance)")
    return f"built-in demo dance, {seconds:g} s", demo_motion(seconds, fps=40.0), \
        demo_motion(seconds, fps=40.0, bpm=100.0, seed=2)


def _render_only(clip, ghost, backend, overlays, antialias=True, timings=None):
    from hhtsim.render.video import render_frames

    frames = render_frames(clip, ghost=ghost if overlays else None, size=SIZE, backend=backend,
                           captions=overlays, antialias=antialias, timings=timings)
    first = next(frames)  # shader compilation, uploads: not timed
    assert first.shape == (SIZE[1], SIZE[0], 3)
    c0, t0, n = _cpu_s(), time.perf_counter(), 0
    for _ in frames:
        n += 1
    wall = time.perf_counter() - t0
    return n / wall, 1000 * (_cpu_s() - c0) / n, n


def _mp4(clip, ghost, backend, overlays, out):
    from hhtsim.render.video import render_video

    c0, t0 = _cpu_s(), time.perf_counter()
    render_video(clip, out, ghost=ghost if overlays else None, size=SIZE, backend=backend,
                 captions=overlays, progress=False)
    wall = time.perf_counter() - t0
    return clip.n_frames / wall, 1000 * (_cpu_s() - c0) / clip.n_frames


def _encode_only(clip, out) -> float:
    """ms per frame for H.264 encoding alone, from frames rendered beforehand."""
    import imageio_ffmpeg

    from hhtsim.render.video import render_frames

    frames = [f for _, f in zip(range(120), render_frames(clip, size=SIZE, captions=False))]
    w = imageio_ffmpeg.write_frames(str(out), SIZE, fps=clip.fps, codec="libx264", quality=None,
                                    macro_block_size=1, ffmpeg_log_level="error",
                                    output_params=["-preset", "veryfast", "-crf", "20"])
    w.send(None)
    t0 = time.perf_counter()
    for f in frames:
        w.send(f)
    w.close()
    return 1000 * (time.perf_counter() - t0) / len(frames)


def _stock(seconds: float) -> None:
    """Frames per second of stock pyrender on the plain clip (run in a child process)."""
    import pyrender

    from hhtsim.physics.check import humanoid_for
    from hhtsim.render import scene as sc
    from hhtsim.render.camera import look_at
    from hhtsim.render.video import _camera, _floor, _frame_at, _schedule, prepare_clip

    _, motion, _ = _load(seconds)
    clip = prepare_clip(motion, humanoid=humanoid_for(motion), progress=False)
    times, fps = _schedule(clip, None, None, None)
    cam = _camera("follow", [clip], SIZE, times, fps)
    scene = pyrender.Scene(bg_color=sc.BACKGROUND, ambient_light=sc.AMBIENT)
    nodes = [scene.add(pyrender.Mesh.from_trimesh(g.mesh, smooth=g.smooth, material=pyrender.MetallicRoughnessMaterial(
        baseColorFactor=tuple(g.rgba)))) for g in clip.geometry.geoms]
    centre, half, z = _floor([clip])
    scene.add(pyrender.Mesh.from_trimesh(sc.floor_mesh(centre, half, z), smooth=False,
                                         material=pyrender.MetallicRoughnessMaterial(
                                             baseColorFactor=sc.FLOOR_TILES[0])))
    for light in sc.LIGHTS:
        pose = np.eye(4)
        pose[:3, 2] = -np.asarray(light.direction)
        scene.add(pyrender.DirectionalLight(intensity=3.0 * light.intensity), pose=pose)
    camera = scene.add(pyrender.PerspectiveCamera(yfov=np.radians(cam.yfov_deg), znear=0.05, zfar=500.0,
                                                  aspectRatio=SIZE[0] / SIZE[1]))
    r = pyrender.OffscreenRenderer(*SIZE)

    def frame(k):
        poses = clip.poses(_frame_at(clip, times[k]))
        for node, pose in zip(nodes, poses):
            scene.set_pose(node, pose)
        scene.set_pose(camera, look_at(cam.eye[k], cam.target[k]))
        return r.render(scene)[0]

    frame(0)
    c0, t0 = _cpu_s(), time.perf_counter()
    for k in range(1, len(times)):
        frame(k)
    n = len(times) - 1
    print(f"{n / (time.perf_counter() - t0):.2f} {1000 * (_cpu_s() - c0) / n:.2f}")


def main() -> None:
    from hhtsim.physics.check import check_motion, humanoid_for
    from hhtsim.render import offscreen
    from hhtsim.render.video import prepare_clip

    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 6.0
    what, motion, ghost_motion = _load(seconds)
    print(f"clip: {what}: {motion.n_frames} frames at {motion.fps:g} fps; {SIZE[0]}x{SIZE[1]}")
    print(f"machine: {os.cpu_count()} cores, GL platform {offscreen.gl_platform()}, load average "
          f"{os.getloadavg()[0]:.2f} at the start")
    body = humanoid_for(motion)
    report = check_motion(motion, body, progress=False, dynamics=False)
    plain = prepare_clip(motion, humanoid=body, progress=False)
    marked = prepare_clip(motion, humanoid=body, report=report, progress=False)
    ghost = prepare_clip(ghost_motion, humanoid=body, progress=False) if ghost_motion is not None else None
    print(f"model: {len(plain.geometry.geoms)} geoms; report: {report.verdict}, "
          f"{int(np.any(marked.overlay.codes == 2, axis=1).sum())} frames with a sliding foot")
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for backend in offscreen.BACKENDS:
            for overlays in (False, True):
                clip = marked if overlays else plain
                fps_r, cpu_r, _ = _render_only(clip, ghost, backend, overlays)
                fps_v, cpu_v = _mp4(clip, ghost, backend, overlays, Path(tmp) / f"{backend}.mp4")
                results[backend, overlays] = (fps_r, fps_v)
                label = "with overlays" if overlays else "plain        "
                print(f"{backend:8s} {label}: render {fps_r:5.1f} fps ({cpu_r:5.1f} ms CPU/frame), "
                      f"MP4 {fps_v:5.1f} fps ({cpu_v:5.1f} ms CPU/frame incl. ffmpeg)")
        for overlays in (False, True):
            (pr, pv), (mr, mv) = results["pyrender", overlays], results["mujoco", overlays]
            print(f"ratio pyrender/mujoco {'with overlays' if overlays else 'plain'}: render "
                  f"{pr / mr:.2f}, MP4 {pv / mv:.2f}")
        print("pyrender frame, with overlays (ms per frame; rasteriser waited for, so the sum "
              "exceeds a pipelined frame):")
        for antialias in (True, False):
            t = {}
            fps, cpu, n = _render_only(marked, ghost, "pyrender", True, antialias=antialias, timings=t)
            frames = t.pop("frames", n) or n
            parts = ", ".join(f"{k} {1000 * v / frames:.1f}" for k, v in t.items())
            print(f"  {'4x MSAA' if antialias else 'no AA  '}: {fps:5.1f} fps ({cpu:5.1f} ms CPU/frame); {parts}")
        print(f"  H.264 encoding alone (libx264 veryfast, crf 20): {_encode_only(plain, Path(tmp) / 'e.mp4'):.1f} "
              "ms per frame (in ffmpeg's process, alongside the rendering)")
    import subprocess

    res = subprocess.run([sys.executable, __file__, "--stock", str(seconds)], capture_output=True,
                         text=True, check=False)
    if res.returncode == 0:
        fps_s, cpu_s = (float(x) for x in res.stdout.split()[-2:])
        pr = results["pyrender", False][0]
        print(f"stock pyrender, plain (render only): {fps_s:5.1f} fps ({cpu_s:5.1f} ms CPU/frame); "
              f"hhtsim's pyrender path {pr / fps_s:.1f}x that")
    else:
        print(f"stock pyrender run failed: {res.stderr.strip().splitlines()[-1:]}")
    print(f"load average {os.getloadavg()[0]:.2f} at the end")
    offscreen.close()


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--stock":
        _stock(float(sys.argv[2]))
    else:
        main()
