"""Tests of CopulaRecognizer, the recommended recogniser, and its LOO ridge."""

import pickle

import numpy as np
import pandas as pd
import pytest
from _decisions import assert_same_but_for_a_common_term
from sklearn.base import clone
from sklearn.exceptions import NotFittedError
from sklearn.linear_model import Ridge, RidgeCV
from sklearn.model_selection import cross_val_score

from skcopula.model_selection import InvertedStratifiedKFold
from skcopula.recognizer import (
    DEFAULT_EXPERTS,
    EXPERTS,
    MIN_TREES,
    N_TREES,
    TREE_MOTIONS,
    TREES_MIN_MOTIONS,
    TREES_MIN_PER_CLASS,
    VIEWS,
    CopulaRecognizer,
    View,
    loo_ridge,
    serial_lags,
)


def _motion(rng, k, n_frames, n_channels=3, noise=0.1):
    """A noisy multi-channel oscillation whose frequency and phases depend on k."""
    t = np.linspace(0.0, 1.0, n_frames)[:, None]
    phase = np.linspace(0.0, 2.0, n_channels)[None, :] * (k + 1)
    return np.sin(2 * np.pi * (k + 1) * t + phase) + noise * rng.normal(
        size=(n_frames, n_channels)
    )


def _data(n_classes=3, per_class=4, n_channels=3, lengths=(60, 100), seed=0):
    rng = np.random.default_rng(seed)
    X, y = [], []
    for k in range(n_classes):
        for _ in range(per_class):
            n = int(rng.integers(lengths[0], lengths[1] + 1))
            X.append(_motion(rng, k, n, n_channels))
            y.append(f"c{k}")
    return X, np.asarray(y)


@pytest.fixture(scope="module")
def fitted():
    X, y = _data()
    return CopulaRecognizer().fit(X, y), X, y


def test_recognizer_one_motion_per_class():
    """One training motion per class fits and predicts known labels."""
    X, y = _data(n_classes=4, per_class=1)
    model = CopulaRecognizer().fit(X, y)
    X_test, y_test = _data(n_classes=4, per_class=3, seed=1)
    pred = model.predict(X_test)
    assert set(pred) <= set(y)
    assert np.isfinite(model.temperature_)
    assert model.temperatures_["ridge"] == 1.0  # no held-out decision exists
    assert np.allclose(model.predict_proba(X_test).sum(axis=1), 1.0)


def test_recognizer_class_of_one_among_bigger():
    """A class with a single motion among classes of five does not break fit."""
    X, y = _data(n_classes=3, per_class=5)
    keep = np.r_[np.arange(10), 10]  # c2 keeps one motion
    model = CopulaRecognizer().fit([X[i] for i in keep], y[keep])
    assert model.classes_.tolist() == ["c0", "c1", "c2"]
    assert model.predict(X).shape == (15,)


@pytest.mark.parametrize("n_channels", [2, 100])
def test_recognizer_channel_counts(n_channels):
    """Two and a hundred channels give one feature table and valid decisions."""
    # more frames than channels: shorter motions would read as channel-major
    X, y = _data(n_classes=2, per_class=3, n_channels=n_channels, lengths=(120, 160))
    model = CopulaRecognizer().fit(X, y)
    assert model.n_features_in_ == n_channels
    assert model.coef_.shape == (2, len(model.feature_names_out_))
    assert model.decision_function(X).shape == (6,)


def test_recognizer_variable_and_short_lengths():
    """Motions of 5 to 400 frames are re-sampled; 3-D input gives the same answer."""
    X, y = _data(lengths=(5, 400))
    model = CopulaRecognizer().fit(X, y)
    assert model.predict(X).shape == (len(X),)
    X3, y3 = _data(lengths=(80, 80))
    a = CopulaRecognizer().fit(X3, y3).decision_function(X3)
    b = CopulaRecognizer().fit(np.stack(X3), y3).decision_function(np.stack(X3))
    np.testing.assert_allclose(a, b)


def test_recognizer_predict_proba_rows_sum_to_one(fitted):
    """predict_proba has a column per class, rows sum to 1, argmax is predict."""
    model, X, _ = fitted
    proba = model.predict_proba(X)
    assert proba.shape == (len(X), 3)
    np.testing.assert_allclose(proba.sum(axis=1), 1.0)
    assert np.all(model.classes_[proba.argmax(axis=1)] == model.predict(X))


def test_recognizer_decision_function_shapes(fitted):
    """Multiclass decisions have a column per class; binary ones are 1-D."""
    model, X, y = fitted
    assert model.decision_function(X).shape == (len(X), 3)
    two = y != "c2"
    binary = CopulaRecognizer().fit([X[i] for i in np.flatnonzero(two)], y[two])
    scores = binary.decision_function(X)
    assert scores.shape == (len(X),)
    assert np.all(binary.classes_[(scores > 0).astype(int)] == binary.predict(X))


@pytest.fixture(scope="module")
def fitted_with_trees():
    X, y = _data(per_class=22, lengths=(40, 60))
    return CopulaRecognizer(experts=EXPERTS).fit(X, y), X, y


def test_recognizer_coef_reproduces_decision(fitted_with_trees):
    """coef_ and the trees' weighted log-votes give the decision.

    Up to a term common to all classes: ``features @ coef_.T + intercept_``
    is the linear experts' part, the trees add their pool weight times the
    logarithm of their vote shares (floored at half a tree's vote).
    """
    model, X, _ = fitted_with_trees
    assert set(model.pool_weights_) == {"linear", "trees"}
    vote = model.pipeline_[-1]
    features = model.pipeline_[:-1].transform(X)
    votes = vote.trees_.predict_proba(features)
    linear = features @ model.coef_.T + model.intercept_
    floor = 0.5 / len(vote.trees_.estimators_)
    linear += model.pool_weights_["trees"] * np.log(np.maximum(votes, floor))
    decision = model.decision_function(X)
    assert_same_but_for_a_common_term(linear, decision)
    assert len(model.alpha_) == len(model.view_slices_) == len(VIEWS)
    assert all(a in model.alphas for a in model.alpha_)


@pytest.mark.parametrize(
    ("experts", "per_class"),
    [
        (("ridge", "template"), 22),
        (("ridge", "template", "trees"), 4),
        (("ridge", "template", "trees"), 21),
    ],
)
def test_recognizer_linear_experts_coef_is_the_whole_decision(experts, per_class):
    """Without the trees and the neighbour, coef_ alone gives the decision.

    The trees stay out when asked to, when a class has fewer than 5
    training motions and with fewer than 64 motions (3 classes of 21).
    """
    X, y = _data(per_class=per_class, lengths=(40, 60))
    model = CopulaRecognizer(experts=experts).fit(X, y)
    assert model.pool_weights_ == {"linear": 1.0}
    assert not hasattr(model.pipeline_[-1], "trees_")
    assert not hasattr(model, "feature_importances_")
    features = model.pipeline_[:-1].transform(X)
    linear = features @ model.coef_.T + model.intercept_
    decision = model.decision_function(X)
    assert_same_but_for_a_common_term(linear, decision)


def test_recognizer_defaults_grow_trees_from_64_motions_5_a_class():
    """The defaults are all four experts; the trees join from 64 motions, 5 a class.

    With 63 motions, or 68 of which one class has 4, the model is the
    linear experts' with the neighbour among them (the same decisions as
    ``experts=("ridge", "template", "neighbour")``); with 64 motions, or 69
    of which one class has 5, 200 trees join the pool and the neighbour
    stays out.
    """
    assert DEFAULT_EXPERTS == EXPERTS == ("ridge", "template", "neighbour", "trees")
    assert CopulaRecognizer().experts == EXPERTS
    assert (TREES_MIN_MOTIONS, TREES_MIN_PER_CLASS) == (64, 5)
    X, y = _data(n_classes=5, per_class=16, lengths=(30, 40))
    c0, rest = np.flatnonzero(y == "c0"), np.flatnonzero(y != "c0")
    joins = {64: rest, 69: np.r_[c0[:5], rest]}
    stays_out = {63: rest[1:], 68: np.r_[c0[:4], rest]}
    for n, keep in joins.items():
        assert len(keep) == n
        model = CopulaRecognizer().fit([X[i] for i in keep], y[keep])
        assert set(model.pool_weights_) == {"linear", "trees"}
        assert set(model.temperatures_) == {"ridge", "template"}
        assert len(model.pipeline_[-1].trees_.estimators_) == N_TREES == 200
    for n, keep in stays_out.items():
        assert len(keep) == n
        X_, y_ = [X[i] for i in keep], y[keep]
        gated = CopulaRecognizer().fit(X_, y_)
        assert gated.pool_weights_ == {"linear": 1.0}
        assert set(gated.temperatures_) == {"ridge", "template", "neighbour"}
        linear = CopulaRecognizer(experts=("ridge", "template", "neighbour"))
        linear.fit(X_, y_)
        assert np.array_equal(gated.decision_function(X), linear.decision_function(X))


@pytest.mark.parametrize(
    ("n_motions", "n_trees"),
    [(10, 200), (200, 200), (201, 199), (400, 100), (1099, 36), (1250, 32), (7494, 32)],
)
def test_trees_of_the_trees_expert(n_motions, n_trees):
    """200 trees up to 200 training motions, then 40 000 / n, at least 32."""
    from skcopula.recognizer._pool import _n_trees

    assert (N_TREES, MIN_TREES, TREE_MOTIONS) == (200, 32, 40_000)
    assert _n_trees(n_motions) == n_trees


def test_trees_expert_fits_fewer_trees_on_many_motions():
    """The vote on 800 motions fits 50 trees, and floors their votes at half a tree."""
    from skcopula.recognizer import _PooledVote

    rng = np.random.default_rng(0)
    y = np.repeat(np.arange(4), 200)
    F = rng.normal(size=(800, 6)) + y[:, None]
    vote = _PooledVote(view_slices=[slice(0, 3), slice(3, 6)]).fit(F, y)
    assert len(vote.trees_.estimators_) == 50
    proba = vote.trees_.predict_proba(F[:5])
    np.testing.assert_array_equal(
        vote._log_votes(proba), np.log(np.maximum(proba, 0.5 / 50))
    )


@pytest.mark.parametrize(
    "experts",
    [
        ("ridge",),
        ("template",),
        ("trees",),
        ("ridge", "template"),
        ("ridge", "template", "trees"),
    ],
)
def test_recognizer_experts_pool(experts):
    """Each expert alone and pooled fit; a temperature per linear expert."""
    X, y = _data(per_class=22, lengths=(40, 60))
    model = CopulaRecognizer(experts=experts).fit(X, y)
    linear = [e for e in experts if e != "trees"]
    assert sorted(model.temperatures_) == sorted(linear)
    assert all(t > 0 for t in model.temperatures_.values())
    assert sorted(model.pool_weights_) == sorted(
        (["linear"] if linear else []) + (["trees"] if "trees" in experts else [])
    )
    assert all(w > 0 for w in model.pool_weights_.values())
    assert model.predict(X).shape == (len(X),)
    if "trees" in experts:
        importances = model.feature_importances_
        assert importances.shape == model.feature_names_out_.shape
        np.testing.assert_allclose(importances.sum(), 1.0)


def test_pool_weights_favour_the_expert_that_held_out_well():
    """Least held-out log-loss: a decision of noise gets less weight than a true one."""
    from skcopula.recognizer._pool import _pool_weights

    rng = np.random.default_rng(0)
    y = np.repeat(np.arange(3), 30)
    good = 2.0 * np.eye(3)[y] + rng.normal(scale=0.5, size=(90, 3))
    noise = rng.normal(size=(90, 3))
    held = np.ones(90, dtype=bool)
    weights = _pool_weights({"good": good, "noise": noise}, y, held)
    assert weights["good"] > 1.0 > 10 * weights["noise"]
    # Fewer than two held-out motions: the first expert alone.
    held[1:] = False
    assert _pool_weights({"good": good, "noise": noise}, y, held) == {
        "good": 1.0,
        "noise": 0.0,
    }


def test_recognizer_random_state_makes_fit_repeatable():
    """The same random_state gives the same trees, hence the same decisions."""
    X, y = _data(per_class=22, lengths=(40, 60))
    a = CopulaRecognizer(experts=EXPERTS, random_state=3).fit(X, y)
    b = CopulaRecognizer(experts=EXPERTS, random_state=3).fit(X, y)
    assert "trees" in a.pool_weights_
    a, b = a.decision_function(X), b.decision_function(X)
    assert np.array_equal(a, b)


def test_recognizer_leave_one_out_distances_match_refits():
    """The template expert's held-out scores equal those of refits without the motion."""
    X, y = _data(per_class=3)
    model = CopulaRecognizer(experts=("template",))
    scores = model.leave_one_out_distances(X, y)
    assert scores.shape == (len(X),)
    assert np.all(np.isfinite(scores))
    fitted = clone(model).fit(X, y)
    vote = fitted.pipeline_[-1]
    F = fitted.pipeline_[:-1].transform(X)
    i = 4
    G = (F - vote.mean_) * vote.weights_
    own = y == y[i]
    own[i] = False
    template = G[own].mean(axis=0)
    expected = np.sum((G[i] - template) ** 2) / vote.temperatures_["template"]
    np.testing.assert_allclose(scores[i], expected)


def test_recognizer_leave_one_out_distances_singleton_is_inf():
    """The motion of a class of one motion has no held-out score (inf)."""
    X, y = _data(per_class=3)
    keep = np.r_[np.arange(6), 6]
    scores = CopulaRecognizer().leave_one_out_distances([X[i] for i in keep], y[keep])
    assert np.isinf(scores[-1]) and np.all(np.isfinite(scores[:-1]))


def test_recognizer_reject_rate_rejects_an_unknown_class():
    """Template scores reject a never-trained class more than known classes."""
    X, y = _data(n_classes=4, per_class=8, seed=5)
    X_test, y_test = _data(n_classes=4, per_class=8, seed=6)
    known = y != "c3"
    model = CopulaRecognizer(experts=("template",), reject_rate=0.05).fit(
        [X[i] for i in np.flatnonzero(known)], y[known]
    )
    assert model.unknown_label_ == "unknown"
    assert model.classes_.tolist() == ["c0", "c1", "c2"]
    rejected = model.predict(X_test) == "unknown"
    assert rejected[y_test == "c3"].mean() > rejected[y_test != "c3"].mean()
    scores = model.unknown_score(X_test)
    assert np.all((scores > 1) == rejected)


def test_recognizer_reject_rate_zero_rejects_nothing():
    """reject_rate=0 gives the closed-set predictions."""
    X, y = _data()
    closed = CopulaRecognizer().fit(X, y).predict(X)
    assert np.all(CopulaRecognizer(reject_rate=0.0).fit(X, y).predict(X) == closed)


def test_recognizer_unknown_score_without_reject_rate_is_absent(fitted):
    """A closed-set model has no unknown_score (available_if), not one that raises."""
    model, X, _ = fitted
    assert not hasattr(model, "unknown_score")
    with pytest.raises(AttributeError, match="unknown_score"):
        model.unknown_score(X)


def test_recognizer_feature_names_from_dataframes():
    """DataFrame channel names reach feature_names_in_ and the feature names."""
    X, y = _data(n_channels=2)
    frames = [pd.DataFrame(m, columns=["wrist", "thumb"]) for m in X]
    model = CopulaRecognizer().fit(frames, y)
    assert model.feature_names_in_.tolist() == ["wrist", "thumb"]
    assert "rho[wrist,thumb]@1.1" in set(model.feature_names_out_)
    assert "rho[wrist->thumb]@lag0.1@1.1" in set(model.feature_names_out_)
    assert len(model.feature_names_out_) == model.coef_.shape[1]


def test_recognizer_views_subset():
    """A subset of the views gives only their columns, in the order given."""
    X, y = _data()
    model = CopulaRecognizer(views=("quantiles", "dependence")).fit(X, y)
    assert len(model.view_slices_) == 2
    assert model.feature_names_out_[0].startswith("q")
    # the dependence view: Spearman's rho, then (3 channels) the copula image
    assert model.feature_names_out_[model.view_slices_[1]][0].startswith("rho[")
    assert model.feature_names_out_[-1] == "C[d(ch1),d(ch2)]@0.75,0.75"


def test_recognizer_recognises_an_easy_generated_set():
    """Well-separated oscillations are recognised from two motions per class."""
    X, y = _data(n_classes=4, per_class=10, seed=3)
    scores = cross_val_score(CopulaRecognizer(), X, y, cv=InvertedStratifiedKFold(5))
    assert scores.mean() > 0.9


def test_recognizer_clone_pickle_and_no_work_in_init():
    """__init__ stores parameters only; clone and pickle keep the model."""
    model = CopulaRecognizer(n_points=32, views=("dependence",))
    assert not [k for k in vars(model) if k.endswith("_")]
    assert clone(model).get_params() == model.get_params()
    X, y = _data()
    model.fit(X, y)
    again = pickle.loads(pickle.dumps(model))
    np.testing.assert_allclose(again.decision_function(X), model.decision_function(X))


def test_recognizer_tags_say_3d_input():
    """The tags declare 3-D (list of motions) input, not 2-D tables."""
    tags = CopulaRecognizer().__sklearn_tags__()
    assert tags.input_tags.three_d_array and not tags.input_tags.two_d_array


def test_recognizer_not_fitted_raises():
    """predict before fit raises NotFittedError."""
    with pytest.raises(NotFittedError, match="not fitted"):
        CopulaRecognizer().predict(_data()[0])


@pytest.mark.parametrize(
    ("params", "match"),
    [
        ({"n_points": 4}, r"'n_points' parameter .* int in the range \[5, inf\)"),
        ({"n_points": 64.0}, r"'n_points' parameter .* int in the range \[5, inf\)"),
        ({"cutoff": 1.5}, r"'cutoff' parameter .* range \(0.0, 1.0\) or None"),
        ({"views": ("dependence", "kendall")}, "views must be a non-empty"),
        ({"views": ()}, "views must be a non-empty"),
        ({"views": ("lagged", "lagged")}, "views must be a non-empty"),
        ({"experts": ("svm",)}, "experts must be a non-empty"),
        ({"reject_rate": 1.0}, "reject_rate must be None or in"),
        ({"reject_rate": "5%"}, "'reject_rate' parameter .* 'float' or None"),
        ({"random_state": -1}, "'random_state' parameter .* int in the range"),
        ({"random_state": "seed"}, "'random_state' parameter .*RandomState' or None"),
        ({"views": 3}, "'views' parameter .* 'str'"),
        ({"alphas": [1.0, -1.0]}, "alphas must be a non-empty sequence of positive"),
        ({"alphas": []}, "alphas must be a non-empty sequence of positive"),
    ],
)
def test_recognizer_invalid_parameters_raise(params, match):
    """Each invalid parameter is named in a ValueError at fit."""
    X, y = _data()
    with pytest.raises(ValueError, match=match):
        CopulaRecognizer(**params).fit(X, y)


@pytest.mark.parametrize(
    ("view", "match"),
    [
        (
            View(
                features=lambda batch: np.zeros((batch.n_motions, 2)),
                names=lambda views, channels: ["a", "b", "c"],
                width=lambda views, m: 3,
            ),
            r"view 'bad' gave features of shape \(\d+, 2\) for \d+ motions; its "
            r"width is 3",
        ),
        (
            View(
                features=lambda batch: np.zeros((batch.n_motions, 3)),
                names=lambda views, channels: ["a", "b"],
                width=lambda views, m: 3,
            ),
            "view 'bad' names 2 columns; its width is 3",
        ),
    ],
)
def test_recognizer_view_inconsistent_with_its_width_raises(view, match):
    """A table entry whose features or names disagree with its width is named."""
    from skcopula.recognizer import VIEW_TABLE

    X, y = _data()
    VIEW_TABLE["bad"] = view
    try:
        with pytest.raises(ValueError, match=match):
            CopulaRecognizer(views=("quantiles", "bad")).fit(X, y)
    finally:
        del VIEW_TABLE["bad"]


def test_recognizer_single_class_raises():
    """Training motions of one class are refused."""
    X, y = _data(n_classes=1)
    with pytest.raises(ValueError, match="at least 2 classes"):
        CopulaRecognizer().fit(X, y)


def test_recognizer_label_count_mismatch_raises():
    """y with another length than X is refused."""
    X, y = _data()
    with pytest.raises(ValueError, match="labels, but X holds"):
        CopulaRecognizer().fit(X, y[:-1])


def test_recognizer_channel_mismatch_at_predict_raises(fitted):
    """Motions with another channel count than in fit are refused."""
    model, X, _ = fitted
    with pytest.raises(ValueError, match="channel"):
        model.predict([m[:, :2] for m in X])


@pytest.mark.parametrize("shape", [(30, 100), (100, 20)])
def test_loo_ridge_matches_sklearn_and_brute_force(shape):
    """Penalty and weights equal RidgeCV's; LOO predictions equal refits."""
    rng = np.random.default_rng(0)
    X = rng.normal(size=shape)
    Y = np.sign(rng.normal(size=(shape[0], 3)))
    alphas = np.logspace(-2, 4, 13)
    alpha, coef, intercept, loo = loo_ridge(X, Y, alphas)
    reference = RidgeCV(alphas=alphas).fit(X, Y)
    assert alpha == reference.alpha_
    np.testing.assert_allclose(coef.T, reference.coef_, atol=1e-10)
    np.testing.assert_allclose(intercept, reference.intercept_, atol=1e-10)
    for i in (0, 7):
        refit = Ridge(alpha=alpha).fit(np.delete(X, i, 0), np.delete(Y, i, 0))
        np.testing.assert_allclose(refit.predict(X[i : i + 1])[0], loo[i], atol=1e-10)


def test_recognizer_under_streaming_recognizer():
    """A live window is labelled as predict labels the same frames."""
    from skcopula import StreamingRecognizer

    X, y = _data(lengths=(80, 80))
    model = CopulaRecognizer().fit(X, y)
    stream = np.concatenate([X[0], X[5]])
    live = StreamingRecognizer(model, window=80, hop=40)
    assert live.mode_ == "predict"
    labels = live.predict_stream(stream)
    assert labels[79] == model.predict([stream[:80]])[0]
    assert labels[-1] == model.predict([stream[-80:]])[0]


@pytest.fixture(scope="module")
def open_set_and_many():
    """A model with rejection, fitted on few motions, and 200 equal-length motions."""
    X, y = _data(n_classes=3, per_class=5, n_channels=21, lengths=(300, 300))
    model = CopulaRecognizer(reject_rate=0.05).fit(np.stack(X), y)
    rng = np.random.default_rng(1)
    many = np.stack([_motion(rng, k % 3, 300, 21) for k in range(200)])
    return model, many


@pytest.mark.slow
@pytest.mark.parametrize(
    "method", ["predict", "decision_function", "predict_proba", "unknown_score"]
)
def test_recognizer_predict_memory_within_input_size(
    open_set_and_many, method, monkeypatch
):
    """Every predict method holds one batch at a time, not the input's features."""
    import tracemalloc

    from skcopula.recognizer import _transformer

    model, X = open_set_and_many
    monkeypatch.setattr(_transformer, "_BATCH_BYTES", 2**20, raising=False)
    getattr(model, method)(X[:2])  # first-call caches outside the measure
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        getattr(model, method)(X)
        peak = tracemalloc.get_traced_memory()[1] - before
    finally:
        tracemalloc.stop()
    assert peak < 0.5 * X.nbytes, (method, peak / X.nbytes)


@pytest.mark.slow
def test_recognizer_batches_change_no_decision(open_set_and_many, monkeypatch):
    """Decisions are bit-identical in one batch, many batches and one by one."""
    from skcopula.recognizer import _transformer

    model, X = open_set_and_many
    monkeypatch.setattr(_transformer, "_BATCH_BYTES", 2**40, raising=False)
    whole = model.decision_function(X)
    proba = model.predict_proba(X)
    unknown = model.unknown_score(X)
    alone = np.concatenate([model.decision_function(X[i : i + 1]) for i in (0, 77)])
    monkeypatch.setattr(_transformer, "_BATCH_BYTES", 2**20)
    assert np.array_equal(model.decision_function(X), whole)
    assert np.array_equal(model.predict_proba(X), proba)
    assert np.array_equal(alone, whole[[0, 77]])
    # The unknown score's Mahalanobis part is a matrix product per batch.
    np.testing.assert_allclose(model.unknown_score(X), unknown, rtol=1e-12)


def test_recognizer_autocorrelation_at_median_training_length():
    """The serial view re-samples to the median training length, within bounds."""
    X, y = _data(lengths=(150, 210))
    model = CopulaRecognizer(views=("autocorrelation",)).fit(X, y)
    views = model.pipeline_[0]
    median = int(np.rint(np.median([len(m) for m in X])))
    assert views.serial_points_ == median
    assert views.serial_lags_ == serial_lags(median)
    assert views.serial_lags_[-1] <= median / 2 < 2 * views.serial_lags_[-1]
    short = CopulaRecognizer(views=("autocorrelation",)).fit(*_data(lengths=(20, 30)))
    assert short.pipeline_[0].serial_points_ == 64  # never below n_points
    long = CopulaRecognizer(views=("autocorrelation",)).fit(*_data(lengths=(900, 990)))
    assert long.pipeline_[0].serial_points_ == 256  # never above 256
    assert model.feature_names_out_[0] == f"rho[ch0->ch0]@lag1/{median}"


def test_recognizer_autocorrelation_matches_scipy_midranks():
    """Each serial column is the rank autocorrelation of scipy's mid-ranks."""
    from scipy.stats import rankdata

    X, y = _data(lengths=(120, 120))
    model = CopulaRecognizer(views=("autocorrelation",)).fit(X, y)
    views = model.pipeline_[0]
    F = views.transform(X[:2])
    m = X[0].shape[1]
    for i in range(2):
        # Independent: re-sampling at 120 frames is the identity; velocity
        # channels are first differences after the first frame.
        V = np.hstack([X[i][1:], np.diff(X[i], axis=0)])
        c = rankdata(V, axis=0) - (len(V) + 1) / 2
        expected = [
            c[:-d, j] @ c[d:, j] / (c[:, j] @ c[:, j])
            for d in views.serial_lags_
            for j in range(2 * m)
        ]
        np.testing.assert_allclose(F[i], expected, rtol=1e-12)


def test_serial_lags_are_octaves_up_to_half():
    """serial_lags gives 1, 2, 4, ... up to half the length."""
    assert serial_lags(2) == (1,)
    assert serial_lags(64) == (1, 2, 4, 8, 16, 32)
    assert serial_lags(63) == (1, 2, 4, 8, 16)


def _serial_reference(S, lags):
    """The serial view from scipy mid-ranks of positions and velocities."""
    from scipy.stats import rankdata

    V = np.concatenate([S[:, 1:], np.diff(S, axis=1)], axis=2)
    c = rankdata(V, axis=1) - (V.shape[1] + 1) / 2
    norm = np.einsum("ntc,ntc->nc", c, c)
    columns = []
    for d in lags:
        cov = np.einsum("ntc,ntc->nc", c[:, :-d], c[:, d:])
        columns.append(np.where(norm > 0, cov / np.where(norm > 0, norm, 1.0), 0.0))
    return np.concatenate(columns, axis=1)


@pytest.mark.parametrize("kind", ["tied", "untied"])
def test_recognizer_rank_autocorrelation_equals_scipy_formula(kind, monkeypatch):
    """The serial view is the rankdata formula bit for bit, chunked or not."""
    from skcopula import _ranks
    from skcopula.recognizer._serial import _rank_autocorrelation

    rng = np.random.default_rng(1)
    S = rng.normal(size=(9, 256, 5)).cumsum(axis=1)
    if kind == "tied":  # glove-like: quantised, flat stretches, a still joint
        S = np.round(S)
        S[:, 100:140] = S[:, 100:101]
        S[3, :, 2] = 4.0
    lags = serial_lags(255)
    expected = _serial_reference(S, lags)
    assert np.array_equal(_rank_autocorrelation(S, lags), expected)
    monkeypatch.setattr(_ranks, "_CHUNK_BYTES", 1)  # one motion at a time
    assert np.array_equal(_rank_autocorrelation(S, lags), expected)
    if kind == "tied":  # the still joint and its velocity have 0 at every lag
        assert np.all(expected[3].reshape(len(lags), 10)[:, [2, 7]] == 0.0)


def test_recognizer_views_equal_the_resamplers_and_views_one_by_one():
    """The feature table of ragged motions is the one of motions alone."""
    X, y = _data(lengths=(40, 300))
    model = CopulaRecognizer().fit(X, y)
    views = model.pipeline_["views"]
    whole = views.transform(X)
    alone = np.concatenate([views.transform(X[i : i + 1]) for i in range(3)])
    assert np.array_equal(whole[:3], alone)
    # The serial view of the batch is that of resampler_'s re-sampled motions.
    from skcopula.recognizer._serial import _rank_autocorrelation

    S = views.serial_resampler_.transform(X)
    serial = _rank_autocorrelation(S, views.serial_lags_)
    columns = views.view_slices_[VIEWS.index("autocorrelation")]
    assert np.array_equal(whole[:, columns], serial / views.scale_[columns])


@pytest.mark.parametrize("lengths", [(30, 50), (200, 300)])
@pytest.mark.parametrize("quantised", [False, True])
def test_recognizer_dependence_view_equals_dependence_features(quantised, lengths):
    """The views' own Spearman ranks give DependenceFeatures' view, bit for bit.

    Short motions (serial view at n_points: one ranking for both views) and
    long ones (the serial view at its own length).
    """
    from skcopula.recognizer._serial import _rank_autocorrelation

    X, y = _data(lengths=lengths)
    if quantised:  # glove-like ties and a still joint
        X = [np.round(4 * x) for x in X]
        X[1][:, 2] = 3.0
    model = CopulaRecognizer(views=("dependence", "autocorrelation")).fit(X, y)
    views = model.pipeline_["views"]
    assert (views.serial_points_ == views.n_points) == (lengths[1] < 64)
    F = views.transform(X) * views.scale_
    Z = views.resampler_.transform(X)
    dependence, serial = views.view_slices_
    rho = views.dependence_.n_features_out_  # then the copula image (3 channels)
    assert np.array_equal(F[:, dependence][:, :rho], views.dependence_.transform(Z))
    assert dependence.stop - dependence.start == rho + 15 * 9
    S = views.serial_resampler_.transform(X)
    expected = _rank_autocorrelation(S, views.serial_lags_)
    assert np.array_equal(F[:, serial], expected)
    alone = CopulaRecognizer(views=("dependence",)).fit(X, y)
    assert np.array_equal(alone.pipeline_["views"].transform(X), F[:, dependence])


@pytest.mark.parametrize("n_classes", [2, 4])
def test_recognizer_open_set_one_pass_scores_equal_two_passes(n_classes):
    """The one-pass class and unknown scores equal decision_function's and unknown_distances'."""
    from skcopula._scores import rejection_matrix, score_matrix

    rng = np.random.default_rng(0)
    X = [
        rng.normal(size=(int(rng.integers(40, 80)), 4)).cumsum(0)
        for _ in range(8 * n_classes)
    ]
    y = np.repeat(np.arange(n_classes), 8)
    model = CopulaRecognizer(reject_rate=0.05).fit(X, y)
    inner = model.open_set_.estimator_
    T = [rng.normal(size=(60, 4)).cumsum(0) for _ in range(12)]
    S, U = model.open_set_._scores(T)
    np.testing.assert_array_equal(S, score_matrix(inner, T, n_classes))
    np.testing.assert_array_equal(U, rejection_matrix(inner, T))


@pytest.mark.parametrize("scale", [1e154, 1e200, 1e300])
def test_recognizer_features_are_scale_free_at_huge_magnitudes(scale):
    """Values of 1e154 and more: the quantile views are not zeroed."""
    from skcopula import CopulaRecognizer

    rng = np.random.default_rng(0)
    X = rng.normal(size=(12, 40, 3))
    X[1::2, :, 0] += np.linspace(0, 3, 40)
    y = [0, 1] * 6
    small = CopulaRecognizer(n_points=16).fit(X, y)
    huge = CopulaRecognizer(n_points=16).fit(X * scale, y)
    assert np.isfinite(huge.pipeline_[:-1].transform(X * scale)).all()
    np.testing.assert_allclose(
        huge.pipeline_[:-1].transform(X * scale),
        small.pipeline_[:-1].transform(X),
        atol=1e-9,
    )
    assert (huge.predict(X * scale) == small.predict(X)).all()


def _image_reference(x, y, levels):
    """C_n(i/n, j/n), i = floor(u n): a count of frames, pair by pair."""
    n = len(x)
    out = []
    for u in levels:
        for v in levels:
            tx = np.sort(x)[int(np.floor(u * n)) - 1]
            ty = np.sort(y)[int(np.floor(v * n)) - 1]
            out.append(np.count_nonzero((x <= tx) & (y <= ty)) / n)
    return out


@pytest.mark.parametrize("ties", [False, True])
def test_copula_image_is_the_empirical_copula_on_its_grid(ties):
    """Every pair's image: a count of frames, and eq. 5's grid at those points."""
    from skcopula.dependence import empirical_copula
    from skcopula.recognizer._views import IMAGE_LEVELS, copula_image

    rng = np.random.default_rng(3)
    V = rng.normal(size=(2, 63, 4))
    if ties:
        V = np.round(2 * V)
    image = copula_image(V)
    assert image.shape == (2, 6 * 9)
    n = 63
    idx = [int(np.floor(u * n)) for u in IMAGE_LEVELS]
    for k in range(2):
        pairs = [(a, b) for a in range(4) for b in range(a + 1, 4)]
        counted = [
            c
            for a, b in pairs
            for c in _image_reference(V[k, :, a], V[k, :, b], IMAGE_LEVELS)
        ]
        eq5 = [
            empirical_copula(V[k, :, a], V[k, :, b])[i - 1, j - 1]
            for a, b in pairs
            for i in idx
            for j in idx
        ]
        assert np.allclose(image[k], counted, rtol=0, atol=1e-15)
        assert np.allclose(image[k], eq5, rtol=0, atol=1e-15)


def test_copula_image_of_monotone_pairs_is_the_frechet_bounds():
    """y = x gives M(u, v) = min(u, v), y = -x gives W(u, v) = max(u + v - 1, 0)."""
    from skcopula.recognizer._views import copula_image

    x = np.random.default_rng(0).permutation(40).astype(float)
    V = np.stack([x, 2 * x + 1, -x], axis=1)[np.newaxis]  # (1, 40, 3)
    levels = (0.25, 0.5, 0.75)
    image = copula_image(V, levels=levels).reshape(3, 3, 3)  # pairs (0,1) (0,2) (1,2)
    grid = np.array(levels) * 40 / 40  # floor(u n) / n: exact at n = 40
    u, v = np.meshgrid(grid, grid, indexing="ij")
    assert np.array_equal(image[0], np.minimum(u, v))
    assert np.allclose(image[1], np.maximum(u + v - 1, 0), rtol=0, atol=1e-15)
    assert np.allclose(image[2], np.maximum(u + v - 1, 0), rtol=0, atol=1e-15)


def test_recognizer_copula_image_up_to_six_channels():
    """The dependence view holds the image of every pair at <= 6 channels only."""
    from skcopula._segments import with_velocity
    from skcopula.recognizer._views import IMAGE_MAX_CHANNELS, copula_image

    for m in (2, IMAGE_MAX_CHANNELS, IMAGE_MAX_CHANNELS + 1):
        X, y = _data(n_channels=m, per_class=2)
        model = CopulaRecognizer(views=("dependence",)).fit(X, y)
        views = model.pipeline_["views"]
        F = views.transform(X)
        Z = views.resampler_.transform(X)
        rho = views.dependence_.transform(Z)
        names = model.feature_names_out_
        if m > IMAGE_MAX_CHANNELS:
            assert np.array_equal(F, rho)
            assert not any(n.startswith("C[") for n in names)
        else:
            image = copula_image(with_velocity(Z))
            assert np.array_equal(F, np.concatenate([rho, image], axis=1))
            k = 2 * m
            assert F.shape[1] - rho.shape[1] == k * (k - 1) // 2 * 9
            assert names[rho.shape[1]] == "C[ch0,ch1]@0.25,0.25"
