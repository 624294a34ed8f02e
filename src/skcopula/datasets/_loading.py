"""One entry point from a dataset name or path to motions, labels and subjects.

:func:`load_dataset` is what ``skcopula benchmark --dataset`` and
``skcopula fit --dataset`` read: the built-in synthetic data, a folder of
per-trial text files (:func:`~skcopula.datasets.read_trials`), a UEA ``.ts``
file or a folder of them (:func:`~skcopula.datasets.read_ts`).
:func:`read_recordings` reads unlabelled files with the same options
(``skcopula predict``).
"""

import os
from pathlib import Path

import numpy as np
from sklearn.utils import Bunch

from ._generator import make_hand_motions
from ._table import _read_table
from ._trials import read_trials
from ._ts import read_ts
from ._walk import (
    _natural_key,
    _refuse_broken_links,
    _split_by_pattern,
    _unread_warning,
    _walk,
)

__all__ = ["BUILTIN_DATASETS", "load_dataset", "read_recordings"]

#: The names of the built-in synthetic datasets (``make_hand_motions`` kinds).
BUILTIN_DATASETS = ("grasp", "in_hand", "both")

#: The reading options of a folder of text files and their defaults (those of
#: :func:`~skcopula.datasets.read_trials`); only the options that differ from
#: these are passed on.
READ_DEFAULTS = {
    "layout": "auto",
    "header": "infer",
    "time_column": None,
    "delimiter": None,
    "encoding": "utf-8",
}


#: Every reading option of :func:`load_dataset` (what ``skcopula fit``
#: stores with a model and ``skcopula predict`` reads recordings with).
READING_OPTIONS = (*READ_DEFAULTS, "pattern", "drop_columns")


def _trial_options(pattern, drop_columns, options):
    """The keyword arguments of ``read_trials`` that differ from its defaults."""
    unknown = set(options) - set(READ_DEFAULTS)
    if unknown:
        raise TypeError(f"Unknown reading options: {sorted(unknown)}.")
    out = {k: v for k, v in options.items() if v != READ_DEFAULTS[k]}
    if pattern != "*":
        out["pattern"] = pattern
    if not isinstance(drop_columns, int | np.integer) or drop_columns < 0:
        raise ValueError(f"drop_columns must be an int >= 0; got {drop_columns!r}.")
    if drop_columns:
        out["usecols"] = slice(int(drop_columns), None)
    return out


def _check_complete(bunch, where):
    """Refuse motions with missing values, naming the first one."""
    for i, motion in enumerate(bunch.data):
        if np.isnan(np.asarray(motion, dtype=float)).any():
            files = bunch.get("filenames")
            name = files[i] if files else f"{where}, motion {i}"
            raise ValueError(
                f"{name} has missing values (NaN, '?' in a .ts file); the "
                "methods need complete motions: fill or drop them first."
            )


def _read_ts_files(paths):
    parts = []
    for path in paths:
        part = read_ts(path)
        _check_complete(part, path)
        parts.append(part)
    return Bunch(
        data=[m for b in parts for m in b.data],
        target=np.concatenate([np.asarray(b.target) for b in parts]),
        groups=None,
        channel_names=None,
        layout=None,
        name=" + ".join(Path(p).name for p in paths),
    )


def _select_subject(bunch, subject):
    """Keep one subject's motions; set ``bunch.subjects`` (a caption text)."""
    groups = bunch.get("groups")
    if subject == "first":
        if groups is None or np.unique(groups).size < 2:
            subject = None
        else:
            subject = str(groups[0])
    if subject is None:
        bunch.subjects = "all motions" if groups is None else "all subjects"
        return bunch
    if subject == "all":
        bunch.subjects = "all subjects pooled"
        return bunch
    if groups is None:
        raise ValueError(f"subject {subject!r}: dataset {bunch.name} has no subjects.")
    keep = np.flatnonzero(np.asarray(groups).astype(str) == str(subject))
    if keep.size == 0:
        raise ValueError(
            f"subject {subject!r}: no such subject; subjects: "
            f"{', '.join(map(str, np.unique(groups)))} or all."
        )
    bunch.data = [bunch.data[i] for i in keep]
    for key in ("target", "groups", "repeats"):
        if bunch.get(key) is not None:
            bunch[key] = np.asarray(bunch[key])[keep]
    if bunch.get("filenames") is not None:
        bunch.filenames = [bunch.filenames[i] for i in keep]
    bunch.subjects = f"subject {subject}"
    return bunch


def load_dataset(
    spec,
    *,
    subject=None,
    layout="auto",
    header="infer",
    time_column=None,
    pattern="*",
    drop_columns=0,
    delimiter=None,
    encoding="utf-8",
    n_repeats=10,
    random_state=0,
):
    """Load a dataset by name or path: motions, labels and subjects.

    Parameters
    ----------
    spec : str or Path
        ``"grasp"``, ``"in_hand"`` or ``"both"``: the built-in **synthetic**
        data of :func:`~skcopula.datasets.make_hand_motions` (4 subjects);
        a ``.ts`` file; a folder of ``.ts`` files (pooled, for example
        ``X_TRAIN.ts`` and ``X_TEST.ts``); or a folder of per-trial text
        files read with :func:`~skcopula.datasets.read_trials`.
    subject : str, int or None, default=None
        None or ``"all"``: every motion; ``"first"``: the first subject's
        motions when there are several subjects, else every motion; any
        other value: the motions of that subject (compared as text).
    layout : str, default="auto"
        Folder of text files: ``"class"`` (``root/<class>/*``),
        ``"subject/class"`` (``root/<subject>/<class>/*``) or
        ``"class/subject_"`` (``root/<class>/<subject>_*``); ``"auto"``
        detects it (the result's ``layout`` says which).
    header : "infer", int or None, default="infer"
        Folder of text files: the header row (channel names), as
        :func:`~skcopula.datasets.read_trials`.
    time_column : int, str or None, default=None
        Folder of text files: a time column (index or name), dropped from
        the channels and giving the sampling rate.
    pattern : str, default="*"
        Folder of text files: glob of the trial files.
    drop_columns : int, default=0
        Folder of text files: number of leading columns to drop (a tick, a
        time stamp).
    delimiter : str or None, default=None
        Folder of text files: the column delimiter; None detects comma,
        tab, semicolon or white space.
    encoding : str, default="utf-8"
        Folder of text files: the text encoding, decoded strictly.
    n_repeats : int, default=10
        Built-in data: trials of every class per subject.
    random_state : int, default=0
        Built-in data: seed of the generator.

    Returns
    -------
    data : Bunch
        ``data`` (list of motions), ``target``, ``groups`` (subjects or
        None), ``channel_names`` (or None), ``layout`` (the folder layout
        read, or None), ``name`` (the path as given, or the folder's name
        for an absolute path) and ``subjects`` (texts for captions), and
        whatever else the reader returned.

    Raises
    ------
    ValueError
        On a missing path, an unreadable file (the message names it), a
        motion with missing values, or an unknown subject.

    Examples
    --------
    >>> from skcopula.datasets import load_dataset
    >>> data = load_dataset("grasp", subject="first", n_repeats=2)
    >>> len(data.data), data.subjects
    (26, 'subject 0')
    """
    name = str(spec)
    if name in BUILTIN_DATASETS:
        bunch = make_hand_motions(name, n_repeats=n_repeats, random_state=random_state)
        bunch.name, bunch.layout = f"{name} (built-in synthetic)", None
        return _select_subject(bunch, subject)
    path = Path(spec)
    if not path.exists():
        raise ValueError(
            f"unknown dataset {name!r}: not one of {', '.join(BUILTIN_DATASETS)} "
            "and no such file or folder."
        )
    if path.is_file():
        if path.suffix.lower() != ".ts":
            raise ValueError(f"dataset file {path} is not a .ts file.")
        bunch = _read_ts_files([path])
    elif sorted(path.glob("*.ts")):
        bunch = _read_ts_files(sorted(path.glob("*.ts")))
        bunch.name = f"{path.name} ({bunch.name} pooled)"
    else:
        options = dict(
            layout=layout,
            header=header,
            time_column=time_column,
            delimiter=delimiter,
            encoding=encoding,
        )
        bunch = read_trials(path, **_trial_options(pattern, drop_columns, options))
        _check_complete(bunch, path)
        bunch.name = path.name if path.is_absolute() else str(spec)
        bunch.setdefault("layout", None)
        bunch.setdefault("groups", None)
    return _select_subject(bunch, subject)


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
