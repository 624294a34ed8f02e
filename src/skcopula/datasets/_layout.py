"""The folder layouts of a dataset of trial files.

``"class"`` (``root/<class>/<file>``), ``"subject/class"``
(``root/<subject>/<class>/<file>``) and ``"class/subject_"``
(``root/<class>/<subject>_<file>``): which one a folder follows, told from
where its files are, and every file checked against it.
"""

LAYOUTS = ("class", "subject/class", "class/subject_")

_LAYOUT_TREES = {
    "class": "root/<class>/<file>",
    "subject/class": "root/<subject>/<class>/<file>",
    "class/subject_": "root/<class>/<subject>_<file>",
}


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


def _layout_of(files, root, layout):
    """The layout of the trial ``files`` under ``root``, each file checked.

    ``layout="auto"`` is detected (:func:`_detect_layout`); a file at a depth
    the layout does not read, or without the ``<subject>_`` of
    ``"class/subject_"``, raises a ``ValueError`` naming it.
    """
    parts = [f.relative_to(root).parts for f in files]
    used = _detect_layout(parts, root) if layout == "auto" else layout
    depth = 2 if used == "subject/class" else 1
    for f, p in zip(files, parts, strict=True):
        if len(p) - 1 != depth:
            raise ValueError(
                f"{f} is {len(p) - 1} folder(s) deep, but the layout "
                f"{used!r} reads files {depth} folder(s) deep "
                f"({_LAYOUT_TREES[used]}); pass another layout, or move the file."
            )
        if used == "class/subject_" and _subject_prefix(p[-1]) is None:
            raise ValueError(
                f"{f}: the layout 'class/subject_' needs file names "
                "<subject>_<rest>, and this name has no '_' after a subject."
            )
    return used
