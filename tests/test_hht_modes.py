"""Mode diagnostics: over-decomposition and merging, singular IMFs, the Fibonacci relation."""

import numpy as np
import pytest

from hhtsim.errors import ParameterError
from hhtsim.hht.decomposition import Decomposition
from hhtsim.hht.modes import (
    FibonacciReport,
    detect_over_decomposition,
    fibonacci_relation,
    merge_imfs,
    merge_over_decomposed,
    singular_imfs,
)
from hhtsim.hht.wafa import wafa

FPS = 50.0
T_S = np.arange(0, 20, 1 / FPS)


def _split_decomposition():
    """A 5 Hz mode split in time over IMFs 0 and 1 (intermittency), then 2 Hz and 0.7 Hz."""
    t = T_S
    w = 0.5 * (1 + np.tanh(t - 10))
    s5 = np.sin(2 * np.pi * 5 * t)
    imfs = np.stack([s5 * w, s5 * (1 - w), np.sin(2 * np.pi * 2 * t + 0.3),
                     np.sin(2 * np.pi * 0.7 * t)])[:, :, None] * np.array([1.0, 0.5])
    trend = np.stack([0.1 * t, np.ones_like(t)], axis=1)
    return Decomposition(imfs=imfs, trend=trend, fps=FPS, channel_names=("a", "b"),
                         method="memd", config={"n_dirs": 8},
                         stats={"iterations_per_imf": [3, 4, 5, 6], "n_iterations": 18})


# --------------------------------------------------------------------------------------------
# Fibonacci relation


def test_fibonacci_sequence_holds():
    r = fibonacci_relation([0.1, 0.1, 0.2, 0.3, 0.5, 0.8, 1.3])
    assert isinstance(r, FibonacciReport)
    np.testing.assert_allclose(r.freqs_hz, [1.3, 0.8, 0.5, 0.3, 0.2, 0.1, 0.1])
    assert r.residuals.shape == r.holds.shape == (5,)
    np.testing.assert_allclose(r.residuals, 0.0, atol=1e-12)
    assert r.holds.all() and r.score == 1.0 and r.tolerance == 0.15
    # triples name input indices (the listing was bottom to top)
    assert r.triples[0] == (6, 5, 4)


def test_non_fibonacci_sequences_score_low():
    dyadic = fibonacci_relation([3.2, 1.6, 0.8, 0.4, 0.2])  # residual 0.25 each
    np.testing.assert_allclose(dyadic.residuals, 0.25)
    assert dyadic.score == 0.0
    assert fibonacci_relation([3.2, 1.6, 0.8, 0.4, 0.2], tolerance=0.3).score == 1.0
    f = 5.0 * 0.85 ** np.arange(9)  # slowly decaying: f_n << f_{n+1} + f_{n+2}
    assert fibonacci_relation(f).score == 0.0


def test_fibonacci_tolerance_order_and_nan():
    # paper-like: top two IMFs break it, the rest hold within 15 %
    f = np.array([6.0, 3.0, 1.3, 0.8, 0.5, 0.3, 0.2, 0.1, 0.1])
    r = fibonacci_relation(f, sort=False)
    np.testing.assert_array_equal(r.holds, [False, False, True, True, True, True, True])
    np.testing.assert_allclose(r.score, 5 / 7)
    np.testing.assert_array_equal(r.order, np.arange(9))
    # a singular IMF out of order breaks its triples when the IMF order is kept
    g = np.array([1.3, 0.8, 0.5, 1.9, 0.2, 0.1, 0.1])
    assert fibonacci_relation(g, sort=False).score < fibonacci_relation(g).score
    # NaN counts as not holding
    h = fibonacci_relation([1.3, 0.8, np.nan, 0.3], sort=False)
    assert np.all(np.isnan(h.residuals)) and h.score == 0.0
    short = fibonacci_relation([1.0, 0.5])
    assert short.residuals.shape == (0,) and np.isnan(short.score)


def test_fibonacci_from_wafa_object():
    t = np.arange(0, 20, 0.01)
    imfs = np.stack([np.sin(2 * np.pi * f * t) for f in (1.3, 0.8, 0.5)])
    r = fibonacci_relation(wafa(imfs, 100.0))
    assert r.holds.all()


def test_fibonacci_errors():
    with pytest.raises(ParameterError, match="1-D"):
        fibonacci_relation(np.ones((2, 3)))
    with pytest.raises(ParameterError, match="tolerance=-0.1"):
        fibonacci_relation([3, 2, 1], tolerance=-0.1)


# --------------------------------------------------------------------------------------------
# over-decomposition


def test_detect_split_mode_by_wafa_ratio():
    dec = _split_decomposition()
    r = detect_over_decomposition(dec)
    assert r.criterion == "wafa_ratio" and r.threshold == 1.3
    assert r.ratios.shape == r.correlations.shape == r.flagged.shape == (3,)
    np.testing.assert_allclose(r.ratios, [1.0, 2.5, 2 / 0.7], rtol=1e-3)
    assert r.pairs == ((0, 1),) and r.groups == ((0, 1),)


def test_detect_split_mode_by_correlation():
    t = T_S
    s5 = np.sin(2 * np.pi * 5 * t)
    imfs = np.stack([0.6 * s5, 0.4 * s5 + 0.05 * np.sin(2 * np.pi * 4 * t),
                     np.sin(2 * np.pi * 2 * t), np.sin(2 * np.pi * 0.7 * t)])
    r = detect_over_decomposition(imfs, FPS, criterion="correlation")
    assert r.correlations[0] > 0.9 and np.all(np.abs(r.correlations[1:]) < 0.1)
    assert r.pairs == ((0, 1),)
    # separated modes: nothing flagged by either criterion
    clean = imfs[[0, 2, 3]]
    for crit in ("wafa_ratio", "correlation"):
        assert detect_over_decomposition(clean, FPS, criterion=crit).pairs == ()


def test_chains_become_one_group():
    t = T_S
    s5 = np.sin(2 * np.pi * 5 * t)
    imfs = np.stack([s5, 0.5 * s5, 0.3 * s5, np.sin(2 * np.pi * 1 * t)])
    r = detect_over_decomposition(imfs, FPS)
    assert r.groups == ((0, 1, 2),)


def test_merge_preserves_completeness_and_records_it():
    dec = _split_decomposition()
    merged = merge_over_decomposed(dec)
    assert merged is not dec and merged.n_imfs == 3
    np.testing.assert_allclose(merged.imfs.sum(0) + merged.trend, dec.reconstruct(),
                               atol=1e-12)
    np.testing.assert_allclose(merged.imfs[0], dec.imfs[0] + dec.imfs[1])
    np.testing.assert_array_equal(merged.trend, dec.trend)
    assert merged.stats["iterations_per_imf"] == [7, 5, 6]
    assert merged.config["merged_imfs"] == [[0, 1]] and merged.config["n_dirs"] == 8
    assert merged.method == dec.method and merged.channel_names == dec.channel_names
    # the input is untouched
    assert dec.n_imfs == 4 and "merged_imfs" not in dec.config
    # the merged mode's WAFA is the 5 Hz tone's
    np.testing.assert_allclose(wafa(merged).pooled_hz[0], 5.0, rtol=1e-2)


def test_merge_explicit_groups_and_no_op():
    dec = _split_decomposition()
    m = merge_imfs(dec, [(0, 1), [2, 3]])
    assert m.n_imfs == 2
    np.testing.assert_allclose(m.reconstruct(), dec.reconstruct(), atol=1e-12)
    clean = merge_imfs(dec, [(0, 1)])
    assert merge_over_decomposed(clean) is clean


def test_merge_errors():
    dec = _split_decomposition()
    with pytest.raises(ParameterError, match="consecutive"):
        merge_imfs(dec, [(0, 2)])
    with pytest.raises(ParameterError, match="overlaps"):
        merge_imfs(dec, [(0, 1), (1, 2)])
    with pytest.raises(ParameterError, match="outside 0..3"):
        merge_imfs(dec, [(3, 4)])
    with pytest.raises(ParameterError, match=">= 2 IMF indices"):
        merge_imfs(dec, [(2,)])
    with pytest.raises(ParameterError, match="must be a Decomposition"):
        merge_imfs(dec.imfs, [(0, 1)])
    with pytest.raises(ParameterError, match="criterion='energy'"):
        detect_over_decomposition(dec, criterion="energy")
    with pytest.raises(ParameterError, match="must be > 1"):
        detect_over_decomposition(dec, threshold=0.9)
    with pytest.raises(ParameterError, match=r"in \(0, 1\)"):
        detect_over_decomposition(dec, criterion="correlation", threshold=1.5)


# --------------------------------------------------------------------------------------------
# singular IMFs


def test_singular_imf_is_flagged():
    f = [4.8, 2.9, 1.8, 5.0, 0.7, 0.45, 0.28]
    r = singular_imfs(f)
    assert r.indices == (3,)
    assert r.singular.tolist() == [False, False, False, True, False, False, False]
    assert r.increasing.tolist() == [False, False, True, False, False, False]
    assert r.expected_hz[3] < 1.8  # the fit follows the decreasing sequence


def test_no_singular_imf_in_regular_sequences():
    assert singular_imfs(3.0 * 0.55 ** np.arange(10)).indices == ()
    assert singular_imfs([1.3, 0.8, 0.5, 0.3, 0.2, 0.1, 0.1]).indices == ()
    r = singular_imfs([1.0, 0.5])
    assert r.indices == () and np.all(np.isnan(r.expected_hz))


def test_singular_from_decomposition_and_errors():
    dec = _split_decomposition()
    r = singular_imfs(dec)
    assert r.wafa_hz.shape == (4,)
    with pytest.raises(ParameterError, match="factor=1.0 must be > 1"):
        singular_imfs([3, 2, 1], factor=1.0)
    with pytest.raises(ParameterError, match="1-D"):
        singular_imfs(np.ones((3, 2)))
