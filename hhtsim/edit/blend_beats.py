"""Beat grids of a blend's dances: like accents, tracking (cached), the output clock.

Step 2 of :func:`hhtsim.edit.blend.run_blend` as far as beats go: the tracker options that
give both sides of a warp like accents (:func:`like_accent_options`), each dance's beats on its
part (:func:`_beats_for`, through the cache's records: :func:`_beats_cached`) and the beats
carried onto the output clock (:func:`_on_output_clock`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

import numpy as np

from .._version import __version__, source_digest
from ..errors import ParameterError
from ..io.scenario import Scenario
from ..motion.groups import select_joints
from ..motion.motion import Motion
from .checks import _EPS_S, _err
from .clips import _cut, _sha256_file

__all__ = ["like_accent_options"]


#: Beat options a dance without its own takes from the base dance, so both dances' grids mark
#: like accents: the base's feet paired with the other dance's whole body put a salsa's steps
#: against Perfume's arm hits (Fig. 2: 11 of 26 warp anchors dropped).
_ACCENT_KEYS = ("joints", "kind")


def _accent_of(opts: Mapping) -> str:
    """What a dance's beats mark: "audio" (its music), "fixed" (a stated tempo) or
    "motion:<joints>/<kind>"."""
    source = opts.get("source", "motion")
    if source != "motion":
        return source
    joints = opts.get("joints")
    joints = "all" if joints is None else (joints if isinstance(joints, str) else ",".join(map(str, joints)))
    return f"motion:{joints}/{opts.get('kind', 'rise')}"


def like_accent_options(beats: Mapping[str, Mapping], base: str) -> tuple[dict[str, dict], dict[str, str]]:
    """Beat-tracker options per dance, with like accents on both sides of every warp.

    A dance whose beats come from its motion and that names no ``joints`` (or ``kind``) of its
    own tracks the same joint group (and envelope kind) as the base dance, when the base's
    beats come from its motion too; beats from music pair with music.

    Parameters
    ----------
    beats : Mapping[str, Mapping]
        Each dance's ``[inputs.<name>.beats]`` table, as written.
    base : str
        The base dance's name.

    Returns
    -------
    options : dict[str, dict]
        Per dance, the options the tracker runs with (new dicts: the inputs are not changed).
    unlike : dict[str, str]
        Per dance whose accents still differ from the base's, why (a warning to show).
    """
    ref = dict(beats[base])
    ref_src = ref.get("source", "motion")
    options, unlike = {base: ref}, {}
    for n, b in beats.items():
        if n == base:
            continue
        o = dict(b)
        src = o.get("source", "motion")
        if src == "motion" and ref_src == "motion":
            for k in _ACCENT_KEYS:
                if k not in o and k in ref:
                    o[k] = ref[k]
        if "fixed" not in (src, ref_src) and _accent_of(o) != _accent_of(ref):
            unlike[n] = (f"the beats of {n} ({_accent_of(o)}) and of {base} ({_accent_of(ref)}) mark unlike "
                         f"accents, so the warp pairs unlike events; give both the same joints (and kind), "
                         "or both their music")
        options[n] = o
    return options, unlike


def _beats_cached(scenario: Scenario, name: str, opts: Mapping, performance: Motion, span: tuple[float, float],
                  on_part: bool, data_root, cache):
    """:func:`_beats_for`, through the cache's records when there is a cache (beat tracking
    loads librosa, which costs more than a cached decomposition)."""
    if cache is None:
        return _beats_for(scenario, name, opts, performance, span, on_part, data_root)
    from ..beats import Beats
    from ..hht.cache import array_sha256

    key_opts = dict(opts)
    if "audio" in key_opts:
        key_opts["audio_sha256"] = _sha256_file(scenario.resolve_file(key_opts["audio"], data_root))
    key = {"what": "hhtsim beats", "hhtsim": __version__, "code": source_digest("beats", "motion"),
           "values": array_sha256(performance.values),
           "fps": performance.fps, "joints": list(performance.skeleton.joint_names), "options": key_opts,
           "span_s": list(span), "on_part": bool(on_part)}

    def compute():
        b = _beats_for(scenario, name, opts, performance, span, on_part, data_root)
        return {"tempo_bpm": b.tempo_bpm, "beat_times_s": b.beat_times_s, "strong": b.strong,
                "beats_per_bar": b.beats_per_bar, "source": b.source, "duration_s": b.duration_s,
                "settings": dict(b.settings), "note": b.note}

    r = cache.get_or_compute_record(key, compute)
    # strict JSON stores a missing tempo (NaN: no tempo in a still or very short part) as null
    tempo = float("nan") if r["tempo_bpm"] is None else r["tempo_bpm"]
    return Beats(tempo, np.array(r["beat_times_s"], dtype=np.float64).reshape(-1),
                 np.array(r["strong"], dtype=bool).reshape(-1), r["beats_per_bar"], r["source"], r["duration_s"],
                 r["settings"], r["note"])


def _beats_for(scenario: Scenario, name: str, opts: Mapping, performance: Motion, span: tuple[float, float],
               on_part: bool, data_root):
    """Beats of a dance's part ``span`` (seconds of the performance, after its rest frame).

    ``on_part``: motion beats tracked on the part alone (the base dance: the grid the blend is
    warped onto must be the part's own - CMU salsa 60_01 reads 153.8 BPM over the take, 150.0 on
    its 10 s Fig. 2 part). Otherwise tracked over the whole performance and cut to the part: a
    warped dance's tempo from its whole take is more certain (Perfume aachan: 127.7 BPM over the
    take, 111.1 on its 14 s part, against about 130 for the song). Music is always tracked whole.
    """
    from ..beats import beats_from_audio, beats_from_motion, fixed_beats

    opts = dict(opts)
    source = opts.pop("source", "motion")
    t = f"inputs.{name}.beats"
    start, end = span
    try:
        if source == "fixed":
            return fixed_beats(opts["bpm"], end - start, beats_per_bar=opts.get("beats_per_bar", 4))
        if source == "audio":
            path = scenario.resolve_file(opts.pop("audio"), data_root, what=f"[{t}] audio")
            b = beats_from_audio(path, **opts)
        else:
            if "joints" in opts:
                opts["joints"] = list(select_joints(performance.skeleton, opts["joints"]))
            if on_part:
                b = beats_from_motion(_cut(performance, start, end), **opts)
                return replace(b, settings={**b.settings, "tracked_on": "part"})
            b = beats_from_motion(performance, **opts)
            b = replace(b, settings={**b.settings, "tracked_on": "take"})
    except ParameterError as exc:
        raise _err(scenario, t, str(exc)) from None
    keep = (b.beat_times_s >= start - _EPS_S) & (b.beat_times_s < end - _EPS_S)
    return replace(b, beat_times_s=np.maximum(b.beat_times_s[keep] - start, 0.0), strong=b.strong[keep],
                   duration_s=end - start)


def _on_output_clock(beats_s: np.ndarray, source_times_s: np.ndarray, fps: float) -> list[float]:
    """A dance's beats on the output clock: where its (increasing) time map takes them to.

    Parameters
    ----------
    beats_s : np.ndarray [shape=(B,)]
        Beat times in the dance's part, seconds.
    source_times_s : np.ndarray [shape=(T,)]
        The time map on the output frames: the part's seconds shown at output frame ``k``.
    fps : float
        Output frame rate, Hz.

    Returns
    -------
    list of float
        Output seconds (0 = output frame 0) of the beats the output frames reach.
    """
    tau = np.arange(source_times_s.size) / fps
    inside = (beats_s >= source_times_s[0] - _EPS_S) & (beats_s <= source_times_s[-1] + _EPS_S)
    return np.interp(beats_s[inside], source_times_s, tau).tolist()
