"""Detection settings and gate limits of the physics check, for a figure of a reference height.

Every length and speed here is for a ``reference_height_m`` (1.70 m) figure and is scaled by
``height_m / reference_height_m`` for the humanoid being checked (PFC, which grows with the
length unit squared, by that ratio squared); ratios and body-weight units are not scaled. The
skating limit per contact frame is for ``reference_fps`` (30) and scales with 30 / fps.
The limits were calibrated on clean motion capture (``benchmarks/calibrate_physics.py``: 71
clips of ../shared/corpus and the 12 of ../shared/data; a quarter of the corpus, chosen by file
hash, held out to measure the false alarms): each is the 99th percentile of the clean clips'
values x 1.2, and at least that percentile plus the metric's margin, rounded up to two
significant digits; rig families whose clean clips sit far from the pool have limits of
their own (``DEFAULT_FAMILY_LIMITS``).

A thresholds file is TOML with these keys at the top level (or under ``[check]``, as in a
scenario), plus an optional ``[weights]`` table for the penalty; unknown keys are an error
that lists the valid ones.
"""

from __future__ import annotations

import difflib
import math
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from types import MappingProxyType

from ..errors import ParameterError

__all__ = ["DEFAULT_FAMILY_LIMITS", "DEFAULT_MARGINS", "DEFAULT_WEIGHTS", "FPS_SCALING", "LIMIT_KEYS", "RELATIVE_KEYS", "SCALING",
           "Thresholds", "normalised", "read_thresholds"]

#: Penalty weight of each gated metric (they sum to 1, so a motion with every metric at its
#: limit has penalty 1).
DEFAULT_WEIGHTS = MappingProxyType({
    "skating_mm_per_contact_frame": 0.025,
    "slide_speed_median_m_s": 0.025,
    "slide_speed_long_plants_m_s": 0.05,
    "slide_speed_stance_m_s": 0.075,
    "slide_speed_window_p95_m_s": 0.025,
    "plant_slide_max_mm": 0.05,
    "skate_ratio": 0.05,
    "floor_sink_mm": 0.075,
    "floor_lift_mm": 0.075,
    "ground_penetration_mean_mm": 0.05,
    "floating_mean_mm": 0.05,
    "self_penetration_max_mm": 0.05,
    "self_penetration_frame_ratio": 0.025,
    "self_penetration_severity_arm_chest_head": 0.15,
    "self_penetration_severity_limbs": 0.05,
    "pfc": 0.075,
    "root_residual_bw_p95": 0.05,
    "root_residual_torque_bw_m_p95": 0.025,
    "support_violation_ratio": 0.025,
})

#: summary key -> the Thresholds field holding its limit.
LIMIT_KEYS = MappingProxyType({k: f"max_{k}" for k in DEFAULT_WEIGHTS})

#: How each limit scales with the figure's height (exponent of height / reference height).
SCALING = MappingProxyType({
    "skating_mm_per_contact_frame": 1, "slide_speed_median_m_s": 1, "slide_speed_long_plants_m_s": 1,
    "slide_speed_window_p95_m_s": 1, "plant_slide_max_mm": 1, "skate_ratio": 0,
    "slide_speed_stance_m_s": 1,
    "floor_sink_mm": 1, "floor_lift_mm": 1,
    "ground_penetration_max_mm": 1, "ground_penetration_mean_mm": 1, "floating_mean_mm": 1,
    "self_penetration_max_mm": 1, "self_penetration_frame_ratio": 0,
    "self_penetration_severity_arm_chest_head": 0,
    "self_penetration_severity_limbs": 0, "pfc": 2,
    "root_residual_bw_p95": 0, "root_residual_torque_bw_m_p95": 0, "support_violation_ratio": 0,
    "self_penetration_added_severity": 0,
})
#: How each limit scales with the frame rate (exponent of fps / reference fps): skating per
#: frame is a speed times the frame time. (PFC is always evaluated at 30 fps.)
FPS_SCALING = MappingProxyType({"skating_mm_per_contact_frame": -1})

#: The smallest change of each metric that counts (for a 1.70 m figure at 30 fps, scaled like
#: its limit): the relative gate's margin (a blend fails a metric when it exceeds its worst
#: source by more than this) and the least headroom the calibration leaves above the clean
#: clips (``benchmarks/calibrate_physics.py``). About what one artefact of the smallest size
#: the gate is asked to see adds: 1 cm of floor offset, 2 mm of root drift per frame at 30 fps
#: (6 cm/s; a planted foot should not slide at all: the slide speeds' margin is a quarter of
#: it), half a second of a hand a third of its radius into the body.
DEFAULT_MARGINS = MappingProxyType({
    "skating_mm_per_contact_frame": 1.5,
    "slide_speed_median_m_s": 0.015,
    "slide_speed_long_plants_m_s": 0.015,
    "slide_speed_window_p95_m_s": 0.03,
    "slide_speed_stance_m_s": 0.015,
    "plant_slide_max_mm": 40.0,
    "skate_ratio": 0.03,
    "floor_sink_mm": 5.0,
    "floor_lift_mm": 5.0,
    "ground_penetration_max_mm": 15.0,
    "ground_penetration_mean_mm": 2.0,
    "floating_mean_mm": 5.0,
    "self_penetration_max_mm": 15.0,
    "self_penetration_frame_ratio": 0.05,
    "self_penetration_severity_arm_chest_head": 0.1,
    "self_penetration_severity_limbs": 0.1,
    "pfc": 1.0,
    "root_residual_bw_p95": 0.15,
    "root_residual_torque_bw_m_p95": 0.05,
    "support_violation_ratio": 0.05,
    # judged only against sources: the penetration a blend adds over them at matched frames
    "self_penetration_added_severity": 0.15,
})
#: Limits of rig families whose clean clips sit far from the pooled distribution (more than 2x
#: its limit, or less than 1/1.5 of it for a family of 20 clips or more;
#: ``benchmarks/calibrate_physics.py``), by the family
#: :func:`hhtsim.motion.groups.detect_naming` reads from the joint names; every other rig,
#: including rigs hhtsim has never seen, gets the pooled limits.
DEFAULT_FAMILY_LIMITS = MappingProxyType({
    "bandai": MappingProxyType({
        "skating_mm_per_contact_frame": 15.0, "plant_slide_max_mm": 1600.0, "floor_sink_mm": 5.7,
        "floor_lift_mm": 17.0, "ground_penetration_mean_mm": 2.7, "floating_mean_mm": 18.0,
        "self_penetration_max_mm": 76.0, "self_penetration_severity_arm_chest_head": 0.1,
        "self_penetration_severity_limbs": 2.1, "root_residual_bw_p95": 0.95,
        "root_residual_torque_bw_m_p95": 0.38, "support_violation_ratio": 0.2}),
    "iclone_cmu": MappingProxyType({
        "floor_lift_mm": 130.0}),
    "perfume": MappingProxyType({
        "self_penetration_severity_arm_chest_head": 1.7}),
})
#: Metrics that exist only beside sources (``check_motion(..., sources=...)``): a blend fails
#: one when it exceeds its margin. (The added depth, ``self_penetration_added_max_mm``, is
#: reported beside it: one frame's depth is no event.)
RELATIVE_KEYS = ("self_penetration_added_severity",)


def normalised(summary, height_m: float, fps: float, reference_height_m: float = 1.70,
               reference_fps: float = 30.0) -> dict[str, float]:
    """The gated metrics of a summary as for a ``reference_height_m`` figure at
    ``reference_fps`` (what the limits are given for; NaN stays NaN, None is NaN)."""
    k = reference_height_m / height_m
    rate = fps / reference_fps
    out = {}
    for key in LIMIT_KEYS:
        v = summary.get(key)
        v = float("nan") if v is None else float(v)
        out[key] = v * k ** SCALING[key] * rate ** -FPS_SCALING.get(key, 0)
    return out


@dataclass(frozen=True)
class Thresholds:
    """Settings of :func:`hhtsim.physics.check_motion` (lengths and speeds for a 1.70 m figure).

    Parameters
    ----------
    contact_height_m : a foot is down when its sole (lowest point of its geoms) is within this
        of the clip's floor level (its speed is no part of the definition: it is what skating
        measures; :mod:`hhtsim.physics.footwork`).
    hysteresis : a foot that is down stays down until its sole rises above this many times the
        contact height.
    plant_speed_m_s : soles slower than this (horizontally and vertically) are taken as planted
        when the clip's floor level (``floor_offset_mm``) is estimated.
    floor_height_m : the world floor's height (metres, Z up): 0 unless the user declares
        another; penetration, floating and the floor offset are measured from it.
    slide_speed_m_s : a foot down whose net slide over 0.1 s is faster than this is "sliding"
        (the per-frame ``sliding_left/right`` series the previews colour).
    skate_height_m, skate_speed_m_s, skate_window_s : GMD's skate ratio: foot below the height
        in both frames and its horizontal speed, and the speed's moving average over the
        window, above the speed.
    self_penetration_tolerance_m : contacts between body parts shallower than this are ignored
        when counting self-penetration frames and events.
    friction_coefficient : friction cone of the floor for the root-wrench test.
    support_force_bw : frames whose required vertical root force exceeds this many body
        weights "should be supported" (floating is measured there).
    dynamics_cutoff_hz : low-pass cutoff of the finite-difference velocities before the
        accelerations for ``mj_inverse`` (zero-phase Butterworth, 2nd order).
    reference_height_m : the height the lengths above are given for.
    reference_fps : the frame rate the per-frame limit (skating per contact frame) is given
        for; it scales with reference_fps / fps.
    scale_with_height : scale them with the humanoid's height (False: use them as given).

    Limits (verdict "fail" when any is exceeded): ``max_<summary key>``.

    Other Parameters
    ----------------
    relative : bool
        Judge the motion against its sources (a blend's dances aligned onto its body and frames;
        ``hhtsim check --source``, ``blend --check``, the batch gate): a metric fails when it
        exceeds the worst source's value by more than its margin, even below the absolute
        limit; when it breaks an absolute limit its sources keep; and a limit a source itself
        breaks is excused only up to that source's value plus the margin. So the relative gate
        is stricter than the absolute one where the motion adds an artefact, and looser only
        where the dance already had it. It also judges the self-penetration the motion adds over
        its sources at matched frames (:data:`RELATIVE_KEYS`).
    margins : Mapping summary key -> margin (1.70 m figure at 30 fps, scaled like the limit)
        Default :data:`DEFAULT_MARGINS`.
    sources : Mapping summary key -> value (the metric's own units, for the figure checked)
        The worst source's value of each metric; set by :meth:`relative_to`.
    source_factor : kept for scenario files of hhtsim 0.2: any value >= 1 turns ``relative``
        on (the factor itself is no longer used; the gate is a difference).
    allow : Mapping summary key -> value (the metric's own units, for the figure checked)
        Per-metric gate floors set by hand: a metric without a source value fails only above
        ``max(limit, allow)``.

    weights : Mapping summary key -> weight of the penalty (see :mod:`hhtsim.physics.penalty`).
    """

    contact_height_m: float = 0.012
    hysteresis: float = 1.5
    plant_speed_m_s: float = 0.25
    floor_height_m: float = 0.0
    slide_speed_m_s: float = 0.15
    skate_height_m: float = 0.025
    skate_speed_m_s: float = 0.5
    skate_window_s: float = 0.25
    self_penetration_tolerance_m: float = 0.005
    friction_coefficient: float = 0.8
    support_force_bw: float = 0.5
    dynamics_cutoff_hz: float = 6.0
    reference_height_m: float = 1.70
    reference_fps: float = 30.0
    scale_with_height: bool = True
    max_skating_mm_per_contact_frame: float = 32.0
    max_slide_speed_median_m_s: float = 0.53
    max_slide_speed_long_plants_m_s: float = 0.53
    max_slide_speed_window_p95_m_s: float = 2.3
    max_slide_speed_stance_m_s: float = 0.076
    max_plant_slide_max_mm: float = 2700.0
    max_skate_ratio: float = 0.57
    max_floor_sink_mm: float = 11.0
    max_floor_lift_mm: float = 30.0
    max_ground_penetration_mean_mm: float = 11.0
    max_floating_mean_mm: float = 74.0
    max_self_penetration_max_mm: float = 130.0
    max_self_penetration_frame_ratio: float = 0.87
    max_self_penetration_severity_arm_chest_head: float = 0.24
    max_self_penetration_severity_limbs: float = 5.4
    max_pfc: float = 20.0
    max_root_residual_bw_p95: float = 2.6
    max_root_residual_torque_bw_m_p95: float = 1.2
    max_support_violation_ratio: float = 0.47
    relative: bool = False
    source_factor: float = 0.0
    margins: Mapping = field(default_factory=lambda: dict(DEFAULT_MARGINS))
    family_limits: Mapping = field(default_factory=lambda: {k: dict(v) for k, v in DEFAULT_FAMILY_LIMITS.items()})
    family: str | None = None
    sources: Mapping = field(default_factory=dict)
    allow: Mapping = field(default_factory=dict)
    weights: Mapping = field(default_factory=lambda: dict(DEFAULT_WEIGHTS))

    def __post_init__(self):
        for f in fields(self):
            if f.name in ("weights", "allow", "scale_with_height", "relative", "margins", "sources",
                          "family_limits", "family"):
                continue
            v = getattr(self, f.name)
            if f.name == "floor_height_m":  # a floor may lie below the world origin
                if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                    raise ParameterError(f"thresholds: floor_height_m={v!r} must be a finite number")
                object.__setattr__(self, f.name, float(v))
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise ParameterError(f"thresholds: {f.name}={v!r} must be a finite number >= 0")
            object.__setattr__(self, f.name, float(v))
        for k in ("scale_with_height", "relative"):
            if not isinstance(getattr(self, k), bool):
                raise ParameterError(f"thresholds: {k}={getattr(self, k)!r} must be true or false")
        for k in ("reference_height_m", "reference_fps", "hysteresis", "skate_window_s",
                  "dynamics_cutoff_hz"):
            if getattr(self, k) <= 0:
                raise ParameterError(f"thresholds: {k}={getattr(self, k)} must be > 0")
        if self.hysteresis < 1:
            raise ParameterError(f"thresholds: hysteresis={self.hysteresis} must be >= 1")
        if 0 < self.source_factor < 1:
            raise ParameterError(f"thresholds: source_factor={self.source_factor} must be 0 (off) or >= 1")
        if self.source_factor >= 1:
            object.__setattr__(self, "relative", True)
        object.__setattr__(self, "allow", MappingProxyType(_metric_table(self.allow, "allow")))
        object.__setattr__(self, "sources", MappingProxyType(
            _metric_table(self.sources, "sources", valid=tuple(DEFAULT_MARGINS))))
        margins = {**DEFAULT_MARGINS, **_metric_table(dict(self.margins), "margins", valid=tuple(DEFAULT_MARGINS))}
        object.__setattr__(self, "margins", MappingProxyType(margins))
        if not isinstance(self.family_limits, Mapping):
            raise ParameterError("thresholds: family_limits must be a table of families")
        object.__setattr__(self, "family_limits", MappingProxyType({
            str(k): MappingProxyType(_metric_table(dict(v) if isinstance(v, Mapping) else {"?": v},
                                                   f"family_limits.{k}"))
            for k, v in self.family_limits.items()}))
        if self.family is not None and not isinstance(self.family, str):
            raise ParameterError(f"thresholds: family={self.family!r} must be a rig family name or none")
        w = dict(self.weights)
        merged = {**DEFAULT_WEIGHTS, **_metric_table(w, "weights")}
        object.__setattr__(self, "weights", MappingProxyType(merged))

    # -- scaling --------------------------------------------------------------------------
    def scale(self, height_m: float) -> float:
        """Length factor for a figure of ``height_m``."""
        return height_m / self.reference_height_m if self.scale_with_height else 1.0

    def _scaled(self, key: str, value: float, height_m: float, fps: float | None) -> float:
        rate = 1.0 if fps is None else fps / self.reference_fps
        return value * self.scale(height_m) ** SCALING[key] * rate ** FPS_SCALING.get(key, 0)

    def limit(self, key: str, height_m: float, fps: float | None = None) -> float:
        """The absolute limit of summary ``key`` for a figure of ``height_m`` at ``fps``
        (default: the reference fps)."""
        return self._scaled(key, getattr(self, LIMIT_KEYS[key]), height_m, fps)

    def margin(self, key: str, height_m: float, fps: float | None = None) -> float:
        """The relative gate's margin of ``key`` for a figure of ``height_m`` at ``fps``."""
        return self._scaled(key, self.margins[key], height_m, fps)

    def limits(self, height_m: float, fps: float | None = None) -> dict[str, float]:
        return {k: self.limit(k, height_m, fps) for k in LIMIT_KEYS}

    def gate_limit(self, key: str, height_m: float, fps: float | None = None) -> float:
        """The value above which summary ``key`` fails the verdict.

        Without a source value: ``max(limit, allow)``. With one (``s``, the worst source's):
        ``s + margin`` where the source breaks the limit ``L`` itself, else
        ``min(s + margin, L)``; for :data:`RELATIVE_KEYS` the margin alone.
        """
        if key in RELATIVE_KEYS:
            return self.margin(key, height_m, fps)
        limit = self.limit(key, height_m, fps)
        if key in self.sources:
            src = self.sources[key]
            edge = src + self.margin(key, height_m, fps)
            return edge if src > limit else min(edge, limit)
        return max(limit, self.allow.get(key, 0.0))

    def gate_limits(self, height_m: float, fps: float | None = None) -> dict[str, float]:
        keys = list(LIMIT_KEYS) + (list(RELATIVE_KEYS) if self.sources else [])
        return {k: self.gate_limit(k, height_m, fps) for k in keys}

    def relative_to(self, summaries) -> Thresholds:
        """These thresholds with ``sources`` set to the worst value of each gated metric over
        ``summaries`` (the sources' report summaries, or reports); unchanged when ``relative``
        is off or there are no summaries. NaN values are left out."""
        summaries = [getattr(x, "summary", x) for x in summaries]
        if not self.relative or not summaries:
            return self
        worst = {}
        for key in LIMIT_KEYS:
            vals = [float(v) for v in (s.get(key) for s in summaries)
                    if v is not None and math.isfinite(float(v))]
            if vals:
                worst[key] = max(vals)
        return replace(self, sources=worst)

    def for_family(self, family: str | None) -> Thresholds:
        """These thresholds with the limits of rig ``family`` (``family_limits``) in place of
        the pooled defaults, and ``family`` recorded; a limit set to anything but its default
        (a thresholds file, a scenario's ``[check]``) is the user's and stays. Unchanged when
        a family is already applied or ``family`` has no limits of its own."""
        if self.family is not None or family not in self.family_limits:
            return self
        defaults = {f.name: f.default for f in fields(self)}
        own = {LIMIT_KEYS[k]: v for k, v in self.family_limits[family].items()
               if getattr(self, LIMIT_KEYS[k]) == defaults[LIMIT_KEYS[k]]}
        return replace(self, family=family, **own)

    # -- dict / file ----------------------------------------------------------------------
    def to_dict(self) -> dict:
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d["weights"] = dict(self.weights)
        d["allow"] = dict(self.allow)
        d["margins"] = dict(self.margins)
        d["family_limits"] = {k: dict(v) for k, v in self.family_limits.items()}
        d["sources"] = dict(self.sources)
        return d

    @classmethod
    def from_dict(cls, d: Mapping | None, *, source: str = "thresholds") -> Thresholds:
        """Thresholds from a mapping (a scenario's ``[check]`` table); unknown keys are errors.

        Keys not given keep their defaults. ``weights`` may be a sub-table.
        """
        if d is None:
            return cls()
        if not isinstance(d, Mapping):
            raise ParameterError(f"{source}: must be a table of thresholds, got {type(d).__name__}")
        valid = [f.name for f in fields(cls)]
        for k in d:
            if k not in valid:
                close = difflib.get_close_matches(str(k), valid, n=1)
                hint = f" (did you mean {close[0]}?)" if close else ""
                raise ParameterError(
                    f"{source}: unknown key {k!r}{hint}; valid keys: {', '.join(valid)}")
        kw = dict(d)
        for table in ("weights", "allow", "margins", "sources", "family_limits"):
            if table in kw:
                if not isinstance(kw[table], Mapping):
                    raise ParameterError(f"{source}: {table} must be a table")
                kw[table] = dict(kw[table])
        try:
            return cls(**kw)
        except ParameterError as exc:
            raise ParameterError(f"{source}: {str(exc).removeprefix('thresholds: ')}") from None

    def replace(self, **changes) -> Thresholds:
        return replace(self, **changes)


def _metric_table(table: Mapping, name: str, valid=tuple(DEFAULT_WEIGHTS)) -> dict[str, float]:
    """A {gated summary key: finite number >= 0} table, checked (``name``: weights, allow,
    margins, sources)."""
    bad = sorted(set(table) - set(valid))
    if bad:
        raise ParameterError(f"thresholds: unknown {name} {bad}; valid: {', '.join(valid)}")
    for k, v in table.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ParameterError(f"thresholds: {name}.{k}={v!r} must be a finite number >= 0")
    return {k: float(v) for k, v in table.items()}


def read_thresholds(path) -> Thresholds:
    """Thresholds from a TOML file (keys at the top level, or in a ``[check]`` table)."""
    p = Path(path)
    try:
        data = tomllib.loads(p.read_text())
    except OSError as exc:
        raise ParameterError(f"{p}: cannot read ({exc.strerror or exc})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ParameterError(f"{p}: not valid TOML ({exc})") from None
    if set(data) == {"check"} and isinstance(data["check"], Mapping):
        data = data["check"]
    return Thresholds.from_dict(data, source=str(p))
