"""Tests of reading one trial file (skcopula.datasets._table).

With the number-cell rule (``_cells``) and strict decoding (``_text``):
cells, headers, columns, decoding and memory.
"""

import tracemalloc

import numpy as np
import pytest
from _trees import DATA, ROWS, write_tree

from skcopula.datasets import _table, read_trials
from skcopula.exceptions import UnreadFilesWarning


def test_read_trials_whitespace_and_trailing_comma():
    """Whitespace-delimited rows and a trailing comma are read alike."""
    b = read_trials(DATA / "trials", subject_from="folder", usecols=[2, 3])
    np.testing.assert_array_equal(b.data[3], [[7.5, 1.0], [7.5, 2.0]])
    np.testing.assert_array_equal(b.data[4], [[1.0, 1.0], [2.0, 2.0]])


def test_read_trials_header_names(tmp_path):
    """header='infer' reads channel names, and usecols may name columns."""
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "t.csv").write_text("time;x;y\n0;1;2\n1;3;4\n")
    b = read_trials(tmp_path, header="infer", usecols=["y", "x"])
    assert b.channel_names == ["y", "x"]
    np.testing.assert_array_equal(b.data[0], [[2, 1], [4, 3]])
    with pytest.raises(ValueError, match="no column 'z'"):
        read_trials(tmp_path, header="infer", usecols=["z"])
    with pytest.raises(ValueError, match="has no header"):
        read_trials(tmp_path, header=None, usecols=["x"])


@pytest.mark.parametrize(
    ("name", "match"),
    [
        ("ragged.txt", r"ragged.txt, line 2: 3 values, but the first data row has 4"),
        ("nonnumeric.txt", r"nonnumeric.txt, line 2, column 2: non-numeric .*'abc'"),
        ("empty.txt", r"empty.txt: the file holds no data rows"),
    ],
)
def test_read_trials_malformed_file_names_file_and_line(name, match):
    """A malformed trial file raises a ValueError naming the file and line."""
    with pytest.raises(ValueError, match=match), pytest.warns(UnreadFilesWarning):
        read_trials(
            DATA / "bad_trials", label_from="regex", label_regex=r"\w+", pattern=name
        )


def test_read_trials_headers_matched_by_name_across_files(tmp_path):
    """x,y,z in one file and z,y,x in another are re-ordered by name."""
    write_tree(
        tmp_path,
        {"a/1.csv": "x,y,z\n1,2,3\n4,5,6\n", "b/1.csv": "z,y,x\n30,20,10\n60,50,40\n"},
    )
    b = read_trials(tmp_path)
    assert b.channel_names == ["x", "y", "z"]
    np.testing.assert_array_equal(b.data[1], [[10, 20, 30], [40, 50, 60]])


def test_read_trials_headers_mismatch_refused(tmp_path):
    """A header that lacks a name, or a missing header, is refused."""
    write_tree(tmp_path, {"a/1.csv": "x,y\n1,2\n3,4\n", "b/1.csv": "x,w\n1,2\n3,4\n"})
    with pytest.raises(ValueError, match=r"b/1.csv: the header \['x', 'w'\] lacks"):
        read_trials(tmp_path)
    (tmp_path / "b" / "1.csv").write_text("1,2\n3,4\n")
    with pytest.raises(ValueError, match=r"b/1.csv has no header row, but"):
        read_trials(tmp_path)
    (tmp_path / "a" / "1.csv").write_text("1,2\n3,4\n")
    (tmp_path / "b" / "1.csv").write_text("x,y\n1,2\n3,4\n")
    with pytest.raises(ValueError, match=r"b/1.csv has a header row"):
        read_trials(tmp_path)


def test_read_trials_strict_decoding_names_file(tmp_path):
    """Latin-1 bytes in a UTF-8 read are an error naming the file and line."""
    write_tree(
        tmp_path,
        {
            "a/1.csv": "caf\u00e9,b\n1,2\n3,4\n".encode("latin-1"),
            "b/1.csv": "caf\u00e9,b\n1,2\n3,4\n".encode("latin-1"),
        },
    )
    with pytest.raises(ValueError, match=r"a/1.csv, line 1: cannot be decoded as "):
        read_trials(tmp_path)
    b = read_trials(tmp_path, encoding="latin-1")
    assert b.channel_names == ["caf\u00e9", "b"]


def test_read_trials_binary_file_named(tmp_path):
    """A binary file among the trials is one clear error naming it."""
    write_tree(
        tmp_path,
        {"a/1.txt": ROWS, "a/2.txt": b"\x89PNG\r\n\x1a\n\x00\x00", "b/1.txt": ROWS},
    )
    with pytest.raises(ValueError, match=r"a/2.txt: this looks like a binary file"):
        read_trials(tmp_path)


def test_read_trials_mixed_column_counts_named(tmp_path):
    """Trials with different column counts are one error naming both files."""
    write_tree(tmp_path, {"a/1.txt": ROWS, "b/1.txt": "1,2,3\n4,5,6\n"})
    with pytest.raises(ValueError, match=r"b/1.txt: 3 channels, but .*a/1.txt has 2"):
        read_trials(tmp_path)


def test_read_trials_first_file_lacking_a_channel_is_refused(tmp_path):
    """The first file lacks 'z' that the others have: an error naming both."""
    write_tree(
        tmp_path,
        {
            "a/1.csv": "x,y\n1,2\n3,4\n",
            "a/2.csv": "x,y,z\n1,2,3\n3,4,5\n",
            "b/1.csv": "x,y,z\n1,2,3\n3,4,5\n",
        },
    )
    with pytest.raises(ValueError, match=r"a/2.csv: .* has the channel\(s\) \['z'\]"):
        read_trials(tmp_path)
    with pytest.raises(ValueError, match=r"but \S+a/1.csv has the channels"):
        read_trials(tmp_path)


def test_read_trials_header_disagreement_names_both_files(tmp_path):
    """A later file lacking a name is refused with both files named."""
    write_tree(tmp_path, {"a/1.csv": "x,y\n1,2\n3,4\n", "b/1.csv": "x,w\n1,2\n3,4\n"})
    with pytest.raises(ValueError, match=r"b/1.csv: .*lacks .*'y'.*a/1.csv"):
        read_trials(tmp_path)


@pytest.mark.parametrize(
    "cell", ["1_000", "\u0664", "\uff14", "1\u00a02", "1\x0b"], ids=repr
)
def test_read_trials_refuses_numbers_float_alone_would_take(tmp_path, cell):
    """Digit separators, non-ASCII digits and odd spaces are refused by line."""
    assert isinstance(float(cell.replace("\u00a02", "")), float)  # float takes it
    write_tree(tmp_path, {"a/1.csv": f"1,2\n3,{cell}\n4,4\n", "b/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"a/1.csv, line 2, column 1: .*plain number"):
        read_trials(tmp_path)


def test_read_trials_refuses_overflow_to_inf(tmp_path):
    """1e400 is not silently infinity; the file and line are named."""
    write_tree(tmp_path, {"a/1.csv": "1,2\n3,4\n1e400,4\n", "b/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"a/1.csv, line 3, column 0: '1e400' is not"):
        read_trials(tmp_path)


def test_read_trials_infinite_value_names_file_and_line(tmp_path):
    """A literal inf is reported with its file and line (point 14)."""
    write_tree(tmp_path, {"a/1.csv": "1,2\n3,-inf\n4,4\n", "b/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"a/1.csv, line 2, column 1: '-inf' is not"):
        read_trials(tmp_path)


def test_read_trials_form_feed_does_not_split_rows(tmp_path):
    """A form feed is refused on its own line, and later line numbers stay right."""
    write_tree(tmp_path, {"a/1.csv": "1,2\n3,4\x0c5,6\n7,8\n", "b/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"a/1.csv, line 2: 3 values"):
        read_trials(tmp_path)
    write_tree(tmp_path, {"a/1.csv": "1 2\n3 4\x0c5\n7 8\n"})
    with pytest.raises(ValueError, match=r"a/1.csv, line 2, column 1: '4\\x0c5'"):
        read_trials(tmp_path)
    write_tree(tmp_path, {"a/1.csv": "# c\x0c\n1,2\n3,4\nx,6\n"})
    with pytest.raises(ValueError, match=r"a/1.csv, line 4, column 0: non-numeric"):
        read_trials(tmp_path)


def _csv(path, n_rows, n_channels=8, seed=0):
    rng = np.random.default_rng(seed)
    with open(path, "w") as f:
        f.write(",".join(f"c{j}" for j in range(n_channels)) + "\n")
        np.savetxt(f, rng.normal(size=(n_rows, n_channels)), fmt="%.6f", delimiter=",")
    return path


def test_read_trials_peak_memory_at_most_three_times_the_file(tmp_path):
    """Reading streams: the peak stays below three times the file's size."""
    (tmp_path / "a").mkdir()
    _csv(tmp_path / "a" / "1.csv", 15000)
    size = (tmp_path / "a" / "1.csv").stat().st_size
    tracemalloc.start()
    try:
        read_trials(tmp_path)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 3 * size, (peak, size)


def test_read_trials_too_large_for_memory_names_the_file(tmp_path, monkeypatch):
    """A file whose values would not fit in memory is refused, named, up front."""
    write_tree(tmp_path, {"a/1.csv": ROWS * 100, "b/1.csv": ROWS})
    monkeypatch.setattr(_table, "_available_memory", lambda: 1000, raising=False)
    with pytest.raises(ValueError, match=r"a/1.csv: its values of up to 301 rows"):
        read_trials(tmp_path)


def test_binary_check_reads_only_a_prefix(tmp_path):
    """A sparse file of NUL bytes is refused from its first bytes alone."""
    write_tree(tmp_path, {"b/1.csv": ROWS})
    big = tmp_path / "a" / "1.csv"
    big.parent.mkdir()
    with open(big, "wb") as f:
        f.truncate(256 * 2**20)
    tracemalloc.start()
    try:
        with pytest.raises(ValueError, match=r"a/1.csv: this looks like a binary"):
            read_trials(tmp_path)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 2**20


def test_utf16_file_gets_the_encoding_hint(tmp_path):
    write_tree(
        tmp_path, {"a/1.csv": "x,y\n1,2\n3,4\n".encode("utf-16"), "b/1.csv": ROWS}
    )
    with pytest.raises(ValueError, match=r"a/1.csv: .*pass encoding='utf-16'"):
        read_trials(tmp_path)
    (tmp_path / "b" / "1.csv").write_text("x,y\n1,2\n3,4\n", encoding="utf-16")
    assert read_trials(tmp_path, encoding="utf-16").channel_names == ["x", "y"]
