"""Tests of the evaluation protocols and recognition-rate scorers."""

import pickle
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sklearn import config_context
from sklearn.base import BaseEstimator, ClassifierMixin, TransformerMixin
from sklearn.metrics import accuracy_score, make_scorer
from sklearn.model_selection import (
    GridSearchCV,
    LeaveOneGroupOut,
    StratifiedKFold,
    cross_val_score,
    cross_validate,
)
from sklearn.pipeline import Pipeline

from skcopula.metrics import (
    known_rejection_rate,
    known_rejection_rate_scorer,
    make_open_set_scorer,
    open_set_accuracy,
    open_set_accuracy_scorer,
    recognised_accuracy,
    recognised_accuracy_scorer,
    recognition_rate,
    recognition_rate_scorer,
    rejection_rate,
    rejection_rate_scorer,
    unknown_auroc,
    unknown_auroc_scorer,
    unknown_rejection_at,
    unknown_rejection_at_scorer,
    unknown_rejection_rate,
    unknown_rejection_rate_scorer,
    unknown_score,
)
from skcopula.model_selection import HeldOutClassSplit, InvertedStratifiedKFold
from skcopula.rejection import OpenSetClassifier

# --------------------------------------------------------------------------
# Helpers


class MeanSequenceClassifier(ClassifierMixin, BaseEstimator):
    """Nearest class mean of per-motion channel means; accepts lists of motions.

    With ``threshold`` set, a motion farther than it from every class mean is
    rejected as ``unknown_label_`` (-1, or "unknown" for string classes).
    """

    def __init__(self, threshold=None, scale=1.0):
        self.threshold = threshold
        self.scale = scale

    @staticmethod
    def _features(X):
        if not isinstance(X, list | np.ndarray):
            raise TypeError(f"expected a list or array of motions, got {type(X)}")
        if isinstance(X, np.ndarray) and X.ndim != 3:
            raise TypeError(f"expected a 3-D array of motions, got {X.ndim}-D")
        return np.array([np.asarray(m).mean(axis=0) for m in X])

    def fit(self, X, y):
        feats = self._features(X) * self.scale
        y = np.asarray(y)
        self.classes_ = np.unique(y)
        self.means_ = np.array([feats[y == c].mean(axis=0) for c in self.classes_])
        self.unknown_label_ = -1 if self.classes_.dtype.kind in "iu" else "unknown"
        self.n_fit_ = len(X)
        return self

    def predict(self, X):
        feats = self._features(X) * self.scale
        dist = np.linalg.norm(feats[:, None, :] - self.means_[None], axis=2)
        labels = self.classes_[dist.argmin(axis=1)]
        if self.threshold is None:
            return labels
        return np.where(dist.min(axis=1) > self.threshold, self.unknown_label_, labels)


class Identity(TransformerMixin, BaseEstimator):
    """Pass motions through unchanged."""

    def fit(self, X, y=None):
        return self

    def transform(self, X):
        return X


def _labels(counts):
    """Labels 0, 1, ... repeated ``counts[k]`` times, class-major."""
    return np.repeat(np.arange(len(counts)), counts)


def _motions(y, *, n_channels=3, ragged=True, seed=0, spread=3.0):
    """Motions whose channel means are the class index times ``spread``."""
    rng = np.random.default_rng(seed)
    out = []
    for label in np.asarray(y):
        length = int(rng.integers(8, 15)) if ragged else 10
        centre = float(label) * spread
        out.append(centre + rng.normal(size=(length, n_channels)))
    return out


def _copula_motions(y, *, seed=0, n_frames=40):
    """Motions whose channel dependence (not mean) depends on the class (0-3)."""
    pairs = [(0, 1, 1.0), (0, 1, -1.0), (1, 2, 1.0), (0, 2, 1.0)]
    rng = np.random.default_rng(seed)
    out = []
    for label in np.asarray(y):
        i, j, sign = pairs[label]
        motion = rng.normal(size=(n_frames, 3))
        motion[:, j] = sign * motion[:, i] + 0.3 * rng.normal(size=n_frames)
        out.append(motion)
    return out


def _splits(cv, X, y, groups=None):
    return [(tr.tolist(), te.tolist()) for tr, te in cv.split(X, y, groups)]


# --------------------------------------------------------------------------
# InvertedStratifiedKFold


def test_inverted_kfold_train_is_one_part_per_class():
    """With 10 motions per class and 10 splits, every train set is one per class."""
    y = _labels([10] * 5)
    for train, test in InvertedStratifiedKFold(10).split(np.zeros(len(y)), y):
        assert np.array_equal(np.bincount(y[train]), [1] * 5)
        assert np.array_equal(np.bincount(y[test]), [9] * 5)
        assert np.intersect1d(train, test).size == 0
        assert np.array_equal(np.union1d(train, test), np.arange(len(y)))


def test_inverted_kfold_known_answer_in_order():
    """Without shuffle, each class is cut into contiguous parts in order."""
    y = [0, 0, 0, 0, 1, 1, 1, 1]
    splits = _splits(InvertedStratifiedKFold(2), y, y)
    assert splits == [([0, 1, 4, 5], [2, 3, 6, 7]), ([2, 3, 6, 7], [0, 1, 4, 5])]


def test_inverted_kfold_is_stratified_kfold_swapped():
    """Train and test are StratifiedKFold's test and train, same arguments."""
    y = _labels([12, 13, 11, 10])
    X = np.zeros(len(y))
    for shuffle, seed in ((False, None), (True, 3)):
        ours = _splits(
            InvertedStratifiedKFold(5, shuffle=shuffle, random_state=seed), X, y
        )
        theirs = _splits(StratifiedKFold(5, shuffle=shuffle, random_state=seed), X, y)
        assert ours == [(te, tr) for tr, te in theirs]


@settings(max_examples=40, deadline=None)
@given(
    n_splits=st.integers(2, 5),
    extra=st.lists(st.integers(0, 7), min_size=1, max_size=5),
    seed=st.one_of(st.none(), st.integers(0, 2**16)),
)
def test_inverted_kfold_parts_properties(n_splits, extra, seed):
    """Every motion trains exactly once; parts of a class differ by at most one."""
    counts = [n_splits + e for e in extra]
    y = _labels(counts)
    cv = InvertedStratifiedKFold(n_splits, shuffle=seed is not None, random_state=seed)
    splits = list(cv.split(np.zeros(len(y)), y))
    assert len(splits) == n_splits == cv.get_n_splits()
    trained = np.concatenate([train for train, _ in splits])
    assert np.array_equal(np.sort(trained), np.arange(len(y)))
    per_class = np.array(
        [np.bincount(y[tr], minlength=len(counts)) for tr, _ in splits]
    )
    for k, n_k in enumerate(counts):
        assert set(per_class[:, k]) <= {n_k // n_splits, -(-n_k // n_splits)}
    sizes = [len(train) for train, _ in splits]
    assert max(sizes) - min(sizes) <= 1


def test_inverted_kfold_shuffle_same_seed_same_splits():
    """An int seed gives the same splits on every call."""
    y = _labels([10, 10, 10])
    cv = InvertedStratifiedKFold(5, shuffle=True, random_state=7)
    assert _splits(cv, y, y) == _splits(cv, y, y)
    other = InvertedStratifiedKFold(5, shuffle=True, random_state=7)
    assert _splits(other, y, y) == _splits(cv, y, y)


def test_inverted_kfold_shuffle_other_seed_other_splits():
    """Another seed (or no shuffle) gives other splits."""
    y = _labels([10, 10, 10])
    a = _splits(InvertedStratifiedKFold(5, shuffle=True, random_state=7), y, y)
    b = _splits(InvertedStratifiedKFold(5, shuffle=True, random_state=8), y, y)
    c = _splits(InvertedStratifiedKFold(5), y, y)
    assert a != b
    assert a != c


def test_inverted_kfold_n_train_one_trial_per_class():
    """n_train=1 trains on one motion per class; the splits cycle through them."""
    y = _labels([4, 4])
    splits = _splits(InvertedStratifiedKFold(4, n_train=1), y, y)
    assert [train for train, _ in splits] == [[0, 4], [1, 5], [2, 6], [3, 7]]
    for train, test in splits:
        assert sorted(train + test) == list(range(8))


def test_inverted_kfold_n_train_equals_kfold_when_parts_are_single():
    """With n_splits motions per class, n_train=1 is the inverted k-fold itself."""
    y = np.tile(np.arange(3), 10)  # interleaved classes, 10 each
    cv_parts = InvertedStratifiedKFold(10)
    cv_one = InvertedStratifiedKFold(10, n_train=1)
    assert _splits(cv_parts, y, y) == _splits(cv_one, y, y)


def test_inverted_kfold_n_train_cycle_wraps():
    """A class smaller than n_splits * n_train repeats its training motions."""
    y = [5, 5, 5]
    splits = _splits(InvertedStratifiedKFold(3, n_train=2), y, y)
    assert splits == [([0, 1], [2]), ([0, 2], [1]), ([1, 2], [0])]


def test_inverted_kfold_n_train_exact_count_with_shuffle():
    """Shuffled n_train splits still train exactly n_train motions per class."""
    y = _labels([7, 9, 8])
    cv = InvertedStratifiedKFold(6, n_train=2, shuffle=True, random_state=0)
    for train, test in cv.split(y, y):
        assert np.array_equal(np.bincount(y[train]), [2, 2, 2])
        assert len(test) == len(y) - 6


def test_inverted_kfold_n_train_too_few_motions_raises():
    """A class with at most n_train motions raises a ValueError naming it."""
    y = ["a"] * 5 + ["b"] * 2
    cv = InvertedStratifiedKFold(3, n_train=2)
    with pytest.raises(ValueError, match=r"Class 'b' has 2 motion\(s\), but 3"):
        next(cv.split(y, y))


def test_inverted_kfold_class_smaller_than_n_splits_raises():
    """A class with fewer motions than n_splits raises a ValueError naming it."""
    y = ["a"] * 10 + ["b"] * 3
    with pytest.raises(ValueError, match=r"Class 'b' has 3 motion\(s\).*n_splits=10"):
        list(InvertedStratifiedKFold(10).split(y, y))


def test_inverted_kfold_get_n_splits():
    """get_n_splits returns n_splits with or without data."""
    assert InvertedStratifiedKFold().get_n_splits() == 10
    assert InvertedStratifiedKFold(4, n_train=1).get_n_splits([0] * 8, [0] * 8) == 4


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"n_splits": 1}, ValueError, "n_splits must be an int >= 2; got 1"),
        ({"n_splits": 2.0}, ValueError, "n_splits must be an int"),
        ({"n_splits": True}, ValueError, "n_splits must be an int"),
        ({"n_train": 0}, ValueError, "n_train must be an int >= 1; got 0"),
        ({"random_state": 0}, ValueError, "random_state has no effect"),
        ({"shuffle": "yes"}, TypeError, "shuffle must be True or False"),
    ],
)
def test_inverted_kfold_bad_parameters_raise(kwargs, error, match):
    """Bad constructor arguments raise a clear error."""
    with pytest.raises(error, match=match):
        InvertedStratifiedKFold(**kwargs)


def test_inverted_kfold_single_split_allowed_with_n_train():
    """With n_train, one split is allowed."""
    y = _labels([3, 3])
    assert len(_splits(InvertedStratifiedKFold(1, n_train=1), y, y)) == 1


def test_inverted_kfold_bad_labels_raise():
    """Missing y or y of the wrong length raises a ValueError."""
    cv = InvertedStratifiedKFold(2)
    with pytest.raises(ValueError, match="y is required"):
        next(cv.split([np.zeros((3, 2))] * 4, None))
    with pytest.raises(ValueError, match="y has 3 labels, but X holds 4 motions"):
        next(cv.split([np.zeros((3, 2))] * 4, [0, 0, 1]))


def test_inverted_kfold_groups_ignored():
    """Passing groups changes nothing and warns nothing."""
    y = _labels([6, 6])
    groups = np.tile([0, 1, 2], 4)
    cv = InvertedStratifiedKFold(3)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert _splits(cv, y, y, groups) == _splits(cv, y, y)


def test_inverted_kfold_accepts_ragged_list_and_3d_array():
    """Only len(X) is used: a ragged list and a 3-D array give the same splits."""
    y = _labels([4, 4])
    ragged = _motions(y)
    cube = np.zeros((len(y), 5, 3))
    cv = InvertedStratifiedKFold(4)
    assert _splits(cv, ragged, y) == _splits(cv, cube, y)


# --------------------------------------------------------------------------
# The splitter inside scikit-learn's model selection


def test_inverted_kfold_in_cross_val_score_with_ragged_motions():
    """cross_val_score fits on one part per class of a ragged list of motions."""
    y = _labels([10, 10, 10])
    X = _motions(y)
    clf = MeanSequenceClassifier()
    cv = InvertedStratifiedKFold(10)
    scores = cross_val_score(clf, X, y, cv=cv, scoring=recognition_rate_scorer)
    assert scores.shape == (10,)
    assert np.all(scores == 1.0)  # class means 3 apart, noise sd 1/sqrt(frames)
    result = cross_validate(clf, X, y, cv=cv, return_estimator=True)
    assert [est.n_fit_ for est in result["estimator"]] == [3] * 10


def test_inverted_kfold_in_cross_validate_multimetric():
    """Several recognition scorers work together as a scoring dict."""
    y = _labels([10, 10])
    X = _motions(y, spread=0.0, seed=1)  # classes indistinguishable
    clf = MeanSequenceClassifier(threshold=0.4)
    scoring = {
        "rate": recognition_rate_scorer,
        "rejected": rejection_rate_scorer,
        "kept": recognised_accuracy_scorer,
    }
    result = cross_validate(clf, X, y, cv=InvertedStratifiedKFold(5), scoring=scoring)
    rate, rejected = result["test_rate"], result["test_rejected"]
    kept = result["test_kept"]
    assert 0 < rejected.mean() < 1
    # Every recognised-and-correct motion is a kept motion classified right.
    assert np.allclose(rate, (1 - rejected) * kept)


def test_inverted_kfold_in_grid_search():
    """GridSearchCV accepts the splitter and a list of motions."""
    y = _labels([6, 6, 6])
    X = _motions(y, spread=2.0)
    search = GridSearchCV(
        MeanSequenceClassifier(),
        {"threshold": [1e-6, None]},
        cv=InvertedStratifiedKFold(3),
        scoring=recognition_rate_scorer,
    )
    search.fit(X, y)
    assert search.best_params_ == {"threshold": None}
    assert search.cv_results_["mean_test_score"][0] == 0.0  # all rejected
    assert search.best_estimator_.n_fit_ == len(y)


def test_inverted_kfold_with_copula_template_classifier():
    """The paper's classifier under the paper's protocol tells dependence apart."""
    from skcopula.classification import CopulaTemplateClassifier

    y = _labels([10, 10, 10, 10])
    X = _copula_motions(y)
    scores = cross_val_score(
        CopulaTemplateClassifier(),
        X,
        y,
        cv=InvertedStratifiedKFold(10),
        scoring=recognition_rate_scorer,
    )
    assert scores.mean() > 0.9


# --------------------------------------------------------------------------
# Across subjects: LeaveOneGroupOut


def test_leave_one_group_out_test_fold_is_one_subject():
    """Every test fold holds all the motions of exactly one subject, none trains."""
    n_subjects, y_one = 4, _labels([3, 3, 3])
    y = np.tile(y_one, n_subjects)
    groups = np.repeat([f"s{i}" for i in range(n_subjects)], len(y_one))
    X = _motions(y)
    seen = []
    for train, test in LeaveOneGroupOut().split(X, y, groups):
        (subject,) = np.unique(groups[test])
        assert np.array_equal(test, np.flatnonzero(groups == subject))
        assert subject not in groups[train]
        seen.append(subject)
    assert sorted(seen) == [f"s{i}" for i in range(n_subjects)]


def test_leave_one_group_out_in_cross_val_score():
    """cross_val_score with groups gives one score per subject."""
    from skcopula.classification import CopulaTemplateClassifier

    y = np.tile(_labels([3, 3, 3, 3]), 3)
    groups = np.repeat([0, 1, 2], 12)
    X = _copula_motions(y, seed=2)
    for clf in (MeanSequenceClassifier(), CopulaTemplateClassifier()):
        scores = cross_val_score(
            clf,
            X,
            y,
            groups=groups,
            cv=LeaveOneGroupOut(),
            scoring=recognition_rate_scorer,
        )
        assert scores.shape == (3,)
    assert scores.mean() > 0.9  # the copula classifier, on dependence classes


# --------------------------------------------------------------------------
# HeldOutClassSplit


def test_held_out_class_split_unknown_classes_never_train():
    """Held-out classes are all in test; known classes train one part each."""
    y = _labels([5, 5, 5, 5])
    cv = HeldOutClassSplit(5, n_unknown_classes=2)
    held = []
    for train, test in cv.split(y, y):
        unknown = np.setdiff1d(np.unique(y), np.unique(y[train]))
        assert len(unknown) == 2
        assert np.all(np.isin(np.flatnonzero(np.isin(y, unknown)), test))
        assert np.array_equal(np.bincount(y[train], minlength=4)[unknown], [0, 0])
        known = np.setdiff1d(np.arange(4), unknown)
        assert np.array_equal(np.bincount(y[train], minlength=4)[known], [1, 1])
        assert len(train) + len(test) == len(y)
        held.append(unknown.tolist())
    # The held-out pairs cycle through the sorted classes.
    assert held == [[0, 1], [2, 3], [0, 1], [2, 3], [0, 1]]


def test_held_out_class_split_shuffle_is_seeded():
    """A seed fixes which classes are held out; another seed may change it."""
    y = _labels([4] * 6)
    a = _splits(HeldOutClassSplit(4, shuffle=True, random_state=0), y, y)
    b = _splits(HeldOutClassSplit(4, shuffle=True, random_state=0), y, y)
    c = _splits(HeldOutClassSplit(4, shuffle=True, random_state=1), y, y)
    assert a == b
    assert a != c


def test_held_out_class_split_n_train():
    """With n_train, every known class trains exactly n_train motions."""
    y = _labels([6, 6, 6])
    for train, _ in HeldOutClassSplit(3, n_train=2).split(y, y):
        assert sorted(np.bincount(y[train], minlength=3)) == [0, 2, 2]


def test_held_out_class_split_too_many_unknown_raises():
    """Holding out every class raises a ValueError."""
    y = _labels([3, 3])
    cv = HeldOutClassSplit(3, n_unknown_classes=2)
    with pytest.raises(ValueError, match="n_unknown_classes=2 must be less than"):
        next(cv.split(y, y))


def test_held_out_class_split_small_class_raises():
    """A class too small for the inner protocol raises a ValueError."""
    y = _labels([5, 2, 5])
    with pytest.raises(ValueError, match=r"Class 1 has 2 motion\(s\)"):
        next(HeldOutClassSplit(5).split(y, y))


def test_open_set_scorer_with_held_out_class_split():
    """Rejecting unseen classes scores well; a closed-set classifier cannot."""
    y = _labels([6, 6, 6])
    X = _motions(y, spread=6.0, ragged=False)
    cv = HeldOutClassSplit(3)
    scoring = open_set_accuracy_scorer
    open_scores = cross_val_score(
        MeanSequenceClassifier(threshold=2.0), X, y, cv=cv, scoring=scoring
    )
    closed_scores = cross_val_score(
        MeanSequenceClassifier(), X, y, cv=cv, scoring=scoring
    )
    assert np.all(open_scores == 1.0)
    # Closed set: 2 x 4 known motions right, the 6 unseen all wrong: 8 of 14.
    assert np.allclose(closed_scores, 8 / 14)


def test_open_set_scorer_with_copula_template_classifier():
    """The paper's threshold (eq. 11) rejects unseen classes a closed set cannot."""
    from skcopula.classification import CopulaTemplateClassifier

    y = _labels([10, 10, 10, 10])
    X = _copula_motions(y, seed=3)
    cv = HeldOutClassSplit(10, n_unknown_classes=1)

    def score(alpha):
        clf = CopulaTemplateClassifier(alpha=alpha)
        return cross_val_score(clf, X, y, cv=cv, scoring=open_set_accuracy_scorer)

    closed, thresholded = score(None), score(5.0)
    assert closed.shape == (10,)
    # Closed set: the 10 unseen motions are wrong, at best 27 of 37 are right.
    assert np.all(closed <= 27 / 37 + 1e-12)
    assert thresholded.mean() > closed.mean()


# --------------------------------------------------------------------------
# Metrics on hand-made answers


def test_recognition_rate_counts_rejections_wrong():
    """3 right, 1 wrong and 1 rejected out of 5 is 0.6."""
    y_true = [0, 0, 1, 1, 2]
    y_pred = [0, 1, 1, -1, 2]
    assert recognition_rate(y_true, y_pred, unknown_label=-1) == pytest.approx(0.6)


def test_recognition_rate_is_accuracy_without_rejection():
    """Without an unknown label the recognition rate is sklearn's accuracy."""
    rng = np.random.default_rng(0)
    y_true = rng.integers(0, 4, size=50)
    y_pred = rng.integers(0, 4, size=50)
    weights = rng.uniform(0.1, 2, size=50)
    assert recognition_rate(y_true, y_pred) == pytest.approx(
        accuracy_score(y_true, y_pred)
    )
    assert recognition_rate(y_true, y_pred, sample_weight=weights) == pytest.approx(
        accuracy_score(y_true, y_pred, sample_weight=weights)
    )


def test_recognition_rate_rejection_wrong_even_if_unknown_is_a_class():
    """A prediction equal to unknown_label is a rejection even when it matches y_true."""
    y_true = ["unknown", "a"]
    y_pred = ["unknown", "a"]
    assert accuracy_score(y_true, y_pred) == 1.0
    assert recognition_rate(y_true, y_pred, unknown_label="unknown") == 0.5


def test_recognition_rate_weighted_known_answer():
    """Weights 1, 2, 3, 4 with motions 2 and 4 right give 6/10."""
    y_true, y_pred = [1, 1, 2, 2], [2, 1, -1, 2]
    rate = recognition_rate(
        y_true, y_pred, unknown_label=-1, sample_weight=[1, 2, 3, 4]
    )
    assert rate == pytest.approx(0.6)


def test_rejection_rate_known_answer():
    """Two rejections out of five is 0.4; no unknown label is 0.0."""
    y_true = ["a", "a", "b", "b", "b"]
    y_pred = ["a", "unknown", "b", "unknown", "a"]
    assert rejection_rate(y_true, y_pred, unknown_label="unknown") == 0.4
    assert rejection_rate(y_true, y_pred) == 0.0


def test_recognised_accuracy_known_answer():
    """Accuracy over the three kept motions, two of them right, is 2/3."""
    y_true, y_pred = [0, 0, 1, 1, 2], [0, -1, 1, -1, 1]
    assert recognised_accuracy(y_true, y_pred, unknown_label=-1) == pytest.approx(2 / 3)


def test_recognised_accuracy_all_rejected_is_zero():
    """When every motion is rejected the recognised accuracy is 0.0."""
    assert recognised_accuracy([0, 1, 2], [-1, -1, -1], unknown_label=-1) == 0.0
    weighted = recognised_accuracy(
        [0, 1], [0, -1], unknown_label=-1, sample_weight=[0.0, 1.0]
    )
    assert weighted == 0.0


def test_open_set_accuracy_known_answer():
    """Known classes need their label, unseen classes need a rejection."""
    y_true = ["a", "a", "b", "c", "c", "c"]  # "c" has no template
    y_pred = ["a", "unknown", "b", "unknown", "a", "unknown"]
    # right: a, b, c (rejected), c (rejected) -> 4 of 6
    score = open_set_accuracy(
        y_true, y_pred, known_classes=["a", "b"], unknown_label="unknown"
    )
    assert score == pytest.approx(4 / 6)


def test_open_set_accuracy_all_known_is_recognition_rate():
    """With every class known, the open-set accuracy is the recognition rate."""
    rng = np.random.default_rng(1)
    y_true = rng.integers(0, 3, size=40)
    y_pred = np.where(rng.random(40) < 0.2, -1, rng.integers(0, 3, size=40))
    assert open_set_accuracy(
        y_true, y_pred, known_classes=[0, 1, 2], unknown_label=-1
    ) == recognition_rate(y_true, y_pred, unknown_label=-1)


@pytest.mark.parametrize(
    ("y_true", "y_pred", "match"),
    [
        ([], [], "empty"),
        ([0, 1], [0], "inconsistent numbers of samples"),
        ([[0, 1]], [[0, 1]], r"y_true must be 1-D; got shape \(1, 2\)"),
        ([0, 1], [[0], [1]], "y_pred must be 1-D"),
    ],
)
def test_metrics_bad_input_raises(y_true, y_pred, match):
    """Empty, mismatched or 2-D labels raise a ValueError."""
    for metric in (recognition_rate, rejection_rate, recognised_accuracy):
        with pytest.raises(ValueError, match=match):
            metric(y_true, y_pred, unknown_label=-1)


@pytest.mark.parametrize(
    ("weights", "match"),
    [
        ([1.0, -1.0], "non-negative"),
        ([np.nan, 1.0], "finite"),
        ([0.0, 0.0], "sums to zero"),
        ([[1.0, 1.0]], "1-D"),
    ],
)
def test_metrics_bad_sample_weight_raises(weights, match):
    """Negative, NaN, all-zero or 2-D weights raise a ValueError."""
    with pytest.raises(ValueError, match=match):
        recognition_rate([0, 1], [0, 1], sample_weight=weights)


# --------------------------------------------------------------------------
# Scorers read the unknown label from the estimator


def test_scorers_read_unknown_label_from_estimator():
    """The scorers equal the metrics given the estimator's unknown_label_."""
    y = np.array(["a"] * 4 + ["b"] * 4)
    X = _motions(np.repeat([0, 1], 4), spread=1.0, seed=4)
    clf = MeanSequenceClassifier(threshold=0.5).fit(X, y)
    y_pred = clf.predict(X)
    assert clf.unknown_label_ == "unknown"
    assert np.any(y_pred == "unknown")
    for scorer, metric in (
        (recognition_rate_scorer, recognition_rate),
        (rejection_rate_scorer, rejection_rate),
        (recognised_accuracy_scorer, recognised_accuracy),
    ):
        expected = metric(y, y_pred, unknown_label="unknown")
        assert scorer(clf, X, y) == pytest.approx(expected)


def test_scorers_see_through_pipeline_and_search():
    """A Pipeline's last step and a fitted search's best estimator are used."""
    y = np.repeat([0, 1], 5)
    X = _motions(y, spread=1.0, seed=5)
    clf = MeanSequenceClassifier(threshold=0.5)
    direct = rejection_rate_scorer(clf.fit(X, y), X, y)
    assert direct > 0
    pipe = Pipeline([("identity", Identity()), ("clf", clf)]).fit(X, y)
    assert rejection_rate_scorer(pipe, X, y) == direct
    search = GridSearchCV(clf, {"threshold": [0.5]}, cv=InvertedStratifiedKFold(5)).fit(
        X, y
    )
    assert rejection_rate_scorer(search, X, y) == direct
    known = open_set_accuracy_scorer(pipe, X, y)
    assert known == recognition_rate_scorer(pipe, X, y)


def test_scorer_without_unknown_label_never_rejects():
    """An estimator with no unknown_label_ is scored as plain accuracy."""
    from sklearn.dummy import DummyClassifier

    X, y = np.zeros((6, 1)), np.array([-1, -1, 0, 0, 0, 1])
    clf = DummyClassifier(strategy="most_frequent").fit(X, y)
    clf.constant = None
    assert rejection_rate_scorer(clf, X, y) == 0.0
    assert recognition_rate_scorer(clf, X, y) == pytest.approx(0.5)


def test_open_set_scorer_needs_classes():
    """An estimator without classes_ cannot be given an open-set score."""

    class NoClasses(BaseEstimator):
        def predict(self, X):
            return np.zeros(len(X))

    with pytest.raises(ValueError, match="has no classes_"):
        open_set_accuracy_scorer(NoClasses(), [[0]], [0])


def test_make_scorer_with_explicit_unknown_label():
    """The metrics work through make_scorer with unknown_label given."""
    y = _labels([5, 5])
    X = _motions(y, spread=1.0, seed=6)
    clf = MeanSequenceClassifier(threshold=0.5)
    cv = InvertedStratifiedKFold(5)
    explicit = cross_val_score(
        clf, X, y, cv=cv, scoring=make_scorer(recognition_rate, unknown_label=-1)
    )
    implicit = cross_val_score(clf, X, y, cv=cv, scoring=recognition_rate_scorer)
    assert np.array_equal(explicit, implicit)


def test_scorers_pickle():
    """Scorers survive pickling (as joblib workers need); repr names the metric."""
    restored = pickle.loads(pickle.dumps(recognition_rate_scorer))
    assert repr(restored) == "recognition_rate_scorer"
    y = _labels([4, 4])
    X = _motions(y)
    clf = MeanSequenceClassifier().fit(X, y)
    assert restored(clf, X, y) == recognition_rate_scorer(clf, X, y) == 1.0


def test_scorers_and_splitter_under_metadata_routing():
    """With metadata routing on, the splitter and scorers still work."""
    y = _labels([4, 4])
    X = _motions(y)
    groups = np.tile([0, 1], 4)
    with config_context(enable_metadata_routing=True):
        result = cross_validate(
            MeanSequenceClassifier(),
            X,
            y,
            cv=InvertedStratifiedKFold(4),
            scoring={"rate": recognition_rate_scorer, "rej": rejection_rate_scorer},
        )
        by_subject = cross_val_score(
            MeanSequenceClassifier(),
            X,
            y,
            cv=LeaveOneGroupOut(),
            params={"groups": groups},
            scoring=recognition_rate_scorer,
        )
    assert np.all(result["test_rate"] == 1.0)
    assert np.all(result["test_rej"] == 0.0)
    assert by_subject.shape == (2,)


# --------------------------------------------------------------------------
# Metadata routing of sample_weight, as scikit-learn's scorers


class WeightedMeanClassifier(MeanSequenceClassifier):
    """MeanSequenceClassifier whose fit ignores a sample_weight it accepts."""

    def fit(self, X, y, sample_weight=None):
        return super().fit(X, y)


def test_recognition_scorer_unrequested_sample_weight_raises_like_sklearn():
    """Unrequested sample_weight raises UnsetMetadataPassedError, as make_scorer's."""
    from sklearn.exceptions import UnsetMetadataPassedError

    y = _labels([4, 4])
    X = _motions(y)
    w = np.linspace(1.0, 2.0, 8)
    clf = MeanSequenceClassifier()
    with config_context(enable_metadata_routing=True):
        for scoring in (make_scorer(accuracy_score), recognition_rate_scorer):
            with pytest.raises(UnsetMetadataPassedError, match="sample_weight"):
                cross_validate(
                    clf,
                    X,
                    y,
                    cv=InvertedStratifiedKFold(4),
                    scoring=scoring,
                    params={"sample_weight": w},
                )


def test_recognition_scorer_requested_sample_weight_reaches_metric():
    """With set_score_request(sample_weight=True) the weights reach the metric."""
    y = _labels([6, 6])
    X = _motions(y, spread=1.0, seed=8)
    w = np.linspace(0.5, 3.0, 12)
    cv = InvertedStratifiedKFold(3)
    with config_context(enable_metadata_routing=True):
        clf = WeightedMeanClassifier(threshold=0.4).set_fit_request(sample_weight=False)
        scorer = make_open_set_scorer(recognition_rate).set_score_request(
            sample_weight=True
        )
        ours = cross_validate(
            clf, X, y, cv=cv, scoring=scorer, params={"sample_weight": w}
        )["test_score"]
    expected = []
    for train, test in cv.split(X, y):
        model = WeightedMeanClassifier(threshold=0.4).fit(
            [X[i] for i in train], y[train]
        )
        pred = model.predict([X[i] for i in test])
        expected.append(
            recognition_rate(y[test], pred, unknown_label=-1, sample_weight=w[test])
        )
    np.testing.assert_allclose(ours, expected)
    unweighted = cross_val_score(clf, X, y, cv=cv, scoring=recognition_rate_scorer)
    assert not np.allclose(ours, unweighted)


def test_recognition_scorer_sample_weight_without_routing():
    """Called directly, the scorer takes sample_weight as scikit-learn's do."""
    y = _labels([4, 4])
    X = _motions(y, spread=1.0, seed=4)
    clf = MeanSequenceClassifier(threshold=0.5).fit(X, y)
    w = np.arange(1.0, 9.0)
    expected = recognition_rate(y, clf.predict(X), unknown_label=-1, sample_weight=w)
    assert recognition_rate_scorer(clf, X, y, sample_weight=w) == pytest.approx(
        expected
    )


# --------------------------------------------------------------------------
# Open-set metrics


def test_known_and_unknown_rejection_rate_known_answer():
    """Rejections are counted among known and among unknown motions apart."""
    y_true = np.array([0, 0, 0, 0, 1, 1, 7, 7, 7, 8])  # 7, 8 never trained
    y_pred = np.array([0, -1, 0, 0, -1, 1, -1, -1, 0, -1])
    kwargs = {"known_classes": [0, 1], "unknown_label": -1}
    assert known_rejection_rate(y_true, y_pred, **kwargs) == pytest.approx(2 / 6)
    assert unknown_rejection_rate(y_true, y_pred, **kwargs) == pytest.approx(3 / 4)
    w = np.array([1, 3, 1, 1, 1, 1, 1, 1, 1, 1], dtype=float)
    assert known_rejection_rate(
        y_true, y_pred, sample_weight=w, **kwargs
    ) == pytest.approx(4 / 8)


def test_rejection_rates_nan_without_motions_of_the_kind():
    """No unknown (or no known) motion gives NaN, not a division error."""
    kwargs = {"known_classes": [0, 1], "unknown_label": -1}
    assert np.isnan(unknown_rejection_rate([0, 1], [0, -1], **kwargs))
    assert np.isnan(known_rejection_rate([5, 6], [0, -1], **kwargs))


def test_unknown_auroc_is_pairwise_ranking_fraction():
    """AUROC equals the fraction of (unknown, known) pairs ranked right (ties half)."""
    rng = np.random.default_rng(0)
    y_true = rng.integers(0, 4, size=60)
    scores = np.round(rng.normal(size=60) + (y_true == 3), 1)  # ties on purpose
    unknown = y_true == 3
    diff = scores[unknown][:, None] - scores[~unknown][None, :]
    expected = np.mean((diff > 0) + 0.5 * (diff == 0))
    assert unknown_auroc(y_true, scores, known_classes=[0, 1, 2]) == pytest.approx(
        expected
    )


def test_unknown_auroc_keeps_rank_of_infinite_scores():
    """An infinite unknown score ranks above every finite one."""
    y_true = ["a", "a", "z"]
    assert unknown_auroc(y_true, [0.5, 2.0, np.inf], known_classes=["a"]) == 1.0


@pytest.mark.parametrize(
    ("y_true", "scores", "match"),
    [
        ([0, 0, 1], [0.1, 0.2, 0.3], "known and of unknown classes"),
        ([5, 6], [0.1, 0.2], "known and of unknown classes"),
        ([0, 5], [[0.1], [0.2]], "y_score must be 1-D"),
        ([0, 5], [0.1, np.nan], "NaN"),
        ([0, 5, 5], [0.1, 0.2], "inconsistent numbers"),
    ],
)
def test_unknown_auroc_bad_input_raises(y_true, scores, match):
    """Bad input to the score-based metrics is named."""
    with pytest.raises(ValueError, match=match):
        unknown_auroc(y_true, scores, known_classes=[0, 1])


def test_unknown_rejection_at_known_answer():
    """The threshold is numpy's quantile of the known scores."""
    rng = np.random.default_rng(1)
    y_true = np.repeat([0, 1, 9], [50, 50, 40])  # 9 never trained
    scores = rng.normal(size=140) + 1.5 * (y_true == 9)
    threshold = np.quantile(scores[y_true != 9], 0.9)
    expected = np.mean(scores[y_true == 9] > threshold)
    got = unknown_rejection_at(
        y_true, scores, known_classes=[0, 1], false_rejection=0.1
    )
    assert got == pytest.approx(expected)


@pytest.mark.parametrize("rate", [1.0, -0.1, "a"])
def test_unknown_rejection_at_bad_rate_raises(rate):
    """false_rejection outside [0, 1) is refused."""
    with pytest.raises(ValueError, match="false_rejection must be a number"):
        unknown_rejection_at(
            [0, 1], [0.1, 0.2], known_classes=[0], false_rejection=rate
        )


# --------------------------------------------------------------------------
# Unknown scores of any fitted model


class MeanDistanceClassifier(MeanSequenceClassifier):
    """MeanSequenceClassifier whose transform gives distances to the means."""

    def transform(self, X):
        feats = self._features(X) * self.scale
        return np.linalg.norm(feats[:, None, :] - self.means_[None], axis=2)


def test_unknown_score_kinds_from_distances():
    """nearest, ratio and margin are functions of the distance matrix."""
    y = _labels([5, 5, 5])
    X = _motions(y, seed=2)
    test = _motions(np.array([0, 1, 2, 1]), seed=3, spread=1.7)
    clf = MeanDistanceClassifier().fit(X, y)
    D = np.sort(clf.transform(test), axis=1)
    np.testing.assert_allclose(unknown_score(clf, test), D[:, 0])
    np.testing.assert_allclose(
        unknown_score(clf, test, kind="ratio"), D[:, 0] / D[:, 1]
    )
    np.testing.assert_allclose(
        unknown_score(clf, test, kind="margin"), D[:, 0] - D[:, 1]
    )


def test_unknown_score_through_pipeline_and_search():
    """A Pipeline and a fitted search give the final estimator's score."""
    y = _labels([5, 5])
    X = _motions(y, seed=2)
    clf = MeanDistanceClassifier().fit(X, y)
    pipe = Pipeline([("identity", Identity()), ("clf", MeanDistanceClassifier())])
    pipe.fit(X, y)
    search = GridSearchCV(
        MeanDistanceClassifier(), {"scale": [1.0]}, cv=InvertedStratifiedKFold(5)
    ).fit(X, y)
    for model in (pipe, search):
        for kind in ("auto", "ratio"):
            np.testing.assert_allclose(
                unknown_score(model, X, kind=kind), unknown_score(clf, X, kind=kind)
            )


def test_unknown_score_uses_open_set_classifier_own_score():
    """auto uses OpenSetClassifier.unknown_score, also inside a Pipeline."""
    y = _labels([6, 6])
    X = _motions(y, seed=2)
    inner = OpenSetClassifier(MeanDistanceClassifier(), reject_rate=0.1)
    pipe = Pipeline([("identity", Identity()), ("open", inner)]).fit(X, y)
    expected = pipe[-1].unknown_score(X)
    np.testing.assert_allclose(unknown_score(pipe, X), expected)
    np.testing.assert_allclose(
        unknown_score(pipe, X, kind="nearest"), pipe[-1].transform(X).min(axis=1)
    )


def test_unknown_score_decision_function_and_proba():
    """Minus the largest decision (or probability) without distances."""
    from sklearn.linear_model import LogisticRegression
    from sklearn.naive_bayes import GaussianNB

    rng = np.random.default_rng(0)
    X = np.concatenate([rng.normal(3 * k, 1.0, size=(20, 2)) for k in range(3)])
    y = np.repeat([0, 1, 2], 20)
    lr = LogisticRegression().fit(X, y)
    np.testing.assert_allclose(
        unknown_score(lr, X), -lr.decision_function(X).max(axis=1)
    )
    nb = GaussianNB().fit(X, y)
    np.testing.assert_allclose(unknown_score(nb, X), -nb.predict_proba(X).max(axis=1))
    with pytest.raises(ValueError, match="kind='ratio' needs distances"):
        unknown_score(lr, X, kind="ratio")


def test_unknown_score_bad_kind_and_unfitted_raise():
    """A bad kind and an estimator without classes_ are named."""
    y = _labels([4, 4])
    X = _motions(y)
    clf = MeanDistanceClassifier().fit(X, y)
    with pytest.raises(ValueError, match="kind must be one of"):
        unknown_score(clf, X, kind="farthest")
    with pytest.raises(ValueError, match="has no classes_"):
        unknown_score(Identity(), X, kind="nearest")
    with pytest.raises(ValueError, match="response must be"):
        make_open_set_scorer(recognition_rate, response="proba")


# --------------------------------------------------------------------------
# Open-set scorers in a real GridSearchCV


def test_open_set_scorers_in_grid_search_pick_rejection():
    """GridSearchCV over reject_rate with the open-set scorers picks a rejecting model."""
    y = _labels([8] * 5)
    X = _motions(y, seed=5)
    search = GridSearchCV(
        OpenSetClassifier(MeanDistanceClassifier()),
        {"reject_rate": [0.0, 0.05, 0.2]},
        cv=HeldOutClassSplit(4, n_unknown_classes=1),
        scoring={
            "open_set": open_set_accuracy_scorer,
            "auroc": unknown_auroc_scorer,
            "auroc_ratio": make_open_set_scorer(
                unknown_auroc, response="unknown_score", kind="ratio"
            ),
            "known_rejected": known_rejection_rate_scorer,
            "unknown_rejected": unknown_rejection_rate_scorer,
            "detect_at_5": unknown_rejection_at_scorer,
        },
        refit="open_set",
    ).fit(X, y)
    res = search.cv_results_
    assert search.best_params_["reject_rate"] != 0.0
    assert np.all(res["mean_test_unknown_rejected"][0] == 0.0)
    assert res["mean_test_unknown_rejected"][1] > 0.9
    assert np.all(res["mean_test_auroc_ratio"] > 0.9)
    assert np.all(res["mean_test_known_rejected"] <= 0.25)
    assert open_set_accuracy_scorer(search, X, y) == pytest.approx(
        open_set_accuracy_scorer(search.best_estimator_, X, y)
    )


def test_model_selection_reexports_the_metrics_for_one_release():
    """The deprecated names of model_selection are the objects of skcopula.metrics."""
    import skcopula.metrics
    import skcopula.model_selection

    moved = set(skcopula.model_selection.__all__) - {
        "HeldOutClassSplit",
        "InvertedStratifiedKFold",
    }
    assert len(moved) == 18
    for name in moved:
        assert getattr(skcopula.model_selection, name) is getattr(
            skcopula.metrics, name
        )
