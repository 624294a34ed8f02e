"""Where the label and subject of a trial file come from.

The folders of the layout, a regular expression on the file's relative path,
or a manifest CSV; and labels that print alike (two Unicode forms of one
word) refused, so that one class is never split in two.
"""

import csv
import io
import re
import unicodedata
from pathlib import Path

from ._layout import _subject_prefix
from ._text import _decode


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


def _label_and_subject(
    file,
    relpath,
    listed_label,
    listed_subject,
    *,
    label_from,
    label_regex,
    subject_from,
    subject_regex,
    layout,
):
    """The ``(label, subject)`` of the trial ``file`` at ``relpath``.

    ``listed_label`` and ``listed_subject`` are the manifest's (None without
    one); ``layout`` is the layout used for ``label_from="folder"``. The
    subject is None when nothing says it.
    """
    parts = Path(relpath).parts
    if label_from == "folder":
        label = parts[-2]
    elif label_from == "regex":
        label = _from_regex(label_regex, relpath, "label", file)
    else:
        label = listed_label
    if subject_from == "regex":
        subject = _from_regex(subject_regex, relpath, "subject", file)
    elif subject_from == "manifest":
        subject = listed_subject
    elif layout == "subject/class" and label_from == "folder":
        subject = parts[0]
    elif layout == "class/subject_" and label_from == "folder":
        subject = _subject_prefix(parts[-1])
    else:
        subject = None
    return label, subject
