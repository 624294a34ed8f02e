"""The reader of a folder of recordings stored one trial per text file.

:func:`read_trials` is a composition of steps, each a function of its own:
the options checked, the folder walked (every entry accounted for), the
trial files chosen (by a manifest, or by the pattern and the layout), the
unread ones warned about once, then every trial read in order (its label,
subject and table), and the Bunch assembled.
"""

import functools
import numbers
from pathlib import Path
from typing import NamedTuple

import numpy as np
from sklearn.utils import Bunch

from ._labels import _check_lookalike_labels, _label_and_subject, _read_manifest
from ._layout import LAYOUTS, _layout_of
from ._table import _read_table
from ._walk import (
    _natural_key,
    _refuse_broken_links,
    _split_by_pattern,
    _unread_warning,
    _walk,
)

__all__ = ["read_trials"]


def read_trials(
    path,
    *,
    layout="auto",
    label_from="folder",
    label_regex=None,
    manifest=None,
    subject_from=None,
    subject_regex=None,
    pattern="*",
    delimiter=None,
    header="infer",
    time_column=None,
    usecols=None,
    comment="#",
    encoding="utf-8",
    as_frame=False,
    return_X_y=False,
):
    """Read a folder of recordings stored one trial per text file.

    Every file under ``path`` is accounted for: it is read as a trial, or it
    is named in the error that stops the reading, or in an
    :class:`~skcopula.exceptions.UnreadFilesWarning` (and in the Bunch's
    ``unread``). Entries whose name starts with a dot (``.DS_Store``,
    ``.ipynb_checkpoints``, ``.git``) are ignored without a warning, and
    listed in ``unread`` too. A symbolic link to a folder under ``path``
    (or to a file read already) is an alias: the real folder is read once,
    under its own name, and the link is warned about and listed in
    ``unread``; a link to a folder outside ``path`` is never followed (and
    warned about). See :ref:`reading-recordings` for the rules.

    Parameters
    ----------
    path : str or Path
        The folder.
    layout : str, default="auto"
        One of ``"auto"``, ``"class"``, ``"subject/class"`` and
        ``"class/subject_"``: where the labels (and subjects) of
        ``label_from="folder"`` come from:
        ``"class"`` reads ``path/<class>/<file>``; ``"subject/class"`` reads
        ``path/<subject>/<class>/<file>``; ``"class/subject_"`` reads
        ``path/<class>/<subject>_<rest>`` (the subject is the file name up to
        its first underscore). ``"auto"`` takes ``"subject/class"`` when every
        trial file is two folders deep, and when they are one folder deep
        ``"class/subject_"`` if every file name has a ``<prefix>_`` whose
        prefixes (at least two) each occur in two or more class folders,
        ``"class"`` otherwise; files at mixed depths raise a ``ValueError``
        that shows them. The Bunch's ``layout`` says which was used. A file
        at a depth the layout does not read raises a ``ValueError`` naming it.
    label_from : {"folder", "regex", "manifest"}, default="folder"
        Where a trial's label comes from. ``"folder"``: the class folder of
        ``layout``; ``"regex"``: ``label_regex`` applied to the file's path
        relative to ``path`` (files at any depth); ``"manifest"``: the
        ``label`` column of the ``manifest`` CSV.
    label_regex : str, default=None
        Regular expression for ``label_from="regex"``; its group ``label``
        (or its first group, or the whole match) is the label.
    manifest : str or Path, default=None
        CSV with the columns ``file`` (relative to ``path``) and ``label``,
        optionally ``subject``; it lists the trials in the order returned.
    subject_from : {None, "folder", "regex", "manifest"}, default=None
        Where the subject id comes from when the layout does not say: None
        (the layout's subjects, or no ``groups``), ``"folder"`` (the folder
        above the class folder: the ``"subject/class"`` layout),
        ``subject_regex`` on the relative path, or the manifest's ``subject``
        column.
    subject_regex : str, default=None
        Regular expression for ``subject_from="regex"`` (group ``subject``,
        or the first group).
    pattern : str, default="*"
        Glob pattern of the trial files: matched against the file name (for
        example ``"*.csv"``), or against the path relative to ``path`` when
        it holds a ``/``. Files it does not match are not read, and warned.
    delimiter : str, default=None
        Column separator. None detects it from the first row of every file:
        comma, semicolon or tab if present, otherwise runs of white space
        (CSV, TSV and space-separated files are all read).
    header : None, "infer" or int, default="infer"
        ``"infer"``: the first row is a header if any of its cells is not a
        number. None: no header row. An int: the index of the header row
        among the non-comment rows (rows above it are skipped). Header names
        become ``channel_names``, and channels are matched by name across
        files: a file whose columns come in another order is re-ordered to
        the first file's order; a file that lacks one of its channels or has
        one more, or has no header while the first has one, raises a
        ``ValueError`` naming both files.
    time_column : int or str, default=None
        A column of time stamps (index or header name, in seconds): dropped
        from the channels, returned per trial in ``times``, and its median
        step gives ``sampling_rate``. Times must increase strictly.
    usecols : slice, int, str or sequence, default=None
        Columns to keep: a slice (``slice(2, None)`` drops two leading
        columns), indices, or header names. None keeps all (but the time
        column).
    comment : str, default="#"
        Rows starting with this string are skipped.
    encoding : str, default="utf-8"
        Text encoding of the trial files and of the manifest. Decoding is
        strict: a byte that is not valid in it raises a ``ValueError`` naming
        the file and line (never a replacement character that could merge
        two labels). A UTF-8 byte-order mark is dropped.
    as_frame : bool, default=False
        Return every trial as a :class:`pandas.DataFrame` whose columns are
        the channel names (``channel_0, channel_1, ...`` without a header),
        so that estimators set ``feature_names_in_``.
    return_X_y : bool, default=False
        Return ``(data, target)`` instead of a Bunch.

    Returns
    -------
    data : :class:`~sklearn.utils.Bunch`
        With ``data`` (list of ``(T_i, m)`` float arrays, or DataFrames),
        ``target`` (str labels), ``groups`` (str subject ids, or None),
        ``target_names`` (sorted labels), ``channel_names`` (from the header,
        or None), ``filenames``, ``layout`` (the layout used, None for
        regex and manifest labels), ``times`` (per trial, or None),
        ``sampling_rate`` (Hz from the median time step, or None) and
        ``unread`` (paths under ``path``, relative to it, that were not
        read).
    (X, y) : tuple
        With ``return_X_y=True``.

    Raises
    ------
    ValueError
        If the folder holds no trial; a trial file is at a depth the layout
        does not read, is a broken symbolic link, binary, empty, ragged, not
        decodable, holds a non-numeric value, has a channel count other than
        the first file's, or a header that does not match it. The message
        names the file and, where there is one, the line.

    Warns
    -----
    UnreadFilesWarning
        When files under ``path`` are not read: top-level files beside the
        class folders (a ``README.md``), files that ``pattern`` does not
        match or the manifest does not list, special files; also for empty
        folders. The message names them.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> root = pathlib.Path(tempfile.mkdtemp())
    >>> for subject in ("s1", "s2"):
    ...     for label in ("open", "close"):
    ...         (root / subject / label).mkdir(parents=True)
    ...         _ = (root / subject / label / "0.csv").write_text(
    ...             "time,thumb,index\\n0.00,1.0,2.0\\n0.01,1.5,2.5\\n")
    >>> data = read_trials(root, time_column="time")
    >>> data.layout, data.target.tolist(), data.groups.tolist()
    ('subject/class', ['close', 'open', 'close', 'open'], ['s1', 's1', 's2', 's2'])
    >>> data.channel_names, data.data[0].shape, data.sampling_rate
    (['thumb', 'index'], (2, 2), 100.0)
    """
    root = Path(path)
    layout = _check_options(
        root,
        layout=layout,
        label_from=label_from,
        label_regex=label_regex,
        manifest=manifest,
        subject_from=subject_from,
        subject_regex=subject_regex,
        header=header,
    )
    found = _walk(root)
    uses_manifest = "manifest" in (label_from, subject_from)
    if not uses_manifest:
        _refuse_broken_links(found["broken"], root, pattern)
    unread = _unread_of_walk(found, root)
    manifest_path = Path(manifest).resolve() if manifest is not None else None
    files = [f for f in found["files"] if f.resolve() != manifest_path]
    if uses_manifest:
        entries, left = _manifest_entries(manifest, root, files, encoding)
        used_layout = "class" if label_from == "folder" else None
    else:
        entries, used_layout, left = _pattern_entries(
            files, root, pattern, label_from, layout
        )
    unread.update(left)
    if not entries:
        raise _no_trials_error(root, pattern, label_from, unread)
    _unread_warning(root, unread, len(found["hidden"]))

    origin = functools.partial(
        _label_and_subject,
        label_from=label_from,
        label_regex=label_regex,
        subject_from=subject_from,
        subject_regex=subject_regex,
        layout=used_layout,
    )
    read = functools.partial(
        _read_table,
        delimiter=delimiter,
        header=header,
        usecols=usecols,
        comment=comment,
        encoding=encoding,
        time_column=time_column,
    )
    trials = _read_entries(entries, root, manifest, origin, read)
    target = [trial.label for trial in trials]
    _check_lookalike_labels(target, root if manifest is None else manifest)
    target = np.asarray(target, dtype=str)
    names = trials[0].channel_names
    data = [trial.motion for trial in trials]
    times = [trial.times for trial in trials]
    if as_frame:
        data = _as_frames(data, names)
    if return_X_y:
        return data, target
    groups = [trial.subject for trial in trials]
    has_groups = any(g is not None for g in groups)
    return Bunch(
        data=data,
        target=target,
        groups=np.asarray(groups, dtype=str) if has_groups else None,
        target_names=sorted(set(target.tolist())),
        channel_names=names,
        filenames=[trial.filename for trial in trials],
        layout=used_layout,
        times=times if time_column is not None else None,
        sampling_rate=_sampling_rate(times) if time_column is not None else None,
        unread=sorted(
            [p for paths in unread.values() for p in paths]
            + [_relative(p, root) for p in found["hidden"]],
            key=_natural_key,
        ),
    )


def _relative(path, root):
    """``path`` relative to ``root``, with forward slashes."""
    return path.relative_to(root).as_posix()


def _check_options(
    root,
    *,
    layout,
    label_from,
    label_regex,
    manifest,
    subject_from,
    subject_regex,
    header,
):
    """Refuse options that cannot go together; return the layout they imply.

    ``subject_from="folder"`` is the ``"subject/class"`` layout.
    """
    if not root.is_dir():
        raise ValueError(f"{root} is not a folder.")
    options = {"folder", "regex", "manifest"}
    if layout not in ("auto", *LAYOUTS):
        raise ValueError(
            f"layout must be 'auto' or one of {list(LAYOUTS)}; got {layout!r}."
        )
    if label_from not in options:
        raise ValueError(
            f"label_from must be one of {sorted(options)}; got {label_from!r}."
        )
    if subject_from not in options | {None}:
        raise ValueError(
            f"subject_from must be None or one of {sorted(options)}; got "
            f"{subject_from!r}."
        )
    if header not in (None, "infer") and (
        isinstance(header, bool) or not isinstance(header, numbers.Integral)
    ):
        raise ValueError(f"header must be None, 'infer' or an int; got {header!r}.")
    if label_from == "regex" and label_regex is None:
        raise ValueError("label_from='regex' needs label_regex.")
    if subject_from == "regex" and subject_regex is None:
        raise ValueError("subject_from='regex' needs subject_regex.")
    if "manifest" in (label_from, subject_from) and manifest is None:
        raise ValueError("label_from/subject_from='manifest' needs manifest.")
    if subject_from == "folder":
        if label_from != "folder":
            raise ValueError(
                "subject_from='folder' reads root/<subject>/<class>/<file> and "
                "needs label_from='folder'."
            )
        if layout not in ("auto", "subject/class"):
            raise ValueError(
                f"subject_from='folder' is the layout 'subject/class', but "
                f"layout={layout!r}."
            )
        return "subject/class"
    return layout


def _unread_of_walk(found, root):
    """Reason -> relative paths of the walked entries that are never read."""
    return {
        "broken symbolic link(s)": [_relative(p, root) for p in found["broken"]],
        "special file(s)": [_relative(p, root) for p in found["other"]],
        "empty folder(s)": [_relative(p, root) + "/" for p in found["empty"]],
        "symbolic link(s) to a folder or file read under its own name": [
            _relative(p, root) for p in found["alias"]
        ],
        "symbolic link(s) leaving the root, not followed": [
            _relative(p, root) for p in found["outside"]
        ],
    }


def _manifest_entries(manifest, root, files, encoding):
    """The entries the manifest lists, and the files under ``root`` it does not.

    Returns ``(entries, {reason: relative paths})``; an entry is ``(file,
    label, subject, line)``.
    """
    entries = _read_manifest(manifest, root, encoding)
    listed = {e[0].resolve() for e in entries}
    left = [_relative(f, root) for f in files if f.resolve() not in listed]
    return entries, {"file(s) not in the manifest": left}


def _pattern_entries(files, root, pattern, label_from, layout):
    """The entries of the files ``pattern`` chooses, in natural order.

    With ``label_from="folder"`` the top-level files are left out (they are in
    no class folder) and the rest must follow ``layout`` (detected for
    ``"auto"``). Returns ``(entries, layout used or None, {reason: relative
    paths left out})``.
    """
    chosen, other = _split_by_pattern(files, root, pattern)
    left = {
        f"file(s) not matching pattern {pattern!r}": [_relative(f, root) for f in other]
    }
    used_layout = None
    if label_from == "folder":
        top = [f for f in chosen if f.parent == root]
        left["file(s) at the top level, outside any class folder"] = [
            _relative(f, root) for f in top
        ]
        chosen = [f for f in chosen if f.parent != root]
        if chosen:
            used_layout = _layout_of(chosen, root, layout)
    chosen.sort(key=lambda f: _natural_key(_relative(f, root)))
    return [(f, None, None, None) for f in chosen], used_layout, left


def _no_trials_error(root, pattern, label_from, unread):
    """The ValueError of a folder with no trial file, naming what was not read."""
    left = "; ".join(
        f"{len(paths)} {reason} ({', '.join(paths[:3])}"
        f"{', ...' if len(paths) > 3 else ''})"
        for reason, paths in unread.items()
        if paths
    )
    return ValueError(
        f"{root} holds no trial file matching {pattern!r} for "
        f"label_from={label_from!r}"
        + (f"; not read: {left}" if left else "")
        + (
            ". Trials go in class folders: root/<class>/<file>"
            if label_from == "folder"
            else ""
        )
        + "."
    )


class _Trial(NamedTuple):
    """One trial read: its motion and where it came from."""

    motion: np.ndarray
    label: str
    subject: str | None
    filename: str
    times: np.ndarray | None
    channel_names: list | None


def _read_entries(entries, root, manifest, origin, read):
    """Read every entry in order into a :class:`_Trial`.

    ``origin(file, relpath, label, subject)`` gives a trial's label and
    subject, ``read(file, reference=...)`` its table; the first file's
    channels are the reference of every other, and every trial must have as
    many channels as the first.
    """
    trials, reference = [], None
    for file, m_label, m_subject, _ in entries:
        relpath = _relative(file, root) if file.is_relative_to(root) else str(file)
        if not file.is_file():
            raise ValueError(f"{manifest}: the listed file {file} does not exist.")
        label, subject = origin(file, relpath, m_label, m_subject)
        motion, columns, stamps, time_name = read(file, reference=reference)
        if reference is None:
            reference = (columns, time_name, file)
        elif motion.shape[1] != trials[0].motion.shape[1]:
            raise ValueError(
                f"{file}: {motion.shape[1]} channels, but {trials[0].filename} has "
                f"{trials[0].motion.shape[1]}; every trial must have the same "
                "channels."
            )
        trials.append(_Trial(motion, label, subject, str(file), stamps, columns))
    return trials


def _sampling_rate(times):
    """Hz from the median step of the time stamps of every trial, or None."""
    steps = np.concatenate([np.diff(t) for t in times])
    return float(1.0 / np.median(steps)) if steps.size else None


def _as_frames(data, names):
    """Every motion as a DataFrame whose columns are the channel names."""
    import pandas as pd

    cols = names or [f"channel_{j}" for j in range(data[0].shape[1])]
    return [pd.DataFrame(m, columns=cols) for m in data]
