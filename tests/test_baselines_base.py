"""Tests of the baselines' shared contract (the private base class).

Also the edges of scale (huge values, chunked scoring) and scikit-learn's
conventions for outputs and fitted attributes (binary ``decision_function``
shape, ``n_iter_``, the iteration limit's name).
"""

import inspect
import logging
import pickle
import re
import warnings

import numpy as np
import pandas as pd
import pytest
from sklearn.base import clone
from sklearn.exceptions import NotFittedError
from sklearn.model_selection import GridSearchCV, StratifiedKFold, cross_val_score
from sklearn.pipeline import make_pipeline
from sklearn.utils._param_validation import InvalidParameterError
from sklearn.utils.estimator_checks import (
    check_get_params_invariance,
    check_no_attributes_set_in_init,
    check_parameters_default_constructible,
    check_set_params,
)
from sklearn.utils.validation import has_fit_parameter

from skcopula.baselines import (
    GMMSequenceClassifier,
    HMMSequenceClassifier,
    TimeClusteringClassifier,
    _base,
)
from skcopula.baselines._base import (
    _captured,
    _normalised_times,
    _standardiser,
)
from skcopula.exceptions import DegenerateModelWarning
from skcopula.model_selection import InvertedStratifiedKFold
from skcopula.preprocessing import LowPassResampler


def make_class_motions(
    n_classes=3, n_per_class=4, n_frames=(30, 40), n_channels=3, noise=0.05, seed=0
):
    """Generate motions whose classes differ in their mean trajectories.

    Channel ``c`` of class ``k`` follows ``sin(2 pi (f_k t + phase_kc))`` with
    a class-specific frequency and phase, plus a small random time warp,
    amplitude jitter and white noise. Returns a list of ``(T_i, n_channels)``
    arrays (lengths drawn from ``n_frames``) and integer labels.
    """
    rng = np.random.default_rng(seed)
    freq = 0.5 + 0.5 * np.arange(n_classes)
    phase = rng.uniform(0, 1, size=(n_classes, n_channels))
    X, y = [], []
    for k in range(n_classes):
        for _ in range(n_per_class):
            T = int(rng.integers(n_frames[0], n_frames[1] + 1))
            t = np.linspace(0, 1, T)
            warp = t + 0.03 * rng.normal() * np.sin(np.pi * t)
            amp = 1 + 0.05 * rng.normal(size=n_channels)
            motion = amp * np.sin(2 * np.pi * (freq[k] * warp[:, None] + phase[k]))
            X.append(motion + noise * rng.normal(size=motion.shape))
            y.append(k)
    return X, np.array(y)


FAST = [
    TimeClusteringClassifier(n_clusters=3),
    GMMSequenceClassifier(n_components=2, random_state=0),
    HMMSequenceClassifier(n_states=3, random_state=0),
]
IDS = ["tc", "gmm", "hmm"]


@pytest.fixture(params=FAST, ids=IDS)
def estimator(request):
    return clone(request.param)


@pytest.mark.parametrize(
    "check",
    [
        check_no_attributes_set_in_init,
        check_parameters_default_constructible,
        check_get_params_invariance,
        check_set_params,
    ],
)
@pytest.mark.parametrize("est", FAST, ids=IDS)
def test_baseline_passes_data_free_sklearn_checks(check, est):
    """The scikit-learn checks that need no 2-D data pass."""
    check(type(est).__name__, clone(est))


def test_baseline_clone_keeps_params(estimator):
    """clone gives an unfitted copy with equal parameters."""
    estimator.set_params(random_state=3)
    copy = clone(estimator)
    assert copy.get_params() == estimator.get_params()
    assert not hasattr(copy, "class_models_")


def test_baseline_fit_returns_self(estimator):
    """fit returns the estimator itself."""
    X, y = make_class_motions()
    assert estimator.fit(X, y) is estimator


def test_baseline_predict_before_fit_raises(estimator):
    """predict, predict_proba and decision_function need a fitted model."""
    X, _ = make_class_motions()
    for method in ("predict", "predict_proba", "decision_function"):
        with pytest.raises(NotFittedError, match="not fitted"):
            getattr(estimator, method)(X)


def test_baseline_pickle_round_trip_predicts_the_same(estimator):
    """A pickled and restored model gives identical scores."""
    X, y = make_class_motions()
    estimator.fit(X, y)
    restored = pickle.loads(pickle.dumps(estimator))
    np.testing.assert_array_equal(
        restored.decision_function(X), estimator.decision_function(X)
    )


def test_baseline_string_and_int_labels_agree(estimator):
    """String labels give the same predictions as their integer codes."""
    X, y = make_class_motions()
    names = np.array(["open", "pinch", "wrap"])
    pred_int = clone(estimator).fit(X, y).predict(X)
    pred_str = clone(estimator).fit(X, names[y]).predict(X)
    np.testing.assert_array_equal(names[pred_int], pred_str)
    assert pred_str.dtype.kind == "U"


def test_baseline_channel_count_mismatch_raises(estimator):
    """Motions with another channel count than in fit are refused."""
    X, y = make_class_motions()
    estimator.fit(X, y)
    with pytest.raises(ValueError, match="X has 2 channels, but .* 3 channels"):
        estimator.predict([m[:, :2] for m in X])


def test_baseline_sample_weight_not_supported(estimator):
    """fit takes no sample_weight (the models are fitted unweighted)."""
    assert not has_fit_parameter(estimator, "sample_weight")
    assert "sample_weight" not in inspect.signature(estimator.fit).parameters


def test_baseline_tags_say_three_d_input(estimator):
    """The tags declare 3-D (sequence) input, not 2-D tables."""
    tags = estimator.__sklearn_tags__()
    assert tags.input_tags.three_d_array and not tags.input_tags.two_d_array
    assert tags.estimator_type == "classifier"


def test_baseline_scores_shapes_and_proba(estimator):
    """decision_function is (n, n_classes) and finite; proba is its softmax."""
    X, y = make_class_motions()
    estimator.fit(X, y)
    scores = estimator.decision_function(X)
    proba = estimator.predict_proba(X)
    assert scores.shape == proba.shape == (len(X), 3)
    assert np.isfinite(scores).all()
    expected = np.exp(scores - scores.max(axis=1, keepdims=True))
    expected /= expected.sum(axis=1, keepdims=True)
    np.testing.assert_allclose(proba, expected)
    np.testing.assert_array_equal(
        estimator.predict(X), estimator.classes_[scores.argmax(axis=1)]
    )


def test_baseline_recognises_generated_classes(estimator):
    """At least 90% of held-out motions of distinct trajectories are recognised."""
    X, y = make_class_motions(n_classes=4, n_per_class=8, seed=1)
    train = np.arange(len(y)) % 4 == 0
    estimator.fit([X[i] for i in np.flatnonzero(train)], y[train])
    test = np.flatnonzero(~train)
    assert estimator.score([X[i] for i in test], y[test]) >= 0.9


def test_baseline_one_motion_per_class_with_constant_channel(estimator):
    """One training motion per class and a constant channel: finite, recognises."""
    X, y = make_class_motions(n_classes=4, n_per_class=6, n_channels=4, seed=2)
    X = [np.column_stack([m[:, :3], np.full(len(m), 7.0)]) for m in X]
    train = np.arange(len(y)) % 6 == 0
    estimator.fit([X[i] for i in np.flatnonzero(train)], y[train])
    test = np.flatnonzero(~train)
    X_test = [X[i] for i in test]
    X_test[0] = X_test[0].copy()
    X_test[0][:, 3] = 9.0  # the constant channel moves in one test motion
    scores = estimator.decision_function(X_test)
    assert np.isfinite(scores).all()
    assert estimator.score(X_test, y[test]) >= 0.9


def test_baseline_equal_length_array_matches_list(estimator):
    """A 3-D array and the list of its motions give the same scores."""
    X, y = make_class_motions(n_frames=(25, 25))
    X3 = np.stack(X)
    a = clone(estimator).fit(X3, y).decision_function(X3)
    b = clone(estimator).fit(X, y).decision_function(X)
    np.testing.assert_allclose(a, b)


def test_baseline_dataframes_record_channel_names(estimator):
    """DataFrame motions set feature_names_in_ and fit like arrays."""
    X, y = make_class_motions()
    frames = [pd.DataFrame(m, columns=["a", "b", "c"]) for m in X]
    estimator.fit(frames, y)
    assert list(estimator.feature_names_in_) == ["a", "b", "c"]
    assert estimator.n_features_in_ == 3


def test_baseline_random_state_reproducible(estimator):
    """The same random_state gives the same scores."""
    X, y = make_class_motions()
    a = clone(estimator).set_params(random_state=5).fit(X, y).decision_function(X)
    b = clone(estimator).set_params(random_state=5).fit(X, y).decision_function(X)
    np.testing.assert_array_equal(a, b)


def test_baseline_single_class_raises(estimator):
    """Fitting on one class is refused with a clear message."""
    X, y = make_class_motions()
    with pytest.raises(ValueError, match="at least 2 classes"):
        estimator.fit(X[:4], y[:4])


def test_baseline_bad_labels_raise(estimator):
    """Labels of the wrong length are refused."""
    X, y = make_class_motions()
    with pytest.raises(ValueError, match="has 11 labels, but X holds 12 motions"):
        estimator.fit(X, y[:-1])


def test_baseline_invalid_parameter_raises(estimator):
    """A parameter outside its constraints is refused at fit."""
    X, y = make_class_motions()
    estimator.set_params(n_jobs="two")
    with pytest.raises(InvalidParameterError, match="'n_jobs' parameter"):
        estimator.fit(X, y)


@pytest.mark.parametrize(
    "est, param",
    [
        (TimeClusteringClassifier(), {"n_clusters": 0}),
        (TimeClusteringClassifier(), {"clustering": "kmeans"}),
        (TimeClusteringClassifier(), {"fuzziness": 1.0}),
        (GMMSequenceClassifier(), {"n_components": "aic"}),
        (GMMSequenceClassifier(), {"reg_covar": -1.0}),
        (HMMSequenceClassifier(), {"topology": "bakis"}),
        (HMMSequenceClassifier(), {"covars_prior": -1.0}),
    ],
)
def test_baseline_model_parameter_validated(est, param):
    """Each model parameter is checked against its constraints."""
    X, y = make_class_motions()
    name = next(iter(param))
    with pytest.raises(InvalidParameterError, match=f"'{name}' parameter"):
        clone(est).set_params(**param).fit(X, y)


def test_baseline_unstandardised_has_identity_scaling():
    """standardize=False keeps the channels as they are."""
    X, y = make_class_motions()
    clf = TimeClusteringClassifier(n_clusters=2, standardize=False).fit(X, y)
    np.testing.assert_array_equal(clf.channel_mean_, 0.0)
    np.testing.assert_array_equal(clf.channel_scale_, 1.0)


def test_standardiser_matches_numpy_and_keeps_constant_channels():
    """Means and scales are numpy's over all frames; constant channels get 1."""
    rng = np.random.default_rng(0)
    X = [np.column_stack([rng.normal(size=(n, 2)), np.full(n, 3.0)]) for n in (5, 9)]
    mean, scale = _standardiser(X)
    frames = np.concatenate(X)
    np.testing.assert_allclose(mean, frames.mean(axis=0))
    np.testing.assert_allclose(scale[:2], frames[:, :2].std(axis=0))
    assert scale[2] == 1.0


def test_normalised_times_span_zero_to_one():
    """Every motion's times run from 0 to 1 at equal steps."""
    t = _normalised_times(np.array([3, 5]))
    np.testing.assert_allclose(t, np.r_[np.linspace(0, 1, 3), np.linspace(0, 1, 5)])


def test_captured_blocks_child_logger_records(caplog):
    """Records of a library's child loggers are kept, not handled."""
    with caplog.at_level(logging.INFO), _captured("hmmlearn") as out:
        logging.getLogger("hmmlearn.base").warning("Model is not converging.")
        warnings.warn("library noise", RuntimeWarning, stacklevel=1)
    assert not [r for r in caplog.records if r.name.startswith("hmmlearn")]
    assert [r.getMessage() for r in out["records"]] == ["Model is not converging."]
    assert [str(w.message) for w in out["warnings"]] == ["library noise"]
    assert logging.getLogger("hmmlearn.base").filters == []


@pytest.mark.slow
def test_baseline_degenerate_warning_reaches_parent_with_n_jobs():
    """A DegenerateModelWarning raised in a worker is re-emitted in fit."""
    X, y = make_class_motions(n_frames=(6, 8))
    clf = TimeClusteringClassifier(n_clusters=10, n_jobs=2)
    with pytest.warns(DegenerateModelWarning, match=r"^class [012]: n_clusters=10"):
        clf.fit(X[::4], y[::4])
    assert np.isfinite(clf.decision_function(X)).all()


def test_baseline_n_jobs_gives_the_sequential_result():
    """Fitting and scoring in two processes equals the sequential result."""
    X, y = make_class_motions()
    clf = GMMSequenceClassifier(n_components=2, random_state=0)
    sequential = clone(clf).fit(X, y).decision_function(X)
    parallel = clone(clf).set_params(n_jobs=2).fit(X, y).decision_function(X)
    np.testing.assert_allclose(parallel, sequential)


def test_baseline_cross_val_score_after_resampler(estimator):
    """cross_val_score runs over a LowPassResampler pipeline."""
    X, y = make_class_motions(n_per_class=5, n_frames=(40, 60))
    pipe = make_pipeline(LowPassResampler(n_points=15), estimator)
    scores = cross_val_score(pipe, X, y, cv=StratifiedKFold(5))
    assert scores.shape == (5,)
    assert scores.mean() >= 0.9


@pytest.mark.slow
def test_baselines_grid_search_in_parallel_at_paper_protocol():
    """GridSearchCV(n_jobs=2) searches n_points and model size at 1/10 training."""
    X, y = make_class_motions(n_per_class=10, n_frames=(40, 60))
    pipe = make_pipeline(LowPassResampler(n_points=10), GMMSequenceClassifier())
    grid = GridSearchCV(
        pipe,
        {
            "lowpassresampler__n_points": [10, 20],
            "gmmsequenceclassifier__n_components": [1, 2],
        },
        cv=InvertedStratifiedKFold(n_splits=10),
        n_jobs=2,
    )
    grid.fit(X, y)
    assert grid.best_score_ >= 0.9
    assert set(grid.best_params_) == {
        "lowpassresampler__n_points",
        "gmmsequenceclassifier__n_components",
    }


def test_baseline_values_near_1e300_scaled_without_overflow(estimator):
    """Channels near 1e300 standardise like ordinary ones: same scores, no overflow."""
    X, y = make_class_motions()
    big = [m * 2.0**996 for m in X]  # about 6.7e299; a power of two is exact
    ordinary = clone(estimator).fit(X, y)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)  # numpy's overflow warning
        huge = clone(estimator).fit(big, y)
        scores = huge.predict_proba(big)
    assert np.isfinite(huge.channel_scale_).all()
    np.testing.assert_array_equal(
        huge.channel_scale_, ordinary.channel_scale_ * 2.0**996
    )
    np.testing.assert_array_equal(scores, ordinary.predict_proba(X))


def test_baseline_values_near_1e300_recognised(estimator):
    """Motions scaled by 1e300 are recognised as well as the ordinary ones."""
    X, y = make_class_motions(n_per_class=6)
    big = [m * 1e300 for m in X]
    clf = clone(estimator).fit(big[::2], y[::2])
    assert len(set(clf.predict(big[1::2]))) == 3
    assert clf.score(big[1::2], y[1::2]) >= 0.9


def test_baseline_unstandardised_values_near_1e300_refused(estimator):
    """Without standardisation, values whose squares overflow are refused at fit."""
    X, y = make_class_motions()
    X[5] = X[5] * 1e300
    estimator.set_params(standardize=False)
    with pytest.raises(
        ValueError,
        match=r"X\[5\] has values of magnitude .*e\+300.*"
        "squares overflow.*standardize=True",
    ):
        estimator.fit(X, y)


def test_baseline_predict_motion_far_outside_training_range_refused(estimator):
    """A test motion whose standardised values overflow when squared is refused."""
    X, y = make_class_motions()
    estimator.fit(X, y)
    X_test = [m.copy() for m in X[:4]]
    X_test[2][3, 1] = 1e200
    with pytest.raises(ValueError, match=r"X\[2\] has values of magnitude 1.*e\+200"):
        estimator.predict(X_test)


def test_standardiser_equals_numpy_bit_for_bit():
    """The overflow-safe standardiser gives numpy's mean and std exactly."""
    rng = np.random.default_rng(3)
    X = [rng.normal(loc=5.0, scale=3.0, size=(n, 4)) for n in (7, 11, 30)]
    mean, scale = _standardiser(X)
    frames = np.concatenate(X)
    np.testing.assert_array_equal(mean, frames.mean(axis=0))
    np.testing.assert_array_equal(scale, frames.std(axis=0))


def test_standardiser_keeps_tiny_channels_moving():
    """A channel of amplitude 1e-200 is scaled, not mistaken for a constant."""
    rng = np.random.default_rng(4)
    X = [
        np.column_stack([rng.normal(size=n), 1e-200 * rng.normal(size=n)])
        for n in (20, 30)
    ]
    _, scale = _standardiser(X)
    assert scale[1] != 1.0
    np.testing.assert_allclose(
        scale[1] * 1e200, np.concatenate([m[:, 1] * 1e200 for m in X]).std()
    )


def test_baseline_chunked_scores_equal_unchunked(estimator):
    """Scoring in chunks of one motion gives the scores of one chunk."""
    X, y = make_class_motions()
    estimator.fit(X, y)
    whole = estimator._class_scores(X, chunk_bytes=2**40)
    one_by_one = estimator._class_scores(X, chunk_bytes=1)
    np.testing.assert_allclose(one_by_one, whole, rtol=1e-12)


def test_baseline_predict_is_scored_in_several_chunks(monkeypatch):
    """A large enough input is split into chunks bounded by the budget."""
    X, y = make_class_motions(n_per_class=8, n_frames=(50, 50))
    clf = TimeClusteringClassifier(n_clusters=2).fit(X, y)
    seen = []
    score = TimeClusteringClassifier._score_class

    def spy(self, model, motions):
        seen.append(len(motions))
        return score(self, model, motions)

    monkeypatch.setattr(TimeClusteringClassifier, "_score_class", spy)
    monkeypatch.setattr(_base, "MIN_CHUNK_BYTES", 1)
    expected = clf.predict(X)
    assert len(seen) > len(clf.classes_)  # more than one chunk per class
    monkeypatch.setattr(_base, "MIN_CHUNK_BYTES", 2**40)
    np.testing.assert_array_equal(clf.predict(X), expected)


def test_baseline_chunks_cover_the_motions_in_order_within_the_frame_budget(
    monkeypatch,
):
    """Chunks are consecutive, cover every motion and fit the frames' budget."""
    rng = np.random.default_rng(0)
    lengths = [5, 7, 3, 9, 2, 2, 30, 4, 12, 6]
    X = [rng.normal(size=(n, 2)) for n in lengths]
    y = [0, 1] * 5
    clf = TimeClusteringClassifier(n_clusters=2).fit(X, y)
    seen = []
    score = TimeClusteringClassifier._score_class

    def spy(self, model, motions):
        if model is self.class_models_[0]:
            seen.append([len(m) for m in motions])
        return score(self, model, motions)

    monkeypatch.setattr(TimeClusteringClassifier, "_score_class", spy)
    per_frame = 8 * 2 * (clf._score_copies + 1)
    chunked = clf._class_scores(X, chunk_bytes=10 * per_frame)
    assert sum(seen, []) == lengths
    assert len(seen) > 1
    for chunk in seen:
        assert sum(chunk) <= 10 or len(chunk) == 1
    np.testing.assert_array_equal(chunked, clf._class_scores(X, chunk_bytes=2**40))


def test_baseline_binary_decision_function_is_1d_for_roc_auc(estimator):
    """Binary decision_function is (n,), positive for classes_[1]; roc_auc works."""
    X, y = make_class_motions(n_classes=2, n_per_class=10, n_frames=(40, 60))
    names = np.array(["grasp", "pinch"])[y]
    estimator.fit(X, names)
    scores = estimator.decision_function(X)
    assert scores.shape == (len(X),)
    per_class = estimator._class_scores(X)
    np.testing.assert_allclose(scores, per_class[:, 1] - per_class[:, 0])
    np.testing.assert_array_equal(
        estimator.predict(X), estimator.classes_[(scores > 0).astype(int)]
    )
    pipe = make_pipeline(LowPassResampler(n_points=15), clone(estimator))
    auc = cross_val_score(pipe, X, names, cv=StratifiedKFold(5), scoring="roc_auc")
    assert auc.shape == (5,) and auc.min() >= 0.9


def test_baseline_multiclass_decision_function_keeps_one_column_per_class(estimator):
    """With three classes decision_function is (n, 3), the per-class scores."""
    X, y = make_class_motions()
    estimator.fit(X, y)
    np.testing.assert_array_equal(
        estimator.decision_function(X), estimator._class_scores(X)
    )
    assert estimator.decision_function(X).shape == (len(X), 3)


@pytest.mark.parametrize(
    "est",
    [
        TimeClusteringClassifier(n_clusters=3, max_iter=4, tol=0.0),
        GMMSequenceClassifier(n_components=2, max_iter=4, tol=0.0, random_state=0),
        HMMSequenceClassifier(n_states=3, max_iter=4, tol=0.0, random_state=0),
    ],
    ids=IDS,
)
def test_baseline_has_n_iter_per_class(est):
    """Every baseline has a fitted n_iter_: one count per class, at most max_iter."""
    X, y = make_class_motions()
    unfitted = clone(est)
    assert not hasattr(unfitted, "n_iter_")
    clf = unfitted.fit(X, y)
    assert clf.n_iter_.shape == (3,)
    assert clf.n_iter_.dtype.kind == "i"
    np.testing.assert_array_equal(clf.n_iter_, 4)  # tol=0 runs to the limit


def test_baseline_n_iter_counts_the_class_models_iterations():
    """n_iter_ is what each class model reports (GMM's n_iter_, HMM's monitor)."""
    X, y = make_class_motions()
    gmm = GMMSequenceClassifier(n_components=2, random_state=0).fit(X, y)
    assert gmm.n_iter_.tolist() == [m.n_iter_ for m in gmm.class_models_]
    hmm = HMMSequenceClassifier(n_states=3, random_state=0).fit(X, y)
    assert hmm.n_iter_.tolist() == [m.monitor_.iter for m in hmm.class_models_]
    tc = TimeClusteringClassifier(n_clusters=3).fit(X, y)
    assert tc.n_iter_.tolist() == [m.n_iter for m in tc.class_models_]


def test_baseline_iteration_limit_named_max_iter_everywhere():
    """The three baselines name their iteration limit max_iter (HMM's was n_iter)."""
    for est in (
        TimeClusteringClassifier(),
        GMMSequenceClassifier(),
        HMMSequenceClassifier(),
    ):
        params = est.get_params()
        assert "max_iter" in params and "n_iter" not in params


def test_baseline_base_docstring_names_only_existing_hooks():
    """The base module documents only hooks that exist (no phantom _fit_shared)."""
    named = set(re.findall(r"``(_\w+)\(", _base.__doc__))
    assert named == {"_fit_class", "_score_class"}
    for hook in named:
        assert hasattr(_base.BaseSequenceClassifier, hook)
    assert not hasattr(_base.BaseSequenceClassifier, "_fit_shared")


def test_baseline_chunk_budget_is_bounded_and_follows_working_memory():
    """Chunks take a quarter of the input, within fixed bounds and working_memory."""
    from sklearn import config_context

    m = 21
    small = _base._chunk_budget(np.array([300] * 10), m)
    large = _base._chunk_budget(np.array([300] * 100_000), m)
    assert small == _base.MIN_CHUNK_BYTES
    assert large == _base.MAX_CHUNK_BYTES
    middle = _base._chunk_budget(np.array([300] * 1000), m)
    assert middle == 8 * 300 * 1000 * m // 4
    with config_context(working_memory=1):
        assert _base._chunk_budget(np.array([300] * 100_000), m) == 2**20
