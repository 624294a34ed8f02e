"""Tests of the t-norm distance (eq. 10) and the threshold (eq. 11)."""

import numpy as np
import pytest
from scipy.spatial.distance import cdist

from skcopula.distances import template_thresholds, tnorm_distances


def _stacks(seed=0, n=7, c=3, m=4):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1, 1, size=(n, m, m)), rng.uniform(-1, 1, size=(c, m, m))


@pytest.mark.parametrize("t", [1.0, 2.0, 2.5, 6.0])
def test_tnorm_equals_scipy_minkowski(t):
    """D_t is scipy's Minkowski distance over the flattened matrices."""
    U, P = _stacks()
    expected = cdist(U.reshape(7, -1), P.reshape(3, -1), metric="minkowski", p=t)
    np.testing.assert_allclose(tnorm_distances(U, P, t), expected, rtol=1e-12)


def test_tnorm_inf_is_chebyshev():
    """t=inf is the maximum absolute difference."""
    U, P = _stacks()
    expected = cdist(U.reshape(7, -1), P.reshape(3, -1), metric="chebyshev")
    np.testing.assert_allclose(tnorm_distances(U, P, np.inf), expected)


def test_tnorm_chunking_gives_same_result(monkeypatch):
    """Splitting the motions in chunks does not change the distances."""
    import skcopula.distances as mod

    U, P = _stacks(n=20)
    for t in (2.0, 3.0):
        full = tnorm_distances(U, P, t)
        # One motion per chunk, then chunks of three motions' temporaries.
        for budget in (1, 3 * P.nbytes):
            monkeypatch.setattr(mod, "_CHUNK_BYTES", budget)
            np.testing.assert_allclose(tnorm_distances(U, P, t), full)
        monkeypatch.undo()


def test_tnorm_bad_input_raises():
    """Blocks of other shapes, mismatched sizes and t < 1 are refused."""
    U, P = _stacks()
    with pytest.raises(ValueError, match="2-D array or a stack"):
        tnorm_distances(np.zeros((2, 3, 4, 5)), P)
    with pytest.raises(ValueError, match="U holds 3x4 matrices but P holds 4x4"):
        tnorm_distances(np.zeros((2, 3, 4)), P)
    with pytest.raises(ValueError, match="4x4 matrices but P holds 3x3"):
        tnorm_distances(U, np.zeros((2, 3, 3)))
    with pytest.raises(ValueError, match="t must be"):
        tnorm_distances(U, P, 0.5)


def test_template_thresholds_paper_example():
    """eq. 11: the threshold is 100/alpha percent of the template's total."""
    P = np.array([[[1.0, -0.5], [-0.5, 1.0]], [[1.0, 0.0], [0.0, 1.0]]])
    np.testing.assert_allclose(template_thresholds(P, 10), [0.3, 0.2])
    with pytest.raises(ValueError, match="alpha must be positive"):
        template_thresholds(P, 0)


def test_tnorm_large_t_neither_underflows_nor_overflows():
    """t=1e6 (issue: all-equal rows) gives the max norm to 1e-5, never 0 or inf."""
    rng = np.random.default_rng(0)
    U = rng.uniform(-1, 1, size=(50, 5, 5)) * 1e-3
    P = rng.uniform(-1, 1, size=(4, 5, 5))
    for t in (1e3, 1e6):
        got = tnorm_distances(U, P, t)
        assert np.isfinite(got).all() and (got > 0).all()
        np.testing.assert_allclose(got, tnorm_distances(U, P, np.inf), rtol=1e-2)
    np.testing.assert_allclose(
        tnorm_distances(U, P, 1e6), tnorm_distances(U, P, np.inf), rtol=1e-5
    )


def test_tnorm_finite_t_matches_scipy_minkowski_at_extreme_scales():
    """Scaled before the power: t=7 agrees with cdist at 1e-200 and 1e200."""
    U, P = _stacks()
    expected = cdist(U.reshape(7, -1), P.reshape(3, -1), metric="minkowski", p=7)
    for scale in (1e-200, 1.0, 1e200):
        got = tnorm_distances(U * scale, P * scale, 7.0) / scale
        np.testing.assert_allclose(got, expected, rtol=1e-12)


def test_metric_table_has_one_mean_and_distance_per_name():
    """Every metric of the table is a (mean, distance) pair of callables."""
    from skcopula.distances import METRICS

    assert set(METRICS) == {"tnorm", "minkowski", "log_euclidean", "riemann"}
    for mean, distance in METRICS.values():
        assert callable(mean) and callable(distance)


def test_minkowski_is_weighted_euclidean_over_blocks():
    """minkowski at t=2 is sqrt of the weighted sum of squared block norms."""
    from skcopula.distances import METRICS

    rng = np.random.default_rng(2)
    U, P = rng.normal(size=(6, 3, 4, 2)), rng.normal(size=(2, 3, 4, 2))
    w = np.array([0.5, 0.25, 0.25])
    got = METRICS["minkowski"][1](U, P, 2.0, w)
    diff = U[:, None] - P[None]
    expected = np.sqrt((w[None, None, :, None, None] * diff**2).sum(axis=(2, 3, 4)))
    np.testing.assert_allclose(got, expected, rtol=1e-12)
    got3 = METRICS["minkowski"][1](U, P, 3.0, w)
    expected3 = (
        (w[None, None, :, None, None] * np.abs(diff) ** 3).sum(axis=(2, 3, 4))
    ) ** (1 / 3)
    np.testing.assert_allclose(got3, expected3, rtol=1e-12)
