"""Readers of recorded motions: a folder of per-trial text files, UEA ``.ts``.

Both readers return motions time-major, ``(n_frames, n_channels)`` float
arrays, and raise a ``ValueError`` naming the file and line of anything
malformed.
"""

import csv
import math
import re
from pathlib import Path

import numpy as np
from sklearn.utils import Bunch

__all__ = ["read_trials", "read_ts"]


def _natural_key(text):
    """Sort key that orders ``2.txt`` before ``10.txt``."""
    return [int(p) if p.isdigit() else p.lower() for p in re.split(r"(\d+)", text)]


def _split_line(line, delimiter, strip=True):
    """Split one text line into cells (stripped of white space if ``strip``)."""
    if delimiter is None:
        return line.split()
    cells = line.split(delimiter)
    return [cell.strip() for cell in cells] if strip else cells


def _sniff_delimiter(line):
    """Comma if the line has one, then semicolon, then tab; else whitespace."""
    for candidate in (",", ";", "\t"):
        if candidate in line:
            return candidate
    return None


def _is_number(cell):
    try:
        float(cell)
    except ValueError:
        return False
    return True


def _select_columns(usecols, n_columns, names, where):
    """Return the list of column indices chosen by ``usecols``."""
    if usecols is None:
        return list(range(n_columns))
    if isinstance(usecols, slice):
        return list(range(n_columns))[usecols]
    if isinstance(usecols, int | str):
        usecols = [usecols]
    chosen = []
    for col in usecols:
        if isinstance(col, str):
            if names is None:
                raise ValueError(
                    f"usecols names the column {col!r}, but {where} has no header; "
                    "pass header='infer' or an int, or give column indices."
                )
            if col not in names:
                raise ValueError(f"{where} has no column {col!r}; it has {names!r}.")
            chosen.append(names.index(col))
        else:
            j = int(col)
            if not -n_columns <= j < n_columns:
                raise ValueError(
                    f"usecols index {j} is out of range for {where}, which has "
                    f"{n_columns} columns."
                )
            chosen.append(j % n_columns)
    return chosen


def _read_table(path, *, delimiter, header, usecols, comment):
    """Read one trial file; return ``(array (T, m), channel names or None)``."""
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = [
            (n, line.strip())
            for n, line in enumerate(f, start=1)
            if line.strip() and not (comment and line.lstrip().startswith(comment))
        ]
    if not lines:
        raise ValueError(f"{path}: the file holds no data rows.")
    sep = _sniff_delimiter(lines[0][1]) if delimiter is None else delimiter
    names = None
    if header == "infer":
        first = _split_line(lines[0][1], sep)
        if not all(_is_number(c) for c in first if c):
            names, lines = first, lines[1:]
    elif header is not None:
        if header >= len(lines):
            raise ValueError(f"{path}: header={header}, but it has {len(lines)} rows.")
        names, lines = _split_line(lines[header][1], sep), lines[header + 1 :]
    if not lines:
        raise ValueError(f"{path}: the file holds a header but no data rows.")
    rows = []
    width = None
    for n, line in lines:
        cells = _split_line(line, sep, strip=False)
        if sep is not None and len(cells) > 1 and not cells[-1].strip():
            cells = cells[:-1]  # a trailing delimiter
        if width is None:
            width = len(cells)
        elif len(cells) != width:
            raise ValueError(
                f"{path}, line {n}: {len(cells)} values, but the first data row "
                f"has {width}; every row of a trial must have the same columns."
            )
        rows.append(cells)
    if names is not None and len(names) != width:
        raise ValueError(
            f"{path}: the header has {len(names)} names but the rows have {width} "
            "values."
        )
    cols = _select_columns(usecols, width, names, str(path))
    if not cols:
        raise ValueError(f"{path}: usecols={usecols!r} selects no column.")
    try:
        if cols == list(range(width)):
            out = np.array(rows, dtype=float)
        else:
            out = np.array([[cells[j] for j in cols] for cells in rows], dtype=float)
    except ValueError:
        for (n, _), cells in zip(lines, rows, strict=True):
            for j in cols:
                try:
                    float(cells[j])
                except ValueError:
                    raise ValueError(
                        f"{path}, line {n}, column {j}: non-numeric value "
                        f"{cells[j].strip()!r}."
                    ) from None
        raise  # pragma: no cover - every cell converts one by one
    if names is not None:
        names = [names[j] for j in cols]
    return out, names


def _from_regex(regex, text, what, path):
    """Apply ``regex`` to ``text`` and return its ``what`` group (or group 1)."""
    match = re.search(regex, text)
    if match is None:
        raise ValueError(f"{path}: the {what} regex {regex!r} does not match {text!r}.")
    groups = match.groupdict()
    if groups.get(what) is not None:
        return groups[what]
    if match.groups():
        return match.group(1)
    return match.group(0)


def _read_manifest(manifest, root):
    """Read a manifest CSV: ``file`` and ``label`` columns, optional ``subject``."""
    with open(manifest, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        fields = reader.fieldnames or []
        for needed in ("file", "label"):
            if needed not in fields:
                raise ValueError(
                    f"{manifest}: the manifest needs the columns 'file' and 'label' "
                    f"(and optionally 'subject'); it has {fields!r}."
                )
        entries = []
        for n, row in enumerate(reader, start=2):
            if not row["file"]:
                raise ValueError(f"{manifest}, line {n}: empty file name.")
            entries.append((root / row["file"], row["label"], row.get("subject"), n))
    if not entries:
        raise ValueError(f"{manifest}: the manifest lists no files.")
    return entries


def read_trials(
    path,
    *,
    label_from="folder",
    label_regex=None,
    manifest=None,
    subject_from=None,
    subject_regex=None,
    pattern="*",
    delimiter=None,
    header=None,
    usecols=None,
    comment="#",
    return_X_y=False,
):
    """Read a folder of recordings stored one trial per text file.

    Parameters
    ----------
    path : str or Path
        The folder.
    label_from : {"folder", "regex", "manifest"}, default="folder"
        Where a trial's label comes from. ``"folder"``: the name of the
        folder that holds the file (``path/<label>/<file>``, or
        ``path/<subject>/<label>/<file>``); ``"regex"``: ``label_regex``
        applied to the file's path relative to ``path``; ``"manifest"``: the
        ``label`` column of the ``manifest`` CSV.
    label_regex : str, default=None
        Regular expression for ``label_from="regex"``; its group ``label``
        (or its first group, or the whole match) is the label.
    manifest : str or Path, default=None
        CSV with the columns ``file`` (relative to ``path``) and ``label``,
        optionally ``subject``; it lists the trials in the order returned.
    subject_from : {None, "folder", "regex", "manifest"}, default=None
        Where the subject id comes from: None (no ``groups``), the folder
        above the label folder, ``subject_regex`` on the relative path, or the
        manifest's ``subject`` column.
    subject_regex : str, default=None
        Regular expression for ``subject_from="regex"`` (group ``subject``,
        or the first group).
    pattern : str, default="*"
        Glob pattern of the trial file names (for example ``"*.txt"``).
    delimiter : str, default=None
        Column separator. None detects it from the first row: comma,
        semicolon or tab if present, otherwise runs of white space.
    header : None, "infer" or int, default=None
        None: no header row. ``"infer"``: the first row is a header if any
        cell is not a number. An int: the index of the header row among the
        non-comment rows (rows above it are skipped).
    usecols : slice, int, str or sequence, default=None
        Columns to keep: a slice (``slice(2, None)`` drops two leading
        columns), indices, or header names. None keeps all.
    comment : str, default="#"
        Rows starting with this string are skipped.
    return_X_y : bool, default=False
        Return ``(data, target)`` instead of a Bunch.

    Returns
    -------
    data : :class:`~sklearn.utils.Bunch`
        With ``data`` (list of ``(T_i, m)`` float arrays), ``target`` (str
        labels), ``groups`` (str subject ids, or None), ``target_names``
        (sorted labels), ``channel_names`` (from the header, or None) and
        ``filenames``.
    (X, y) : tuple
        With ``return_X_y=True``.

    Raises
    ------
    ValueError
        If the folder holds no trial, or a file is empty, ragged, holds a
        non-numeric value, or has a channel count other than the first file's.
        The message names the file and, where there is one, the line.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> root = pathlib.Path(tempfile.mkdtemp())
    >>> for label in ("open", "close"):
    ...     (root / label).mkdir()
    ...     _ = (root / label / "0.txt").write_text("0, 1.0, 2.0\\n1, 1.5, 2.5\\n")
    >>> data = read_trials(root, usecols=slice(1, None))
    >>> data.target.tolist(), data.data[0].shape
    (['close', 'open'], (2, 2))
    """
    root = Path(path)
    if not root.is_dir():
        raise ValueError(f"{root} is not a folder.")
    options = {"folder", "regex", "manifest"}
    if label_from not in options:
        raise ValueError(
            f"label_from must be one of {sorted(options)}; got {label_from!r}."
        )
    if subject_from not in options | {None}:
        raise ValueError(
            f"subject_from must be None or one of {sorted(options)}; got "
            f"{subject_from!r}."
        )
    if "regex" in (label_from,) and label_regex is None:
        raise ValueError("label_from='regex' needs label_regex.")
    if subject_from == "regex" and subject_regex is None:
        raise ValueError("subject_from='regex' needs subject_regex.")
    if "manifest" in (label_from, subject_from) and manifest is None:
        raise ValueError("label_from/subject_from='manifest' needs manifest.")

    if manifest is not None and "manifest" in (label_from, subject_from):
        entries = _read_manifest(manifest, root)
    else:
        if label_from == "folder":
            depth = 2 if subject_from == "folder" else 1
            files = root.glob("/".join(["*"] * depth + [pattern]))
        else:
            files = root.rglob(pattern)
        files = sorted(
            (f for f in files if f.is_file() and not f.name.startswith(".")),
            key=lambda f: _natural_key(f.relative_to(root).as_posix()),
        )
        entries = [(f, None, None, None) for f in files]
    if not entries:
        raise ValueError(
            f"{root} holds no trial file matching {pattern!r} for "
            f"label_from={label_from!r}."
        )

    data, target, groups, names, filenames = [], [], [], None, []
    for file, m_label, m_subject, _ in entries:
        rel = (
            file.relative_to(root).as_posix()
            if file.is_relative_to(root)
            else str(file)
        )
        if not file.is_file():
            raise ValueError(f"{manifest}: the listed file {file} does not exist.")
        if label_from == "folder":
            label = file.parent.name
        elif label_from == "regex":
            label = _from_regex(label_regex, rel, "label", file)
        else:
            label = m_label
        if subject_from == "folder":
            subject = file.parent.parent.name
        elif subject_from == "regex":
            subject = _from_regex(subject_regex, rel, "subject", file)
        elif subject_from == "manifest":
            subject = m_subject
        else:
            subject = None
        motion, columns = _read_table(
            file, delimiter=delimiter, header=header, usecols=usecols, comment=comment
        )
        if data and motion.shape[1] != data[0].shape[1]:
            raise ValueError(
                f"{file}: {motion.shape[1]} channels, but {filenames[0]} has "
                f"{data[0].shape[1]}; every trial must have the same channels."
            )
        if names is None:
            names = columns
        data.append(motion)
        target.append(label)
        groups.append(subject)
        filenames.append(str(file))

    target = np.asarray(target, dtype=str)
    if return_X_y:
        return data, target
    return Bunch(
        data=data,
        target=target,
        groups=None if subject_from is None else np.asarray(groups, dtype=str),
        target_names=sorted(set(target.tolist())),
        channel_names=names,
        filenames=filenames,
    )


_TS_BOOL_TAGS = ("timestamps", "missing", "univariate", "equallength")


def _ts_bool(value, tag, path, n):
    value = value.strip().lower()
    if value not in ("true", "false"):
        raise ValueError(
            f"{path}, line {n}: @{tag} must be true or false; got {value!r}."
        )
    return value == "true"


def _parse_ts_header(lines, path):
    """Read the ``@`` tags; return ``(meta, index of the first data line)``."""
    meta = {"classlabel": False, "class_labels": None, "targetlabel": False}
    for i, (n, line) in enumerate(lines):
        if not line.startswith("@"):
            raise ValueError(f"{path}, line {n}: expected an @ tag or @data; got data.")
        tag, _, rest = line[1:].partition(" ")
        tag = tag.lower()
        if tag == "data":
            return meta, i + 1
        if tag in _TS_BOOL_TAGS:
            meta[tag] = _ts_bool(rest, tag, path, n)
        elif tag in ("dimensions", "serieslength"):
            try:
                meta[tag] = int(rest)
            except ValueError:
                raise ValueError(
                    f"{path}, line {n}: @{tag} must be an integer; got {rest!r}."
                ) from None
        elif tag == "classlabel":
            words = rest.split()
            if not words:
                raise ValueError(f"{path}, line {n}: @classLabel needs true or false.")
            meta["classlabel"] = _ts_bool(words[0], tag, path, n)
            if meta["classlabel"]:
                if len(words) < 2:
                    raise ValueError(
                        f"{path}, line {n}: @classLabel true must list the labels."
                    )
                meta["class_labels"] = words[1:]
        elif tag == "targetlabel":
            meta["targetlabel"] = _ts_bool(rest, tag, path, n)
        elif tag == "problemname":
            meta["problemname"] = rest.strip()
        else:
            meta[tag] = rest.strip()
    raise ValueError(f"{path}: no @data line; this is not a .ts file.")


def _parse_ts_values(text, path, n, channel):
    values = []
    for cell in text.split(","):
        cell = cell.strip()
        if cell == "?":
            values.append(math.nan)
            continue
        try:
            values.append(float(cell))
        except ValueError:
            raise ValueError(
                f"{path}, line {n}, channel {channel}: non-numeric value {cell!r}."
            ) from None
    return values


def read_ts(path, *, return_X_y=False):
    """Read a time-series file in the UEA/UCR ``.ts`` format.

    Parameters
    ----------
    path : str or Path
        The ``.ts`` file.
    return_X_y : bool, default=False
        Return ``(data, target)`` instead of a Bunch.

    Returns
    -------
    data : :class:`~sklearn.utils.Bunch`
        With ``data`` (list of ``(T_i, m)`` float arrays, time-major),
        ``target`` (the class labels as written, str; float for
        ``@targetLabel true``; None without labels), ``target_names`` (the
        labels of ``@classLabel``), ``problem_name`` and ``metadata`` (every
        header tag, lower-cased).
    (X, y) : tuple
        With ``return_X_y=True``.

    Raises
    ------
    ValueError
        If the header is malformed, a case has a number of channels other than
        ``@dimensions`` (or than the first case), channels of different
        lengths, a length other than ``@seriesLength`` when ``@equalLength``
        is true, a non-numeric value or a label not declared in
        ``@classLabel``. The message names the file and line.

    Notes
    -----
    Missing values ``?`` become NaN. The classifiers refuse NaN with a clear
    error; interpolate or drop them first. Files with ``@timeStamps true``
    are refused.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "toy.ts"
    >>> _ = f.write_text(
    ...     "@problemName toy\\n@univariate false\\n@dimensions 2\\n"
    ...     "@classLabel true a b\\n@data\\n"
    ...     "1,2,3:4,5,6:a\\n7,8:9,?:b\\n"
    ... )
    >>> data = read_ts(f)
    >>> data.data[0].shape, data.data[1].tolist(), data.target.tolist()
    ((3, 2), [[7.0, 9.0], [8.0, nan]], ['a', 'b'])
    """
    path = Path(path)
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = [
            (n, line.strip())
            for n, line in enumerate(f, start=1)
            if line.strip() and not line.lstrip().startswith("#")
        ]
    if not lines:
        raise ValueError(f"{path}: the file is empty.")
    meta, start = _parse_ts_header(lines, path)
    if meta.get("timestamps"):
        raise ValueError(f"{path}: @timeStamps true is not supported.")
    n_dims = meta.get("dimensions")
    if meta.get("univariate") and n_dims is None:
        n_dims = 1
    has_label = meta["classlabel"] or meta["targetlabel"]
    labels_allowed = set(meta["class_labels"] or [])
    data, target = [], []
    for n, line in lines[start:]:
        fields = line.split(":")
        label = None
        if has_label:
            if len(fields) < 2:
                raise ValueError(f"{path}, line {n}: no label after the values.")
            label = fields[-1].strip()
            fields = fields[:-1]
        if n_dims is None:
            n_dims = len(fields)
        if len(fields) != n_dims:
            raise ValueError(
                f"{path}, line {n}: {len(fields)} dimensions, but {n_dims} were "
                "expected (@dimensions or the first case)."
            )
        channels = [_parse_ts_values(t, path, n, c) for c, t in enumerate(fields)]
        lengths = {len(c) for c in channels}
        if len(lengths) != 1:
            raise ValueError(
                f"{path}, line {n}: the channels of this case have different "
                f"lengths {sorted(lengths)}."
            )
        length = lengths.pop()
        expected = meta.get("serieslength") if meta.get("equallength") else None
        if expected is not None and length != expected:
            raise ValueError(
                f"{path}, line {n}: {length} values per channel, but "
                f"@seriesLength is {expected}."
            )
        if meta["classlabel"]:
            if label not in labels_allowed:
                raise ValueError(
                    f"{path}, line {n}: label {label!r} is not declared in "
                    f"@classLabel {sorted(labels_allowed)}."
                )
        elif meta["targetlabel"]:
            try:
                label = float(label)
            except ValueError:
                raise ValueError(
                    f"{path}, line {n}: the target {label!r} is not a number."
                ) from None
        data.append(np.array(channels, dtype=float).T)
        target.append(label)
    if not data:
        raise ValueError(f"{path}: no case after @data.")
    if meta["classlabel"]:
        target = np.asarray(target, dtype=str)
    elif meta["targetlabel"]:
        target = np.asarray(target, dtype=float)
    else:
        target = None
    if return_X_y:
        return data, target
    return Bunch(
        data=data,
        target=target,
        target_names=meta["class_labels"],
        problem_name=meta.get("problemname"),
        metadata=meta,
    )
