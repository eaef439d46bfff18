"""The settings of MEMD and NA-MEMD: :class:`MEMDConfig`, :class:`NAMEMDConfig`.

Directions, stopping rule (:data:`STOP_RULES`), sifting limits and what to do at the
iteration limit, checked when a config is made; NA-MEMD adds the noise channels.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._limits import MAX_DIRS, MAX_IMFS, MAX_ITERATIONS, MAX_NOISE_CHANNELS
from ..errors import ParameterError
from ._config import ConfigMixin, check_float, check_int


STOP_RULES = ("rilling", "fixed", "s-number", "sd")
_ON_MAX = ("warn", "raise", "ignore")


@dataclass(frozen=True)
class MEMDConfig(ConfigMixin):
    """Every parameter of :func:`memd`; defaults equal the function's.

    Parameters
    ----------
    n_dirs : int or None
        Number of projection directions K; None means ``max(64, 2 C)`` (1 for one channel).
    stop : {"rilling", "fixed", "s-number", "sd"}
        Sifting stopping rule. "rilling": Rilling, Flandrin & Goncalves (2003) with
        sigma(t) = ||M(t)|| / A(t): stop when ``mean(sigma > theta1) <= alpha`` and
        ``all(sigma <= theta2)``. "fixed": exactly ``n_sifts`` sifts per IMF. "s-number":
        stop after ``n_sifts`` consecutive iterations in which, in at least one direction, the
        extrema and zero-crossing counts differ by at most one (Huang et al. 2003's S number,
        counted as ``memd.m`` does: the count restarts only when the condition fails in every
        direction; demanding it in all K directions at once practically never holds). "sd": the
        Cauchy-type criterion of the MEMD paper, ``SD = sum ||M||^2 / sum ||m||^2 <
        sd_threshold`` (sums over time and channels, as in Quinn's ``emd``; the literal
        point-wise ratio of Huang 1998 is undefined where m = 0).
    thresholds : (theta1, theta2, alpha)
        Rilling's thresholds, default (0.075, 0.75, 0.075).
    n_sifts : int or None
        Sift count for "fixed" (default 10) or S for "s-number" (default 4).
    sd_threshold : float
        Threshold of the "sd" rule (0.2-0.3 in the paper; default 0.2).
    max_imfs : int or None
        At most this many IMFs (the rest stays in the trend); None: until the residue's
        projections have fewer than 3 extrema in every direction.
    max_iterations : int
        At most this many sifting iterations (mean envelopes) per IMF; default 1000 as in the
        reference.
    on_max_iterations : {"warn", "raise", "ignore"}
        What happens when ``max_iterations`` is hit: a :class:`ConvergenceWarning`, a
        :class:`hhtsim.errors.ConvergenceError`, or nothing. The IMF indices are always listed
        in ``stats["max_iterations_hit"]``.
    standardize : bool or None
        Divide each channel by its standard deviation before sifting and multiply the IMFs
        back after (the trend is ``x - sum(imfs)``, so the reconstruction stays exact). MEMD
        does not normalise channels: without this, a channel 100x smaller than the rest has
        almost no say in the envelopes and its oscillation leaks into neighbouring IMFs.
        None (default): True when the channel names carry more than one unit suffix
        (``_deg``, ``_rad``, ``_m``, ... as ``to_signals`` names them, e.g. hip Euler angles in
        degrees with the hip position in metres), else False; the decomposition's config
        records the value used. Measured on the shared dances
        (``benchmarks/bench_paper_analysis.py standardize``): degrees + metres misalign the
        modes by 0.125 octaves without and 0.078 with it (better in 5 of 5 dances); rotation
        vectors (radians) + metres, of similar scale, are unchanged (0.092 / 0.094).
    """

    n_dirs: int | None = None
    stop: str = "rilling"
    thresholds: tuple[float, float, float] = (0.075, 0.75, 0.075)
    n_sifts: int | None = None
    sd_threshold: float = 0.2
    max_imfs: int | None = None
    max_iterations: int = 1000
    on_max_iterations: str = "warn"
    standardize: bool | None = None

    _tuple_fields = ("thresholds",)

    def __post_init__(self):
        check_int("n_dirs", self.n_dirs, 1, allow_none=True, hi=MAX_DIRS)
        if self.stop not in STOP_RULES:
            raise ParameterError(f"stop={self.stop!r} must be one of {list(STOP_RULES)}")
        th = tuple(self.thresholds)
        if len(th) != 3:
            raise ParameterError(
                f"thresholds={self.thresholds!r} must be (theta1, theta2, alpha)"
            )
        t1, t2, al = (check_float("thresholds", v, lo=0.0) for v in th)
        if not t1 <= t2:
            raise ParameterError(f"thresholds={th}: theta1 must be <= theta2")
        if al > 1.0:
            raise ParameterError(f"thresholds={th}: alpha must be in (0, 1]")
        object.__setattr__(self, "thresholds", (t1, t2, al))
        check_int("n_sifts", self.n_sifts, 1, allow_none=True, hi=MAX_ITERATIONS)
        object.__setattr__(self, "sd_threshold", check_float("sd_threshold", self.sd_threshold,
                                                             lo=0.0))
        check_int("max_imfs", self.max_imfs, 0, allow_none=True, hi=MAX_IMFS)
        check_int("max_iterations", self.max_iterations, 1, hi=MAX_ITERATIONS)
        if self.standardize is not None:
            if not isinstance(self.standardize, (bool, np.bool_)):
                raise ParameterError(
                    f"standardize={self.standardize!r} must be True, False or None (auto)")
            object.__setattr__(self, "standardize", bool(self.standardize))
        if self.on_max_iterations not in _ON_MAX:
            raise ParameterError(
                f"on_max_iterations={self.on_max_iterations!r} must be one of {list(_ON_MAX)}"
            )
        if self.stop == "fixed" and self.resolved_n_sifts > self.max_iterations:
            raise ParameterError(
                f"n_sifts={self.resolved_n_sifts} must be <= max_iterations={self.max_iterations}"
            )

    @property
    def resolved_n_sifts(self) -> int:
        if self.n_sifts is not None:
            return int(self.n_sifts)
        return 10 if self.stop == "fixed" else 4


@dataclass(frozen=True)
class NAMEMDConfig(MEMDConfig):
    """Every parameter of :func:`na_memd`: those of :class:`MEMDConfig` plus the noise.

    Parameters
    ----------
    noise_channels : int
        Number q of added white-noise channels (default 2; the paper uses 1-2, public variants
        up to C).
    noise_ratio : float
        Noise std as a fraction of the signal's std (default 0.1; the paper recommends
        8-10 %), > 0 (without noise NA-MEMD is MEMD: use :func:`memd`). The signal std is the
        RMS of the per-channel standard deviations, ``sqrt(mean_c var(x[:, c]))`` (of the
        standardised channels with ``standardize=True``), so constant channels do not make it
        zero (only an entirely constant signal has no noise, and then no IMFs).
    seed : int or None
        Seed of ``np.random.default_rng``. None draws fresh entropy; the value used is stored in
        ``Decomposition.config["seed"]`` so the run can be repeated bit for bit.
    """

    noise_channels: int = 2
    noise_ratio: float = 0.1
    seed: int | None = None

    def __post_init__(self):
        super().__post_init__()
        check_int("noise_channels", self.noise_channels, 1, hi=MAX_NOISE_CHANNELS)
        if self.noise_ratio == 0:
            raise ParameterError("noise_ratio=0 adds no noise, which makes NA-MEMD plain MEMD; "
                                 "use noise_ratio > 0 (the paper: 0.08-0.1) or memd()")
        object.__setattr__(self, "noise_ratio", check_float("noise_ratio", self.noise_ratio,
                                                            lo=0.0))
        check_int("seed", self.seed, 0, allow_none=True)
