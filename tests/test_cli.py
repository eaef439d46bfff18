"""The command line: output, and one-line errors with exit status 2."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from conftest import real_bvh

import hhtsim
from hhtsim.cli import main


def run(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "hhtsim", *map(str, args)], capture_output=True, text=True, cwd=cwd
    )


@pytest.fixture(scope="module")
def demo_bvh(tmp_path_factory):
    path = tmp_path_factory.mktemp("cli") / "demo.bvh"
    hhtsim.write_bvh(hhtsim.demo_motion(seconds=6.0), path)
    return path


def test_info_text(demo_bvh, capsys):
    assert main(["info", str(demo_bvh)]) == 0
    out = capsys.readouterr().out
    assert "21 joints" in out and "66 channels" in out
    assert "361 at 60 fps = 6.017 s" in out
    assert "cm (0.01 m per unit)" in out
    assert "LeftForeArm" in out


def test_info_json_on_real_perfume(capsys):
    path = real_bvh("perfume/aachan.bvh")
    assert main(["info", "--json", str(path)]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["n_frames"] == 2820 and info["fps"] == 40.0
    assert info["rotation_orders"] == ["YXZ"]
    assert info["units"]["detected"] == "cm"
    assert 1.5 < info["units"]["height_m"] < 1.7
    assert info["rest_frame"]["frame0_is_rest_pose"] is True
    assert [j["name"] for j in info["joints"]] == list(hhtsim.read_bvh(path).skeleton.joint_names)
    knees = {j["name"]: j["euler_flips"] for j in info["joints"]}
    assert knees["RightKnee"] + knees["LeftKnee"] > 20  # the representation flips SOURCES.md reports


def _one_line_error(proc, *needles):
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    for n in needles:
        assert n in lines[0], lines[0]
    return lines[0]


def test_bad_inputs_exit_2_with_one_line(tmp_path):
    missing = tmp_path / "nope.bvh"
    _one_line_error(run("info", missing), "nope.bvh", "no such file")
    garbage = tmp_path / "garbage.bvh"
    garbage.write_bytes(bytes(range(256)) * 4)
    _one_line_error(run("info", garbage), "garbage.bvh", "binary")
    truncated = tmp_path / "short.bvh"
    text = hhtsim.io.bvh.bvh_text(hhtsim.demo_motion(seconds=0.2))
    truncated.write_text("\n".join(text.splitlines()[:-3]) + "\n")
    msg = _one_line_error(run("info", truncated), "short.bvh:", "truncated")
    assert msg.split("short.bvh:")[1].split(":")[0].isdigit()  # names the line
    _one_line_error(run("info"), "required")
    _one_line_error(run("frobnicate"), "invalid choice")


def test_decompose_refuses_to_overwrite_its_input(demo_bvh):
    _one_line_error(run("decompose", demo_bvh, "-o", demo_bvh), "npz")
    _one_line_error(run("decompose", demo_bvh, "--joints", "Tail", "-o", demo_bvh.with_suffix(".npz")), "Tail")


def test_version_and_help():
    proc = run("--version")
    assert proc.returncode == 0 and hhtsim.__version__ in proc.stdout
    proc = run("--help")
    assert proc.returncode == 0 and "info" in proc.stdout and "decompose" in proc.stdout


def test_headless_gl_environment_is_consistent():
    import os

    from hhtsim._headless import gl_backend

    assert gl_backend() in ("egl", "osmesa")
    assert os.environ["MUJOCO_GL"] == os.environ["PYOPENGL_PLATFORM"] == gl_backend()


@pytest.mark.parametrize("method, extra", [("na-memd", ["--dirs", "40", "--seed", "3"]), ("emd", [])])
def test_decompose_writes_a_loadable_decomposition(demo_bvh, tmp_path, method, extra, capsys):
    out = tmp_path / f"{method}.npz"
    argv = ["decompose", str(demo_bvh), "--joints", "lower", "--method", method, *extra, "-o", str(out)]
    assert main(argv) == 0
    text = capsys.readouterr().out
    assert "mean freq (Hz)" in text and "energy share" in text and f"wrote {out}" in text
    dec = hhtsim.Decomposition.load(out)
    assert dec.method == method
    sig = hhtsim.to_signals(hhtsim.read_bvh(demo_bvh), joints="lower")
    assert dec.channel_names == sig.channel_names
    np.testing.assert_allclose(dec.reconstruct(), sig.values, atol=1e-10)
    assert dec.config["provenance"]["joints"] == "lower"
    # the table lists one row per IMF, with the energy shares adding up to 100 %
    shares = [float(line.split()[-1].rstrip("%")) for line in text.splitlines()
              if line.strip()[:1].isdigit() and line.strip().endswith("%")]
    assert len(shares) == dec.n_imfs and sum(shares) == pytest.approx(100.0, abs=0.5)


def test_errors_after_reading_name_the_file(tmp_path):
    short = tmp_path / "short_clip.bvh"
    hhtsim.write_bvh(hhtsim.demo_motion(seconds=0.03), short)  # 3 frames: too short to sift
    _one_line_error(run("decompose", short, "-o", tmp_path / "x.npz"), "short_clip.bvh:", "at least 4 samples")
    _one_line_error(run("analyze", short, "--joints", "Tail", "-o", tmp_path / "o"), "short_clip.bvh:", "Tail")
