"""Static figures of Hilbert-Huang analyses, written as PNG files (headless, atomic).

Every function takes the result objects of :mod:`hhtsim.hht` (spectra, WAFA, Decomposition),
draws on a fresh ``matplotlib.figure.Figure`` with the Agg canvas (no pyplot, no global
backend state, safe in worker threads), writes the PNG to a temporary file in the destination
folder and renames it into place, and returns the path. The image is exactly
``figsize * dpi`` pixels (no tight bounding box, so sizes are predictable).

IMFs are labelled from 1 as in the paper: "IMF 1" is ``imfs[0]``, the highest frequency.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Mapping

import numpy as np
from matplotlib import colors
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..errors import ParameterError
from ..hht.decomposition import Decomposition
from ..hht.spectra import HilbertSpectrum, MarginalSpectrum
from ..hht.stft import STFTSpectrogram
from ..hht.wafa import WAFA
from ..io.atomic import atomic_path

__all__ = [
    "fmt_hz",
    "smooth_spectrum",
    "plot_hilbert_spectrum",
    "plot_hht_vs_stft",
    "plot_imf_stack",
    "plot_marginal_spectra",
    "plot_decomposition_spectrum",
    "SPECTRUM_FMAX_HZ",
]

#: Top of a blend's Hilbert spectrum (:func:`plot_decomposition_spectrum`): dance rhythm lives
#: well below this.
SPECTRUM_FMAX_HZ = 8.0

_WEAK_BEAT = "white"
_STRONG_BEAT = "red"
_WAFA_COLOUR = "#c00000"


# --------------------------------------------------------------------------------------------
# helpers


def _check_png(path) -> Path:
    p = Path(path)
    if p.suffix.lower() != ".png":
        raise ParameterError(f"path={str(p)!r}: plots are written as PNG; use a .png file name")
    return p


def _figure(figsize, dpi) -> Figure:
    try:
        w, h = (float(v) for v in figsize)
    except (TypeError, ValueError):
        raise ParameterError(f"figsize={figsize!r} must be (width, height) in inches") from None
    if not (w > 0 and h > 0 and float(dpi) > 0):
        raise ParameterError(f"figsize={figsize!r} and dpi={dpi!r} must be > 0")
    fig = Figure(figsize=(w, h), dpi=float(dpi))
    FigureCanvasAgg(fig)
    return fig


def _save(fig: Figure, path: Path, dpi) -> Path:
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, format="png", dpi=float(dpi))
    return path


def _channel_index(names, channel, what="channel") -> int | None:
    """None (sum all), an index, or a channel name -> index or None."""
    if channel is None:
        return None
    if isinstance(channel, str):
        if channel not in names:
            raise ParameterError(f"{what}={channel!r} is not one of {tuple(names)}")
        return names.index(channel)
    if isinstance(channel, (int, np.integer)) and not isinstance(channel, bool):
        if not -len(names) <= channel < len(names):
            raise ParameterError(f"{what}={channel} out of range for {len(names)} channels")
        return int(channel) % len(names)
    raise ParameterError(f"{what}={channel!r} must be None, an int or a channel name")


def _pick(arr: np.ndarray, names, channel):
    """Select one channel of the last axis, or sum them; with a label for titles."""
    c = _channel_index(tuple(names), channel)
    if c is None:
        label = names[0] if len(names) == 1 else f"sum of {len(names)} channels"
        return arr.sum(axis=-1), label
    return arr[..., c], names[c]


def _beats(values, what):
    if values is None:
        return np.zeros(0)
    b = np.asarray(values, dtype=np.float64).ravel()
    if not np.all(np.isfinite(b)):
        raise ParameterError(f"{what} must be finite times in seconds")
    return b


def _log_norm(values: np.ndarray, dynamic_range: float):
    dynamic_range = float(dynamic_range)
    if not dynamic_range > 1:
        raise ParameterError(f"dynamic_range={dynamic_range} must be > 1 (max / min colour)")
    vmax = float(np.max(values)) if values.size else 0.0
    if not vmax > 0:
        vmax = 1.0  # an empty spectrum: draw the background only
    return colors.LogNorm(vmin=vmax / dynamic_range, vmax=vmax)


def _cmap(name):
    from matplotlib import colormaps

    try:
        cm = colormaps[name]
    except KeyError:
        raise ParameterError(f"cmap={name!r} is not a matplotlib colormap") from None
    # empty bins (zero energy, masked) and the weakest ones show as the lowest colour
    return cm.with_extremes(bad=cm(0.0), under=cm(0.0))


def smooth_spectrum(values: np.ndarray, sigma_bins: float) -> np.ndarray:
    """Gaussian smoothing of a (n_times, n_freqs) energy image, ``sigma_bins`` bins in both
    directions (as the ``emd`` package's Hilbert-Huang plots do): the instantaneous frequency
    of an IMF is a thin wandering line, and on a screen a few pixels wide it reads as noise.
    The total energy is kept (edges reflect, so nothing leaks out of the image)."""
    sigma = float(sigma_bins)
    if not (np.isfinite(sigma) and sigma >= 0):
        raise ParameterError(f"smooth={sigma_bins!r} must be a number of bins >= 0")
    if sigma == 0 or values.size == 0:
        return values
    from scipy.ndimage import gaussian_filter

    return gaussian_filter(values, sigma, mode="reflect")


def fmt_hz(f: float) -> str:
    """A frequency for a label: 2 decimals, 3 significant digits below 0.1 Hz."""
    if not np.isfinite(f):
        return "n/a"
    return f"{f:.2f} Hz" if abs(f) >= 0.1 else f"{f:.2g} Hz"


def _draw_spectrum(ax, times_edges, freq_edges, values, norm, cmap, log_freq):
    """values (n_times, n_freqs) as colour; zeros masked."""
    img = np.ma.masked_less_equal(values.T, 0.0)
    mesh = ax.pcolormesh(times_edges, freq_edges, img, norm=norm, cmap=cmap, shading="flat",
                         rasterized=True)
    if log_freq:
        ax.set_yscale("log")
    return mesh


def _draw_beats(ax, weak, strong):
    for b in weak:
        ax.axvline(b, color=_WEAK_BEAT, lw=0.8, alpha=0.9)
    for b in strong:
        ax.axvline(b, color=_STRONG_BEAT, lw=1.2, alpha=0.9)
    handles = []
    if weak.size:
        handles.append(Line2D([], [], color=_WEAK_BEAT, lw=1.5, label="weak beat"))
    if strong.size:
        handles.append(Line2D([], [], color=_STRONG_BEAT, lw=1.5, label="strong beat"))
    if handles:
        leg = ax.legend(handles=handles, loc="upper right", fontsize=8, framealpha=0.6,
                        facecolor="0.3", labelcolor="white", edgecolor="none")
        leg.set_zorder(5)


def _wafa_values(wafa, channel, spectrum: HilbertSpectrum):
    """(labels, values) of the WAFA column for the spectrum's IMFs."""
    if wafa is None:
        return None
    if isinstance(wafa, WAFA):
        c = _channel_index(spectrum.channel_names, channel)
        if c is None:
            f = wafa.pooled_hz
        else:  # the spectrum may hold a subset of the channels: match by name
            name = spectrum.channel_names[c]
            if name not in wafa.channel_names:
                raise ParameterError(f"channel {name!r} is not in the WAFA's channels "
                                     f"{wafa.channel_names}")
            f = wafa.freq_hz[:, wafa.channel_names.index(name)]
    else:
        f = np.asarray(wafa, dtype=np.float64)
        if f.ndim != 1:
            raise ParameterError(f"wafa must be a WAFA or a (n_imf,) array in Hz; got {f.shape}")
    idx = [k for k in spectrum.imf_indices if k < f.size]
    if len(idx) != len(spectrum.imf_indices):
        raise ParameterError(
            f"wafa has {f.size} IMFs but the spectrum uses IMFs {spectrum.imf_indices}"
        )
    return [f"IMF {k + 1}" for k in idx], f[idx]


# --------------------------------------------------------------------------------------------
# figures


def plot_hilbert_spectrum(spectrum: HilbertSpectrum, path: str | os.PathLike, *,
                          wafa: WAFA | np.ndarray | None = None, weak_beats_s=None,
                          strong_beats_s=None, channel: int | str | None = None,
                          fmax: float | None = None, title: str | None = None,
                          signal_unit: str = "a.u.", dynamic_range: float = 1e4,
                          cmap: str = "viridis", smooth: float = 0.0,
                          time_offset_s: float = 0.0, note: str | None = None,
                          figsize=(9.0, 4.5), dpi: float = 100) -> Path:
    """Hilbert spectrum as in the paper's Figs. 1b and 6-8.

    Time on x, frequency on y, energy as colour on a log scale; each IMF's WAFA frequency is
    listed in a column on the left (red, "IMF 1" at the top); weak beats are white and strong
    beats red vertical lines. An IMF whose WAFA lies above the frequency axis is marked with
    an arrow in the column, under which a line says where the axis is clipped.

    Parameters
    ----------
    spectrum : HilbertSpectrum
        From :func:`hhtsim.hht.spectra.hilbert_spectrum`.
    path : str or os.PathLike
        Destination ``.png``; its folder must exist.
    wafa : WAFA or np.ndarray [shape=(n_imf,)], optional
        WAFA frequencies to list, Hz (a WAFA gives ``pooled_hz``, or ``freq_hz[:, channel]``
        when ``channel`` is given).
    weak_beats_s, strong_beats_s : np.ndarray [shape=(n_beats,)], optional
        Beat times, s.
    channel : int or str, optional
        Channel of the spectrum to draw; default the sum over its channels.
    fmax : float, optional
        Upper frequency limit of the axis, Hz (default the spectrum's top edge).
    title : str, optional
    signal_unit : str
        Unit of the decomposed signal, for the colour-bar label (energy is its square).
    dynamic_range : float
        Ratio of the highest to the lowest energy given a colour (default 1e4, 40 dB).
    cmap : str
        Matplotlib colormap; empty bins take its lowest colour.
    smooth : float
        Gaussian smoothing of the energy image, sigma in bins (0: none), see
        :func:`smooth_spectrum`.
    time_offset_s : float
        Added to the spectrum's times on the axis (a window cut from a clip keeps the clip's
        clock); beat times are on that clock too.
    note : str, optional
        A line under the WAFA column (e.g. which IMFs are not listed and why).
    figsize : (float, float)
        Inches; with ``dpi`` the image is ``figsize * dpi`` pixels.
    dpi : float

    Returns
    -------
    pathlib.Path
        The written file.
    """
    if not isinstance(spectrum, HilbertSpectrum):
        raise ParameterError(f"spectrum must be a HilbertSpectrum; got {type(spectrum).__name__}")
    p = _check_png(path)
    weak, strong = _beats(weak_beats_s, "weak_beats_s"), _beats(strong_beats_s, "strong_beats_s")
    values, chan_label = _pick(spectrum.energy, spectrum.channel_names, channel)
    values = smooth_spectrum(values, smooth)
    column = _wafa_values(wafa, channel, spectrum)
    top = spectrum.freq_edges_hz[-1] if fmax is None else float(fmax)
    t_edges = spectrum.time_edges_s + float(time_offset_s)
    above = [] if column is None else [lab for lab, v in zip(*column) if np.isfinite(v) and v > top]

    fig = _figure(figsize, dpi)
    if column is not None:
        # column, gap for the frequency axis labels, spectrum, colour bar
        gs = fig.add_gridspec(1, 4, width_ratios=[1.9, 0.6, 8, 0.25], wspace=0.05,
                              left=0.01, right=0.9, bottom=0.13, top=0.9)
        ax_col = fig.add_subplot(gs[0, 0])
        ax = fig.add_subplot(gs[0, 2])
        cax = fig.add_subplot(gs[0, 3])
        ax_col.set_axis_off()
        labels, vals = column
        ax_col.text(0.5, 0.99, "WAFA", ha="center", va="top", fontsize=9, weight="bold",
                    transform=ax_col.transAxes)
        n = len(labels)
        for i, (lab, v) in enumerate(zip(labels, vals)):
            y = 0.92 - 0.84 * (i + 0.5) / max(n, 1)
            txt = fmt_hz(v) + (" \u2191" if lab in above else "")
            ax_col.text(0.98, y, f"{lab}: {txt}", ha="right", va="center", fontsize=8,
                        color=_WAFA_COLOUR, transform=ax_col.transAxes)
        foot = [note] if note else []
        if above:
            foot.insert(0, f"\u2191 above the axis,\nclipped at {top:.3g} Hz")
        if foot:
            ax_col.text(0.98, 0.0, "\n".join(foot), ha="right", va="bottom", fontsize=7,
                        color="0.3", transform=ax_col.transAxes)
    else:
        gs = fig.add_gridspec(1, 2, width_ratios=[8, 0.25], wspace=0.05,
                              left=0.08, right=0.9, bottom=0.13, top=0.9)
        ax = fig.add_subplot(gs[0, 0])
        cax = fig.add_subplot(gs[0, 1])

    norm = _log_norm(values, dynamic_range)
    mesh = _draw_spectrum(ax, t_edges, spectrum.freq_edges_hz, values, norm,
                          _cmap(cmap), spectrum.scale == "log")
    _draw_beats(ax, weak, strong)
    ax.set_xlim(t_edges[0], t_edges[-1])
    ax.set_ylim(spectrum.freq_edges_hz[0], top)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("frequency (Hz)")
    ax.set_title(title or f"Hilbert spectrum ({chan_label})", fontsize=10)
    cb = fig.colorbar(mesh, cax=cax)
    word = "energy" if spectrum.mode == "energy" else "amplitude"
    unit = f"{signal_unit}²" if spectrum.mode == "energy" else signal_unit
    cb.set_label(f"{word} ({unit}, log scale)")
    return _save(fig, p, dpi)


def plot_hht_vs_stft(spectrum: HilbertSpectrum, stft: STFTSpectrogram,
                     path: str | os.PathLike, *, channel: int | str | None = None,
                     fmax: float | None = None, title: str | None = None,
                     signal_unit: str = "a.u.", dynamic_range: float = 1e4,
                     cmap: str = "viridis", smooth: float = 0.0, time_offset_s: float = 0.0,
                     figsize=(9.0, 6.5), dpi: float = 100) -> Path:
    """The Hilbert spectrum above the STFT spectrogram of the same signal (paper's Fig. 4).

    Parameters
    ----------
    spectrum : HilbertSpectrum
    stft : STFTSpectrogram
        From :func:`hhtsim.hht.stft.stft_spectrogram` on the same signal and channels.
    path : str or os.PathLike
        Destination ``.png``.
    channel : int or str, optional
        Channel to draw (default the sum over channels in each panel).
    fmax : float, optional
        Upper frequency limit, Hz (default the lower of the two spectra's tops).
    title : str, optional
    signal_unit : str
    dynamic_range : float
        Colour range of each panel (max / min).
    cmap : str
    smooth : float
        Gaussian smoothing of the Hilbert spectrum, sigma in bins.
    time_offset_s : float
        Added to both panels' times (a window keeps the clip's clock).
    figsize : (float, float)
    dpi : float

    Returns
    -------
    pathlib.Path
    """
    if not isinstance(spectrum, HilbertSpectrum):
        raise ParameterError(f"spectrum must be a HilbertSpectrum; got {type(spectrum).__name__}")
    if not isinstance(stft, STFTSpectrogram):
        raise ParameterError(f"stft must be an STFTSpectrogram; got {type(stft).__name__}")
    p = _check_png(path)
    hv, label = _pick(spectrum.energy, spectrum.channel_names, channel)
    hv = smooth_spectrum(hv, smooth)
    sv, _ = _pick(stft.power, stft.channel_names, channel)
    off = float(time_offset_s)
    fig = _figure(figsize, dpi)
    gs = fig.add_gridspec(2, 2, width_ratios=[30, 1], hspace=0.3, wspace=0.04,
                          left=0.09, right=0.9, bottom=0.09, top=0.92)
    ax1 = fig.add_subplot(gs[0, 0])
    ax2 = fig.add_subplot(gs[1, 0], sharex=ax1)
    cm = _cmap(cmap)

    m1 = _draw_spectrum(ax1, spectrum.time_edges_s + off, spectrum.freq_edges_hz, hv,
                        _log_norm(hv, dynamic_range), cm, spectrum.scale == "log")
    df = stft.freqs_hz[1] - stft.freqs_hz[0] if stft.freqs_hz.size > 1 else 1.0
    dt = stft.hop_s
    f_edges = np.concatenate([stft.freqs_hz - df / 2, [stft.freqs_hz[-1] + df / 2]])
    f_edges = np.clip(f_edges, 0.0, None)
    t_edges = np.concatenate([stft.times_s - dt / 2, [stft.times_s[-1] + dt / 2]]) + off
    m2 = ax2.pcolormesh(t_edges, f_edges, np.ma.masked_less_equal(sv.T, 0.0),
                        norm=_log_norm(sv, dynamic_range), cmap=cm, shading="flat",
                        rasterized=True)
    top = min(spectrum.freq_edges_hz[-1], f_edges[-1]) if fmax is None else float(fmax)
    ax1.set_ylim(spectrum.freq_edges_hz[0], top)
    ax2.set_ylim(0.0, top)
    ax1.set_xlim(spectrum.time_edges_s[0] + off, spectrum.time_edges_s[-1] + off)
    ax1.set_title(f"HHT: Hilbert spectrum ({label})", fontsize=10)
    ax2.set_title(f"STFT: {stft.window} window {stft.window_s:.3g} s, "
                  f"resolution {1 / stft.window_s:.2g} Hz", fontsize=10)
    for ax in (ax1, ax2):
        ax.set_ylabel("frequency (Hz)")
    ax2.set_xlabel("time (s)")
    cb1 = fig.colorbar(m1, cax=fig.add_subplot(gs[0, 1]))
    cb1.set_label(f"energy ({signal_unit}²)")
    cb2 = fig.colorbar(m2, cax=fig.add_subplot(gs[1, 1]))
    cb2.set_label(f"PSD ({signal_unit}²/Hz)")
    if title:
        fig.suptitle(title, fontsize=11)
    return _save(fig, p, dpi)


def plot_imf_stack(decomposition: Decomposition, path: str | os.PathLike, *,
                   channel: int | str = 0, wafa: WAFA | np.ndarray | None = None,
                   include_signal: bool = True, title: str | None = None,
                   signal_unit: str = "a.u.", width_in: float = 9.0,
                   row_height_in: float = 0.75, dpi: float = 100) -> Path:
    """Each IMF and the trend of one channel over time, one row each.

    Parameters
    ----------
    decomposition : Decomposition
    path : str or os.PathLike
        Destination ``.png``.
    channel : int or str
        Channel index or name.
    wafa : WAFA or np.ndarray [shape=(n_imf,)], optional
        WAFA frequencies (Hz) to print beside each IMF (a WAFA gives this channel's values).
    include_signal : bool
        Add the signal (IMFs + trend) as the first row.
    title : str, optional
    signal_unit : str
        Unit of the signal, for the y labels.
    width_in, row_height_in : float
        Figure width and height per row, inches; the height is
        ``n_rows * row_height_in + 1.0`` for the title and time axis.
    dpi : float

    Returns
    -------
    pathlib.Path
    """
    if not isinstance(decomposition, Decomposition):
        raise ParameterError(
            f"decomposition must be a Decomposition; got {type(decomposition).__name__}"
        )
    p = _check_png(path)
    c = _channel_index(decomposition.channel_names, channel)
    K = decomposition.n_imfs
    f = None
    if wafa is not None:
        f = wafa.freq_hz[:, c] if isinstance(wafa, WAFA) else np.asarray(wafa, float).ravel()
        if f.size != K:
            raise ParameterError(f"wafa has {f.size} values for {K} IMFs")
    rows = [(f"IMF {k + 1}", decomposition.imfs[k, :, c]) for k in range(K)]
    rows.append(("trend", decomposition.trend[:, c]))
    if include_signal:
        sig = decomposition.imfs[:, :, c].sum(axis=0) + decomposition.trend[:, c]
        rows.insert(0, ("signal", sig))
    height = len(rows) * float(row_height_in) + 1.0
    fig = _figure((width_in, height), dpi)
    t = np.arange(decomposition.n_samples) / decomposition.fps
    gs = fig.add_gridspec(len(rows), 1, hspace=0.15, left=0.1, right=0.86,
                          bottom=0.55 / height, top=1 - 0.45 / height)
    axes = []
    for i, (name, y) in enumerate(rows):
        ax = fig.add_subplot(gs[i, 0], sharex=axes[0] if axes else None)
        colour = "0.15" if name in ("signal", "trend") else f"C{(i % 9)}"
        ax.plot(t, y, color=colour, lw=0.8)
        ax.set_ylabel(name, rotation=0, ha="right", va="center", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.yaxis.set_major_locator(_max_n_locator(2))
        if f is not None and name.startswith("IMF"):
            k = int(name.split()[1]) - 1
            ax.text(1.01, 0.5, fmt_hz(f[k]), transform=ax.transAxes, va="center", fontsize=8,
                    color=_WAFA_COLOUR)
        if i < len(rows) - 1:
            ax.tick_params(labelbottom=False)
        axes.append(ax)
    axes[0].set_xlim(t[0], t[-1])
    axes[-1].set_xlabel("time (s)")
    name = decomposition.channel_names[c]
    # the unit goes in the title: a shared y label would collide with the row names
    fig.suptitle(title or f"{decomposition.method} IMFs of {name} "
                 f"({K} IMFs + trend, {decomposition.fps:.4g} fps; values in {signal_unit})",
                 fontsize=10)
    return _save(fig, p, dpi)


def _max_n_locator(n):
    from matplotlib.ticker import MaxNLocator

    return MaxNLocator(n, symmetric=False)


def plot_marginal_spectra(spectra: Mapping[str, MarginalSpectrum], path: str | os.PathLike,
                          *, normalise: bool = True, channel: int | str | None = None,
                          log_freq: bool = False, log_energy: bool = True,
                          fmax: float | None = None, title: str | None = None,
                          signal_unit: str = "a.u.", figsize=(8.0, 4.5),
                          dpi: float = 100) -> Path:
    """Marginal Hilbert spectra of several clips (e.g. dances) overlaid.

    Each curve is the energy per Hz (energy / bin width), so spectra with different bins can
    be compared; with ``normalise`` it is divided by the clip's total energy (then the area
    under each curve is 1 and clips of different length and amplitude compare directly).
    The legend names each curve's channel ("aachan (Hips/Xrotation_deg)", or "sum of N
    channels").

    Parameters
    ----------
    spectra : Mapping of str to MarginalSpectrum
        Label -> marginal spectrum, e.g. {"Perfume": ..., "Salsa": ...}.
    path : str or os.PathLike
        Destination ``.png``.
    normalise : bool
    channel : int or str, optional
        Channel to draw (default the sum over channels of each spectrum).
    log_freq, log_energy : bool
        Logarithmic frequency / energy axes.
    fmax : float, optional
        Upper frequency limit, Hz.
    title : str, optional
    signal_unit : str
    figsize : (float, float)
    dpi : float

    Returns
    -------
    pathlib.Path
    """
    if not isinstance(spectra, Mapping) or not spectra:
        raise ParameterError("spectra must be a non-empty mapping of label -> MarginalSpectrum")
    for label, s in spectra.items():
        if not isinstance(s, MarginalSpectrum):
            raise ParameterError(
                f"spectra[{label!r}] must be a MarginalSpectrum; got {type(s).__name__}"
            )
    p = _check_png(path)
    fig = _figure(figsize, dpi)
    ax = fig.add_subplot(1, 1, 1)
    fig.subplots_adjust(left=0.12, right=0.97, bottom=0.13, top=0.9)
    for i, (label, s) in enumerate(spectra.items()):
        e, chan = _pick(s.energy, s.channel_names, channel)
        width = np.diff(s.freq_edges_hz)
        density = e / width
        if normalise:
            total = e.sum()
            density = density / total if total > 0 else density * np.nan
        y = np.where(density > 0, density, np.nan) if log_energy else density
        ax.plot(s.freqs_hz, y, lw=1.4, color=f"C{i % 10}", label=f"{label} ({chan})")
    if log_freq:
        ax.set_xscale("log")
    if log_energy:
        ax.set_yscale("log")
    visible = []
    for line in ax.get_lines():
        x, y = line.get_xdata(), line.get_ydata()
        keep = np.isfinite(y) & (x <= (np.inf if fmax is None else float(fmax)))
        visible.append(y[keep & ((y > 0) if log_energy else True)])
    visible = np.concatenate(visible) if visible else np.zeros(0)
    if fmax is not None:
        ax.set_xlim(0.0 if not log_freq else None, float(fmax))
    if visible.size:  # the y range of what is on screen, not of the clipped-off tail
        lo, hi = float(visible.min()), float(visible.max())
        if log_energy:
            ax.set_ylim(lo / 1.5, hi * 1.5)
        elif hi > lo:
            pad = 0.05 * (hi - lo)
            ax.set_ylim(lo - pad, hi + pad)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("energy share per Hz (1/Hz)" if normalise
                  else f"energy per Hz ({signal_unit}²/Hz)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=9)
    ax.set_title(title or "Marginal Hilbert spectra", fontsize=10)
    return _save(fig, p, dpi)


def plot_decomposition_spectrum(decomposition: Decomposition, path: str | os.PathLike, *,
                                fmax: float = SPECTRUM_FMAX_HZ, figsize=(6.0, 3.0),
                                dpi: float = 64) -> Path:
    """The Hilbert spectrum of a decomposition's channel whose IMFs carry the most energy (as
    ``hhtsim analyze`` picks it), up to ``fmax`` Hz (or Nyquist): a blend's or a batch row's
    picture of its rhythm. Defaults: a 384 x 192 pixel thumbnail."""
    from ..hht.spectra import hilbert_spectrum

    dec = decomposition
    ch = int(np.argmax(np.sum(np.asarray(dec.imfs) ** 2, axis=(0, 1))))
    spec = hilbert_spectrum(dec, fmax=min(float(fmax), dec.fps / 2), n_freqs=64,
                            time_bin_s=max(1.0 / dec.fps, 0.05), channels=[ch])
    return plot_hilbert_spectrum(spec, path, title=f"Hilbert spectrum: {dec.channel_names[ch]}",
                                 figsize=figsize, dpi=dpi)
