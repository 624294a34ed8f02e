"""Tests of make_stream (skcopula.datasets._streams)."""

import numpy as np
import pandas as pd
import pytest

from skcopula.datasets import make_stream


@pytest.fixture
def motions():
    rng = np.random.default_rng(0)
    X = [rng.normal(size=(int(rng.integers(20, 40)), 3)) for _ in range(6)]
    return X, np.array(["a", "b", "c"] * 2)


def test_make_stream_motions_unchanged_at_their_events(motions):
    """data[start:end] of every event is its motion, exactly."""
    X, y = motions
    s = make_stream(X, y, random_state=0)
    assert len(s.events) == len(X)
    for row, i in zip(s.events.itertuples(), s.order, strict=True):
        np.testing.assert_array_equal(s.data[row.start : row.end], X[i])
        assert row.label == y[i] and row.known


def test_make_stream_idle_joins_are_smooth_without_jitter(motions):
    """With jitter 0, rest starts at the last frame before and ends at the next first."""
    X, y = motions
    s = make_stream(X, y, jitter=0.0, idle=(1.0, 1.0), random_state=0)
    ev = s.events
    for k in range(len(ev) - 1):
        gap = s.data[ev.end[k] : ev.start[k + 1]]
        np.testing.assert_array_equal(gap[0], X[s.order[k]][-1])
        np.testing.assert_allclose(gap[-1], X[s.order[k + 1]][0])
        assert np.all(np.abs(np.diff(gap, axis=0)) <= np.abs(gap[-1] - gap[0]) + 1e-12)


def test_make_stream_idle_lengths_in_range(motions):
    """Every rest stretch is between idle[0] and idle[1] median lengths (rounded)."""
    X, y = motions
    median = np.median([len(m) for m in X])
    s = make_stream(X, y, idle=(0.5, 1.5), random_state=3)
    starts = np.r_[s.events.start, len(s.data)]
    ends = np.r_[0, s.events.end]
    gaps = starts - ends
    assert np.all(gaps >= round(0.5 * median)) and np.all(gaps <= round(1.5 * median))


def test_make_stream_seeded(motions):
    """The same seed gives the same stream; another seed another order."""
    X, y = motions
    a, b = make_stream(X, y, random_state=1), make_stream(X, y, random_state=1)
    np.testing.assert_array_equal(a.data, b.data)
    c = make_stream(X, y, random_state=2)
    assert a.data.shape != c.data.shape or not np.array_equal(a.data, c.data)


def test_make_stream_novel_motions_marked_unknown(motions):
    """Never-trained motions join the stream with known=False."""
    X, y = motions
    s = make_stream(X[:4], y[:4], X_novel=X[4:], y_novel=["z", "w"], random_state=0)
    assert sorted(s.events.label[~s.events.known]) == ["w", "z"]
    assert s.events.known.sum() == 4


def test_make_stream_dataframes_keep_names(motions):
    """Motions as DataFrames give a DataFrame recording with their columns."""
    X, y = motions
    frames = [pd.DataFrame(m, columns=["p", "q", "r"]) for m in X]
    s = make_stream(frames, y, random_state=0)
    assert list(s.data.columns) == ["p", "q", "r"]


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"X_novel": None, "y_novel": ["z"]}, "y_novel was given without X_novel"),
        ({"idle": (2, 1)}, "idle must be a pair"),
        ({"jitter": -1}, "jitter must be"),
    ],
)
def test_make_stream_errors(motions, kwargs, match):
    """Bad arguments get a ValueError naming them."""
    X, y = motions
    with pytest.raises(ValueError, match=match):
        make_stream(X, y, **kwargs)


def test_make_stream_refuses_novel_label_of_a_known_class(motions):
    """A novel label that is a known class is refused."""
    X, y = motions
    with pytest.raises(ValueError, match="shares labels with y"):
        make_stream(X[:4], y[:4], X_novel=X[4:], y_novel=["a", "z"])
