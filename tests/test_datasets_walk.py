"""Tests that every entry under a folder is accounted for (datasets._walk)."""

from pathlib import Path

import pytest
from _trees import ROWS, write_tree

from skcopula.datasets import read_trials
from skcopula.exceptions import UnreadFilesWarning


def test_read_trials_hidden_folders_not_read_as_classes(tmp_path):
    """Hidden entries (.ipynb_checkpoints, .DS_Store) are ignored and listed."""
    write_tree(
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
    write_tree(tmp_path, {"a/1.txt": ROWS, "b/1.txt": ROWS})
    (tmp_path / "a" / "2.txt").symlink_to(tmp_path / "gone.txt")
    with pytest.raises(ValueError, match=r"a/2.txt is a broken symbolic link"):
        read_trials(tmp_path)


def test_read_trials_files_pattern_does_not_match_warned(tmp_path):
    """Files left out by pattern (here an upper-case suffix) are named."""
    write_tree(tmp_path, {"a/1.csv": ROWS, "a/2.CSV": ROWS, "b/1.csv": ROWS})
    with pytest.warns(UnreadFilesWarning, match=r"not matching pattern.*a/2.CSV"):
        b = read_trials(tmp_path, pattern="*.csv")
    assert len(b.data) == 2


def test_read_trials_empty_class_folder_warned(tmp_path):
    """An empty folder is named in the warning."""
    write_tree(tmp_path, {"a/1.txt": ROWS, "b/1.txt": ROWS})
    (tmp_path / "c").mkdir()
    with pytest.warns(UnreadFilesWarning, match=r"1 empty folder.*\(c/\)"):
        read_trials(tmp_path)


def test_read_trials_symlink_loop_read_once(tmp_path):
    """A symbolic link back to the root is not walked twice (nor forever)."""
    write_tree(tmp_path, {"a/1.txt": ROWS, "b/1.txt": ROWS})
    (tmp_path / "a" / "loop").symlink_to(tmp_path, target_is_directory=True)
    with pytest.warns(UnreadFilesWarning, match=r"read under its own name \(a/loop\)"):
        b = read_trials(tmp_path)
    assert len(b.data) == 2 and b.target_names == ["a", "b"]
    assert b.unread == ["a/loop"]


def test_natural_sort_of_superscript_digits(tmp_path):
    """A file named '²' (str.isdigit but not int) is sorted, not a crash."""
    write_tree(
        tmp_path, {"a/1\u00b2": ROWS, "a/\u00b2": ROWS, "a/2.csv": ROWS, "a/10": ROWS}
    )
    b = read_trials(tmp_path)
    assert [Path(f).name for f in b.filenames] == ["1\u00b2", "2.csv", "10", "\u00b2"]


def test_read_trials_symlinked_class_folder_is_an_alias(tmp_path):
    """c -> b: class b keeps its motions, read once, and c is reported."""
    write_tree(tmp_path, {"a/1.csv": ROWS, "b/1.csv": ROWS, "b/2.csv": ROWS})
    (tmp_path / "c").symlink_to(tmp_path / "b", target_is_directory=True)
    with pytest.warns(UnreadFilesWarning, match=r"read under its own name \(c\)"):
        b = read_trials(tmp_path)
    assert b.target.tolist() == ["a", "b", "b"]
    assert "c" in b.unread


def test_read_trials_links_leaving_the_root_are_not_followed(tmp_path):
    """A link to a folder outside the root is reported, never walked."""
    root = write_tree(tmp_path / "root", {"a/1.csv": ROWS, "b/1.csv": ROWS})
    write_tree(tmp_path / "elsewhere", {"x/1.csv": ROWS})
    (root / "c").symlink_to(tmp_path / "elsewhere", target_is_directory=True)
    (root / "d").symlink_to("/", target_is_directory=True)
    with pytest.warns(UnreadFilesWarning, match=r"leaving the root, not followed"):
        b = read_trials(root)
    assert b.target_names == ["a", "b"]
    assert {"c", "d"} <= set(b.unread)


def test_read_trials_file_link_to_a_read_file_is_an_alias(tmp_path):
    """A link to a file read already does not give it a second label."""
    write_tree(tmp_path, {"a/1.csv": ROWS, "b/1.csv": "1,3\n2,2\n5,1\n"})
    (tmp_path / "a" / "2.csv").symlink_to(tmp_path / "b" / "1.csv")
    with pytest.warns(UnreadFilesWarning, match=r"a/2.csv"):
        b = read_trials(tmp_path)
    assert b.target.tolist() == ["a", "b"]


def test_split_by_pattern_keeps_the_order_of_both_parts(tmp_path):
    """A pattern with '/' is matched against the relative path, else the name."""
    from skcopula.datasets._walk import _split_by_pattern

    files = [tmp_path / p for p in ("a/1.csv", "a/2.txt", "b/3.csv", "b/c/4.csv")]
    chosen, other = _split_by_pattern(files, tmp_path, "*.csv")
    assert chosen == [files[0], files[2], files[3]] and other == [files[1]]
    chosen, other = _split_by_pattern(files, tmp_path, "b/*.csv")
    assert chosen == [files[2], files[3]] and other == [files[0], files[1]]
