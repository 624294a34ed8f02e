"""Tests of the nearest template: NearestTemplate, leave-one-out."""

import numpy as np
import pytest
from _phase_motions import dataset as _dataset
from _phase_motions import pyramid as _pyramid
from _phase_motions import rho as _rho
from sklearn.model_selection import GridSearchCV
from sklearn.pipeline import make_pipeline

from skcopula import (
    CopulaMatrices,
    CopulaTemplateClassifier,
    NearestTemplate,
    pyramid_weights,
)
from skcopula.dependence import kendall_matrix
from skcopula.distances import METRICS, tnorm_distances
from skcopula.nearest import template_leave_one_out_distances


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


@pytest.mark.parametrize("fitted_form", ["3-D", "4-D"])
def test_nearest_template_takes_one_block_in_either_form(fitted_form):
    """Fitted on one block as (n, d, d) or (n, 1, d, d), it gives the same
    distances for the other form (0.2.0's CopulaMatrices gave the second)."""
    X, y = _dataset(n_per_class=3)
    M = CopulaMatrices().fit_transform(X)
    forms = {"3-D": M, "4-D": M[:, np.newaxis]}
    other = forms["4-D" if fitted_form == "3-D" else "3-D"]
    nt = NearestTemplate().fit(forms[fitted_form], y)
    expected = nt.transform(forms[fitted_form])
    np.testing.assert_array_equal(nt.transform(other), expected)
    np.testing.assert_array_equal(
        nt.leave_one_out_distances(other, y),
        nt.leave_one_out_distances(forms[fitted_form], y),
    )
    # a block of another shape in the other form is still refused
    with pytest.raises(ValueError, match=r"X has \d features, but NearestTemplate"):
        nt.predict(other[..., :2, :2])
