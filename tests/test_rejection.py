"""Tests of the open-set rejection piece, OpenSetClassifier."""

import numpy as np
import pytest
from sklearn.base import BaseEstimator, ClassifierMixin, TransformerMixin, clone
from sklearn.linear_model import LogisticRegression, RidgeClassifier
from sklearn.model_selection import StratifiedKFold
from sklearn.pipeline import Pipeline, make_pipeline
from sklearn.utils._param_validation import InvalidParameterError

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula._covariance import SharedCovariance
from skcopula.datasets import make_hand_motions
from skcopula.recognizer import CopulaRecognizer
from skcopula.rejection import OpenSetClassifier

# --------------------------------------------------------------------------
# Helpers


class CentroidDistances(ClassifierMixin, BaseEstimator):
    """Nearest weighted centroid of 2-D rows; ``transform`` gives the distances."""

    def fit(self, X, y, sample_weight=None):
        X = np.asarray(X, dtype=float)
        self.classes_, y_enc = np.unique(y, return_inverse=True)
        w = np.ones(len(X)) if sample_weight is None else np.asarray(sample_weight)
        self.centroids_ = np.array(
            [np.average(X[y_enc == k], axis=0, weights=w[y_enc == k])
             for k in range(self.classes_.size)]
        )  # fmt: skip
        return self

    def transform(self, X):
        X = np.asarray(X, dtype=float)
        return np.linalg.norm(X[:, None, :] - self.centroids_[None], axis=2)

    def predict(self, X):
        return self.classes_[self.transform(X).argmin(axis=1)]


class CentroidTemplates(CentroidDistances):
    """CentroidDistances with the template protocol.

    ``leave_one_out_distances`` is the distance of every training row to its
    class centroid rebuilt without it (closed form), ``inf`` for a class of
    one row.
    """

    def leave_one_out_distances(self, Z, y, sample_weight=None):
        Z = np.asarray(Z, dtype=float)
        y_enc = np.searchsorted(self.classes_, y)
        w = np.ones(len(Z)) if sample_weight is None else np.asarray(sample_weight)
        out = np.full(len(Z), np.inf)
        for k in range(self.classes_.size):
            idx = np.flatnonzero(y_enc == k)
            total = w[idx].sum()
            for i in idx:
                if total - w[i] <= 0:
                    continue
                rest = (total * self.centroids_[k] - w[i] * Z[i]) / (total - w[i])
                out[i] = np.linalg.norm(Z[i] - rest)
        return out


class Scale(TransformerMixin, BaseEstimator):
    """Multiply rows by a constant (a step before the final estimator)."""

    def __init__(self, factor=2.0):
        self.factor = factor

    def fit(self, X, y=None):
        return self

    def transform(self, X):
        return np.asarray(X, dtype=float) * self.factor


class BruteForceLOOCopula(CopulaTemplateClassifier):
    """The paper's classifier with leave-one-out distances by refitting."""

    def leave_one_out_distances(self, Z, y, sample_weight=None):
        Z, y = np.asanyarray(Z), np.asarray(y)  # keep the time-major mark
        out = np.full(len(Z), np.inf)
        for i in range(len(Z)):
            rest = np.arange(len(Z)) != i
            if not np.any(y[rest] == y[i]):
                continue
            model = clone(self).fit(Z[rest], y[rest])
            k = np.searchsorted(model.classes_, y[i])
            out[i] = model.transform(Z[i : i + 1])[0, k]
        return out


def _blobs(sizes, seed=0, spread=1.0):
    """Gaussian blobs in 3-D, centres 8 apart, ``sizes[k]`` rows of class k."""
    rng = np.random.default_rng(seed)
    X = np.concatenate(
        [rng.normal(8.0 * k, spread, size=(n, 3)) for k, n in enumerate(sizes)]
    )
    return X, np.repeat(np.arange(len(sizes)), sizes)


def _brute_loo(X, y):
    """Distance of every row to its class mean without it (the definition)."""
    out = np.full(len(X), np.inf)
    for i in range(len(X)):
        others = (y == y[i]) & (np.arange(len(X)) != i)
        if others.any():
            out[i] = np.linalg.norm(X[i] - X[others].mean(axis=0))
    return out


def _rule(held_out, y, rate, min_class_size=5):
    """The documented threshold rule, with numpy's median and quantile."""
    o = min(0.0, held_out[np.isfinite(held_out)].min())
    ok = np.isfinite(held_out)
    above, labels = held_out[ok] - o, y[ok]
    scales = np.array(
        [
            np.median(above[labels == k])
            if np.sum(labels == k) >= min_class_size
            else np.median(above)
            for k in np.unique(y)
        ]
    )
    q = np.quantile(above / scales[labels], 1.0 - rate, method="weibull")
    return o + q * scales


@pytest.fixture(scope="module")
def grasps():
    X, y = make_hand_motions("grasp", n_subjects=1, random_state=0, return_X_y=True)
    return LowPassResampler(n_points=15).fit_transform(X), y


# --------------------------------------------------------------------------
# Thresholds


def test_open_set_leave_one_out_thresholds_known_answer():
    """Thresholds: pooled quantile of LOO distances over class medians, times them."""
    X, y = _blobs([12, 9, 3])
    clf = OpenSetClassifier(CentroidTemplates(), reject_rate=0.1).fit(X, y)
    loo = _brute_loo(X, y)
    np.testing.assert_allclose(clf.held_out_scores_, loo)
    medians = [np.median(loo[y == 0]), np.median(loo[y == 1]), np.median(loo)]
    np.testing.assert_allclose(clf.class_scales_, medians)
    normalised = loo / np.asarray(medians)[y]
    np.testing.assert_allclose(
        clf.thresholds_,
        np.quantile(normalised, 0.9, method="weibull") * np.asarray(medians),
    )
    assert clf.threshold_sources_.tolist() == ["class", "class", "pooled"]
    assert clf.score_offset_ == 0.0


def test_open_set_rejects_stated_fraction_of_held_out_scores():
    """The held-out scores above their class threshold are the stated fraction."""
    X, y = _blobs([40, 30, 20])
    clf = OpenSetClassifier(CentroidTemplates(), reject_rate=0.1).fit(X, y)
    above = clf.held_out_scores_ > clf.thresholds_[y]
    assert above.mean() == pytest.approx(0.1, abs=1.5 / 90)


def test_open_set_min_class_size_pools_small_classes():
    """A class below min_class_size is scaled by the pooled median."""
    X, y = _blobs([12, 9, 3])
    clf = OpenSetClassifier(CentroidTemplates(), min_class_size=10).fit(X, y)
    loo = _brute_loo(X, y)
    np.testing.assert_allclose(clf.thresholds_, _rule(loo, y, 0.05, 10))
    assert clf.threshold_sources_.tolist() == ["class", "pooled", "pooled"]
    everything = OpenSetClassifier(CentroidTemplates(), min_class_size=100).fit(X, y)
    np.testing.assert_allclose(
        everything.thresholds_, np.quantile(loo, 0.95, method="weibull")
    )


def test_open_set_class_of_one_motion_has_no_held_out_score():
    """A class of one motion gets NaN held-out scores and the pooled scale."""
    X, y = _blobs([10, 8, 1])
    clf = OpenSetClassifier(CentroidTemplates()).fit(X, y)
    assert np.isnan(clf.held_out_scores_[-1])
    loo = _brute_loo(X, y)
    ok = np.isfinite(loo)
    np.testing.assert_allclose(clf.class_scales_[2], np.median(loo[ok]))
    expected = _rule(np.where(ok, loo, np.nan), y, 0.05)
    np.testing.assert_allclose(clf.thresholds_, expected)


def test_open_set_pipeline_transforms_before_leave_one_out():
    """Through a Pipeline the LOO distances are taken on the transformed motions."""
    X, y = _blobs([10, 10])
    clf = OpenSetClassifier(make_pipeline(Scale(3.0), CentroidTemplates())).fit(X, y)
    np.testing.assert_allclose(clf.held_out_scores_, _brute_loo(3.0 * X, y))
    plain = OpenSetClassifier(CentroidTemplates()).fit(X, y)
    np.testing.assert_allclose(clf.thresholds_, 3.0 * plain.thresholds_)


def test_open_set_nested_pipeline_skips_passthrough_steps():
    """Passthrough and None steps pass the motions on; nested Pipelines are entered."""
    X, y = _blobs([10, 10])
    inner = Pipeline([("skip", None), ("templates", CentroidTemplates())])
    pipe = Pipeline([("scale", Scale(3.0)), ("pass", "passthrough"), ("inner", inner)])
    clf = OpenSetClassifier(pipe).fit(X, y)
    np.testing.assert_allclose(clf.held_out_scores_, _brute_loo(3.0 * X, y))


def test_open_set_sample_weight_reaches_template_and_held_out():
    """Weights shape the template; a motion of zero weight has no held-out score."""
    X, y = _blobs([8, 8])
    w = np.ones(16)
    w[0] = 0.0
    clf = OpenSetClassifier(CentroidTemplates()).fit(X, y, sample_weight=w)
    np.testing.assert_allclose(clf.estimator_.centroids_[0], X[1:8].mean(axis=0))
    assert np.isnan(clf.held_out_scores_[0])
    assert np.isfinite(clf.held_out_scores_[1:]).all()


def test_open_set_inner_cv_scores_known_answer():
    """Without LOO distances: minus the true class's decision in a stratified CV."""
    X, y = _blobs([15, 12, 10], spread=3.0)
    clf = OpenSetClassifier(RidgeClassifier(), cv=4, threshold_rule="scale")
    clf.fit(X, y)
    expected = np.empty(len(y))
    for train, test in StratifiedKFold(4).split(X, y):
        decision = RidgeClassifier().fit(X[train], y[train]).decision_function(X[test])
        expected[test] = -decision[np.arange(test.size), y[test]]
    np.testing.assert_allclose(clf.held_out_scores_, expected)
    assert clf.score_offset_ == pytest.approx(min(0.0, expected.min()))
    np.testing.assert_allclose(clf.thresholds_, _rule(expected, y, 0.05))


def test_open_set_inner_cv_folds_capped_by_smallest_class():
    """The inner CV has min(cv, smallest class) folds."""
    X, y = _blobs([12, 3], spread=3.0)
    clf = OpenSetClassifier(LogisticRegression(), cv=10).fit(X, y)
    expected = np.empty(len(y))
    for train, test in StratifiedKFold(3).split(X, y):
        d = LogisticRegression().fit(X[train], y[train]).decision_function(X[test])
        expected[test] = np.where(y[test] == 1, -d, d)
    np.testing.assert_allclose(clf.held_out_scores_, expected)


def test_open_set_binary_decision_expanded_to_two_columns():
    """With two classes the (n,) decision gives the scores of both classes."""
    X, y = _blobs([20, 20], spread=2.0)
    clf = OpenSetClassifier(LogisticRegression(), reject_rate=0.2).fit(X, y)
    d = clf.decision_function(X)
    least = np.minimum(d, -d)
    nearest = (d > 0).astype(int)
    expected = least > clf.thresholds_[nearest]
    np.testing.assert_array_equal(clf.predict(X) == -1, expected)


def test_open_set_distances_without_leave_one_out_use_inner_cv():
    """A template classifier without LOO distances: its distances in an inner CV."""
    X, y = _blobs([9, 9, 9], spread=3.0)
    clf = OpenSetClassifier(CentroidDistances(), cv=3).fit(X, y)
    expected = np.empty(len(y))
    for train, test in StratifiedKFold(3).split(X, y):
        model = CentroidTemplates().fit(X[train], y[train])
        expected[test] = model.transform(X[test])[np.arange(test.size), y[test]]
    np.testing.assert_allclose(clf.held_out_scores_, expected)
    assert clf.score_offset_ == 0.0


@pytest.mark.slow
@pytest.mark.skipif(
    not hasattr(CopulaTemplateClassifier, "leave_one_out_distances"),
    reason="the paper's classifier has no leave-one-out distances yet",
)
def test_open_set_uses_the_paper_classifier_leave_one_out(grasps):
    """Over the paper's classifier the held-out scores are its LOO distances."""
    X, y = grasps
    clf = OpenSetClassifier(CopulaTemplateClassifier()).fit(X, y)
    expected = CopulaTemplateClassifier().fit(X, y).leave_one_out_distances(X, y)
    np.testing.assert_allclose(
        clf.held_out_scores_, np.where(np.isfinite(expected), expected, np.nan)
    )
    brute = OpenSetClassifier(BruteForceLOOCopula()).fit(X, y)
    np.testing.assert_allclose(clf.held_out_scores_, brute.held_out_scores_)


def test_open_set_one_motion_per_class_nearest_other_template(grasps):
    """One motion per class: the distance to the nearest other template (eq. 10)."""
    X, y = grasps
    first = np.array([np.flatnonzero(y == c)[0] for c in np.unique(y)])
    new = OpenSetClassifier(CopulaTemplateClassifier()).fit(X[first], y[first])
    templates = new.estimator_.templates_
    between = np.sqrt(((templates[:, None] - templates[None]) ** 2).sum(axis=(2, 3)))
    np.fill_diagonal(between, np.inf)
    np.testing.assert_allclose(new.thresholds_, between.min(axis=1))
    assert set(new.threshold_sources_) == {"nearest_other"}


def test_open_set_leave_one_out_of_the_paper_classifier(grasps):
    """Over the paper's classifier, the pooled threshold is the LOO distances' quantile."""
    X, y = grasps
    keep = np.concatenate(
        [np.flatnonzero(y == c)[: 3 + i % 2] for i, c in enumerate(np.unique(y))]
    )
    X, y = X[keep], y[keep]
    clf = OpenSetClassifier(BruteForceLOOCopula(), reject_rate=0.05).fit(X, y)
    loo = np.empty(len(y))
    for i in range(len(y)):
        rest = np.arange(len(y)) != i
        model = CopulaTemplateClassifier().fit(X[rest], y[rest])
        loo[i] = model.transform(X[i : i + 1])[0, np.searchsorted(model.classes_, y[i])]
    np.testing.assert_allclose(clf.held_out_scores_, loo)
    np.testing.assert_allclose(
        clf.thresholds_, np.quantile(loo, 0.95, method="weibull")
    )


def test_open_set_one_motion_per_class_plain_classifier():
    """The fallback for any classifier: least score to any other class."""
    X, y = _blobs([1, 1, 1])
    clf = OpenSetClassifier(RidgeClassifier()).fit(X, y)
    S = -clf.decision_function(X)
    np.fill_diagonal(S, np.inf)
    np.testing.assert_allclose(clf.thresholds_, S.min(axis=1))
    assert np.isnan(clf.held_out_scores_).all()


# --------------------------------------------------------------------------
# Predictions and scores


def test_open_set_reject_rate_zero_rejects_nothing(grasps):
    """reject_rate=0: inf thresholds and exactly the closed-set predictions."""
    X, y = grasps
    clf = OpenSetClassifier(CopulaTemplateClassifier(), reject_rate=0).fit(X, y)
    assert np.isinf(clf.thresholds_).all()
    assert np.isfinite(clf.unknown_score(X)).all()
    closed = CopulaTemplateClassifier().fit(X, y)
    np.testing.assert_array_equal(clf.predict(X), closed.predict(X))
    assert clf.score(X, y) == closed.score(X, y)


def test_open_set_rejects_about_the_stated_rate():
    """New motions of known classes are rejected at about reject_rate."""
    X, y = _blobs([200, 200])
    test_X, _ = _blobs([2000, 2000], seed=1)
    clf = OpenSetClassifier(CentroidTemplates(), reject_rate=0.1).fit(X, y)
    rejected = np.mean(clf.predict(test_X) == -1)
    assert 0.06 < rejected < 0.14


def test_open_set_rejects_far_motions():
    """A motion far from every class is rejected, a typical one is not."""
    X, y = _blobs([30, 30])
    clf = OpenSetClassifier(CentroidTemplates()).fit(X, y)
    np.testing.assert_array_equal(
        clf.predict(np.array([[0.0, 0.0, 0.0], [4.0, 4.0, 40.0]])), [0, -1]
    )


def test_open_set_unknown_score_above_one_iff_rejected():
    """unknown_score > 1 exactly where predict rejects; ratio for distances."""
    X, y = _blobs([30, 30])
    test_X, _ = _blobs([50, 50], seed=3, spread=3.0)
    clf = OpenSetClassifier(CentroidTemplates()).fit(X, y)
    score = clf.unknown_score(test_X)
    np.testing.assert_array_equal(score > 1, clf.predict(test_X) == -1)
    D = clf.transform(test_X)
    k = D.argmin(axis=1)
    np.testing.assert_allclose(score, D.min(axis=1) / clf.thresholds_[k])
    assert clf.score_offset_ == 0.0


def test_open_set_unknown_score_decision_scores_above_one_iff_rejected():
    """With (signed) decision scores the unknown score still crosses 1 at rejection."""
    X, y = _blobs([30, 30, 30], spread=2.0)
    test_X, _ = _blobs([40, 40, 40], seed=4, spread=4.0)
    clf = OpenSetClassifier(RidgeClassifier(), reject_rate=0.2).fit(X, y)
    assert clf.score_offset_ < 0
    score = clf.unknown_score(test_X)
    np.testing.assert_array_equal(score > 1, clf.predict(test_X) == -1)
    assert 0 < np.mean(score > 1) < 1


def test_open_set_string_classes_get_unknown():
    """String classes: 'auto' gives 'unknown'; an explicit label is used."""
    X, y = _blobs([20, 20])
    names = np.array(["fist", "open"])[y]
    clf = OpenSetClassifier(CentroidTemplates()).fit(X, names)
    assert clf.unknown_label_ == "unknown"
    far = np.array([[4.0, 4.0, 40.0]])
    assert clf.predict(far).tolist() == ["unknown"]
    clf = OpenSetClassifier(CentroidTemplates(), unknown_label=0).fit(X, names)
    assert clf.predict(far).tolist() == [0]


def test_open_set_pass_through_methods():
    """decision_function, predict_proba and transform are the wrapped model's."""
    X, y = _blobs([20, 20, 20], spread=2.0)
    clf = OpenSetClassifier(LogisticRegression()).fit(X, y)
    np.testing.assert_allclose(clf.predict_proba(X), clf.estimator_.predict_proba(X))
    np.testing.assert_allclose(
        clf.decision_function(X), clf.estimator_.decision_function(X)
    )
    assert not hasattr(clf, "transform")
    templates = OpenSetClassifier(CentroidTemplates()).fit(X, y)
    assert not hasattr(templates, "predict_proba")
    np.testing.assert_allclose(
        templates.transform(X), templates.estimator_.transform(X)
    )


def test_open_set_set_params_after_fit_changes_nothing():
    """set_params after fit leaves predictions until the next fit."""
    X, y = _blobs([30, 30], spread=2.0)
    clf = OpenSetClassifier(CentroidTemplates(), reject_rate=0.05).fit(X, y)
    before = clf.predict(X)
    clf.set_params(reject_rate=0.5, unknown_label=7)
    np.testing.assert_array_equal(clf.predict(X), before)


def test_open_set_clone_unfitted():
    """clone gives an unfitted copy with the same parameters."""
    clf = OpenSetClassifier(CentroidTemplates(), reject_rate=0.2, cv=3)
    copy = clone(clf)
    assert copy.get_params()["reject_rate"] == 0.2
    assert not hasattr(copy, "thresholds_")


# --------------------------------------------------------------------------
# Errors


@pytest.mark.parametrize("rate", [1.0, -0.1, 1.5])
def test_open_set_reject_rate_out_of_range_raises(rate):
    """reject_rate outside [0, 1) is refused, naming the parameter."""
    X, y = _blobs([5, 5])
    with pytest.raises(InvalidParameterError, match="reject_rate"):
        OpenSetClassifier(CentroidTemplates(), reject_rate=rate).fit(X, y)


def test_open_set_cv_below_two_raises():
    """cv must be at least 2."""
    X, y = _blobs([5, 5])
    with pytest.raises(InvalidParameterError, match="'cv' parameter"):
        OpenSetClassifier(RidgeClassifier(), cv=1).fit(X, y)


def test_open_set_unknown_label_among_classes_raises():
    """An unknown label that is a class is refused."""
    X, y = _blobs([5, 5])
    with pytest.raises(ValueError, match="unknown_label=1 is one of the classes"):
        OpenSetClassifier(CentroidTemplates(), unknown_label=1).fit(X, y)
    with pytest.raises(ValueError, match="unknown_label='b' is one of the classes"):
        OpenSetClassifier(CentroidTemplates(), unknown_label="b").fit(
            X, np.array(["a", "b"])[y]
        )


def test_open_set_auto_unknown_label_avoids_the_classes():
    """'auto' steps aside from a class -1 or 'unknown'; rate 0 allows any label."""
    X, y = _blobs([6, 6])
    clf = OpenSetClassifier(CentroidTemplates()).fit(X, 2 * y - 1)  # {-1, 1}
    assert clf.unknown_label_ == -2
    names = np.array(["unknown", "known"])[y]
    assert OpenSetClassifier(CentroidTemplates()).fit(X, names).unknown_label_ == (
        "unknown_"
    )
    closed = OpenSetClassifier(CentroidTemplates(), reject_rate=0, unknown_label=1)
    np.testing.assert_array_equal(closed.fit(X, y).predict(X), y)


def test_open_set_cv_splitter_is_used():
    """A cross-validation object gives the inner folds as it is."""
    X, y = _blobs([12, 12], spread=3.0)
    cv = StratifiedKFold(3, shuffle=True, random_state=0)
    clf = OpenSetClassifier(RidgeClassifier(), cv=cv).fit(X, y)
    expected = np.empty(len(y))
    for train, test in cv.split(X, y):
        d = RidgeClassifier().fit(X[train], y[train]).decision_function(X[test])
        expected[test] = np.where(y[test] == 1, -d, d)
    np.testing.assert_allclose(clf.held_out_scores_, expected)


def test_open_set_missing_y_raises():
    """y=None is refused with scikit-learn's wording."""
    with pytest.raises(ValueError, match="requires y to be passed"):
        OpenSetClassifier(CentroidTemplates()).fit(np.zeros((4, 3)), None)


def test_open_set_n_features_in_from_estimator():
    """n_features_in_ is the wrapped estimator's, absent before fit."""
    X, y = _blobs([6, 6])
    clf = OpenSetClassifier(LogisticRegression())
    assert not hasattr(clf, "n_features_in_")
    assert clf.fit(X, y).n_features_in_ == 3


def test_open_set_estimator_without_scores_raises():
    """An estimator with neither distances nor decision_function is refused."""

    class OnlyPredict(ClassifierMixin, BaseEstimator):
        def fit(self, X, y):
            self.classes_ = np.unique(y)
            return self

        def predict(self, X):
            return np.full(len(X), self.classes_[0])

    X, y = _blobs([6, 6])
    with pytest.raises(TypeError, match="neither a transform"):
        OpenSetClassifier(OnlyPredict()).fit(X, y)


def test_open_set_bad_leave_one_out_shape_raises():
    """A leave_one_out_distances of the wrong shape is named in the error."""

    class Broken(CentroidTemplates):
        def leave_one_out_distances(self, Z, y, sample_weight=None):
            return np.zeros(3)

    X, y = _blobs([6, 6])
    with pytest.raises(ValueError, match="leave_one_out_distances returned shape"):
        OpenSetClassifier(Broken()).fit(X, y)


def test_open_set_predict_before_fit_raises():
    """predict before fit raises NotFittedError."""
    from sklearn.exceptions import NotFittedError

    with pytest.raises(NotFittedError, match="not fitted"):
        OpenSetClassifier(CentroidTemplates()).predict(np.zeros((2, 3)))


# --------------------------------------------------------------------------
# The location rule (signed scores)


def _location_rule(held_out, y, rate, min_class_size=5):
    """The documented location rule, with numpy's median and quantile."""
    classes = np.unique(y)
    pooled = np.median(held_out)
    loc = np.array(
        [
            np.median(held_out[y == k]) if np.sum(y == k) >= min_class_size else pooled
            for k in classes
        ]
    )
    spread = np.median(np.abs(held_out - loc[y]))
    q = np.quantile((held_out - loc[y]) / spread, 1.0 - rate, method="weibull")
    return loc + q * spread, spread


def test_open_set_threshold_rule_auto_by_sign_of_held_out_scores():
    """'auto': the scale rule for distances, the location rule for signed scores."""
    X, y = _blobs([15, 12, 10], spread=3.0)
    assert OpenSetClassifier(CentroidTemplates()).fit(X, y).threshold_rule_ == "scale"
    clf = OpenSetClassifier(RidgeClassifier(), cv=4).fit(X, y)
    assert clf.threshold_rule_ == "location"


def test_open_set_location_rule_known_answer():
    """Signed scores: class medians plus the pooled quantile of the pooled spread."""
    X, y = _blobs([15, 12, 4], spread=3.0)
    clf = OpenSetClassifier(RidgeClassifier(), cv=4, reject_rate=0.1).fit(X, y)
    expected, spread = _location_rule(clf.held_out_scores_, y, 0.1)
    np.testing.assert_allclose(clf.thresholds_, expected)
    np.testing.assert_allclose(clf.class_scales_, spread)
    assert clf.threshold_sources_.tolist() == ["class", "class", "pooled"]


def test_open_set_location_unknown_score_above_one_iff_rejected():
    """Location rule: unknown_score is 1 + (score - threshold) / spread."""
    X, y = _blobs([30, 30, 30], spread=2.0)
    test_X, _ = _blobs([40, 40, 40], seed=4, spread=4.0)
    clf = OpenSetClassifier(RidgeClassifier(), reject_rate=0.2).fit(X, y)
    score = clf.unknown_score(test_X)
    np.testing.assert_array_equal(score > 1, clf.predict(test_X) == -1)
    S = -clf.decision_function(test_X)
    k = S.argmin(axis=1)
    expected = 1 + (S.min(axis=1) - clf.thresholds_[k]) / clf.class_scales_[k]
    np.testing.assert_allclose(score, expected)
    assert 0 < np.mean(score > 1) < 1


def test_open_set_location_rate_zero_rejects_nothing_and_ranks():
    """reject_rate=0 with the location rule: no rejection, the same ranking."""
    X, y = _blobs([20, 20], spread=2.0)
    test_X, _ = _blobs([30, 30], seed=5, spread=4.0)
    zero = OpenSetClassifier(RidgeClassifier(), reject_rate=0).fit(X, y)
    some = OpenSetClassifier(RidgeClassifier(), reject_rate=0.1).fit(X, y)
    assert np.all(zero.predict(test_X) != -1)
    assert np.isinf(zero.thresholds_).all()
    np.testing.assert_array_equal(
        np.argsort(zero.unknown_score(test_X)), np.argsort(some.unknown_score(test_X))
    )


def test_open_set_location_rule_false_rejection_near_rate():
    """On fresh motions of the known classes about reject_rate are rejected."""
    X, y = _blobs([200, 200, 200], spread=2.0)
    fresh, _ = _blobs([2000, 2000, 2000], seed=9, spread=2.0)
    clf = OpenSetClassifier(LogisticRegression(), reject_rate=0.1).fit(X, y)
    assert clf.threshold_rule_ == "location"
    assert 0.07 < np.mean(clf.predict(fresh) == -1) < 0.13


def test_open_set_threshold_rule_refused():
    """An unknown threshold rule is refused by name."""
    X, y = _blobs([10, 10])
    with pytest.raises(InvalidParameterError, match="threshold_rule"):
        OpenSetClassifier(CentroidTemplates(), threshold_rule="median").fit(X, y)


# --------------------------------------------------------------------------
# The shared-covariance Mahalanobis distances


@pytest.mark.parametrize("n_features", [40, 4])
def test_shared_covariance_distances_match_ledoit_wolf(n_features):
    """Distances: sklearn's LedoitWolf on the pooled within-class residuals."""
    from sklearn.covariance import LedoitWolf

    rng = np.random.default_rng(1)
    y = np.repeat([0, 1, 2], [8, 9, 10])
    Z = rng.normal(size=(27, n_features)) + 2.0 * y[:, None]
    model = SharedCovariance(Z, y)
    means = np.array([Z[y == k].mean(axis=0) for k in range(3)])
    lw = LedoitWolf(assume_centered=True).fit(Z - means[y])
    new = rng.normal(size=(6, n_features))
    expected = np.column_stack([lw.mahalanobis(new - m) for m in means])
    np.testing.assert_allclose(model.distances(new), expected, rtol=1e-8)
    assert model.shrinkage_ == pytest.approx(lw.shrinkage_)


@pytest.mark.parametrize(
    ("n_rows", "n_features"), [(30, 4), (12, 40), (9, 2500), (40, 40), (6, 1)]
)
def test_ledoit_wolf_shrinkage_matches_sklearn(n_rows, n_features):
    """The weight from the smaller Gram matrix is scikit-learn's (blocked or not)."""
    from sklearn import covariance

    from skcopula._covariance import ledoit_wolf_shrinkage

    rng = np.random.default_rng(n_rows + n_features)
    R = rng.normal(size=(n_rows, n_features)) * rng.uniform(0.5, 3.0, n_features)
    R -= R.mean(axis=0)
    expected = covariance.ledoit_wolf_shrinkage(R, assume_centered=True)
    assert ledoit_wolf_shrinkage(R) == pytest.approx(expected, rel=1e-10, abs=1e-14)


@pytest.mark.parametrize("n_features", [40, 4])
def test_shared_covariance_held_out_match_refits(n_features):
    """Held-out: the class mean and covariance rebuilt without the row."""
    rng = np.random.default_rng(2)
    y = np.repeat([0, 1, 2], [6, 7, 1])
    Z = rng.normal(size=(14, n_features)) + 2.0 * y[:, None]
    model = SharedCovariance(Z, y)
    s = model.shrinkage_
    means = np.array([Z[y == k].mean(axis=0) for k in range(3)])
    R = Z - means[y]
    lam = s * np.sum(R**2) / R.size  # s and mu of all the rows, kept
    for i in range(13):
        keep = np.arange(14) != i
        rest = np.array([Z[keep & (y == k)].mean(axis=0) for k in range(3)])
        Rk = Z[keep] - rest[y[keep]]
        C = (1 - s) * Rk.T @ Rk / 13 + lam * np.eye(n_features)
        d = Z[i] - rest[y[i]]
        assert model.held_out_[i] == pytest.approx(d @ np.linalg.solve(C, d))
    assert np.isnan(model.held_out_[13])  # a class of one row


def test_shared_covariance_one_row_per_class_is_euclidean():
    """No residual: the squared Euclidean distances, no held-out distance."""
    Z = np.array([[0.0, 0.0], [3.0, 4.0]])
    model = SharedCovariance(Z, np.array([0, 1]))
    np.testing.assert_allclose(model.distances([[0.0, 0.0]]), [[0.0, 25.0]])
    assert np.isnan(model.held_out_).all()


# --------------------------------------------------------------------------
# CopulaRecognizer's unknown score


def _motions(per_class, seed=0):
    rng = np.random.default_rng(seed)

    def motion(k):
        n = int(rng.integers(40, 60))
        t = np.linspace(0, 1, n)[:, None]
        return np.sin(2 * np.pi * (k + 1) * t + [0, 1, 2]) + 0.2 * rng.normal(
            size=(n, 3)
        )

    X = [motion(k) for k in range(4) for _ in range(per_class)]
    return X, np.repeat(np.arange(4), per_class)


def test_recognizer_reject_rate_thresholds_its_unknown_distances():
    """reject_rate: held-out scores and test scores are the unknown distances."""
    X, y = _motions(8)
    known = y < 3
    Xk = [x for x, k in zip(X, known, strict=True) if k]
    model = CopulaRecognizer(reject_rate=0.1).fit(Xk, y[known])
    inner = model.open_set_.estimator_
    assert not hasattr(CopulaRecognizer().fit(Xk, y[known]), "unknown_distances")
    held = (
        CopulaRecognizer()
        .fit(Xk, y[known])
        .leave_one_out_unknown_distances(Xk, y[known])
    )
    np.testing.assert_allclose(model.open_set_.held_out_scores_, held)
    U = inner.unknown_distances(X)
    assert U.shape == (len(X), 3)
    k = inner.decision_function(X).argmax(axis=1)
    rejected = U[np.arange(len(X)), k] > model.open_set_.thresholds_[k]
    np.testing.assert_array_equal(model.predict(X) == -1, rejected)
    np.testing.assert_array_equal(model.unknown_score(X) > 1, rejected)


def test_recognizer_leave_one_out_unknown_distances_fits_a_copy_when_unfitted():
    """Unfitted (or fitted on other motions): a copy is fitted, same scores."""
    X, y = _motions(5)
    fitted = CopulaRecognizer().fit(X, y)
    expected = fitted.leave_one_out_unknown_distances(X, y)
    fresh = CopulaRecognizer()
    np.testing.assert_allclose(fresh.leave_one_out_unknown_distances(X, y), expected)
    assert not hasattr(fresh, "unknown_distances")
    other = CopulaRecognizer().fit(X[::-1][:12], y[::-1][:12])
    np.testing.assert_allclose(other.leave_one_out_unknown_distances(X, y), expected)


def test_recognizer_reject_rate_zero_keeps_closed_set_predictions():
    """reject_rate=0 predicts exactly as the closed-set model."""
    X, y = _motions(5)
    closed = CopulaRecognizer().fit(X[::2], y[::2])
    zero = CopulaRecognizer(reject_rate=0).fit(X[::2], y[::2])
    np.testing.assert_array_equal(zero.predict(X), closed.predict(X))


def test_recognizer_reject_rate_rejects_a_class_never_trained():
    """A class left out of training scores higher than the known test motions."""
    from sklearn.metrics import roc_auc_score

    X, y = _motions(10)
    train = (y < 3) & (np.arange(len(y)) % 2 == 0)
    Xt = [x for x, t in zip(X, train, strict=True) if t]
    model = CopulaRecognizer(reject_rate=0.05).fit(Xt, y[train])
    test = ~train
    score = model.unknown_score([x for x, t in zip(X, test, strict=True) if t])
    assert roc_auc_score(y[test] == 3, score) > 0.9


def test_recognizer_reject_rate_survives_save_and_load(tmp_path):
    """The unknown score of a saved and loaded recogniser is unchanged (skops)."""
    pytest.importorskip("skops")
    from skcopula.persistence import load_model, save_model

    X, y = _motions(5)
    model = CopulaRecognizer(reject_rate=0.1).fit(X, y)
    path = tmp_path / "model.skops"
    save_model(model, path)
    loaded = load_model(path)
    np.testing.assert_allclose(loaded.unknown_score(X), model.unknown_score(X))
    np.testing.assert_array_equal(loaded.predict(X), model.predict(X))


def test_recognizer_reject_rate_one_motion_per_class_fallback():
    """One motion per class: the nearest-other fallback on the unknown distances."""
    X, y = _motions(1)
    model = CopulaRecognizer(reject_rate=0.05).fit(X, y)
    assert model.open_set_.threshold_sources_.tolist() == ["nearest_other"] * 4
    U = model.open_set_.estimator_.unknown_distances(X)
    U[np.arange(4), np.arange(4)] = np.inf
    np.testing.assert_allclose(model.open_set_.thresholds_, U.min(axis=1))
    np.testing.assert_array_equal(model.predict(X), y)


def test_recognizer_reject_rate_two_classes():
    """Two classes (a one-column decision): rejection still by the unknown score."""
    X, y = _motions(6)
    two = y < 2
    Xt = [x for x, t in zip(X, two, strict=True) if t]
    model = CopulaRecognizer(reject_rate=0.1).fit(Xt, y[two])
    score = model.unknown_score(X)
    np.testing.assert_array_equal(score > 1, model.predict(X) == -1)
    assert np.mean(score[~two] > 1) > np.mean(score[two] > 1)


def test_recognizer_leave_one_out_unknown_distances_reuse_the_fitted_model():
    """A model fitted on the motions keeps its fit (no refit) and its state."""
    X, y = _motions(5)
    model = CopulaRecognizer().fit(X, y)
    pipeline = model.pipeline_
    model.leave_one_out_unknown_distances(X, y)
    assert model.pipeline_ is pipeline
    assert model.unknown_distances(X).shape == (len(X), 4)
