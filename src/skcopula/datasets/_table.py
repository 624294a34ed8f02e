"""One trial file of a text table read into one float array.

The table's separator and header are detected, its columns chosen (by index
or header name, a time column apart), its channels matched by name to a
reference file's, and its rows streamed chunk by chunk into one array whose
size is checked against the memory left before it is allocated.
"""

import numbers
import re

import numpy as np

from .._memory import available_memory as _available_memory
from .._memory import check_fits_in_memory
from ._cells import _ODD_CHARACTERS, _bad_cell, _is_number
from ._text import _check_prefix, _text_lines

#: Rows parsed at a time; the trial is filled chunk by chunk into one array.
_CHUNK_ROWS = 1024
_BLANKS = re.compile(r"[ \t]+")


def _split_line(line, delimiter, strip=True):
    """Split one text line into cells (stripped of white space if ``strip``)."""
    if delimiter is None:  # runs of spaces and tabs; not str.split's \f, \v, ...
        return _BLANKS.split(line.strip(" \t"))
    cells = line.split(delimiter)
    return [cell.strip() for cell in cells] if strip else cells


def _sniff_delimiter(line):
    """Comma if the line has one, then semicolon, then tab; else whitespace."""
    for candidate in (",", ";", "\t"):
        if candidate in line:
            return candidate
    return None


def _line_count_bound(path):
    """An upper bound of the lines of a text file, counted in binary chunks.

    Every line break (``\\n`` or ``\\r``) of an ASCII-compatible, UTF-16 or
    UTF-32 text holds the byte ``\\n`` or ``\\r``.
    """
    lf = cr = 0
    with open(path, "rb") as f:
        while chunk := f.read(1 << 20):
            lf += chunk.count(b"\n")
            cr += chunk.count(b"\r")
    return max(lf, cr) + 1


def _check_fits_in_memory(path, n_rows, n_columns, what):
    """Refuse a trial whose float array would not fit in the memory left."""
    check_fits_in_memory(
        8 * n_rows * n_columns,
        f"{path}: {what} of up to {n_rows} rows x {n_columns} columns as float64",
        "Read fewer columns (usecols), or split the file into shorter trials.",
        available=_available_memory(),
    )


def _column_index(col, n_columns, names, where, what):
    """Index of the column ``col`` (an int or a header name) of a file."""
    if isinstance(col, str):
        if names is None:
            raise ValueError(
                f"{what} names the column {col!r}, but {where} has no header; "
                "pass header='infer' or an int, or give column indices."
            )
        if col not in names:
            raise ValueError(f"{where} has no column {col!r}; it has {names!r}.")
        return names.index(col)
    if isinstance(col, bool) or not isinstance(col, numbers.Integral):
        raise ValueError(f"{what} must be a column index or name; got {col!r}.")
    j = int(col)
    if not -n_columns <= j < n_columns:
        raise ValueError(
            f"{what} index {j} is out of range for {where}, which has "
            f"{n_columns} columns."
        )
    return j % n_columns


def _select_columns(usecols, n_columns, names, where):
    """Return the list of column indices chosen by ``usecols``."""
    if usecols is None:
        return list(range(n_columns))
    if isinstance(usecols, slice):
        return list(range(n_columns))[usecols]
    if isinstance(usecols, int | str):
        usecols = [usecols]
    return [_column_index(c, n_columns, names, where, "usecols") for c in usecols]


def _check_times(times, lines, path):
    """Raise a ValueError naming the line where ``times`` do not increase."""
    bad = np.flatnonzero(~(np.diff(times) > 0))
    if bad.size:
        i = int(bad[0])
        raise ValueError(
            f"{path}, line {lines[i + 1]}: the time column goes from "
            f"{times[i]!r} to {times[i + 1]!r}; times must increase strictly."
        )


def _header_and_first_row(path, lines, *, delimiter, header):
    """Read the header (if any) and the first data row from the line stream.

    Returns ``(separator, names or None, (line number, cells) of the first
    data row)``.
    """
    first = next(lines, None)
    if first is None:
        raise ValueError(f"{path}: the file holds no data rows.")
    sep = _sniff_delimiter(first[1]) if delimiter is None else delimiter
    names, row = None, first
    if header == "infer":
        cells = _split_line(first[1], sep)
        if not all(_is_number(c) for c in cells if c):
            names, row = cells, None
    elif header is not None:
        line, seen = first, 1
        while seen <= header:
            line = next(lines, None)
            if line is None:
                raise ValueError(f"{path}: header={header}, but it has {seen} rows.")
            seen += 1
        names, row = _split_line(line[1], sep), None
    if names is not None and sep is not None and len(names) > 1 and not names[-1]:
        names = names[:-1]  # a trailing delimiter
    if row is None:
        row = next(lines, None)
        if row is None:
            raise ValueError(f"{path}: the file holds a header but no data rows.")
    return sep, names, row


def _row_cells(line, sep):
    cells = _split_line(line, sep, strip=False)
    if sep is not None and len(cells) > 1 and not cells[-1].strip():
        cells = cells[:-1]  # a trailing delimiter
    return cells


def _check_names(path, names, width):
    if len(names) != width:
        raise ValueError(
            f"{path}: the header has {len(names)} names but the rows have "
            f"{width} values."
        )
    seen = set()
    for name in names:
        if name in seen:
            raise ValueError(
                f"{path}: the header names the column {name!r} twice; "
                "columns are matched by name across files."
            )
        seen.add(name)


def _match_channels(names, expected, path, source):
    """Positions in ``names`` of the channels ``expected``, or a clear error.

    ``names`` are the channel names of the file ``path`` (None without a
    header); ``expected`` those of ``source`` (the first file, or a model).
    Every expected channel must be there, and no other.
    """
    if names is None:
        raise ValueError(
            f"{path} has no header row, but {source} names its channels "
            f"({list(expected)!r}); channels are matched by name, so every file "
            "needs the header."
        )
    missing = [n for n in expected if n not in names]
    extra = [n for n in names if n not in expected]
    if missing or extra:
        what = []
        if missing:
            what.append(f"lacks the channel(s) {missing!r}")
        if extra:
            what.append(f"has the channel(s) {extra!r}")
        raise ValueError(
            f"{path}: the header {list(names)!r} {' and '.join(what)}, but "
            f"{source} has the channels {list(expected)!r}; every file must "
            "have the same named channels (in any order)."
        )
    return [names.index(n) for n in expected]


def _read_table(
    path,
    *,
    delimiter,
    header,
    usecols,
    comment,
    encoding="utf-8",
    time_column=None,
    reference=None,
):
    """Read one trial file, streaming its rows into one float array.

    Returns ``(array (T, m), channel names or None, times or None, name of
    the time column or None)``. The columns are those chosen by ``usecols``
    but the time column. With ``reference = (names, time name, source)``
    (the channels of the first file, or of a model) the channels are found
    by name in this file and put in the order of ``names``; a channel
    missing or one too many raises a ``ValueError`` naming both.
    """
    _check_prefix(path, encoding)
    lines = _text_lines(path, comment, encoding)
    sep, names, (n0, line0) = _header_and_first_row(
        path, lines, delimiter=delimiter, header=header
    )
    cells0 = _row_cells(line0, sep)
    width = len(cells0)
    if names is not None:
        _check_names(path, names, width)
    t, cols = _table_columns(path, names, width, usecols, time_column, reference)
    use = cols if t is None else [t, *cols]
    everything = use == list(range(width))
    bound = _line_count_bound(path)
    _check_fits_in_memory(path, bound, len(use), "its values")
    values = np.empty((bound, len(cols)))
    stamps = None if t is None else np.empty(bound)
    numbers = np.empty(bound, dtype=np.int64)
    filled = 0

    def flush(chunk, rows):
        nonlocal filled
        block = _parse_rows(path, chunk, rows, use, everything)
        k = len(rows)
        if stamps is None:
            values[filled : filled + k] = block
        else:
            stamps[filled : filled + k] = block[:, 0]
            values[filled : filled + k] = block[:, 1:]
        numbers[filled : filled + k] = [n for n, _ in chunk]
        filled += k

    chunk, rows = [(n0, line0)], [cells0]
    for n, line in lines:
        cells = _row_cells(line, sep)
        if len(cells) != width:
            raise ValueError(
                f"{path}, line {n}: {len(cells)} values, but the first data row "
                f"has {width}; every row of a trial must have the same columns."
            )
        chunk.append((n, line))
        rows.append(cells)
        if len(rows) == _CHUNK_ROWS:
            flush(chunk, rows)
            chunk, rows = [], []
    if rows:
        flush(chunk, rows)
    values.resize((filled, len(cols)), refcheck=False)
    times = None
    if stamps is not None:
        stamps.resize(filled, refcheck=False)
        times = stamps
        _check_times(times, numbers, path)
    channel_names = None if names is None else [names[j] for j in cols]
    time_name = None if names is None or t is None else names[t]
    return values, channel_names, times, time_name


def _table_columns(path, names, width, usecols, time_column, reference):
    """``(index of the time column or None, indices of the channels)`` of a file.

    ``names`` are the file's header names (None without one), ``width`` its
    number of columns; with a ``reference`` the channels are those of the
    reference, found by name (see :func:`_read_table`).
    """
    t = None
    if reference is not None and reference[0] is not None:
        names0, time_name0, source = reference
        if names is not None and time_name0 is not None:
            if time_name0 not in names:
                raise ValueError(
                    f"{path}: the header {names!r} lacks the time column "
                    f"{time_name0!r}, which {source} has."
                )
            t = names.index(time_name0)
        elif time_column is not None:
            t = _column_index(time_column, width, names, str(path), "time_column")
        if usecols is None or isinstance(usecols, slice):
            cols = [j for j in _select_columns(usecols, width, names, str(path))]
            cols = [j for j in cols if j != t]
            own = None if names is None else [names[j] for j in cols]
            cols = [cols[i] for i in _match_channels(own, names0, path, source)]
        else:  # columns chosen by the user: the same names must be there
            if names is None:
                _match_channels(None, names0, path, source)
            absent = [n for n in names0 if n not in names]
            if absent:
                raise ValueError(
                    f"{path}: the header {names!r} lacks the channel(s) "
                    f"{absent!r}, which {source} has."
                )
            cols = [names.index(n) for n in names0]
    else:
        if reference is not None and names is not None:
            raise ValueError(
                f"{path} has a header row ({names!r}), but {reference[2]} has "
                "none; every file needs the same header."
            )
        cols = _select_columns(usecols, width, names, str(path))
        if time_column is not None:
            t = _column_index(time_column, width, names, str(path), "time_column")
            cols = [j for j in cols if j != t]
    if not cols:
        raise ValueError(
            f"{path}: usecols={usecols!r} (without the time column) selects no column."
        )
    return t, cols


def _parse_rows(path, chunk, rows, use, everything):
    """The float block of the columns ``use`` of a chunk of rows.

    ``chunk`` holds the ``(line number, text)`` of the ``rows`` (their
    cells); ``everything`` says ``use`` is every column. One numpy call
    parses a clean chunk; a chunk with an odd character or an infinity is
    checked cell by cell, and its first bad cell raises a ``ValueError``
    naming the line and column.
    """
    texts = " ".join(text for _, text in chunk)
    block = None
    if not _ODD_CHARACTERS.search(texts):
        try:
            block = np.array(
                rows if everything else [[c[j] for j in use] for c in rows],
                dtype=float,
            )
        except ValueError:
            block = None
    if block is None or np.isinf(block).any():
        for (n, _), cells in zip(chunk, rows, strict=True):
            error = _bad_cell(path, n, cells, use)
            if error is not None:
                raise error
        if block is None:  # odd characters outside the chosen columns
            block = np.array([[c[j] for j in use] for c in rows], dtype=float)
    return block
