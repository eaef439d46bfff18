"""The order a batch sends its scenarios in (hhtsim/batch/costs.py): longest first, by the
seconds an earlier batch measured, else by the seconds of motion each scenario works on."""

from __future__ import annotations

import json

import batch_standins as sb
import pytest
from batch_standins import write_demo_scenario

from hhtsim.batch.costs import COSTS_NAME, cost_key, estimated_s, longest_first, read_costs, record_costs
from hhtsim.batch.jobs import make_jobs
from hhtsim.batch.stages import BatchSettings


def _rows(jobs, seconds, status="pass"):
    return [{"scenario": j.name, "status": status, "wall_s": s} for j, s in zip(jobs, seconds)]


def test_measured_seconds_order_the_next_batch_longest_first(tmp_path):
    settings = BatchSettings(cache_dir=str(tmp_path / "cache"))
    (tmp_path / "cache").mkdir()
    jobs = sb.jobs(tmp_path / "out", ["a", "b", "c", "d"])
    assert longest_first(jobs, settings) == jobs  # nothing known: the given order
    record_costs(settings, jobs, _rows(jobs, [1.0, 5.0, 2.0, 5.0]))
    assert [j.name for j in longest_first(jobs, settings)] == ["b", "d", "c", "a"]  # ties keep their order
    # another render or repair setting is another cost
    assert longest_first(jobs, BatchSettings(cache_dir=settings.cache_dir, render="video")) == jobs
    # error rows say nothing of a scenario's cost; newer rows replace older ones
    record_costs(settings, jobs, _rows(jobs[:1], [9.0]) + _rows(jobs[1:2], [0.5], "error"))
    assert read_costs(settings)[cost_key(jobs[0], settings)] == 9.0
    assert read_costs(settings)[cost_key(jobs[1], settings)] == 5.0
    doc = json.loads((tmp_path / "cache" / COSTS_NAME).read_text())
    assert doc["format"] == "hhtsim.batch-costs" and doc["version"] == 1


@pytest.mark.parametrize("text", ["", "{", '{"format": "other", "version": 1, "seconds": {}}', "[1, 2]"])
def test_an_unreadable_or_foreign_record_is_ignored(tmp_path, text):
    settings = BatchSettings(cache_dir=str(tmp_path))
    (tmp_path / COSTS_NAME).write_text(text)
    jobs = sb.jobs(tmp_path / "out", ["a", "b"])
    assert read_costs(settings) == {}
    assert longest_first(jobs, settings) == jobs
    record_costs(settings, jobs, _rows(jobs, [1.0, 2.0]))  # and replaced by a sound one
    assert [j.name for j in longest_first(jobs, settings)] == ["b", "a"]


def test_without_a_cache_nothing_is_recorded(tmp_path):
    jobs = sb.jobs(tmp_path / "out", ["a", "b"])
    record_costs(BatchSettings(), jobs, _rows(jobs, [1.0, 2.0]))
    assert longest_first(jobs, BatchSettings()) == jobs
    assert not list(tmp_path.rglob(COSTS_NAME))


def test_unmeasured_scenarios_are_estimated_from_the_motion_they_use(tmp_path):
    base = write_demo_scenario(tmp_path)  # two 3 s dances
    text = base.read_text()
    files = {}
    for name, extra in (("whole", ""), ("half", "span = [0.0, 0.5]\n"), ("one_s", "max_duration_s = 1.0\n")):
        files[name] = tmp_path / f"{name}.toml"
        files[name].write_text(text.replace('file = "dances/steps.bvh"\n', f'file = "dances/steps.bvh"\n{extra}'))
    (tmp_path / "broken.toml").write_text("[inputs")
    jobs = make_jobs([files["one_s"], tmp_path / "broken.toml", files["half"], files["whole"]], tmp_path / "out")
    settings = BatchSettings(data_root=str(tmp_path), cache_dir=str(tmp_path / "cache"))
    est = {j.name: estimated_s(j, settings) for j in jobs}
    # (steps' seconds + arms' 3 s) x 2 inputs
    assert est["whole"] == pytest.approx(2 * (3.0 + 3.0), rel=0.05)
    assert est["half"] == pytest.approx(2 * (1.5 + 3.0), rel=0.05)
    assert est["one_s"] == pytest.approx(2 * (1.0 + 3.0), rel=0.05)
    assert est["broken"] == 0.0  # it becomes an error row in its load stage
    assert [j.name for j in longest_first(jobs, settings)] == ["whole", "half", "one_s", "broken"]
    # measured seconds go first, and scale the estimates of the others (by the median ratio)
    (tmp_path / "cache").mkdir()
    record_costs(settings, jobs, _rows([jobs[3], jobs[2]], [1.0, 100.0]))  # whole 1 s, half 100 s
    assert [j.name for j in longest_first(jobs, settings)] == ["half", "one_s", "whole", "broken"]


def test_the_batch_runs_the_longest_scenarios_first(tmp_path):
    from hhtsim.batch.cluster import open_client
    from hhtsim.batch.runner import run_batch

    out = tmp_path / "out"
    settings = BatchSettings(cache_dir=str(tmp_path / "cache"), render="none")
    jobs = sb.jobs(out, [f"s{i}" for i in range(6)])
    (tmp_path / "cache").mkdir()
    record_costs(settings, jobs, _rows(jobs, [1, 2, 3, 4, 5, 6]))
    with open_client(workers=1) as (client, _):
        outcome = run_batch(jobs, settings, out, pipeline=sb.PIPELINE, client=client, progress=False)
        # the batch's worker setup keeps parsed BVH files (a sweep's scenarios share their dances)
        kept = client.run(lambda: __import__("hhtsim.io.bvh", fromlist=["_PARSED"])._PARSED is not None)
        assert list(kept.values()) == [True]
    assert sb.executions(out) == [f"s{i}" for i in reversed(range(6))]
    assert [r["scenario"] for r in outcome.rows] == [j.name for j in jobs]  # rows stay in job order
    measured = read_costs(settings)  # the batch recorded its own seconds for the next one
    assert all(0.1 < measured[cost_key(j, settings)] < 6 for j in jobs)


def test_a_large_batch_is_not_held_back_estimating(tmp_path, monkeypatch):
    import hhtsim.batch.costs as C

    settings = BatchSettings(cache_dir=str(tmp_path))
    jobs = sb.jobs(tmp_path / "out", ["a", "b", "c", "d"])
    record_costs(settings, jobs, _rows(jobs[2:], [1.0, 7.0]))
    monkeypatch.setattr(C, "MAX_ESTIMATES", 1)
    monkeypatch.setattr(C, "estimated_s", lambda *a: pytest.fail("estimated"))
    # a and b unmeasured: the median measured (7) each, keeping their order
    assert [j.name for j in longest_first(jobs, settings)] == ["a", "b", "d", "c"]


def test_a_cache_folder_that_cannot_take_the_record_is_no_failure(tmp_path):
    settings = BatchSettings(cache_dir=str(tmp_path / "gone"))  # no such folder
    jobs = sb.jobs(tmp_path / "out", ["a"])
    record_costs(settings, jobs, _rows(jobs, [1.0]))
    assert read_costs(settings) == {}
