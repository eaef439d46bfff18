"""``optimise_blend``: search a scenario's blend parameters for a physically plausible blend.

The parameters are the gain of every IMF operation (``gain``, ``add``, ``subtract``,
``replace``: how strongly the chosen band enters) and the weight of every ``trend`` operation
(the trend mix). The objective is

    J(theta) = penalty(blend(theta)) + lambda * sum_i ((theta_i - r_i) / s_i)^2

with r_i the value the scenario requests (1 where it says nothing) and s_i = ``max(|r_i|, 1)``:
the quality penalty of the blend (:mod:`hhtsim.physics.penalty`, judged on a humanoid fitted
to the base dance's unedited clip) plus lambda times the squared relative deviation from the
requested blend. It is minimised with scipy.optimize.minimize (Powell, bounded: gains in
[0, 2 s_i], trend weights in [0, 1]); every evaluation reruns the blend, whose decomposition
comes from the cache after the first.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._progress import progress as _progress
from ..errors import ParameterError
from .thresholds import Thresholds

__all__ = ["BlendParameter", "OptimisedBlend", "blend_parameters", "optimise_blend", "with_parameters"]

GAIN_OPS = ("gain", "add", "subtract", "replace")


@dataclass(frozen=True)
class BlendParameter:
    """One searchable number of a scenario: ``operations[index].key``."""

    index: int
    key: str
    label: str
    requested: float
    lower: float
    upper: float

    @property
    def scale(self) -> float:
        return max(abs(self.requested), 1.0)


@dataclass(frozen=True, eq=False)
class OptimisedBlend:
    """What :func:`optimise_blend` found.

    Attributes
    ----------
    scenario : Scenario
        The scenario with the best parameters written in.
    parameters : tuple of BlendParameter
    values : np.ndarray [shape=(P,)]
        Best parameter values, in ``parameters`` order.
    result : BlendResult
        The blend at those values.
    report : QualityReport
        Its quality report.
    objective : float
        J at the best values; ``requested_objective`` and ``requested_penalty`` are J and the
        penalty of the blend as the scenario asked for it.
    history : tuple of dict
        Every evaluation: ``values``, ``penalty``, ``deviation``, ``objective``.
    """

    scenario: object
    parameters: tuple
    values: np.ndarray
    result: object
    report: object
    objective: float
    requested_objective: float
    requested_penalty: float
    lam: float
    history: tuple = field(default_factory=tuple)

    def to_json(self) -> dict:
        return {
            "parameters": [{"operation": p.index, "key": p.key, "label": p.label,
                            "requested": p.requested, "found": float(v), "bounds": [p.lower, p.upper]}
                           for p, v in zip(self.parameters, self.values)],
            "lambda": self.lam, "objective": self.objective,
            "requested_objective": self.requested_objective,
            "requested_penalty": self.requested_penalty, "penalty": self.report.penalty,
            "verdict": self.report.verdict, "evaluations": len(self.history),
            "history": list(self.history),
        }


def _plain(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def blend_parameters(scenario) -> tuple[BlendParameter, ...]:
    """The searchable parameters of a scenario (IMF-operation gains, trend weights).

    Only plain numbers are searched: a gain or weight given as keyframes or per joint group
    (:class:`hhtsim.io.scenario.WeightSpec`) is a shape over time the user drew, kept as written.
    """
    out = []
    for op in scenario.operations:
        if op.op in GAIN_OPS and _plain(op.get("gain", 1.0)):
            r = float(op.get("gain", 1.0))
            s = max(abs(r), 1.0)
            out.append(BlendParameter(op.index, "gain", op.label, r, min(0.0, r), 2.0 * s))
        elif op.op == "trend" and _plain(op.get("weight", 1.0)):
            r = float(op.get("weight", 1.0))
            out.append(BlendParameter(op.index, "weight", op.label, r, 0.0, 1.0))
    return tuple(out)


def with_parameters(scenario, parameters, values):
    """A copy of ``scenario`` with ``operations[i][key] = value`` for each parameter."""
    from ..io.scenario import scenario_from_dict

    d = scenario.to_dict()
    for p, v in zip(parameters, values):
        d["operations"][p.index][p.key] = float(v)
    return scenario_from_dict(d, base_dir=scenario.base_dir, source=scenario.source)


def optimise_blend(scenario, *, data_root=None, cache_dir=None, lam: float = 0.5,
                   max_evals: int = 40, thresholds: Thresholds | None = None,
                   progress: bool = True) -> OptimisedBlend:
    """Search the scenario's blend parameters for the lowest penalty near the requested blend.

    Parameters
    ----------
    scenario : Scenario or path of a scenario TOML file
    data_root, cache_dir
        As for :func:`hhtsim.edit.blend.run_blend` (use a cache: every evaluation blends).
    lam : float
        Weight of the squared relative deviation from the requested parameters (>= 0).
    max_evals : int
        Most blends to evaluate (>= 1; the requested blend is the first).
    thresholds : Thresholds, optional
        Default: the scenario's ``[check]`` table.
    progress : bool

    Returns
    -------
    OptimisedBlend
    """
    from scipy.optimize import minimize

    from ..edit.blend import run_blend
    from ..io.scenario import Scenario, load_scenario
    from .check import check_motion, humanoid_for_blend, relative_thresholds
    from .contacts_pass import blend_arm_pass

    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    if not (np.isfinite(lam) and lam >= 0):
        raise ParameterError(f"lam={lam} must be a finite number >= 0")
    if int(max_evals) < 1:
        raise ParameterError(f"max_evals={max_evals} must be >= 1")
    params = blend_parameters(scenario)
    if not params:
        raise ParameterError(f"{scenario.source}: no gain or trend weight to optimise "
                             f"(operations: {', '.join(op.op for op in scenario.operations) or 'none'})")
    th = thresholds if thresholds is not None else Thresholds.from_dict(
        scenario.check, source=f"{scenario.source} [check]")
    requested = np.array([p.requested for p in params])
    scales = np.array([p.scale for p in params])
    body = gate = None
    cache: dict[tuple, tuple] = {}
    history: list[dict] = []
    bar = _progress("optimise blend", total=int(max_evals), unit="blend", show=progress)

    def evaluate(x):
        nonlocal body, gate
        x = np.clip(np.asarray(x, float), [p.lower for p in params], [p.upper for p in params])
        key = tuple(np.round(x, 9))
        if key in cache:
            return cache[key]
        result = run_blend(with_parameters(scenario, params, x), data_root=data_root,
                           cache_dir=cache_dir, progress=False, arm_pass=blend_arm_pass)
        if body is None:  # one body and gate for every evaluation: the sources do not change
            body = humanoid_for_blend(result)
            gate = relative_thresholds(th, result.sources.values(), body)
        report = check_motion(result.motion, body, gate, progress=False)
        deviation = float(np.sum(((x - requested) / scales) ** 2))
        objective = report.penalty + lam * deviation
        cache[key] = (objective, result, report, x)
        history.append({"values": x.tolist(), "penalty": report.penalty, "deviation": deviation,
                        "objective": objective})
        bar.update(1)
        bar.set_postfix_str(f"best {min(h['objective'] for h in history):.3f}")
        return cache[key]

    with bar:
        first = evaluate(requested)
        if max_evals > 1:
            minimize(lambda x: evaluate(x)[0], requested, method="Powell",
                     bounds=[(p.lower, p.upper) for p in params],
                     options={"maxfev": int(max_evals) - 1, "xtol": 1e-2, "ftol": 1e-3})
    best = min(cache.values(), key=lambda v: v[0])
    objective, result, report, x = best
    return OptimisedBlend(
        scenario=with_parameters(scenario, params, x), parameters=params, values=np.array(x),
        result=result, report=report, objective=float(objective),
        requested_objective=float(first[0]), requested_penalty=float(first[2].penalty),
        lam=float(lam), history=tuple(history),
    )
