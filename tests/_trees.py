"""Folders of trial files written for the reader tests."""

from pathlib import Path

#: The small files checked into the repository (tests/data).
DATA = Path(__file__).resolve().parent / "data"
#: The public data sets, outside the repository (tests skip without them).
SHARED = Path(__file__).resolve().parents[2] / "shared" / "data"
#: Three rows of two channels, the body of most trial files written here.
ROWS = "1,2\n3,5\n4,4\n"


def write_tree(root, files):
    """Write ``{relative path: text or bytes}`` under ``root``; return it."""
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_text(text, encoding="utf-8")
    return root
