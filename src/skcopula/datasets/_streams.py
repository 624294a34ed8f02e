"""Whole recordings with their events: a stream builder and a reader."""

import csv
from numbers import Real
from pathlib import Path

import numpy as np
import pandas as pd
from sklearn.utils import Bunch, check_random_state

from .._sequences import check_motions, check_sequence_labels, n_channels

__all__ = ["make_stream", "read_events", "read_annotated_recording"]


def _ramp(n):
    """Smooth 0 -> 1 over ``n`` frames (cosine), flat at both ends."""
    if n <= 1:
        return np.ones(n)
    return 0.5 - 0.5 * np.cos(np.pi * np.arange(n) / (n - 1))


def _check_pair(value, name):
    try:
        low, high = (float(v) for v in value)
    except (TypeError, ValueError):
        low = high = np.nan
    if not (np.isfinite(low) and np.isfinite(high) and 0 <= low <= high):
        raise ValueError(
            f"{name} must be a pair (low, high) with 0 <= low <= high; got {value!r}."
        )
    return low, high


def make_stream(
    X,
    y,
    *,
    X_novel=None,
    y_novel=None,
    idle=(0.5, 1.5),
    jitter=0.02,
    random_state=None,
):
    """A continuous recording with its true events, from segmented motions.

    The motions (of ``X`` and, when given, of ``X_novel``, the classes that
    never trained) are put in a random order. Before the first, between
    every two and after the last lies an idle stretch made from the
    motions' own first and last frames: the last frame of the motion before
    is held, moves smoothly (a half cosine over the middle third) to the
    first frame of the motion after, which is held in turn, so that every
    join is continuous; Gaussian jitter is added to every idle frame. The
    motions themselves are unchanged.

    Parameters
    ----------
    X : collection of motions
        Motions of the known classes (see the data contract).
    y : array-like of shape (n_motions,)
        Their labels.
    X_novel : collection of motions or None, default=None
        Motions of classes that never trained; their events have
        ``known=False``.
    y_novel : array-like or None, default=None
        Their labels (required with ``X_novel``).
    idle : (float, float), default=(0.5, 1.5)
        Length of each idle stretch, drawn uniformly between these
        multiples of the median motion length (rounded, at least one
        frame when ``high > 0``).
    jitter : float, default=0.02
        Standard deviation of the jitter of the idle frames, a fraction of
        each channel's standard deviation over all the motions' frames.
    random_state : int, RandomState instance or None, default=None
        Seeds the order, the idle lengths and the jitter.

    Returns
    -------
    stream : Bunch
        ``data``: the recording, ``(n_frames, n_channels)`` (a DataFrame
        with the motions' column names when they had them); ``events``: a
        DataFrame with ``start``, ``end`` (frame indices, end exclusive),
        ``label`` and ``known``, one row per motion in time order;
        ``order``: for every event its index in ``X`` (known) or
        ``X_novel`` (novel).

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.datasets import make_stream
    >>> X = [np.full((4, 2), 1.0), np.full((6, 2), 2.0)]
    >>> s = make_stream(X, ["a", "b"], idle=(1, 1), random_state=0)
    >>> s.data.shape  # 3 idle stretches of 5 frames and 10 motion frames
    (25, 2)
    >>> s.events[["start", "end"]].to_numpy().tolist()
    [[5, 11], [16, 20]]
    """
    motions, columns = check_motions(X)
    labels = check_sequence_labels(y, len(motions))
    items = [
        (np.asarray(m, dtype=np.float64), lab, True, i)
        for i, (m, lab) in enumerate(zip(motions, labels, strict=True))
    ]
    if X_novel is not None:
        if y_novel is None:
            raise ValueError("y_novel is required with X_novel (their labels).")
        novel = check_motions(X_novel, name="X_novel")[0]
        if n_channels(novel) != n_channels(motions):
            raise ValueError(
                f"X_novel has {n_channels(novel)} channels, X has "
                f"{n_channels(motions)}."
            )
        novel_labels = check_sequence_labels(y_novel, len(novel), name="y_novel")
        clash = set(novel_labels.tolist()) & set(labels.tolist())
        if clash:
            raise ValueError(
                f"y_novel shares labels with y: {sorted(map(str, clash))}; novel "
                "motions must be of classes that never trained."
            )
        items += [
            (np.asarray(m, dtype=np.float64), lab, False, i)
            for i, (m, lab) in enumerate(zip(novel, novel_labels, strict=True))
        ]
    elif y_novel is not None:
        raise ValueError("y_novel was given without X_novel.")
    low, high = _check_pair(idle, "idle")
    if not isinstance(jitter, Real) or isinstance(jitter, bool) or not jitter >= 0:
        raise ValueError(f"jitter must be a number >= 0; got {jitter!r}.")
    rng = check_random_state(random_state)

    frames = np.concatenate([m for m, *_ in items])
    scale = frames.std(axis=0) * jitter
    median = float(np.median([len(m) for m, *_ in items]))
    order = rng.permutation(len(items))

    def stretch(before, after):
        n = int(round(rng.uniform(low, high) * median))
        if high > 0:
            n = max(n, 1)
        third = n // 3
        w = np.zeros(n)
        w[third : n - third] = _ramp(n - 2 * third)
        w[n - third :] = 1.0
        held = before + w[:, None] * (after - before)
        return held + rng.normal(size=held.shape) * scale

    parts, rows, index = [], [], []
    position = 0
    previous = items[order[0]][0][0]
    for k in order:
        motion, label, known, i = items[k]
        gap = stretch(previous, motion[0])
        parts.extend([gap, motion])
        start = position + len(gap)
        rows.append((start, start + len(motion), label, known))
        index.append(i)
        position = start + len(motion)
        previous = motion[-1]
    parts.append(stretch(previous, previous))
    data = np.concatenate(parts)
    events = pd.DataFrame(rows, columns=["start", "end", "label", "known"])
    events = events.astype({"start": np.int64, "end": np.int64, "known": bool})
    if columns is not None:
        data = pd.DataFrame(data, columns=list(columns))
    return Bunch(data=data, events=events, order=np.asarray(index))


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
