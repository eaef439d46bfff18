"""Decomposition algebra: each operation's effect on IMFs, trend and reconstruction."""

from __future__ import annotations

import numpy as np
import pytest

from hhtsim.edit import ops
from hhtsim.errors import ParameterError
from hhtsim.hht.decomposition import Decomposition
from hhtsim.io.scenario import ImfSpec

FPS = 40.0
T = 400
FREQS = (6.0, 3.0, 1.5, 0.6)  # IMF 1 fastest


def _dec(seed: int, n_imfs: int = 4) -> Decomposition:
    r = np.random.default_rng(seed)
    t = np.arange(T) / FPS
    imfs = np.stack([np.sin(2 * np.pi * f * t[:, None] + r.uniform(0, 6, 3)) * r.uniform(0.5, 2, 3)
                     for f in FREQS[:n_imfs]])
    trend = np.linspace(0, 1, T)[:, None] * r.uniform(-1, 1, 3) + r.uniform(-1, 1, 3)
    return Decomposition(imfs, trend, FPS, ("a/x", "a/y", "b/x"), "na-memd", {"seed": seed})


@pytest.fixture
def a():
    return _dec(1)


@pytest.fixture
def b():
    return _dec(2)


def test_scale_and_drop(a):
    m = np.array([True, False, True])
    out = ops.scale_imfs(a, 1.5, [0, 1], m)
    assert np.array_equal(out.imfs[0][:, 0], 1.5 * a.imfs[0][:, 0])
    assert np.array_equal(out.imfs[0][:, 1], a.imfs[0][:, 1]) and np.array_equal(out.imfs[2], a.imfs[2])
    np.testing.assert_allclose(out.reconstruct() - a.reconstruct(), 0.5 * (a.imfs[0] + a.imfs[1]) * m, atol=1e-12)
    zero = ops.drop_imfs(a)
    np.testing.assert_allclose(zero.reconstruct(), a.trend, atol=1e-15)
    assert zero.provenance["edits"] == ["scale IMFs [0, 1, 2, 3] by 0.0"]
    assert not a.provenance.get("edits")  # inputs never change


def test_add_subtract_replace_exchange(a, b):
    np.testing.assert_allclose(ops.add_imfs(a, b, [1], gain=2.0).reconstruct(), a.reconstruct() + 2 * b.imfs[1], atol=1e-12)
    np.testing.assert_allclose(ops.subtract_imfs(a, b, [1]).reconstruct(), a.reconstruct() - b.imfs[1], atol=1e-12)
    r = ops.replace_imfs(a, b, [2, 3], ["b/x"])
    assert np.array_equal(r.imfs[2][:, 2], b.imfs[2][:, 2]) and np.array_equal(r.imfs[2][:, 0], a.imfs[2][:, 0])
    assert np.array_equal(r.trend, a.trend)
    rt = ops.replace_imfs(a, b, [0], trend=True)
    assert np.array_equal(rt.trend, b.trend)
    shifted = ops.replace_imfs(a, b, [0], other_imfs=[2])  # another band of the source
    assert np.array_equal(shifted.imfs[0], b.imfs[2])
    x, y = ops.exchange_imfs(a, b, [0, 1])
    assert np.array_equal(x.imfs[:2], b.imfs[:2]) and np.array_equal(y.imfs[:2], a.imfs[:2])
    assert np.array_equal(x.imfs[2:], a.imfs[2:])


def test_band_mode_when_imf_counts_differ(a):
    c = _dec(3, n_imfs=3)
    out = ops.replace_imfs(a, c, [0, 1], other_imfs=[0, 1, 2])
    np.testing.assert_allclose(out.imfs[0], c.imfs.sum(axis=0), atol=1e-12)  # the band goes in whole
    assert not out.imfs[1].any()
    np.testing.assert_allclose(out.reconstruct(), a.reconstruct() - a.imfs[0] - a.imfs[1] + c.imfs.sum(0), atol=1e-12)


def test_trend_mix_and_replace(a, b):
    mixed = ops.mix_trend(a, b, 0.25, [0])
    np.testing.assert_allclose(mixed.trend[:, 0], 0.75 * a.trend[:, 0] + 0.25 * b.trend[:, 0])
    assert np.array_equal(mixed.trend[:, 1:], a.trend[:, 1:]) and np.array_equal(mixed.imfs, a.imfs)
    assert np.array_equal(ops.replace_trend(a, b).trend, b.trend)
    with pytest.raises(ParameterError, match="within 0..1"):
        ops.mix_trend(a, b, 1.5)


def test_paste_and_cut_with_raised_cosine_fades(a, b):
    out = ops.paste_imfs(a, b, 3.0, 6.0, [0, 1], fade_s=1.0)
    w = ops.window_weights(T, FPS, 3.0, 6.0, 1.0)
    inside, outside = w == 1.0, w == 0.0
    assert inside.sum() > 60 and outside.sum() > 200
    assert np.array_equal(out.imfs[0][inside], b.imfs[0][inside])
    assert np.array_equal(out.imfs[0][outside], a.imfs[0][outside])
    np.testing.assert_allclose(out.imfs[0], (1 - w[:, None]) * a.imfs[0] + w[:, None] * b.imfs[0], atol=1e-12)
    ramp = w[(w > 0) & (w < 1)]
    assert ramp.size >= 2 * FPS * 1.0 - 4
    moved = ops.paste_imfs(a, b, 3.0, 6.0, [0], fade_s=0.0, source_start_s=1.0)
    k = int(3.0 * FPS)
    assert np.array_equal(moved.imfs[0][k : k + 10], b.imfs[0][k - 80 : k - 70])
    cut = ops.cut_imfs(a, 3.0, 6.0, [2], fade_s=0.5)
    w2 = ops.window_weights(T, FPS, 3.0, 6.0, 0.5)
    np.testing.assert_allclose(cut.imfs[2], a.imfs[2] * (1 - w2)[:, None])
    with pytest.raises(ParameterError, match="outside the source"):
        ops.paste_imfs(a, b, 3.0, 6.0, [0], source_start_s=8.0)
    with pytest.raises(ParameterError, match="outside the"):
        ops.paste_imfs(a, b, 20.0, 30.0)


def test_merge_keeps_the_reconstruction(a):
    m = ops.merge(a, [[2, 3]])
    assert m.n_imfs == 3
    np.testing.assert_allclose(m.reconstruct(), a.reconstruct(), atol=1e-12)


@pytest.mark.parametrize(
    "spec, want",
    [
        (ImfSpec("all"), [0, 1, 2, 3]),
        (ImfSpec("index", indices=(1, -1)), [0, 3]),
        (ImfSpec("range", first=2, last=-1), [1, 2, 3]),
        (ImfSpec("fastest", count=2), [0, 1]),
        (ImfSpec("slowest", count=1), [3]),
        (ImfSpec("band", min_hz=1.0, max_hz=4.0), [1, 2]),
        (ImfSpec("band", max_hz=1.0), [3]),
    ],
)
def test_resolve_imfs(a, spec, want):
    assert ops.resolve_imfs(spec, a).tolist() == want


def test_imf_frequencies_and_resolve_errors(a):
    np.testing.assert_allclose(ops.imf_frequencies_hz(a), FREQS, rtol=0.05)
    with pytest.raises(ParameterError, match="IMF 5 is out of range; this decomposition has 4 IMFs"):
        ops.resolve_imfs(ImfSpec("index", indices=(5,)), a, what="imfs")
    with pytest.raises(ParameterError, match="no IMF has its mean frequency in"):
        ops.resolve_imfs(ImfSpec("band", min_hz=10.0), a)
    with pytest.raises(ParameterError, match="slowest = 7"):
        ops.resolve_imfs(ImfSpec("slowest", count=7), a)


def test_layout_and_index_errors(a):
    other = Decomposition(a.imfs[:, :100], a.trend[:100], FPS, a.channel_names, "na-memd")
    with pytest.raises(ParameterError, match="share samples and channels"):
        ops.add_imfs(a, other)
    with pytest.raises(ParameterError, match="out of range"):
        ops.scale_imfs(a, 2.0, [9])
    with pytest.raises(ParameterError, match="no channel 'c/z'"):
        ops.scale_imfs(a, 2.0, None, ["c/z"])
