"""One entry point from a dataset name or path to motions, labels and subjects.

:func:`load_dataset` is what ``skcopula benchmark --dataset`` and
``skcopula fit --dataset`` read: the built-in synthetic data, a folder of
per-trial text files (:func:`~skcopula.datasets.read_trials`), a UEA ``.ts``
file or a folder of them (:func:`~skcopula.datasets.read_ts`). Its reading
options are those :func:`~skcopula.datasets.read_recordings` takes.
"""

from pathlib import Path

import numpy as np
from sklearn.utils import Bunch

from ._generator import make_hand_motions
from ._trials import read_trials
from ._ts import read_ts

__all__ = ["BUILTIN_DATASETS", "load_dataset"]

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
