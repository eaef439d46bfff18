"""Batch rows against their documented schema (docs/batch_rows.md), and summary.csv's columns."""

from __future__ import annotations

import csv
import re
from pathlib import Path

import pytest

from hhtsim.batch.results import error_row, make_row, write_summary_csv
from hhtsim.batch.schema import ROW_FIELDS, ROW_KEYS, ROW_SCHEMA, ROW_VERSION, metric_unit, row_problems
from hhtsim.batch.stages import Job, ScenarioOutcome, StageDone, StageFailure

DOC = Path(__file__).resolve().parents[1] / "docs" / "batch_rows.md"
JOB = Job("gain=2", "/s/gain=2.toml", "abc", "/out/scenarios/gain=2", {"operations[0].gain": 2.0})
FIELDS = {"verdict": "fail", "penalty": 1.25, "metrics": {"skate_ratio": 0.3, "pfc": None},
          "failures": [{"metric": "skate_ratio", "value": 0.3, "limit": 0.05, "gate": "absolute"}],
          "repaired": True, "blend_verdict": "fail", "blend_penalty": 2.5,
          "cache": {"hits": 1, "misses": 0, "recomputed_corrupt": 0, "keys": ["k"]}, "fidelity": {},
          "incidents": [{"kind": "cache", "message": "cache entry x is corrupt"}],
          "outputs": {"thumbnail": "/out/scenarios/gain=2/thumbnail.png"}, "extra": 7}


def _outcome(result):
    return ScenarioOutcome(result, "tcp://w:1", "2026-12-21T10:00:00Z", 4.5,
                           ({"kind": "worker-died", "stage": "check", "worker": "tcp://w:2", "message": "died"},))


def test_the_documented_schema_lists_every_key_with_its_types():
    doc = DOC.read_text()
    assert f'"schema": "{ROW_SCHEMA}"`, version {ROW_VERSION}' in doc
    table = dict(re.findall(r"^\| `(\w+)` \| ([a-z ]+) \|", doc, re.M))
    assert list(table) == list(ROW_KEYS)
    assert all(table[k] == " or ".join(types) for k, (types, _) in ROW_FIELDS.items())


def test_rows_of_every_kind_have_the_full_key_set_and_validate():
    done = make_row(JOB, _outcome(StageDone(FIELDS, {"blend": 1.0, "check": 2.0}, "tcp://w:1")))
    failed = make_row(JOB, _outcome(StageFailure("blend", "ScenarioError", "bad key\n'gian'", {"load": 0.1})))
    crashed = error_row(JOB, None, "KilledWorker", "died 4 times")
    for row in (done, failed, crashed):
        assert list(row)[: len(ROW_KEYS)] == list(ROW_KEYS) and row_problems(row) == [], row_problems(row)
    assert done["extra"] == 7 and done["wall_s"] == 4.5 and done["worker"] == "tcp://w:1"
    assert [i["kind"] for i in done["incidents"]] == ["cache", "worker-died"]  # the stage's, then the task's
    assert failed["error"] == {"stage": "blend", "kind": "ScenarioError", "message": "bad key 'gian'"}
    assert failed["timings_s"] == {"load": 0.1} and failed["metrics"] is None and failed["failures"] is None
    assert failed["incidents"][0]["kind"] == "worker-died"
    bare = make_row(JOB, StageDone(FIELDS, {"blend": 1.0}, "tcp://w:1"))  # no task facts: incidents once
    assert bare["incidents"] == FIELDS["incidents"] and row_problems(bare) == []


@pytest.mark.parametrize("change, problem", [
    (lambda r: r.pop("cache"), "missing key 'cache'"),
    (lambda r: r.update(version=1), "schema/version"),
    (lambda r: r.update(penalty="high"), "penalty: string where number or null is expected"),
    (lambda r: r.update(status="error"), "error must be set exactly when status is 'error'"),
    (lambda r: r.update(verdict="pass"), "differs from status"),
    (lambda r: r.update(failures=[{"metric": "x", "value": None, "limit": 1}]), "failure {"),
    (lambda r: r.update(metrics={"x": float("nan")}), "metrics.x: nan is not a finite number"),
    (lambda r: r.update(incidents=[{"kind": "cache"}]), "incident {'kind': 'cache'}"),
])
def test_row_problems_names_what_is_wrong(change, problem):
    row = make_row(JOB, _outcome(StageDone(FIELDS, {"blend": 1.0}, "tcp://w:1")))
    change(row)
    assert any(problem in p for p in row_problems(row)), row_problems(row)


def test_summary_csv_says_why_with_units_and_both_times(tmp_path):
    done = make_row(JOB, _outcome(StageDone(FIELDS, {"blend": 1.0, "check": 2.0}, "tcp://w:1")))
    failed = error_row(JOB, "blend", "ScenarioError", "bad key")
    path = write_summary_csv(tmp_path / "summary.csv", [done, failed])
    rows = list(csv.DictReader(path.open()))
    assert rows[0]["failures"] == "skate_ratio 0.3 > 0.05"
    assert rows[0]["skate_ratio [fraction]"] == "0.3" and rows[0]["pfc [1e-4 m^2/frame^2]"] == ""
    assert (rows[0]["repaired"], rows[0]["blend_verdict"], rows[0]["blend_penalty [1]"]) == ("true", "fail", "2.5")
    assert (rows[0]["cache_hits [count]"], rows[0]["cache_misses [count]"]) == ("1", "0")
    assert rows[0]["stage_time [s]"] == "3.000" and rows[0]["wall_time [s]"] == "4.500"
    assert rows[0]["incidents"] == "cache: cache entry x is corrupt; worker-died: died"
    assert rows[1]["error"] == "blend: ScenarioError: bad key" and rows[1]["wall_time [s]"] == ""


def test_metric_units_from_their_names():
    assert [metric_unit(m) for m in ("skating_mm_per_contact_frame", "slide_speed_median_m_s", "skate_ratio",
                                     "ground_penetration_max_mm", "self_penetration_severity_limbs", "pfc",
                                     "root_residual_bw_p95", "root_residual_torque_bw_m_p95", "duration_s", "n_plants")] == [
        "mm/frame", "m/s", "fraction", "mm", "ratio*s", "1e-4 m^2/frame^2", "body weight", "body weight*m", "s",
        "count"]
