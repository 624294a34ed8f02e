"""Tests of the pieces beyond the paper: matrix stacks, nearest template, fusion."""

import warnings

import numpy as np
import pytest
from scipy.stats import spearmanr
from sklearn.model_selection import GridSearchCV
from sklearn.pipeline import make_pipeline

from skcopula import (
    CopulaMatrices,
    CopulaTemplateClassifier,
    DistanceFusion,
    MarginalQuantiles,
    NearestTemplate,
    pyramid_weights,
)
from skcopula.dependence import kendall_matrix
from skcopula.distances import (
    METRICS,
    log_euclidean_mean,
    riemann_distances,
    riemann_mean,
    shrink,
    tnorm_distances,
)
from skcopula.exceptions import DegenerateModelWarning
from skcopula.nearest import template_leave_one_out_distances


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


def _pyramid(levels=(1, 2), level_weights=None, **matrix_params):
    return make_pipeline(
        CopulaMatrices(pyramid=levels, **matrix_params),
        NearestTemplate(block_weights=pyramid_weights(levels, level_weights)),
    )


def test_pyramid_separates_what_the_global_matrix_cannot():
    """Classes that differ only in phase order need the pyramid."""
    X, y = _dataset()
    Xte, yte = _dataset(seed=1)
    paper = CopulaTemplateClassifier().fit(X, y).score(Xte, yte)
    assert _pyramid().fit(X, y).score(Xte, yte) == 1.0
    assert paper < 0.8


def test_pyramid_distance_is_documented_level_mean():
    """The distance is the level-weighted mean of segment t-norm distances."""
    X, y = _dataset()
    pipe = _pyramid(level_weights=[1.0, 3.0]).fit(X, y)
    motion = X[0]
    halves = [motion[:40], motion[40:]]
    for k in (0, 1):
        idx = np.flatnonzero(y == k)
        tmpl = [
            np.mean([_rho(X[i]) for i in idx], axis=0),
            np.mean([_rho(X[i][:40]) for i in idx], axis=0),
            np.mean([_rho(X[i][40:]) for i in idx], axis=0),
        ]
        d1 = np.linalg.norm(_rho(motion) - tmpl[0])
        d2 = np.mean(
            [np.linalg.norm(_rho(h) - t) for h, t in zip(halves, tmpl[1:], strict=True)]
        )
        assert pipe.transform([motion])[0, k] == pytest.approx(0.25 * d1 + 0.75 * d2)


def test_pyramid_weights_follow_level_semantics():
    """Each level's segments share its weight, measures share a segment's."""
    np.testing.assert_allclose(
        pyramid_weights((1, 2, 4)), [1 / 3, 1 / 6, 1 / 6] + [1 / 12] * 4
    )
    np.testing.assert_allclose(
        pyramid_weights((1, 2), [1.0, 3.0], n_measures=2),
        [0.125, 0.125] + [0.1875] * 4,
    )
    with pytest.raises(ValueError, match="level_weights must be 2"):
        pyramid_weights((1, 2), [1.0])
    with pytest.raises(ValueError, match="n_measures must be"):
        pyramid_weights((1,), n_measures=0)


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


def test_measure_combination_averages_measures():
    """Two measures with equal block weights average the two t-norm distances."""
    X, y = _dataset()
    pipe = make_pipeline(
        CopulaMatrices(("spearman", "kendall")),
        NearestTemplate(block_weights=pyramid_weights((1,), n_measures=2)),
    ).fit(X, y)
    S = np.array([_rho(m) for m in X])
    K = kendall_matrix(X)
    tS = np.array([S[y == k].mean(0) for k in (0, 1)])
    tK = np.array([K[y == k].mean(0) for k in (0, 1)])
    expected = (tnorm_distances(S, tS) + tnorm_distances(K, tK)) / 2
    np.testing.assert_allclose(pipe.transform(X), expected, atol=1e-10)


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


def test_fusion_is_sum_of_scaled_distances():
    """DistanceFusion adds each member's distance over its mean training distance."""
    X, y = _dataset()
    dep = make_pipeline(CopulaMatrices(), NearestTemplate())
    marg = make_pipeline(MarginalQuantiles(n_quantiles=3), NearestTemplate("minkowski"))
    fusion = DistanceFusion([("d", dep), ("m", marg)], weights=[1.0, 0.5]).fit(X, y)
    a = dep.fit(X, y).transform(X)
    b = marg.fit(X, y).transform(X)
    np.testing.assert_allclose(fusion.scales_, [a.mean(), b.mean()])
    np.testing.assert_allclose(fusion.transform(X), a / a.mean() + 0.5 * b / b.mean())


def test_fusion_weight_zero_is_scaled_dependence():
    """With the marginal weight 0 the distance is the dependence distance over its scale."""
    X, y = _dataset()
    dep = make_pipeline(CopulaMatrices(), NearestTemplate())
    marg = make_pipeline(MarginalQuantiles(), NearestTemplate("minkowski"))
    fusion = DistanceFusion([("d", dep), ("m", marg)], weights=[1.0, 0.0]).fit(X, y)
    paper = CopulaTemplateClassifier().fit(X, y)
    np.testing.assert_allclose(
        fusion.transform(X), paper.transform(X) / fusion.scales_[0]
    )


def test_fusion_refuses_members_with_other_classes():
    """Members must learn the same classes; duplicate names are refused."""
    X, y = _dataset()
    nt = make_pipeline(CopulaMatrices(), NearestTemplate())
    with pytest.raises(ValueError, match="distinct names"):
        DistanceFusion([("a", nt), ("a", nt)]).fit(X, y)
    with pytest.raises(ValueError, match="weights must be 2"):
        DistanceFusion([("a", nt), ("b", nt)], weights=[1.0]).fit(X, y)


def _brute_loo(values, y, w, metric, t, block_weights):
    """Leave-one-out distances by rebuilding every template."""
    mean, distance = METRICS[metric]
    out = np.full(len(y), np.inf)
    for i in range(len(y)):
        rest = np.flatnonzero((y == y[i]) & (np.arange(len(y)) != i) & (w > 0))
        if rest.size == 0:
            continue
        template = np.stack(
            [mean(values[rest, b], w[rest]) for b in range(values.shape[1])]
        )
        out[i] = distance(values[i : i + 1], template[None], t, block_weights)[0, 0]
    return out


@pytest.mark.parametrize(
    ("metric", "t"),
    [("tnorm", 2.0), ("tnorm", 1.0), ("tnorm", np.inf), ("minkowski", 3.0)],
)
def test_leave_one_out_closed_form_equals_brute_force(metric, t):
    """The closed-form leave-one-out distances equal rebuilding every template."""
    X, y = _dataset(n_per_class=5, labels=(0, 1, 2))
    y = y[:-4]  # class 2 keeps one motion: inf
    X = X[:-4]
    w = np.random.default_rng(0).uniform(0.5, 2.0, size=len(y))
    M = CopulaMatrices(pyramid=(1, 2)).fit_transform(X)
    nt = NearestTemplate(metric, t=t, block_weights=pyramid_weights((1, 2)))
    nt.fit(M, y, sample_weight=w)
    got = nt.leave_one_out_distances(M, y, sample_weight=w)
    expected = _brute_loo(M, y, w, metric, t, nt.block_weights_)
    np.testing.assert_allclose(got, expected, rtol=1e-10)
    assert np.isinf(got[y == 2]).all()


def test_leave_one_out_frechet_rebuilds_templates():
    """Under an SPD metric the leave-one-out templates are Frechet means of the rest."""
    X, y = _dataset(n_per_class=3)
    M = CopulaMatrices(shrinkage=0.2).fit_transform(X)[:, np.newaxis]
    nt = NearestTemplate("riemann").fit(M, y)
    expected = _brute_loo(M, y, np.ones(len(y)), "riemann", 2.0, nt.block_weights_)
    np.testing.assert_allclose(nt.leave_one_out_distances(M, y), expected, rtol=1e-8)


def test_classifier_leave_one_out_equals_brute_force():
    """The paper's classifier's leave-one-out distances rebuild eq. 9 without the motion."""
    X, y = _dataset(n_per_class=4)
    clf = CopulaTemplateClassifier(t=3.0).fit(X, y)
    S = np.array([_rho(m) for m in X])
    expected = [
        tnorm_distances(S[i], S[(y == y[i]) & (np.arange(len(y)) != i)].mean(0), 3.0)[
            0, 0
        ]
        for i in range(len(y))
    ]
    np.testing.assert_allclose(clf.leave_one_out_distances(X, y), expected)


def test_fusion_leave_one_out_through_pipelines():
    """A fusion's leave-one-out is the scaled sum of its members' (through pipe[:-1])."""
    X, y = _dataset()
    dep = make_pipeline(CopulaMatrices(), NearestTemplate())
    marg = make_pipeline(MarginalQuantiles(), NearestTemplate("minkowski"))
    fusion = DistanceFusion([("d", dep), ("m", marg)]).fit(X, y)
    parts = [
        template_leave_one_out_distances(est, X, y) / s
        for est, s in zip(fusion.estimators_, fusion.scales_, strict=True)
    ]
    np.testing.assert_allclose(fusion.leave_one_out_distances(X, y), sum(parts))


def test_template_leave_one_out_through_nested_pipeline_and_search():
    """A template estimator inside a nested Pipeline or a fitted search gives its own."""
    X, y = _dataset()
    flat = make_pipeline(CopulaMatrices(), NearestTemplate()).fit(X, y)
    expected = template_leave_one_out_distances(flat, X, y)
    nested = make_pipeline(
        "passthrough", make_pipeline(CopulaMatrices(), NearestTemplate())
    ).fit(X, y)
    np.testing.assert_array_equal(
        template_leave_one_out_distances(nested, X, y), expected
    )
    search = GridSearchCV(
        make_pipeline(CopulaMatrices(), NearestTemplate()),
        {"nearesttemplate__t": [2.0]},
        cv=2,
    ).fit(X, y)
    np.testing.assert_array_equal(
        template_leave_one_out_distances(search, X, y), expected
    )


def test_template_leave_one_out_refuses_estimator_without_templates():
    """An estimator without leave_one_out_distances is named in a TypeError."""
    from sklearn.linear_model import LogisticRegression

    X = np.random.default_rng(0).normal(size=(6, 2))
    model = make_pipeline("passthrough", LogisticRegression()).fit(
        X, [0, 0, 0, 1, 1, 1]
    )
    with pytest.raises(TypeError, match="got LogisticRegression"):
        template_leave_one_out_distances(model, X, [0, 0, 0, 1, 1, 1])


def test_leave_one_out_refuses_unknown_labels():
    """Labels that are not classes of the fitted estimator are refused."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier().fit(X, y)
    with pytest.raises(ValueError, match="not classes of the fitted"):
        clf.leave_one_out_distances(X, np.where(y == 0, 5, y))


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


@pytest.mark.parametrize(
    ("estimator", "match"),
    [
        (NearestTemplate("cosine"), "'metric' parameter"),
        (NearestTemplate(t=0.5), "'t' parameter"),
        (NearestTemplate(block_weights=[1.0]), "block_weights must be 3"),
        (NearestTemplate(block_weights=[1.0, -1.0, 1.0]), "block_weights must be 3"),
    ],
)
def test_bad_nearest_template_parameters_raise(estimator, match):
    """Bad NearestTemplate parameters are refused at fit, naming the parameter."""
    X, y = _dataset(n_per_class=2)
    M = CopulaMatrices(pyramid=(1, 2)).fit_transform(X)
    with pytest.raises(ValueError, match=match):
        estimator.fit(M, y)


def test_nearest_template_refuses_other_block_shapes():
    """Stacks of another block shape than in fit are refused at predict."""
    X, y = _dataset(n_per_class=2)
    M = CopulaMatrices(pyramid=(1, 2)).fit_transform(X)
    nt = NearestTemplate().fit(M, y)
    with pytest.raises(ValueError, match="blocks of shape"):
        nt.predict(M[:, :, :2, :2])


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
