"""Tests that the readers misread nothing and account for every file."""

import os
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

from skcopula.datasets import _table, read_trials, read_ts
from skcopula.exceptions import UnreadFilesWarning


def _tree(root, files):
    """Write ``{relative path: text or bytes}`` under ``root``; return it."""
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_text(text, encoding="utf-8")
    return root


ROWS = "1,2\n3,5\n4,4\n"


# -- point 3: headers must agree across files ---------------------------------


def test_read_trials_first_file_lacking_a_channel_is_refused(tmp_path):
    """The first file lacks 'z' that the others have: an error naming both."""
    _tree(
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
    _tree(tmp_path, {"a/1.csv": "x,y\n1,2\n3,4\n", "b/1.csv": "x,w\n1,2\n3,4\n"})
    with pytest.raises(ValueError, match=r"b/1.csv: .*lacks .*'y'.*a/1.csv"):
        read_trials(tmp_path)


# -- point 6: the number parser refuses what a CSV reader should --------------


@pytest.mark.parametrize(
    "cell", ["1_000", "\u0664", "\uff14", "1\u00a02", "1\x0b"], ids=repr
)
def test_read_trials_refuses_numbers_float_alone_would_take(tmp_path, cell):
    """Digit separators, non-ASCII digits and odd spaces are refused by line."""
    assert isinstance(float(cell.replace("\u00a02", "")), float)  # float takes it
    _tree(tmp_path, {"a/1.csv": f"1,2\n3,{cell}\n4,4\n", "b/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"a/1.csv, line 2, column 1: .*plain number"):
        read_trials(tmp_path)


def test_read_trials_refuses_overflow_to_inf(tmp_path):
    """1e400 is not silently infinity; the file and line are named."""
    _tree(tmp_path, {"a/1.csv": "1,2\n3,4\n1e400,4\n", "b/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"a/1.csv, line 3, column 0: '1e400' is not"):
        read_trials(tmp_path)


def test_read_trials_infinite_value_names_file_and_line(tmp_path):
    """A literal inf is reported with its file and line (point 14)."""
    _tree(tmp_path, {"a/1.csv": "1,2\n3,-inf\n4,4\n", "b/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"a/1.csv, line 2, column 1: '-inf' is not"):
        read_trials(tmp_path)


def test_read_trials_form_feed_does_not_split_rows(tmp_path):
    """A form feed is refused on its own line, and later line numbers stay right."""
    _tree(tmp_path, {"a/1.csv": "1,2\n3,4\x0c5,6\n7,8\n", "b/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"a/1.csv, line 2: 3 values"):
        read_trials(tmp_path)
    _tree(tmp_path, {"a/1.csv": "1 2\n3 4\x0c5\n7 8\n"})
    with pytest.raises(ValueError, match=r"a/1.csv, line 2, column 1: '4\\x0c5'"):
        read_trials(tmp_path)
    _tree(tmp_path, {"a/1.csv": "# c\x0c\n1,2\n3,4\nx,6\n"})
    with pytest.raises(ValueError, match=r"a/1.csv, line 4, column 0: non-numeric"):
        read_trials(tmp_path)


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


# -- point 12: memory -----------------------------------------------------------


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
    _tree(tmp_path, {"a/1.csv": ROWS * 100, "b/1.csv": ROWS})
    monkeypatch.setattr(_table, "_available_memory", lambda: 1000, raising=False)
    with pytest.raises(ValueError, match=r"a/1.csv: its values of up to 301 rows"):
        read_trials(tmp_path)


def test_binary_check_reads_only_a_prefix(tmp_path):
    """A sparse file of NUL bytes is refused from its first bytes alone."""
    _tree(tmp_path, {"b/1.csv": ROWS})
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


# -- point 14: UTF-16 hint, natural sort of odd digits -------------------------


def test_utf16_file_gets_the_encoding_hint(tmp_path):
    _tree(tmp_path, {"a/1.csv": "x,y\n1,2\n3,4\n".encode("utf-16"), "b/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"a/1.csv: .*pass encoding='utf-16'"):
        read_trials(tmp_path)
    (tmp_path / "b" / "1.csv").write_text("x,y\n1,2\n3,4\n", encoding="utf-16")
    assert read_trials(tmp_path, encoding="utf-16").channel_names == ["x", "y"]


def test_natural_sort_of_superscript_digits(tmp_path):
    """A file named '²' (str.isdigit but not int) is sorted, not a crash."""
    _tree(
        tmp_path, {"a/1\u00b2": ROWS, "a/\u00b2": ROWS, "a/2.csv": ROWS, "a/10": ROWS}
    )
    b = read_trials(tmp_path)
    assert [Path(f).name for f in b.filenames] == ["1\u00b2", "2.csv", "10", "\u00b2"]


# -- point 4: symbolic links ----------------------------------------------------


def test_read_trials_symlinked_class_folder_is_an_alias(tmp_path):
    """c -> b: class b keeps its motions, read once, and c is reported."""
    _tree(tmp_path, {"a/1.csv": ROWS, "b/1.csv": ROWS, "b/2.csv": ROWS})
    (tmp_path / "c").symlink_to(tmp_path / "b", target_is_directory=True)
    with pytest.warns(UnreadFilesWarning, match=r"read under its own name \(c\)"):
        b = read_trials(tmp_path)
    assert b.target.tolist() == ["a", "b", "b"]
    assert "c" in b.unread


def test_read_trials_links_leaving_the_root_are_not_followed(tmp_path):
    """A link to a folder outside the root is reported, never walked."""
    root = _tree(tmp_path / "root", {"a/1.csv": ROWS, "b/1.csv": ROWS})
    _tree(tmp_path / "elsewhere", {"x/1.csv": ROWS})
    (root / "c").symlink_to(tmp_path / "elsewhere", target_is_directory=True)
    (root / "d").symlink_to("/", target_is_directory=True)
    with pytest.warns(UnreadFilesWarning, match=r"leaving the root, not followed"):
        b = read_trials(root)
    assert b.target_names == ["a", "b"]
    assert {"c", "d"} <= set(b.unread)


def test_read_trials_file_link_to_a_read_file_is_an_alias(tmp_path):
    """A link to a file read already does not give it a second label."""
    _tree(tmp_path, {"a/1.csv": ROWS, "b/1.csv": "1,3\n2,2\n5,1\n"})
    (tmp_path / "a" / "2.csv").symlink_to(tmp_path / "b" / "1.csv")
    with pytest.warns(UnreadFilesWarning, match=r"a/2.csv"):
        b = read_trials(tmp_path)
    assert b.target.tolist() == ["a", "b"]


# -- point 9: read_recordings accounts for every file ---------------------------


def test_read_recordings_accepts_one_path_or_a_list(tmp_path):
    from skcopula.datasets import read_recordings

    _tree(tmp_path, {"1.csv": ROWS, "2.csv": ROWS})
    one = read_recordings(str(tmp_path))
    assert [Path(f).name for f in one.filenames] == ["1.csv", "2.csv"]
    assert read_recordings(tmp_path).filenames == one.filenames
    assert read_recordings([str(tmp_path)]).filenames == one.filenames


def test_read_recordings_reads_symlinked_folders_and_warns_fifos(tmp_path):
    """9 entries: each read, refused or warned about, never silently skipped."""
    from skcopula.datasets import read_recordings

    root = _tree(tmp_path / "root", {"1.csv": ROWS, "sub/2.csv": ROWS})
    _tree(tmp_path / "outside", {"3.csv": ROWS})
    (root / "linked").symlink_to(tmp_path / "outside", target_is_directory=True)
    (root / "again").symlink_to(root / "sub", target_is_directory=True)
    os.mkfifo(root / "pipe")
    with pytest.warns(UnreadFilesWarning) as record:
        rec = read_recordings(root)
    text = " ".join(str(w.message) for w in record)
    assert "pipe" in text and "linked" in text and "again" in text
    assert [Path(f).name for f in rec.filenames] == ["1.csv", "2.csv"]
    assert {Path(p).name for p in rec.unread} == {"pipe", "linked", "again"}
    with pytest.warns(UnreadFilesWarning, match="pipe"):
        rec = read_recordings([root, root / "linked"], pattern="*.csv")
    assert [Path(f).name for f in rec.filenames][-1] == "3.csv"


def test_read_recordings_refuses_broken_links_and_unlistable_folders(
    tmp_path, monkeypatch
):
    from skcopula.datasets import read_recordings

    root = _tree(tmp_path, {"1.csv": ROWS, "sub/2.csv": ROWS})
    (root / "gone.csv").symlink_to(root / "nothing.csv")
    with pytest.raises(ValueError, match=r"gone.csv is a broken symbolic link"):
        read_recordings(root)
    (root / "gone.csv").unlink()
    listing = Path.iterdir

    def iterdir(self):
        if self.name == "sub":
            raise PermissionError(13, "Permission denied", str(self))
        return listing(self)

    monkeypatch.setattr(Path, "iterdir", iterdir)
    with pytest.raises(ValueError, match=r"sub: the folder cannot be listed"):
        read_recordings(root)


def test_read_recordings_copies_nothing(tmp_path, monkeypatch):
    """The files are read where they are, not copied to a temporary folder."""
    import shutil

    from skcopula.datasets import read_recordings

    _tree(tmp_path, {"1.csv": ROWS})

    def refuse(*args, **kwargs):
        raise AssertionError("copied")

    monkeypatch.setattr(shutil, "copyfile", refuse)
    assert len(read_recordings(tmp_path).data) == 1


# -- point 1 in Python: load_model + read_recordings ----------------------------


def test_read_recordings_matches_the_model_channels_by_name(tmp_path):
    import pandas as pd

    from skcopula import CopulaTemplateClassifier
    from skcopula.datasets import read_recordings
    from skcopula.persistence import load_model, save_model

    rng = np.random.default_rng(0)
    X = [
        pd.DataFrame(rng.normal(size=(20, 3)), columns=["x", "y", "z"])
        for _ in range(4)
    ]
    model = CopulaTemplateClassifier().fit(X, [0, 0, 1, 1])
    path = save_model(model, tmp_path / "m.skops")
    names = load_model(path).feature_names_in_
    assert list(names) == ["x", "y", "z"]
    _tree(
        tmp_path,
        {"r/1.csv": "x,y,z\n1,2,3\n4,5,7\n", "r/2.csv": "z,x,y\n3,1,2\n7,4,5\n"},
    )
    rec = read_recordings(tmp_path / "r", channel_names=names)
    np.testing.assert_array_equal(rec.data[0], rec.data[1])
    _tree(tmp_path, {"r/2.csv": "z,x,w\n3,1,2\n7,4,5\n"})
    with pytest.raises(
        ValueError, match=r"2.csv: .*lacks the channel\(s\) \['y'\].*the model"
    ):
        read_recordings(tmp_path / "r", channel_names=names)


# -- point 7: manifests and labels that print alike -------------------------------


@pytest.mark.parametrize(
    "rows, message",
    [
        ("a/1.csv,x\na/1.csv,y\n", r"line 3: 'a/1.csv' is the file of line 2 again"),
        ("a/1.csv,x\na/./1.csv,y\n", r"line 3: 'a/./1.csv' is the file of line 2"),
        ("a/1.csv,\n", r"line 2: empty label"),
        ("../out.csv,x\n", r"line 2: '../out.csv' is outside"),
    ],
)
def test_manifest_refuses_twice_listed_empty_label_and_outside(tmp_path, rows, message):
    root = _tree(tmp_path / "root", {"a/1.csv": ROWS})
    _tree(tmp_path, {"out.csv": ROWS})
    (tmp_path / "m.csv").write_text("file,label\n" + rows)
    with pytest.raises(ValueError, match=message):
        read_trials(root, label_from="manifest", manifest=tmp_path / "m.csv")


@pytest.mark.parametrize(
    "first, second", [("caf\u00e9", "cafe\u0301"), ("a", "a "), ("b", " b")], ids=repr
)
def test_labels_that_print_alike_are_refused(tmp_path, first, second):
    _tree(tmp_path, {f"{first}/1.csv": ROWS, f"{second}/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"print alike"):
        read_trials(tmp_path)
    (tmp_path / "m.csv").write_text(
        f"file,label\n{first}/1.csv,{first}\n{second}/1.csv,{second}\n"
    )
    with pytest.raises(ValueError, match=r"m.csv: the labels .* print alike"):
        read_trials(tmp_path, label_from="manifest", manifest=tmp_path / "m.csv")


# -- point 6: huge values do not overflow the recogniser's spreads --------------


@pytest.mark.parametrize("scale", [1e154, 1e200, 1e300])
def test_recognizer_features_are_scale_free_at_huge_magnitudes(scale):
    """Values of 1e154 and more: the quantile views are not zeroed."""
    from skcopula import CopulaRecognizer

    rng = np.random.default_rng(0)
    X = rng.normal(size=(12, 40, 3))
    X[1::2, :, 0] += np.linspace(0, 3, 40)
    y = [0, 1] * 6
    small = CopulaRecognizer(n_points=16).fit(X, y)
    huge = CopulaRecognizer(n_points=16).fit(X * scale, y)
    assert np.isfinite(huge.pipeline_[:-1].transform(X * scale)).all()
    np.testing.assert_allclose(
        huge.pipeline_[:-1].transform(X * scale),
        small.pipeline_[:-1].transform(X),
        atol=1e-9,
    )
    assert (huge.predict(X * scale) == small.predict(X)).all()


@pytest.mark.slow
@pytest.mark.filterwarnings("ignore::skcopula.exceptions.ChannelMajorWarning")
def test_ten_thousand_channels_refused_before_allocating(tmp_path, monkeypatch):
    """10,000 channels: the size is estimated first and refused clearly."""
    import skcopula._memory
    from skcopula import CopulaRecognizer, CopulaTemplateClassifier

    monkeypatch.setattr(skcopula._memory, "available_memory", lambda: 2 * 2**30)
    rng = np.random.default_rng(0)
    header = ",".join(f"c{j}" for j in range(10000))
    for label in ("a", "b"):
        for i in range(2):
            rows = "\n".join(
                ",".join(f"{v:.3f}" for v in r) for r in rng.normal(size=(12, 10000))
            )
            _tree(tmp_path, {f"{label}/{i}.csv": header + "\n" + rows + "\n"})
    data = read_trials(tmp_path)
    assert data.data[0].shape == (12, 10000)
    tracemalloc.start()
    try:
        for model in (CopulaTemplateClassifier(), CopulaRecognizer(n_points=10)):
            with pytest.raises(
                ValueError, match=r"of 4 motions .*more than the 2.0 GiB"
            ):
                model.fit(data.data, data.target)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 2**28  # refused before the gigabytes were allocated


def test_read_recordings_without_names_never_reorders_to_the_first_file(tmp_path):
    """By position: a file whose header differs from the first's is refused."""
    from skcopula.datasets import read_recordings

    _tree(tmp_path, {"1.csv": "x,y\n1,2\n3,4\n", "2.csv": "y,x\n2,1\n4,3\n"})
    with pytest.raises(ValueError, match=r"2.csv: the header \['y', 'x'\] differs"):
        read_recordings(tmp_path)
    rec = read_recordings(tmp_path / "2.csv")
    assert rec.channel_names == ["y", "x"] and rec.data[0][0].tolist() == [2, 1]
