"""The real per-scenario pipeline on a LocalCluster of 2 workers, on tiny built-in demo dances:
a sweep whose scenarios share one decomposition, the shared content cache under concurrent
use, a corrupt cache entry, and scenarios that fail for their own reasons."""

from __future__ import annotations

import os
import time

import numpy as np
import pytest
from batch_standins import DEMO_BASE, DEMO_FPS, DEMO_SECONDS, write_demo_scenario

from hhtsim.batch.cluster import open_client
from hhtsim.batch.jobs import find_scenarios, make_jobs
from hhtsim.batch.report import page_data
from hhtsim.batch.results import RESULTS_NAME, describe_failure, read_rows
from hhtsim.batch.runner import run_batch
from hhtsim.batch.schema import row_problems
from hhtsim.batch.stages import BatchSettings
from hhtsim.batch.sweep import parse_grid, write_sweep
from hhtsim.hht.decomposition import Decomposition
from hhtsim.io.bvh import read_bvh
from hhtsim.io.jsonio import read_json
from hhtsim.motion.demo import demo_motion


def _ask_cache(root, log, start_at):
    """On a worker: ask the shared cache for one key at ``start_at`` (wall clock)."""
    from hhtsim.hht.cache import DecompositionCache
    from hhtsim.hht.decomposition import Decomposition

    def compute():
        with open(log, "a") as fh:
            fh.write(f"{os.getpid()}\n")
        time.sleep(0.5)  # long enough for the other worker to arrive while this one computes
        x = np.sin(np.linspace(0, 10, 100))[:, None]
        return (Decomposition(np.stack([x - 0.1]), np.full_like(x, 0.1), 30.0, ("c",), "test", {}),)

    while time.time() < start_at:
        time.sleep(0.001)
    cache = DecompositionCache(root)
    got = cache.get_or_compute({"dance": "shared", "seed": 0}, compute)
    return os.getpid(), cache.stats.as_dict(), float(got[0].imfs.sum())


@pytest.fixture(scope="module")
def client():
    with open_client(workers=2, memory_per_worker=3 * 10**9) as (c, _):
        yield c


def test_two_workers_asking_for_one_decomposition_at_once_compute_it_once(client, tmp_path):
    workers = list(client.scheduler_info()["workers"])
    assert len(workers) == 2
    start = time.time() + 0.5
    futs = [client.submit(_ask_cache, str(tmp_path / "cache"), str(tmp_path / "log"), start,
                          workers=[w], pure=False) for w in workers]
    (pid_a, stats_a, sum_a), (pid_b, stats_b, sum_b) = client.gather(futs)
    assert pid_a != pid_b
    assert len((tmp_path / "log").read_text().split()) == 1  # computed by one process only
    assert sorted([stats_a["misses"], stats_b["misses"]]) == [0, 1]
    assert sorted([stats_a["hits"], stats_b["hits"]]) == [0, 1]  # the other waited, then read
    assert sum_a == sum_b


def test_a_corrupt_entry_read_by_two_workers_at_once_is_recomputed_once(client, tmp_path):
    """Both find the entry corrupt before the lock; the one that waited re-reads it after the
    lock and uses the entry the other has just rewritten."""
    from hhtsim.hht.cache import DecompositionCache

    root, log = tmp_path / "cache", tmp_path / "log"
    cache = DecompositionCache(root)
    x = np.sin(np.linspace(0, 10, 100))[:, None]
    key = {"dance": "shared", "seed": 0}
    cache.get_or_compute(key, lambda: (Decomposition(np.stack([x - 0.1]), np.full_like(x, 0.1), 30.0, ("c",),
                                                     "test", {}),))
    entry = cache.path_for(key)
    entry.write_bytes(entry.read_bytes()[:-200])  # truncated, as by a full disk
    workers = list(client.scheduler_info()["workers"])
    start = time.time() + 0.5
    futs = [client.submit(_ask_cache, str(root), str(log), start, workers=[w], pure=False) for w in workers]
    (pid_a, stats_a, sum_a), (pid_b, stats_b, sum_b) = client.gather(futs)
    assert pid_a != pid_b
    assert len(log.read_text().split()) == 1  # one recompute, by one worker
    assert sorted([stats_a["recomputed_corrupt"], stats_b["recomputed_corrupt"]]) == [0, 1]
    assert sorted([stats_a["hits"], stats_b["hits"]]) == [0, 1] and stats_a["misses"] == stats_b["misses"] == 0
    assert sum_a == sum_b
    assert key in DecompositionCache(root)  # the rewritten entry is sound


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    root = tmp_path_factory.mktemp("demo")
    write_demo_scenario(root)
    out = root / "sweep"
    out.mkdir()
    paths = write_sweep(root / "base.toml", [parse_grid("operations[1].gain=0.5,1,8")], out)
    moved = DEMO_BASE.replace('"dances/', '"../dances/')  # these two live in the sweep folder
    (out / "bad_key.toml").write_text(moved.replace("gain = 1.0", "gian = 1.0"))
    (out / "bad_file.toml").write_text(moved.replace("/arms.bvh", "/garbage.bvh"))
    (out / "diverging.toml").write_text(moved.replace(
        "seed = 0", "seed = 0\noptions = { max_iterations = 1, on_max_iterations = \"raise\" }"))
    (root / "dances" / "garbage.bvh").write_text("HIERARCHY\nROOT Hips\n{\n")
    return root, paths


@pytest.fixture(scope="module")
def first_batch(client, sweep):
    root, _ = sweep
    out = root / "results"
    jobs = make_jobs(find_scenarios([root / "sweep"]), out)
    settings = BatchSettings(cache_dir=str(root / "cache"), render="thumbnails", repair="auto")
    return out, run_batch(jobs, settings, out, client=client, progress=False)


def test_batch_of_a_sweep_decomposes_the_shared_dances_once(first_batch):
    out, outcome = first_batch
    rows = {r["scenario"]: r for r in outcome.rows}
    good = ["base__gain=0.5", "base__gain=1", "base__gain=8"]  # 8: the fast bands make the feet slide
    assert set(rows) == set(good) | {"bad_key", "bad_file", "diverging"}
    assert all(rows[n]["status"] in ("pass", "fail") for n in good)
    misses = [rows[n]["cache"]["misses"] for n in good]
    assert sum(misses) == 1, misses  # one joint NA-MEMD of the two dances for the whole sweep
    assert len({tuple(rows[n]["cache"]["keys"]) for n in good}) == 1
    for n in good:
        r = rows[n]
        assert r["params"] == {"operations[1].gain": float(n.split("=")[1])}
        # repair = "auto": only a blend that fails its check is repaired; the row judges the
        # delivered motion (the repaired one), and keeps the blend's own verdict and penalty
        assert r["repaired"] is (r["blend_verdict"] == "fail")
        blend_quality = read_json(out / r["outputs"].get("blend_quality", r["outputs"]["quality"]))
        assert blend_quality["penalty"] == pytest.approx(r["blend_penalty"])
        if r["repaired"]:
            assert (out / r["outputs"]["repaired_bvh"]).is_file()
            assert r["outputs"]["quality"].endswith("repaired_quality.json")
            assert set(read_json(out / r["outputs"]["repair"])) >= {"before", "after"}
        assert set(r["timings_s"]) == {"load", "decompose", "blend", "check", "repair", "render", "summarise"}
        for key in ("blend_bvh", "blend_json", "quality", "thumbnail", "spectrum", "result"):
            assert (out / r["outputs"][key]).is_file(), (n, key)
        quality = read_json(out / r["outputs"]["quality"])
        assert quality["format"] == "hhtsim.quality" and quality["penalty"] == pytest.approx(r["penalty"])
        assert set(r["metrics"]) >= {"skate_ratio", "ground_penetration_max_mm", "self_penetration_max_mm"}
        assert read_bvh(out / r["outputs"]["blend_bvh"]).n_frames == demo_motion(DEMO_SECONDS, fps=DEMO_FPS).n_frames
    assert any(rows[n]["repaired"] for n in good), "no demo blend failed its check: the repair path went untested"
    # the gain on IMFs 1-2 does change the blend
    a, b = (read_bvh(out / rows[n]["outputs"]["blend_bvh"]).values for n in ("base__gain=0.5", "base__gain=8"))
    assert np.abs(a - b).max() > 1e-3
    assert rows["bad_key"]["status"] == "error" and rows["bad_key"]["error"]["stage"] == "load"
    assert "gian" in rows["bad_key"]["error"]["message"] and "\n" not in rows["bad_key"]["error"]["message"]
    assert rows["bad_file"]["status"] == "error" and rows["bad_file"]["error"]["kind"] == "BVHError"
    assert "garbage.bvh" in rows["bad_file"]["error"]["message"]
    diverging = rows["diverging"]["error"]
    assert diverging["stage"] == "decompose" and diverging["kind"] == "ConvergenceError", diverging
    assert outcome.exit_status == 2
    html = (out / "report.html").read_text()
    assert html.count("data:image/png;base64,") == 6  # a thumbnail and a spectrum per blend
    for r in outcome.rows:
        assert row_problems(r) == [], (r["scenario"], row_problems(r))
    failing = [r for r in outcome.rows if r["status"] == "fail"]
    for r in failing:  # the reasons reach the summary
        assert r["failures"] and all(f["value"] > f["limit"] for f in r["failures"])
    summary = (out / "summary.csv").read_text()
    assert all(describe_failure(r["failures"][0]) in summary for r in failing)


def test_corrupt_cache_entry_is_detected_and_recomputed_and_videos_are_linked(client, sweep, first_batch):
    root, paths = sweep
    out1, _outcome1 = first_batch
    (entry,) = [p for p in (root / "cache").rglob("*.npz")]
    data = bytearray(entry.read_bytes())
    data[len(data) // 2] ^= 0xFF  # one flipped byte in the middle of the arrays
    entry.write_bytes(bytes(data))
    out = root / "again"
    jobs = make_jobs([paths[1]], out)
    settings = BatchSettings(cache_dir=str(root / "cache"), render="video", repair="never")
    said = []
    outcome = run_batch(jobs, settings, out, client=client, progress=False, log=said.append)
    (row,) = outcome.rows
    assert (out / row["outputs"]["video"]).stat().st_size > 1000
    (page,) = page_data([row], out_dir=out)["rows"]
    assert page["href"]["preview"] == row["outputs"]["video"]  # the thumbnail opens the video
    assert (out / row["outputs"]["findings"]).stat().st_size > 10_000  # the findings, drawn
    assert page["href"]["findings"] == row["outputs"]["findings"]
    assert row["cache"]["recomputed_corrupt"] == 1 and row["cache"]["hits"] == 0
    (incident,) = row["incidents"]  # the worker's warning reaches the row (and the client's output)
    assert incident["kind"] == "cache" and " is corrupt (" in incident["message"]
    assert said == [f"{row['scenario']}: cache: {incident['message']}"]
    before = read_bvh(out1 / f"scenarios/{row['scenario']}/blend.bvh").values
    assert np.array_equal(read_bvh(out / row["outputs"]["blend_bvh"]).values, before)  # same blend
    assert len(read_rows(out / RESULTS_NAME)) == 1



def test_a_scenario_reads_its_cache_entry_once(sweep, first_batch, tmp_path, monkeypatch):
    """decompose hands its decompositions to blend (same process): one read of the entry."""
    from hhtsim.batch.pipeline import default_pipeline
    from hhtsim.batch.stages import StageDone, run_locally
    from hhtsim.hht.cache import DecompositionCache

    root, paths = sweep
    reads = []
    real_read = DecompositionCache._read
    monkeypatch.setattr(DecompositionCache, "_read", staticmethod(lambda *a: reads.append(a[0]) or real_read(*a)))
    (job,) = make_jobs([paths[0]], tmp_path)
    done = run_locally(default_pipeline(), job, BatchSettings(cache_dir=str(root / "cache"), render="none",
                                                                repair="never"))
    assert isinstance(done, StageDone) and done.value["cache"]["hits"] == 1
    assert len(reads) == 1, reads


def test_the_scenarios_of_one_dance_share_its_humanoid_and_the_blend_is_the_same(tmp_path):
    """The body the batch builds once per worker is the one humanoid_for_blend builds, and the
    arm pass given it moves the arms as the one that builds its own."""
    from hhtsim.batch import pipeline as P
    from hhtsim.edit.blend import run_blend
    from hhtsim.io.scenario import load_scenario
    from hhtsim.physics.check import humanoid_for_blend
    from hhtsim.physics.contacts_pass import blend_arm_pass

    base = write_demo_scenario(tmp_path)
    base.write_text(base.read_text().replace('skeleton = "steps"', 'skeleton = "steps"\nseparate_arms = true'))
    (job,) = make_jobs([base], tmp_path / "out")
    settings = BatchSettings(data_root=str(tmp_path), cache_dir=str(tmp_path / "cache"))
    P._BODIES.clear()
    scenario = P.load(job, settings)
    first = P.blend(job, settings, scenario, P.decompose(job, settings, scenario))
    assert len(P._BODIES) == 1  # the arm pass and the check: one body
    again = P.blend(job, settings, P.load(job, settings), P.decompose(job, settings, P.load(job, settings)))
    assert again.humanoid is first.humanoid and len(P._BODIES) == 1
    assert np.array_equal(again.motion.values, first.motion.values)
    plain = run_blend(load_scenario(job.path), data_root=settings.data_root, cache_dir=settings.cache_dir,
                      progress=False, arm_pass=blend_arm_pass)  # the arm pass builds its own body
    assert plain.report["output"]["arm_pass"] is not None
    assert np.array_equal(plain.motion.values, first.motion.values)
    assert humanoid_for_blend(plain).xml == first.humanoid.xml
