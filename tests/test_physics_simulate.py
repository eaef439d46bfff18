"""The simulation-ready humanoid and the tracking controller (hhtsim.physics.simmodel/simulate)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from conftest import one_line_error, real_bvh

from hhtsim.cli import main
from hhtsim.io.bvh import read_bvh
from hhtsim.io.jsonio import loads_strict
from hhtsim.motion.demo import demo_motion
from hhtsim.motion.ops import drop_rest_frame
from hhtsim.physics.artefacts import shift_floor
from hhtsim.physics.mjcf import BODY_MASS_INDEX
from hhtsim.physics.simmodel import build_sim_model
from hhtsim.physics.simreport import mpjpe_mm, simulation_report
from hhtsim.physics.simulate import simulate

RIGS = ["perfume/aachan.bvh", "cmu/60_01_scaled.bvh", "cmu/005_02.bvh", "cmu/007_01.bvh",
        "bandai/dataset-1_dance-short_normal_001.bvh", "bandai/dataset-1_walk_normal_001.bvh", "demo"]


def _clip(name: str, seconds: float):
    m = demo_motion(3.0) if name == "demo" else drop_rest_frame(read_bvh(real_bvh(name)))
    return m.with_values(m.values[: int(seconds * m.fps)])


@pytest.fixture(scope="module")
def demo_run():
    m = _clip("demo", 1.0)
    sim = build_sim_model(m)
    return m, sim, simulate(m, sim, progress=False)


@pytest.mark.parametrize("name", RIGS)
def test_every_rig_steps_a_second_passively_and_tracks_half_a_second(name):
    import mujoco

    m = _clip(name, 0.5)
    sim = build_sim_model(m)
    model = sim.model()
    assert model.opt.timestep == 0.002
    assert model.opt.integrator == int(mujoco.mjtIntegrator.mjINT_IMPLICITFAST)
    assert model.nu == 3 * len(sim.balls) and model.nbody - 1 == len(sim.segments)
    # tiny bodies are merged: none lighter than 50 g, and the masses sum to BMI x height^2
    assert model.body_mass[1:].min() > 0.05
    assert sim.mass_kg == pytest.approx(BODY_MASS_INDEX * sim.height_m ** 2, rel=0.02)
    if name == "cmu/005_02.bvh":
        assert len(sim.merged) > 60  # the iClone rig's fingers, face and twist bones
    data = mujoco.MjData(model)
    data.qpos[2] = sim.height_m  # dropped from standing height, no control: 1 s
    for _ in range(500):
        mujoco.mj_step(model, data)
    assert np.isfinite(data.qpos).all() and data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number == 0
    r = simulate(m, sim, progress=False)
    g, _ = mpjpe_mm(m, r.motion, sim.segments)
    assert np.isfinite(r.motion.values).all() and np.median(g) < 80.0
    assert r.motion.skeleton == m.skeleton and r.motion.values.shape == m.values.shape


def test_the_simulation_is_deterministic(demo_run):
    m, sim, r = demo_run
    again = simulate(m, sim, progress=False)
    assert np.array_equal(again.motion.values, r.motion.values)
    assert np.array_equal(again.residual_force_n, r.residual_force_n)
    assert np.array_equal(again.grf_n, r.grf_n)


def test_the_feet_carry_the_body_and_the_residual_is_small_on_a_clean_clip():
    m = _clip("perfume/C_test.bvh", 2.0)
    sim = build_sim_model(m)
    r = simulate(m, sim, progress=False)
    bw = r.body_weight_n
    support = np.linalg.norm(r.grf_n.sum(axis=1), axis=1) / bw
    assert 0.7 < np.median(support) < 1.3
    res = np.linalg.norm(r.residual_force_n, axis=1) / bw
    assert np.median(res) < 0.15
    g, _ = mpjpe_mm(m, r.motion, sim.segments)
    assert np.median(g) < 20.0


def test_a_lowered_clip_needs_more_residual(demo_run):
    m, sim, r = demo_run
    low = simulate(shift_floor(m, -0.05), sim, progress=False)
    clean = np.sqrt(np.mean(np.sum(r.residual_force_n ** 2, axis=1)))
    lowered = np.sqrt(np.mean(np.sum(low.residual_force_n ** 2, axis=1)))
    assert lowered > 2 * clean


def test_without_the_residual_the_wrench_is_zero_and_falls_are_timed(demo_run):
    m, sim, _ = demo_run
    r = simulate(m, sim, residual=False, progress=False)
    assert not r.residual and np.all(r.residual_force_n == 0)
    assert all(0 <= t <= m.duration_s and cause for t, cause in r.falls)
    # a clip whose root flies 1 m up cannot be performed without help: it falls
    flying = m.with_values(m.values + np.where(np.arange(m.skeleton.n_channels) == m.skeleton.position_columns[0][1],
                                               np.linspace(0, 300, m.n_frames)[:, None], 0.0))
    assert simulate(flying, sim, residual=False, progress=False).falls


def test_the_report_is_strict_json_with_per_frame_figures(demo_run):
    m, sim, r = demo_run
    rep = simulation_report(m, r, source="demo")
    text = json.dumps(rep, allow_nan=False)
    assert loads_strict(text)["format"] == "hhtsim.simulation"
    assert len(rep["per_frame"]["mpjpe_global_mm"]) == m.n_frames
    assert rep["tracking_mm"]["global"]["median"] > 0 and rep["residual_force"]["n"]["rms"] > 0
    assert set(rep["joint_torque_peaks"]) == {m.skeleton.joint_names[j] for j in sim.balls}


@pytest.fixture(autouse=True)
def _progress_default_after(progress_default_after):
    """-q in one test must not silence the next."""


def test_cli_simulate_writes_bvh_json_and_plot(tmp_path, capsys):
    walk = real_bvh("bandai/dataset-1_walk_normal_001.bvh")
    out = tmp_path / "sim"
    assert main(["simulate", str(walk), "-o", str(out), "--seconds", "0.5", "--floor", "model", "-q"]) == 0
    assert "MPJPE median" in capsys.readouterr().out
    rep = loads_strict((out / "simulation.json").read_text())
    assert rep["format"] == "hhtsim.simulation" and rep["frames"] == 15
    assert rep["model"]["floor"] == "model"
    assert read_bvh(out / "simulated.bvh").n_frames == 15
    assert (out / "simulation.png").stat().st_size > 1000
    import mujoco

    assert mujoco.MjModel.from_xml_path(str(out / "simhumanoid.xml")).opt.timestep == 0.002


def test_cli_simulate_bad_input_is_one_line_exit_2(tmp_path, capsys):
    walk = real_bvh("bandai/dataset-1_walk_normal_001.bvh")
    one_line_error(capsys, main(["simulate", str(tmp_path / "none.bvh"), "-o", str(tmp_path / "o")]),
                   "none.bvh")
    one_line_error(capsys, main(["simulate", str(walk), "-o", str(tmp_path / "o"), "--mass", "5"]),
                   "--mass")
    f = tmp_path / "file.txt"
    f.write_text("x")
    one_line_error(capsys, main(["simulate", str(walk), "-o", str(f)]), "not a folder")
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT Hips\n{\n")
    one_line_error(capsys, main(["simulate", str(bad), "-o", str(tmp_path / "o2")]), "bad.bvh")
    assert not (tmp_path / "o").exists() and not (tmp_path / "o2").exists()



def test_check_simulate_gates_the_simulation_group(tmp_path, capsys):
    from hhtsim.physics.report import read_report
    from hhtsim.physics.simgate import SIMULATION_LIMITS, simulation_limits

    walk = real_bvh("bandai/dataset-1_walk_normal_001.bvh")
    out = tmp_path / "q.json"
    rc = main(["check", str(walk), "--simulate", "--report", str(out), "-q"])
    text = capsys.readouterr().out
    assert "simulation   PASS" in text
    rep = loads_strict(out.read_text())
    sim = rep["simulation"]
    assert sim["tracking_mm"]["global"]["median"] > 0 and "per_frame" not in sim
    assert sim["verdict"] == "pass" and sim["limits"] == simulation_limits("bandai")
    assert set(sim["metrics"]) == set(SIMULATION_LIMITS)
    assert not [f for f in rep["failures"] if f.get("gate") == "simulation"]
    assert rc == (0 if rep["verdict"] == "pass" else 1)
    assert read_report(out).simulation["residual"] is True


def test_check_simulate_with_a_source_gates_what_the_file_adds(tmp_path, capsys):
    from hhtsim.io.bvh import write_bvh

    m = _clip("bandai/dataset-1_walk_normal_001.bvh", 2.0)
    walk = write_bvh(m, tmp_path / "walk.bvh")
    low = write_bvh(shift_floor(m, -0.05), tmp_path / "lowered.bvh")
    out = tmp_path / "q.json"
    main(["check", str(low), "--simulate", "--source", str(walk), "--report", str(out), "-q"])
    assert "relative to the sources" in capsys.readouterr().out
    rep = loads_strict(out.read_text())
    sim = rep["simulation"]
    assert sim["verdict"] == "fail" and len(sim["source_metrics"]) == 1
    bad = [f for f in rep["failures"] if f.get("gate") == "simulation relative"]
    assert bad and all(f["value"] > f["limit"] > f["source"] for f in bad)


def test_a_simulation_figure_over_its_limit_fails_the_verdict():
    from hhtsim.physics.check import check_motion
    from hhtsim.physics.simgate import simulation_metrics, with_simulation

    m = demo_motion(1.0)
    report = check_motion(m, progress=False, dynamics=False)
    summary = {"residual_force": {"pct_body_weight": {"rms": 250.0}},
               "tracking_mm": {"global": {"median": 17.0}}, "model": {"height_m": 1.70}}
    assert simulation_metrics(summary) == {"sim_residual_force_rms_pct_bw": 250.0,
                                           "sim_mpjpe_global_median_mm": 17.0}
    gated = with_simulation(report, summary)
    assert gated.verdict == "fail" and gated.simulation["verdict"] == "fail"
    over = [f["metric"] for f in gated.failures if f["gate"] == "simulation"]
    assert over == ["sim_residual_force_rms_pct_bw"]
    assert report.simulation == {} and len(gated.failures) == len(report.failures) + 1  # input unchanged
    ok = with_simulation(report, {**summary, "residual_force": {"pct_body_weight": {"rms": 1.0}}})
    assert ok.verdict == report.verdict and ok.simulation["verdict"] == "pass"


def test_repair_method_simulate_writes_the_projected_motion_and_its_deviation(tmp_path, capsys):
    from hhtsim.io.bvh import write_bvh

    walk = write_bvh(_clip("bandai/dataset-1_walk_normal_001.bvh", 2.0), tmp_path / "walk.bvh")
    out, rep = tmp_path / "fixed.bvh", tmp_path / "r.json"
    assert main(["repair", str(walk), "-o", str(out), "--method", "simulate", "--report", str(rep),
                 "-q"]) == 0
    assert "MPJPE against the input median" in capsys.readouterr().out
    fixed, src = read_bvh(out), read_bvh(walk)
    assert fixed.values.shape == src.values.shape and fixed.skeleton == src.skeleton
    r = loads_strict(rep.read_text())["repair"]
    assert r["method"] == "simulate" and r["deviation"]["mpjpe_global_mm"]["median"] > 0
    assert r["displacement"]["max_mm"] > 0 and r["simulation"]["residual"] is True
    one_line_error(capsys, main(["repair", str(walk), "-o", str(tmp_path / "x.bvh"), "--method",
                                 "simulate", "--source", str(walk)]), "--source")
    assert not (tmp_path / "x.bvh").exists()


def test_the_floor_is_the_clip_s_own_unless_asked_for_the_model_s():
    from hhtsim.errors import ParameterError

    m = _clip("bandai/dataset-1_walk_normal_001.bvh", 2.0)
    body = build_sim_model(m).humanoid
    clean = build_sim_model(m, humanoid=body)
    raised = build_sim_model(shift_floor(m, 0.05), humanoid=body)
    assert raised.floor_m - clean.floor_m == pytest.approx(0.05, abs=0.003)
    assert build_sim_model(shift_floor(m, 0.05), humanoid=body, floor="model").floor_m == \
        pytest.approx(body.build.get("sole_offset_m", 0.0))
    with pytest.raises(ParameterError, match="floor"):
        build_sim_model(m, floor="ground")


@pytest.mark.parametrize("name", ["bandai/dataset-1_walk_normal_001.bvh", "cmu/005_02.bvh", "demo"])
def test_the_state_mapping_round_trips_the_reference(name):
    """The reference as simulation states, written back as BVH values, poses every joint where
    the clip does (a placeholder root, merged fingers and twist bones, Y-up files)."""
    from hhtsim.motion.kinematics import forward_kinematics
    from hhtsim.physics.feedforward import reference_state
    from hhtsim.physics.simulate import _to_motion

    m = _clip(name, 0.5)
    sim = build_sim_model(m)
    qpos, _, _, _ = reference_state(m.replace(skeleton=sim.skeleton), sim)
    back = _to_motion(m.replace(skeleton=sim.skeleton), sim, qpos)
    assert np.abs(forward_kinematics(back) - forward_kinematics(m)).max() < 1e-6


def test_the_report_measures_on_the_clip_s_own_skeleton():
    """bandai1 files place the hips in the room (a 4.5 m OFFSET) where the shipped Bandai
    model's skeleton does not: the report's MPJPE is the one on the clip's skeleton, not
    metres of placement difference (it read 897 mm on run_old, 55 mm tracked)."""
    from conftest import DATA_DIR

    placed = DATA_DIR.parent / "corpus" / "bandai1" / "run_old.bvh"
    if not placed.is_file():
        pytest.skip(f"{placed} not found: this needs ../shared/corpus")
    m = drop_rest_frame(read_bvh(placed))
    m = m.with_values(m.values[: int(1.0 * m.fps)])
    sim = build_sim_model(m)
    r = simulate(m, sim, progress=False)
    g, _ = mpjpe_mm(m, r.motion, sim.segments)
    rep = simulation_report(m, r)
    assert rep["tracking_mm"]["global"]["median"] == pytest.approx(float(np.median(g)))
    assert rep["tracking_mm"]["global"]["median"] < 100.0
