"""Tests of the unknown label of open-set predictions (skcopula._unknown)."""

import numpy as np
import pytest

import skcopula._unknown
import skcopula.templates
from skcopula.templates import (
    labels_dtype,
    nearest_labels,
    open_set_correct,
    resolve_unknown_label,
    with_unknown,
)


def test_the_public_paths_are_the_functions_of_the_module():
    """skcopula.templates keeps every open-set label function of 0.2.0."""
    for name in skcopula._unknown.__all__:
        assert name in skcopula.templates.__all__
        assert getattr(skcopula.templates, name) is getattr(skcopula._unknown, name)


def test_auto_label_never_collides_with_a_class():
    """ "auto" steps past the classes: below the least number, underscores."""
    assert resolve_unknown_label("auto", np.array([0, 3])) == -1
    assert resolve_unknown_label("auto", np.array([-1, 0, 3])) == -2
    assert resolve_unknown_label("auto", np.array([-5, -1])) == -6
    classes = np.array(["a", "unknown", "unknown_"])
    assert resolve_unknown_label("auto", classes) == "unknown__"


def test_explicit_label_among_the_classes_is_refused_only_when_rejecting():
    """An explicit class label is refused when the estimator can reject."""
    with pytest.raises(ValueError, match="unknown_label='b' is one of the classes"):
        resolve_unknown_label("b", np.array(["a", "b"]))
    assert resolve_unknown_label("b", np.array(["a", "b"]), can_reject=False) == "b"


@pytest.mark.parametrize(
    ("classes", "label", "expected"),
    [
        (np.array([1, 2], dtype=np.int8), -1, np.dtype(np.int8)),
        (np.array([1, 2], dtype=np.uint8), -1, np.dtype(object)),
        (np.array([1, 2], dtype=np.int8), 200, np.dtype(object)),
        (np.array([1, 2]), True, np.dtype(object)),
        (np.array([1.0, 2.0]), -1, np.dtype(np.float64)),
        (np.array([1.0, 2.0]), "unknown", np.dtype(object)),
        (np.array(["abcdefghij"]), "unknown", np.dtype("<U10")),
        (np.array(["a"]), 3, np.dtype(object)),
    ],
)
def test_labels_dtype_keeps_the_label_exact(classes, label, expected):
    """The classes' dtype only when the label fits it without change."""
    assert labels_dtype(classes, label) == expected


def test_nearest_labels_without_thresholds_rejects_nothing():
    """No thresholds: the nearest class, in the classes' dtype."""
    D = np.array([[0.1, 0.9], [0.8, 0.7]])
    labels = nearest_labels(D, np.array([3, 5], dtype=np.uint8))
    assert labels.dtype == np.uint8
    assert labels.tolist() == [3, 5]
    rejected = nearest_labels(D, np.array([3, 5]), np.array([1.0, 0.5]), -1)
    assert rejected.tolist() == [3, -1]


def test_with_unknown_dtype_does_not_depend_on_the_rejections():
    """A batch with and without rejections gives the same dtype."""
    labels = np.array(["a", "b"])
    none = with_unknown(labels, np.array([False, False]), "unknown")
    some = with_unknown(labels, np.array([True, False]), "unknown")
    assert none.dtype == some.dtype == np.dtype("<U7")
    assert some.tolist() == ["unknown", "b"]


def test_open_set_correct_without_an_unknown_label_is_plain_accuracy():
    """unknown_label=None: a prediction is right when it is the true class."""
    y_true = np.array([1, 2, 3])
    y_pred = np.array([1, 1, 3])
    assert open_set_correct(y_true, y_pred, [1, 2], None).tolist() == [
        True,
        False,
        False,
    ]
    assert open_set_correct(y_true, np.array([1, 2, -1]), [1, 2], -1).all()
