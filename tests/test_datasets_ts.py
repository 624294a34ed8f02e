"""Tests of the UEA .ts reader (skcopula.datasets._ts)."""

import numpy as np
import pytest
from _trees import DATA, SHARED

from skcopula import CopulaTemplateClassifier
from skcopula.datasets import read_ts


def test_read_ts_equal_length():
    """An equal-length .ts file gives time-major motions and its labels."""
    b = read_ts(DATA / "ts" / "equal.ts")
    assert b.problem_name == "Tiny"
    assert b.target_names == ["up", "down"]
    assert b.target.tolist() == ["up", "down", "up"]
    np.testing.assert_array_equal(b.data[0], [[1, 3], [2, 2], [3, 1]])


def test_read_ts_unequal_and_missing():
    """Unequal lengths are kept and '?' becomes NaN with missing='nan'."""
    X, y = read_ts(DATA / "ts" / "unequal_missing.ts", missing="nan", return_X_y=True)
    assert [m.shape for m in X] == [(4, 1), (3, 1)]
    assert np.isnan(X[1][1, 0]) and X[1][2, 0] == 7.0
    assert y.tolist() == ["1", "2"]


def test_read_ts_missing_values_rejected_by_classifier():
    """NaN from missing values is refused by the classifier with a clear error."""
    X, y = read_ts(DATA / "ts" / "unequal_missing.ts", missing="nan", return_X_y=True)
    with pytest.raises(ValueError, match="contains NaN"):
        CopulaTemplateClassifier().fit(X, y)


@pytest.mark.parametrize(
    ("name", "match"),
    [
        ("bad_dimensions.ts", r"bad_dimensions.ts, line 6: 1 dimensions, but 2"),
        ("bad_label.ts", r"bad_label.ts, line 5: label 'c' is not declared"),
        ("bad_value.ts", r"bad_value.ts, line 5, channel 0: non-numeric value 'x'"),
        ("bad_length.ts", r"bad_length.ts, line 8: 2 values per channel, but "),
    ],
)
def test_read_ts_malformed_names_file_and_line(name, match):
    """A malformed .ts file raises a ValueError naming the file and line."""
    with pytest.raises(ValueError, match=match):
        read_ts(DATA / "ts" / name)


def test_read_ts_no_data_tag(tmp_path):
    """A file without @data is refused."""
    f = tmp_path / "x.ts"
    f.write_text("@problemName x\n")
    with pytest.raises(ValueError, match="no @data line"):
        read_ts(f)
    f.write_text("")
    with pytest.raises(ValueError, match="the file is empty"):
        read_ts(f)


@pytest.mark.skipif(not (SHARED / "uea-natops").is_dir(), reason="no shared data")
def test_read_ts_natops():
    """NATOPS reads as 180 + 180 motions of 51 frames and 24 channels."""
    train = read_ts(SHARED / "uea-natops" / "NATOPS_TRAIN.ts")
    test = read_ts(SHARED / "uea-natops" / "NATOPS_TEST.ts")
    X = np.stack(train.data + test.data)
    assert X.shape == (360, 51, 24)
    assert len(train.target_names) == 6
    assert np.isfinite(X).all()


def test_read_ts_strict_decoding_keeps_labels_apart(tmp_path):
    """A latin-1 .ts file is refused as UTF-8 and read with encoding='latin-1'."""
    f = tmp_path / "x.ts"
    f.write_bytes(
        "@problemName x\n@univariate true\n@classLabel true caf\u00e9 caf\u00e8\n"
        "@data\n1,2,3:caf\u00e9\n1,2,3:caf\u00e8\n".encode("latin-1")
    )
    with pytest.raises(ValueError, match=r"x.ts, line 3: cannot be decoded as utf-8"):
        read_ts(f)
    assert sorted(set(read_ts(f, encoding="latin-1").target)) == [
        "caf\u00e8",
        "caf\u00e9",
    ]


def test_read_ts_missing_values_refused_naming_file_and_line():
    """A '?' is a ValueError naming file, line and channel by default."""
    with pytest.raises(
        ValueError, match=r"unequal_missing.ts, line 9, channel 0: a missing"
    ):
        read_ts(DATA / "ts" / "unequal_missing.ts")
    with pytest.raises(ValueError, match="missing must be"):
        read_ts(DATA / "ts" / "unequal_missing.ts", missing="drop")


def _ts(tmp_path, value):
    path = tmp_path / "x.ts"
    path.write_text(
        f"@problemName x\n@univariate true\n@classLabel true a\n@data\n1,2,{value}:a\n"
    )
    return path


@pytest.mark.parametrize("value", ["NaN", "nan", "inf", "-Infinity", "1e400"])
def test_read_ts_missing_raise_refuses_literal_nan_and_inf(tmp_path, value):
    """missing='raise' refuses NaN and inf written out, not only '?'."""
    with pytest.raises(ValueError, match=r"x.ts, line 5, channel 0"):
        read_ts(_ts(tmp_path, value))


def test_read_ts_missing_nan_reads_literal_nan_refuses_inf(tmp_path):
    data = read_ts(_ts(tmp_path, "NaN"), missing="nan")
    assert np.isnan(data.data[0][2, 0])
    with pytest.raises(ValueError, match=r"line 5, channel 0: .*not finite"):
        read_ts(_ts(tmp_path, "inf"), missing="nan")
    with pytest.raises(ValueError, match=r"line 5, channel 0: .*plain number"):
        read_ts(_ts(tmp_path, "1_0"), missing="nan")
