"""Every entry under a dataset folder accounted for.

A reader walks the folder once (:func:`_walk`), chooses its files by a glob
pattern (:func:`_matches`) in natural order (:func:`_natural_key`), and warns
once about every entry it read no data from (:func:`_unread_warning`):
nothing under the folder is dropped silently.
"""

import fnmatch
import os
import re
import warnings

from ..exceptions import UnreadFilesWarning

# Files a glove recorder or an editor leaves beside the trials: any entry whose
# name starts with a dot (``.DS_Store``, ``.ipynb_checkpoints``, ``.git``).
# They are never read and never warned about; the Bunch lists them in
# ``unread``.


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


def _refuse_broken_links(broken, root, pattern):
    """Raise a ValueError naming the first broken link ``pattern`` would read."""
    for link in broken:
        if _matches(link.relative_to(root).as_posix(), pattern):
            raise ValueError(
                f"{link} is a broken symbolic link (to {os.readlink(link)}); "
                "remove it or restore its target."
            )


def _split_by_pattern(files, root, pattern):
    """``(the files pattern chooses, the others)``, each in the given order."""
    chosen = [f for f in files if _matches(f.relative_to(root).as_posix(), pattern)]
    taken = set(chosen)
    return chosen, [f for f in files if f not in taken]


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
