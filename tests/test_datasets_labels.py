"""Tests of where labels and subjects come from (skcopula.datasets._labels).

Regular expressions, manifests and labels that print alike.
"""

import pytest
from _trees import DATA, ROWS, write_tree

from skcopula.datasets import read_trials
from skcopula.exceptions import UnreadFilesWarning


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


def test_read_trials_manifest_strict_decoding_keeps_labels_apart(tmp_path):
    """Manifest labels café / cafè in latin-1 stay two classes with encoding=."""
    write_tree(tmp_path, {"t/1.txt": ROWS, "t/2.txt": ROWS})
    manifest = tmp_path / "m.csv"
    manifest.write_bytes(
        "file,label\nt/1.txt,caf\u00e9\nt/2.txt,caf\u00e8\n".encode("latin-1")
    )
    kw = {"label_from": "manifest", "manifest": manifest}
    with pytest.raises(ValueError, match=r"m.csv, line 2: cannot be decoded"):
        read_trials(tmp_path, **kw)
    b = read_trials(tmp_path, encoding="latin-1", **kw)
    assert b.target_names == ["caf\u00e8", "caf\u00e9"]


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
    root = write_tree(tmp_path / "root", {"a/1.csv": ROWS})
    write_tree(tmp_path, {"out.csv": ROWS})
    (tmp_path / "m.csv").write_text("file,label\n" + rows)
    with pytest.raises(ValueError, match=message):
        read_trials(root, label_from="manifest", manifest=tmp_path / "m.csv")


@pytest.mark.parametrize(
    "first, second", [("caf\u00e9", "cafe\u0301"), ("a", "a "), ("b", " b")], ids=repr
)
def test_labels_that_print_alike_are_refused(tmp_path, first, second):
    write_tree(tmp_path, {f"{first}/1.csv": ROWS, f"{second}/1.csv": ROWS})
    with pytest.raises(ValueError, match=r"print alike"):
        read_trials(tmp_path)
    (tmp_path / "m.csv").write_text(
        f"file,label\n{first}/1.csv,{first}\n{second}/1.csv,{second}\n"
    )
    with pytest.raises(ValueError, match=r"m.csv: the labels .* print alike"):
        read_trials(tmp_path, label_from="manifest", manifest=tmp_path / "m.csv")


def test_label_and_subject_from_the_layout_or_a_regex():
    """The class folder and subject prefix of 'class/subject_', or regex groups."""
    from skcopula.datasets._labels import _label_and_subject

    def origin(relpath, **options):
        where = dict(label_regex=None, subject_from=None, subject_regex=None)
        return _label_and_subject(relpath, relpath, None, None, **(where | options))

    by_folder = dict(label_from="folder")
    assert origin("grip/s3_1.csv", layout="class/subject_", **by_folder) == (
        "grip",
        "s3",
    )
    assert origin("grip/s3_1.csv", layout="class", **by_folder) == ("grip", None)
    assert origin(
        "run-s7/grip_1.csv",
        label_from="regex",
        label_regex=r"/(?P<label>[a-z]+)_",
        subject_from="regex",
        subject_regex=r"run-(\w+)/",
        layout=None,
    ) == ("grip", "s7")
