"""Tests of fuzzy c-means and Gustafson-Kessel clustering."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from skcopula.baselines._fuzzy import (
    fuzzy_c_means,
    fuzzy_memberships,
    gustafson_kessel,
)


def _blobs(seed=0, n=40, spread=0.2):
    rng = np.random.default_rng(seed)
    means = np.array([[0.0, 0.0, 0.0], [10.0, 0.0, 5.0], [0.0, 10.0, -5.0]])
    X = np.concatenate([m + spread * rng.normal(size=(n, 3)) for m in means])
    return X, np.repeat(np.arange(3), n), means


def _match(centres, means):
    """Order fitted centres like the true means (nearest true mean)."""
    order = [int(np.argmin(((centres - m) ** 2).sum(axis=1))) for m in means]
    assert sorted(order) == [0, 1, 2]
    return np.array(order)


@settings(max_examples=50, deadline=None)
@given(
    arrays(np.float64, (7, 3), elements=st.floats(0, 1e6)),
    st.floats(1.05, 5.0),
)
def test_fuzzy_memberships_rows_sum_to_one(distances, m):
    """Memberships are in [0, 1] and every row sums to 1, zeros included."""
    u = fuzzy_memberships(distances, m)
    assert np.isfinite(u).all()
    assert (u >= 0).all() and (u <= 1 + 1e-12).all()
    np.testing.assert_allclose(u.sum(axis=1), 1.0)


def test_fuzzy_memberships_equal_bezdek_formula():
    """Memberships equal 1 / sum_j (D_i / D_j)^(1/(m-1)) computed literally."""
    rng = np.random.default_rng(0)
    d = rng.uniform(0.1, 5.0, size=(6, 4))
    m = 1.7
    expected = np.array(
        [
            [
                1 / sum((row[i] / row[j]) ** (1 / (m - 1)) for j in range(4))
                for i in range(4)
            ]
            for row in d
        ]
    )
    np.testing.assert_allclose(fuzzy_memberships(d, m), expected)


def test_fuzzy_memberships_point_on_two_centres_splits_equally():
    """A sample at distance 0 from two centres belongs half to each."""
    u = fuzzy_memberships(np.array([[0.0, 0.0, 4.0]]), 2.0)
    np.testing.assert_allclose(u, [[0.5, 0.5, 0.0]])


def test_fuzzy_c_means_recovers_separated_centres():
    """On well separated blobs the centres are the blob means."""
    X, labels, means = _blobs()
    centres, u, _ = fuzzy_c_means(X, 3, random_state=0)
    order = _match(centres, means)
    for k in range(3):
        np.testing.assert_allclose(
            centres[order[k]], X[labels == k].mean(axis=0), atol=0.05
        )
    np.testing.assert_array_equal(np.argmax(u, axis=1), order[labels])
    np.testing.assert_allclose(u.sum(axis=1), 1.0)


def test_fuzzy_c_means_is_a_fixed_point_of_its_updates():
    """At convergence the centres are the u^m-weighted means (Bezdek's update)."""
    X, _, _ = _blobs(spread=2.0)
    centres, u, _ = fuzzy_c_means(
        X, 3, fuzziness=2.0, tol=1e-10, max_iter=500, random_state=1
    )
    um = u**2
    np.testing.assert_allclose(centres, um.T @ X / um.sum(axis=0)[:, None], atol=1e-6)


def test_fuzzy_c_means_near_one_fuzziness_is_nearly_crisp():
    """With m close to 1 the memberships are almost 0 or 1."""
    X, _, _ = _blobs(spread=1.0)
    _, u, _ = fuzzy_c_means(X, 3, fuzziness=1.05, random_state=0)
    assert np.mean(u.max(axis=1) > 0.99) > 0.95


def test_fuzzy_c_means_same_seed_same_result():
    """The k-means++ initialisation follows random_state."""
    X, _, _ = _blobs(spread=3.0)
    a = fuzzy_c_means(X, 3, random_state=4)[0]
    b = fuzzy_c_means(X, 3, random_state=4)[0]
    np.testing.assert_array_equal(a, b)


def _parallel_lines(seed=0):
    rng = np.random.default_rng(seed)
    t = rng.uniform(-5, 5, 100)
    X = np.r_[
        np.c_[t, 0.05 * rng.normal(size=100)],
        np.c_[t, 1 + 0.05 * rng.normal(size=100)],
    ]
    return X


def test_gustafson_kessel_separates_parallel_lines_fcm_cannot():
    """GK's adaptive norms split two parallel lines; fuzzy c-means splits across."""
    X = _parallel_lines()
    init = np.array([[0.0, 0.0], [0.0, 1.0]])
    centres, u, cov, _ = gustafson_kessel(X, 2, init=init)
    hard = np.argmax(u, axis=1)
    assert (hard[:100] == 0).all() and (hard[100:] == 1).all()
    np.testing.assert_allclose(centres[:, 1], [0.0, 1.0], atol=0.05)
    # Each cluster's covariance is elongated along the lines.
    assert (cov[:, 0, 0] > 50 * cov[:, 1, 1]).all()
    _, u_fcm, _ = fuzzy_c_means(X, 2, init=init)
    assert not (np.argmax(u_fcm, axis=1)[:100] == 0).all()


def test_gustafson_kessel_norms_have_unit_determinant():
    """The norm matrices A_i = det(F)^(1/d) F^-1 have determinant 1."""
    X = _parallel_lines()
    _, _, cov, _ = gustafson_kessel(X, 2, init=[[0, 0], [0, 1]])
    for F in cov:
        A = np.linalg.det(F) ** (1 / 2) * np.linalg.inv(F)
        assert np.linalg.det(A) == pytest.approx(1.0)


def test_gustafson_kessel_constant_feature_stays_finite():
    """A constant feature (singular covariance) gives finite memberships."""
    X, _, _ = _blobs()
    X[:, 2] = 4.0
    centres, u, cov, _ = gustafson_kessel(X, 3, random_state=0)
    assert np.isfinite(u).all() and np.isfinite(cov).all()
    assert (np.linalg.eigvalsh(cov) > 0).all()
    np.testing.assert_allclose(u.sum(axis=1), 1.0)


def test_gustafson_kessel_fewer_points_than_dimensions_stays_finite():
    """Four points in ten dimensions: regularised, finite."""
    X = np.random.default_rng(0).normal(size=(4, 10))
    centres, u, cov, _ = gustafson_kessel(X, 2, random_state=0)
    assert np.isfinite(centres).all() and np.isfinite(u).all()


@pytest.mark.parametrize("func", [fuzzy_c_means, gustafson_kessel])
def test_fuzzy_clustering_errors(func):
    """Bad sizes and fuzziness raise ValueErrors naming the argument."""
    X = np.zeros((5, 2))
    with pytest.raises(
        ValueError, match="n_clusters must be between 1 and n_samples=5"
    ):
        func(X, 6)
    with pytest.raises(ValueError, match="fuzziness must be > 1"):
        func(X, 2, fuzziness=1.0)
    with pytest.raises(ValueError, match=r"init must have shape \(2, 2\)"):
        func(X, 2, init=np.zeros((3, 2)))
    with pytest.raises(ValueError, match="X must be 2-D"):
        func(np.zeros(5), 2)


@pytest.mark.slow
@pytest.mark.parametrize("algorithm", [fuzzy_c_means, gustafson_kessel])
def test_fuzzy_clustering_updates_in_blocks_bounded_memory(algorithm):
    """An update holds no temporary of all samples beyond X and the memberships."""
    import tracemalloc

    X = np.random.default_rng(0).normal(size=(200_000, 22))
    algorithm(X[:100], 5, max_iter=1, random_state=0)
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        algorithm(X, 5, max_iter=1, init=X[:5])
        peak = tracemalloc.get_traced_memory()[1] - before
    finally:
        tracemalloc.stop()
    assert peak < 0.5 * X.nbytes  # the memberships are 5 / 22 of X


@pytest.mark.parametrize("algorithm", [fuzzy_c_means, gustafson_kessel])
def test_fuzzy_clustering_blocks_change_only_rounding(algorithm, monkeypatch):
    """Tiny blocks give the memberships and centres of one block, to rounding."""
    from skcopula.baselines import _fuzzy

    X = np.random.default_rng(1).normal(size=(300, 4))
    whole = algorithm(X, 3, random_state=0)
    monkeypatch.setattr(_fuzzy, "_BLOCK_ROWS", 7)
    blocked = algorithm(X, 3, random_state=0)
    assert whole[-1] == blocked[-1]  # the same number of iterations
    for a, b in zip(whole[:-1], blocked[:-1], strict=True):
        np.testing.assert_allclose(a, b, rtol=1e-10, atol=1e-12)
