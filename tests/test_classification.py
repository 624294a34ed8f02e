"""Tests of CopulaTemplateClassifier."""

import numpy as np
import pandas as pd
import pytest
from _phase_motions import dataset as _phase_dataset
from _phase_motions import rho as _rho
from scipy.spatial.distance import minkowski
from scipy.stats import spearmanr
from sklearn.model_selection import GridSearchCV, StratifiedKFold, cross_val_score
from sklearn.pipeline import make_pipeline

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula.distances import tnorm_distances


def _class_motion(rng, label, n_frames):
    """Smoothed noise whose channel couplings depend on the class."""
    noise = rng.normal(size=(n_frames + 4, 4))
    walk = sum(noise[i : i + n_frames] for i in range(5))
    sign = 1.0 if label in (0, "a") else -1.0
    return np.column_stack(
        [
            walk[:, 0],
            sign * walk[:, 0] + 0.5 * walk[:, 1],
            walk[:, 2],
            walk[:, 3] + (0.8 if label in (2, "c") else 0.0) * walk[:, 2],
        ]
    )


def _dataset(labels=(0, 1, 2), n_per_class=6, seed=0):
    rng = np.random.default_rng(seed)
    y = np.repeat(np.asarray(labels), n_per_class)
    X = [_class_motion(rng, label, int(rng.integers(60, 100))) for label in y]
    return X, y


def _scipy_rho(motion):
    """Spearman matrix from scipy, with the project's constant-channel rule."""
    rho = np.atleast_2d(spearmanr(motion).statistic)
    rho = np.nan_to_num(rho, nan=0.0)
    np.fill_diagonal(rho, 1.0)
    return rho


def test_fit_templates_are_weighted_means_of_scipy_spearman():
    """templates_ equal eq. 9 computed from scipy's Spearman matrices."""
    X, y = _dataset()
    w = np.random.default_rng(1).uniform(0.5, 2.0, size=len(y))
    clf = CopulaTemplateClassifier().fit(X, y, sample_weight=w)
    for k, label in enumerate(clf.classes_):
        idx = np.flatnonzero(y == label)
        expected = sum(w[i] * _scipy_rho(X[i]) for i in idx) / w[idx].sum()
        np.testing.assert_allclose(clf.templates_[k], expected, atol=1e-12)


@pytest.mark.parametrize("t", [1, 1.5, 2, 3.7, np.inf])
def test_transform_is_eq10_tnorm_distance(t):
    """transform equals the Minkowski distance of the flattened matrices."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier(t=t).fit(X, y)
    D = clf.transform(X[:3])
    for i in range(3):
        u = _scipy_rho(X[i]).ravel()
        for k in range(len(clf.classes_)):
            p = clf.templates_[k].ravel()
            expected = np.abs(u - p).max() if np.isinf(t) else minkowski(u, p, p=t)
            assert D[i, k] == pytest.approx(expected, rel=1e-10, abs=1e-12)


def test_thresholds_are_eq11():
    """thresholds_ are the templates' total absolute value over alpha."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier(alpha=10).fit(X, y)
    expected = [np.abs(P).sum() / 10 for P in clf.templates_]
    np.testing.assert_allclose(clf.thresholds_, expected)


def test_thresholds_infinite_without_alpha():
    """With alpha=None the thresholds are infinite and nothing is rejected."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier().fit(X, y)
    assert np.all(np.isinf(clf.thresholds_))
    assert set(clf.predict(X)) <= set(clf.classes_)


def test_predict_is_nearest_template():
    """predict returns the class of the least distance."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier().fit(X, y)
    np.testing.assert_array_equal(
        clf.predict(X), clf.classes_[clf.transform(X).argmin(axis=1)]
    )


def test_recognises_separable_classes():
    """Classes that differ in channel coupling are recognised."""
    X, y = _dataset(n_per_class=10)
    Xte, yte = _dataset(n_per_class=10, seed=5)
    assert CopulaTemplateClassifier().fit(X, y).score(Xte, yte) >= 0.9


def test_one_motion_per_class_works():
    """The paper's protocol gives one training motion per class."""
    X, y = _dataset(n_per_class=1)
    clf = CopulaTemplateClassifier().fit(X, y)
    assert clf.templates_.shape == (3, 4, 4)
    assert clf.predict(X).tolist() == y.tolist()


def test_alpha_rejects_far_motions_as_unknown():
    """A motion beyond every threshold gets unknown_label; near ones do not."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier(alpha=1.0, unknown_label=99).fit(X, y)
    D = clf.transform(X)
    nearest = D.argmin(axis=1)
    expected_reject = D[np.arange(len(X)), nearest] > clf.thresholds_[nearest]
    pred = clf.predict(X)
    np.testing.assert_array_equal(pred == 99, expected_reject)
    strict = CopulaTemplateClassifier(alpha=1e6, unknown_label=99).fit(X, y)
    assert np.all(strict.predict(X) == 99)


def test_unknown_label_auto_depends_on_class_type():
    """'auto' is -1 for integer classes and 'unknown' for string classes."""
    X, y = _dataset()
    assert CopulaTemplateClassifier().fit(X, y).unknown_label_ == -1
    Xs, ys = _dataset(labels=("a", "b", "c"))
    assert CopulaTemplateClassifier().fit(Xs, ys).unknown_label_ == "unknown"


def test_unknown_string_label_with_integer_classes_keeps_types():
    """Rejected motions get a string label while others keep their integers."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier(alpha=1e6, unknown_label="none").fit(X, y)
    clf.thresholds_ = clf.thresholds_.copy()
    clf.thresholds_[0] = np.inf
    pred = clf.predict(X)
    assert pred.dtype == object
    assert {type(v) for v in pred} <= {str, np.int64, int}
    assert "none" in set(pred)


def test_unknown_label_colliding_with_a_class_raises():
    """With alpha set, unknown_label may not be one of the classes."""
    X, y = _dataset()
    with pytest.raises(ValueError, match="unknown_label=1 is one of the classes"):
        CopulaTemplateClassifier(alpha=10, unknown_label=1).fit(X, y)


@pytest.mark.parametrize("labels", [(-1, 1), ("unknown", "open")])
def test_labels_like_unknown_accepted_without_alpha(labels):
    """Classes {-1, 1} or one named "unknown" are accepted when nothing is rejected."""
    X, y = _dataset()
    y2 = np.where(y == y[0], labels[0], labels[1])
    clf = CopulaTemplateClassifier().fit(X, y2)
    assert set(clf.predict(X)) <= set(labels)
    auto = CopulaTemplateClassifier(alpha=10).fit(X, y2).unknown_label_
    assert auto not in labels  # "auto" steps aside from the classes
    with pytest.raises(ValueError, match="is one of the classes"):
        CopulaTemplateClassifier(alpha=10, unknown_label=labels[0]).fit(X, y2)


def test_string_and_integer_labels_agree():
    """String labels give the same predictions as their integer codes."""
    X, y = _dataset()
    codes = np.array(["a", "b", "c"])
    a = CopulaTemplateClassifier().fit(X, y).predict(X)
    b = CopulaTemplateClassifier().fit(X, codes[y]).predict(X)
    np.testing.assert_array_equal(codes[a], b)


def test_label_permutation_invariance():
    """Renaming the classes renames the predictions and nothing else."""
    X, y = _dataset()
    perm = np.array([2, 0, 1])
    a = CopulaTemplateClassifier().fit(X, y).predict(X)
    b = CopulaTemplateClassifier().fit(X, perm[y]).predict(X)
    np.testing.assert_array_equal(perm[a], b)


def test_predict_proba_is_softmax_of_minus_distances():
    """predict_proba sums to one and its argmax is the nearest template."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier().fit(X, y)
    P = clf.predict_proba(X)
    D = clf.transform(X)
    expected = np.exp(-D) / np.exp(-D).sum(axis=1, keepdims=True)
    np.testing.assert_allclose(P, expected)
    np.testing.assert_array_equal(clf.classes_[P.argmax(axis=1)], clf.predict(X))


def test_decision_function_shapes():
    """Multiclass: minus distances; binary: one column, positive for classes_[1]."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier().fit(X, y)
    np.testing.assert_allclose(clf.decision_function(X), -clf.transform(X))
    Xb, yb = _dataset(labels=(0, 1))
    clfb = CopulaTemplateClassifier().fit(Xb, yb)
    scores = clfb.decision_function(Xb)
    assert scores.shape == (len(yb),)
    np.testing.assert_array_equal(scores > 0, clfb.predict(Xb) == 1)


def test_sample_weight_zero_drops_a_motion():
    """A zero weight removes a motion from its template."""
    X, y = _dataset()
    w = np.ones(len(y))
    w[0] = 0.0
    a = CopulaTemplateClassifier().fit(X, y, sample_weight=w)
    b = CopulaTemplateClassifier().fit(X[1:], y[1:])
    np.testing.assert_allclose(a.templates_, b.templates_)


def test_n_jobs_gives_same_templates():
    """Parallel computation of the matrices gives the serial result."""
    X, y = _dataset()
    a = CopulaTemplateClassifier().fit(X, y).templates_
    b = CopulaTemplateClassifier(n_jobs=2).fit(X, y).templates_
    np.testing.assert_allclose(a, b)


def test_dataframes_set_feature_names():
    """DataFrame motions give feature_names_in_, checked again at predict."""
    X, y = _dataset()
    cols = ["thumb", "index", "middle", "ring"]
    frames = [pd.DataFrame(m, columns=cols) for m in X]
    clf = CopulaTemplateClassifier().fit(frames, y)
    assert list(clf.feature_names_in_) == cols
    renamed = [f.rename(columns={"ring": "little"}) for f in frames]
    with pytest.raises(ValueError, match="channel names"):
        clf.predict(renamed)


def test_3d_array_input_equals_list_input():
    """A 3-D array and the list of its motions give the same model."""
    rng = np.random.default_rng(3)
    y = np.repeat([0, 1], 4)
    X3 = np.stack([_class_motion(rng, label, 50) for label in y])
    a = CopulaTemplateClassifier().fit(X3, y)
    b = CopulaTemplateClassifier().fit(list(X3), y)
    np.testing.assert_allclose(a.templates_, b.templates_)


def test_constant_channel_gives_finite_distances():
    """A channel constant in every motion never makes a distance NaN."""
    X, y = _dataset()
    for m in X:
        m[:, 2] = 3.0
    clf = CopulaTemplateClassifier().fit(X, y)
    assert np.isfinite(clf.transform(X)).all()


@pytest.mark.parametrize(
    ("X", "y", "kwargs", "match"),
    [
        ([np.full((5, 2), np.nan)] * 2, [0, 1], {}, "NaN"),
        ([np.full((5, 2), np.inf)] * 2, [0, 1], {}, "infinity"),
        ([np.zeros((5, 2)), np.zeros((5, 3))], [0, 1], {}, "channels"),
        ([np.zeros(5), np.zeros(5)], [0, 1], {}, "2-D"),
        ([], [], {}, "zero motions"),
        ([np.zeros((1, 2))] * 2, [0, 1], {}, "frame"),
        ([np.ones((5, 2))] * 2, [0, 0], {}, "one class"),
        ([np.ones((5, 2))] * 2, [0, 1, 1], {}, "3 labels"),
        ([np.array([["x", "y"]] * 3)] * 2, [0, 1], {}, "non-numeric"),
        ([np.ones((5, 2))] * 2, [0, 1], {"sample_weight": [1, -1]}, "(?i)negative"),
        ([np.ones((5, 2))] * 3, [0, 1, 1], {"sample_weight": [0, 1, 1]}, "zero"),
    ],
)
def test_fit_bad_input_raises(X, y, kwargs, match):
    """Bad input to fit gets a clear error naming the problem."""
    with pytest.raises(ValueError, match=match):
        CopulaTemplateClassifier().fit(X, y, **kwargs)


@pytest.mark.parametrize(
    ("params", "match"),
    [
        ({"t": 0.5}, "'t' parameter"),
        ({"alpha": 0}, "'alpha' parameter"),
        ({"measure": "pearson"}, "'measure' parameter"),
    ],
)
def test_fit_bad_parameters_raise(params, match):
    """Invalid parameters are refused at fit with the parameter's name."""
    X, y = _dataset()
    with pytest.raises(ValueError, match=match):
        CopulaTemplateClassifier(**params).fit(X, y)


def test_predict_channel_mismatch_raises():
    """Motions with another channel count than in fit are refused."""
    X, y = _dataset()
    clf = CopulaTemplateClassifier().fit(X, y)
    with pytest.raises(ValueError, match="3 channels.*fitted with 4"):
        clf.predict([m[:, :3] for m in X])


def test_pipeline_cross_val_score():
    """The paper's pipeline runs under cross_val_score with a stratified splitter."""
    X, y = _dataset(n_per_class=10)
    pipe = make_pipeline(LowPassResampler(n_points=15), CopulaTemplateClassifier())
    scores = cross_val_score(pipe, X, y, cv=StratifiedKFold(5), error_score="raise")
    assert scores.shape == (5,) and scores.mean() >= 0.8


@pytest.mark.slow
def test_pipeline_grid_search_parallel():
    """GridSearchCV over n_points, alpha and t runs with two workers."""
    X, y = _dataset(n_per_class=6)
    pipe = make_pipeline(LowPassResampler(), CopulaTemplateClassifier())
    grid = {
        "lowpassresampler__n_points": [10, 20],
        "copulatemplateclassifier__alpha": [None, 10.0],
        "copulatemplateclassifier__t": [1.0, 2.0, np.inf],
    }
    search = GridSearchCV(pipe, grid, cv=3, n_jobs=2, error_score="raise").fit(X, y)
    assert len(search.cv_results_["params"]) == 12
    assert np.isfinite(search.cv_results_["mean_test_score"]).all()


def test_large_t_distances_do_not_underflow_to_equal_rows():
    """t=1e6 (once 30% equal rows, accuracy 0.52 vs 0.69) acts as the max norm."""
    from skcopula.datasets import make_hand_motions

    X, y = make_hand_motions(
        "grasp", n_subjects=1, n_repeats=4, random_state=0, return_X_y=True
    )
    X = LowPassResampler(n_points=15).fit_transform(X)
    big = CopulaTemplateClassifier(t=1e6).fit(X, y)
    D = big.transform(X)
    assert np.isfinite(D).all() and not np.any(np.ptp(D, axis=1) == 0)
    assert D.min() > 0
    inf = CopulaTemplateClassifier(t=np.inf).fit(X, y)
    np.testing.assert_allclose(D, inf.transform(X), rtol=1e-4)
    assert abs(big.score(X, y) - inf.score(X, y)) < 0.02


def _traced_peak(func):
    import tracemalloc

    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        func()
        return tracemalloc.get_traced_memory()[1] - before
    finally:
        tracemalloc.stop()


def test_classifier_predict_memory_within_input_size_many_channels(monkeypatch):
    """With as many channels as frames, predict holds one block of matrices."""
    from skcopula import classification

    rng = np.random.default_rng(0)
    X = rng.normal(size=(400, 40, 40))  # the matrices are as large as X
    clf = CopulaTemplateClassifier().fit(X[:20], np.arange(20) % 2)
    monkeypatch.setattr(classification, "_BLOCK_BYTES", 2**18, raising=False)
    clf.predict(X[:2])
    assert _traced_peak(lambda: clf.predict(X)) < 0.5 * X.nbytes


def test_classifier_blocks_change_no_distance(monkeypatch):
    """Distances are bit-identical in one block and in blocks of a few motions."""
    from skcopula import classification

    rng = np.random.default_rng(1)
    X = rng.normal(size=(50, 30, 6))
    clf = CopulaTemplateClassifier(measure="kendall", t=1.5).fit(X, np.arange(50) % 3)
    whole = clf.transform(X)
    monkeypatch.setattr(classification, "_BLOCK_BYTES", 8 * 36 * 7)
    assert np.array_equal(clf.transform(X), whole)


def test_classifier_leave_one_out_equals_brute_force():
    """The paper's classifier's leave-one-out distances rebuild eq. 9 without the motion."""
    X, y = _phase_dataset(n_per_class=4)
    clf = CopulaTemplateClassifier(t=3.0).fit(X, y)
    S = np.array([_rho(m) for m in X])
    expected = [
        tnorm_distances(S[i], S[(y == y[i]) & (np.arange(len(y)) != i)].mean(0), 3.0)[
            0, 0
        ]
        for i in range(len(y))
    ]
    np.testing.assert_allclose(clf.leave_one_out_distances(X, y), expected)
