"""Tests of read_trials as a whole (skcopula.datasets._trials).

Its options, its Bunch and the steps it is composed of.
"""

import shutil
from pathlib import Path

import numpy as np
import pytest
from _trees import DATA, ROWS, SHARED, write_tree

from skcopula import CopulaTemplateClassifier
from skcopula.datasets import read_trials
from skcopula.exceptions import UnreadFilesWarning


def test_read_trials_labels_subjects_from_folders():
    """Labels and subjects come from the folders, files in natural order."""
    b = read_trials(DATA / "trials", subject_from="folder", usecols=slice(2, None))
    assert b.target.tolist() == ["grip", "grip", "open", "grip", "open"]
    assert b.groups.tolist() == ["subj1", "subj1", "subj1", "subj2", "subj2"]
    assert [Path(f).name for f in b.filenames[:2]] == ["0.txt", "10.txt"]
    assert b.target_names == ["grip", "open"]
    np.testing.assert_array_equal(b.data[0], [[1.0, 10], [2.0, 20], [3.0, 15]])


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


def test_read_trials_top_level_files_warned(tmp_path):
    """A file beside the class folders is not a trial: warned, named, listed."""
    write_tree(tmp_path, {"a/1.txt": ROWS, "b/1.txt": ROWS, "notes.txt": "x"})
    with pytest.warns(UnreadFilesWarning, match=r"top level.*\(notes.txt\)"):
        b = read_trials(tmp_path)
    assert b.unread == ["notes.txt"] and len(b.data) == 2


def test_read_trials_time_column_gives_sampling_rate_and_times(tmp_path):
    """The time column is dropped, gives per-trial times and the rate in Hz."""
    write_tree(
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
    write_tree(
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


def test_read_trials_empty_root_and_only_top_level_files(tmp_path):
    """A root with only top-level files says they are not trials."""
    write_tree(tmp_path, {"1.csv": ROWS})
    with pytest.raises(ValueError, match=r"no trial file.*top level.*\(1.csv\)"):
        read_trials(tmp_path)


# -- the steps read_trials is composed of ----------------------------------------


def test_check_options_subject_from_folder_is_the_subject_class_layout(tmp_path):
    """subject_from='folder' implies the 'subject/class' layout; else as given."""
    from skcopula.datasets._trials import _check_options

    options = dict(
        label_from="folder",
        label_regex=None,
        manifest=None,
        subject_regex=None,
        header="infer",
    )
    assert (
        _check_options(tmp_path, layout="auto", subject_from="folder", **options)
        == "subject/class"
    )
    assert (
        _check_options(tmp_path, layout="class", subject_from=None, **options)
        == "class"
    )
    with pytest.raises(ValueError, match="is not a folder"):
        _check_options(tmp_path / "absent", layout="auto", subject_from=None, **options)


def test_pattern_entries_leave_top_level_files_out_in_natural_order(tmp_path):
    """Top-level files are set apart, the rest in natural order with its layout."""
    from skcopula.datasets._trials import _pattern_entries

    names = ["b/10.csv", "b/2.csv", "a/1.csv", "README.md", "a/notes.txt"]
    write_tree(tmp_path, dict.fromkeys(names, ROWS))
    files = sorted(tmp_path.rglob("*.*"))
    entries, layout, left = _pattern_entries(files, tmp_path, "*.csv", "folder", "auto")
    assert [e[0].relative_to(tmp_path).as_posix() for e in entries] == [
        "a/1.csv",
        "b/2.csv",
        "b/10.csv",
    ]
    assert layout == "class"
    assert left == {
        "file(s) not matching pattern '*.csv'": ["README.md", "a/notes.txt"],
        "file(s) at the top level, outside any class folder": [],
    }


def test_sampling_rate_is_the_median_step_of_every_trial():
    """Steps 0.01, 0.01 and 0.02 s: the median 0.01 s gives 100 Hz; none gives None."""
    from skcopula.datasets._trials import _sampling_rate

    rate = _sampling_rate([np.array([0.0, 0.01, 0.02]), np.array([0.0, 0.02])])
    assert rate == pytest.approx(100.0)
    assert _sampling_rate([np.array([0.0])]) is None
