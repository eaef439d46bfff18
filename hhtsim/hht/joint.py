"""Joint decomposition of several signals: one decomposition, split back per input.

Dong, Cai & Asai decompose the three Perfume dancers in one NA-MEMD so that IMF k is the same
frequency band in every dancer. :func:`decompose_together` does that for any number of inputs:
their channels are stacked side by side, decomposed once and split back, so every returned
:class:`Decomposition` has the same IMF count and, for the multivariate methods, aligned bands.
The analysis (``hhtsim analyze``) and the blends (``hhtsim blend``) both use it.

Arrays only: this module knows nothing of skeletons.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from .._validate import same_rate
from ..errors import ParameterError
from .decomposition import Decomposition, as_signal_array

__all__ = ["JOINT_METHODS", "ON_LENGTH", "decompose_together"]

JOINT_METHODS = ("na-memd", "memd", "emd", "eemd", "ceemdan")
ON_LENGTH = ("error", "crop")


def _method_function(method: str):
    from .emd import emd
    from .memd import memd, na_memd

    return {"na-memd": na_memd, "memd": memd}.get(method, emd)


def _check_options(method: str, options: dict) -> None:
    import inspect

    fixed = {"signals", "method", "config", "fps", "channel_names", "progress"}
    valid = [p for p in inspect.signature(_method_function(method)).parameters if p not in fixed]
    unknown = sorted(set(options) - set(valid))
    if unknown:
        raise ParameterError(f"unknown option(s) {unknown} for method={method!r}; "
                             f"valid options are {valid}")


@dataclass(frozen=True)
class _TimeFirst:
    """Checked (T, C) channels with their rate and names: a time axis the method need not
    guess, so a short clip of a large rig (more channels than frames) is not taken for a
    transposed array."""

    values: np.ndarray
    fps: float
    channel_names: tuple[str, ...]


def _run(method: str, x: np.ndarray, fps: float, names: tuple[str, ...], progress: bool,
         options: dict) -> Decomposition:
    f = _method_function(method)
    if f.__name__ == "emd":
        options = {**options, "method": method}
    return f(_TimeFirst(x, fps, names), progress=progress, **options)


def _fmt_len(n: int, fps: float) -> str:
    return f"{n / fps:.2f} s ({n} frames)"


def decompose_together(
    signals_list: Sequence,
    *,
    method: str = "na-memd",
    labels: Sequence[str] | None = None,
    on_length: str = "error",
    fps: float | None = None,
    progress: bool = False,
    **method_options,
) -> tuple[Decomposition, ...]:
    """Decompose several signals in one run so that IMF k is the same band in all of them.

    Parameters
    ----------
    signals_list : sequence of np.ndarray [shape=(T_i, C_i)] or Signals
        Time first, one sampling rate for all. A ``Signals`` brings its own fps and channel
        names; plain arrays take ``fps`` (default: the rate of the first ``Signals``, else
        1.0) and are named ``ch0, ch1, ...``.
    method : {"na-memd", "memd", "emd", "eemd", "ceemdan"}
        "na-memd" and "memd" decompose all channels together (aligned bands). The per-channel
        methods decompose each channel on its own; they share only the IMF count K (zero IMFs
        pad the channels with fewer), not the bands.
    labels : sequence of str, optional
        One name per input (default ``input0, input1, ...``), used in messages and stored in
        ``config["joint_labels"]``.
    on_length : {"error", "crop"}
        Inputs of different lengths are an error, or are cropped to the shortest (their first
        T_min samples) with a warning naming every cropped input and both durations.
    fps : float, optional
        Sampling rate (Hz) of plain arrays; must agree with the rate of any ``Signals``.
    progress : bool
        Progress of the decomposition (one line per stage off a terminal).
    **method_options
        Keywords of that method (``noise_ratio``, ``seed``, ``n_dirs``, ``standardize``,
        ``trials``, ...); see :func:`~hhtsim.hht.na_memd`, :func:`~hhtsim.hht.memd`,
        :func:`~hhtsim.hht.emd`. A key the method does not know is a ParameterError.

    Returns
    -------
    tuple of Decomposition
        One per input, in order: ``imfs`` [shape=(K, T, C_i)], ``trend`` [shape=(T, C_i)]
        with that input's own channel names, all with the same K and T. ``config`` holds the
        method's full config plus ``joint_labels`` (all labels), ``joint_label`` (this one),
        ``joint_channels`` (channel count per input), ``joint_n_frames`` (lengths before any
        crop) and ``joint_n_frames_used``; ``stats`` are those of the joint run and
        ``provenance["input_sha256"]`` is the hash of the stacked (T, sum C_i) array.
        For every input ``imfs.sum(0) + trend`` equals its (cropped) signal.

    Raises
    ------
    ParameterError
        No input, unequal fps, unequal lengths with ``on_length="error"``, duplicate labels, an
        unknown method or method option.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(400) / 40.0
    >>> a = np.stack([np.sin(2 * np.pi * 2 * t), np.cos(2 * np.pi * 0.5 * t)], axis=1)
    >>> b = np.sin(2 * np.pi * 2 * t + 1.0)[:, None]
    >>> da, db = decompose_together([a, b], fps=40.0, seed=0, labels=["a", "b"])
    >>> da.n_imfs == db.n_imfs, da.imfs.shape[2], db.imfs.shape[2]
    (True, 2, 1)
    """
    if method not in JOINT_METHODS:
        raise ParameterError(f"method={method!r} must be one of {', '.join(JOINT_METHODS)}")
    if on_length not in ON_LENGTH:
        raise ParameterError(f"on_length={on_length!r} must be 'error' or 'crop'")
    if "channel_names" in method_options or "config" in method_options:
        raise ParameterError("decompose_together takes channel names from the inputs and the "
                             "method config as keywords; do not pass channel_names or config")
    _check_options(method, method_options)
    items = list(signals_list)
    if not items:
        raise ParameterError("decompose_together needs at least one input")
    if labels is None:
        labels = [f"input{i}" for i in range(len(items))]
    labels = [str(s) for s in labels]
    if len(labels) != len(items):
        raise ParameterError(f"{len(labels)} labels for {len(items)} inputs")
    if len(set(labels)) != len(labels):
        raise ParameterError(f"labels must be distinct; got {labels}")

    xs, names = [], []
    rates: dict[str, float] = {}
    owns = [getattr(s, "fps", None) if hasattr(s, "channel_names") else None for s in items]
    # plain arrays take fps, else the rate of the first Signals among the inputs
    array_fps = fps if fps is not None else next((f for f in owns if f is not None), None)
    for lab, s, own in zip(labels, items, owns):
        x, f, n = as_signal_array(s, fps=own if own is not None else array_fps)
        if own is not None and fps is not None and not same_rate(own, fps):
            raise ParameterError(f"input {lab!r} is at {own:g} fps but fps={fps:g} was given")
        xs.append(x)
        names.append(n)
        rates[lab] = f
    ref = next(iter(rates.values()))
    if not same_rate(*rates.values()):
        listed = ", ".join(f"{k} {v:g} fps" for k, v in rates.items())
        raise ParameterError(f"joint decomposition needs one frame rate; got {listed}; "
                             "resample the inputs first")
    lengths = [x.shape[0] for x in xs]
    T = min(lengths)
    if any(n != T for n in lengths):
        shortest = labels[int(np.argmin(lengths))]
        longer = [(lab, _fmt_len(n, ref)) for lab, n in zip(labels, lengths) if n != T]
        if on_length == "error":
            raise ParameterError(
                f"inputs differ in length: {shortest} is {_fmt_len(T, ref)}, "
                f"{', '.join(f'{lab} {d}' for lab, d in longer)}; align them or pass "
                "on_length='crop'")
        warnings.warn(
            f"joint decomposition cropped to the shortest input ({shortest}, {_fmt_len(T, ref)}): "
            + ", ".join(f"{lab} cut from {d} to {T / ref:.2f} s" for lab, d in longer),
            UserWarning, stacklevel=2)
    stacked = np.hstack([x[:T] for x in xs])
    joint_names = tuple(f"{lab}:{n}" for lab, ns in zip(labels, names) for n in ns)
    joint = _run(method, stacked, ref, joint_names, progress, dict(method_options))

    counts = [x.shape[1] for x in xs]
    extra = {"joint_labels": labels, "joint_channels": counts, "joint_n_frames": lengths,
             "joint_n_frames_used": T}
    out, start = [], 0
    for lab, n, c in zip(labels, names, counts):
        cols = slice(start, start + c)
        start += c
        out.append(replace(
            joint,
            imfs=joint.imfs[:, :, cols], trend=joint.trend[:, cols], channel_names=n,
            config={**dict(joint.config), **extra, "joint_label": lab},
        ))
    return tuple(out)
