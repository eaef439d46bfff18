"""Issue 15: every size-like flag and scenario key has a bound checked before any work, a
request that would not fit in memory says how much it needs, overflowed signals give a
ParameterError, and an interrupted render exits promptly without a partial file."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from hhtsim import _limits
from hhtsim.cli import main
from hhtsim.errors import ParameterError
from hhtsim.io.bvh import write_bvh
from hhtsim.io.scenario import scenario_toml
from hhtsim.motion.demo import demo_motion

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def clip(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("bounds")
    path = d / "dance.bvh"
    write_bvh(demo_motion(1.0, fps=30.0), path)
    return path


def _error(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "Traceback" not in err, err
    return err


# ------------------------------------------------------------------------ command-line flags

@pytest.mark.parametrize("argv, needle", [
    (["decompose", "{clip}", "--dirs", "1000000000", "-o", "{out}/x.npz"],
     "argument --dirs: 1000000000: must be <= 4096"),
    (["decompose", "{clip}", "--method", "eemd", "--trials", "1000000000", "-o", "{out}/x.npz"],
     "argument --trials: 1000000000: must be <= 10000"),
    (["analyze", "{clip}", "--dirs", "99999", "-o", "{out}/an"], "argument --dirs: 99999: must be <= 4096"),
    (["render", "{clip}", "-o", "{out}/a.mp4", "--fps", "1000000"], "argument --fps: 1000000: must be <= 1000"),
    (["render", "{clip}", "-o", "{out}/a.mp4", "--fps", "inf"], "argument --fps: inf: must be a finite number"),
    (["render", "{clip}", "-o", "{out}/a.png", "--shots", "1000"], "argument --shots: 1000: must be <= 64"),
    (["render", "{clip}", "-o", "{out}/a.mp4", "--size", "100000x480"], "width and height must be 16 to 4096"),
    (["render", "{clip}", "-o", "{out}/a.mp4", "--end", "1e9"], "argument --end: 1e9: must be <= 3600"),
    (["render", "{clip}", "-o", "{out}/a.mp4", "--start", "1e9"], "argument --start: 1e9: must be <= 3600"),
    (["batch", "{clip}", "-o", "{out}/b", "--workers", "1000000"], "argument --workers: 1000000: must be <= 1024"),
    (["batch", "{clip}", "-o", "{out}/b", "--retries", "1000000"], "argument --retries: 1000000: must be <= 100"),
    (["batch", "{clip}", "-o", "{out}/b", "--connect-timeout", "1e9"], "argument --connect-timeout: 1e9: must be <= 3600"),
    (["batch", "{scen}", "-o", "{out}/b", "--memory-per-worker", "100000TB"], "--memory-per-worker 100000TB: more than this machine's memory"),
])
def test_size_flags_are_bounded_before_any_work(clip, tmp_path, capsys, argv, needle):
    out = tmp_path / "out"
    scen = tmp_path / "mini.toml"
    scen.write_text(scenario_toml(_scenario(clip)))
    argv = [a.format(clip=clip, out=out, scen=scen) for a in argv]
    t0 = time.monotonic()
    err = _error(capsys, argv)
    assert needle in err
    assert time.monotonic() - t0 < 10
    assert not out.exists()  # no (empty) output folder left behind


def test_dirs_that_do_not_fit_in_memory_say_how_much_they_need(clip, tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(_limits, "available_memory", lambda: 2**30)  # a 1 GiB machine
    long = tmp_path / "long.bvh"
    write_bvh(demo_motion(60.0, fps=120.0), long)
    out = tmp_path / "x.npz"
    err = _error(capsys, ["decompose", str(long), "--dirs", "4096", "-o", str(out)])
    assert "--dirs 4096: needs about" in err and "of memory (this machine has 1 GiB free); use --dirs <=" in err
    assert not out.exists()


def test_memory_estimate_of_memd():
    # T x C x K: 1e5 frames, 80 channels, 4096 directions is about 12 GiB of projections
    need = _limits.memd_bytes(100_000, 80, 4096)
    assert 10 * 2**30 < need < 20 * 2**30
    assert _limits.format_bytes(1.06 * 2**40) == "1.06 TiB"


def test_sweep_grid_size_is_bounded(clip, tmp_path, capsys):
    base = tmp_path / "base.toml"
    base.write_text(scenario_toml(_scenario(clip)))
    a = ",".join(str(i) for i in range(101))
    b = ",".join(str(i / 100) for i in range(1, 101))
    out = tmp_path / "sweep"
    err = _error(capsys, ["sweep", str(base), "--grid", f"decomposition.seed={a}",
                          "--grid", f"operations[0].gain={b}", "-o", str(out)])
    assert "--grid: the grid has 101 x 100 = 10100 points; at most 10000" in err
    assert not out.exists()


# ------------------------------------------------------------------------------ scenarios

def _scenario(clip: Path, **changes) -> dict:
    d = {
        "inputs": {"a": {"file": str(clip)}},
        "decomposition": {"method": "na-memd", "joints": "root"},
        "operations": [{"op": "gain", "gain": 1.5, "imfs": "all"}],
        "output": {"skeleton": "a"},
    }
    for path, value in changes.items():
        node = d
        keys = path.split(".")
        for k in keys[:-1]:
            node = node[int(k)] if k.isdigit() else node.setdefault(k, {})
        node[keys[-1]] = value
    return d


@pytest.mark.parametrize("change, needle", [
    ({"output.fps": 1e9}, "[output] fps = 1000000000.0 must be <= 1000"),
    ({"decomposition.n_dirs": 1000000000}, "[decomposition] n_dirs = 1000000000 must be <= 4096"),
    ({"decomposition.max_imfs": 1000000000}, "[decomposition] max_imfs = 1000000000 must be <= 64"),
    ({"decomposition.method": "eemd", "decomposition.options": {"trials": 1000000000}},
     "[decomposition.options] trials = 1000000000 must be <= 10000"),
    ({"decomposition.options": {"noise_channels": 100000}},
     "[decomposition.options] noise_channels = 100000 must be <= 64"),
    ({"operations.0.gain": 1e300}, "[operations[0]] gain = 1e+300: |gain| must be <= 1000"),
    ({"inputs.a.max_duration_s": 1e9}, "[inputs.a] max_duration_s = 1000000000.0 must be <= 3600"),
    ({"align.crossfade_s": 1e9}, "[align] crossfade_s = 1000000000.0 must be <= 3600"),
    ({"inputs.a.beats": {"source": "fixed", "bpm": 1e9}}, "[inputs.a.beats] bpm = 1000000000.0 must be <= 600"),
    ({"inputs.a.scale": 1e300}, "[inputs.a] scale = 1e+300 must be <= 1000"),
])
def test_scenario_size_keys_are_bounded_before_any_work(clip, tmp_path, capsys, change, needle):
    scen = tmp_path / "mini.toml"
    scen.write_text(scenario_toml(_scenario(clip, **change)))
    out = tmp_path / "out"
    t0 = time.monotonic()
    err = _error(capsys, ["blend", str(scen), "-o", str(out), "--no-cache"])
    assert needle in err and "mini.toml" in err
    assert time.monotonic() - t0 < 10
    assert not out.exists()


# ------------------------------------------------------------------------ library entry points

def test_library_entry_points_check_their_bounds():
    import hhtsim
    from hhtsim.hht.emd import EMDConfig
    from hhtsim.render.video import _check_fps

    x = np.random.default_rng(0).standard_normal((200, 3))
    with pytest.raises(ParameterError, match=r"n_dirs=1000000000 must be an integer in \[1, 4096\]"):
        hhtsim.memd(x, n_dirs=10**9)
    with pytest.raises(ParameterError, match=r"n_dirs=1000000000"):
        hhtsim.na_memd(x, n_dirs=10**9)
    with pytest.raises(ParameterError, match=r"trials=1000000000 must be an integer in \[1, 10000\]"):
        EMDConfig(method="eemd", trials=10**9)
    with pytest.raises(ParameterError, match=r"fps=1e\+06 must be <= 1000 Hz"):
        _check_fps(1e6)


def test_memd_refuses_what_does_not_fit(monkeypatch):
    import hhtsim

    monkeypatch.setattr(_limits, "available_memory", lambda: 2**28)  # 256 MiB free
    x = np.random.default_rng(0).standard_normal((20_000, 3))
    with pytest.raises(ParameterError, match=r"n_dirs=4096: needs about .* of memory \(this machine "
                                             r"has 256 MiB free\); use n_dirs <= \d+"):
        hhtsim.memd(x, n_dirs=4096)


def test_gain_bound_in_the_edit_operations(clip):
    import hhtsim
    from hhtsim.edit.ops import scale_imfs

    dec = hhtsim.memd(np.random.default_rng(0).standard_normal((120, 2)))
    with pytest.raises(ParameterError, match=r"gain=1e\+300: \|gain\| must be <= 1000"):
        scale_imfs(dec, 1e300)


def test_overflowed_signals_give_a_parameter_error_not_a_scipy_traceback(clip):
    from hhtsim.io.bvh import read_bvh
    from hhtsim.motion.represent import from_signals, to_signals
    from hhtsim.motion.rotations import quat_exp, quat_to_euler

    sig = to_signals(read_bvh(clip), "rotvec")
    v = np.array(sig.values, copy=True)
    v[3, -1] = np.inf
    with pytest.raises(ParameterError, match=r"signals hold inf or NaN in channels \[.*\]: an edit overflowed"):
        from_signals(sig.with_values(v))
    with pytest.raises(ParameterError, match="rotation vectors hold inf or NaN or overflow"):
        quat_exp(np.full((2, 3), 1e300))  # finite, but the angle overflows
    with pytest.raises(ParameterError, match="non-finite or zero quaternions"):
        quat_to_euler(np.zeros((2, 4)), "ZXY")


# -------------------------------------------------------------------------- interruption

def test_interrupted_render_exits_promptly_without_partial_files(tmp_path):
    dance = tmp_path / "long.bvh"
    write_bvh(demo_motion(20.0, fps=30.0), dance)
    out = tmp_path / "a.mp4"
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    proc = subprocess.Popen(
        [sys.executable, "-m", "hhtsim", "render", str(dance), "-o", str(out), "--size", "64x48",
         "--fps", "1000", "--backend", "mujoco"],
        cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        # as from a terminal, even when the tests run as a background job (SIGINT ignored)
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 60
    while not list(tmp_path.glob(".a.mp4*")) and time.monotonic() < deadline:
        time.sleep(0.1)  # wait until the video is being written
    assert proc.poll() is None, proc.communicate()
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    try:
        _, err = proc.communicate(timeout=15)
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail("render did not react to SIGINT within 15 s")
    assert proc.returncode == 130, err
    assert "hhtsim: interrupted" in err and "Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["long.bvh"]  # no .part.mp4, no video
