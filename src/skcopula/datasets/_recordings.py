"""Unlabelled recordings, one motion per file, read with a dataset's options.

:func:`read_recordings` is what ``skcopula predict`` reads: files, or folders
of them, with the reading options of :func:`~skcopula.datasets.load_dataset`
(those a model was trained with), matched to a model's channels by name.
"""

import os
from pathlib import Path

from sklearn.utils import Bunch

from ._loading import _check_complete, _trial_options
from ._table import _read_table
from ._walk import (
    _natural_key,
    _refuse_broken_links,
    _split_by_pattern,
    _unread_warning,
    _walk,
)

__all__ = ["read_recordings"]


def read_recordings(
    paths,
    *,
    channel_names=None,
    header="infer",
    time_column=None,
    pattern="*",
    drop_columns=0,
    delimiter=None,
    encoding="utf-8",
):
    """Read unlabelled recordings, one motion per file.

    Every file is read, refused (a ``ValueError`` naming it) or warned about
    (an :class:`~skcopula.exceptions.UnreadFilesWarning` naming it, and the
    result's ``unread``), with the rules of
    :func:`~skcopula.datasets.read_trials`.

    Parameters
    ----------
    paths : str, Path or list of them
        Files, or folders whose files (matching ``pattern``, at any depth,
        hidden ones left out) are read in natural order. One path may be
        given alone.
    channel_names : list of str, default=None
        The channels every file must have, in the order returned: those a
        model was trained with (its ``feature_names_in_``). Every file is
        matched to them by name (its columns re-ordered); a file lacking one
        of them, having one more, or without a header raises a
        ``ValueError`` naming the file and the channel. None (a model
        without names): every file is read by position, and must have the
        header of the first file (or none), in the same order.
    header : "infer", int or None, default="infer"
        As for :func:`load_dataset`; every option is, so that the options a
        model was trained with can be reused.
    time_column : int, str or None, default=None
        A time column, dropped from the channels.
    pattern : str, default="*"
        Glob of the files in the folders.
    drop_columns : int, default=0
        Leading columns to drop.
    delimiter : str or None, default=None
        The column delimiter; None detects it.
    encoding : str, default="utf-8"
        The text encoding.

    Returns
    -------
    data : Bunch
        ``data`` (list of motions), ``filenames`` (the file of every motion),
        ``channel_names`` (the names of the columns of ``data``, or None) and
        ``unread`` (entries of the folders that were not read).

    Raises
    ------
    ValueError
        If a path does not exist, a folder holds no file to read or cannot
        be listed, a file is malformed, or its channels do not match.

    Warns
    -----
    UnreadFilesWarning
        When entries of a folder are not read: files ``pattern`` does not
        match, FIFOs and other special files, symbolic links to folders (or
        files) read under their own name or leaving the folder.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from skcopula.datasets import read_recordings
    >>> root = Path(tempfile.mkdtemp())
    >>> _ = (root / "a.csv").write_text("x,y\\n1,2\\n2,4\\n3,5\\n")
    >>> _ = (root / "b.csv").write_text("y,x\\n20,10\\n40,20\\n50,30\\n")
    >>> rec = read_recordings(root, channel_names=["x", "y"])
    >>> rec.data[1][:, 0].tolist(), Path(rec.filenames[1]).name
    ([10.0, 20.0, 30.0], 'b.csv')
    """
    if isinstance(paths, str | os.PathLike):
        paths = [paths]
    elif not isinstance(paths, list | tuple):
        paths = list(paths)
    if not paths:
        raise ValueError("read_recordings needs at least one file or folder.")
    files, unread = [], {}
    for path in map(Path, paths):
        if path.is_dir():
            found = _walk(path)
            rel = lambda p, path=path: p.relative_to(path).as_posix()  # noqa: E731
            _refuse_broken_links(found["broken"], path, pattern)
            chosen, other = _split_by_pattern(found["files"], path, pattern)
            groups = {
                f"file(s) not matching pattern {pattern!r}": other,
                "broken symbolic link(s)": found["broken"],
                "special file(s)": found["other"],
                "symbolic link(s) to a folder or file read under its own name": (
                    found["alias"]
                ),
                "symbolic link(s) leaving the folder, not followed": found["outside"],
            }
            for reason, entries in groups.items():
                unread.setdefault(reason, []).extend(str(p) for p in entries)
            if not chosen:
                raise ValueError(f"{path} holds no file matching {pattern!r}.")
            files.extend(sorted(chosen, key=lambda f: _natural_key(rel(f))))
        elif path.is_file():
            files.append(path)
        elif path.exists():
            raise ValueError(f"{path} is not a regular file (a FIFO or a device?).")
        else:
            raise ValueError(f"{path}: no such file or folder.")
    _unread_warning(", ".join(map(str, paths)), unread, 0, reader="read_recordings")
    options = _trial_options(
        "*",
        drop_columns,
        dict(header=header, time_column=time_column, delimiter=delimiter),
    )
    reading = dict(
        delimiter=options.get("delimiter"),
        header=options.get("header", "infer"),
        usecols=options.get("usecols"),
        comment="#",
        encoding=encoding,
        time_column=time_column,
    )
    reference = None
    if channel_names is not None:
        channel_names = [str(c) for c in channel_names]
        reference = (channel_names, None, "the model")
    data, names = [], channel_names
    for file in files:
        motion, columns, _, _ = _read_table(file, reference=reference, **reading)
        if channel_names is None:  # by position: never re-ordered to a file
            if data and columns != names:
                raise ValueError(
                    f"{file}: the header {columns!r} differs from {files[0]}'s "
                    f"{names!r}; without channel_names (a model's), files are "
                    "read by position and must have the same header, in the "
                    "same order. Pass channel_names to match them by name."
                )
            names = columns
        if data and motion.shape[1] != data[0].shape[1]:
            raise ValueError(
                f"{file}: {motion.shape[1]} channels, but {files[0]} has "
                f"{data[0].shape[1]}; every recording must have the same channels."
            )
        data.append(motion)
    out = Bunch(
        data=data,
        filenames=[str(f) for f in files],
        channel_names=names,
        unread=sorted(p for entries in unread.values() for p in entries),
    )
    _check_complete(out, "recordings")
    return out
