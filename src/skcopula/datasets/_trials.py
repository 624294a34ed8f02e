"""The reader of a folder of recordings stored one trial per text file."""

import numbers
import os
from pathlib import Path

import numpy as np
from sklearn.utils import Bunch

from ._labels import _check_lookalike_labels, _from_regex, _read_manifest
from ._layout import _LAYOUT_TREES, LAYOUTS, _detect_layout, _subject_prefix
from ._table import _read_table
from ._walk import _matches, _natural_key, _unread_warning, _walk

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
        layout = "subject/class"

    found = _walk(root)
    unread = {}  # reason -> relative paths, for the warning

    def rel(p):
        return p.relative_to(root).as_posix()

    manifest_path = Path(manifest).resolve() if manifest is not None else None
    files = [f for f in found["files"] if f.resolve() != manifest_path]
    for link in found["broken"]:
        if _matches(rel(link), pattern) and "manifest" not in (
            label_from,
            subject_from,
        ):
            raise ValueError(
                f"{link} is a broken symbolic link (to {os.readlink(link)}); "
                "remove it or restore its target."
            )
    unread["broken symbolic link(s)"] = [rel(p) for p in found["broken"]]
    unread["special file(s)"] = [rel(p) for p in found["other"]]
    unread["empty folder(s)"] = [rel(p) + "/" for p in found["empty"]]
    unread["symbolic link(s) to a folder or file read under its own name"] = [
        rel(p) for p in found["alias"]
    ]
    unread["symbolic link(s) leaving the root, not followed"] = [
        rel(p) for p in found["outside"]
    ]

    used_layout = None
    if manifest is not None and "manifest" in (label_from, subject_from):
        entries = _read_manifest(manifest, root, encoding)
        listed = {e[0].resolve() for e in entries}
        unread["file(s) not in the manifest"] = [
            rel(f) for f in files if f.resolve() not in listed
        ]
        if label_from == "folder":
            used_layout = "class"
    else:
        chosen = [f for f in files if _matches(rel(f), pattern)]
        unread[f"file(s) not matching pattern {pattern!r}"] = [
            rel(f) for f in files if not _matches(rel(f), pattern)
        ]
        if label_from == "folder":
            top = [f for f in chosen if f.parent == root]
            unread["file(s) at the top level, outside any class folder"] = [
                rel(f) for f in top
            ]
            chosen = [f for f in chosen if f.parent != root]
            if chosen:
                parts = [f.relative_to(root).parts for f in chosen]
                used_layout = (
                    _detect_layout(parts, root) if layout == "auto" else layout
                )
                depth = 2 if used_layout == "subject/class" else 1
                for f, p in zip(chosen, parts, strict=True):
                    if len(p) - 1 != depth:
                        raise ValueError(
                            f"{f} is {len(p) - 1} folder(s) deep, but the layout "
                            f"{used_layout!r} reads files {depth} folder(s) deep "
                            f"({_LAYOUT_TREES[used_layout]}); pass another "
                            "layout, or move the file."
                        )
                    if (
                        used_layout == "class/subject_"
                        and _subject_prefix(p[-1]) is None
                    ):
                        raise ValueError(
                            f"{f}: the layout 'class/subject_' needs file names "
                            "<subject>_<rest>, and this name has no '_' after a "
                            "subject."
                        )
        chosen.sort(key=lambda f: _natural_key(rel(f)))
        entries = [(f, None, None, None) for f in chosen]
    if not entries:
        left = "; ".join(
            f"{len(paths)} {reason} ({', '.join(paths[:3])}"
            f"{', ...' if len(paths) > 3 else ''})"
            for reason, paths in unread.items()
            if paths
        )
        raise ValueError(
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
    n_hidden = len(found["hidden"])
    _unread_warning(root, unread, n_hidden)

    data, target, groups, filenames, times = [], [], [], [], []
    names0, reference = None, None
    for file, m_label, m_subject, _ in entries:
        relpath = rel(file) if file.is_relative_to(root) else str(file)
        if not file.is_file():
            raise ValueError(f"{manifest}: the listed file {file} does not exist.")
        parts = Path(relpath).parts
        if label_from == "folder":
            label = parts[-2]
        elif label_from == "regex":
            label = _from_regex(label_regex, relpath, "label", file)
        else:
            label = m_label
        if subject_from == "regex":
            subject = _from_regex(subject_regex, relpath, "subject", file)
        elif subject_from == "manifest":
            subject = m_subject
        elif used_layout == "subject/class" and label_from == "folder":
            subject = parts[0]
        elif used_layout == "class/subject_" and label_from == "folder":
            subject = _subject_prefix(parts[-1])
        else:
            subject = None
        motion, columns, stamps, time_name = _read_table(
            file,
            delimiter=delimiter,
            header=header,
            usecols=usecols,
            comment=comment,
            encoding=encoding,
            time_column=time_column,
            reference=reference,
        )
        if not data:
            names0 = columns
            reference = (columns, time_name, file)
        if data and motion.shape[1] != data[0].shape[1]:
            raise ValueError(
                f"{file}: {motion.shape[1]} channels, but {filenames[0]} has "
                f"{data[0].shape[1]}; every trial must have the same channels."
            )
        data.append(motion)
        target.append(label)
        groups.append(subject)
        filenames.append(str(file))
        times.append(stamps)

    _check_lookalike_labels(target, root if manifest is None else manifest)
    target = np.asarray(target, dtype=str)
    sampling_rate = None
    if time_column is not None:
        steps = np.concatenate([np.diff(t) for t in times])
        if steps.size:
            sampling_rate = float(1.0 / np.median(steps))
    if as_frame:
        import pandas as pd

        cols = names0 or [f"channel_{j}" for j in range(data[0].shape[1])]
        data = [pd.DataFrame(m, columns=cols) for m in data]
    if return_X_y:
        return data, target
    has_groups = any(g is not None for g in groups)
    return Bunch(
        data=data,
        target=target,
        groups=np.asarray(groups, dtype=str) if has_groups else None,
        target_names=sorted(set(target.tolist())),
        channel_names=names0,
        filenames=filenames,
        layout=used_layout,
        times=times if time_column is not None else None,
        sampling_rate=sampling_rate,
        unread=sorted(
            [p for paths in unread.values() for p in paths]
            + [rel(p) for p in found["hidden"]],
            key=_natural_key,
        ),
    )
