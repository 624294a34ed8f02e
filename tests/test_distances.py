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
    full = tnorm_distances(U, P, 2.0)
    monkeypatch.setattr(mod, "_CHUNK_ENTRIES", 1)
    np.testing.assert_allclose(tnorm_distances(U, P, 2.0), full)


def test_tnorm_bad_input_raises():
    """Non-square matrices, mismatched sizes and t < 1 are refused."""
    U, P = _stacks()
    with pytest.raises(ValueError, match="square"):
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
