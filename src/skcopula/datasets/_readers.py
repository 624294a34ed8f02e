"""Readers of recorded motions: a folder of per-trial text files, UEA ``.ts``.

Both readers return motions time-major, ``(n_frames, n_channels)`` float
arrays, and raise a ``ValueError`` naming the file and line of anything
malformed.
"""

import codecs
import csv
import fnmatch
import io
import math
import numbers
import os
import re
import unicodedata
import warnings
from pathlib import Path

import numpy as np
from sklearn.utils import Bunch

from .._memory import available_memory as _available_memory
from .._memory import check_fits_in_memory
from ..exceptions import UnreadFilesWarning

__all__ = ["read_trials", "read_ts"]


LAYOUTS = ("class", "subject/class", "class/subject_")

# Files a glove recorder or an editor leaves beside the trials: any entry whose
# name starts with a dot (``.DS_Store``, ``.ipynb_checkpoints``, ``.git``).
# They are never read and never warned about; the Bunch lists them in
# ``unread``.


# Cells of a data row must be plain ASCII numbers: ``float`` alone would also
# take ``1_000``, non-ASCII digits (``٤``, ``４``) and odd white space.
_ODD_CHARACTERS = re.compile(r"[^\x20-\x7e\t]|_")
#: Rows parsed at a time; the trial is filled chunk by chunk into one array.
_CHUNK_ROWS = 1024
_BLANKS = re.compile(r"[ \t]+")
#: Bytes read to tell a text file from a binary one.
_PREFIX_BYTES = 8192


def _natural_key(text):
    """Sort key that orders ``2.txt`` before ``10.txt``.

    Only ASCII digits count as numbers (``str.isdigit`` also takes ``²``,
    which ``int`` refuses); runs of digits are compared as ints, everything
    else as lower-case text.
    """
    return [
        (0, int(p), "") if p.isascii() and p.isdigit() else (1, 0, p.lower())
        for p in re.split(r"([0-9]+)", text)
        if p
    ]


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


def _is_number(cell):
    try:
        float(cell)
    except ValueError:
        return False
    return True


def _check_prefix(path, encoding):
    """Refuse a binary file from its first bytes; check ``encoding`` exists."""
    try:
        codecs.lookup(encoding)
    except LookupError as exc:
        raise ValueError(f"encoding {encoding!r} is not a known codec.") from exc
    try:
        with open(path, "rb") as f:
            prefix = f.read(_PREFIX_BYTES)
    except OSError as exc:
        raise ValueError(f"{path}: cannot be read ({exc.strerror or exc}).") from exc
    wide = codecs.lookup(encoding).name.startswith(("utf-16", "utf-32"))
    if b"\x00" in prefix and not wide:
        looks_utf16 = prefix[:2] in (b"\xff\xfe", b"\xfe\xff") or (
            len(prefix) >= 4
            and (prefix[1::2].count(0) > len(prefix) // 4)
            != (prefix[0::2].count(0) > len(prefix) // 4)
        )
        hint = (
            " It looks like UTF-16 text: pass encoding='utf-16'."
            if looks_utf16
            else " Move it out of the dataset folder or choose the trial files "
            "with pattern=."
        )
        raise ValueError(
            f"{path}: this looks like a binary file (it holds NUL bytes), not a "
            f"text file of numbers, as {encoding} reads it.{hint}"
        )
    return prefix


def _decode_error(path, encoding, exc):
    """The ValueError of a byte ``encoding`` cannot decode, with its line."""
    line, offset, bad = None, None, b""
    decoder = codecs.getincrementaldecoder(encoding)(errors="strict")
    position = 0
    with open(path, "rb") as f:
        for n, raw in enumerate(f, start=1):
            try:
                decoder.decode(raw)
            except UnicodeDecodeError as err:
                line, offset = n, position + max(err.start, 0)
                bad = raw[max(err.start, 0) : max(err.start, 0) + 1]
                break
            position += len(raw)
    where = f"{path}, line {line}" if line is not None else str(path)
    at = f" (byte {bad!r} at offset {offset})" if line is not None else ""
    return ValueError(
        f"{where}: cannot be decoded as {encoding}{at}. Pass the file's "
        "encoding, for example encoding='latin-1', 'cp1252' or 'utf-16'."
    )


def _decode(path, encoding):
    """Read ``path`` as text, strictly; raise a ValueError naming the file."""
    _check_prefix(path, encoding)
    try:
        raw = Path(path).read_bytes()
    except OSError as exc:
        raise ValueError(f"{path}: cannot be read ({exc.strerror or exc}).") from exc
    try:
        text = raw.decode(encoding)
    except UnicodeDecodeError as exc:
        raise _decode_error(path, encoding, exc) from None
    return text.removeprefix("\ufeff")  # a UTF-8 byte-order mark


def _text_lines(path, comment, encoding):
    """``(line number, stripped line)`` of every data or header line, streamed.

    Lines end at ``\\n``, ``\\r\\n`` or ``\\r`` only, so that the numbers of
    the lines in messages are those an editor shows.
    """
    try:
        f = open(path, encoding=encoding, errors="strict", newline=None)  # noqa: SIM115
    except OSError as exc:
        raise ValueError(f"{path}: cannot be read ({exc.strerror or exc}).") from exc
    with f:
        try:
            for n, line in enumerate(f, start=1):
                if n == 1:
                    line = line.removeprefix("\ufeff")
                line = line.strip("\n\r\t ")
                if line and not (comment and line.startswith(comment)):
                    yield n, line
        except UnicodeDecodeError as exc:
            raise _decode_error(path, encoding, exc) from None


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


def _bad_cell(path, n, cells, cols):
    """The ValueError of the first cell of a row that is not a plain number.

    ``path`` names the file (and ``n`` the line; None when ``path`` says it);
    None when every cell of ``cols`` is a finite number or NaN.
    """
    for j in cols:
        cell = cells[j].strip(" \t")
        where = f"{path}, line {n}, column {j}" if n is not None else str(path)
        if _ODD_CHARACTERS.search(cell):
            odd = _ODD_CHARACTERS.search(cell).group()
            return ValueError(
                f"{where}: {cell!r} is not a plain number "
                f"(it holds {odd!r}); numbers are written with the ASCII digits "
                "0-9, '.', 'e', a sign, and no digit separator."
            )
        try:
            value = float(cell)
        except ValueError:
            return ValueError(f"{where}: non-numeric value {cell!r}.")
        if math.isinf(value):
            return ValueError(
                f"{where}: {cell!r} is not finite "
                + ("(too large for a float64); " if "inf" not in cell.lower() else "; ")
                + "motions must be finite numbers."
            )
    return None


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


def _read_manifest(manifest, root, encoding="utf-8"):
    """Read a manifest CSV: ``file`` and ``label`` columns, optional ``subject``."""
    text = _decode(manifest, encoding)
    reader = csv.DictReader(io.StringIO(text, newline=""))
    fields = reader.fieldnames or []
    for needed in ("file", "label"):
        if needed not in fields:
            raise ValueError(
                f"{manifest}: the manifest needs the columns 'file' and 'label' "
                f"(and optionally 'subject'); it has {fields!r}."
            )
    entries, lines_of = [], {}
    real_root = root.resolve()
    for n, row in enumerate(reader, start=2):
        if not row["file"]:
            raise ValueError(f"{manifest}, line {n}: empty file name.")
        if not (row["label"] or "").strip():
            raise ValueError(
                f"{manifest}, line {n}: empty label for {row['file']!r}; every "
                "listed file needs its class."
            )
        file = root / row["file"]
        real = file.resolve()
        if not real.is_relative_to(real_root):
            raise ValueError(
                f"{manifest}, line {n}: {row['file']!r} is outside {root}; the "
                "manifest lists files under the folder it reads."
            )
        if real in lines_of:
            raise ValueError(
                f"{manifest}, line {n}: {row['file']!r} is the file of line "
                f"{lines_of[real]} again; a trial is listed once, with one label."
            )
        lines_of[real] = n
        entries.append((file, row["label"], row.get("subject"), n))
    if not entries:
        raise ValueError(f"{manifest}: the manifest lists no files.")
    return entries


def _check_lookalike_labels(labels, where):
    """Refuse two labels that print alike (Unicode forms, white space)."""
    forms = {}
    for label in dict.fromkeys(labels):
        key = unicodedata.normalize("NFC", label).strip()
        if key in forms and forms[key] != label:
            raise ValueError(
                f"{where}: the labels {forms[key]!r} and {label!r} print alike "
                "(another Unicode form of one word, or white space around it) "
                "but would be two classes; rename the folders or labels so "
                "that each class is written one way."
            )
        forms.setdefault(key, label)


def _walk(root):
    """Every entry under ``root``, sorted into what a reader must account for.

    Returns a dict of lists of paths: ``files`` (regular files, through
    symbolic links to files too), ``hidden`` (entries whose name starts with
    a dot, not descended into), ``broken`` (symbolic links to nothing),
    ``other`` (FIFOs, sockets, devices, ...), ``empty`` (folders with no
    visible entry), ``alias`` (symbolic links to a folder under ``root``,
    which is read under its own name, or to a file read already) and
    ``outside`` (symbolic links to a folder outside ``root``: never walked).
    A folder that cannot be listed raises a ``ValueError`` naming it.
    """
    found = {
        k: []
        for k in ("files", "hidden", "broken", "other", "empty", "alias", "outside")
    }
    real_root = root.resolve()
    stack = [root]
    while stack:
        folder = stack.pop()
        try:
            entries = sorted(folder.iterdir())
        except OSError as exc:
            raise ValueError(
                f"{folder}: the folder cannot be listed ({exc.strerror or exc}); "
                "give it read permission or move it out of the dataset."
            ) from exc
        visible = 0
        for entry in entries:
            if entry.name.startswith("."):
                found["hidden"].append(entry)
            elif entry.is_symlink() and not entry.exists():
                found["broken"].append(entry)
            elif entry.is_dir():
                visible += 1
                if not entry.is_symlink():
                    stack.append(entry)
                elif entry.resolve().is_relative_to(real_root):
                    found["alias"].append(entry)
                else:
                    found["outside"].append(entry)
            elif entry.is_file():
                found["files"].append(entry)
                visible += 1
            else:
                found["other"].append(entry)
        if not visible and folder != root:
            found["empty"].append(folder)
    # one real file, read once: a plain file before any link to it
    seen, files = set(), []
    for f in sorted(found["files"], key=lambda f: (f.is_symlink(), str(f))):
        real = f.resolve()
        if real in seen:
            found["alias"].append(f)
        else:
            seen.add(real)
            files.append(f)
    found["files"] = sorted(files)
    return found


def _matches(rel, pattern):
    """Whether the relative path ``rel`` is chosen by the glob ``pattern``.

    A pattern with a ``/`` is matched against the whole relative path (``*``
    then also crosses folders), otherwise against the file name.
    """
    if "/" in pattern:
        return fnmatch.fnmatchcase(rel, pattern.removeprefix("**/")) or (
            fnmatch.fnmatchcase(rel, pattern)
        )
    return fnmatch.fnmatchcase(rel.rsplit("/", 1)[-1], pattern)


def _subject_prefix(name):
    """The subject of ``<subject>_<rest>``, or None without an underscore."""
    prefix, sep, rest = name.partition("_")
    return prefix if sep and prefix and rest else None


def _detect_layout(rels, root):
    """The layout of trial files given as relative path parts; explain doubts."""
    depths = {}
    for parts in rels:
        depths.setdefault(len(parts) - 1, parts)
    if set(depths) == {2}:
        return "subject/class"
    if set(depths) == {1}:
        prefixes = [_subject_prefix(parts[-1]) for parts in rels]
        if None not in prefixes and len(set(prefixes)) >= 2:
            classes_of = {}
            for parts, prefix in zip(rels, prefixes, strict=True):
                classes_of.setdefault(prefix, set()).add(parts[0])
            if all(len(c) >= 2 for c in classes_of.values()) and not (
                set(classes_of) & {parts[0] for parts in rels}
            ):
                return "class/subject_"
        return "class"
    examples = "; ".join(
        f"{len(parts) - 1} folder(s) deep: {'/'.join(parts)}"
        for _, parts in sorted(depths.items())
    )
    raise ValueError(
        f"cannot tell the layout of {root}: its trial files are at different "
        f"depths ({examples}). Pass layout='class' (root/<class>/<file>), "
        "'subject/class' (root/<subject>/<class>/<file>) or 'class/subject_' "
        "(root/<class>/<subject>_<file>), or label_from='regex', and move the "
        "files that do not fit."
    )


def _unread_warning(root, groups, n_hidden, reader="read_trials"):
    """Warn about files left unread, naming them; ``groups`` maps reason -> paths."""
    groups = {reason: paths for reason, paths in groups.items() if paths}
    if not groups:
        return
    total = sum(len(p) for p in groups.values())
    parts = []
    for reason, paths in groups.items():
        shown = ", ".join(paths[:3]) + (", ..." if len(paths) > 3 else "")
        parts.append(f"{len(paths)} {reason} ({shown})")
    hidden = (
        f" {n_hidden} hidden entries (names starting with '.') were ignored too."
        if n_hidden
        else ""
    )
    warnings.warn(
        f"{reader} read no data from {total} entr{'y' if total == 1 else 'ies'} "
        f"under {root}: {'; '.join(parts)}.{hidden} The Bunch lists them in "
        "'unread'.",
        UnreadFilesWarning,
        stacklevel=3,
    )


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


_LAYOUT_TREES = {
    "class": "root/<class>/<file>",
    "subject/class": "root/<subject>/<class>/<file>",
    "class/subject_": "root/<class>/<subject>_<file>",
}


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
