"""
Choreographic primitives of one dance
=====================================

A dance's joint rotations become smooth signals (rotation vectors about each joint's mean
rotation; the root as heading, tilt and position), and one noise-assisted multivariate EMD
(NA-MEMD) splits all channels at once into intrinsic mode functions (IMFs) and a trend: IMF k
is the same frequency band in every channel. The weighted average frequency (WAFA) of each IMF
and the Hilbert spectrum show where the dance's energy is.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

import hhtsim
from hhtsim.render import plot_hilbert_spectrum, plot_imf_stack

dance = hhtsim.demo_motion(8.0, bpm=120, fps=30, seed=1)
signals = hhtsim.to_signals(dance, joints="arms")      # (T, C) channels of the arms
dec = hhtsim.na_memd(signals, noise_ratio=0.1, seed=0)  # imfs (K, T, C), trend (T, C)
w = hhtsim.wafa(dec)
n_channels = signals.values.shape[1]
print(f"{dec.n_imfs} IMFs of {n_channels} channels; WAFA per IMF (Hz):",
      ", ".join(f"{f:.2f}" for f in w.pooled_hz))

# %%
# The IMFs of the right elbow's first channel (fast to slow, then the trend: the posture).
tmp = Path(tempfile.mkdtemp())
names = dec.channel_names
channel = next(i for i, n in enumerate(names) if "RightForeArm" in n or "Elbow" in n)
png = plot_imf_stack(dec, tmp / "imfs.png", channel=channel, wafa=w, signal_unit="rad")
plt.figure(figsize=(9, 6))
plt.imshow(plt.imread(png))
plt.axis("off")

# %%
# The Hilbert spectrum of the arms: energy over time and instantaneous frequency, summed over
# channels. The dance's 120 BPM beat is 2 Hz.
spec = hhtsim.hilbert_spectrum(dec, fmax=6.0)
png = plot_hilbert_spectrum(spec, tmp / "spectrum.png", wafa=w, signal_unit="rad")
plt.figure(figsize=(9, 4.5))
plt.imshow(plt.imread(png))
plt.axis("off")
plt.show()
