"""The reader of UEA/UCR ``.ts`` time-series files."""

import math
import re
from pathlib import Path

import numpy as np
from sklearn.utils import Bunch

from ._cells import _bad_cell
from ._text import _decode

__all__ = ["read_ts"]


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


def _parse_ts_values(text, path, n, channel, missing):
    values = []
    for cell in text.split(","):
        cell = cell.strip()
        if cell == "?":
            if missing == "raise":
                raise ValueError(
                    f"{path}, line {n}, channel {channel}: a missing value '?'. "
                    "Motions must be finite; pass missing='nan' to read it as "
                    "NaN and interpolate or drop it before fitting."
                )
            values.append(math.nan)
            continue
        error = _bad_cell(f"{path}, line {n}, channel {channel}", None, [cell], [0])
        if error is not None:
            raise error
        value = float(cell)
        if missing == "raise" and math.isnan(value):
            raise ValueError(
                f"{path}, line {n}, channel {channel}: a missing value {cell!r}. "
                "Motions must be finite; pass missing='nan' to read it as NaN "
                "and interpolate or drop it before fitting."
            )
        values.append(value)
    return values


def read_ts(path, *, missing="raise", encoding="utf-8", return_X_y=False):
    """Read a time-series file in the UEA/UCR ``.ts`` format.

    Parameters
    ----------
    path : str or Path
        The ``.ts`` file.
    missing : {"raise", "nan"}, default="raise"
        What a missing value ``?`` gives: a ``ValueError`` naming the file,
        line and channel, or NaN (which every estimator refuses: interpolate
        or drop it first).
    encoding : str, default="utf-8"
        Text encoding of the file. Decoding is strict: a byte that is not
        valid raises a ``ValueError`` naming the file and line.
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
        If the file cannot be decoded, the header is malformed, a case has a
        number of channels other than ``@dimensions`` (or than the first
        case), channels of different lengths, a length other than
        ``@seriesLength`` when ``@equalLength`` is true, a missing value
        (unless ``missing="nan"``), a non-numeric value or a label not
        declared in ``@classLabel``. The message names the file and line.

    Notes
    -----
    Files with ``@timeStamps true`` are refused.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "toy.ts"
    >>> _ = f.write_text(
    ...     "@problemName toy\\n@univariate false\\n@dimensions 2\\n"
    ...     "@classLabel true a b\\n@data\\n"
    ...     "1,2,3:4,5,6:a\\n7,8:9,?:b\\n"
    ... )
    >>> data = read_ts(f, missing="nan")
    >>> data.data[0].shape, data.data[1].tolist(), data.target.tolist()
    ((3, 2), [[7.0, 9.0], [8.0, nan]], ['a', 'b'])
    """
    path = Path(path)
    if missing not in ("raise", "nan"):
        raise ValueError(f"missing must be 'raise' or 'nan'; got {missing!r}.")
    lines = [
        (n, line.strip())
        for n, line in enumerate(
            re.split(r"\r\n|\r|\n", _decode(path, encoding)), start=1
        )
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
        channels = [
            _parse_ts_values(t, path, n, c, missing) for c, t in enumerate(fields)
        ]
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
