"""Tests of the one label check (skcopula._labels)."""

import numpy as np
import pytest

from skcopula._labels import check_sequence_labels


@pytest.mark.parametrize(
    ("y", "match"),
    [
        ([0, 1, 2], "3 labels"),
        ([[0, 1], [1, 0]], "1-D"),
        ([0.5, 1.5], "continuous"),
        ([0.0, np.nan], "NaN"),
        (None, "requires y to be passed"),
    ],
)
def test_check_sequence_labels_bad_labels_raise(y, match):
    """Wrong label count, shape, continuous or missing labels are refused."""
    with pytest.raises(ValueError, match=match):
        check_sequence_labels(y, 2)


def test_check_sequence_labels_one_per_class_does_not_warn():
    """One motion per class (the paper's protocol) gives no 'regression' warning."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        y = check_sequence_labels(np.arange(30), 30)
    assert y.shape == (30,)


@pytest.mark.parametrize("y", [["a", None, "b"], np.array([1, None, 2], dtype=object)])
def test_check_sequence_labels_none_gives_clear_error(y):
    """A missing (None) label is named, not numpy's '<' comparison error."""
    with pytest.raises(ValueError, match=r"y\[1\] is None"):
        check_sequence_labels(y, 3)


def test_check_sequence_labels_column_vector_warns():
    """A column-vector y is flattened with scikit-learn's DataConversionWarning."""
    from sklearn.exceptions import DataConversionWarning

    with pytest.warns(DataConversionWarning, match="column-vector y"):
        y = check_sequence_labels(np.array([[0], [1], [0]]), 3)
    assert y.shape == (3,)
