"""Text files read strictly: binaries refused, undecodable bytes named by line.

Every reader of the package (trial tables, manifests, ``.ts`` files) reads
its text through these functions, so that a binary file, an unknown codec or
a byte the encoding cannot decode raises one ``ValueError`` naming the file
(and the line) instead of a replacement character or a numpy traceback.
"""

import codecs
from pathlib import Path

#: Bytes read to tell a text file from a binary one.
_PREFIX_BYTES = 8192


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
