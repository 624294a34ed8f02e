"""Tests of the folder layouts (skcopula.datasets._layout)."""

import pytest
from _trees import ROWS, write_tree

from skcopula.datasets import read_trials


def test_read_trials_nested_folders_not_silently_dropped(tmp_path):
    """A trial one folder deeper than the others is named, never dropped."""
    write_tree(tmp_path, {"a/1.txt": ROWS, "a/s1/1.txt": ROWS, "b/1.txt": ROWS})
    with pytest.raises(ValueError, match=r"different depths.*a/s1/1.txt"):
        read_trials(tmp_path)
    with pytest.raises(ValueError, match=r"a/s1/1.txt is 2 folder\(s\) deep"):
        read_trials(tmp_path, layout="class")


def test_read_trials_layout_subject_class_detected(tmp_path):
    """root/<subject>/<class>/* is detected: subjects go into groups."""
    write_tree(tmp_path, {f"s{i}/{c}/t1.csv": ROWS for i in (1, 2) for c in "ab"})
    b = read_trials(tmp_path)
    assert b.layout == "subject/class"
    assert b.target.tolist() == ["a", "b", "a", "b"]
    assert b.groups.tolist() == ["s1", "s1", "s2", "s2"]


def test_read_trials_layout_class_subject_prefix_detected(tmp_path):
    """root/<class>/<subject>_* is detected when prefixes recur across classes."""
    write_tree(
        tmp_path,
        {f"{c}/{s}_{k}.csv": ROWS for c in "ab" for s in ("p1", "p2") for k in (1, 2)},
    )
    b = read_trials(tmp_path)
    assert b.layout == "class/subject_"
    assert b.groups.tolist() == ["p1", "p1", "p2", "p2"] * 2
    # one prefix only ("trial_") is a file name, not a subject
    write_tree(
        tmp_path / "x", {f"{c}/trial_{k}.csv": ROWS for c in "ab" for k in (1, 2)}
    )
    b = read_trials(tmp_path / "x")
    assert b.layout == "class" and b.groups is None


def test_read_trials_layout_explicit_and_conflicts(tmp_path):
    """An explicit layout is obeyed; contradictions are refused."""
    write_tree(tmp_path, {f"{c}/{s}_1.csv": ROWS for c in "ab" for s in ("p1", "p2")})
    assert read_trials(tmp_path, layout="class").groups is None
    with pytest.raises(ValueError, match=r"is 1 folder\(s\) deep, but the layout"):
        read_trials(tmp_path, layout="subject/class")
    with pytest.raises(ValueError, match="layout must be 'auto' or one of"):
        read_trials(tmp_path, layout="flat")
    with pytest.raises(ValueError, match="subject_from='folder' is the layout"):
        read_trials(tmp_path, layout="class", subject_from="folder")
    write_tree(tmp_path / "y", {"a/nounderscore.csv": ROWS, "b/p1_1.csv": ROWS})
    with pytest.raises(ValueError, match="needs file names <subject>_<rest>"):
        read_trials(tmp_path / "y", layout="class/subject_")


def test_layout_of_detects_and_checks_every_file(tmp_path):
    """Two folders deep is 'subject/class'; a file at another depth is named."""
    from skcopula.datasets._layout import _layout_of

    files = [tmp_path / "s1" / "open" / "0.csv", tmp_path / "s2" / "close" / "0.csv"]
    assert _layout_of(files, tmp_path, "auto") == "subject/class"
    with pytest.raises(
        ValueError, match=r"0.csv is 2 folder\(s\) deep, but the layout"
    ):
        _layout_of(files, tmp_path, "class")
