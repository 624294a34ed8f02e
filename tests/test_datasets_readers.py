"""Tests of skcopula.datasets readers and the UEA fetcher."""

import functools
import hashlib
import http.server
import shutil
import threading
import zipfile
from pathlib import Path

import numpy as np
import pytest

from skcopula import CopulaTemplateClassifier
from skcopula.datasets import fetch_uea, get_data_home, read_trials, read_ts
from skcopula.exceptions import UnreadFilesWarning

DATA = Path(__file__).resolve().parent / "data"
SHARED = Path(__file__).resolve().parents[2] / "shared" / "data"


def test_read_trials_labels_subjects_from_folders():
    """Labels and subjects come from the folders, files in natural order."""
    b = read_trials(DATA / "trials", subject_from="folder", usecols=slice(2, None))
    assert b.target.tolist() == ["grip", "grip", "open", "grip", "open"]
    assert b.groups.tolist() == ["subj1", "subj1", "subj1", "subj2", "subj2"]
    assert [Path(f).name for f in b.filenames[:2]] == ["0.txt", "10.txt"]
    assert b.target_names == ["grip", "open"]
    np.testing.assert_array_equal(b.data[0], [[1.0, 10], [2.0, 20], [3.0, 15]])


def test_read_trials_whitespace_and_trailing_comma():
    """Whitespace-delimited rows and a trailing comma are read alike."""
    b = read_trials(DATA / "trials", subject_from="folder", usecols=[2, 3])
    np.testing.assert_array_equal(b.data[3], [[7.5, 1.0], [7.5, 2.0]])
    np.testing.assert_array_equal(b.data[4], [[1.0, 1.0], [2.0, 2.0]])


def test_read_trials_label_from_regex():
    """A filename regex gives the labels; named groups are used."""
    X, y = read_trials(
        DATA / "trials",
        label_from="regex",
        label_regex=r"(?P<label>grip|open)/",
        pattern="*.txt",
        usecols=slice(2, None),
        return_X_y=True,
    )
    assert len(X) == 5
    assert sorted(y.tolist()) == ["grip", "grip", "grip", "open", "open"]


def test_read_trials_manifest():
    """A manifest CSV lists files, labels and subjects in its order."""
    with pytest.warns(UnreadFilesWarning, match="3 file.s. not in the manifest"):
        b = read_trials(
            DATA / "trials",
            label_from="manifest",
            subject_from="manifest",
            manifest=DATA / "manifest.csv",
            usecols=slice(2, None),
        )
    assert b.target.tolist() == ["pinch", "spread"]
    assert b.groups.tolist() == ["alice", "bob"]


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


def test_read_trials_channel_count_mismatch(tmp_path):
    """A trial with another channel count raises, naming both files."""
    (tmp_path / "c").mkdir()
    shutil.copy(DATA / "trials" / "subj1" / "grip" / "0.txt", tmp_path / "c" / "0.txt")
    shutil.copy(DATA / "bad_trials" / "fewer_channels.txt", tmp_path / "c" / "1.txt")
    with pytest.raises(ValueError, match=r"1.txt: 3 channels, but .*0.txt has 4"):
        read_trials(tmp_path)


def test_read_trials_bad_arguments(tmp_path):
    """Bad options and empty folders raise clear errors."""
    with pytest.raises(ValueError, match="is not a folder"):
        read_trials(tmp_path / "missing")
    with pytest.raises(ValueError, match="holds no trial file"):
        read_trials(tmp_path)
    with pytest.raises(ValueError, match="label_from must be one of"):
        read_trials(tmp_path, label_from="name")
    with pytest.raises(ValueError, match="needs label_regex"):
        read_trials(tmp_path, label_from="regex")
    with pytest.raises(ValueError, match="needs manifest"):
        read_trials(tmp_path, label_from="manifest")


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


@pytest.mark.skipif(not (SHARED / "vmg30-grasp").is_dir(), reason="no shared data")
def test_read_trials_vmg30():
    """The VMG30 folder reads as 168 trials of 31 channels in 6 classes."""
    with pytest.warns(UnreadFilesWarning, match=r"top level.*README.md"):
        b = read_trials(SHARED / "vmg30-grasp", usecols=slice(2, None), time_column=1)
    assert b.layout == "class" and b.unread == ["README.md"]
    assert b.sampling_rate == pytest.approx(100, rel=0.02)
    assert len(b.data) == 168
    assert b.target_names == ["bottle", "glasses", "mouse", "pen", "phone", "rest"]
    assert {m.shape[1] for m in b.data} == {31}
    lengths = [m.shape[0] for m in b.data]
    assert min(lengths) == 124 and max(lengths) == 686
    assert (
        dict(zip(*np.unique(b.target, return_counts=True), strict=True))["phone"] == 34
    )


@pytest.mark.skipif(not (SHARED / "uea-natops").is_dir(), reason="no shared data")
def test_read_ts_natops():
    """NATOPS reads as 180 + 180 motions of 51 frames and 24 channels."""
    train = read_ts(SHARED / "uea-natops" / "NATOPS_TRAIN.ts")
    test = read_ts(SHARED / "uea-natops" / "NATOPS_TEST.ts")
    X = np.stack(train.data + test.data)
    assert X.shape == (360, 51, 24)
    assert len(train.target_names) == 6
    assert np.isfinite(X).all()


def _zip_problem(folder, name="Tiny"):
    """Write ``{name}.zip`` holding the tiny problem as train and test."""
    path = folder / f"{name}.zip"
    text = (DATA / "ts" / "equal.ts").read_text()
    with zipfile.ZipFile(path, "w") as z:
        z.writestr(f"{name}/{name}_TRAIN.ts", text)
        z.writestr(f"{name}/{name}_TEST.ts", text)
    return path


@pytest.fixture
def server(tmp_path):
    """A loopback HTTP server over a folder holding Tiny.zip."""
    root = tmp_path / "www"
    root.mkdir()
    _zip_problem(root)

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    handler = functools.partial(Quiet, directory=str(root))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}", root
    httpd.shutdown()
    httpd.server_close()


def test_fetch_uea_downloads_once_and_caches(server, tmp_path):
    """The zip is downloaded, its hash stored, and later loads work offline."""
    pytest.importorskip("pooch")
    url, root = server
    home = tmp_path / "home"
    b = fetch_uea("Tiny", data_home=home, base_url=url)
    assert len(b.data) == 6 and b.split.tolist() == ["train"] * 3 + ["test"] * 3
    stored = (home / "uea" / "Tiny" / "Tiny.zip.sha256").read_text().strip()
    assert stored == hashlib.sha256((root / "Tiny.zip").read_bytes()).hexdigest()
    (root / "Tiny.zip").unlink()  # the server no longer has it
    X, y = fetch_uea(
        "Tiny", split="test", data_home=home, base_url=url, return_X_y=True
    )
    assert len(X) == 3 and y.tolist() == ["up", "down", "up"]


def test_fetch_uea_checks_known_hash(server, tmp_path):
    """A wrong known_hash is refused."""
    pytest.importorskip("pooch")
    url, _ = server
    with pytest.raises(ValueError, match="(?i)hash"):
        fetch_uea("Tiny", data_home=tmp_path / "h", base_url=url, known_hash="0" * 64)


def test_fetch_uea_offline_says_where_to_put_files(server, tmp_path):
    """A download failure names the folder where the files go by hand."""
    pytest.importorskip("pooch")
    url, _ = server
    with pytest.raises(OSError, match=r"put Absent_TRAIN.ts and Absent_TEST.ts"):
        fetch_uea("Absent", data_home=tmp_path / "h", base_url=url)
    with pytest.raises(OSError, match="is not in the cache"):
        fetch_uea("Absent", data_home=tmp_path / "h", download_if_missing=False)


def test_fetch_uea_reads_files_put_by_hand(tmp_path):
    """Files placed by hand in the cache folder are read without a download."""
    folder = tmp_path / "uea" / "Tiny"
    folder.mkdir(parents=True)
    for part in ("TRAIN", "TEST"):
        shutil.copy(DATA / "ts" / "equal.ts", folder / f"Tiny_{part}.ts")
    b = fetch_uea("Tiny", data_home=tmp_path, download_if_missing=False)
    assert len(b.data) == 6


def test_get_data_home_env(tmp_path, monkeypatch):
    """SKCOPULA_DATA sets the default cache folder."""
    monkeypatch.setenv("SKCOPULA_DATA", str(tmp_path / "cache"))
    assert get_data_home() == tmp_path / "cache"
    assert (tmp_path / "cache").is_dir()


def test_fetch_uea_bad_arguments(tmp_path):
    """Bad names and splits raise ValueError."""
    with pytest.raises(ValueError, match="split must be"):
        fetch_uea("Tiny", split="valid", data_home=tmp_path)
    with pytest.raises(ValueError, match="UEA problem name"):
        fetch_uea("../x", data_home=tmp_path)


def _tree(root, files):
    """Write ``{relative path: text}`` under ``root``; return ``root``."""
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_text(text)
    return root


ROWS = "1,2\n3,5\n4,4\n"


def test_read_trials_nested_folders_not_silently_dropped(tmp_path):
    """A trial one folder deeper than the others is named, never dropped."""
    _tree(tmp_path, {"a/1.txt": ROWS, "a/s1/1.txt": ROWS, "b/1.txt": ROWS})
    with pytest.raises(ValueError, match=r"different depths.*a/s1/1.txt"):
        read_trials(tmp_path)
    with pytest.raises(ValueError, match=r"a/s1/1.txt is 2 folder\(s\) deep"):
        read_trials(tmp_path, layout="class")


def test_read_trials_hidden_folders_not_read_as_classes(tmp_path):
    """Hidden entries (.ipynb_checkpoints, .DS_Store) are ignored and listed."""
    _tree(
        tmp_path,
        {
            "a/1.txt": ROWS,
            "b/1.txt": ROWS,
            ".ipynb_checkpoints/1.txt": ROWS,
            "a/.DS_Store": b"\x00\x01",
        },
    )
    b = read_trials(tmp_path)  # no warning: the test config makes it an error
    assert b.target_names == ["a", "b"]
    assert b.unread == [".ipynb_checkpoints", "a/.DS_Store"]


def test_read_trials_dangling_symlink_named_in_error(tmp_path):
    """A broken symbolic link among the trials is an error naming it."""
    _tree(tmp_path, {"a/1.txt": ROWS, "b/1.txt": ROWS})
    (tmp_path / "a" / "2.txt").symlink_to(tmp_path / "gone.txt")
    with pytest.raises(ValueError, match=r"a/2.txt is a broken symbolic link"):
        read_trials(tmp_path)


def test_read_trials_top_level_files_warned(tmp_path):
    """A file beside the class folders is not a trial: warned, named, listed."""
    _tree(tmp_path, {"a/1.txt": ROWS, "b/1.txt": ROWS, "notes.txt": "x"})
    with pytest.warns(UnreadFilesWarning, match=r"top level.*\(notes.txt\)"):
        b = read_trials(tmp_path)
    assert b.unread == ["notes.txt"] and len(b.data) == 2


def test_read_trials_files_pattern_does_not_match_warned(tmp_path):
    """Files left out by pattern (here an upper-case suffix) are named."""
    _tree(tmp_path, {"a/1.csv": ROWS, "a/2.CSV": ROWS, "b/1.csv": ROWS})
    with pytest.warns(UnreadFilesWarning, match=r"not matching pattern.*a/2.CSV"):
        b = read_trials(tmp_path, pattern="*.csv")
    assert len(b.data) == 2


def test_read_trials_empty_class_folder_warned(tmp_path):
    """An empty folder is named in the warning."""
    _tree(tmp_path, {"a/1.txt": ROWS, "b/1.txt": ROWS})
    (tmp_path / "c").mkdir()
    with pytest.warns(UnreadFilesWarning, match=r"1 empty folder.*\(c/\)"):
        read_trials(tmp_path)


def test_read_trials_headers_matched_by_name_across_files(tmp_path):
    """x,y,z in one file and z,y,x in another are re-ordered by name."""
    _tree(
        tmp_path,
        {"a/1.csv": "x,y,z\n1,2,3\n4,5,6\n", "b/1.csv": "z,y,x\n30,20,10\n60,50,40\n"},
    )
    b = read_trials(tmp_path)
    assert b.channel_names == ["x", "y", "z"]
    np.testing.assert_array_equal(b.data[1], [[10, 20, 30], [40, 50, 60]])


def test_read_trials_headers_mismatch_refused(tmp_path):
    """A header that lacks a name, or a missing header, is refused."""
    _tree(tmp_path, {"a/1.csv": "x,y\n1,2\n3,4\n", "b/1.csv": "x,w\n1,2\n3,4\n"})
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
    _tree(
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


def test_read_trials_manifest_strict_decoding_keeps_labels_apart(tmp_path):
    """Manifest labels café / cafè in latin-1 stay two classes with encoding=."""
    _tree(tmp_path, {"t/1.txt": ROWS, "t/2.txt": ROWS})
    manifest = tmp_path / "m.csv"
    manifest.write_bytes(
        "file,label\nt/1.txt,caf\u00e9\nt/2.txt,caf\u00e8\n".encode("latin-1")
    )
    kw = {"label_from": "manifest", "manifest": manifest}
    with pytest.raises(ValueError, match=r"m.csv, line 2: cannot be decoded"):
        read_trials(tmp_path, **kw)
    b = read_trials(tmp_path, encoding="latin-1", **kw)
    assert b.target_names == ["caf\u00e8", "caf\u00e9"]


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


def test_read_trials_layout_subject_class_detected(tmp_path):
    """root/<subject>/<class>/* is detected: subjects go into groups."""
    _tree(tmp_path, {f"s{i}/{c}/t1.csv": ROWS for i in (1, 2) for c in "ab"})
    b = read_trials(tmp_path)
    assert b.layout == "subject/class"
    assert b.target.tolist() == ["a", "b", "a", "b"]
    assert b.groups.tolist() == ["s1", "s1", "s2", "s2"]


def test_read_trials_layout_class_subject_prefix_detected(tmp_path):
    """root/<class>/<subject>_* is detected when prefixes recur across classes."""
    _tree(
        tmp_path,
        {f"{c}/{s}_{k}.csv": ROWS for c in "ab" for s in ("p1", "p2") for k in (1, 2)},
    )
    b = read_trials(tmp_path)
    assert b.layout == "class/subject_"
    assert b.groups.tolist() == ["p1", "p1", "p2", "p2"] * 2
    # one prefix only ("trial_") is a file name, not a subject
    _tree(tmp_path / "x", {f"{c}/trial_{k}.csv": ROWS for c in "ab" for k in (1, 2)})
    b = read_trials(tmp_path / "x")
    assert b.layout == "class" and b.groups is None


def test_read_trials_layout_explicit_and_conflicts(tmp_path):
    """An explicit layout is obeyed; contradictions are refused."""
    _tree(tmp_path, {f"{c}/{s}_1.csv": ROWS for c in "ab" for s in ("p1", "p2")})
    assert read_trials(tmp_path, layout="class").groups is None
    with pytest.raises(ValueError, match=r"is 1 folder\(s\) deep, but the layout"):
        read_trials(tmp_path, layout="subject/class")
    with pytest.raises(ValueError, match="layout must be 'auto' or one of"):
        read_trials(tmp_path, layout="flat")
    with pytest.raises(ValueError, match="subject_from='folder' is the layout"):
        read_trials(tmp_path, layout="class", subject_from="folder")
    _tree(tmp_path / "y", {"a/nounderscore.csv": ROWS, "b/p1_1.csv": ROWS})
    with pytest.raises(ValueError, match="needs file names <subject>_<rest>"):
        read_trials(tmp_path / "y", layout="class/subject_")


def test_read_trials_time_column_gives_sampling_rate_and_times(tmp_path):
    """The time column is dropped, gives per-trial times and the rate in Hz."""
    _tree(
        tmp_path,
        {
            "a/1.tsv": "t\tthumb\tindex\n0.00\t1\t2\n0.02\t2\t3\n0.04\t3\t3\n",
            "b/1.tsv": "t\tthumb\tindex\n1.00\t1\t2\n1.02\t2\t1\n",
        },
    )
    b = read_trials(tmp_path, time_column="t")
    assert b.channel_names == ["thumb", "index"]
    assert b.sampling_rate == pytest.approx(50.0)
    np.testing.assert_allclose(b.times[1], [1.0, 1.02])
    assert read_trials(tmp_path, time_column=0).channel_names == ["thumb", "index"]
    assert read_trials(tmp_path).sampling_rate is None
    (tmp_path / "b" / "1.tsv").write_text("t\tthumb\tindex\n1.0\t1\t2\n0.9\t2\t1\n")
    with pytest.raises(ValueError, match=r"b/1.tsv, line 3: the time column goes"):
        read_trials(tmp_path, time_column="t")
    for f in ("a/1.tsv", "b/1.tsv"):
        (tmp_path / f).write_text("1.0\t1\t2\n1.1\t2\t1\n")
    with pytest.raises(ValueError, match=r"time_column names the column 't'"):
        read_trials(tmp_path, time_column="t")


def test_read_trials_as_frame_sets_feature_names(tmp_path):
    """as_frame=True gives DataFrames, so estimators record the channel names."""
    _tree(
        tmp_path,
        {
            f"{c}/{k}.txt": "x y z\n"
            + "\n".join(
                f"{k + i} {(i * 7) % 5} {c == 'a' and i or -i}" for i in range(6)
            )
            for c in "ab"
            for k in (1, 2)
        },
    )
    b = read_trials(tmp_path, as_frame=True)
    assert list(b.data[0].columns) == ["x", "y", "z"]
    clf = CopulaTemplateClassifier().fit(b.data, b.target)
    assert clf.feature_names_in_.tolist() == ["x", "y", "z"]


def test_read_trials_binary_file_named(tmp_path):
    """A binary file among the trials is one clear error naming it."""
    _tree(
        tmp_path,
        {"a/1.txt": ROWS, "a/2.txt": b"\x89PNG\r\n\x1a\n\x00\x00", "b/1.txt": ROWS},
    )
    with pytest.raises(ValueError, match=r"a/2.txt: this looks like a binary file"):
        read_trials(tmp_path)


def test_read_trials_mixed_column_counts_named(tmp_path):
    """Trials with different column counts are one error naming both files."""
    _tree(tmp_path, {"a/1.txt": ROWS, "b/1.txt": "1,2,3\n4,5,6\n"})
    with pytest.raises(ValueError, match=r"b/1.txt: 3 channels, but .*a/1.txt has 2"):
        read_trials(tmp_path)


def test_read_trials_empty_root_and_only_top_level_files(tmp_path):
    """A root with only top-level files says they are not trials."""
    _tree(tmp_path, {"1.csv": ROWS})
    with pytest.raises(ValueError, match=r"no trial file.*top level.*\(1.csv\)"):
        read_trials(tmp_path)


def test_fetch_uea_html_error_page_not_pinned(server, tmp_path):
    """An HTML error page is refused and not cached; a later call then works."""
    pytest.importorskip("pooch")
    url, root = server
    good = (root / "Tiny.zip").read_bytes()
    (root / "Tiny.zip").write_text(
        "<!DOCTYPE html><html>503 Service Unavailable</html>"
    )
    home = tmp_path / "home"
    with pytest.raises(ValueError, match=r"not a zip archive.*<!DOCTYPE html"):
        fetch_uea("Tiny", data_home=home, base_url=url)
    folder = home / "uea" / "Tiny"
    assert sorted(p.name for p in folder.iterdir()) == []  # nothing pinned or kept
    (root / "Tiny.zip").write_bytes(good)  # the server is fixed
    assert len(fetch_uea("Tiny", data_home=home, base_url=url).data) == 6


def test_fetch_uea_truncated_download_not_pinned(server, tmp_path):
    """A truncated zip is refused and not cached; a later call then works."""
    pytest.importorskip("pooch")
    url, root = server
    good = (root / "Tiny.zip").read_bytes()
    (root / "Tiny.zip").write_bytes(good[: len(good) // 2])
    home = tmp_path / "home"
    with pytest.raises(ValueError, match="not a zip archive"):
        fetch_uea("Tiny", data_home=home, base_url=url)
    assert not (home / "uea" / "Tiny" / "Tiny.zip.sha256").exists()
    (root / "Tiny.zip").write_bytes(good)
    assert len(fetch_uea("Tiny", data_home=home, base_url=url).data) == 6


def test_fetch_uea_stored_hash_mismatch_names_sha256_file(server, tmp_path):
    """A download that differs from the pinned hash names the .sha256 file."""
    pytest.importorskip("pooch")
    url, root = server
    home = tmp_path / "home"
    fetch_uea("Tiny", data_home=home, base_url=url)
    folder = home / "uea" / "Tiny"
    for f in folder.iterdir():
        if f.suffix != ".sha256":
            f.unlink()
    with zipfile.ZipFile(root / "Tiny.zip", "a") as z:  # the archive changed
        z.writestr("Tiny/README.txt", "new")
    with pytest.raises(ValueError, match=r"Tiny.zip.sha256.*delete that file"):
        fetch_uea("Tiny", data_home=home, base_url=url)
    assert not (folder / "Tiny.zip").exists()  # the unverified file is not kept


def test_fetch_uea_extraction_is_atomic(server, tmp_path, monkeypatch):
    """A failure while extracting leaves no partial .ts file under its name."""
    pytest.importorskip("pooch")
    import skcopula.datasets._fetchers as fetchers

    url, _ = server
    home = tmp_path / "home"
    real = fetchers._copy_member
    calls = []

    def fail_second(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise OSError("disk full")
        return real(*args, **kwargs)

    monkeypatch.setattr(fetchers, "_copy_member", fail_second)
    with pytest.raises(OSError, match="disk full"):
        fetch_uea("Tiny", data_home=home, base_url=url)
    names = sorted(p.name for p in (home / "uea" / "Tiny").iterdir())
    assert not [n for n in names if n.endswith(".ts")]  # neither half is visible
    assert not [n for n in names if n.startswith(".")]  # temporaries cleaned up
    monkeypatch.setattr(fetchers, "_copy_member", real)
    assert len(fetch_uea("Tiny", data_home=home, base_url=url).data) == 6


def test_fetch_uea_zip_bomb_refused(tmp_path):
    """A zip that expands far beyond its size is refused before it is written."""
    folder = tmp_path / "uea" / "Bomb"
    folder.mkdir(parents=True)
    with zipfile.ZipFile(folder / "Bomb.zip", "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("Bomb_TRAIN.ts", "0," * 2_500_000)  # 5 MB of one pattern
        z.writestr("Bomb_TEST.ts", "0," * 10)
    assert (folder / "Bomb.zip").stat().st_size < 20_000
    with pytest.raises(ValueError, match=r"expand to .* refused"):
        fetch_uea("Bomb", data_home=tmp_path, download_if_missing=False)
    assert not (folder / "Bomb_TRAIN.ts").exists()


def test_fetch_uea_duplicate_basenames_refused(tmp_path):
    """Two members with one basename are an error, not last-wins."""
    folder = tmp_path / "uea" / "Tiny"
    folder.mkdir(parents=True)
    text = (DATA / "ts" / "equal.ts").read_text()
    with zipfile.ZipFile(folder / "Tiny.zip", "w") as z:
        z.writestr("Tiny/Tiny_TRAIN.ts", text)
        z.writestr("old/Tiny_TRAIN.ts", text)
        z.writestr("Tiny/Tiny_TEST.ts", text)
    with pytest.raises(ValueError, match=r"two members named Tiny_TRAIN.ts"):
        fetch_uea("Tiny", data_home=tmp_path, download_if_missing=False)


def test_read_trials_symlink_loop_read_once(tmp_path):
    """A symbolic link back to the root is not walked twice (nor forever)."""
    _tree(tmp_path, {"a/1.txt": ROWS, "b/1.txt": ROWS})
    (tmp_path / "a" / "loop").symlink_to(tmp_path, target_is_directory=True)
    with pytest.warns(UnreadFilesWarning, match=r"read under its own name \(a/loop\)"):
        b = read_trials(tmp_path)
    assert len(b.data) == 2 and b.target_names == ["a", "b"]
    assert b.unread == ["a/loop"]
