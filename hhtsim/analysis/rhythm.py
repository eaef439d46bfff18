"""The channel that carries a dance's rhythm (the one its figures show by default), and the
frequency ranges of its IMFs."""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = ["RHYTHM_BAND", "rhythm_channel", "rhythm_scores"]


def _pick_channel(names, want: str) -> int:
    hits = [i for i, n in enumerate(names) if want.lower() in n.lower()]
    if not hits:
        raise ParameterError(f"channel={want!r} matches none of {', '.join(names)}")
    return hits[0]


#: The rhythm band of :func:`rhythm_channel`, in multiples of the beat frequency: from one bar
#: of four beats to half a beat.
RHYTHM_BAND = (0.25, 2.0)


def rhythm_scores(w, beat_hz: float | None = None) -> np.ndarray:
    """Per channel, the share of its IMF energy in IMFs whose WAFA lies in the rhythm band
    (``RHYTHM_BAND`` x the beat frequency, 2 Hz when the tempo is unknown); -1 for channels
    whose band energy is below 1 % of the largest among channels of the same unit (so a tiny
    but regular channel does not win). [shape=(C,)]

    The paper plots "the most significant angle"; the channel with the most IMF energy is
    usually the slow heading of a turning dancer (Perfume aachan: 0.5 % of the heading's IMF
    energy is in the rhythm band, 56 % of the sideways tilt's), whose spectrum shows little
    but drift.

    Parameters
    ----------
    w : WAFA
        Of the decomposition (``freq_hz`` and ``weight`` [shape=(K, C)]).
    beat_hz : float, optional
        Beat frequency, Hz (tempo / 60).
    """
    from ..hht.memd import channel_units

    f_beat = beat_hz if beat_hz is not None and np.isfinite(beat_hz) and beat_hz > 0 else 2.0
    lo, hi = RHYTHM_BAND[0] * f_beat, RHYTHM_BAND[1] * f_beat
    e = np.asarray(w.weight, dtype=np.float64)
    f = np.asarray(w.freq_hz, dtype=np.float64)
    inside = np.isfinite(f) & (f >= lo) & (f <= hi)
    band = np.where(inside, e, 0.0).sum(axis=0)
    total = e.sum(axis=0)
    share = np.where(total > 0, band / np.where(total > 0, total, 1.0), 0.0)
    units = channel_units(w.channel_names)
    ok = np.zeros(band.size, dtype=bool)
    for u in set(units):
        same = np.array([x == u for x in units])
        ok |= same & (band >= 0.01 * band[same].max()) & (band > 0)
    return np.where(ok, share, -1.0)


def rhythm_channel(w, beat_hz: float | None = None) -> int:
    """The channel that carries the dance's rhythm: the best :func:`rhythm_scores`, or the
    channel with the most IMF energy when no channel has energy in the band."""
    scores = rhythm_scores(w, beat_hz)
    if np.all(scores < 0):
        return int(np.argmax(np.asarray(w.weight).sum(axis=0)))
    return int(np.argmax(scores))


def _freq_ranges(inst, channel: int, trim: float = 0.05, q=(0.05, 0.95)) -> np.ndarray:
    f = inst.freq_hz[:, :, channel]
    w = inst.amplitude[:, :, channel] ** 2
    T = f.shape[1]
    cut = int(round(trim * T))
    f, w = f[:, cut : T - cut], w[:, cut : T - cut]
    out = np.full((f.shape[0], 2), np.nan)
    for k in range(f.shape[0]):
        ok = np.isfinite(f[k]) & (w[k] > 0)
        if ok.sum() < 2:
            continue
        order = np.argsort(f[k][ok])
        cw = np.cumsum(w[k][ok][order])
        cw /= cw[-1]
        out[k] = np.interp(q, cw, f[k][ok][order])
    return out


def _rhythm_channels(decs: dict, ws: dict, beats: dict) -> dict:
    """The rhythm channel of each dance; dances with the same channels (a joint analysis of
    one rig) get the same one, chosen by their summed scores, so their figures compare."""
    names = {d.channel_names for d in decs.values()}
    if len(names) == 1 and len(decs) > 1:
        total = sum(np.maximum(rhythm_scores(ws[k], beats[k].tempo_bpm / 60.0), 0.0)
                    for k in decs)
        if np.any(total > 0):
            c = int(np.argmax(total))
            return {k: c for k in decs}
    return {k: rhythm_channel(ws[k], beats[k].tempo_bpm / 60.0) for k in decs}


