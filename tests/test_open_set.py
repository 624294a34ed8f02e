"""The open-set convention, label checks and scikit-learn conventions.

One convention for every estimator that can reject a motion
(``CopulaTemplateClassifier(alpha=...)``, ``OpenSetClassifier``,
``CopulaRecognizer(reject_rate=...)``): ``score`` is the open-set accuracy,
``predict_proba`` / ``decision_function`` are given a known class, and
``unknown_score`` exists exactly when the model can reject.
"""

import warnings

import numpy as np
import pandas as pd
import pytest
import sklearn
from joblib import parallel_config
from sklearn.base import clone
from sklearn.model_selection import GridSearchCV, cross_validate
from sklearn.pipeline import make_pipeline

from skcopula import (
    CopulaMatrices,
    CopulaRecognizer,
    CopulaTemplateClassifier,
    DistanceFusion,
    GMMSequenceClassifier,
    HMMSequenceClassifier,
    MarginalQuantiles,
    NearestTemplate,
    OpenSetClassifier,
    TimeClusteringClassifier,
)
from skcopula.metrics import open_set_accuracy, recognition_rate
from skcopula.model_selection import HeldOutClassSplit


def _separable(n_per_class=8, n_classes=4, n_frames=60, n_channels=3, seed=0):
    """Motions whose classes have distinct channel mixes (so distinct copulas)."""
    rng = np.random.default_rng(seed)
    mixes = rng.normal(size=(n_classes, n_channels, n_channels))
    y = np.repeat(np.arange(n_classes), n_per_class)
    X = np.stack(
        [
            rng.normal(size=(n_frames, n_channels)) @ mixes[k]
            + 0.3 * rng.normal(size=(n_frames, n_channels))
            for k in y
        ]
    )
    return X, y


_REJECTING = [
    CopulaTemplateClassifier(alpha=10),
    OpenSetClassifier(CopulaTemplateClassifier(), reject_rate=0.2),
    CopulaRecognizer(reject_rate=0.2, n_points=16),
]
_IDS = ["CopulaTemplateClassifier", "OpenSetClassifier", "CopulaRecognizer"]


@pytest.mark.parametrize("estimator", _REJECTING, ids=_IDS)
def test_score_is_the_open_set_accuracy(estimator):
    """score counts a rejected unknown motion right, a rejected known one wrong."""
    X, y = _separable()
    known = y < 3
    model = clone(estimator).fit(X[known], y[known])
    y_pred = model.predict(X)
    expected = open_set_accuracy(
        y, y_pred, known_classes=model.classes_, unknown_label=model.unknown_label_
    )
    assert model.score(X, y) == pytest.approx(expected)
    # Not the paper's recognition rate, where every rejection is wrong.
    if (y_pred[~known] == model.unknown_label_).any():
        assert model.score(X, y) > recognition_rate(
            y, y_pred, unknown_label=model.unknown_label_
        )


def test_score_without_rejection_is_the_accuracy():
    """A model that cannot reject scores the plain accuracy, even if its
    unknown_label is a class (nothing is ever given it)."""
    X, y = _separable()
    model = CopulaTemplateClassifier(unknown_label=0).fit(X, y)
    assert model.score(X, y) == pytest.approx(np.mean(model.predict(X) == y))


def test_score_at_rate_zero_with_a_class_as_unknown_label_is_the_accuracy():
    """reject_rate=0 allows a class as unknown_label; its predictions are not
    taken for rejections."""
    X, y = _separable()
    model = OpenSetClassifier(
        CopulaTemplateClassifier(), reject_rate=0, unknown_label=0
    )
    model.fit(X, y)
    assert model.score(X, y) == pytest.approx(np.mean(model.predict(X) == y))


@pytest.mark.parametrize("estimator", _REJECTING, ids=_IDS)
def test_predict_is_the_argmax_given_a_known_class(estimator):
    """predict_proba and decision_function are given a known class: predict
    is their argmax wherever it rejects nothing."""
    X, y = _separable()
    known = y < 3
    model = clone(estimator).fit(X[known], y[known])
    y_pred = model.predict(X)
    kept = y_pred != model.unknown_label_
    assert kept.any() and (~kept).any()
    for method in ("predict_proba", "decision_function"):
        scores = getattr(model, method)(X)
        top = model.classes_[np.argmax(scores, axis=1)]
        np.testing.assert_array_equal(y_pred[kept], top[kept])


@pytest.mark.parametrize(
    ("estimator", "can_reject"),
    [
        (CopulaTemplateClassifier(), False),
        (CopulaTemplateClassifier(alpha=10), True),
        (OpenSetClassifier(NearestTemplate()), True),
        (CopulaRecognizer(n_points=16), False),
        (CopulaRecognizer(reject_rate=0.05, n_points=16), True),
    ],
    ids=["ctc", "ctc-alpha", "openset", "recognizer", "recognizer-reject"],
)
def test_unknown_score_exists_exactly_when_the_model_can_reject(estimator, can_reject):
    """unknown_score is there (before and after fit) only for a rejecting model."""
    X, y = _separable()
    if isinstance(estimator, OpenSetClassifier):
        X = CopulaMatrices().fit_transform(X)
    assert hasattr(estimator, "unknown_score") is can_reject
    model = clone(estimator).fit(X, y)
    assert hasattr(model, "unknown_score") is can_reject
    if can_reject:
        scores = model.unknown_score(X)
        rejected = model.predict(X) == model.unknown_label_
        assert scores.shape == (len(X),)
        np.testing.assert_array_equal(scores[rejected] > 1, True)


def test_copula_template_unknown_score_is_distance_over_threshold():
    """CopulaTemplateClassifier's unknown score is eq. 11's ratio: above 1 rejected."""
    X, y = _separable()
    model = CopulaTemplateClassifier(alpha=10).fit(X[y < 3], y[y < 3])
    D = model.transform(X)
    k = D.argmin(axis=1)
    expected = D[np.arange(len(X)), k] / model.thresholds_[k]
    np.testing.assert_allclose(model.unknown_score(X), expected)
    np.testing.assert_array_equal(
        model.unknown_score(X) > 1, model.predict(X) == model.unknown_label_
    )


@pytest.mark.slow
def test_grid_over_reject_rate_picks_a_rejecting_setting():
    """The issue's grid, scored by default, tunes the rejection (0.05 wins)."""
    from skcopula.datasets import make_hand_motions

    X, y = make_hand_motions(
        n_subjects=1, n_repeats=10, random_state=0, return_X_y=True
    )
    search = GridSearchCV(
        OpenSetClassifier(CopulaTemplateClassifier()),
        {"reject_rate": [0, 0.05, 0.2]},
        cv=HeldOutClassSplit(4, n_train=5),
    ).fit(X, y)
    assert search.best_params_["reject_rate"] > 0
    scores = search.cv_results_["mean_test_score"]
    assert scores.max() > scores[0]  # rejecting beats not rejecting


def test_grid_over_alpha_picks_a_finite_alpha():
    """Under HeldOutClassSplit a default-scored grid over alpha rejects when it
    pays: the held-out class's motions are far from every template."""
    X, y = _separable(n_per_class=10)
    search = GridSearchCV(
        CopulaTemplateClassifier(),
        {"alpha": [None, 3.0, 6.0, 12.0]},
        cv=HeldOutClassSplit(4, n_train=5),
    ).fit(X, y)
    assert search.best_params_["alpha"] is not None
    scores = search.cv_results_["mean_test_score"]
    assert scores.max() > scores[0]


# ----------------------------------------------------------------------
# CopulaRecognizer: reject_rate resolved in fit, nothing stale after a refit


def test_recognizer_reject_rate_is_resolved_in_fit():
    """set_params(reject_rate=None) after fit changes no prediction."""
    X, y = _separable()
    model = CopulaRecognizer(reject_rate=0.2, n_points=16).fit(X[y < 3], y[y < 3])
    before = model.predict(X)
    assert (before == model.unknown_label_).any()
    model.set_params(reject_rate=None)
    np.testing.assert_array_equal(model.predict(X), before)
    assert hasattr(model, "unknown_score")


def test_recognizer_refit_leaves_nothing_stale():
    """A refit without rejection, on other channels and classes, drops the
    open-set state; a rejecting refit scores the new channels."""
    X, y = _separable()
    model = CopulaRecognizer(reject_rate=0.2, n_points=16).fit(X, y)
    X2, y2 = _separable(n_channels=4, n_classes=3, seed=1)
    model.set_params(reject_rate=None).fit(X2, y2 + 10)
    for name in ("open_set_", "unknown_label_", "_unknown_state"):
        assert not hasattr(model, name)
    assert not hasattr(model, "unknown_score")
    np.testing.assert_array_equal(model.classes_, [10, 11, 12])
    model.set_params(reject_rate=0.1).fit(X2, y2 + 10)
    assert model.unknown_score(X2).shape == (len(X2),)
    assert model.open_set_.n_features_in_ == 4


# ----------------------------------------------------------------------
# Labels (issue 19, points 5 and 14)

_EVERY_CLASSIFIER = [
    CopulaTemplateClassifier(),
    CopulaTemplateClassifier(alpha=10),
    OpenSetClassifier(CopulaTemplateClassifier()),
    CopulaRecognizer(n_points=16),
    CopulaRecognizer(n_points=16, reject_rate=0.05),
    TimeClusteringClassifier(random_state=0),
    GMMSequenceClassifier(random_state=0),
    HMMSequenceClassifier(random_state=0),
    make_pipeline(CopulaMatrices(), NearestTemplate()),
    DistanceFusion(
        [
            ("d", make_pipeline(CopulaMatrices(), NearestTemplate())),
            ("m", make_pipeline(MarginalQuantiles(), NearestTemplate("minkowski"))),
        ]
    ),
]
_CLASSIFIER_IDS = [
    "ctc",
    "ctc-alpha",
    "openset",
    "recognizer",
    "recognizer-reject",
    "tc",
    "gmm",
    "hmm",
    "nearest",
    "fusion",
]


@pytest.mark.parametrize("estimator", _EVERY_CLASSIFIER, ids=_CLASSIFIER_IDS)
def test_none_labels_give_a_clear_error(estimator):
    """None among string labels is named, not "'<' not supported ..."."""
    X, _ = _separable(n_per_class=4, n_classes=2)
    y = np.array(["a"] * 4 + ["b"] * 3 + [None], dtype=object)
    with pytest.raises(ValueError, match=r"y\[7\] is None \(1 of 8 labels"):
        clone(estimator).fit(X, y)


@pytest.mark.parametrize("estimator", _EVERY_CLASSIFIER[:5], ids=_CLASSIFIER_IDS[:5])
def test_mixed_label_types_give_one_message(estimator):
    """Numbers mixed with strings are 'Unknown label type', for every estimator."""
    X, _ = _separable(n_per_class=4, n_classes=2)
    y = np.array([1, "a"] * 4, dtype=object)
    with pytest.raises(ValueError, match="Unknown label type: y must hold class"):
        clone(estimator).fit(X, y)


def _rejecting_models():
    return [
        CopulaTemplateClassifier(alpha=10),
        OpenSetClassifier(CopulaTemplateClassifier(), reject_rate=0.2),
    ]


@pytest.mark.parametrize(
    "classes",
    [
        np.array([3, 7, 9], dtype=np.uint8),
        np.array([3, 7, 9], dtype=np.uint16),
        np.array(["a", "b", "c"]),
        np.array([False, True, True]),
    ],
    ids=["uint8", "uint16", "short-str", "bool"],
)
@pytest.mark.parametrize("make", range(2), ids=["ctc-alpha", "openset"])
def test_predict_dtype_does_not_depend_on_the_batch(classes, make):
    """The unknown label fits classes_'s dtype or the output is object, and a
    batch without rejections has the dtype of one with them; -1 never wraps
    to 255 among uint8 classes."""
    X, y = _separable(n_classes=3)
    labels = classes[y]
    if classes.dtype == bool:
        labels = np.where(y == 0, False, True)
    model = _rejecting_models()[make].fit(X, labels)
    X_unknown, _ = _separable(n_classes=4, seed=5)
    pred = model.predict(np.concatenate([X, X_unknown]))
    rejected = pred == model.unknown_label_
    assert rejected.any() and (~rejected).any()
    kept = np.flatnonzero(~rejected)[:3]
    assert model.predict(X[kept] if kept.max() < len(X) else X[:1]).dtype == pred.dtype
    assert model.predict(X[:2]).dtype == pred.dtype
    if classes.dtype.kind in "ub":
        assert pred.dtype == object  # -1 fits neither uint nor bool
        assert not np.isin(pred[rejected].astype(object), classes.tolist()).any()
    else:
        assert pred.dtype.kind == "U" and "unknown" in pred.tolist()


def test_unknown_label_that_fits_keeps_the_dtype():
    """uint8 classes with an unknown label in range keep uint8."""
    X, y = _separable(n_classes=3)
    model = CopulaTemplateClassifier(alpha=10, unknown_label=200)
    pred = model.fit(X, y.astype(np.uint8)).predict(X)
    assert pred.dtype == np.uint8


# ----------------------------------------------------------------------
# Conventions: feature names, n_jobs, messages


def test_feature_name_warnings_follow_scikit_learn():
    """Fitted on DataFrames and given arrays (or the reverse): sklearn's warnings."""
    X, y = _separable(n_classes=2)
    frames = [pd.DataFrame(m, columns=["a", "b", "c"]) for m in X]
    model = CopulaTemplateClassifier().fit(frames, y)
    with pytest.warns(UserWarning, match="X does not have valid feature names"):
        model.predict(X)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        model.predict(frames)
    model = CopulaTemplateClassifier().fit(X, y)
    with pytest.warns(UserWarning, match="X has feature names, but"):
        model.predict(frames)


def test_n_jobs_none_follows_joblib_parallel_config(monkeypatch):
    """n_jobs=None takes the worker count of joblib.parallel_config."""
    from skcopula import _segments

    seen = []
    real = _segments.np.linspace

    def spy(start, stop, num, *args, **kwargs):
        seen.append(num - 1)
        return real(start, stop, num, *args, **kwargs)

    monkeypatch.setattr(_segments.np, "linspace", spy)
    X = np.random.default_rng(0).normal(size=(2 * _segments._MIN_CHUNK, 8, 2))
    alone = _segments.map_chunks(lambda m: m.sum(axis=(1, 2)), X)
    with parallel_config(n_jobs=2, backend="threading"):
        shared = _segments.map_chunks(lambda m: m.sum(axis=(1, 2)), X)
    assert seen == [2]  # the serial call splits nothing, the configured one in two
    np.testing.assert_array_equal(alone, shared)


def test_messages_print_plain_numbers():
    """A class-count message prints 0, not np.int64(0)."""
    X, _ = _separable(n_classes=2)
    with pytest.raises(ValueError, match=r"one class only \(0\)") as info:
        CopulaTemplateClassifier().fit(X, np.zeros(len(X), dtype=int))
    assert "np." not in str(info.value)
    with pytest.raises(ValueError) as info:
        NearestTemplate().fit(
            X[:, :3], [0] * 8 + [1] * 8, sample_weight=[1] * 8 + [0] * 8
        )
    assert "np." not in str(info.value) and "[1]" in str(info.value)


def test_parameter_messages_print_plain_numbers():
    """A grid value from np.linspace is printed as 1.5, not np.float64(1.5)."""
    X, y = _separable(n_classes=2)
    with pytest.raises(ValueError, match=r"got 1\.5\.$"):
        CopulaRecognizer(reject_rate=np.float64(1.5)).fit(X, y)
    with pytest.raises(ValueError, match=r"unknown_label=0 is one"):
        CopulaTemplateClassifier(alpha=10, unknown_label=np.int64(0)).fit(X, y)


def test_unknown_auroc_of_a_closed_set_recognizer_falls_back():
    """Without reject_rate the scorer falls back to the decision (no raise)."""
    from sklearn.model_selection import cross_val_score

    from skcopula.metrics import unknown_auroc_scorer

    X, y = _separable()
    scores = cross_val_score(
        CopulaRecognizer(n_points=16),
        X,
        y,
        cv=HeldOutClassSplit(4, n_train=4),
        scoring=unknown_auroc_scorer,
    )
    assert np.all((scores >= 0) & (scores <= 1))


# ----------------------------------------------------------------------
# pyriemann


def test_copula_matrices_feed_pyriemann_mdm_and_tangent_space():
    """One block is pyriemann's (n, d, d): MDM and TangentSpace take it."""
    pyriemann = pytest.importorskip("pyriemann")
    from pyriemann.classification import MDM
    from pyriemann.tangentspace import TangentSpace
    from sklearn.linear_model import LogisticRegression

    X, y = _separable()
    M = CopulaMatrices(shrinkage=0.1).fit_transform(X)
    assert M.shape == (len(X), 3, 3)
    mdm = make_pipeline(CopulaMatrices(shrinkage=0.1), MDM()).fit(X, y)
    assert mdm.predict(X).shape == (len(X),)
    assert mdm.score(X, y) > 0.9
    ts = make_pipeline(
        CopulaMatrices(shrinkage=0.1), TangentSpace(), LogisticRegression()
    ).fit(X, y)
    assert ts.score(X, y) > 0.9
    assert pyriemann.__version__


# ----------------------------------------------------------------------
# Metadata routing


@pytest.fixture
def routing():
    """Metadata routing enabled for the test, restored after it."""
    with sklearn.config_context(enable_metadata_routing=True):
        yield


def _weighted_template():
    return make_pipeline(
        CopulaMatrices(), NearestTemplate().set_fit_request(sample_weight=True)
    )


def test_openset_routes_sample_weight_through_a_pipeline(routing):
    """OpenSetClassifier(Pipeline) passes the requested weights to the step."""
    X, y = _separable()
    w = np.where(np.arange(len(y)) % 8 == 0, 5.0, 1.0)
    model = OpenSetClassifier(_weighted_template()).fit(X, y, sample_weight=w)
    reference = _weighted_template().fit(X, y, sample_weight=w)
    np.testing.assert_allclose(
        model.estimator_[-1].templates_, reference[-1].templates_
    )
    unweighted = _weighted_template().fit(X, y)
    assert not np.allclose(model.estimator_[-1].templates_, unweighted[-1].templates_)


def test_openset_refuses_weights_nobody_requested(routing):
    """Weights no step requested are an error, not silently dropped."""
    X, y = _separable()
    pipe = make_pipeline(CopulaMatrices(), NearestTemplate())
    with pytest.raises((TypeError, ValueError), match="sample_weight"):
        OpenSetClassifier(pipe).fit(X, y, sample_weight=np.ones(len(y)))


def test_fusion_routes_to_the_members_that_ask(routing):
    """DistanceFusion gives the weights to the requesting member only."""
    X, y = _separable()
    w = np.where(np.arange(len(y)) % 8 == 0, 5.0, 1.0)
    fusion = DistanceFusion(
        [
            ("w", _weighted_template()),
            (
                "u",
                make_pipeline(
                    CopulaMatrices(),
                    NearestTemplate(t=1.0).set_fit_request(sample_weight=False),
                ),
            ),
        ]
    ).fit(X, y, sample_weight=w)
    weighted = _weighted_template().fit(X, y, sample_weight=w)
    plain = make_pipeline(CopulaMatrices(), NearestTemplate(t=1.0)).fit(X, y)
    w_member, u_member = fusion.estimators_
    np.testing.assert_allclose(w_member[-1].templates_, weighted[-1].templates_)
    np.testing.assert_allclose(u_member[-1].templates_, plain[-1].templates_)
    assert fusion._weighted == [True, False]
    assert fusion.leave_one_out_distances(X, y, sample_weight=w).shape == (len(y),)


def test_routing_through_grid_search_and_cross_validate(routing):
    """GridSearchCV and cross_validate(params=...) reach the requesting step."""
    X, y = _separable()
    w = np.where(np.arange(len(y)) % 8 == 0, 5.0, 1.0)
    model = OpenSetClassifier(_weighted_template(), reject_rate=0.05)
    search = GridSearchCV(model, {"reject_rate": [0.0, 0.1]}, cv=2)
    search.fit(X, y, sample_weight=w)
    np.testing.assert_allclose(
        search.best_estimator_.estimator_[-1].templates_,
        _weighted_template().fit(X, y, sample_weight=w)[-1].templates_,
    )
    fusion = DistanceFusion([("w", _weighted_template())])
    result = cross_validate(fusion, X, y, cv=2, params={"sample_weight": w})
    assert result["test_score"].shape == (2,)


def test_recognizer_under_routing_fits_and_rejects(routing):
    """CopulaRecognizer's inner OpenSetClassifier works with routing enabled."""
    X, y = _separable()
    model = CopulaRecognizer(reject_rate=0.05, n_points=16).fit(X, y)
    assert model.predict(X).shape == (len(X),)
    result = cross_validate(CopulaRecognizer(reject_rate=0.05, n_points=16), X, y, cv=2)
    assert np.all(result["test_score"] > 0.5)


def test_openset_routes_groups_to_its_inner_splitter(routing):
    """groups reach a GroupKFold given as cv: no inner fold mixes a group."""
    from sklearn.linear_model import LogisticRegression
    from sklearn.model_selection import GroupKFold

    rng = np.random.default_rng(0)
    X = rng.normal(size=(40, 3)) + np.repeat([0.0, 3.0], 20)[:, None]
    y = np.repeat([0, 1], 20)
    groups = np.tile(np.arange(4), 10)
    seen = []

    class Spy(GroupKFold):
        def split(self, X, y=None, groups=None):
            seen.append(groups)
            return super().split(X, y, groups)

    model = OpenSetClassifier(LogisticRegression(), cv=Spy(4)).fit(X, y, groups=groups)
    np.testing.assert_array_equal(seen[0], groups)
    assert np.isfinite(model.held_out_scores_).all()
