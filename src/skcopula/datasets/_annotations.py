"""Annotated recordings read from files: events tables, alone or with data."""

import csv
from pathlib import Path

import numpy as np
import pandas as pd
from sklearn.utils import Bunch

__all__ = ["read_annotated_recording", "read_events"]


def read_events(path, *, n_frames=None):
    """Read an events file: a CSV table with columns ``start``, ``end``, ``label``.

    ``start`` and ``end`` are frame indices, ``end`` exclusive; other
    columns are kept. Rows are returned sorted by ``start``.

    Parameters
    ----------
    path : str or Path
        The CSV file (a header line naming the columns).
    n_frames : int or None, default=None
        Length of the recording, to check that every event lies inside it.

    Returns
    -------
    events : DataFrame

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from skcopula.datasets import read_events
    >>> path = Path(tempfile.mkdtemp()) / "events.csv"
    >>> _ = path.write_text("start,end,label\\n10,40,grasp\\n60,90,pinch\\n")
    >>> read_events(path).to_numpy().tolist()
    [[10, 40, 'grasp'], [60, 90, 'pinch']]
    """
    path = Path(path)
    try:
        with path.open(newline="", encoding="utf-8") as handle:
            reader = csv.DictReader(handle)
            names = reader.fieldnames or []
            rows = list(reader)
    except OSError as exc:
        raise ValueError(f"{path}: cannot read the events file ({exc}).") from None
    names = [n.strip() for n in names]
    missing = [c for c in ("start", "end", "label") if c not in names]
    if missing:
        raise ValueError(
            f"{path}: the events file needs the columns start, end, label; "
            f"missing {missing} (header {names})."
        )
    out = []
    for line, row in enumerate(rows, start=2):
        row = {k.strip(): (v or "").strip() for k, v in row.items() if k is not None}
        try:
            start, end = int(row["start"]), int(row["end"])
        except ValueError:
            raise ValueError(
                f"{path}, line {line}: start and end must be integer frame "
                f"indices; got {row['start']!r}, {row['end']!r}."
            ) from None
        if not 0 <= start < end:
            raise ValueError(
                f"{path}, line {line}: an event needs 0 <= start < end; got "
                f"start={start}, end={end}."
            )
        if n_frames is not None and end > n_frames:
            raise ValueError(
                f"{path}, line {line}: the event ends at frame {end}, after the "
                f"recording's {n_frames} frames."
            )
        if row["label"] == "":
            raise ValueError(f"{path}, line {line}: the label is empty.")
        row["start"], row["end"] = start, end
        out.append(row)
    events = pd.DataFrame(out, columns=names)
    events = events.astype({"start": np.int64, "end": np.int64})
    return events.sort_values("start", kind="stable").reset_index(drop=True)


def read_annotated_recording(
    recording,
    events,
    *,
    header="infer",
    time_column=None,
    drop_columns=0,
    delimiter=None,
    encoding="utf-8",
):
    """Read one whole recording and its events file.

    Parameters
    ----------
    recording : str or Path
        A table of frames (one line a frame), read as by
        :func:`~skcopula.datasets.read_recordings`.
    events : str or Path
        Its events file (:func:`read_events`).
    header : "infer", int or None, default="infer"
        As for :func:`~skcopula.datasets.read_recordings`.
    time_column : int, str or None, default=None
        A time column, dropped from the channels.
    drop_columns : int, default=0
        Leading columns to drop.
    delimiter : str or None, default=None
        The column delimiter; None detects it.
    encoding : str, default="utf-8"
        The text encoding of the recording.

    Returns
    -------
    data : Bunch
        ``data`` (the recording, ``(n_frames, n_channels)``), ``events``
        and ``channel_names``.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from skcopula.datasets import read_annotated_recording
    >>> root = Path(tempfile.mkdtemp())
    >>> _ = (root / "rec.csv").write_text("".join(f"{i},{i % 3}\\n" for i in range(20)))
    >>> _ = (root / "ev.csv").write_text("start,end,label\\n5,12,wave\\n")
    >>> rec = read_annotated_recording(root / "rec.csv", root / "ev.csv")
    >>> rec.data.shape, rec.events.label.tolist()
    ((20, 2), ['wave'])
    """
    from ._recordings import read_recordings

    if not Path(recording).is_file():
        raise ValueError(f"{recording}: no such recording file.")
    bunch = read_recordings(
        [recording],
        header=header,
        time_column=time_column,
        drop_columns=drop_columns,
        delimiter=delimiter,
        encoding=encoding,
    )
    data = bunch.data[0]
    return Bunch(
        data=data,
        events=read_events(events, n_frames=len(data)),
        channel_names=bunch.channel_names,
    )
