"""``hhtsim check``, ``repair`` and ``model build``: exit codes 0 / 1 / 2, one-line errors."""

from __future__ import annotations

import pytest

from hhtsim.physics.thresholds import Thresholds
from conftest import one_line_error, real_bvh

from hhtsim.cli import main
from hhtsim.io.jsonio import loads_strict
from hhtsim.physics.mjcf import load_model


@pytest.fixture(autouse=True)
def _progress_default_after(progress_default_after):
    """-q in one test must not silence the next (conftest.progress_default_after)."""


@pytest.fixture(scope="module")
def walk():
    return real_bvh("bandai/dataset-1_walk_normal_001.bvh")


def test_check_passes_and_writes_a_report(walk, tmp_path, capsys):
    out = tmp_path / "q.json"
    assert main(["check", str(walk), "--report", str(out), "-q"]) == 0
    text = capsys.readouterr().out
    assert "verdict      PASS" in text and "slide" in text and "floor        offset" in text
    assert loads_strict(out.read_text())["verdict"] == "pass"


def test_check_exits_1_over_a_threshold(walk, tmp_path, capsys):
    strict = tmp_path / "strict.toml"
    strict.write_text("max_skating_mm_per_contact_frame = 0.01\n")
    assert main(["check", str(walk), "--thresholds", str(strict), "-q", "--no-dynamics"]) == 1
    assert "over limit   skating_mm_per_contact_frame" in capsys.readouterr().out


def test_model_build_writes_a_loadable_model(walk, tmp_path, capsys):
    out = tmp_path / "bandai.xml"
    assert main(["model", "build", str(walk), "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "22 joints -> 22 bodies" in text and "mass" in text
    body = load_model(out)
    assert body.model().nbody == 23
    assert main(["check", str(walk), "--model", str(out), "-q", "--no-dynamics"]) == 0


def test_bad_inputs_give_one_line_and_exit_2(walk, tmp_path, capsys):
    other = real_bvh("perfume/A_test.bvh")
    model = tmp_path / "perfume.xml"
    assert main(["model", "build", str(other), "-o", str(model)]) == 0
    capsys.readouterr()
    one_line_error(capsys, main(["check", str(walk), "--model", str(model), "-q"]),
              "built for another skeleton", "hhtsim model build")
    bad = tmp_path / "unknown.toml"
    bad.write_text("max_skating = 1\n")
    one_line_error(capsys, main(["check", str(walk), "--thresholds", str(bad), "-q"]),
              "unknown key 'max_skating'", "valid keys")
    text = walk.read_text().splitlines()
    i = next(k for k, ln in enumerate(text) if ln.startswith("Frame Time")) + 5
    text[i] = " ".join(["nan"] + text[i].split()[1:])
    nan_bvh = tmp_path / "nan.bvh"
    nan_bvh.write_text("\n".join(text) + "\n")
    one_line_error(capsys, main(["check", str(nan_bvh), "-q"]), "nan.bvh")
    one_line_error(capsys, main(["check", str(walk), "--report", str(tmp_path / "q.txt")]), "--report", ".json")
    one_line_error(capsys, main(["check", str(tmp_path / "missing.bvh")]), "no such file")
    one_line_error(capsys, main(["model", "build", str(walk), "-o", str(walk)]), "-o")


def test_repair_writes_the_same_channels(walk, tmp_path, capsys):
    from hhtsim.io.bvh import read_bvh

    from hhtsim.io.bvh import write_bvh
    from hhtsim.physics.artefacts import drift_root

    drifted = tmp_path / "drifted.bvh"  # feet that fail the gate: the footskate cleanup runs
    write_bvh(drift_root(read_bvh(walk), 8.0), drifted)
    out, rep = tmp_path / "fixed.bvh", tmp_path / "fixed.json"
    # by default the drift walked back and the floor restored are all this needs (root only)
    assert main(["repair", str(drifted), "-o", str(out), "-q", "--no-dynamics"]) == 0
    text = capsys.readouterr().out
    assert "no plant held" in text and "drift walked back" in text and "(root only)" in text
    # --always holds the plants too
    assert main(["repair", str(drifted), "-o", str(out), "--report", str(rep), "-q", "--no-dynamics",
                 "--always"]) == 0
    text = capsys.readouterr().out
    assert "plants locked" in text and "skating total m" in text and "drift walked back" in text
    assert read_bvh(out).skeleton.channels == read_bvh(walk).skeleton.channels
    report = loads_strict(rep.read_text())
    assert report["format"] == "hhtsim.quality"
    assert report["repair"]["footlock"]["release_halflife_s"] > 0
    one_line_error(capsys, main(["repair", str(walk), "-o", str(walk)]), "-o", "input file")


def test_blend_check_repair_uses_the_scenario_check_table(blend_dances, blend_cache_dir, tmp_path, capsys):
    from hhtsim.io.bvh import read_bvh
    from hhtsim.io.scenario import write_scenario

    d = {"description": "check", "inputs": {"a": {"file": "a.bvh"}, "b": {"file": "b.bvh"}},
         "decomposition": {"seed": 0}, "operations": [{"op": "replace", "from": "b", "joints": "upper"}],
         "output": {"skeleton": "a"}, "check": {"max_pfc": 100.0}}
    scen = write_scenario(d, blend_dances / "check_ok.toml")
    out = tmp_path / "out"
    argv = ["blend", str(scen), "-o", str(out), "--cache", str(blend_cache_dir), "-q"]
    rc = main(argv + ["--check", "--repair"])
    text = capsys.readouterr().out
    report = loads_strict((out / "repaired_quality.json").read_text())
    assert rc == (0 if report["verdict"] == "pass" else 1)
    assert report["thresholds"]["max_pfc"] == 100.0
    assert "plants locked" in text and (out / "humanoid.xml").is_file()
    assert (out / "quality.png").stat().st_size > 10_000  # the repaired blend's findings, drawn
    assert read_bvh(out / "repaired.bvh").skeleton.channels == read_bvh(out / "blend.bvh").skeleton.channels
    assert loads_strict((out / "quality.json").read_text())["format"] == "hhtsim.quality"
    d["check"] = {"max_pfc": 100.0, "speed": 1}
    bad = write_scenario(d, blend_dances / "check_bad.toml")
    one_line_error(capsys, main(["blend", str(bad), "-o", str(tmp_path / "bad"), "--check"]),
              "[check]", "unknown key 'speed'")
    assert not (tmp_path / "bad" / "blend.bvh").exists()  # refused before blending


def test_lock_sliding_needs_repair(blend_dances, tmp_path, capsys):
    from hhtsim.io.scenario import write_scenario

    d = {"description": "flags", "inputs": {"a": {"file": "a.bvh"}}, "output": {"skeleton": "a"}}
    scen = write_scenario(d, blend_dances / "flags.toml")
    one_line_error(capsys, main(["blend", str(scen), "-o", str(tmp_path / "x"), "--lock-sliding"]),
              "--lock-sliding needs --repair")
    assert not (tmp_path / "x" / "blend.bvh").exists()


def test_blend_check_fits_the_humanoid_to_the_whole_base_dance(blend_dances, blend_cache_dir, tmp_path, capsys):
    """A scenario that blends only a floor-work part of the base dance is still judged on the
    dancer's standing body: the humanoid is fitted to the whole clip, not to the part used."""
    from hhtsim.io.bvh import read_bvh, write_bvh
    from hhtsim.io.scenario import write_scenario
    from hhtsim.physics.mjcf import build_model

    a = read_bvh(blend_dances / "a.bvh")
    sk, v = a.skeleton, a.values.copy()
    r = sk.roots[0]
    half = a.n_frames // 2
    v[half - 10 :, sk.rotation_columns[r][list(sk.channels[r][3:]).index("Xrotation")]] = -90.0
    v[half - 10 :, sk.position_columns[r][1]] = 15.0 - sk.offsets[r][1]  # on its back, 15 cm up
    folder = tmp_path / "dances"
    folder.mkdir()
    write_bvh(a.with_values(v), folder / "floor.bvh")
    write_bvh(read_bvh(blend_dances / "b.bvh"), folder / "b.bvh")
    d = {"description": "floor part", "inputs": {"a": {"file": "floor.bvh", "span": [0.55, 1.0]},
                                                 "b": {"file": "b.bvh"}},
         "decomposition": {"seed": 0}, "operations": [{"op": "replace", "from": "b", "joints": "arms"}],
         "output": {"skeleton": "a"}}
    out = tmp_path / "out"
    rc = main(["blend", str(write_scenario(d, folder / "floor.toml")), "-o", str(out),
               "--cache", str(blend_cache_dir), "-q", "--check"])
    assert rc in (0, 1), capsys.readouterr().err
    body = load_model(out / "humanoid.xml")
    standing = build_model(a.skeleton, reference=a)
    lying = build_model(a.skeleton, reference=a.with_values(v[half:]))
    assert lying.height_m < 0.6 * standing.height_m  # what a body fitted to the part would be
    assert body.height_m == pytest.approx(standing.height_m, rel=0.03)


def test_relative_gate_passes_a_blend_no_worse_than_its_source(blend_dances, blend_cache_dir, tmp_path, capsys):
    """Limits no real clip meets: the identity blend fails the absolute gate, passes the
    relative one (it is its source), and a blend that shakes the legs fails both."""
    from hhtsim.io.scenario import write_scenario
    from hhtsim.physics.thresholds import LIMIT_KEYS

    tight = {f"max_{k}": 1e-9 for k in LIMIT_KEYS}
    rc, reports = {}, {}
    for name, ops, relative in (("abs", [], False), ("rel", [], True),
                                ("shake", [{"op": "gain", "gain": 8.0, "joints": "legs",
                                            "imfs": {"min_hz": 1.0}}], True)):
        d = {"description": name, "inputs": {"a": {"file": "a.bvh"}}, "decomposition": {"seed": 0},
             "operations": ops, "output": {"skeleton": "a"},
             "check": {**tight, "relative": relative}}
        out = tmp_path / name
        rc[name] = main(["blend", str(write_scenario(d, tmp_path / f"{name}.toml")), "--data",
                         str(blend_dances), "-o", str(out), "--cache", str(blend_cache_dir), "-q", "--check"])
        reports[name] = loads_strict((out / "quality.json").read_text())
    capsys.readouterr()
    assert (rc["abs"], rc["rel"], rc["shake"]) == (1, 0, 1)
    rel = reports["rel"]
    assert rel["thresholds"]["relative"] and rel["thresholds"]["sources"]
    th = Thresholds.from_dict(rel["thresholds"])
    H, fps = rel["summary"]["height_m"], rel["fingerprint"]["fps"]
    # the source breaks the (absurd) limit itself: excused up to its own value plus the margin
    assert rel["limits"]["skating_mm_per_contact_frame"] == pytest.approx(
        reports["abs"]["summary"]["skating_mm_per_contact_frame"]
        + th.margin("skating_mm_per_contact_frame", H, fps), rel=1e-9, abs=1e-9)
    assert rel["summary"]["self_penetration_added_severity"] == 0.0  # nothing added over itself
    assert rel["penalty"] == reports["abs"]["penalty"]  # the penalty keeps the absolute limits
    assert any(f["gate"] == "relative" for f in reports["shake"]["failures"])


def test_check_with_a_source_gates_relative_to_it(blend_dances, tmp_path, capsys):
    from hhtsim.physics.thresholds import LIMIT_KEYS

    a = str(blend_dances / "a.bvh")
    tight = tmp_path / "tight.toml"
    tight.write_text("".join(f"max_{k} = 1e-9\n" for k in LIMIT_KEYS))
    assert main(["check", a, "--thresholds", str(tight), "-q"]) == 1
    assert main(["check", a, "--thresholds", str(tight), "--source", a, "-q",
                 "--report", str(tmp_path / "q.json")]) == 0
    out = capsys.readouterr().out
    assert "gate         relative: each metric against the worst source plus its margin" in out
    assert loads_strict((tmp_path / "q.json").read_text())["thresholds"]["relative"] is True
    one_line_error(capsys, main(["check", a, "--source", str(blend_dances / "anon.bvh")]),
              "--source", "anon.bvh", "not the skeleton of")
    one_line_error(capsys, main(["check", a, "--source", str(tmp_path / "none.bvh")]), "--source", "none.bvh")


def test_check_draws_its_findings(blend_dances, tmp_path, capsys):
    from matplotlib.image import imread

    a = str(blend_dances / "a.bvh")
    rc = main(["check", a, "--plot", str(tmp_path / "q.png"), "-q"])
    assert rc in (0, 1) and imread(tmp_path / "q.png").shape[:2] == (900, 1000)
    assert f"wrote {tmp_path / 'q.png'}" in capsys.readouterr().out
    one_line_error(capsys, main(["check", a, "--plot", str(tmp_path / "q.jpg")]), "--plot", ".png")
    one_line_error(capsys, main(["check", a, "--plot", str(tmp_path / "none" / "q.png")]), "--plot")


def test_repair_holds_feet_that_slide_on_the_floor(tmp_path, capsys):
    """The demo dance swept sideways at up to 0.94 m/s: its feet shuffle over the floor; they are
    contacts (low feet) and the plain repair holds them, so the skate ratio passes, with or
    without --lock-sliding, and no hint is printed."""
    import numpy as np

    import hhtsim
    from hhtsim.io.bvh import write_bvh

    planted = hhtsim.demo_motion(seconds=6.0)
    sk = planted.skeleton
    values = np.array(planted.values)
    values[:, sk.position_columns[sk.moving_roots[0]][0]] += 10.0 * np.sin(2 * np.pi * 1.5 * planted.times_s)
    path = write_bvh(planted.with_values(values), tmp_path / "shuffle.bvh")
    argv = ["repair", str(path), "--no-self", "--no-dynamics", "-q"]
    assert main(argv + ["-o", str(tmp_path / "a.bvh")]) == 0
    plain = capsys.readouterr().out
    assert "slide per plant m/s" in plain
    assert "over limit   skate_ratio" not in plain and "hint" not in plain
    assert main(argv + ["-o", str(tmp_path / "b.bvh"), "--lock-sliding"]) == 0
    locked = capsys.readouterr().out
    assert "over limit   skate_ratio" not in locked and "hint" not in locked