"""Tests of the data contract (skcopula._sequences)."""

import numpy as np
import pandas as pd
import pytest

from skcopula._sequences import (
    check_motions,
    motion_lengths,
    motion_slices,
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


def _fitted_on_columns(columns):
    """A stand-in estimator fitted on DataFrames with ``columns``."""
    from skcopula._sequences import validate_motions

    class Est:
        pass

    est = Est()
    frames = [pd.DataFrame(np.eye(6, 4)[:, :4] + i, columns=columns) for i in range(2)]
    validate_motions(est, frames, reset=True)
    return est


def test_validate_motions_mixed_list_checks_channel_names():
    """A list mixing arrays and DataFrames is checked like a list of DataFrames."""
    from skcopula._sequences import validate_motions

    est = _fitted_on_columns(list("abcd"))
    A = np.random.default_rng(0).normal(size=(6, 4))
    B = pd.DataFrame(np.random.default_rng(1).normal(size=(6, 4)), columns=list("abcd"))
    validate_motions(est, [A, B], reset=False)  # same order: accepted
    with pytest.raises(
        ValueError, match=r"channel names.*X\[1\] has \['c', 'd', 'a', 'b'\]"
    ):
        validate_motions(est, [A, B[list("cdab")]], reset=False)


def test_check_motions_mixed_list_frames_must_agree():
    """DataFrames after an ndarray in one list must still share their columns."""
    a = np.zeros((4, 2))
    f1 = pd.DataFrame(np.ones((4, 2)), columns=["x", "y"])
    f2 = pd.DataFrame(np.ones((4, 2)), columns=["y", "x"])
    with pytest.raises(ValueError, match=r"X\[2\] has columns \['y', 'x'\]"):
        check_motions([a, f1, f2])
    _, names = check_motions([a, f1, f1])
    assert list(names) == ["x", "y"]


@pytest.mark.parametrize(
    "X",
    [
        [np.ones((4, 2)) * (1 + 2j)],
        np.ones((2, 4, 2), dtype=complex),
        [pd.DataFrame({"a": [1 + 1j, 2, 3], "b": [1.0, 2, 3]})],
    ],
)
def test_check_motions_complex_input_refused(X):
    """Complex motions are refused, never silently cast to their real part."""
    with pytest.raises(ValueError, match="Complex data not supported"):
        check_motions(X)


def test_validate_motions_aeon_array_warns_channel_major():
    """An aeon (n, m, T) array read as fewer frames than channels warns."""
    from skcopula._sequences import validate_motions
    from skcopula.exceptions import ChannelMajorWarning

    class Est:
        pass

    aeon = np.random.default_rng(0).normal(size=(5, 3, 40))  # 3 channels, 40 steps
    with pytest.warns(ChannelMajorWarning, match=r"from_aeon"):
        validate_motions(Est(), aeon, reset=True)


def test_validate_motions_marked_time_major_does_not_warn():
    """Short motions declared time-major (re-sampled output) do not warn."""
    import warnings

    from skcopula._sequences import mark_time_major, validate_motions
    from skcopula.exceptions import ChannelMajorWarning

    class Est:
        pass

    X = mark_time_major(np.random.default_rng(0).normal(size=(5, 4, 23)))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        validate_motions(Est(), X, reset=True)
        validate_motions(Est(), X[[0, 2]], reset=True)  # a fold's copy
        validate_motions(Est(), list(X), reset=True)
        validate_motions(Est(), [np.zeros((30, 23))], reset=True)
    with pytest.warns(ChannelMajorWarning):  # the same data, unmarked, warns
        validate_motions(Est(), np.asarray(X), reset=True)
    with pytest.warns(ChannelMajorWarning):  # the mark is per motion in a list
        validate_motions(Est(), [X[0], np.asarray(X[1])], reset=True)


def test_check_motions_finite_check_names_first_bad_value():
    """The cheap finite check still names the first NaN or infinity."""
    X = np.zeros((3, 5, 2))
    X[1, 2, 1] = np.inf
    X[2, 0, 0] = np.nan
    with pytest.raises(
        ValueError, match=r"X contains infinity \(first at index \(1, 2, 1\)"
    ):
        check_motions(X)
    big = np.full((2, 4, 2), 1e308)  # the sum overflows, the values are finite
    assert check_motions(big)[0].shape == (2, 4, 2)


@pytest.mark.parametrize("equal", [True, False])
def test_check_motions_list_checked_in_bulk_names_the_motion(equal):
    """A list of plain arrays, checked in bulk, gives the values and errors of one by one."""
    rng = np.random.default_rng(0)
    X = [rng.integers(-5, 5, size=(6 if equal else 6 + i, 2)) for i in range(5)]
    motions, _ = check_motions(X)
    for given, got in zip(X, motions, strict=True):
        assert got.dtype == np.float64 and np.array_equal(got, given)
    assert isinstance(motions, np.ndarray) == equal
    subclassed = check_motions([np.asmatrix(x) for x in X])[0]  # plain arrays out
    items = [subclassed] if equal else subclassed
    assert all(type(m) is np.ndarray for m in items)
    big = [np.full((4, 2), 1e308)] * 3  # the sum overflows, the values are finite
    assert check_motions(big)[0].shape == (3, 4, 2)
    bad = [x.astype(float) for x in X]
    bad[3][2, 1] = np.nan
    with pytest.raises(
        ValueError, match=r"X\[3\] contains NaN \(first at index \(2, 1\)"
    ):
        check_motions(bad)
    assert np.isnan(check_motions(bad, allow_nan=True)[0][3][2, 1])
    with pytest.raises(ValueError, match=r"X\[2\] has 1 frame\(s\); at least 2"):
        check_motions([*X[:2], np.zeros((1, 2)), *X[3:]])
    with pytest.raises(ValueError, match=r"X\[4\] has 3 channels, but X\[0\] has 2"):
        check_motions([*X[:4], np.zeros((6, 3))])
    with pytest.raises(ValueError, match=r"Complex data not supported: X\[1\]"):
        check_motions([X[0], X[1] * 1j, *X[2:]])


@pytest.mark.parametrize("max_motions", [None, 1, 3])
@pytest.mark.parametrize("size", [0, 1, 7, 100, 250, 1000])
def test_motion_slices_one_size_per_motion_equals_one_size(size, max_motions):
    """Equal per-motion sizes give the slices of the single size."""
    for n in (1, 2, 5, 11):
        expected = motion_slices(n, size, 250, max_motions)
        got = motion_slices(n, np.full(n, size), 250, max_motions)
        assert got == expected


@pytest.mark.parametrize("max_motions", [None, 2])
def test_motion_slices_per_motion_sizes_take_the_most_motions_that_fit(
    max_motions,
):
    """Each slice holds the most next motions that fit (at least one)."""
    sizes = np.random.default_rng(0).integers(1, 400, size=60)
    budget = 500
    slices = motion_slices(len(sizes), sizes, budget, max_motions)
    covered = np.concatenate([np.arange(len(sizes))[s] for s in slices])
    np.testing.assert_array_equal(covered, np.arange(len(sizes)))
    for s in slices:
        n_taken = s.stop - s.start
        assert sizes[s].sum() <= budget or n_taken == 1
        if max_motions is not None:
            assert n_taken <= max_motions
        full = max_motions is not None and n_taken == max_motions
        if s.stop < len(sizes) and not full:
            assert sizes[s.start : s.stop + 1].sum() > budget


def test_motion_slices_wrong_number_of_sizes_raises():
    """Per-motion sizes must be one per motion."""
    with pytest.raises(ValueError, match="one size per motion"):
        motion_slices(3, [10, 20], 100)
