"""optimise_blend: gains and trend weights of a scenario searched for a lower penalty."""

from __future__ import annotations

import numpy as np
import pytest

from hhtsim.errors import ParameterError
from hhtsim.io.scenario import scenario_from_dict
from hhtsim.physics.optimise import blend_parameters, optimise_blend, with_parameters


def _scenario(folder, ops):
    return scenario_from_dict(
        {"description": "opt", "inputs": {"a": {"file": "a.bvh"}, "b": {"file": "lean.bvh"}},
         "decomposition": {"seed": 0}, "operations": ops, "output": {"skeleton": "a"}},
        base_dir=folder)


def test_parameters_are_gains_and_trend_weights(blend_dances):
    sc = _scenario(blend_dances, [{"op": "replace", "from": "b", "joints": "upper", "gain": 1.5},
                                  {"op": "trend", "from": "b", "weight": 0.5},
                                  {"op": "drop", "joints": "head", "imfs": 1}])
    params = blend_parameters(sc)
    assert [(p.index, p.key, p.requested, p.lower, p.upper) for p in params] == [
        (0, "gain", 1.5, 0.0, 3.0), (1, "weight", 0.5, 0.0, 1.0)]
    moved = with_parameters(sc, params, [0.7, 0.2])
    assert moved.operations[0].get("gain") == 0.7 and moved.operations[1].get("weight") == 0.2


def test_optimise_lowers_the_objective(blend_dances, blend_cache_dir):
    sc = _scenario(blend_dances, [{"op": "trend", "from": "b", "weight": 1.0}])
    found = optimise_blend(sc, cache_dir=blend_cache_dir, max_evals=5, progress=False)
    assert len(found.history) >= 3
    assert found.history[0]["values"] == [1.0] and found.history[0]["deviation"] == 0.0
    assert found.objective <= found.requested_objective
    assert found.objective == pytest.approx(min(h["objective"] for h in found.history))
    best = min(found.history, key=lambda h: h["objective"])
    assert found.report.penalty == pytest.approx(best["penalty"])
    assert found.objective == pytest.approx(best["penalty"] + found.lam * best["deviation"])
    assert 0.0 <= found.values[0] <= 1.0
    assert found.scenario.operations[0].get("weight") == pytest.approx(found.values[0])
    assert found.report.matches(found.result.motion)
    assert np.isfinite(found.to_json()["penalty"])


def test_a_scenario_without_parameters_is_refused(blend_dances):
    sc = _scenario(blend_dances, [{"op": "drop", "joints": "head", "imfs": 1}])
    with pytest.raises(ParameterError, match="no gain or trend weight to optimise"):
        optimise_blend(sc, progress=False)
    with pytest.raises(ParameterError, match="lam=-1"):
        optimise_blend(sc, lam=-1, progress=False)


def test_keyframed_gains_and_weights_are_kept_as_drawn(blend_dances):
    sc = _scenario(blend_dances, [
        {"op": "replace", "from": "b", "joints": "upper", "gain": [[0.0, 0.0], [1.0, 1.0]]},
        {"op": "trend", "from": "b", "weight": [[0.0, 0.0], [1.0, 0.5]]},
        {"op": "gain", "joints": "arms", "gain": 1.2}])
    params = blend_parameters(sc)
    assert [(p.index, p.key) for p in params] == [(2, "gain")]  # only the plain number is searched
    keyed = _scenario(blend_dances, [{"op": "trend", "from": "b", "weight": [[0.0, 0.0], [1.0, 1.0]]}])
    with pytest.raises(ParameterError, match="no gain or trend weight to optimise"):
        optimise_blend(keyed, progress=False)
