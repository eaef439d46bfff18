"""Per-channel EMD / EEMD / CEEMDAN (PyEMD) normalised to a Decomposition."""

from __future__ import annotations

import dataclasses
import inspect

import numpy as np
import pytest

import hhtsim
from hhtsim.errors import ParameterError
from hhtsim.hht.emd import EMDConfig, emd


def _signal(T=800, seed=0):
    rng = np.random.default_rng(seed)
    t = np.arange(T) / 100.0
    return np.stack([
        np.sin(2 * np.pi * 7 * t) + 0.5 * np.sin(2 * np.pi * 1.1 * t)
        + 0.1 * rng.standard_normal(T),
        np.full(T, 3.0),                      # constant channel: no IMFs, zero-padded
        np.cos(2 * np.pi * 0.7 * t) + 0.02 * t,
    ], axis=1)


@pytest.mark.parametrize("method", ["emd", "eemd", "ceemdan"])
def test_completeness_fixed_count_and_separate_trend(method):
    x = _signal()
    d = emd(x, method, trials=8, seed=3, fps=100.0)
    K = d.n_imfs
    assert d.method == method and d.imfs.shape == (K, 800, 3) and d.trend.shape == (800, 3)
    assert np.abs(x - d.imfs.sum(0) - d.trend).max() <= 1e-10 * np.abs(x).max()
    per = d.stats["imfs_per_channel"]
    assert max(per) == K and per[1] == 0
    # padding: zero IMFs after each channel's last one; the constant channel is all trend
    for c, n in enumerate(per):
        assert np.all(d.imfs[n:, :, c] == 0)
    np.testing.assert_allclose(d.trend[:, 1], 3.0)
    assert d.fps == 100.0
    assert d.stats["n_iterations"] > K and len(d.stats["iterations_per_imf"]) == K


def test_emd_scale_and_offset_do_not_change_the_imfs():
    x = _signal()[:, [0, 2]]
    a = emd(x)
    b = emd(x * 1e-6 + 5.0)
    assert a.imfs.shape == b.imfs.shape
    assert np.abs(b.imfs * 1e6 - a.imfs).max() <= 1e-6 * np.abs(x).max()


def test_eemd_seed_reproducible_and_recorded():
    x = _signal()[:, :1]
    a = emd(x, "eemd", trials=5, seed=11)
    b = emd(x, "eemd", trials=5, seed=11)
    np.testing.assert_array_equal(a.imfs, b.imfs)
    c = emd(x, "eemd", trials=5)
    assert isinstance(c.config["seed"], int)
    np.testing.assert_array_equal(emd(x, config=c.config).imfs, c.imfs)


def test_per_channel_emd_mixes_the_burst():
    fs, N = 1000.0, 2000
    t = np.arange(N) / fs
    burst = np.where((t >= 0.8) & (t < 1.2), np.sin(2 * np.pi * 60 * t), 0.0)
    d = emd((np.sin(2 * np.pi * 5 * t) + burst)[:, None])
    r = max(abs(np.corrcoef(i, burst)[0, 1]) for i in d.imfs[:, :, 0] if i.std() > 0)
    assert r < 0.7  # mode mixing, which NA-MEMD removes (test_hht_memd)


def test_config_defaults_match_signature_and_keys_are_checked():
    sig = inspect.signature(emd).parameters
    for f in dataclasses.fields(EMDConfig):
        assert sig[f.name].default == f.default, f.name
    cfg = EMDConfig(method="ceemdan", trials=4, seed=1)
    assert EMDConfig.from_dict(cfg.to_dict()) == cfg
    with pytest.raises(ParameterError, match=r"unknown EMDConfig key\(s\) \['FIXE'\]; valid keys"):
        EMDConfig.from_dict({"FIXE": 3})
    with pytest.raises(ParameterError, match="method='vmd' must be one of"):
        emd(np.zeros((50, 1)), "vmd")
    with pytest.raises(ParameterError, match="trials=0"):
        emd(np.zeros((50, 1)), "eemd", trials=0)
    assert hhtsim.emd is emd


def test_max_imfs_and_fixed_sifts():
    x = _signal()[:, [0, 2]]
    d = emd(x, max_imfs=2, n_sifts=8)
    assert d.n_imfs == 2
    assert np.abs(x - d.reconstruct()).max() <= 1e-10 * np.abs(x).max()


def test_ensemble_progress_counts_trials(capsys):
    """EEMD/CEEMDAN used to run minutes with no output: one report per channel over trials."""
    x = _signal(T=300)[:, [0, 2]]
    emd(x, "eemd", trials=3, seed=0, channel_names=["a", "b"], progress=True)
    err = capsys.readouterr().err
    assert "EEMD channel 1/2 (a): 3/3 EMD" in err and "EEMD channel 2/2 (b): 3/3 EMD" in err
    emd(x, "ceemdan", trials=3, seed=0, progress=True)
    err = capsys.readouterr().err
    assert err.count("CEEMDAN channel") == 2
    emd(x, "eemd", trials=3, seed=0)
    assert capsys.readouterr().err == ""
