"""The quality report: per-frame series, summary, thresholds, verdict and penalty.

Written as strict JSON (``"format": "hhtsim.quality"``) through :mod:`hhtsim.io.jsonio`; the
top-level ``summary`` holds the numbers scripts gate on. The ``fingerprint`` (frames, fps,
sha256 of the motion's values, joint names) says which motion a report belongs to.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import numpy as np

from .._arrays import readonly
from ..errors import ParameterError
from ..motion.motion import Motion
from .thresholds import Thresholds

__all__ = ["FORMAT", "QualityReport", "fingerprint", "same_motion", "read_report"]

FORMAT = "hhtsim.quality"
#: 2 (hhtsim 0.3): contacts by sole height, floor offset, slide speeds per plant and window,
#: self-penetration severity, contact-force residual, published metrics, the relative gate as a
#: difference (``thresholds.sources``, ``failures[].gate``); docs/quality_report.md.
VERSION = 2
_BOOL_SERIES = ("contact_left", "contact_right", "sliding_left", "sliding_right", "supported")


#: Relative tolerance of :meth:`QualityReport.matches`: a motion written to BVH (10 significant
#: digits) and read back still matches its report; any real edit is far larger.
MATCH_RTOL = 1e-8


def _sample_frames(n_frames: int) -> list[int]:
    return sorted({0, n_frames // 4, n_frames // 2, (3 * n_frames) // 4, max(n_frames - 1, 0)})


def fingerprint(motion: Motion) -> dict:
    """Which motion a report is of.

    Frames, fps, joint names, the sha256 of the float64 values (exact identity), and per-channel
    mean, min and max plus the values of five frames, so that the same motion after a BVH round
    trip (values rounded to 10 significant digits, frame time too) is still recognised.
    """
    values = np.ascontiguousarray(motion.values, dtype=np.float64)
    frames = _sample_frames(motion.n_frames)
    return {
        "n_frames": int(motion.n_frames),
        "fps": float(motion.fps),
        "sha256": hashlib.sha256(values.tobytes()).hexdigest(),
        "joint_names": list(motion.skeleton.joint_names),
        "channel_mean": values.mean(axis=0).tolist(),
        "channel_min": values.min(axis=0).tolist(),
        "channel_max": values.max(axis=0).tolist(),
        "sample_frames": frames,
        "sample_values": values[frames].tolist(),
    }


def same_motion(recorded: Mapping, motion: Motion, rtol: float = MATCH_RTOL) -> bool:
    """True when ``recorded`` (a :func:`fingerprint`) describes ``motion``, up to ``rtol``."""
    fp = fingerprint(motion)
    if recorded.get("n_frames") != fp["n_frames"] or recorded.get("joint_names") != fp["joint_names"]:
        return False
    if recorded.get("sha256") == fp["sha256"] and recorded.get("fps") == fp["fps"]:
        return True
    try:
        fps = float(recorded["fps"])
        stats = [np.asarray(recorded[k], dtype=np.float64) for k in
                 ("channel_mean", "channel_min", "channel_max", "sample_values")]
    except (KeyError, TypeError, ValueError):
        return False  # a report without the statistics matches only exactly
    if not abs(fps - fp["fps"]) <= rtol * fp["fps"] or recorded.get("sample_frames") != fp["sample_frames"]:
        return False
    scale = 1.0 + np.abs(np.asarray(fp["channel_min"])).clip(min=np.abs(fp["channel_max"]))
    for got, want in zip(stats, (fp["channel_mean"], fp["channel_min"], fp["channel_max"],
                                 fp["sample_values"])):
        want = np.asarray(want, dtype=np.float64)
        if got.shape != want.shape or not np.all(np.abs(got - want) <= rtol * scale):
            return False
    return True


@dataclass(frozen=True, eq=False)
class QualityReport:
    """What :func:`hhtsim.physics.check_motion` found.

    Attributes
    ----------
    fingerprint : Mapping
        See :func:`fingerprint`.
    series : Mapping name -> np.ndarray [shape=(T,)]
        ``contact_left/right``, ``sliding_left/right``, ``supported`` (bool);
        ``skate_left_mm``, ``skate_right_mm``, ``sole_left_mm``, ``sole_right_mm``,
        ``lowest_point_mm``, ``ground_penetration_mm``, ``floating_mm``,
        ``self_penetration_mm`` (mm); ``root_force_x/y/z_bw``, ``root_residual_bw`` (body
        weights).
    self_penetration_events : tuple of dict
        ``bodies`` [a, b], ``frames`` [first, last], ``max_depth_mm``, ``geoms``.
    summary : Mapping
        The metrics (keys of the README table) and ``penalty``.
    thresholds : Thresholds
    limits : Mapping summary key -> gate limit for this figure's height and frame rate
        (``max(limit, allow)``: the absolute limit unless a relative gate raised it)
    verdict : str
        "pass" or "fail".
    failures : tuple of dict
        ``metric``, ``value``, ``limit`` for each exceeded limit.
    penalty : float
    penalty_terms : Mapping
    humanoid : Mapping
        Height, mass, model sha256 and how it was built.
    simulation : Mapping
        Optional (``hhtsim check --simulate``): the physics simulation's figures
        (:func:`hhtsim.physics.simreport.simulation_summary`) with its gated ``metrics``,
        ``limits`` and ``verdict`` (:func:`hhtsim.physics.simgate.with_simulation`); a figure
        over its limit is among the failures (``"gate": "simulation"``).
    """

    fingerprint: Mapping
    series: Mapping
    self_penetration_events: tuple
    summary: Mapping
    thresholds: Thresholds
    limits: Mapping
    verdict: str
    failures: tuple
    penalty: float
    penalty_terms: Mapping = field(default_factory=dict)
    humanoid: Mapping = field(default_factory=dict)
    missing: tuple = ()
    simulation: Mapping = field(default_factory=dict)

    def __post_init__(self):
        series = {}
        for k, v in self.series.items():
            series[k] = readonly(v, bool if k in _BOOL_SERIES else np.float64)
        object.__setattr__(self, "series", MappingProxyType(series))
        for k in ("fingerprint", "summary", "limits", "penalty_terms", "humanoid"):
            object.__setattr__(self, k, MappingProxyType(dict(getattr(self, k))))
        object.__setattr__(self, "self_penetration_events", tuple(self.self_penetration_events))
        object.__setattr__(self, "failures", tuple(self.failures))
        object.__setattr__(self, "missing", tuple(self.missing))
        if self.verdict not in ("pass", "fail"):
            raise ParameterError(f"verdict={self.verdict!r} must be 'pass' or 'fail'")

    @property
    def passed(self) -> bool:
        return self.verdict == "pass"

    def matches(self, motion: Motion) -> bool:
        """True when this report is of ``motion``: same frames, joints, fps and values, also
        after a BVH round trip of the motion (see :func:`same_motion`)."""
        return same_motion(self.fingerprint, motion)

    def to_json(self) -> dict:
        return {
            "format": FORMAT,
            "version": VERSION,
            "verdict": self.verdict,
            "summary": dict(self.summary),
            "penalty": self.penalty,
            "penalty_terms": dict(self.penalty_terms),
            "failures": list(self.failures),
            "missing": list(self.missing),
            "limits": dict(self.limits),
            "thresholds": self.thresholds.to_dict(),
            "fingerprint": dict(self.fingerprint),
            "humanoid": dict(self.humanoid),
            "self_penetration_events": list(self.self_penetration_events),
            "series": {k: v.tolist() for k, v in self.series.items()},
            **({"simulation": dict(self.simulation)} if self.simulation else {}),
        }

    @classmethod
    def from_json(cls, d: Mapping, *, source: str = "report") -> QualityReport:
        if not isinstance(d, Mapping) or d.get("format") != FORMAT:
            raise ParameterError(f"{source}: not an hhtsim quality report (\"format\": {FORMAT!r} missing)")
        try:
            series = {k: np.array([np.nan if x is None else x for x in v],
                                  dtype=bool if k in _BOOL_SERIES else np.float64)
                      for k, v in d["series"].items()}
            summary = {k: (float("nan") if v is None else v) for k, v in d["summary"].items()}
            return cls(
                fingerprint=d["fingerprint"], series=series,
                self_penetration_events=d.get("self_penetration_events", []), summary=summary,
                thresholds=Thresholds.from_dict(d["thresholds"], source=f"{source}: thresholds"),
                limits=d["limits"], verdict=d["verdict"], failures=d.get("failures", []),
                penalty=float(d["penalty"]), penalty_terms=d.get("penalty_terms", {}),
                humanoid=d.get("humanoid", {}), missing=d.get("missing", []),
                simulation=d.get("simulation", {}),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise ParameterError(f"{source}: malformed quality report ({type(exc).__name__}: {exc})") from None

    def write(self, path) -> Path:
        from ..io.jsonio import write_json

        return write_json(path, self.to_json())

    def format_summary(self) -> str:
        """A few lines for the terminal."""
        s = self.summary
        def num(key, fmt=".1f", scale=1.0):
            v = s.get(key)
            return "n/a" if v is None or not np.isfinite(v) else format(scale * v, fmt)

        lines = [
            (f"verdict      {self.verdict.upper()}  (penalty {self.penalty:.3f}; limits for a "
             f"{s['height_m']:.2f} m, {s['mass_kg']:.0f} kg figure)"),
            (f"feet         slide {num('slide_speed_median_m_s', '.3f')} m/s per plant (median), "
             f"{num('slide_speed_window_p95_m_s', '.3f')} m/s in the worst 5 % of windows, "
             f"{num('plant_slide_max_mm', '.0f')} mm in the longest; skate ratio "
             f"{num('skate_ratio', '.1f', 100)} %; down {num('contact_ratio', '.0f', 100)} % of frames"),
            (f"floor        offset {num('floor_offset_mm')} mm; penetration max "
             f"{num('ground_penetration_max_mm')} mm, mean {num('ground_penetration_mean_mm')} mm; "
             f"floating {num('floating_mean_mm')} mm"),
            (f"self         penetration max {num('self_penetration_max_mm')} mm, worst event "
             f"{num('self_penetration_severity', '.2f')} ratio-s, in "
             f"{s.get('self_penetration_frames', 0)} frames ({s.get('self_penetration_events', 0)} events)"),
            (f"dynamics     PFC {num('pfc', '.3f')}; residual root force p95 "
             f"{num('root_residual_bw_p95', '.2f')} body weights, torque "
             f"{num('root_residual_torque_bw_m_p95', '.2f')} BW x height; support violations "
             f"{num('support_violation_ratio', '.1f', 100)} % of contact frames"),
        ]
        if "self_penetration_added_severity" in s:
            lines.append(f"added        self-penetration over the sources: worst event "
                         f"{num('self_penetration_added_severity', '.2f')} ratio-s, "
                         f"{num('self_penetration_added_max_mm')} mm deep")
        if self.thresholds.sources:
            lines.append("gate         relative: each metric against the worst source plus its margin")
        for f in self.failures:
            src = f" (source {f['source']:.4g})" if "source" in f else ""
            lines.append(f"over limit   {f['metric']} = {f['value']:.4g} > {f['limit']:.4g}"
                         f" [{f.get('gate', 'absolute')}]{src}")
        return "\n".join(lines)


def read_report(path) -> QualityReport:
    """Read a report written by :meth:`QualityReport.write` (or ``hhtsim check --report``)."""
    from ..io.jsonio import read_json

    p = Path(path)
    try:
        data = read_json(p)
    except OSError as exc:
        raise ParameterError(f"{p}: cannot read ({exc.strerror or exc})") from None
    except ValueError as exc:
        raise ParameterError(f"{p}: not valid JSON ({exc})") from None
    return QualityReport.from_json(data, source=str(p))
