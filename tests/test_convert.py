"""Tests of skcopula.convert: round trips with unequal lengths."""

import numpy as np
import pandas as pd
import pytest

from skcopula.convert import (
    from_aeon,
    from_hmmlearn,
    from_long_dataframe,
    from_tslearn,
    to_aeon,
    to_hmmlearn,
    to_long_dataframe,
    to_tslearn,
)


@pytest.fixture
def unequal():
    rng = np.random.default_rng(0)
    return [rng.normal(size=(n, 3)) for n in (4, 7, 5)]


def _same(a, b):
    assert len(a) == len(b)
    for x, z in zip(a, b, strict=True):
        np.testing.assert_array_equal(np.asarray(x), np.asarray(z))


def test_aeon_round_trip_unequal(unequal):
    """to_aeon gives (m, T_i) arrays; from_aeon restores the motions."""
    Xa = to_aeon(unequal)
    assert [a.shape for a in Xa] == [(3, 4), (3, 7), (3, 5)]
    np.testing.assert_array_equal(Xa[1], unequal[1].T)
    _same(from_aeon(Xa), unequal)


def test_aeon_round_trip_equal():
    """Equal lengths give aeon's numpy3D (n, m, T)."""
    X = np.arange(24.0).reshape(2, 4, 3)
    Xa = to_aeon(X)
    assert Xa.shape == (2, 3, 4) and Xa[1, 2, 3] == X[1, 3, 2]
    np.testing.assert_array_equal(from_aeon(Xa), X)


def test_tslearn_round_trip_unequal(unequal):
    """tslearn's array is NaN-padded at the end and round-trips."""
    Xt = to_tslearn(unequal)
    assert Xt.shape == (3, 7, 3)
    assert np.isnan(Xt[0, 4:]).all() and not np.isnan(Xt[1]).any()
    _same(from_tslearn(Xt), unequal)


def test_hmmlearn_round_trip_unequal(unequal):
    """hmmlearn's concatenated frames and lengths round-trip."""
    frames, lengths = to_hmmlearn(unequal)
    assert frames.shape == (16, 3) and lengths.tolist() == [4, 7, 5]
    np.testing.assert_array_equal(frames[4:11], unequal[1])
    _same(from_hmmlearn(frames, lengths), unequal)


def test_long_dataframe_round_trip_unequal(unequal):
    """The long table has id, time and channels, and round-trips."""
    df = to_long_dataframe(unequal, channel_names=["a", "b", "c"], ids=[10, 11, 12])
    assert df.columns.tolist() == ["id", "time", "a", "b", "c"]
    assert len(df) == 16 and df["time"].max() == 6
    shuffled = df.sample(frac=1.0, random_state=0)  # order must not matter
    motions, ids = from_long_dataframe(shuffled)
    order = np.argsort(ids)
    assert ids[order].tolist() == [10, 11, 12]
    _same([motions[i] for i in order], unequal)
    assert list(motions[0].columns) == ["a", "b", "c"]


def test_long_dataframe_uses_frame_columns():
    """DataFrame motions keep their column names in the long table."""
    m = pd.DataFrame({"x": [1.0, 2.0], "y": [3.0, 4.0]})
    assert to_long_dataframe([m, m]).columns.tolist() == ["id", "time", "x", "y"]


def test_converters_reject_bad_input(unequal):
    """Malformed inputs raise ValueError naming the problem."""
    with pytest.raises(ValueError, match="lengths sum to 10"):
        from_hmmlearn(np.zeros((16, 3)), [5, 5])
    with pytest.raises(ValueError, match="positive integers"):
        from_hmmlearn(np.zeros((4, 3)), [4.0])
    with pytest.raises(ValueError, match="3-D aeon collection"):
        from_aeon(np.zeros((3, 4)))
    with pytest.raises(ValueError, match="only NaN padding"):
        from_tslearn(np.full((1, 2, 3), np.nan))
    with pytest.raises(ValueError, match="no column 'id'"):
        from_long_dataframe(pd.DataFrame({"time": [0], "a": [1.0]}))
    with pytest.raises(ValueError, match="channel_names has 2 names for 3"):
        to_long_dataframe(unequal, channel_names=["a", "b"])


def test_from_long_dataframe_nan_ids_refused():
    """Rows whose id is NaN are refused, not dropped (8 rows in, 6 out before)."""
    df = pd.DataFrame(
        {
            "id": [0, 0, np.nan, 1, 1, np.nan, 2, 2],
            "time": [0, 1, 0, 0, 1, 1, 0, 1],
            "a": np.arange(8.0),
        }
    )
    with pytest.raises(ValueError, match=r"2 rows have a missing id \(rows \[2, 5\]\)"):
        from_long_dataframe(df)


def test_to_long_dataframe_duplicate_ids_refused(unequal):
    """Two motions with one id would merge on the way back: refused."""
    with pytest.raises(ValueError, match=r"ids must be unique.*11 is given to"):
        to_long_dataframe(unequal, ids=[10, 11, 11])


def test_from_long_dataframe_duplicate_times_refused():
    """Two rows with one (id, time) - e.g. two motions under one id - are refused."""
    a = to_long_dataframe([np.zeros((3, 1)), np.ones((3, 1))], ids=[0, 1])
    merged = a.assign(id=0)  # what two motions under one id look like
    with pytest.raises(ValueError, match=r"id 0 has 2 rows at time 0"):
        from_long_dataframe(merged)


def test_from_long_dataframe_nan_times_refused():
    """A missing time value is refused, naming the motion."""
    df = pd.DataFrame({"id": [5, 5, 5], "time": [0, np.nan, 2], "a": [1.0, 2, 3]})
    with pytest.raises(ValueError, match=r"1 row of id 5 has a missing time"):
        from_long_dataframe(df)


# -- issue 19, point 7 ------------------------------------------------------------


def test_from_long_dataframe_sorts_text_times_as_numbers():
    import pandas as pd

    df = pd.DataFrame({"id": [0, 0, 0], "time": ["10", "2", "9"], "a": [3.0, 1.0, 2.0]})
    motions, _ = from_long_dataframe(df)
    assert motions[0]["a"].tolist() == [1.0, 2.0, 3.0]
    df["time"] = ["10", "2", "x"]
    with pytest.raises(ValueError, match=r"time column 'time' holds 'x' \(row 2\)"):
        from_long_dataframe(df)


def test_to_long_dataframe_refuses_what_its_inverse_refuses():
    X = [np.zeros((2, 2)), np.ones((3, 2))]
    with pytest.raises(ValueError, match=r"names the column 'a' twice"):
        to_long_dataframe(X, channel_names=["a", "a"])
    with pytest.raises(ValueError, match=r"ids must not be missing: the motions \[1\]"):
        to_long_dataframe(X, ids=[1.0, np.nan])
