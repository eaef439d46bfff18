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
    shares = [float(line.split()[-2]) for line in text.splitlines()
              if line.strip()[:1].isdigit() and line.strip().endswith("%")]
    assert len(shares) == dec.n_imfs and sum(shares) == pytest.approx(100.0, abs=0.5)
    assert "trend  the slow rest after the last IMF (posture, drift)" in text


def test_errors_after_reading_name_the_file(tmp_path):
    short = tmp_path / "short_clip.bvh"
    hhtsim.write_bvh(hhtsim.demo_motion(seconds=0.03), short)  # 3 frames: too short to sift
    _one_line_error(run("decompose", short, "-o", tmp_path / "x.npz"), "short_clip.bvh:", "at least 4 samples")
    _one_line_error(run("analyze", short, "--joints", "Tail", "-o", tmp_path / "o"), "short_clip.bvh:", "Tail")


# ------------------------------------------------------------------ issue 11: checks first


@pytest.fixture
def no_reading(monkeypatch):
    """Fail the test if a command reads a BVH file (the checks must come first)."""
    import hhtsim.cli.analysis as cli_analysis

    def forbidden(*args, **kwargs):
        raise AssertionError("the input was read before the options were checked")

    monkeypatch.setattr(cli_analysis, "load_for_decomposition", forbidden)


def _error_line(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


@pytest.mark.parametrize("flags, needle", [
    (["--noise", "-0.5"], "argument --noise: -0.5: must be > 0"),
    (["--noise", "0"], "argument --noise: 0: must be > 0"),
    (["--seed", "-1"], "argument --seed: -1: must be >= 0"),
    (["--bpm", "500"], "argument --bpm: 500: must be <= 300"),
    (["--bpm", "10"], "argument --bpm: 10: must be >= 30"),
    (["--dirs", "0"], "argument --dirs: 0: must be >= 1"),
    (["--trials", "5"], "--trials applies to eemd and ceemdan"),
    (["--tempo-range", "200,100"], "--tempo-range 200,100: need"),
])
def test_analyze_numbers_checked_at_parse_time(demo_bvh, tmp_path, capsys, no_reading, flags, needle):
    assert needle in _error_line(capsys, ["analyze", str(demo_bvh), *flags, "-o", str(tmp_path / "o")])


def test_outputs_and_audio_checked_before_reading(demo_bvh, tmp_path, capsys, no_reading):
    a_file = tmp_path / "results"
    a_file.write_text("not a folder")
    assert "-o " + str(a_file) + ": is a file, not a folder" in _error_line(
        capsys, ["analyze", str(demo_bvh), "-o", str(a_file)])
    assert "is a file, not a folder" in _error_line(
        capsys, ["analyze", str(demo_bvh), "-o", str(a_file / "sub")])
    assert "--audio " + str(tmp_path) + ": is a folder; give a file" in _error_line(
        capsys, ["analyze", str(demo_bvh), "--audio", str(tmp_path), "-o", str(tmp_path / "o")])
    assert "input " + str(tmp_path / "nope.bvh") + ": no such file" in _error_line(
        capsys, ["analyze", str(tmp_path / "nope.bvh"), "-o", str(tmp_path / "o")])
    assert "use a name ending in .npz" in _error_line(
        capsys, ["decompose", str(demo_bvh), "-o", str(tmp_path / "x.txt")])
    (tmp_path / "d.npz").mkdir()
    assert "is a folder; give a file name" in _error_line(
        capsys, ["decompose", str(demo_bvh), "-o", str(tmp_path / "d.npz")])
    assert "folder" in _error_line(
        capsys, ["decompose", str(demo_bvh), "-o", str(tmp_path / "missing" / "x.npz")])


def test_dirs_checked_against_the_channels_before_sifting(demo_bvh, tmp_path, capsys, monkeypatch):
    import hhtsim.analysis.analyze as analysis_module
    import hhtsim.hht.joint as joint

    def forbidden(*args, **kwargs):
        raise AssertionError("sifting started before --dirs was checked")

    monkeypatch.setattr(analysis_module, "decompose_together", forbidden)
    monkeypatch.setattr(joint, "decompose_together", forbidden)
    line = _error_line(capsys, ["analyze", str(demo_bvh), "--dirs", "4", "-o", str(tmp_path / "o")])
    assert line.endswith("--dirs 4: must be at least the number of channels, 5 (3 signal + 2 noise "
                         "for na-memd); leave it out for the default max(64, 2 x channels) = 64")
    line = _error_line(capsys, ["decompose", str(demo_bvh), "--method", "memd", "--joints", "lower",
                                "--dirs", "8", "-o", str(tmp_path / "x.npz")])
    assert "--dirs 8: must be at least the number of channels, 30;" in line


def test_imf_table_shows_small_shares():
    from hhtsim.cli.analysis import format_imf_table, format_share
    from hhtsim.hht.summary import IMFSummary

    assert format_share(0.459) == "45.9 %" and format_share(1.23e-5) == "0.00123 %"
    assert format_share(2e-9) == "2.00e-07 %" and format_share(0.0) == "0 %"
    table = format_imf_table(IMFSummary(np.array([8.0, 1.0]), np.array([1 - 3e-6, 3e-6]), 0.42))
    assert "0.0003 %" in table and "holds 0.42 x the IMFs' energy" in table


def test_ensemble_size_from_the_command_line(demo_bvh, tmp_path, capsys):
    out = tmp_path / "e.npz"
    assert main(["decompose", str(demo_bvh), "--joints", "root", "--method", "eemd",
                 "--trials", "2", "-o", str(out)]) == 0
    assert "EEMD channel 1/" in capsys.readouterr().err  # progress over the trials
    assert hhtsim.Decomposition.load(out).config["trials"] == 2


@pytest.mark.parametrize("command", ["decompose", "analyze", "blend", "check", "repair", "render", "batch",
                                     "sweep"])
def test_every_long_command_takes_q_and_quiet(command):
    from hhtsim.cli import build_parser

    sub = next(a for a in build_parser()._actions if getattr(a, "choices", None))
    flags = {s for a in sub.choices[command]._actions for s in a.option_strings}
    assert {"-q", "--quiet"} <= flags


@pytest.mark.parametrize("command, module, func", [("check", "physics", "_cmd_check"),
                                                   ("render", "render", "_cmd_render"),
                                                   ("batch", "batch", "_cmd_batch")])
def test_every_command_prints_warnings_as_one_line(command, module, func, monkeypatch, capsys, tmp_path):
    import importlib
    import warnings

    def warn_and_succeed(args):
        warnings.warn("something to know", UserWarning, stacklevel=2)
        return 0

    monkeypatch.setattr(importlib.import_module(f"hhtsim.cli.{module}"), func, warn_and_succeed)
    argv = {"check": ["check", "x.bvh"], "render": ["render", "x.bvh", "-o", str(tmp_path / "x.png")],
            "batch": ["batch", "x.toml", "-o", str(tmp_path / "b")]}[command]
    assert main(argv) == 0
    assert capsys.readouterr().err == "hhtsim: warning: something to know\n"
