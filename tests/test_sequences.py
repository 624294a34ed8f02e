"""Tests of the data contract (skcopula._sequences)."""

import numpy as np
import pandas as pd
import pytest

from skcopula._sequences import (
    check_motions,
    check_sequence_labels,
    motion_lengths,
    n_channels,
)


def test_check_motions_equal_lengths_give_3d_array():
    """A list of equal-length motions becomes one float64 3-D array."""
    X = [np.ones((5, 3), dtype=int), np.zeros((5, 3))]
    motions, names = check_motions(X)
    assert isinstance(motions, np.ndarray)
    assert motions.shape == (2, 5, 3) and motions.dtype == np.float64
    assert names is None


def test_check_motions_unequal_lengths_give_list():
    """Motions of different lengths stay a list of float64 2-D arrays."""
    motions, _ = check_motions([np.ones((5, 2)), np.ones((8, 2))])
    assert isinstance(motions, list)
    assert [m.shape for m in motions] == [(5, 2), (8, 2)]
    assert motion_lengths(motions).tolist() == [5, 8]
    assert n_channels(motions) == 2


def test_check_motions_dataframes_give_feature_names():
    """DataFrames with string columns give the channel names."""
    frames = [pd.DataFrame(np.ones((4, 2)), columns=["a", "b"]) for _ in range(2)]
    _, names = check_motions(frames)
    assert list(names) == ["a", "b"]


def test_check_motions_dataframes_with_different_columns_raise():
    """Motions whose columns differ are refused."""
    frames = [
        pd.DataFrame(np.ones((4, 2)), columns=["a", "b"]),
        pd.DataFrame(np.ones((4, 2)), columns=["a", "c"]),
    ]
    with pytest.raises(ValueError, match="same channels"):
        check_motions(frames)


@pytest.mark.parametrize(
    ("X", "error", "match"),
    [
        ([], ValueError, "zero motions"),
        (np.zeros((0, 4, 2)), ValueError, "zero motions"),
        (np.zeros((4, 2)), ValueError, "must be wrapped"),
        ([np.zeros(5)], ValueError, r"must be 2-D"),
        ([np.zeros((5, 2)), np.zeros((5, 3))], ValueError, "3 channels"),
        ([np.zeros((1, 2))], ValueError, "1 frame"),
        ([np.array([[1.0, np.nan], [2.0, 3.0]])], ValueError, "NaN"),
        ([np.array([[1.0, np.inf], [2.0, 3.0]])], ValueError, "infinity"),
        ([np.array([["a", "b"], ["c", "d"]])], ValueError, "non-numeric"),
        ([np.zeros((3, 0))], ValueError, "zero channels"),
        ("motions", TypeError, "3-D array or a list"),
        (pd.DataFrame(np.zeros((3, 2))), TypeError, "single DataFrame"),
        ([None], TypeError, r"X\[0\] must be a 2-D"),
    ],
)
def test_check_motions_bad_input_raises(X, error, match):
    """Every malformed collection gets a clear error naming the problem."""
    with pytest.raises(error, match=match):
        check_motions(X)


def test_check_motions_allow_nan_keeps_nan_refuses_inf():
    """allow_nan lets NaN through but never infinity."""
    X = [np.array([[1.0, np.nan], [2.0, 3.0]])]
    motions, _ = check_motions(X, allow_nan=True)
    assert np.isnan(motions[0, 0, 1])
    with pytest.raises(ValueError, match="infinity"):
        check_motions([np.array([[1.0, np.inf], [2.0, 3.0]])], allow_nan=True)


@pytest.mark.parametrize(
    ("y", "match"),
    [
        ([0, 1, 2], "3 labels"),
        ([[0, 1], [1, 0]], "1-D"),
        ([0.5, 1.5], "continuous"),
        ([0.0, np.nan], "NaN"),
        (None, "required"),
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
