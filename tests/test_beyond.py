"""Tests of CopulaTemplateClassifier beyond the paper's configuration."""

import numpy as np
import pytest
from scipy.stats import spearmanr

from skcopula import CopulaTemplateClassifier
from skcopula.dependence import kendall_matrix
from skcopula.distances import tnorm_distances
from skcopula.riemann import log_euclidean_mean, riemann_distances, riemann_mean, shrink


def _phase_motion(rng, label, n_frames=80):
    """Two halves whose coupling order depends on the class (same global copula)."""
    half = n_frames // 2
    noise = rng.normal(size=(n_frames + 4, 3))
    walk = sum(noise[i : i + n_frames] for i in range(5))
    sign = np.where(np.arange(n_frames) < half, 1.0, -1.0)
    if label == 1:
        sign = -sign
    return np.column_stack(
        [walk[:, 0], sign * walk[:, 0] + 0.3 * walk[:, 1], walk[:, 2]]
    )


def _dataset(n_per_class=5, seed=0, labels=(0, 1)):
    rng = np.random.default_rng(seed)
    y = np.repeat(np.asarray(labels), n_per_class)
    return [_phase_motion(rng, label) for label in y], y


def _rho(motion):
    return spearmanr(motion).statistic


def test_pyramid_separates_what_the_global_matrix_cannot():
    """Classes that differ only in phase order need the pyramid."""
    X, y = _dataset()
    Xte, yte = _dataset(seed=1)
    paper = CopulaTemplateClassifier().fit(X, y).score(Xte, yte)
    pyramid = CopulaTemplateClassifier(pyramid=(1, 2)).fit(X, y).score(Xte, yte)
    assert pyramid == 1.0
    assert paper < 0.8


def test_pyramid_distance_is_documented_level_mean():
    """The distance is the level-weighted mean of segment t-norm distances."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier(pyramid=(1, 2), level_weights=[1.0, 3.0]).fit(X, y)
    motion = X[0]
    halves = [motion[:40], motion[40:]]
    tmpl = {}
    for k in (0, 1):
        idx = np.flatnonzero(y == k)
        tmpl[k] = [
            np.mean([_rho(X[i]) for i in idx], axis=0),
            np.mean([_rho(X[i][:40]) for i in idx], axis=0),
            np.mean([_rho(X[i][40:]) for i in idx], axis=0),
        ]
    for k in (0, 1):
        d1 = np.linalg.norm(_rho(motion) - tmpl[k][0])
        d2 = np.mean(
            [
                np.linalg.norm(_rho(h) - t)
                for h, t in zip(halves, tmpl[k][1:], strict=True)
            ]
        )
        assert clf.transform([motion])[0, k] == pytest.approx(0.25 * d1 + 0.75 * d2)


def test_measure_combination_averages_measures():
    """measure=('spearman', 'kendall') averages the two t-norm distances."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier(measure=("spearman", "kendall")).fit(X, y)
    S = np.array([_rho(m) for m in X])
    K = kendall_matrix(X)
    tS = np.array([S[y == k].mean(0) for k in (0, 1)])
    tK = np.array([K[y == k].mean(0) for k in (0, 1)])
    expected = (tnorm_distances(S, tS) + tnorm_distances(K, tK)) / 2
    np.testing.assert_allclose(clf.transform(X), expected, atol=1e-10)


@pytest.mark.parametrize("metric", ["log_euclidean", "riemann"])
def test_spd_metric_templates_are_frechet_means(metric):
    """SPD metrics use Frechet means of shrunk matrices as templates."""
    X, y = _dataset(n_per_class=3)
    clf = CopulaTemplateClassifier(metric=metric, shrinkage=0.2).fit(X, y)
    S = shrink(np.array([_rho(m) for m in X]), 0.2)
    mean = log_euclidean_mean if metric == "log_euclidean" else riemann_mean
    for k in (0, 1):
        np.testing.assert_allclose(clf.templates_[k], mean(S[y == k]), atol=1e-8)
    if metric == "riemann":
        np.testing.assert_allclose(
            clf.transform(X), riemann_distances(S, clf.templates_), atol=1e-8
        )


def test_spd_default_shrinkage_is_documented():
    """shrinkage=None is 0.1 for SPD metrics and 0 for the t-norm."""
    X, y = _dataset(n_per_class=2)
    spd = CopulaTemplateClassifier(metric="log_euclidean").fit(X, y)
    S = shrink(np.array([_rho(m) for m in X[:2]]), 0.1)
    np.testing.assert_allclose(spd.templates_[0], log_euclidean_mean(S), atol=1e-8)
    paper = CopulaTemplateClassifier().fit(X, y)
    np.testing.assert_allclose(
        paper.templates_[0], np.mean([_rho(m) for m in X[:2]], 0)
    )


def test_marginals_recognise_amplitude_difference():
    """Same copula, different marginals: only the marginal term separates them."""
    rng = np.random.default_rng(3)
    base = [rng.normal(size=(60, 3)).cumsum(0) for _ in range(12)]
    X = [b if i % 2 == 0 else 3.0 * b + 20.0 for i, b in enumerate(base)]
    y = np.arange(12) % 2
    clf = CopulaTemplateClassifier(marginals="quantiles", n_quantiles=3)
    clf.fit(X[:6], y[:6])
    assert clf.score(X[6:], y[6:]) == 1.0
    assert clf.marginal_scale_.shape == (3,)
    assert np.all(clf.distance_scales_ > 0)


def test_marginal_weight_zero_is_scaled_dependence():
    """With marginal_weight=0 the distance is the dependence distance over its scale."""
    X, y = _dataset()
    a = CopulaTemplateClassifier(marginals="quantiles", marginal_weight=0.0).fit(X, y)
    b = CopulaTemplateClassifier().fit(X, y)
    np.testing.assert_allclose(a.transform(X), b.transform(X) / a.distance_scales_[0])


def test_learned_alpha_rejects_unseen_class():
    """alpha='learned' accepts known classes and rejects a class never trained."""
    X, y = _dataset(n_per_class=8, labels=(0, 1))
    rng = np.random.default_rng(9)
    walks = [rng.normal(size=(80, 3)).cumsum(axis=0) for _ in range(8)]
    unseen = [
        np.column_stack([w[:, 0], w[:, 1], w[:, 0] + 0.2 * w[:, 2]]) for w in walks
    ]
    clf = CopulaTemplateClassifier(
        pyramid=(1, 2), alpha="learned", threshold_quantile=1.0
    )
    clf.fit(X, y)
    Xte, yte = _dataset(n_per_class=8, seed=4)
    assert np.mean(clf.predict(Xte) == yte) >= 0.8
    assert np.mean(clf.predict(unseen) == clf.unknown_label_) >= 0.8


def test_learned_alpha_leave_one_out_rule():
    """Learned thresholds are quantiles of leave-one-out template distances."""
    X, y = _dataset(n_per_class=5)
    X, y = X[:9], y[:9]  # class 0 has five motions, class 1 four
    clf = CopulaTemplateClassifier(alpha="learned", threshold_quantile=0.5).fit(X, y)
    S = np.array([_rho(m) for m in X])
    loo = {}
    for k in (0, 1):
        idx = np.flatnonzero(y == k)
        loo[k] = [np.linalg.norm(S[i] - S[idx[idx != i]].mean(0)) for i in idx]
    assert clf.thresholds_[0] == pytest.approx(np.quantile(loo[0], 0.5))
    pooled = np.quantile(loo[0] + loo[1], 0.5)
    assert clf.thresholds_[1] == pytest.approx(pooled)


def test_learned_alpha_single_motion_fallback():
    """With one motion per class the threshold is the nearest-template distance."""
    X, y = _dataset(n_per_class=1, labels=(0, 1))
    X.append(np.random.default_rng(0).normal(size=(80, 3)))
    y = np.append(y, 2)
    clf = CopulaTemplateClassifier(alpha="learned").fit(X, y)
    between = tnorm_distances(clf.templates_, clf.templates_)
    np.fill_diagonal(between, np.inf)
    np.testing.assert_allclose(clf.thresholds_, between.min(axis=1))


def test_numeric_alpha_with_extensions_raises():
    """eq. 11 is refused for SPD metrics and marginals, with the way out named."""
    X, y = _dataset()
    with pytest.raises(ValueError, match="alpha='learned'"):
        CopulaTemplateClassifier(alpha=10, metric="riemann").fit(X, y)
    with pytest.raises(ValueError, match="alpha='learned'"):
        CopulaTemplateClassifier(alpha=10, marginals="quantiles").fit(X, y)


def test_pyramid_alpha_thresholds_combine_eq11():
    """A numeric alpha with a pyramid combines eq. 11 like the distances."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier(pyramid=(1, 2), alpha=10).fit(X, y)
    P = clf.block_templates_
    expected = (
        0.5 * np.abs(P[0]).sum((1, 2)) / 10
        + 0.25 * (np.abs(P[1]).sum((1, 2)) + np.abs(P[2]).sum((1, 2))) / 10
    )
    np.testing.assert_allclose(clf.thresholds_, expected)


@pytest.mark.parametrize(
    ("params", "match"),
    [
        ({"pyramid": (0, 2)}, "pyramid must be"),
        ({"pyramid": (1, 2), "level_weights": [1.0]}, "level_weights must hold 2"),
        ({"measure": ("spearman", "spearman")}, "distinct names"),
        ({"metric": "cosine"}, "'metric' parameter"),
        ({"shrinkage": 2.0}, "'shrinkage' parameter"),
        ({"alpha": "learnt"}, "'alpha' parameter"),
        ({"marginals": "moments"}, "'marginals' parameter"),
        ({"velocity": 1}, "'velocity' parameter"),
    ],
)
def test_bad_extension_parameters_raise(params, match):
    """Bad extension parameters are refused at fit, naming the parameter."""
    X, y = _dataset(n_per_class=2)
    with pytest.raises(ValueError, match=match):
        CopulaTemplateClassifier(**params).fit(X, y)


def test_pyramid_too_deep_for_short_motions_raises():
    """A level with fewer than two frames per segment is refused clearly."""
    X, y = _dataset(n_per_class=2)
    with pytest.raises(
        ValueError, match="pyramid level 64 needs motions of at least 128"
    ):
        CopulaTemplateClassifier(pyramid=(1, 64)).fit(X, y)


def test_n_jobs_same_as_serial_with_pyramid_and_marginals():
    """Parallel block computation gives the same distances."""
    X, y = _dataset(n_per_class=4)
    params = {"pyramid": (1, 2, 4), "marginals": "quantiles"}
    a = CopulaTemplateClassifier(**params).fit(X, y).transform(X)
    b = CopulaTemplateClassifier(n_jobs=2, **params).fit(X, y).transform(X)
    np.testing.assert_allclose(a, b)


def test_time_channel_templates_hold_trends():
    """time_channel adds a last row of rank correlations with time."""
    X, y = _dataset(n_per_class=2)
    clf = CopulaTemplateClassifier(time_channel=True).fit(X, y)
    assert clf.templates_.shape == (2, 4, 4)
    trend = np.mean(
        [spearmanr(X[i][:, 0], np.arange(len(X[i]))).statistic for i in (0, 1)]
    )
    assert clf.templates_[0, 3, 0] == pytest.approx(trend, abs=1e-12)


def test_velocity_templates_hold_position_velocity_copula():
    """velocity doubles the channels; the template mixes positions and diffs."""
    X, y = _dataset(n_per_class=2)
    clf = CopulaTemplateClassifier(velocity=True).fit(X, y)
    assert clf.templates_.shape == (2, 6, 6)
    rho = np.mean(
        [spearmanr(X[i][1:, 0], np.diff(X[i][:, 2])).statistic for i in (0, 1)]
    )
    assert clf.templates_[0, 0, 5] == pytest.approx(rho, abs=1e-12)
