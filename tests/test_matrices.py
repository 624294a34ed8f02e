"""Tests of the matrix stacks: CopulaMatrices and MarginalQuantiles."""

import numpy as np
import pytest
from _phase_motions import dataset as _dataset
from _phase_motions import pyramid as _pyramid
from _phase_motions import rho as _rho
from scipy.stats import spearmanr
from sklearn.pipeline import make_pipeline

from skcopula import (
    CopulaMatrices,
    CopulaTemplateClassifier,
    MarginalQuantiles,
    NearestTemplate,
)
from skcopula.dependence import kendall_matrix


def test_pyramid_separates_what_the_global_matrix_cannot():
    """Classes that differ only in phase order need the pyramid."""
    X, y = _dataset()
    Xte, yte = _dataset(seed=1)
    paper = CopulaTemplateClassifier().fit(X, y).score(Xte, yte)
    assert _pyramid().fit(X, y).score(Xte, yte) == 1.0
    assert paper < 0.8


def test_copula_matrices_block_order_is_level_segment_measure():
    """Blocks come level by level, segment by segment, measure by measure."""
    X, _ = _dataset(n_per_class=2)
    cm = CopulaMatrices(("spearman", "kendall"), pyramid=(1, 2)).fit(X)
    assert cm.blocks_ == [
        (1, 1, "spearman"),
        (1, 1, "kendall"),
        (2, 1, "spearman"),
        (2, 1, "kendall"),
        (2, 2, "spearman"),
        (2, 2, "kendall"),
    ]
    M = cm.transform(X)
    np.testing.assert_allclose(M[:, 1], kendall_matrix(X))
    np.testing.assert_allclose(M[0, 4], _rho(X[0][40:]), atol=1e-12)


def test_marginals_recognise_amplitude_difference():
    """Same copula, different marginals: only the marginal quantiles separate them."""
    rng = np.random.default_rng(3)
    base = [rng.normal(size=(60, 3)).cumsum(0) for _ in range(12)]
    X = [b if i % 2 == 0 else 3.0 * b + 20.0 for i, b in enumerate(base)]
    y = np.arange(12) % 2
    pipe = make_pipeline(MarginalQuantiles(n_quantiles=3), NearestTemplate("minkowski"))
    pipe.fit(X[:6], y[:6])
    assert pipe.score(X[6:], y[6:]) == 1.0
    assert pipe[0].scale_.shape == (3,)


def test_marginal_scale_is_pooled_channel_spread():
    """scale_ is each channel's std over motions, segments and quantiles."""
    X, _ = _dataset(n_per_class=3)
    mq = MarginalQuantiles(pyramid=(1, 2), n_quantiles=3).fit(X)
    raw = mq.transform(X) * mq.scale_[:, None]
    for c in range(3):
        assert mq.scale_[c] == pytest.approx(raw[:, :, c].std())


@pytest.mark.parametrize(
    ("estimator", "match"),
    [
        (CopulaMatrices(pyramid=(0, 2)), "pyramid must be"),
        (CopulaMatrices(measure=("spearman", "spearman")), "distinct names"),
        (CopulaMatrices(shrinkage=2.0), "'shrinkage' parameter"),
        (CopulaMatrices(velocity=1), "'velocity' parameter"),
        (MarginalQuantiles(n_quantiles=0), "'n_quantiles' parameter"),
    ],
)
def test_bad_transformer_parameters_raise(estimator, match):
    """Bad parameters are refused at fit, naming the parameter."""
    X, _ = _dataset(n_per_class=2)
    with pytest.raises(ValueError, match=match):
        estimator.fit(X)


def test_pyramid_too_deep_for_short_motions_raises():
    """A level with fewer than two frames per segment is refused clearly."""
    X, _ = _dataset(n_per_class=2)
    with pytest.raises(
        ValueError, match="pyramid level 64 needs motions of at least 128"
    ):
        CopulaMatrices(pyramid=(1, 64)).fit(X)


def test_n_jobs_same_as_serial():
    """Threaded block computation gives the same matrices and distances."""
    X, y = _dataset(n_per_class=300)
    a = CopulaMatrices(pyramid=(1, 2, 4)).fit_transform(X)
    b = CopulaMatrices(pyramid=(1, 2, 4), n_jobs=2).fit_transform(X)
    np.testing.assert_array_equal(a, b)
    c = CopulaTemplateClassifier().fit(X, y).transform(X)
    d = CopulaTemplateClassifier(n_jobs=2).fit(X, y).transform(X)
    np.testing.assert_array_equal(c, d)


def test_time_channel_matrices_hold_trends():
    """time_channel adds a last row of rank correlations with time."""
    X, _ = _dataset(n_per_class=2)
    M = CopulaMatrices(time_channel=True).fit_transform(X)
    assert M.shape == (4, 4, 4)  # one block: (n, d, d)
    trend = spearmanr(X[0][:, 0], np.arange(len(X[0]))).statistic
    assert M[0, 3, 0] == pytest.approx(trend, abs=1e-12)


def test_velocity_matrices_hold_position_velocity_copula():
    """velocity doubles the channels; the matrix mixes positions and diffs."""
    X, _ = _dataset(n_per_class=2)
    M = CopulaMatrices(velocity=True).fit_transform(X)
    assert M.shape == (4, 6, 6)  # one block: (n, d, d)
    rho = spearmanr(X[0][1:, 0], np.diff(X[0][:, 2])).statistic
    assert M[0, 0, 5] == pytest.approx(rho, abs=1e-12)
