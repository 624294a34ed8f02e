"""The one rule of a number cell: plain ASCII digits, finite.

``float`` alone would also take ``1_000``, non-ASCII digits (``٤``, ``４``),
odd white space and values that overflow to infinity; the trial tables and
the ``.ts`` reader both check their cells here.
"""

import math
import re

# Cells of a data row must be plain ASCII numbers: ``float`` alone would also
# take ``1_000``, non-ASCII digits (``٤``, ``４``) and odd white space.
_ODD_CHARACTERS = re.compile(r"[^\x20-\x7e\t]|_")


def _is_number(cell):
    try:
        float(cell)
    except ValueError:
        return False
    return True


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
