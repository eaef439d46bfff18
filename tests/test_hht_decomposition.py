"""The Decomposition container: frozen arrays, reconstruct, save/load with config."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from hhtsim.errors import HHTSimError, ParameterError
from hhtsim.hht import Decomposition, MEMDConfig, NAMEMDConfig, memd, na_memd
from hhtsim.hht.decomposition import as_signal_array


@pytest.fixture(scope="module")
def dec():
    rng = np.random.default_rng(0)
    x = np.cumsum(rng.standard_normal((400, 3)), axis=0) * 0.1 + rng.standard_normal((400, 3))
    return x, na_memd(x, seed=4, n_dirs=16, fps=50.0, channel_names=("a", "b", "c"))


def test_frozen_and_read_only(dec):
    _, d = dec
    with pytest.raises(dataclasses.FrozenInstanceError):
        d.method = "x"
    with pytest.raises(ValueError):
        d.imfs[0, 0, 0] = 1.0
    with pytest.raises(TypeError):
        d.config["seed"] = 1


def test_reconstruct_with_gains(dec):
    x, d = dec
    K, T, C = d.imfs.shape
    np.testing.assert_allclose(d.reconstruct(), x, atol=1e-10 * np.abs(x).max())
    g = np.zeros(K)
    g[0] = 1.0
    np.testing.assert_allclose(d.reconstruct(g, trend_gain=0.0), d.imfs[0])
    np.testing.assert_allclose(d.reconstruct(2.0, trend_gain=2.0), 2 * d.reconstruct())
    gk = np.ones((K, C))
    gk[:, 1] = 0.0
    out = d.reconstruct(gk)
    np.testing.assert_allclose(out[:, 1], d.trend[:, 1])
    with pytest.raises(ParameterError, match="gains has"):
        d.reconstruct(np.ones(K + 1))
    with pytest.raises(ParameterError, match="gains must be"):
        d.reconstruct(np.ones((K, C + 1)))


def test_save_load_round_trip(dec, tmp_path):
    _, d = dec
    p = d.save(tmp_path / "dec.npz")
    e = Decomposition.load(p)
    np.testing.assert_array_equal(e.imfs, d.imfs)
    np.testing.assert_array_equal(e.trend, d.trend)
    assert (e.fps, e.channel_names, e.method) == (50.0, ("a", "b", "c"), "na-memd")
    assert dict(e.stats) == json.loads(json.dumps(dict(d.stats)))
    assert NAMEMDConfig.from_dict(e.config) == NAMEMDConfig.from_dict(d.config)
    assert e.config["seed"] == 4
    assert e.provenance["input_sha256"] == d.provenance["input_sha256"]
    assert e.provenance["saved_by"].startswith("hhtsim")
    # the loaded config repeats the run exactly
    x = dec[0]
    np.testing.assert_array_equal(na_memd(x, config=e.config).imfs, d.imfs)


def test_save_load_memd_config_and_zero_imfs(tmp_path):
    d = memd(np.full((60, 2), 1.5), n_dirs=8)
    e = Decomposition.load(d.save(tmp_path / "c.npz"))
    assert e.imfs.shape == (0, 60, 2)
    assert MEMDConfig.from_dict(e.config) == MEMDConfig(n_dirs=8, standardize=False)


def test_save_load_errors(dec, tmp_path):
    _, d = dec
    with pytest.raises(ParameterError, match="saved as .npz"):
        d.save(tmp_path / "dec.txt")
    with pytest.raises(HHTSimError, match="no such file"):
        Decomposition.load(tmp_path / "missing.npz")
    np.savez(tmp_path / "other.npz", a=np.zeros(3))
    with pytest.raises(HHTSimError, match="not a saved hhtsim Decomposition"):
        Decomposition.load(tmp_path / "other.npz")
    with pytest.raises(HHTSimError, match="does not exist"):
        d.save(tmp_path / "no" / "dir.npz")


def test_shape_checks():
    with pytest.raises(ParameterError, match="must be"):
        Decomposition(imfs=np.zeros((2, 10)), trend=np.zeros((10, 1)), fps=1, channel_names=["a"],
                      method="memd")
    with pytest.raises(ParameterError, match="channel_names"):
        Decomposition(imfs=np.zeros((1, 10, 2)), trend=np.zeros((10, 2)), fps=1,
                      channel_names=["a"], method="memd")


def test_as_signal_array():
    x, fps, names = as_signal_array(np.arange(10.0))
    assert x.shape == (10, 1) and fps == 1.0 and names == ("ch0",)
    with pytest.raises(ParameterError, match="at least 4 samples"):
        as_signal_array(np.zeros((3, 2)))
    with pytest.raises(ParameterError, match="fps=0.0 must be > 0"):
        as_signal_array(np.zeros((8, 2)), fps=0)
    with pytest.raises(ParameterError, match="time first"):
        as_signal_array(np.zeros((2, 3, 4)))


def test_saved_header_is_strict_json(tmp_path):
    """Missing numbers in config/stats are written as null, not a bare NaN."""
    import zipfile

    from hhtsim.io.jsonio import loads_strict

    d = Decomposition(imfs=np.zeros((1, 8, 1)), trend=np.zeros((8, 1)), fps=10.0,
                      channel_names=["a"], method="memd", stats={"noise_std": float("nan")},
                      config={"limit": float("inf")})
    p = d.save(tmp_path / "s.npz")
    with zipfile.ZipFile(p) as z, z.open("header.npy") as f:
        raw = np.lib.format.read_array(f)
    header = loads_strict(str(raw))
    assert header["stats"]["noise_std"] is None and header["config"]["limit"] is None
    assert Decomposition.load(p).stats["noise_std"] is None
