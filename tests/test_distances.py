"""Tests of skcopula.distances: the t-norm distance (eq. 10), the threshold
(eq. 11), and the SPD geometry (distances, Frechet means, the SPD metrics)."""

import warnings

import numpy as np
import pytest
from _phase_motions import dataset as _dataset
from _phase_motions import rho as _rho
from scipy.linalg import eigvalsh, expm, logm, sqrtm
from scipy.spatial.distance import cdist
from sklearn.pipeline import make_pipeline

from skcopula import CopulaMatrices, NearestTemplate
from skcopula.dependence import spearman_matrix
from skcopula.distances import (
    log_euclidean_distances,
    log_euclidean_mean,
    riemann_distances,
    riemann_mean,
    shrink,
    spd_function,
    template_thresholds,
    tnorm_distances,
)
from skcopula.exceptions import DegenerateModelWarning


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


def _spd(rng, n, m):
    A = rng.normal(size=(n, m, 2 * m))
    return np.matmul(A, A.transpose(0, 2, 1)) / (2 * m) + 0.1 * np.eye(m)


def test_shrink_keeps_unit_diagonal():
    """Shrinking a correlation matrix keeps its unit diagonal and scales the rest."""
    rho = spearman_matrix(np.random.default_rng(0).normal(size=(30, 4)))
    out = shrink(rho, 0.2)
    np.testing.assert_allclose(np.diag(out), 1.0)
    off = ~np.eye(4, dtype=bool)
    np.testing.assert_allclose(out[off], 0.8 * rho[off])


def test_shrink_rejects_out_of_range():
    """A shrinkage outside [0, 1] is refused."""
    with pytest.raises(ValueError, match="shrinkage must lie in"):
        shrink(np.eye(2), 1.5)


def test_spd_function_log_matches_scipy_logm():
    """The eigen-decomposition logarithm equals scipy.linalg.logm."""
    M = _spd(np.random.default_rng(1), 1, 5)[0]
    np.testing.assert_allclose(spd_function(M, np.log), logm(M).real, atol=1e-10)


def test_log_euclidean_distances_match_definition():
    """The log-Euclidean distance is the Frobenius norm of logm differences."""
    rng = np.random.default_rng(2)
    U, P = _spd(rng, 3, 4), _spd(rng, 2, 4)
    D = log_euclidean_distances(U, P)
    for i in range(3):
        for j in range(2):
            ref = np.linalg.norm(logm(U[i]).real - logm(P[j]).real)
            assert D[i, j] == pytest.approx(ref, abs=1e-9)


def test_riemann_distances_match_generalised_eigenvalues():
    """The affine-invariant distance equals sqrt(sum log^2) of eig(U, P)."""
    rng = np.random.default_rng(3)
    U, P = _spd(rng, 3, 4), _spd(rng, 2, 4)
    D = riemann_distances(U, P)
    for i in range(3):
        for j in range(2):
            ref = np.sqrt((np.log(eigvalsh(U[i], P[j])) ** 2).sum())
            assert D[i, j] == pytest.approx(ref, rel=1e-10)


def test_riemann_distances_affine_invariant():
    """Congruence by any invertible matrix leaves the distance unchanged."""
    rng = np.random.default_rng(4)
    U, P = _spd(rng, 2, 3), _spd(rng, 2, 3)
    A = rng.normal(size=(3, 3)) + 3 * np.eye(3)
    D0 = riemann_distances(U, P)
    D1 = riemann_distances(A @ U @ A.T, A @ P @ A.T)
    np.testing.assert_allclose(D0, D1, rtol=1e-8)


def test_distances_reject_size_mismatch():
    """Matrices of different sizes are refused with a clear message."""
    with pytest.raises(ValueError, match="3x3 matrices but P holds 2x2"):
        riemann_distances(np.eye(3), np.eye(2))
    with pytest.raises(ValueError, match="square matrix"):
        log_euclidean_distances(np.ones((2, 3)), np.eye(2))


def test_log_euclidean_mean_closed_form():
    """The weighted log-Euclidean mean is expm of the weighted mean of logm."""
    rng = np.random.default_rng(5)
    M = _spd(rng, 4, 3)
    w = np.array([1.0, 2.0, 3.0, 4.0])
    ref = expm(np.tensordot(w / w.sum(), np.array([logm(x).real for x in M]), 1))
    np.testing.assert_allclose(log_euclidean_mean(M, w), ref, atol=1e-10)


def test_riemann_mean_of_two_is_geodesic_midpoint():
    """The Karcher mean of two matrices is A # B = A^1/2 (A^-1/2 B A^-1/2)^1/2 A^1/2."""
    rng = np.random.default_rng(6)
    A, B = _spd(rng, 2, 4)
    sa = sqrtm(A).real
    isa = np.linalg.inv(sa)
    ref = sa @ sqrtm(isa @ B @ isa).real @ sa
    np.testing.assert_allclose(riemann_mean(np.array([A, B])), ref, atol=1e-8)


def test_riemann_mean_stationary():
    """At the Karcher mean the weighted tangent vectors sum to zero."""
    rng = np.random.default_rng(7)
    M = _spd(rng, 5, 3)
    w = rng.uniform(0.5, 2.0, size=5)
    G = riemann_mean(M, w)
    isq = np.linalg.inv(sqrtm(G).real)
    tangent = sum(wi * logm(isq @ x @ isq).real for wi, x in zip(w, M, strict=True))
    assert np.linalg.norm(tangent) < 1e-7


def test_means_reject_bad_weights():
    """Negative or mis-sized weights are refused."""
    with pytest.raises(ValueError, match="weights must be 2 non-negative"):
        riemann_mean(np.array([np.eye(2), np.eye(2)]), [1.0, -1.0])
    with pytest.raises(ValueError, match="weights must be 2 non-negative"):
        log_euclidean_mean(np.array([np.eye(2), np.eye(2)]), [1.0])


def test_singular_matrices_give_finite_distances():
    """A rank-deficient Spearman matrix (fewer frames than channels) stays finite."""
    rho = spearman_matrix(np.random.default_rng(8).normal(size=(3, 6)))
    assert np.isfinite(riemann_distances(rho, np.eye(6))).all()
    assert np.isfinite(log_euclidean_distances(rho, np.eye(6))).all()


def test_against_pyriemann_if_installed():
    """Distances and means agree with pyriemann (skipped when it is absent)."""
    pyriemann_distance = pytest.importorskip("pyriemann.utils.distance")
    pyriemann_mean = pytest.importorskip("pyriemann.utils.mean")
    rng = np.random.default_rng(9)
    M = _spd(rng, 6, 4)
    w = rng.uniform(0.5, 2.0, size=6)
    ref_d = pyriemann_distance.distance_riemann(M[0], M[1])
    assert riemann_distances(M[0], M[1])[0, 0] == pytest.approx(ref_d, rel=1e-9)
    ref_le = pyriemann_distance.distance_logeuclid(M[0], M[1])
    assert log_euclidean_distances(M[0], M[1])[0, 0] == pytest.approx(ref_le, rel=1e-9)
    np.testing.assert_allclose(
        riemann_mean(M, w), pyriemann_mean.mean_riemann(M, sample_weight=w), atol=1e-7
    )
    np.testing.assert_allclose(
        log_euclidean_mean(M, w),
        pyriemann_mean.mean_logeuclid(M, sample_weight=w),
        atol=1e-9,
    )


@pytest.mark.parametrize("metric", ["log_euclidean", "riemann"])
def test_spd_metric_templates_are_frechet_means(metric):
    """SPD metrics use Frechet means of shrunk matrices as templates."""
    X, y = _dataset(n_per_class=3)
    pipe = make_pipeline(CopulaMatrices(shrinkage=0.2), NearestTemplate(metric))
    pipe.fit(X, y)
    S = shrink(np.array([_rho(m) for m in X]), 0.2)
    mean = log_euclidean_mean if metric == "log_euclidean" else riemann_mean
    templates = pipe[-1].templates_[:, 0]
    for k in (0, 1):
        np.testing.assert_allclose(templates[k], mean(S[y == k]), atol=1e-8)
    if metric == "riemann":
        np.testing.assert_allclose(
            pipe.transform(X), riemann_distances(S, templates), atol=1e-8
        )


@pytest.mark.filterwarnings("ignore::skcopula.exceptions.ChannelMajorWarning")
@pytest.mark.parametrize("metric", ["log_euclidean", "riemann"])
def test_spd_metric_on_singular_matrices_warns(metric):
    """Unshrunk singular matrices (fewer frames than channels) warn, naming shrinkage."""
    rng = np.random.default_rng(0)
    X = rng.normal(size=(6, 4, 6))  # 4 frames, 6 channels: rank <= 3
    y = np.repeat([0, 1], 3)
    with pytest.warns(DegenerateModelWarning, match="singular.*shrinkage"):
        make_pipeline(CopulaMatrices(), NearestTemplate(metric)).fit(X, y)
    with warnings.catch_warnings():
        warnings.simplefilter("error", DegenerateModelWarning)
        make_pipeline(CopulaMatrices(shrinkage=0.1), NearestTemplate(metric)).fit(X, y)


@pytest.mark.parametrize("metric", ["log_euclidean", "riemann"])
def test_spd_metric_order_t_acts(metric):
    """t changes the SPD distances (t=2 is the usual one; t=1 differs)."""
    X, y = _dataset(n_per_class=3)
    M = CopulaMatrices(shrinkage=0.2).fit_transform(X)
    d2 = NearestTemplate(metric).fit(M, y).transform(M)
    d1 = NearestTemplate(metric, t=1.0).fit(M, y).transform(M)
    assert not np.allclose(d1, d2)
    assert np.all(d1 >= d2 - 1e-12)  # ||v||_1 >= ||v||_2
