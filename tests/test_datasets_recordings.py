"""Tests of read_recordings (skcopula.datasets._recordings).

Unlabelled files, every one accounted for.
"""

import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from _trees import ROWS, write_tree

from skcopula import CopulaTemplateClassifier
from skcopula.exceptions import UnreadFilesWarning


def test_read_recordings_accepts_one_path_or_a_list(tmp_path):
    from skcopula.datasets import read_recordings

    write_tree(tmp_path, {"1.csv": ROWS, "2.csv": ROWS})
    one = read_recordings(str(tmp_path))
    assert [Path(f).name for f in one.filenames] == ["1.csv", "2.csv"]
    assert read_recordings(tmp_path).filenames == one.filenames
    assert read_recordings([str(tmp_path)]).filenames == one.filenames


def test_read_recordings_reads_symlinked_folders_and_warns_fifos(tmp_path):
    """9 entries: each read, refused or warned about, never silently skipped."""
    from skcopula.datasets import read_recordings

    root = write_tree(tmp_path / "root", {"1.csv": ROWS, "sub/2.csv": ROWS})
    write_tree(tmp_path / "outside", {"3.csv": ROWS})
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

    root = write_tree(tmp_path, {"1.csv": ROWS, "sub/2.csv": ROWS})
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

    from skcopula.datasets import read_recordings

    write_tree(tmp_path, {"1.csv": ROWS})

    def refuse(*args, **kwargs):
        raise AssertionError("copied")

    monkeypatch.setattr(shutil, "copyfile", refuse)
    assert len(read_recordings(tmp_path).data) == 1


def test_read_recordings_matches_the_model_channels_by_name(tmp_path):
    import pandas as pd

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
    write_tree(
        tmp_path,
        {"r/1.csv": "x,y,z\n1,2,3\n4,5,7\n", "r/2.csv": "z,x,y\n3,1,2\n7,4,5\n"},
    )
    rec = read_recordings(tmp_path / "r", channel_names=names)
    np.testing.assert_array_equal(rec.data[0], rec.data[1])
    write_tree(tmp_path, {"r/2.csv": "z,x,w\n3,1,2\n7,4,5\n"})
    with pytest.raises(
        ValueError, match=r"2.csv: .*lacks the channel\(s\) \['y'\].*the model"
    ):
        read_recordings(tmp_path / "r", channel_names=names)


def test_read_recordings_without_names_never_reorders_to_the_first_file(tmp_path):
    """By position: a file whose header differs from the first's is refused."""
    from skcopula.datasets import read_recordings

    write_tree(tmp_path, {"1.csv": "x,y\n1,2\n3,4\n", "2.csv": "y,x\n2,1\n4,3\n"})
    with pytest.raises(ValueError, match=r"2.csv: the header \['y', 'x'\] differs"):
        read_recordings(tmp_path)
    rec = read_recordings(tmp_path / "2.csv")
    assert rec.channel_names == ["y", "x"] and rec.data[0][0].tolist() == [2, 1]
