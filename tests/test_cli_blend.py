"""``hhtsim blend``: outputs and provenance, and one-line errors with exit status 2."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import hhtsim
from hhtsim.cli import main
from hhtsim.io.jsonio import loads_strict
from hhtsim.io.scenario import write_scenario

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def folder(blend_dances) -> Path:
    return blend_dances


def _scenario(folder: Path, name: str, *, inputs=("a", "b"), ops=({"op": "replace", "from": "b", "joints": "upper"},),
              **tables) -> Path:
    d = {"description": name, "inputs": {n: {"file": f"{n}.bvh"} for n in inputs},
         "decomposition": {"seed": 0}, "operations": list(ops), "output": {"skeleton": inputs[0]}}
    d.update(tables)
    return write_scenario(d, folder / f"{name}.toml")


def _fails(capsys, argv, *needles) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "Traceback" not in err[0], err
    for n in needles:
        assert n in err[0], err[0]
    return err[0]


def test_blend_writes_bvh_and_json_with_provenance(folder, blend_cache_dir, tmp_path):
    scen = _scenario(folder, "ok")
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "hhtsim", "blend", str(scen), "-o", str(out), "--cache",
                           str(blend_cache_dir)], capture_output=True, text=True, cwd=REPO, check=False,
                          env={**os.environ, "HHTSIM_PROGRESS": "lines"})
    assert proc.returncode == 0, proc.stderr
    assert "ok: 241 frames at 30 fps" in proc.stdout and f"wrote {out / 'blend.bvh'}" in proc.stdout
    stages = [line for line in proc.stderr.splitlines() if line.startswith("blend: ")]
    assert any(s.startswith("blend: decompose a, b") for s in stages)
    assert all("\r" not in line for line in proc.stderr.splitlines())
    rep = loads_strict((out / "blend.json").read_text())
    assert rep["inputs"]["a"]["sha256"] and rep["inputs"]["b"]["sha256"]
    assert rep["scenario"]["resolved"]["decomposition"]["method_options"] == {"seed": 0}
    assert rep["decomposition"]["seed"] == 0 and rep["decomposition"]["config"]["noise_ratio"] == 0.1
    assert rep["provenance"]["hhtsim"] == hhtsim.__version__
    assert rep["timings_s"]["total_s"] > 0 and rep["fidelity"]["operations"][0]["band_energy_share_source"] > 0.98
    assert rep["decomposition"]["cache"]["dir"] == str(blend_cache_dir)
    m = hhtsim.read_bvh(out / "blend.bvh")
    assert m.skeleton == hhtsim.read_bvh(folder / "a.bvh").skeleton and m.n_frames == 241
    # again: from the cache, same numbers
    assert main(["blend", str(scen), "-o", str(tmp_path / "again"), "--cache", str(blend_cache_dir), "-q"]) == 0
    again = hhtsim.read_bvh(tmp_path / "again" / "blend.bvh")
    assert np.array_equal(again.values, m.values)
    assert loads_strict((tmp_path / "again" / "blend.json").read_text())["decomposition"]["cache"]["hits"] == 1


def test_unknown_key(folder, capsys):
    scen = folder / "typo.toml"
    scen.write_text('[inputs.a]\nfile = "a.bvh"\nstrat_s = 1.0\n')
    _fails(capsys, ["blend", str(scen)], "typo.toml", "[inputs.a] unknown key 'strat_s'", "did you mean 'start_s'",
           "valid keys: file, rest_frame")


def test_missing_input_file(folder, capsys, tmp_path):
    scen = folder / "missing.toml"
    scen.write_text('[inputs.a]\nfile = "perfume/nobody.bvh"\n')
    _fails(capsys, ["blend", str(scen), "--data", str(tmp_path), "-o", str(tmp_path / "o")],
           "[inputs.a] file 'perfume/nobody.bvh' not found", str(tmp_path / "perfume" / "nobody.bvh"))
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").iterdir())


def test_imf_index_out_of_range_before_and_after_decomposing(folder, capsys, blend_cache_dir, tmp_path):
    far = _scenario(folder, "far", ops=({"op": "gain", "gain": 2.0, "imfs": [40]},))
    _fails(capsys, ["blend", str(far), "-o", str(tmp_path / "x")],
           "operations[0]", "IMF 40 is out of range", "at most 15 IMFs")
    near = _scenario(folder, "near", ops=({"op": "replace", "from": "b", "imfs": 14},))
    _fails(capsys, ["blend", str(near), "-o", str(tmp_path / "y"), "--cache", str(blend_cache_dir), "-q"],
           "[operations[0]]", "IMF 14 is out of range; this decomposition has")


def test_skeleton_without_a_joint_map(folder, capsys, tmp_path):
    scen = _scenario(folder, "anon", inputs=("a", "anon"), ops=({"op": "replace", "from": "anon", "joints": "upper"},))
    line = _fails(capsys, ["blend", str(scen), "-o", str(tmp_path / "x")], "[inputs.anon]",
                  "cannot map the skeleton of anon.bvh (21 joints)", "joint_map = {")
    assert "left_thigh" in line


def test_mismatched_fps_with_alignment_off(folder, capsys, tmp_path):
    scen = _scenario(folder, "fps", inputs=("a", "c50"), ops=(), align={"enabled": False})
    _fails(capsys, ["blend", str(scen), "-o", str(tmp_path / "x")],
           "[align] enabled = false but the output is at 30 fps and c50 50 fps")


def test_bad_flags(folder, capsys, tmp_path):
    scen = _scenario(folder, "flags")
    _fails(capsys, ["blend", str(scen), "--data", str(tmp_path / "none")], "--data", "no such folder")
    f = tmp_path / "file.txt"
    f.write_text("x")
    _fails(capsys, ["blend", str(scen), "-o", str(f)], "-o", "is a file, not a folder")
    _fails(capsys, ["blend", str(scen), "-o", str(tmp_path / "o"), "--cache", str(f)], "--cache", "is a file")
    _fails(capsys, ["blend", str(folder / "none.toml")], "no such scenario file")


def test_warnings_are_one_line_each(folder, capsys, blend_cache_dir, tmp_path):
    """A fallback (here: a part too short for two beats) is one 'hhtsim: warning:' line on
    stderr, not a Python warning with its file, line and source."""
    d = {"description": "weak", "inputs": {
        "a": {"file": str(folder / "a.bvh"), "beats": {"source": "fixed", "bpm": 120.0}},
        "b": {"file": str(folder / "b.bvh"), "beats": {"source": "fixed", "bpm": 30.0}, "duration_s": 1.5}},
        "align": {"beats": True}, "decomposition": {"seed": 0},
        "operations": [{"op": "replace", "from": "b", "joints": "arms"}], "output": {"skeleton": "a"}}
    scen = write_scenario(d, tmp_path / "weak.toml")
    assert main(["blend", str(scen), "-o", str(tmp_path / "o"), "--cache", str(blend_cache_dir), "-q"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    want = ("hhtsim: warning: beat alignment of b onto a skipped: 1 and 17 beat(s) found in their parts "
            "(at least 2 each needed); b keeps its own speed")
    assert err == [want], err


def test_blend_simulate_writes_the_simulation_beside_the_blend(folder, blend_cache_dir, tmp_path, capsys):
    from hhtsim.io.bvh import read_bvh

    scen = _scenario(folder, "sim")
    out = tmp_path / "out"
    assert main(["blend", str(scen), "-o", str(out), "--cache", str(blend_cache_dir), "--simulate", "-q"]) == 0
    assert "simulation of the blend" in capsys.readouterr().out
    rep = loads_strict((out / "simulation.json").read_text())
    blend = read_bvh(out / "blend.bvh")
    assert rep["format"] == "hhtsim.simulation" and rep["frames"] == blend.n_frames
    assert read_bvh(out / "simulated.bvh").n_frames == blend.n_frames
    assert (out / "simulation.png").is_file()
