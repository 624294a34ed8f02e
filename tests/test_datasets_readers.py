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
    with pytest.raises(ValueError, match=match):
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
    """Unequal lengths are kept and '?' becomes NaN."""
    X, y = read_ts(DATA / "ts" / "unequal_missing.ts", return_X_y=True)
    assert [m.shape for m in X] == [(4, 1), (3, 1)]
    assert np.isnan(X[1][1, 0]) and X[1][2, 0] == 7.0
    assert y.tolist() == ["1", "2"]


def test_read_ts_missing_values_rejected_by_classifier():
    """NaN from missing values is refused by the classifier with a clear error."""
    X, y = read_ts(DATA / "ts" / "unequal_missing.ts", return_X_y=True)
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
    b = read_trials(SHARED / "vmg30-grasp", usecols=slice(2, None))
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
